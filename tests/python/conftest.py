"""The Python package's tests (pytest, run by ctest from the README's test command). The build
tree's package is on PYTHONPATH; OMNICASTER_BIN names the command line the tests compare with."""

import json
import os
import subprocess
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "data")
ASSETS = os.path.normpath(os.path.join(HERE, "..", "..", "assets"))


@pytest.fixture(scope="session")
def cli():
    """Runs `omnicaster ARGS` and returns its standard output (fails the test on a non-zero exit)."""
    binary = os.environ.get("OMNICASTER_BIN")
    if not binary:
        pytest.fail("OMNICASTER_BIN is not set (ctest sets it to the built omnicaster)")

    def run(*args, check=True):
        p = subprocess.run([binary, *args], capture_output=True, text=True, timeout=300)
        if check and p.returncode != 0:
            pytest.fail(f"omnicaster {' '.join(args)} exited {p.returncode}: {p.stderr}")
        return p

    return run


@pytest.fixture(scope="session")
def cli_json(cli):
    return lambda *args: json.loads(cli(*args).stdout)


def python_env():
    """The environment for a Python child process: this one's, the package importable."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(p for p in sys.path if p)
    return env
