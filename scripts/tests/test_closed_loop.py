"""The fmpy closed loop (scripts/cosim_fmpy.py) against the Rust master."""
import subprocess
import sys

import numpy as np
import pytest

from conftest import ROOT, run_rust
from cosim_fmpy import ClosedLoop, read_csv, run_closed_loop


def _compare(py, rs):
    assert py.columns == rs.columns
    assert py.data.shape == rs.data.shape
    assert np.array_equal(py.time, rs.time)
    diff = np.abs(py.data - rs.data)
    pose_cols = [i for i, c in enumerate(py.columns) if c.startswith("plant.pose[")]
    return float(np.max(diff[:, pose_cols])), float(np.max(diff))


def test_case_b_tuned_10s_matches_rust(fmus, tmp_path):
    rs = read_csv(run_rust(tmp_path / "rust.csv", "b", "tuned", 10.0))
    py = run_closed_loop(*fmus, case="b", preset="tuned", step=1e-3, stop=10.0)
    pose, anything = _compare(py, rs)
    print(f"\nCase B tuned, 10 s: max |pose_py - pose_rust| = {pose:.3e} m, "
          f"max over all {len(py.columns) - 1} outputs = {anything:.3e}")
    assert pose <= 1e-9


@pytest.mark.parametrize("case,preset", [("a", "tuned"), ("a", "paper"), ("b", "paper")])
def test_cases_and_presets_match_rust(fmus, tmp_path, case, preset):
    rs = read_csv(run_rust(tmp_path / "rust.csv", case, preset, 1.0))
    py = run_closed_loop(*fmus, case=case, preset=preset, stop=1.0)
    pose, anything = _compare(py, rs)
    print(f"\nCase {case.upper()} {preset}, 1 s: max pose diff {pose:.3e} m, all {anything:.3e}")
    assert pose <= 1e-9


def test_case_a_has_no_payload(fmus):
    res = run_closed_loop(*fmus, case="a", preset="tuned", stop=0.2)
    assert np.all(res["plant.payload_attached"] == 0)


def test_reset_reuse_is_repeatable(fmus):
    with ClosedLoop(*fmus) as loop:
        r1 = loop.run(case="b", preset="tuned", stop=0.5)
        r2 = loop.run(case="a", preset="paper", stop=0.5)
        r3 = loop.run(case="b", preset="tuned", stop=0.5)
    assert np.array_equal(r1.data, r3.data)
    assert not np.array_equal(r1.data, r2.data)


def test_odd_stop_lands_on_stop(fmus):
    res = run_closed_loop(*fmus, stop=0.0105, step=1e-3)
    assert len(res.time) == 12 and res.time[-1] == 0.0105


def test_cli(fmus, tmp_path):
    out = tmp_path / "o.csv"
    r = subprocess.run([sys.executable, str(ROOT / "scripts" / "cosim_fmpy.py"), "case-a",
                        "--preset", "paper", "--stop", "0.5", "--csv", str(out)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "real time" in r.stderr and "wall" in r.stderr
    res = read_csv(out)
    assert res.data.shape == (501, 137)
