"""The notebook-style example runs headless and says what it found."""

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]


def test_strength_vs_binder_example_runs(tmp_path):
    r = subprocess.run(
        [sys.executable, str(ROOT / "examples" / "python" / "strength_vs_binder.py")],
        capture_output=True,
        text=True,
        cwd=tmp_path,
    )
    assert r.returncode == 0, r.stderr
    assert "log-log slope of the capillary term against sqrt(C): 1.00" in r.stdout, r.stdout
    assert r.stdout.count("e+0") >= 36  # 12 rows of three strengths
