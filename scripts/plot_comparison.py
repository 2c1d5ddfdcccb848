#!/usr/bin/env python3
"""Figures of the controller comparison (docs/comparison.md).

Runs the matrix with ``cosim compare`` (the table's runs: every controller of
presets/controllers.txt, Case A and Case B with 0, 60, 121 and 180 kg) and
Case A and Case B (121 kg) of each controller with ``cosim case-a|case-b``
for the time series, then draws

- comparison-error-case-a.png, comparison-error-case-b.png: the true-pose
  position error over time, every controller on one plot per case;
- comparison-payload.png: the worst position error against the payload mass;
- comparison-load-changes.png: the error peak after the payload's attach and
  release, and the time back below 1 mm;
- comparison-effort.png: the mean tension change per step (smoothness), the
  control effort (integral of |Gamma . q'|) and the saturated steps, Case B
  with 121 kg.

    .venv/bin/python scripts/plot_comparison.py [--out docs/figures] [--work results/comparison]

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
CONTROLLERS = ROOT / "presets" / "controllers.txt"


def controllers():
    """(name, preset path) of each line of presets/controllers.txt."""
    out = []
    for line in CONTROLLERS.read_text().splitlines():
        line = line.split("#")[0].strip()
        if line:
            name, preset = (p.strip() for p in line.split("=", 1))
            out.append((name, ROOT / preset))
    return out


def slug(name):
    return name.lower().replace(" ", "-")


def run_case(case, name, preset, work):
    """The CSV of ``cosim CASE --preset PRESET`` (every 10th point), run once."""
    folder = work / slug(name)
    cmd = [str(COSIM), case, "--preset", str(preset), "--out", str(folder), "-q", "--no-fmu-logging"]
    subprocess.run(cmd, check=True, capture_output=True)
    return folder / f"{case}-{preset.stem}.csv"


def position_error(path):
    """Time [s] and |p - p_d| [mm] of a case CSV."""
    with open(path, newline="") as f:
        reader = csv.reader(f)
        col = {n: i for i, n in enumerate(next(reader))}
        pose = [col[f"plant.pose[{j}]"] for j in range(1, 4)]
        desired = [col[f"controller.pose_desired[{j}]"] for j in range(1, 4)]
        t, e = [], []
        for row in reader:
            v = [float(x) for x in row]
            t.append(v[col["time"]])
            e.append(1e3 * math.sqrt(sum((v[a] - v[b]) ** 2 for a, b in zip(pose, desired))))
    return t, e


def read_runs(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(s):
    return float(s) if s not in ("", None) else math.nan


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=str(ROOT / "docs" / "figures"))
    ap.add_argument("--work", default=str(ROOT / "results" / "comparison"))
    a = ap.parse_args()
    out, work = Path(a.out), Path(a.work)
    out.mkdir(parents=True, exist_ok=True)
    work.mkdir(parents=True, exist_ok=True)
    ctrls = controllers()

    subprocess.run([str(COSIM), "compare", "--out", str(work), "-q"], check=True,
                   capture_output=True)
    runs = read_runs(work / "runs.csv")

    for case, title in (("case-a", "Case A (no payload)"), ("case-b", "Case B (121 kg attached at x3, released at x6)")):
        fig, ax = plt.subplots(figsize=(10, 4.5))
        for name, preset in ctrls:
            t, e = position_error(run_case(case, name, preset, work))
            ax.semilogy(t, [max(x, 1e-4) for x in e], label=name, lw=0.8)
        ax.set_xlabel("time [s]")
        ax.set_ylabel("true-pose position error [mm]")
        ax.set_title(title)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
        fig.tight_layout()
        fig.savefig(out / f"comparison-error-{case}.png", dpi=110)
        plt.close(fig)

    names = [n for n, _ in ctrls]
    case_b = [r for r in runs if r["case"] == "case-b" and r["status"] == "ok"]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for name in names:
        rows = sorted((number(r["payload_kg"]), number(r["max_error_mm"])) for r in case_b if r["controller"] == name)
        ax.semilogy([m for m, _ in rows], [e for _, e in rows], "o-", label=name)
    ax.set_xlabel("payload mass [kg]")
    ax.set_ylabel("max true-pose position error [mm]")
    ax.set_title("Case B: worst error against the payload mass")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(out / "comparison-payload.png", dpi=110)
    plt.close(fig)

    at121 = {r["controller"]: r for r in case_b if number(r["payload_kg"]) == 121.0}
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    x = range(len(names))
    w = 0.38
    for ax, key, label in ((axes[0], "peak_mm", "error peak [mm]"), (axes[1], "recovery_s", "time back below 1 mm [s] (0: never above)")):
        for k, (kind, shift) in enumerate((("attach", -w / 2), ("release", w / 2))):
            vals = [number(at121[n][f"{kind}_{key}"]) if n in at121 else math.nan for n in names]
            ax.bar([i + shift for i in x], [v if not math.isnan(v) else 0 for v in vals], w, label=kind)
            for i, v in enumerate(vals):
                if math.isnan(v):
                    ax.text(i + shift, 0, "not within 2 s", rotation=90, ha="center", va="bottom", fontsize=7)
        ax.set_xticks(list(x))
        ax.set_xticklabels(names, rotation=20, ha="right")
        ax.set_ylabel(label)
        ax.set_yscale("log" if key == "peak_mm" else "linear")
        ax.grid(True, axis="y", alpha=0.3)
        ax.legend()
    fig.suptitle("Case B, 121 kg: after the payload's attach and release")
    fig.tight_layout()
    fig.savefig(out / "comparison-load-changes.png", dpi=110)
    plt.close(fig)

    fig, axes = plt.subplots(1, 3, figsize=(13, 4.5))
    for ax, key, label in ((axes[0], "mean_tension_change_n", "mean tension change per step [N]"),
                           (axes[1], "control_effort_j", "control effort [J]"),
                           (axes[2], "saturation_steps", "saturated steps")):
        ax.bar(list(x), [number(at121[n][key]) if n in at121 else math.nan for n in names])
        ax.set_xticks(list(x))
        ax.set_xticklabels(names, rotation=20, ha="right")
        ax.set_ylabel(label)
        ax.grid(True, axis="y", alpha=0.3)
    fig.suptitle("Case B, 121 kg: smoothness, effort, saturations")
    fig.tight_layout()
    fig.savefig(out / "comparison-effort.png", dpi=110)
    plt.close(fig)
    print(f"wrote the figures into {out}")


if __name__ == "__main__":
    main()
