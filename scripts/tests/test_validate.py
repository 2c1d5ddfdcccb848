"""fmpy validate of both FMUs: zero problems."""
import subprocess
import sys
from pathlib import Path

from fmpy.validation import validate_fmu


def test_validate_plant(fmus):
    assert validate_fmu(str(fmus[0])) == []


def test_validate_controller(fmus):
    assert validate_fmu(str(fmus[1])) == []


def test_fmpy_validate_cli(fmus):
    fmpy = Path(sys.executable).parent / "fmpy"
    for f in fmus:
        r = subprocess.run([str(fmpy), "validate", str(f)], capture_output=True, text=True)
        assert r.returncode == 0, r.stdout + r.stderr
        assert "No problems found." in r.stdout
