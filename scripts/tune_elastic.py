#!/usr/bin/env python3
"""Grid search of the NTSM gains for elastic cables (presets/elastic.txt).

Each grid point is a run of ``cosim case-b --preset presets/tuned.txt``
with the plant's default elastic rope, the pose from the winch encoders and
the stretch compensation (``--scenario`` of presets/realistic.txt without
its sensors, or with them: ``--sensors``), and the tuned gains scaled:
K1 and K2 by factors, Lambda_MS = Lambda_M (Lambda[7..10]) by a factor of
2e6, beta set. A point is admissible when no step saturates the tension
distribution (the issue's "no saturation"; slack steps are reported).
Prints one markdown row per point, the admissible point with the lowest RMS
true-pose error last. Standard library only; two runs at a time.

    python3 scripts/tune_elastic.py [--k1 0.1,0.2,0.3] [--k2 0.1,0.3]
        [--lambda-m 0.003,0.01,0.03] [--beta 0.3,0.4,1] [--sensors]

Needs target/release/cosim and build/fmus (scripts/setup.sh).
"""
import argparse
import concurrent.futures as cf
import itertools
import json
import subprocess
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
COSIM = ROOT / "target" / "release" / "cosim"
K1_TUNED = [7e5, 7e5, 1.05e6, 1.05e6, 1.05e6, 7e5]
K2_TUNED = [250, 250, 375, 250, 250, 300]
LAMBDA_M_TUNED = 2e6
ELASTIC = ["plant.cable_model=1", "controller.feedback=1", "controller.stretch_compensation=true"]


def floats(s):
    return [float(x) for x in s.split(",")]


def run(point, sensors):
    k1, k2, lm, beta = point
    sets = list(ELASTIC)
    sets += [f"controller.K1[{i + 1}]={K1_TUNED[i] * k1}" for i in range(6)]
    sets += [f"controller.K2[{i + 1}]={K2_TUNED[i] * k2}" for i in range(6)]
    sets += [f"controller.Lambda[{i}]={LAMBDA_M_TUNED * lm}" for i in range(7, 11)]
    sets.append(f"controller.beta={beta}")
    with tempfile.TemporaryDirectory() as out:
        cmd = [str(COSIM), "case-b", "--preset", "tuned", "--out", out, "-q", "--no-fmu-logging",
               "--csv-every", "1000000"]
        if sensors:
            cmd += ["--scenario", str(ROOT / "presets" / "realistic.txt")]
        for s in sets:
            cmd += ["--set", s]
        p = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
        path = Path(out) / "case-b-tuned-summary.json"
        if not path.exists():
            last = (p.stderr.strip().splitlines() or ["failed"])[-1]
            return point, None, last
        return point, json.loads(path.read_text()), None


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--k1", type=floats, default=[0.1, 0.2, 0.3, 1.0])
    ap.add_argument("--k2", type=floats, default=[0.1, 0.3, 1.0])
    ap.add_argument("--lambda-m", type=floats, default=[0.003, 0.01, 0.03])
    ap.add_argument("--beta", type=floats, default=[0.3, 0.4, 1.0])
    ap.add_argument("--sensors", action="store_true", help="the sensors of presets/realistic.txt in the loop")
    a = ap.parse_args()
    grid = list(itertools.product(a.k1, a.k2, a.lambda_m, a.beta))
    print("| K1 / tuned | K2 / tuned | Lambda_M / tuned | beta | max / RMS error | saturations | slack steps | tension change |")
    print("|---|---|---|---|---|---|---|---|")
    best = None
    with cf.ThreadPoolExecutor(2) as ex:
        for (k1, k2, lm, beta), s, failed in ex.map(lambda p: run(p, a.sensors), grid):
            head = f"| {k1:g} | {k2:g} | {lm:g} | {beta:g} |"
            if s is None:
                print(f"{head} {failed} | - | - | - |", flush=True)
                continue
            print(f"{head} {s['max_position_error_mm']:.2f} / {s['rms_position_error_mm']:.2f} mm | "
                  f"{s['saturation_steps']} | {s['slack_steps']} | {s['mean_tension_change_n']:.3f} N |", flush=True)
            if s["saturation_steps"] == 0 and (best is None or s["rms_position_error_mm"] < best[1]):
                best = ((k1, k2, lm, beta), s["rms_position_error_mm"])
    print(f"\nbest admissible (lowest RMS, no saturation): {best}")


if __name__ == "__main__":
    main()
