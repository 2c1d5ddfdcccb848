#!/usr/bin/env python3
"""Each FMU alone with ``fmpy.simulate_fmu``: small reference results.

Reference results in the FMI cross-check layout, one folder per FMU, as the
FMI Reference FMUs ship them: a few hand-chosen input rows (:data:`INPUTS`,
linear between rows) over a short span, the outputs every 10 ms::

    fmu/cogiro_plant/ref/cogiro_plant_in.csv        time, torque[1..8], wrench_disturbance[1..6]
    fmu/cogiro_plant/ref/cogiro_plant_ref.csv       time, every plant output but the integrator
                                                    statistics (0.5 s, 10 ms)
    fmu/cogiro_plant/ref/cogiro_plant_ref.opt
    fmu/cogiro_controller/ref/cogiro_controller_in.csv   time, pose[1..6], velocity[1..6]
    fmu/cogiro_controller/ref/cogiro_controller_ref.csv  time, every controller output
    fmu/cogiro_controller/ref/cogiro_controller_ref.opt
    fmu/cogiro_sensors/ref/cogiro_sensors_in.csv         time, pose[1..6], velocity[1..6],
                                                         winch_angle[1..8], winch_speed[1..8]
    fmu/cogiro_sensors/ref/cogiro_sensors_ref.csv        time, every sensors output
    fmu/cogiro_sensors/ref/cogiro_sensors_ref.opt
    fmu/cogiro_plant/ref/cogiro_plant_elastic_*          the plant's inputs, elastic cables
    fmu/cogiro_plant/ref/cogiro_plant_sagging_*          the same, sagging cables

A reference may run its FMU with parameters other than the defaults: a
preset file (``name = value`` lines, as the masters read them) named by
:data:`MODELS` and shipped beside it (``<reference>_start.txt``) or in
``presets/``: the sensors run with ``presets/sensors.txt`` (quantisation to
2^18 counts/rev, seeded noise, one step of delay), the elastic and sagging
plant references with ``cable_model`` 1 and 2.

The plant starts at rest at its home pose and gets about its holding torques,
then a 1 N m pulse on winch 1 and a 20 N downward push on the platform; the
controller (default parameters: the paper's gains) sees the home pose, then a
2 mm move in x and a 1 mrad turn about z. ``check`` compares with
:data:`RTOL` and :data:`ATOL` (see there), so that a round-off change of the
core does not call for new files; ``make`` rewrites them, for a change of
behaviour made on purpose (and says so in its commit).

How fmpy feeds the inputs, and why the comparison is exact:

* ``simulate_fmu`` (co-simulation) sets the inputs before each ``doStep(t_k, h)``
  from the CSV, interpolating linearly in time (the shipped files: between the
  few hand-chosen rows). For :func:`closed_loop_reference` the CSV holds one row
  per communication point t_k = k h, the value the closed-loop master set at
  t_k and held over [t_k, t_k + h]; fmpy's time grid is ``start + n h`` as the
  masters', so at every t_k it hits a sample exactly (weight 1 on that sample):
  the input over each step is bit-for-bit the closed loop's.
* ``simulate_fmu`` records *after* ``doStep`` and *before* it sets the inputs of
  the new point. Outputs without direct feedthrough (the plant's pose, velocity,
  cable lengths, ...) are then exact; outputs with direct feedthrough (the plant's
  tension and acceleration, every controller output) are computed from the
  inputs of the previous point. :func:`simulate_alone` therefore passes a
  ``step_finished`` callback that sets the inputs of the new point (with fmpy's
  own interpolation: the values it sets again before the next step) and
  re-samples that row, which is what a co-simulation master records. With ``fix_feedthrough=False`` you get
  fmpy's plain behaviour (see the tests for the size of the lag).

Usage::

    python scripts/crosscheck.py check    # simulate each FMU alone, compare (exit 1 beyond RTOL/ATOL)
    python scripts/crosscheck.py make     # rewrite the files, after a change of behaviour
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
from fmpy import read_model_description, extract, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.util import read_csv as fmpy_read_csv

sys.path.insert(0, str(Path(__file__).resolve().parent))
from cosim_fmpy import (  # noqa: E402
    ROOT, PLANT_FMU, CONTROLLER_FMU, SENSORS_FMU, load_preset, run_closed_loop, _Vars)

REF_STOP = 0.5  # s
REF_STEP = 1e-3  # s, the communication step
REF_EVERY = 10  # reference rows every 10 ms

#: The reference inputs: rows (time [s], {input: value}); an input absent from a
#: row keeps its previous value; simulate_fmu interpolates linearly in between.
_HOLD = [6.6, 4.65, 4.8, 5.1, 4.9, 6.3, 5.4, 4.75]  # N m, about the home pose's holding torques
_HOME = [0.0, 0.0, 1.296, 0.0, 0.0, 0.0]  # m, rad
INPUTS = {
    "cogiro_plant": [
        (0.0, {"torque": _HOLD, "wrench_disturbance": [0.0] * 6}),
        (0.1, {}),
        (0.2, {"torque": [_HOLD[0] + 1.0] + _HOLD[1:]}),
        (0.3, {"torque": _HOLD, "wrench_disturbance": [0.0, 0.0, -20.0, 0.0, 0.0, 0.0]}),
        (0.5, {}),
    ],
    "cogiro_controller": [
        (0.0, {"pose": _HOME, "velocity": [0.0] * 6}),
        (0.1, {}),
        (0.2, {"pose": [0.002] + _HOME[1:], "velocity": [0.02, 0.0, 0.0, 0.0, 0.0, 0.0]}),
        (0.3, {"velocity": [0.0] * 6}),
        (0.5, {"pose": [0.002] + _HOME[1:5] + [0.001]}),
    ],
    # The true signals: at rest at home, then the pose moving 2 mm and the
    # winches turning by 0.01 to 0.08 rad (417 to 3338 counts at 2^18 counts/rev).
    "cogiro_sensors": [
        (0.0, {"pose": _HOME, "velocity": [0.0] * 6, "winch_angle": [0.0] * 8,
               "winch_speed": [0.0] * 8}),
        (0.1, {}),
        (0.3, {"pose": [0.002] + _HOME[1:], "velocity": [0.01] + [0.0] * 5,
               "winch_angle": [0.01, -0.02, 0.03, -0.04, 0.05, -0.06, 0.07, -0.08],
               "winch_speed": [0.05, -0.1, 0.15, -0.2, 0.25, -0.3, 0.35, -0.4]}),
        (0.5, {"velocity": [0.0] * 6, "winch_speed": [0.0] * 8}),
    ],
}
# The elastic and sagging plants get the plant's inputs.
INPUTS["cogiro_plant_elastic"] = INPUTS["cogiro_plant_sagging"] = INPUTS["cogiro_plant"]

#: ``check`` accepts |simulated - reference| <= ATOL + RTOL * (max - min of the
#: reference column), i.e. relative to what the column does over the run, not
#: to its offset (the pose's z is 1.296 m, its motion some micrometres). RTOL
#: is the plant's integrator tolerance (its DefaultExperiment tolerance, 1e-6):
#: a round-off change can change the integrator's step choices and so move the
#: results by about its error bound. ATOL (1e-9: a nanometre on the pose, a
#: nanonewton on a tension) is far above double round-off on these magnitudes
#: (below 1e-12) and far below a deliberate change of the model (the tests
#: check that a 1 % heavier platform fails). Integer and Boolean outputs must
#: be equal.
RTOL = 1e-6
ATOL = 1e-9
#: Outputs that describe the numerics, not the behaviour: left out of the files.
NOT_REFERENCED = ("integrator_steps", "integrator_rejected_steps")

#: The references: the FMU (its model identifier ``id``, whose ``fmu/<id>/ref``
#: holds the files), the inputs the closed loop gives it and from where, and
#: ``start``: a preset file of parameters it runs with (None: the defaults).
MODELS = {
    "cogiro_plant": dict(id="cogiro_plant", fmu=PLANT_FMU, inputs=["torque"], src="controller",
                         start=None),
    "cogiro_controller": dict(id="cogiro_controller", fmu=CONTROLLER_FMU,
                              inputs=["pose", "velocity"], src="plant", start=None),
    "cogiro_sensors": dict(id="cogiro_sensors", fmu=SENSORS_FMU,
                           inputs=["pose", "velocity", "winch_angle", "winch_speed"], src="plant",
                           start=ROOT / "presets" / "sensors.txt"),
    "cogiro_plant_elastic": dict(
        id="cogiro_plant", fmu=PLANT_FMU, inputs=["torque"], src="controller",
        start=ROOT / "fmu" / "cogiro_plant" / "ref" / "cogiro_plant_elastic_start.txt"),
    "cogiro_plant_sagging": dict(
        id="cogiro_plant", fmu=PLANT_FMU, inputs=["torque"], src="controller",
        start=ROOT / "fmu" / "cogiro_plant" / "ref" / "cogiro_plant_sagging_start.txt"),
}
#: The references :func:`closed_loop_reference` takes from the two-FMU loop.
CLOSED_LOOP_MODELS = ("cogiro_plant", "cogiro_controller")


def ref_dir(model: str) -> Path:
    return ROOT / "fmu" / MODELS[model]["id"] / "ref"


def model_start_values(model: str, md) -> dict:
    """The parameters of reference ``model`` (its ``start`` preset), as fmpy's
    ``start_values`` (arrays expanded, each value of its variable's type)."""
    start = MODELS[model]["start"]
    out = {}
    v = _Vars(md)
    for name, value in load_preset(start).items() if start else []:
        for sv in v.expand(name):
            out[sv.name] = (bool(value) if sv.type == "Boolean"
                            else int(value) if sv.type in ("Integer", "Enumeration")
                            else float(value))
    return out


def _write(path: Path, names, data):
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w") as f:
        f.write(",".join(f'"{n}"' for n in names) + "\n")
        for row in data:
            f.write(",".join(repr(float(x)) for x in row) + "\n")


def read_opt(path) -> dict:
    opt = {}
    for line in Path(path).read_text().splitlines():
        if "," in line:
            k, v = line.split(",", 1)
            opt[k.strip()] = float(v)
    return opt


def _opt(d: Path, model: str, stop, step):
    # The plant's default tolerance, which it runs with (it takes it from its
    # parameters, not from the master; the controller integrates nothing).
    rel_tol = read_model_description(str(PLANT_FMU)).defaultExperiment.tolerance
    path = d / f"{model}_ref.opt"
    path.write_text(f"StartTime, 0.0\nStopTime, {stop!r}\nStepSize, {step!r}\nRelTol, {rel_tol}\n")
    return path


def input_rows(model: str, md):
    """The :data:`INPUTS` rows of ``model`` as (column names, array), every input
    of the modelDescription ``md`` a column (arrays expanded). An input that
    :data:`INPUTS` does not name holds its start value (the controller's
    encoder inputs, which it reads only with ``feedback`` = 1)."""
    from cosim_fmpy import _Vars

    v = _Vars(md)
    inputs = [x.name for x in md.modelVariables if x.causality == "input"]
    current = {x.name: float(x.start) for x in md.modelVariables
               if x.causality == "input" and x.start is not None}
    rows = []
    for t, values in INPUTS[model]:
        for base, vals in values.items():
            for sv, x in zip(v.expand(base), vals, strict=True):
                current[sv.name] = float(x)
        missing = [n for n in inputs if n not in current]
        if missing:
            raise ValueError(f"{model}: INPUTS gives no value for {', '.join(missing)}")
        rows.append([t] + [current[n] for n in inputs])
    return ["time"] + inputs, np.array(rows)


def make_reference(out_root=None, stop=REF_STOP, step=REF_STEP, every=REF_EVERY):
    """Write the cross-check files of both FMUs: their :data:`INPUTS`, and the
    outputs of ``simulate_fmu`` driven by them (:func:`simulate_alone`)."""
    written = []
    for model, spec in MODELS.items():
        d = ref_dir(model) if out_root is None else Path(out_root) / model
        md = read_model_description(str(spec["fmu"]))
        names, rows = input_rows(model, md)
        _write(d / f"{model}_in.csv", names, rows)
        opt = _opt(d, model, stop, step)
        res = simulate_alone(model, folder=d)
        keep = np.arange(0, len(res), every)
        if keep[-1] != len(res) - 1:
            keep = np.append(keep, len(res) - 1)
        outputs = [x.name for x in md.modelVariables
                   if x.causality == "output" and x.name not in NOT_REFERENCED]
        _write(d / f"{model}_ref.csv", ["time"] + outputs,
               np.column_stack([res["time"][keep]] + [res[n][keep] for n in outputs]))
        written += [d / f"{model}_in.csv", d / f"{model}_ref.csv", opt]
    return written


def closed_loop_reference(out_root, stop=2.0, step=REF_STEP, every=REF_EVERY, case="b"):
    """Cross-check files taken from the closed loop (the first ``stop`` s of
    Case B, default parameters), in ``out_root``: each FMU alone, driven by the
    other's closed-loop outputs, must reproduce its closed-loop outputs exactly
    (the tests; not shipped)."""
    res = run_closed_loop(PLANT_FMU, CONTROLLER_FMU, case=case, preset=None, step=step, stop=stop)
    t = res.time
    written = []
    for model in CLOSED_LOOP_MODELS:
        spec = MODELS[model]
        inst = "plant" if model == "cogiro_plant" else "controller"
        d = Path(out_root) / model
        in_cols = [c for c in res.columns
                   if any(c.startswith(f"{spec['src']}.{v}[") for v in spec["inputs"])]
        in_names = [c.split(".", 1)[1] for c in in_cols]
        in_data = [t] + [res[c] for c in in_cols]
        if model == "cogiro_plant":  # the unconnected disturbance input, held at 0
            in_names += [f"wrench_disturbance[{i}]" for i in range(1, 7)]
            in_data += [np.zeros_like(t)] * 6
        _write(d / f"{model}_in.csv", ["time"] + in_names, np.column_stack(in_data))
        out_cols = [c for c in res.columns if c.startswith(inst + ".")]
        rows = np.arange(0, len(t), every)
        if rows[-1] != len(t) - 1:
            rows = np.append(rows, len(t) - 1)
        _write(d / f"{model}_ref.csv", ["time"] + [c.split(".", 1)[1] for c in out_cols],
               np.column_stack([t[rows]] + [res[c][rows] for c in out_cols]))
        written += [d / f"{model}_in.csv", d / f"{model}_ref.csv", _opt(d, model, stop, step)]
    return written


def simulate_alone(model: str, fmu_path=None, folder=None, fix_feedthrough=True,
                   start_values=None):
    """``fmpy.simulate_fmu`` of one FMU driven by its ``_in.csv`` (``start_values``:
    extra ones, ``{name: value}``); returns fmpy's structured result array (every
    output at every 1 ms point)."""
    spec = MODELS[model]
    fmu_path = str(fmu_path or spec["fmu"])
    d = Path(folder) if folder else ref_dir(model)
    opt = read_opt(d / f"{model}_ref.opt")
    signals = fmpy_read_csv(d / f"{model}_in.csv")
    md = read_model_description(fmu_path)
    unzip = extract(fmu_path)
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzip,
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName=model)
    fmu.instantiate(visible=False, loggingOn=False)
    step_finished = None
    if fix_feedthrough:
        from fmpy.simulation import Input

        inputs = Input(fmu, md, signals)  # fmpy's own interpolation, as before each doStep

        def step_finished(time, recorder):
            inputs.apply(time)
            if recorder.rows and recorder.rows[-1][0] == time:
                recorder.rows.pop()
                recorder.sample(time, force=True)
            return True

    start_values = {**model_start_values(model, md), **(start_values or {})}
    try:
        result = simulate_fmu(
            fmu_path,
            start_time=opt["StartTime"],
            stop_time=opt["StopTime"],
            output_interval=opt["StepSize"],
            input=signals,
            output=[v.name for v in md.modelVariables if v.causality == "output"],
            fmu_instance=fmu,
            model_description=md,
            step_finished=step_finished,
            start_values=start_values,
            terminate=True,
        )
    finally:
        fmu.freeInstance()
        import shutil

        shutil.rmtree(unzip, ignore_errors=True)
    return result


