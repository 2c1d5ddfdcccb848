#!/usr/bin/env python3
"""Each FMU alone with ``fmpy.simulate_fmu``, against the closed loop.

Reference results in the FMI cross-check layout, one folder per FMU::

    fmu/cogiro_plant/ref/cogiro_plant_in.csv        time, torque[1..8], wrench_disturbance[1..6] = 0 (1 ms)
    fmu/cogiro_plant/ref/cogiro_plant_ref.csv       time, every plant output (10 ms)
    fmu/cogiro_plant/ref/cogiro_plant_ref.opt
    fmu/cogiro_controller/ref/cogiro_controller_in.csv   time, pose[1..6], velocity[1..6] (1 ms)
    fmu/cogiro_controller/ref/cogiro_controller_ref.csv  time, every controller output (10 ms)
    fmu/cogiro_controller/ref/cogiro_controller_ref.opt

They are the first 5 s of the Case B closed loop (scripts/cosim_fmpy.py, same
numbers as the Rust master) with the FMUs' default parameters (the controller's
defaults are the paper's gains, presets/paper.txt), so that no start value is
needed to reproduce them.

How fmpy feeds the inputs, and why the comparison is exact:

* ``simulate_fmu`` (co-simulation) sets the inputs before each ``doStep(t_k, h)``
  from the CSV, interpolating linearly in time. The CSV holds one row per
  communication point t_k = k h, the value the closed-loop master set at t_k and
  held over [t_k, t_k + h]. fmpy's time grid is ``start + n h`` as the masters',
  so at every t_k it hits a sample exactly (weight 1 on that sample): the input
  over each step is bit-for-bit the closed loop's. No duplicated time stamps
  are needed (they would only be needed to hold a value between sparse samples).
* ``simulate_fmu`` records *after* ``doStep`` and *before* it sets the inputs of
  the new point. Outputs without direct feedthrough (the plant's pose, velocity,
  cable lengths, ...) are then exact; outputs with direct feedthrough (the plant's
  tension and acceleration, every controller output) are computed from the
  inputs of the previous point. :func:`simulate_alone` therefore passes a
  ``step_finished`` callback that sets the inputs of the new point (the same
  values fmpy sets again before the next step) and re-samples that row, which is
  what the closed-loop master records. With ``fix_feedthrough=False`` you get
  fmpy's plain behaviour (see the tests for the size of the lag).

Usage::

    python scripts/crosscheck.py make     # (re)write the reference files
    python scripts/crosscheck.py check    # simulate each FMU alone and compare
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
from cosim_fmpy import ROOT, PLANT_FMU, CONTROLLER_FMU, run_closed_loop  # noqa: E402

REF_STOP = 5.0
REF_STEP = 1e-3
REF_EVERY = 10  # reference rows every 10 ms

MODELS = {
    "cogiro_plant": dict(fmu=PLANT_FMU, inputs=["torque"], src="controller"),
    "cogiro_controller": dict(fmu=CONTROLLER_FMU, inputs=["pose", "velocity"], src="plant"),
}


def ref_dir(model: str) -> Path:
    return ROOT / "fmu" / model / "ref"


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


def make_reference(stop=REF_STOP, step=REF_STEP, every=REF_EVERY, case="b", out_root=None):
    """Run the closed loop and write the six cross-check files."""
    res = run_closed_loop(PLANT_FMU, CONTROLLER_FMU, case=case, preset=None, step=step, stop=stop)
    t = res.time
    written = []
    for model, spec in MODELS.items():
        inst = "plant" if model == "cogiro_plant" else "controller"
        d = ref_dir(model) if out_root is None else Path(out_root) / model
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
        # The plant's default tolerance, which the closed loop ran with (the
        # plant takes it from its parameters, not from the master; the
        # controller integrates nothing).
        rel_tol = read_model_description(str(PLANT_FMU)).defaultExperiment.tolerance
        (d / f"{model}_ref.opt").write_text(
            f"StartTime, 0.0\nStopTime, {stop!r}\nStepSize, {step!r}\nRelTol, {rel_tol}\n")
        written += [d / f"{model}_in.csv", d / f"{model}_ref.csv", d / f"{model}_ref.opt"]
    return written


def simulate_alone(model: str, fmu_path=None, folder=None, fix_feedthrough=True):
    """``fmpy.simulate_fmu`` of one FMU driven by its ``_in.csv``; returns
    fmpy's structured result array (every output at every 1 ms point)."""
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
        vr = {v.name: v.valueReference for v in md.modelVariables}
        names = list(signals.dtype.names[1:])
        vrs = [vr[n] for n in names]
        table = np.column_stack([signals[n] for n in names])
        ts = signals["time"]

        def step_finished(time, recorder):
            i = int(np.searchsorted(ts, time))
            if i < len(ts) and ts[i] == time:
                fmu.setReal(vrs, table[i].tolist())
                if recorder.rows and recorder.rows[-1][0] == time:
                    recorder.rows.pop()
                    recorder.sample(time, force=True)
            return True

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
    worst_all = 0.0
    for model in MODELS:
        res = simulate_alone(model, fix_feedthrough=not a.plain)
        diff = compare(model, res)
        name, worst = max(diff.items(), key=lambda kv: kv[1])
        worst_all = max(worst_all, worst)
        print(f"{model}: {len(diff)} outputs, max |sim - ref| = {worst:.3e} ({name})")
    return 0 if worst_all == 0.0 or a.plain else 1


if __name__ == "__main__":
    sys.exit(main())
