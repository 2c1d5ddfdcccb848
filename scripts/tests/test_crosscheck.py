"""Each FMU alone with fmpy.simulate_fmu reproduces the closed loop."""
import xml.etree.ElementTree as ET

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
    # RelTol: the plant's default tolerance, which the closed loop ran with.
    plant_md = ET.parse(ROOT / "modelDescription" / "cogiro_plant.xml").getroot()
    tolerance = float(plant_md.find("DefaultExperiment").get("tolerance"))
    assert opt == {"StartTime": 0.0, "StopTime": 5.0, "StepSize": 0.001, "RelTol": tolerance}


@pytest.fixture(scope="module")
def fresh_refs(fmus, tmp_path_factory):
    """Cross-check files written now from the closed loop of the FMUs under test."""
    d = tmp_path_factory.mktemp("refs")
    crosscheck.make_reference(out_root=d)
    return d


@pytest.mark.parametrize("model", ["cogiro_plant", "cogiro_controller"])
def test_simulate_fmu_alone_is_exact(fresh_refs, model):
    res = crosscheck.simulate_alone(model, folder=fresh_refs / model)
    diff = crosscheck.compare(model, res, folder=fresh_refs / model)
    worst = max(diff.values())
    print(f"\n{model}: simulate_fmu alone vs closed loop, {len(diff)} outputs, max diff {worst:.3e}")
    assert worst == 0.0, f"{model}: {sorted(diff.items(), key=lambda kv: -kv[1])[:3]}"


def test_plain_simulate_fmu_lags_feedthrough_outputs(fresh_refs):
    """Without the step_finished re-sampling, fmpy records before it sets the new
    inputs: states are still exact, direct-feedthrough outputs lag one step."""
    p, c = fresh_refs / "cogiro_plant", fresh_refs / "cogiro_controller"
    res = crosscheck.simulate_alone("cogiro_plant", folder=p, fix_feedthrough=False)
    diff = crosscheck.compare("cogiro_plant", res, folder=p)
    assert max(v for k, v in diff.items() if k.startswith(("pose[", "velocity[", "cable_length["))) == 0.0
    assert max(v for k, v in diff.items() if k.startswith("tension[")) > 0.0
    res = crosscheck.simulate_alone("cogiro_controller", folder=c, fix_feedthrough=False)
    diff = crosscheck.compare("cogiro_controller", res, folder=c)
    assert max(v for k, v in diff.items() if k.startswith("torque[")) > 0.0


def test_committed_files_reproduced_by_simulate_fmu(fmus):
    """The shipped files, as a user would check them: simulate_fmu alone against the
    shipped reference. Exact when the models have not changed since `make`; a
    round-off change of the core is tolerated (pose 1e-9 m, others 1e-6 relative)."""
    for model in crosscheck.MODELS:
        res = crosscheck.simulate_alone(model)
        ref = crosscheck.fmpy_read_csv(ROOT / "fmu" / model / "ref" / f"{model}_ref.csv")
        diff = crosscheck.compare(model, res)
        for name, d in diff.items():
            tol = 1e-9 if name.startswith("pose[") else 1e-6 * max(1.0, float(np.max(np.abs(ref[name]))))
            assert d <= tol, (f"{model}: {name} differs by {d:.3e} from the shipped reference: "
                              "the model changed, run scripts/crosscheck.py make")
        print(f"\n{model}: shipped reference, max diff {max(diff.values()):.3e}")


def test_shipped_inputs_are_the_closed_loop(fresh_refs):
    """The shipped _in.csv are (to round-off) today's closed-loop signals."""
    for model in crosscheck.MODELS:
        new = crosscheck.fmpy_read_csv(fresh_refs / model / f"{model}_in.csv")
        old = crosscheck.fmpy_read_csv(ROOT / "fmu" / model / "ref" / f"{model}_in.csv")
        assert new.dtype.names == old.dtype.names and len(new) == len(old)
        for n in new.dtype.names:
            assert np.allclose(new[n], old[n], rtol=1e-6, atol=1e-9), (
                f"{model}_in.csv: {n} is out of date: run scripts/crosscheck.py make")