def compare(model: str, result, folder=None) -> dict:
    """Max |simulated - reference| per reference column, at the reference times."""
    d = Path(folder) if folder else ref_dir(model)
    ref = fmpy_read_csv(d / f"{model}_ref.csv")
    t = result["time"]
    idx = np.searchsorted(t, ref["time"])
    if not np.all(t[idx] == ref["time"]):
        bad = ref["time"][t[idx] != ref["time"]][:3]
        raise AssertionError(f"{model}: reference times not on the simulated grid: {bad}")
    out = {}
    for n in ref.dtype.names[1:]:
        sim = np.asarray(result[n], dtype=float)[idx]
        out[n] = float(np.max(np.abs(sim - ref[n])))
    return out


def within_tolerance(model: str, result, folder=None) -> dict:
    """The reference columns where ``result`` is beyond :data:`RTOL`/:data:`ATOL`
    (Integer/Boolean: not equal), ``{column: (max |diff|, allowed)}``; empty if none."""
    d = Path(folder) if folder else ref_dir(model)
    ref = fmpy_read_csv(d / f"{model}_ref.csv")
    kinds = {x.name: x.type for x in read_model_description(str(MODELS[model]["fmu"])).modelVariables}
    bad = {}
    for name, diff in compare(model, result, folder).items():
        allowed = 0.0 if kinds.get(name) != "Real" else ATOL + RTOL * float(np.ptp(ref[name]))
        if not diff <= allowed:
            bad[name] = (diff, allowed)
    return bad


