"""The fmpy closed loop (scripts/cosim_fmpy.py) against the Rust master."""
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from conftest import ROOT, run_rust
import cosim_fmpy
from cosim_fmpy import RECORDED, SUMMARY_INPUTS, ClosedLoop, read_csv, run_closed_loop



# Every output of both FMUs, from their modelDescriptions.
_OUTPUTS = sum((ROOT / "modelDescription" / f"{m}.xml").read_text().count('causality="output"')
               for m in ("cogiro_plant", "cogiro_controller"))

def _differences(py, rs):
    """Compare two runs value by value, as bit patterns (NaN = NaN, -0.0 != 0.0):
    the same columns, rows and times, and the number of other values that differ,
    the largest |difference| and the columns where they are."""
    assert py.columns == rs.columns
    assert py.data.shape == rs.data.shape
    assert np.array_equal(py.time, rs.time)
    differ = py.data.view(np.uint64) != rs.data.view(np.uint64)
    largest = float(np.max(np.abs(py.data - rs.data), initial=0.0, where=differ))
    where = [c for c, d in zip(py.columns, differ.any(axis=0)) if d]
    return int(differ.sum()), largest, where


def _assert_bit_identical(what, py, rs):
    """Every recorded output (all outputs of both FMUs) at every point, equal to the bit."""
    n, largest, where = _differences(py, rs)
    values = py.data.size - len(py.time)
    print(f"\n{what}: {len(py.time)} points x {len(py.columns) - 1} outputs, "
          f"{n} of {values} values differ from the Rust master's")
    assert len(py.columns) - 1 == _OUTPUTS  # every output of both FMUs
    assert n == 0, f"{what}: {n} values differ (up to {largest:.3e}) in {where[:10]}"


def test_case_b_tuned_10s_matches_rust(fmus, tmp_path):
    rs = read_csv(run_rust(tmp_path / "rust.csv", "b", "tuned", 10.0))
    py = run_closed_loop(*fmus, case="b", preset="tuned", step=1e-3, stop=10.0)
    assert len(py.time) == 10_001
    _assert_bit_identical("Case B tuned, 10 s", py, rs)


@pytest.mark.parametrize("case,preset", [("a", "tuned"), ("a", "paper"), ("b", "paper")])
def test_cases_and_presets_match_rust(fmus, tmp_path, case, preset):
    rs = read_csv(run_rust(tmp_path / "rust.csv", case, preset, 1.0))
    py = run_closed_loop(*fmus, case=case, preset=preset, stop=1.0)
    assert len(py.time) == 1_001
    _assert_bit_identical(f"Case {case.upper()} {preset}, 1 s", py, rs)


def test_encoder_feedback_matches_rust(fmus, tmp_path):
    """feedback = 1: both masters take master/connections/cogiro-encoders.txt
    (the controller reads the encoders, not the pose) and agree to the bit."""
    rs = read_csv(run_rust(tmp_path / "rust.csv", "b", "tuned", 2.0,
                           sets=["controller.feedback=1"]))
    py = run_closed_loop(*fmus, case="b", preset="tuned", stop=2.0,
                         controller_params={"feedback": 1})
    _assert_bit_identical("Case B tuned, encoder feedback, 2 s", py, rs)


