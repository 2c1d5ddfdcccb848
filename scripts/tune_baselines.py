#!/usr/bin/env python3
"""Grid search of the baseline laws' gains on Case B through the Rust master.

Each grid point is a run of ``cosim case-b --preset <preset> --set ...``
(the full trajectory, 1 ms step); the admissible points are those of the
tuned NTSM's admissibility (docs/controllers.md): plant tensions inside
[t_min, t_max], no saturation (tension_status 0 at every point) and a mean
tension change per step no larger than BOUND (the tuned NTSM's Case B
figure). Prints one markdown row per point, best admissible (lowest max
position error) last. Standard library only.

    python3 scripts/tune_baselines.py ct  [--omega 10,20,...]
    python3 scripts/tune_baselines.py smc [--lam 10,20,...] [--stiffness 0.25,0.5,...]
    ... [--scenario presets/realistic.txt --bound B --by rms]   # on the realistic robot

ct: a triple pole at -omega of e''' + Kd e'' + Kp e' + Ki e (Kd = 3 omega,
Kp = 3 omega^2, Ki = omega^3), the same on every DOF (acceleration units).
smc: s = e_dot + lambda e; the layer's slope k / phi = c K1_tuned / lambda
per DOF (the linear stiffness (k / phi) lambda is c times the tuned NTSM's
K1, with its weights between the DOFs), k fixed (SMC_GAIN), phi = k / slope.
"""
import argparse
import csv
import json
import math
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
COSIM = ROOT / "target" / "release" / "cosim"
K1_TUNED = [7e5, 7e5, 1.05e6, 1.05e6, 1.05e6, 7e5]
SMC_GAIN = [2500.0, 2500.0, 2500.0, 1000.0, 1000.0, 1000.0]


def run(case, preset, sets, delay=0, scenario=None):
    if delay:
        return run_delayed(case, preset, sets, delay)
    with tempfile.TemporaryDirectory() as out:
        cmd = [str(COSIM), case, "--preset", str(preset), "--out", out, "-q", "--no-fmu-logging"]
        if scenario:
            cmd += ["--scenario", str(scenario)]
        for name, value in sets.items():
            cmd += ["--set", f"controller.{name}={value!r}"]
        r = subprocess.run(cmd, capture_output=True, text=True)
        files = list(Path(out).glob("*-summary.json"))
        if r.returncode != 0 or not files:
            return None
        return json.loads(files[0].read_text())


def run_delayed(case, preset, sets, delay):
    """The run through plant -> sensors -> controller with the sensors FMU
    delaying the pose and rate by ``delay`` communication steps (every other
    sensor effect off, pose feedback), summarised from the CSV with the
    true error (plant pose - desired pose) and the definitions of
    master/src/cogiro/summary.rs."""
    fmus = ROOT / "build" / "fmus"
    with tempfile.TemporaryDirectory() as out:
        csv_path = Path(out) / "run.csv"
        cmd = [str(COSIM), "run", "--fmu", f"plant={fmus / 'cogiro_plant.fmu'}",
               "--fmu", f"sensors={fmus / 'cogiro_sensors.fmu'}",
               "--fmu", f"controller={fmus / 'cogiro_controller.fmu'}",
               "--connections", str(ROOT / "master" / "connections" / "cogiro-sensors.txt"),
               "--preset", f"controller={preset}", "--set", f"sensors.delay_steps={delay}",
               "--csv", str(csv_path), "--no-fmu-logging"]
        if case == "case-a":
            cmd += ["--set", "plant.payload_enabled=false"]
        for name, value in sets.items():
            cmd += ["--set", f"controller.{name}={value!r}"]
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0 or not csv_path.exists():
            return None
        with open(csv_path, newline="") as f:
            reader = csv.reader(f)
            head = next(reader)
            col = {n: i for i, n in enumerate(head)}
            pose = [col[f"plant.pose[{j}]"] for j in range(1, 7)]
            desired = [col[f"controller.pose_desired[{j}]"] for j in range(1, 7)]
            tension = [col[f"plant.tension[{j}]"] for j in range(1, 9)]
            status = col["controller.tension_status"]
            n = 0
            max_pos = max_ang = sum_sq = change = 0.0
            t_lo, t_hi = math.inf, -math.inf
            saturated = 0
            last = None
            for row in reader:
                v = [float(x) for x in row]
                e = [v[a] - v[b] for a, b in zip(pose, desired)]
                pos = math.sqrt(e[0] ** 2 + e[1] ** 2 + e[2] ** 2)
                max_pos = max(max_pos, pos)
                sum_sq += pos * pos
                max_ang = max(max_ang, *(abs(x) for x in e[3:]))
                t = [v[k] for k in tension]
                t_lo, t_hi = min(t_lo, *t), max(t_hi, *t)
                saturated += v[status] != 0
                if last is not None:
                    change += sum(abs(a - b) for a, b in zip(t, last))
                last = t
                n += 1
        return {"max_position_error_mm": max_pos * 1e3,
                "rms_position_error_mm": math.sqrt(sum_sq / n) * 1e3,
                "max_orientation_error_deg": math.degrees(max_ang),
                "tension_min": t_lo, "tension_max": t_hi, "t_min": 0.0, "t_max": 5000.0,
                "saturation_steps": saturated, "mean_tension_change_n": change / ((n - 1) * 8)}


