"""Other FMI masters run our two FMUs: libcosim (libcosimpy) and ecos (ecospy),
each joining them by its API and by our SSP, for 20 s of Case B with the tuned
preset. Both are Jacobi masters (step every FMU, then exchange), so they are
compared with our fmpy master's ``coupling="jacobi"``: the platform pose agrees
to TOLERANCE at every communication point (what is left is their time
arithmetic: libcosim counts integer nanoseconds, ecos accumulates t += h). Our
Gauss-Seidel run differs from them by far more, so the comparison tells the
schemes apart. fmpy's own ``simulate_ssp`` runs the SSP too (5 s).

Prerequisites: ``libcosimpy`` and ``ecospy`` (scripts/requirements.txt), ecospy
needs Debian's ``libtbb12`` (scripts/setup.sh installs both). Under CI=true a
missing one fails the test.
"""
import importlib

import numpy as np
import pytest

import make_ssp
from conftest import _under_ci
from cosim_fmpy import _Vars, load_preset, run_closed_loop

STOP = 20.0  # s of Case B
STEP = 1e-3  # s
STEPS = int(round(STOP / STEP))
TOLERANCE = 1e-6  # m (and rad) on the pose, at every communication point
POSE = [f"pose[{i}]" for i in range(1, 7)]


def _require(module, install):
    """Import ``module``; if it is missing, fail under CI (skip elsewhere),
    naming what to install."""
    try:
        return importlib.import_module(module)
    except (ImportError, OSError) as e:  # ecospy's library raises OSError without libtbb12
        message = f"{module} cannot be loaded ({e}): install {install} (scripts/setup.sh)"
        if _under_ci():
            pytest.fail(message)
        pytest.skip(message)


def _preset_values(md, preset="tuned"):
    """The preset's start values as (ScalarVariable, value) pairs, arrays expanded."""
    v = _Vars(md)
    for name, value in load_preset(preset).items():
        svs = v.expand(name)
        values = value if isinstance(value, list) else [value] * len(svs)
        yield from zip(svs, values)


def _connections(plant_md, controller_md):
    """Every connection of the loop as (source instance, ScalarVariable, sink instance,
    ScalarVariable), from make_ssp's list (the one the SSP holds)."""
    mds = {"plant": plant_md, "controller": controller_md}
    for a, va, b, vb in make_ssp.CONNECTIONS:
        for x, y in zip(_Vars(mds[a]).expand(va), _Vars(mds[b]).expand(vb)):
            yield a, x, b, y


@pytest.fixture(scope="module")
def models(fmus):
    from fmpy import read_model_description

    return tuple(read_model_description(str(f)) for f in fmus)


@pytest.fixture(scope="module")
def ours(fmus):
    """The plant pose after each step (rows t_1 .. t_N) from our fmpy master,
    for both couplings."""
    out = {}
    for coupling in ("jacobi", "gauss-seidel"):
        res = run_closed_loop(*fmus, case="b", preset="tuned", step=STEP, stop=STOP,
                              record=["plant.pose"], coupling=coupling)
        out[coupling] = res["plant.pose"][1:]
        assert out[coupling].shape == (STEPS, 6)
    return out


@pytest.fixture(scope="module")
def ssp(fmus, tmp_path_factory):
    return make_ssp.build_ssp(tmp_path_factory.mktemp("ssp") / "cogiro.ssp", "tuned", *fmus)


def _agrees(theirs, ours, who):
    theirs = np.asarray(theirs)
    assert theirs.shape == ours["jacobi"].shape, (who, theirs.shape)
    err = np.abs(theirs - ours["jacobi"]).max()
    lag = np.abs(theirs - ours["gauss-seidel"]).max()
    print(f"\n{who}: max |pose - ours jacobi| = {err:.3g}, - ours gauss-seidel = {lag:.3g}")
    assert err <= TOLERANCE, f"{who} differs from our Jacobi run by {err} > {TOLERANCE}"
    assert lag > 100 * TOLERANCE, f"{who}: the comparison cannot tell the schemes apart ({lag})"


# --------------------------------------------------------------------------- libcosim


def _libcosim_run(execution, plant_index, pose_refs):
    from libcosimpy.CosimObserver import CosimObserver

    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    rows = []
    for _ in range(STEPS):
        assert execution.step(), "libcosim: step failed"
        rows.append(observer.last_real_values(plant_index, pose_refs))
    return rows


def _libcosim_quiet():
    _require("libcosimpy", "libcosimpy (pip)")
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level

    log_output_level(CosimLogLevel.ERROR)