def test_a_changed_value_is_told_apart(fmus, tmp_path):
    """The comparison sees a change in the last bit of one value of one column."""
    rs = read_csv(run_rust(tmp_path / "rust.csv", "a", "tuned", 0.05))
    py = run_closed_loop(*fmus, case="a", preset="tuned", stop=0.05)
    assert _differences(py, rs)[0] == 0
    j = py.columns.index("controller.chi_hat[20]")
    py.data[17, j] = np.nextafter(py.data[17, j], np.inf)
    n, largest, where = _differences(py, rs)
    assert (n, where) == (1, ["controller.chi_hat[20]"])
    assert 0 < largest <= np.spacing(py.data[17, j])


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
    # Default: what cosim case-a records (RECORDED, every 10th point).
    out = tmp_path / "o.csv"
    r = subprocess.run([sys.executable, str(ROOT / "scripts" / "cosim_fmpy.py"), "case-a",
                        "--preset", "paper", "--stop", "0.5", "--csv", str(out)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "real time" in r.stderr and "wall" in r.stderr and "max position error" in r.stderr
    res = read_csv(out)
    assert res.data.shape == (51, 101)
    assert np.allclose(res.time, np.arange(51) * 0.01, rtol=0, atol=1e-12)
    # Every output at every point.
    r = subprocess.run([sys.executable, str(ROOT / "scripts" / "cosim_fmpy.py"), "case-a",
                        "--preset", "paper", "--stop", "0.5", "--csv", str(out),
                        "--csv-every", "1", "--all-outputs"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    full = read_csv(out)
    assert full.data.shape == (501, 1 + _OUTPUTS)
    # The default rows are every 10th row of the full run, RECORDED columns.
    cols = [full.columns.index(c) for c in res.columns]
    assert np.array_equal(full.data[::10][:, cols], res.data)


def test_monitor_and_record_selection(fmus):
    res = run_closed_loop(*fmus, case="b", preset="tuned", stop=0.05, record=RECORDED,
                          record_every=7, monitor=SUMMARY_INPUTS)
    full = run_closed_loop(*fmus, case="b", preset="tuned", stop=0.05)
    assert res.monitor.shape == (51, 16)
    assert res.monitor_columns[0] == "controller.tracking_error[1]"
    assert res.monitor_columns[-1] == "plant.slack_cables"
    # The monitored series is every point of the same variables of a full run.
    cols = [full.columns.index(c) for c in res.monitor_columns]
    assert np.array_equal(res.monitor, full.data[:, cols])
    assert np.any(res.monitor[:, 6] != res.monitor[0, 6])  # tensions move
    # Rows: t0, every 7th point, the last one.
    assert len(res.time) == 1 + 7 + 1 and res.time[-1] == full.time[-1]
    cols = [full.columns.index(c) for c in res.columns]
    assert np.array_equal(res.data, full.data[[0, 7, 14, 21, 28, 35, 42, 49, 50]][:, cols])


def _spy_on_close(monkeypatch, fail_for=()):
    """Record which members close (their unzip folder too); fail for names in ``fail_for``."""
    closed = []
    original = cosim_fmpy._Member.close

    def close(self):
        closed.append((self.name, self.unzipdir))
        original(self)
        if self.name in fail_for:
            raise RuntimeError(f"{self.name}: freeInstance failed")

    monkeypatch.setattr(cosim_fmpy._Member, "close", close)
    return closed


def test_a_controller_that_cannot_load_frees_the_plant(fmus, tmp_path, monkeypatch):
    closed = _spy_on_close(monkeypatch)
    with pytest.raises(Exception):
        ClosedLoop(fmus[0], tmp_path / "missing.fmu")
    assert [name for name, _ in closed] == ["plant"]
    assert not any(Path(d).exists() for _, d in closed)


def test_close_frees_every_member_and_raises_the_first_failure(fmus, monkeypatch):
    closed = _spy_on_close(monkeypatch, fail_for=("plant",))
    loop = ClosedLoop(*fmus)
    with pytest.raises(RuntimeError, match="plant: freeInstance failed"):
        loop.close()
    assert [name for name, _ in closed] == ["plant", "controller"]
    assert not any(Path(d).exists() for _, d in closed)


def test_jacobi_starts_as_gauss_seidel_then_lags(fmus):
    """Both couplings start from the same initialization (same row at t0, and the
    plant's first step gets the same torque: same pose at t1); from then on the
    Jacobi plant gets torques computed one step late. The agreement with libcosim
    and ecos is test_cross_masters.py's."""
    with ClosedLoop(*fmus) as loop:
        gs = loop.run(case="b", preset="tuned", stop=0.05, record=["plant.pose", "controller.torque"])
        jac = loop.run(case="b", preset="tuned", stop=0.05, record=["plant.pose", "controller.torque"],
                       coupling="jacobi")
        with pytest.raises(ValueError, match="'seidel'"):
            loop.run(stop=0.01, coupling="seidel")
    assert np.array_equal(gs.data[0], jac.data[0])  # the row at t0, torque included
    assert np.array_equal(gs.data[1, :7], jac.data[1, :7])  # the pose at t1
    assert not np.array_equal(gs.data[2], jac.data[2])


def test_jacobi_matches_rust_bit_for_bit(fmus, tmp_path):
    """Both masters implement the same Jacobi scheme (master/README.md, "Coupling"):
    every recorded output equal to the last bit over 10 s of Case B, not just close."""
    rs = read_csv(run_rust(tmp_path / "rust.csv", "b", "tuned", 10.0, coupling="jacobi"))
    py = run_closed_loop(*fmus, case="b", preset="tuned", step=1e-3, stop=10.0,
                         coupling="jacobi")
    _assert_bit_identical("Case B tuned, Jacobi, 10 s", py, rs)


@pytest.mark.parametrize("preset", ["ntsm-frozen", "computed-torque", "sliding-mode", "elastic",
                                    "ntsm-elastic-frozen", "sliding-mode-elastic"])
@pytest.mark.parametrize("case", ["a", "b"])
def test_baseline_controllers_run_to_the_end_as_in_rust(fmus, tmp_path, case, preset):
    """Each baseline of docs/controllers.md runs the whole case through the fmpy
    master with its documented preset, and gives the Rust master's results: the
    same number of points, the same final pose and torques to the bit, and the
    same max position error (computed here from every point, |p - p_d|)."""
    file = ROOT / "presets" / f"{preset}.txt"
    py = run_closed_loop(*fmus, case=case, preset=file,
                         record=["plant.pose", "controller.pose_desired", "controller.torque"])
    out = tmp_path / "rust"
    r = subprocess.run(["cargo", "run", "-q", "--release", "-p", "cogiro-cosim", "--bin", "cosim",
                        "--", f"case-{case}", "--preset", str(file), "--out", str(out),
                        "--csv-every", "1000000000", "-q", "--no-fmu-logging"],
                       cwd=ROOT, capture_output=True, text=True, timeout=1800)
    assert r.returncode == 0, r.stderr[-3000:]
    summary = json.loads(next(out.glob("*-summary.json")).read_text())
    rs = read_csv(next(out.glob("*.csv")))
    assert len(py.time) == summary["points"]
    assert py.time[-1] == rs.time[-1] == summary["stop"]
    for name in [f"plant.pose[{i}]" for i in range(1, 7)] + [f"controller.torque[{i}]" for i in range(1, 9)]:
        assert py[name][-1] == rs[name][-1], f"{preset}, Case {case.upper()}: final {name} differs"
    p = np.column_stack([py[f"plant.pose[{i}]"] for i in range(1, 4)])
    d = np.column_stack([py[f"controller.pose_desired[{i}]"] for i in range(1, 4)])
    max_error_mm = float(np.max(np.sqrt(np.sum((p - d) ** 2, axis=1)))) * 1e3
    assert max_error_mm == pytest.approx(summary["max_position_error_mm"], rel=1e-12, abs=0)