def ct_sets(omega):
    sets = {}
    for i in range(1, 7):
        sets[f"Kd[{i}]"] = 3 * omega
        sets[f"Kp[{i}]"] = 3 * omega**2
        sets[f"Ki[{i}]"] = omega**3
    return sets


def smc_sets(lam, c):
    sets = {}
    for i in range(6):
        slope = c * K1_TUNED[i] / lam
        sets[f"smc_lambda[{i + 1}]"] = lam
        sets[f"smc_gain[{i + 1}]"] = SMC_GAIN[i]
        sets[f"boundary_layer[{i + 1}]"] = SMC_GAIN[i] / slope
    return sets


def row(label, s, bound):
    if s is None:
        return False, f"| {label} | run failed | | | | | |"
    ok = (s["tension_min"] >= s["t_min"] and s["tension_max"] <= s["t_max"]
          and s["saturation_steps"] == 0 and s["mean_tension_change_n"] <= bound)
    return ok, (f"| {label} | {s['max_position_error_mm']:.3f} | {s['rms_position_error_mm']:.3f} | "
                f"{s['max_orientation_error_deg']:.4f} | {s['tension_min']:.1f} .. {s['tension_max']:.1f} | "
                f"{s['saturation_steps']} | {s['mean_tension_change_n']:.3f} | {'yes' if ok else 'no'} |")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("law", choices=["ct", "smc", "preset"])
    ap.add_argument("--preset", help="with law 'preset': the preset file run as it is")
    ap.add_argument("--delay", type=int, default=0, help="run through the sensors FMU with this many steps of delay (default 0: plant and controller alone)")
    ap.add_argument("--scenario", help="a scenario preset for the plant and sensors, e.g. presets/realistic.txt (not with --delay)")
    ap.add_argument("--by", choices=["max", "rms"], default="max", help="best admissible point by the max (default) or the RMS position error")
    ap.add_argument("--case", default="case-b")
    ap.add_argument("--bound", type=float, default=0.057, help="mean tension change bound [N] (default 0.057, the tuned NTSM's Case B figure)")
    ap.add_argument("--omega", default="10,20,30,40,50,60,80,100")
    ap.add_argument("--lam", default="5,10,20,40")
    ap.add_argument("--stiffness", default="0.25,0.5,1,2,4")
    a = ap.parse_args()
    print(f"| {({'ct': 'omega [1/s]', 'smc': 'lambda [1/s], c'}).get(a.law, 'preset')} | max pos. error [mm] | RMS [mm] | max orient. error [deg] | "
          "plant tensions [N] | saturations | mean tension change [N] | admissible |")
    print("|---|---|---|---|---|---|---|---|")
    best = None
    if a.law == "preset":
        points = [(Path(a.preset).stem, {})]
        preset = Path(a.preset).resolve()
    elif a.law == "ct":
        points = [(f"{float(w):g}", ct_sets(float(w))) for w in a.omega.split(",")]
        preset = ROOT / "presets" / "computed-torque.txt"
    else:
        points = [(f"{float(l):g}, {float(c):g}", smc_sets(float(l), float(c)))
                  for l in a.lam.split(",") for c in a.stiffness.split(",")]
        preset = ROOT / "presets" / "sliding-mode.txt"
    if a.scenario and a.delay:
        ap.error("--scenario and --delay: put the delay into the scenario (sensors.delay_steps)")
    key = "max_position_error_mm" if a.by == "max" else "rms_position_error_mm"
    for label, sets in points:
        s = run(a.case, preset, sets, a.delay, a.scenario)
        ok, line = row(label, s, a.bound)
        print(line, flush=True)
        if ok and (best is None or s[key] < best[1]):
            best = (label, s[key])
    print(f"\nbest admissible: {best}", file=sys.stderr)


if __name__ == "__main__":
    main()