def test_libcosim_api_agrees_with_jacobi(fmus, models, ours):
    _libcosim_quiet()
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimSlave import CosimLocalSlave

    plant_md, controller_md = models
    execution = CosimExecution.from_step_size(int(round(STEP * 1e9)))  # ns
    index = {name: execution.add_local_slave(CosimLocalSlave(str(path), name))
             for name, path in zip(("plant", "controller"), fmus)}
    setters = {"Real": (execution.real_initial_value, float),
               "Integer": (execution.integer_initial_value, int),
               "Boolean": (execution.boolean_initial_value, bool)}
    for sv, value in _preset_values(controller_md):
        setter, cast = setters[sv.type]
        assert setter(index["controller"], sv.valueReference, cast(value)), sv.name
    for a, x, b, y in _connections(plant_md, controller_md):
        assert execution.connect_real_variables(index[a], x.valueReference, index[b],
                                                y.valueReference) == 0, (x.name, y.name)
    pose_refs = [_Vars(plant_md).vr(n) for n in POSE]
    _agrees(_libcosim_run(execution, index["plant"], pose_refs), ours, "libcosim (API)")


def test_libcosim_ssp_agrees_with_jacobi(ssp, ours):
    """libcosim reads the SSP, its connections and the SSV binding of the preset."""
    _libcosim_quiet()
    from libcosimpy.CosimExecution import CosimExecution

    execution = CosimExecution.from_ssp_file(str(ssp), step_size=int(round(STEP * 1e9)))
    plant = execution.slave_index_from_instance_name("plant")
    refs = {v.name.decode(): v.reference for v in execution.slave_variables(plant)}
    _agrees(_libcosim_run(execution, plant, [refs[n] for n in POSE]), ours, "libcosim (SSP)")


# --------------------------------------------------------------------------- ecos


def _ecos_run(sim, parameter_set):
    assert sim.init(parameter_set=parameter_set), "ecos: init failed"
    names = [f"plant::{n}" for n in POSE]
    rows = []
    for _ in range(STEPS):
        sim.step()
        rows.append([sim.get_real(n) for n in names])
    sim.terminate()
    return rows


def test_ecos_api_agrees_with_jacobi(fmus, models, ours):
    _require("ecospy", "ecospy (pip) and Debian's libtbb12")
    from ecospy.EcosSimulation import EcosSimulation
    from ecospy.EcosSimulationStructure import EcosSimulationStructure

    plant_md, controller_md = models
    with EcosSimulationStructure() as structure:
        structure.add_model("plant", str(fmus[0]))
        structure.add_model("controller", str(fmus[1]))
        for a, x, b, y in _connections(plant_md, controller_md):
            structure.make_real_connection(f"{a}::{x.name}", f"{b}::{y.name}")
        casts = {"Real": float, "Integer": int, "Boolean": bool}
        structure.add_parameter_set("tuned", {f"controller::{sv.name}": casts[sv.type](value)
                                              for sv, value in _preset_values(controller_md)})
        with EcosSimulation(structure=structure, step_size=STEP) as sim:
            rows = _ecos_run(sim, "tuned")
    _agrees(rows, ours, "ecos (API)")


def test_ecos_ssp_agrees_with_jacobi(ssp, ours):
    """ecos reads the SSP; it applies an SSV only when named at init (by the
    ParameterSet's name, "tuned")."""
    _require("ecospy", "ecospy (pip) and Debian's libtbb12")
    from ecospy.EcosSimulation import EcosSimulation

    with EcosSimulation(ssp_path=str(ssp), step_size=STEP) as sim:
        rows = _ecos_run(sim, "tuned")
    _agrees(rows, ours, "ecos (SSP)")


# --------------------------------------------------------------------------- fmpy


FMPY_STOP = 5.0  # s: fmpy's SSP master is pure Python, slower than the others


def test_fmpy_simulate_ssp_runs(ssp, ours):
    """fmpy's basic SSP master runs the first 5 s. It is not our Jacobi: its
    connectors start at 0.0 (the first step has zero torque and a zero pose
    input), it exchanges nothing at initialization, and it labels each row with
    the time before the step. So its pose only stays near ours (bound checked)."""
    ssd, res = make_ssp.check_ssp(ssp, stop=FMPY_STOP, step=STEP)
    theirs = np.column_stack([res[f"plant.{n}"] for n in POSE])
    assert np.all(np.isfinite(theirs))
    steps = int(round(FMPY_STOP / STEP))
    n = min(len(theirs), steps)
    assert n >= steps - 1, len(theirs)
    gap = np.abs(theirs[:n] - ours["jacobi"][:n]).max()  # their row k is the state at t_{k+1}
    print(f"\nfmpy simulate_ssp: {len(theirs)} rows, max |pose - ours jacobi| = {gap:.3g}")
    assert gap < 5e-3, gap
