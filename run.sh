#!/usr/bin/env bash
# omnicaster's entry script: installs what is missing (Debian 12, apt), builds, and runs.
#   ./run.sh [ARGS...]       build (Release) and run the main job: omnicaster ARGS (no ARGS: the
#                            window when a display exists, else the headless demo)
#   ./run.sh test            build and run the whole test suite with ctest
#   ./run.sh sanitize        build with AddressSanitizer + UBSan (build-asan/) and run the tests
#   ./run.sh model           build the model alone (-DOMNICASTER_UI=OFF: core, sim, files, runs;
#                            no ImGui, OSMesa, SDL2) in build-model/ and run its tests
#   ./run.sh fuzz [SECONDS]  build the libFuzzer targets with clang and run each (default 60 s),
#                            then the study plans' mutation fuzzer for as long
#   ./run.sh bench           build and run the benchmarks (median of 5, JSON in out/bench.json;
#                            the figure-8 on Bullet and MuJoCo in out/bench_mujoco.json; the
#                            Python package's stepping and studies in out/bench_python.json)
set -euo pipefail
cd "$(dirname "$0")"

packages=(
  cmake g++ make pkg-config clang   # toolchain (clang for libFuzzer)
  libeigen3-dev                     # core math
  libbullet-dev                     # the vehicle's physics (double precision: bullet-float64)
  libtomlplusplus-dev               # robot files
  libcli11-dev nlohmann-json3-dev   # command line, JSON output
  libgtest-dev libbenchmark-dev     # tests, benchmarks
  libimgui-dev python3-glad         # the front end: Dear ImGui, GL loader generated at build time
  libosmesa6-dev libpng-dev         # headless rendering on the CPU, PNG frames
  libisal-dev                       # PNG compression: Intel ISA-L igzip, 4x libdeflate at level 1
  fonts-dejavu-core ffmpeg          # UI font, video encoding
  libsdl2-dev                       # the window (SDL2 also opens libGL for us)
  xvfb xdotool libgl1-mesa-dri      # window tests: a virtual X server with GLX, keys sent to it
  libmujoco-dev                     # export tests and benchmark: MuJoCo 2.2 loads the MJCF
  liburdfdom-dev                    # export tests: urdfdom parses the URDF
  liburdfdom-tools                  # export tests: check_urdf on every shipped robot's URDF
  libqhull-dev                      # MuJoCo's CMake package asks for qhull's
  libglpk-dev                       # capacity tests: GLPK's linear programs check the sets
  python3-dev python3-pybind11      # the Python package: the interpreter's headers, pybind11
  python3-numpy                     # the package's arrays
  python3-distributed               # studies on a Dask cluster
  python3-matplotlib python3-tqdm   # a study's plot and progress bar
  python3-pytest                    # the package's tests
)
jobs=$(nproc)

install_missing() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  ((${#missing[@]} == 0)) && return
  echo "run.sh: installing ${missing[*]}" >&2
  local sudo=()
  ((EUID == 0)) || sudo=(sudo)
  "${sudo[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

# build DIR [cmake options...]: configure once, then build everything in DIR
build() {
  local dir=$1
  shift
  cmake -S . -B "$dir" "$@" >/dev/null
  cmake --build "$dir" -j "$jobs" -- --no-print-directory | grep -vE '^\[ *[0-9]+%\]' || true
  test "${PIPESTATUS[0]}" -eq 0
}

install_missing
case "${1:-}" in
  test)
    build build -DCMAKE_BUILD_TYPE=Release
    ctest --test-dir build -j "$jobs" --output-on-failure
    ;;
  model)
    build build-model -DCMAKE_BUILD_TYPE=Release -DOMNICASTER_UI=OFF -DOMNICASTER_BENCHMARKS=OFF
    ctest --test-dir build-model -j "$jobs" --output-on-failure
    ;;
  sanitize)
    build build-asan -DCMAKE_BUILD_TYPE=Debug -DOMNICASTER_SANITIZE=ON -DOMNICASTER_BENCHMARKS=OFF
    # Mesa leaks a little at exit: suppressed by name in tests/lsan.supp
    LSAN_OPTIONS=suppressions=$PWD/tests/lsan.supp:print_suppressions=0 \
    ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      ctest --test-dir build-asan -j "$jobs" --output-on-failure
    ;;
  fuzz)
    seconds=${2:-60}
    cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
      -DOMNICASTER_SANITIZE=ON -DOMNICASTER_FUZZ=ON -DOMNICASTER_BENCHMARKS=OFF >/dev/null
    cmake --build build-fuzz -j "$jobs" --target fuzz_robot_file fuzz_demo_script fuzz_world_file \
      fuzz_telemetry_csv fuzz_route_file
    # new inputs go to a scratch corpus (the first directory); the shipped files and
    # tests/fuzz_seeds only seed it
    corpus=$(mktemp -d)
    trap 'rm -rf "$corpus"' EXIT
    declare -A shipped=([robot_file]=assets/robots [demo_script]=assets/demos
                        [world_file]=assets/worlds [route_file]=assets/routes)
    for name in robot_file demo_script world_file telemetry_csv route_file; do
      seeds=()
      [[ -n ${shipped[$name]:-} ]] && seeds+=("${shipped[$name]}")
      [[ -d tests/fuzz_seeds/$name ]] && seeds+=("tests/fuzz_seeds/$name")
      mkdir -p "$corpus/$name"
      build-fuzz/tests/fuzz_$name -max_total_time="$seconds" -max_len=65536 -print_final_stats=1 \
        "$corpus/$name" "${seeds[@]}" 2>&1 | tail -n 6
      test "${PIPESTATUS[0]}" -eq 0
      echo "fuzz_$name: ${seconds} s, no crash"
    done
    # study plans: a mutation loop in Python on the Release build's package
    cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
    cmake --build build -j "$jobs" --target omnicaster_python omnicaster_python_files >/dev/null
    # (a plan it finds wrong is kept in out/fuzz_study_plan/)
    PYTHONPATH=build/python /usr/bin/python3 tests/fuzz_study_plan.py "$seconds" out/fuzz_study_plan
    echo "fuzz_study_plan: ${seconds} s, no finding"
    ;;
  bench)
    build build -DCMAKE_BUILD_TYPE=Release
    mkdir -p out
    build/tests/omnicaster_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
      --benchmark_out=out/bench.json --benchmark_out_format=json
    # the figure-8 on Bullet and on MuJoCo side by side, on one core (README.md, Export)
    taskset -c 0 build/tests/omnicaster_bench_mujoco --benchmark_repetitions=5 \
      --benchmark_report_aggregates_only=true --benchmark_out=out/bench_mujoco.json \
      --benchmark_out_format=json
    /usr/bin/python3 tests/python/bench_python.py build out/bench_python.json
    ;;
  *)
    build build -DCMAKE_BUILD_TYPE=Release
    build/app/omnicaster "$@"
    ;;
esac