def main(argv=None):
    ap = argparse.ArgumentParser(description="FMI cross-check files of both FMUs")
    ap.add_argument("what", choices=["make", "check"])
    ap.add_argument("--plain", action="store_true",
                    help="check: plain simulate_fmu (no feedthrough re-sampling)")
    a = ap.parse_args(argv)
    if a.what == "make":
        for p in make_reference():
            print("wrote", p.relative_to(ROOT))
        return 0
    failed = False
    for model in MODELS:
        res = simulate_alone(model, fix_feedthrough=not a.plain)
        diff = compare(model, res)
        name, worst = max(diff.items(), key=lambda kv: kv[1])
        bad = within_tolerance(model, res)
        print(f"{model}: {len(diff)} outputs, max |sim - ref| = {worst:.3e} ({name}); "
              f"{len(bad)} beyond the tolerance (rtol {RTOL:g}, atol {ATOL:g})")
        for n, (d, allowed) in sorted(bad.items(), key=lambda kv: -kv[1][0])[:5]:
            print(f"  {n}: {d:.3e} > {allowed:.3e}", file=sys.stderr)
        failed = failed or bool(bad)
    if failed and not a.plain:
        print("error: the FMUs no longer reproduce their reference results; if the behaviour "
              "changed on purpose, run scripts/crosscheck.py make", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
