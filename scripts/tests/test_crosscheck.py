"""Each FMU alone with fmpy.simulate_fmu reproduces the closed loop."""
import numpy as np
import pytest

from conftest import ROOT
import crosscheck


@pytest.mark.parametrize("model", ["cogiro_plant", "cogiro_controller"])
def test_layout(model):
    d = ROOT / "fmu" / model / "ref"
    for suffix in ("_in.csv", "_ref.csv", "_ref.opt"):
        assert (d / f"{model}{suffix}").is_file()
    opt = crosscheck.read_opt(d / f"{model}_ref.opt")
    assert opt == {"StartTime": 0.0, "StopTime": 5.0, "StepSize": 0.001, "RelTol": 1e-8}


@pytest.mark.parametrize("model", ["cogiro_plant", "cogiro_controller"])
def test_simulate_fmu_alone_is_exact(fmus, model):
    res = crosscheck.simulate_alone(model)
    diff = crosscheck.compare(model, res)
    worst = max(diff.values())
    print(f"\n{model}: simulate_fmu alone vs closed loop, {len(diff)} outputs, max diff {worst:.3e}")
    assert worst == 0.0, f"{model}: {sorted(diff.items(), key=lambda kv: -kv[1])[:3]}"


def test_plain_simulate_fmu_lags_feedthrough_outputs(fmus):
    """Without the step_finished re-sampling, fmpy records before it sets the new
    inputs: states are still exact, direct-feedthrough outputs lag one step."""
    res = crosscheck.simulate_alone("cogiro_plant", fix_feedthrough=False)
    diff = crosscheck.compare("cogiro_plant", res)
    assert max(v for k, v in diff.items() if k.startswith(("pose[", "velocity[", "cable_length["))) == 0.0
    assert max(v for k, v in diff.items() if k.startswith("tension[")) > 0.0
    res = crosscheck.simulate_alone("cogiro_controller", fix_feedthrough=False)
    diff = crosscheck.compare("cogiro_controller", res)
    assert max(v for k, v in diff.items() if k.startswith("torque[")) > 0.0


def test_reference_files_are_current(fmus, tmp_path):
    """A fresh closed loop writes the same files (else: scripts/crosscheck.py make)."""
    crosscheck.make_reference(out_root=tmp_path)
    for model in crosscheck.MODELS:
        for suffix in ("_in.csv", "_ref.csv", "_ref.opt"):
            new = (tmp_path / model / f"{model}{suffix}").read_text()
            old = (ROOT / "fmu" / model / "ref" / f"{model}{suffix}").read_text()
            assert new == old, f"{model}{suffix} is out of date: run scripts/crosscheck.py make"
