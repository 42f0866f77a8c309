"""Shared fixtures: the `cohesion` command line the package is checked against.

The binary is $COHESION_BIN, else the workspace's target/release or target/debug build, else
one built here with cargo (the same library code in every profile: Rust does no fast-math, so
every build gives the same bits)."""

import csv
import io
import json
import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[3]
EXAMPLES = ROOT / "examples"


def _find_cli():
    env = os.environ.get("COHESION_BIN")
    if env:
        return Path(env)
    for profile in ("release", "debug"):
        p = ROOT / "target" / profile / "cohesion"
        if p.is_file():
            return p
    cargo = shutil.which("cargo")
    if cargo is None:
        pytest.skip("no cohesion binary and no cargo to build one")
    subprocess.run([cargo, "build", "-p", "cohesion-cli"], cwd=ROOT, check=True)
    return ROOT / "target" / "debug" / "cohesion"


class Cli:
    def __init__(self, path):
        self.path = path

    def run(self, *args, stdin=None):
        r = subprocess.run(
            [str(self.path), *map(str, args)],
            input=stdin,
            capture_output=True,
            text=True,
            cwd=ROOT,
        )
        if r.returncode != 0:
            raise AssertionError(f"cohesion {' '.join(map(str, args))} failed: {r.stderr}")
        return r.stdout

    def json(self, *args):
        return json.loads(self.run(*args, "--format", "json"))

    def csv(self, *args, stdin=None):
        """Rows of a CSV output, read with Python's strict csv reader."""
        text = self.run(*args, "--format", "csv", stdin=stdin)
        return list(csv.DictReader(io.StringIO(text), strict=True))


@pytest.fixture(scope="session")
def cli():
    return Cli(_find_cli())


@pytest.fixture(scope="session")
def examples():
    return EXAMPLES


def write_csv(path, columns, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(columns)
        for r in rows:
            w.writerow([repr(float(v)) if isinstance(v, (float, np.floating)) else str(v) for v in r])
    return path
