"""Each FMU alone with fmpy.simulate_fmu: it reproduces the closed loop exactly,
and the small shipped reference results within their stated tolerance."""
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from conftest import ROOT
import crosscheck


#: Every shipped reference (crosscheck.MODELS).
REFERENCES = list(crosscheck.MODELS)


@pytest.mark.parametrize("model", REFERENCES)
def test_layout(model):
    d = crosscheck.ref_dir(model)
    for suffix in ("_in.csv", "_ref.csv", "_ref.opt"):
        assert (d / f"{model}{suffix}").is_file()
    opt = crosscheck.read_opt(d / f"{model}_ref.opt")
    # RelTol: the plant's default tolerance, which it runs with.
    plant_md = ET.parse(ROOT / "modelDescription" / "cogiro_plant.xml").getroot()
    tolerance = float(plant_md.find("DefaultExperiment").get("tolerance"))
    assert opt == {"StartTime": 0.0, "StopTime": crosscheck.REF_STOP, "StepSize": 0.001,
                   "RelTol": tolerance}
    # small: a few input rows, outputs every 10 ms
    ref = crosscheck.fmpy_read_csv(d / f"{model}_ref.csv")
    assert len(crosscheck.fmpy_read_csv(d / f"{model}_in.csv")) == len(crosscheck.INPUTS[model])
    assert len(ref) == round(crosscheck.REF_STOP / 0.01) + 1
    assert not set(crosscheck.NOT_REFERENCED) & set(ref.dtype.names)


@pytest.fixture(scope="module")
def closed_loop_refs(fmus, tmp_path_factory):
    """Cross-check files written now from the closed loop of the FMUs under test."""
    d = tmp_path_factory.mktemp("refs")
    crosscheck.closed_loop_reference(d)
    return d


@pytest.mark.parametrize("model", crosscheck.CLOSED_LOOP_MODELS)
def test_simulate_fmu_alone_reproduces_the_closed_loop(closed_loop_refs, model):
    res = crosscheck.simulate_alone(model, folder=closed_loop_refs / model)
    diff = crosscheck.compare(model, res, folder=closed_loop_refs / model)
    worst = max(diff.values())
    print(f"\n{model}: simulate_fmu alone vs closed loop, {len(diff)} outputs, max diff {worst:.3e}")
    assert worst == 0.0, f"{model}: {sorted(diff.items(), key=lambda kv: -kv[1])[:3]}"


def test_plain_simulate_fmu_lags_feedthrough_outputs(closed_loop_refs):
    """Without the step_finished re-sampling, fmpy records before it sets the new
    inputs: states are still exact, direct-feedthrough outputs lag one step."""
    p, c = closed_loop_refs / "cogiro_plant", closed_loop_refs / "cogiro_controller"
    res = crosscheck.simulate_alone("cogiro_plant", folder=p, fix_feedthrough=False)
    diff = crosscheck.compare("cogiro_plant", res, folder=p)
    assert max(v for k, v in diff.items() if k.startswith(("pose[", "velocity[", "cable_length["))) == 0.0
    assert max(v for k, v in diff.items() if k.startswith("tension[")) > 0.0
    res = crosscheck.simulate_alone("cogiro_controller", folder=c, fix_feedthrough=False)
    diff = crosscheck.compare("cogiro_controller", res, folder=c)
    assert max(v for k, v in diff.items() if k.startswith("torque[")) > 0.0


@pytest.mark.parametrize("model", REFERENCES)
def test_shipped_inputs_are_the_chosen_rows(model):
    """The shipped _in.csv holds crosscheck.INPUTS, nothing generated."""
    from fmpy import read_model_description

    names, rows = crosscheck.input_rows(model, read_model_description(
        str(crosscheck.MODELS[model]["fmu"])))
    shipped = crosscheck.fmpy_read_csv(crosscheck.ref_dir(model) / f"{model}_in.csv")
    assert list(shipped.dtype.names) == names
    assert np.array_equal(np.column_stack([shipped[n] for n in names]), rows)


@pytest.mark.parametrize("model", REFERENCES)
def test_shipped_references_reproduced(fmus, model):
    """As a user would check them: simulate_fmu alone against the shipped
    reference, within crosscheck.RTOL/ATOL (else: the behaviour changed; if on
    purpose, scripts/crosscheck.py make)."""
    res = crosscheck.simulate_alone(model)
    bad = crosscheck.within_tolerance(model, res)
    worst = max(crosscheck.compare(model, res).values())
    print(f"\n{model}: shipped reference, max diff {worst:.3e}")
    assert not bad, (f"{model} no longer reproduces its reference "
                     f"{sorted(bad.items(), key=lambda kv: -kv[1][0])[:3]}: if the behaviour "
                     "changed on purpose, run scripts/crosscheck.py make")


