"""The public contract's own conformance check, run against the installed command."""

import shutil
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent


def test_conformance_script_passes():
    exe = shutil.which("tcar-asp")
    assert exe, "tcar-asp is not on PATH: install the package first (see README)"
    p = subprocess.run([sys.executable, str(HERE / "conformance.py"), exe],
                       capture_output=True, text=True, timeout=900)
    assert p.returncode == 0, p.stdout + p.stderr
    assert "all checks hold" in p.stdout
