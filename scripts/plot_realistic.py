#!/usr/bin/env python3
"""Figures of the realistic robot (docs/realistic.md).

Runs Case B (121 kg attached at x3, released at x6) with the gains for
elastic cables (presets/elastic.txt), the pose from the winch encoders with
the stretch compensation, once on elastic and once on sagging cables
(``cosim run`` with the plant's Case B defaults, every 10th point), then
draws

- realistic-stretch.png: each cable's stretch l - L0 over the task
  (elastic cables), with the true-pose error;
- realistic-sag.png: each cable's mid-span sag over the task (sagging
  cables), with the true-pose error.

    .venv/bin/python scripts/plot_realistic.py [--out docs/figures] [--work results/realistic]

Needs target/release/cosim and build/fmus (scripts/setup.sh).
"""
import argparse
import csv
import math
import subprocess
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
COSIM = ROOT / "target" / "release" / "cosim"
FMUS = ROOT / "build" / "fmus"


def run(cable_model, quantity, csv_path):
    """Case B on `cable_model` (1 elastic, 2 sagging), recording the plant's
    `quantity`[1..8], its pose and the desired pose."""
    cmd = [
        str(COSIM), "run", "-q", "--no-fmu-logging",
        "--plant", str(FMUS / "cogiro_plant.fmu"),
        "--controller", str(FMUS / "cogiro_controller.fmu"),
        "--preset-controller", str(ROOT / "presets" / "elastic.txt"),
        "--set", "plant.payload_enabled=true",
        "--set", f"plant.cable_model={cable_model}",
        "--set", "controller.feedback=1",
        "--set", "controller.stretch_compensation=true",
        "--stop", "108.30885286770429",
        "--record", f"plant.{quantity}", "--record", "plant.pose",
        "--record", "controller.pose_desired", "--record", "plant.payload_attached",
        "--record-every", "10", "--csv", str(csv_path),
    ]
    subprocess.run(cmd, check=True, capture_output=True)
    with open(csv_path, newline="") as f:
        reader = csv.reader(f)
        col = {n: i for i, n in enumerate(next(reader))}
        rows = [[float(x) for x in r] for r in reader]
    t = [r[col["time"]] for r in rows]
    series = [[1e3 * r[col[f"plant.{quantity}[{i}]"]] for r in rows] for i in range(1, 9)]
    error = [
        1e3 * math.sqrt(sum((r[col[f"plant.pose[{j}]"]] - r[col[f"controller.pose_desired[{j}]"]]) ** 2 for j in (1, 2, 3)))
        for r in rows
    ]
    return t, series, error


def figure(t, series, error, ylabel, title, path):
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(10, 6.5), sharex=True,
                                      gridspec_kw={"height_ratios": [2, 1]})
    for i, s in enumerate(series):
        top.plot(t, s, lw=0.8, label=f"cable {i + 1}")
    top.set_ylabel(ylabel)
    top.set_title(title)
    top.grid(True, alpha=0.3)
    top.legend(ncol=4, fontsize=8)
    bottom.semilogy(t, [max(e, 1e-3) for e in error], lw=0.8, color="k")
    bottom.set_ylabel("true-pose error [mm]")
    bottom.set_xlabel("time [s]")
    bottom.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=str(ROOT / "docs" / "figures"))
    ap.add_argument("--work", default=str(ROOT / "results" / "realistic"))
    a = ap.parse_args()
    out, work = Path(a.out), Path(a.work)
    out.mkdir(parents=True, exist_ok=True)
    work.mkdir(parents=True, exist_ok=True)
    t, s, e = run(1, "cable_stretch", work / "elastic.csv")
    figure(t, s, e, "cable stretch l - L0 [mm]",
           "Case B, elastic cables, encoder feedback with stretch compensation, elastic gains",
           out / "realistic-stretch.png")
    t, s, e = run(2, "cable_sag", work / "sagging.csv")
    figure(t, s, e, "mid-span sag [mm]",
           "Case B, sagging cables, encoder feedback with stretch compensation, elastic gains",
           out / "realistic-sag.png")
    print(f"wrote {out / 'realistic-stretch.png'} and {out / 'realistic-sag.png'}")


if __name__ == "__main__":
    main()
