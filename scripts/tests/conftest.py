"""Shared fixtures: the FMUs (built by scripts/setup.sh) and the Rust master."""
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

SCRIPTS = Path(__file__).resolve().parent.parent
ROOT = SCRIPTS.parent
sys.path.insert(0, str(SCRIPTS))

PLANT = ROOT / "build" / "fmus" / "cogiro_plant.fmu"
CONTROLLER = ROOT / "build" / "fmus" / "cogiro_controller.fmu"


@pytest.fixture(scope="session")
def fmus():
    missing = [str(p) for p in (PLANT, CONTROLLER) if not p.exists()]
    if missing:
        pytest.fail(f"FMUs not built ({', '.join(missing)}): run scripts/setup.sh")
    return PLANT, CONTROLLER


def run_rust(out_csv, case, preset, stop, step=1e-3, coupling="gauss-seidel", sets=()):
    """The Rust master (cosim run) on the same FMUs; returns its CSV path.
    ``coupling``: passed as ``--coupling`` unless the default (gauss-seidel);
    ``sets``: extra ``--set INSTANCE.VAR=VALUE`` start values."""
    if shutil.which("cargo") is None:
        pytest.fail("cargo not found: the Rust master is needed for the agreement test")
    cmd = ["cargo", "run", "-q", "--release", "-p", "cogiro-cosim", "--bin", "cosim", "--",
           "run", "--plant", str(PLANT), "--controller", str(CONTROLLER),
           "--preset-controller", str(ROOT / "presets" / f"{preset}.txt"),
           "--step", repr(step), "--stop", repr(stop), "--csv", str(out_csv), "-q",
           "--no-fmu-logging"]
    if case == "a":
        cmd += ["--set", "plant.payload_enabled=false"]
    if coupling != "gauss-seidel":
        cmd += ["--coupling", coupling]
    for s in sets:
        cmd += ["--set", s]
    r = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=1800)
    assert r.returncode == 0, f"cosim failed:\n{r.stderr[-3000:]}"
    return out_csv


@pytest.fixture(scope="session")
def short_case_b(fmus, tmp_path_factory):
    """3 s of Case B (tuned) from the fmpy master, as a CSV."""
    from cosim_fmpy import run_closed_loop

    res = run_closed_loop(*fmus, case="b", preset="tuned", stop=3.0)
    p = tmp_path_factory.mktemp("short") / "case-b-tuned.csv"
    res.save_csv(p)
    return p


def _under_ci():
    """CI=true (as .ci/run and the fresh-clone check set it), the same test as
    fmu_packager::under_ci: anything but empty, 0 or false."""
    return os.environ.get("CI", "").strip() not in ("", "0", "false")


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    """Under CI nothing skips: a skipped test (a missing prerequisite) is a
    failure, with its reason. Elsewhere it stays a skip, which ``pytest -rs``
    (scripts/test.sh) lists with the reason."""
    outcome = yield
    report = outcome.get_result()
    if report.skipped and _under_ci() and not hasattr(report, "wasxfail"):
        reason = report.longrepr[2] if isinstance(report.longrepr, tuple) else str(report.longrepr)
        report.outcome = "failed"
        report.longrepr = f"skipped under CI, which allows no skip: {reason}"
