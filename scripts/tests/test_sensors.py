"""The sensors FMU between plant and controller: fmpy validate clean; with
every effect off the three-FMU loop gives the two-FMU loop's numbers bit for
bit; with the effects on, the fmpy and the Rust masters agree to the last bit."""
import subprocess

import numpy as np
from fmpy.validation import validate_fmu

from conftest import CONTROLLER, PLANT, ROOT

SENSORS = ROOT / "build" / "fmus" / "cogiro_sensors.fmu"
CONNECTIONS = ROOT / "master" / "connections" / "cogiro-sensors.txt"
#: Encoder 2^18 counts/rev, 0.1 mm / 1 mrad pose noise, 1 mm/s rate noise, 1-step delay.
EFFECTS = {"counts_per_revolution": 1 << 18, "noise_seed": 3, "delay_steps": 1,
           "pose_noise": [1e-4, 1e-4, 1e-4, 1e-3, 1e-3, 1e-3],
           "velocity_noise": [1e-3, 1e-3, 1e-3, 1e-2, 1e-2, 1e-2]}
RECORD = ["plant.pose", "plant.tension", "controller.torque", "controller.tracking_error"]


def test_validate_sensors(fmus):
    assert SENSORS.exists(), "run scripts/setup.sh"
    assert validate_fmu(str(SENSORS)) == []


def _fmpy(sensors, stop, params=None):
    from cosim_fmpy import run_closed_loop

    return run_closed_loop(PLANT, CONTROLLER, case="b", preset="tuned", stop=stop,
                           record=RECORD, sensors_params=params,
                           **({"sensors_fmu": SENSORS} if sensors else {}))


def test_sensors_off_is_the_two_fmu_loop_bit_for_bit(fmus):
    two, three = _fmpy(False, 2.0), _fmpy(True, 2.0)
    assert two.columns == three.columns
    assert np.array_equal(two.data.view(np.uint64), three.data.view(np.uint64))


def test_sensors_on_changes_the_run_and_the_masters_agree(fmus, tmp_path):
    stop = 2.0
    res = _fmpy(True, stop, EFFECTS)
    off = _fmpy(True, stop)
    assert not np.array_equal(res.data, off.data), "the effects change nothing"
    out = tmp_path / "rust.csv"
    cmd = ["cargo", "run", "-q", "--release", "-p", "cogiro-cosim", "--bin", "cosim", "--", "run",
           "--fmu", f"plant={PLANT}", "--fmu", f"sensors={SENSORS}",
           "--fmu", f"controller={CONTROLLER}", "--connections", str(CONNECTIONS),
           "--preset", f"controller={ROOT / 'presets' / 'tuned.txt'}",
           "--stop", repr(stop), "--csv", str(out), "-q", "--no-fmu-logging"]
    for k, v in EFFECTS.items():
        for i, x in enumerate(v if isinstance(v, list) else [v]):
            name = f"{k}[{i + 1}]" if isinstance(v, list) else k
            cmd += ["--set", f"sensors.{name}={x!r}"]
    for r in RECORD:
        cmd += ["--record", r]
    r = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=1800)
    assert r.returncode == 0, r.stderr[-3000:]
    from cosim_fmpy import read_csv

    rust = read_csv(out)
    assert rust.columns == res.columns
    assert np.array_equal(rust.data.view(np.uint64), res.data.view(np.uint64))