@pytest.mark.parametrize("model, name", [
    ("cogiro_plant", "chi_p[10]"),  # the platform's mass
    ("cogiro_controller", "K1[1]"),  # one gain
    ("cogiro_sensors", "winch_angle_noise[1]"),  # one channel's noise
    ("cogiro_plant_elastic", "EA[1]"),  # one cable's stiffness
    ("cogiro_plant_sagging", "cable_linear_mass[1]"),  # one cable's weight
])
def test_a_change_of_behaviour_is_caught(fmus, model, name):
    """A parameter 1 % off its default is a change of behaviour: caught."""
    from fmpy import read_model_description

    md = read_model_description(str(crosscheck.MODELS[model]["fmu"]))
    default = crosscheck.model_start_values(model, md).get(
        name, float(next(v.start for v in md.modelVariables if v.name == name)))
    res = crosscheck.simulate_alone(model, start_values={name: default * 1.01})
    bad = crosscheck.within_tolerance(model, res)
    assert bad, f"{model}: {name} 1 % off passes the reference check"


def test_a_roundoff_change_passes(fmus, tmp_path):
    """Inputs moved by 1e-15 relative (round-off size) stay within the tolerance."""
    import shutil

    model = "cogiro_plant"
    d = tmp_path / model
    shutil.copytree(ROOT / "fmu" / model / "ref", d)
    names, rows = crosscheck.input_rows(model, crosscheck.read_model_description(
        str(crosscheck.MODELS[model]["fmu"])))
    rows[:, 1:] *= 1 + 1e-15
    crosscheck._write(d / f"{model}_in.csv", names, rows)
    res = crosscheck.simulate_alone(model, folder=d)
    assert max(crosscheck.compare(model, res, folder=d).values()) > 0.0  # it did change
    assert not crosscheck.within_tolerance(model, res, folder=d)


def test_the_sensors_reference_measures_as_presets_sensors_says():
    """The sensors' reference against its inputs, by hand: presets/sensors.txt
    (2^18 counts/rev to the count below, 2e-5 rad of noise on the angle, one
    step of delay). Each measured angle is a whole count, within the noise
    (5 sigma) and one count of the true angle one step before; with the
    reference rows every 10 ms the true angle is the shipped input's linear
    interpolation."""
    model = "cogiro_sensors"
    d = crosscheck.ref_dir(model)
    preset = crosscheck.load_preset(crosscheck.MODELS[model]["start"])
    assert (preset["counts_per_revolution"], preset["quantisation"], preset["delay_steps"]) == (
        262144, 0, 1)
    ref = crosscheck.fmpy_read_csv(d / f"{model}_ref.csv")
    inputs = crosscheck.fmpy_read_csv(d / f"{model}_in.csv")
    count = 2 * np.pi / preset["counts_per_revolution"]
    sigma = preset["winch_angle_noise"]
    step = crosscheck.REF_STEP
    for i in range(1, 9):
        measured = ref[f"measured_winch_angle[{i}]"]
        counts = measured / count
        assert np.all(np.abs(counts - np.round(counts)) < 1e-6), f"winch {i}: not whole counts"
        # One step late: the first point holds the first measurement.
        t = np.maximum(ref["time"] - step, 0.0)
        truth = np.interp(t, inputs["time"], inputs[f"winch_angle[{i}]"])
        err = measured - truth
        assert np.all(err <= 5 * sigma) and np.all(err >= -count - 5 * sigma), (
            f"winch {i}: error {err.min():.3g} .. {err.max():.3g} rad")
        assert np.ptp(counts) > 400, f"winch {i}: the angle hardly moves"


@pytest.mark.parametrize("model, stretched, sagging", [
    ("cogiro_plant", False, False),
    ("cogiro_plant_elastic", True, False),
    ("cogiro_plant_sagging", True, True),
])
def test_the_plant_references_have_their_cable_model(model, stretched, sagging):
    """The rigid reference's cables neither stretch nor sag, the elastic ones
    stretch (by t L0 / EA: some mm at hundreds of N), the sagging ones sag too."""
    ref = crosscheck.fmpy_read_csv(crosscheck.ref_dir(model) / f"{model}_ref.csv")
    for i in range(1, 9):
        stretch, sag = ref[f"cable_stretch[{i}]"], ref[f"cable_sag[{i}]"]
        assert np.all(stretch > 0) == stretched and np.all(stretch == 0) != stretched, model
        assert np.all(sag > 0) == sagging and np.all(sag == 0) != sagging, model
