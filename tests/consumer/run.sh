#!/usr/bin/env bash
# The installed package in use: `cmake --install BUILD --prefix WORK/prefix`, then this folder's
# consumer configured against it (find_package(omnicaster)), built and run; and the installed
# Python package imported from the prefix alone (its own assets, no build tree on the path).
#   tests/consumer/run.sh BUILD_DIR WORK_DIR PYTHON
set -euo pipefail
build=$1 work=$2 python=$3
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work"
cmake --install "$build" --prefix "$work/prefix" >/dev/null
cmake -S "$here" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/build" -- --no-print-directory >/dev/null
"$work/build/consumer"
if [ -d "$build/python" ]; then
  site=$("$python" -c "import sysconfig; print(sysconfig.get_path('platlib', 'posix_prefix', {'base': '$work/prefix', 'platbase': '$work/prefix'}))")
  (cd "$work" && env -u OMNICASTER_ASSETS PYTHONPATH="$site" "$python" -c "
import omnicaster, sys
assert omnicaster.__file__.startswith('$work/prefix'), omnicaster.__file__
assert omnicaster.asset_dir() == '$work/prefix/share/omnicaster/assets', omnicaster.asset_dir()
r = omnicaster.Robot.load('paper-4')
s = omnicaster.simulate('$work/prefix/share/omnicaster/assets/demos/spin.toml')
print('installed package:', omnicaster.__file__, r.name, s['steps'], 'steps')
")
fi
