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


def test_the_realistic_scenario_runs_alike_through_both_masters(fmus, tmp_path):
    """presets/realistic.txt (elastic cables, encoder feedback with the stretch
    compensation, the sensors FMU) with the gains for elastic cables, from the
    same preset files on both command lines: the fmpy master's --scenario puts
    the sensors FMU into the loop as cosim's does, and the recorded rows agree
    to the last bit over 3 s."""
    import sys

    from cosim_fmpy import read_csv

    scenario = ROOT / "presets" / "realistic.txt"
    preset = ROOT / "presets" / "elastic.txt"
    common = ["case-b", "--preset", str(preset), "--scenario", str(scenario), "--stop", "3",
              "--csv-every", "1", "-q"]
    py_csv = tmp_path / "fmpy.csv"
    r = subprocess.run([sys.executable, str(ROOT / "scripts" / "cosim_fmpy.py"), *common,
                        "--csv", str(py_csv)], cwd=ROOT, capture_output=True, text=True,
                       timeout=1800)
    assert r.returncode == 0, r.stderr[-3000:]
    out = tmp_path / "rust"
    r = subprocess.run(["cargo", "run", "-q", "--release", "-p", "cogiro-cosim", "--bin", "cosim",
                        "--", *common, "--out", str(out), "--no-fmu-logging"],
                       cwd=ROOT, capture_output=True, text=True, timeout=1800)
    assert r.returncode == 0, r.stderr[-3000:]
    py, rust = read_csv(py_csv), read_csv(out / "case-b-elastic.csv")
    assert py.columns == rust.columns
    assert len(py.time) == 3001
    assert np.array_equal(py.data.view(np.uint64), rust.data.view(np.uint64))
    # The loop ran on the realistic plant: the controller's tracking error is
    # that of its estimate from the (noisy, delayed) encoders of stretching
    # cables, not the true pose's error (with pose feedback they are equal).
    true_error = py["plant.pose[3]"] - py["controller.pose_desired[3]"]
    seen = py["controller.tracking_error[3]"]
    assert np.max(np.abs(np.abs(seen) - np.abs(true_error))) > 1e-6


def test_a_bad_scenario_line_is_refused_by_its_line(tmp_path):
    """The fmpy master refuses what cosim's ScenarioPreset refuses: a line
    without an instance and an unknown instance, naming the file's line."""
    import pytest

    from cosim_fmpy import load_scenario

    for text, words in (("plant.cable_model = 1\nfeedback = 1\n", ":2: 'feedback' does not name"),
                        ("# c\nrobot.EA = 1e6\n", ":2: unknown instance 'robot'")):
        f = tmp_path / "s.txt"
        f.write_text(text)
        with pytest.raises(ValueError, match=words):
            load_scenario(f)
    f.write_text("plant.EA = 1e6\nsensors.delay_steps = 2  # two steps\n")
    assert load_scenario(f) == {"plant": {"EA": 1e6}, "controller": {}, "sensors": {"delay_steps": 2.0}}
