# pytest fixtures of the Python module's tests: the built mrsc command (MRSC_BINARY, set by ctest) and
# the source tree, so that the module's results can be compared with the command's --json.
import json
import os
import subprocess

import pytest

SOURCE_DIR = os.environ.get("MRSC_SOURCE_DIR", os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
BINARY = os.environ.get("MRSC_BINARY", os.path.join(SOURCE_DIR, "build", "bin", "mrsc"))


def run_cli(*args, check_code=True, timeout=120):
    """`mrsc ARGS --json` parsed; the exit code must be 0 or 1 (a finding) unless check_code is False."""
    p = subprocess.run([BINARY, *args, "--json"], capture_output=True, text=True, timeout=timeout)
    if check_code:
        assert p.returncode in (0, 1), p.stderr
    return p.returncode, json.loads(p.stdout)


@pytest.fixture
def cli():
    return run_cli


@pytest.fixture
def source_dir():
    return SOURCE_DIR
