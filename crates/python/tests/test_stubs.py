"""The type stubs (.pyi) describe the installed package: mypy's stubtest compares every
stubbed name and signature with the runtime module."""

import subprocess
import sys

import pytest


def test_stubs_match_the_runtime_package():
    pytest.importorskip("mypy")
    r = subprocess.run(
        [sys.executable, "-m", "mypy.stubtest", "cohesion"],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, r.stdout + r.stderr
