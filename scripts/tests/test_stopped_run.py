"""A run that an FMU stops keeps the rows recorded until then, as in the Rust
master (``Error::Stopped``; master/tests/scenarios.rs, a_stopped_run_keeps_its_rows)."""
import subprocess
import sys

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from conftest import ROOT
from cosim_fmpy import RECORDED, SUMMARY_INPUTS, ClosedLoop, RunStopped, read_csv, run_closed_loop

# The Rust test's run: Case A, tuned, stop 3 s, every 10th point recorded, and
# a 100 kN downward push that drives the platform out of its workspace. The
# plant's fmi2DoStep from t = 0.522 s returns fmi2Discard (the Rust master
# stops there too with these FMUs: `cosim case-a` gives the same time and rows).
PUSH = {"wrench_disturbance[3]": -1e5}
STOPPED_AT = 0.522
RUN = dict(case="a", preset="tuned", stop=3.0, record=RECORDED, record_every=10,
           monitor=SUMMARY_INPUTS)


def test_stopped_run_keeps_its_rows(fmus):
    with ClosedLoop(*fmus) as loop:
        with pytest.raises(RunStopped) as caught:
            loop.run(plant_params=PUSH, **RUN)
        stop = caught.value
        assert (stop.instance, stop.call, stop.status) == ("plant", "fmi2DoStep", 2)
        assert str(stop) == "plant: fmi2DoStep returned fmi2Discard at t = 0.522"
        assert isinstance(stop.__cause__, FMICallException)
        assert stop.time == pytest.approx(STOPPED_AT, rel=0, abs=1e-12)
        res = stop.result
        # Every 10th point from t = 0 up to the last one before the failure.
        assert len(res.data) == int(np.floor(stop.time / 0.01)) + 1 == 53
        assert res.time[0] == 0.0
        assert res.time[-1] <= stop.time and stop.time - res.time[-1] < 0.01
        assert np.allclose(np.diff(res.time), 0.01, rtol=0, atol=1e-12)
        # The monitored series: every point up to the one the failed step starts from.
        assert res.monitor.shape == (523, 16)
        assert res.info["steps"] == 522
        # The rows show the fall: the platform ended lower than it started.
        z = res["plant.pose[3]"]
        assert z[-1] < z[0] - 0.01
        # The instances are usable again: the next run is that of a fresh pair.
        again = loop.run(case="a", preset="tuned", stop=0.05)
    assert np.array_equal(again.data, run_closed_loop(*fmus, case="a", preset="tuned",
                                                      stop=0.05).data)


def test_a_failed_get_during_the_exchange_stops_the_run(fmus):
    def fail_controller_reads(k, t, loop):
        # From the point after k = 25 on, the controller refuses every
        # fmi2GetReal (as it does for implausible inputs): fmpy raises.
        if k == 25:
            def refuse(*args):
                raise FMICallException("fmi2GetReal", 3)
            loop.controller.fmu.fmi2GetReal = refuse

    with ClosedLoop(*fmus) as loop:
        with pytest.raises(RunStopped) as caught:
            loop.run(observer=fail_controller_reads, **RUN)
        stop = caught.value
        assert (stop.instance, stop.call, stop.status) == ("controller", "fmi2GetReal", 3)
        assert str(stop) == f"controller: fmi2GetReal returned fmi2Error at t = {stop.time}"
        assert isinstance(stop.__cause__, FMICallException)
        assert stop.time == pytest.approx(0.026, rel=0, abs=1e-12)
        # Rows at points 0, 10, 20; both FMUs made step 26, whose exchange failed.
        assert np.allclose(stop.result.time, [0.0, 0.01, 0.02], rtol=0, atol=1e-12)
        assert stop.result.monitor.shape == (26, 16)
        assert stop.result.info["steps"] == 26
        del loop.controller.fmu.fmi2GetReal  # fmpy's own again
        assert len(loop.run(case="a", preset="tuned", stop=0.05).data) == 51


def test_cli_writes_the_partial_csv(fmus, tmp_path):
    out = tmp_path / "pushed.csv"
    cmd = [sys.executable, str(ROOT / "scripts" / "cosim_fmpy.py"), "case-a", "--stop", "3",
           "--set", "plant.wrench_disturbance[3]=-1e5"]
    r = subprocess.run(cmd + ["--csv", str(out)], capture_output=True, text=True, cwd=tmp_path)
    assert r.returncode == 1, r.stderr
    assert (f"the run stopped at t = 0.522 s: wrote the 53 rows recorded until then to {out}"
            in r.stderr)
    assert "error: plant: fmi2DoStep returned fmi2Discard at t = 0.522" in r.stderr
    # The file holds exactly the rows of the stopped run.
    with pytest.raises(RunStopped) as caught:
        run_closed_loop(*fmus, plant_params=PUSH, **RUN)
    written = read_csv(out)
    assert written.columns == caught.value.result.columns
    assert np.array_equal(written.data, caught.value.result.data)
    # Without --csv the CLI writes no file, stopped or not, and says so.
    r = subprocess.run(cmd, capture_output=True, text=True, cwd=tmp_path)
    assert r.returncode == 1, r.stderr
    assert "the run stopped at t = 0.522 s after 53 recorded rows (no --csv: not written)" \
        in r.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["pushed.csv"]
