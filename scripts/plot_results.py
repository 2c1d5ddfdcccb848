#!/usr/bin/env python3
"""Figures of a CoGiRo closed-loop run, like the paper's Figs. 3-10.

Reads a CSV of either master (Rust ``cosim`` or scripts/cosim_fmpy.py: columns
``time``, ``plant.<var>``, ``controller.<var>``) and writes PNGs into ``--out``:

* ``tensions.png``          cable tensions (Figs. 3/7)
* ``torques.png``           motor torques (Figs. 4/8)
* ``position_error.png``    position error in mm (Figs. 5/9)
* ``orientation_error.png`` orientation error in deg (Figs. 6/10)
* ``parameter_estimates.png`` the controller's 34 estimates chi_hat
* ``robot_3d.png``          CoGiRo in 3D (frame, exit points, platform, cables
                            coloured by tension) at ``--instants``
* ``pick_and_place.gif``    an animation of the whole run (``--no-animation`` to skip)

Usage::

    python scripts/plot_results.py results/case-b-tuned.csv --out results/figures/
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from cosim_fmpy import PLANT_FMU, read_csv  # noqa: E402

PARAM_GROUPS = [
    ("platform inertial parameters", range(0, 10),
     ["XX", "XY", "XZ", "YY", "YZ", "ZZ", "MX", "MY", "MZ", "M"]),
    ("winch inertia Ia", range(10, 18), None),
    ("viscous friction Fv", range(18, 26), None),
    ("Coulomb friction Fc", range(26, 34), None),
]


def rotation(phi, theta, psi):
    """R = Rot(x, phi) Rot(y, theta) Rot(z, psi), eq. (1)-(2) of the paper."""
    cx, sx, cy, sy, cz, sz = np.cos(phi), np.sin(phi), np.cos(theta), np.sin(theta), np.cos(psi), np.sin(psi)
    rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    return rx @ ry @ rz


def geometry(plant_fmu=PLANT_FMU):
    """Exit points A_i (8x3, base frame) and attachment points B_i (8x3,
    platform frame) from the plant FMU's start values."""
    from fmpy import read_model_description

    md = read_model_description(str(plant_fmu))
    a, b = np.zeros((8, 3)), np.zeros((8, 3))
    for v in md.modelVariables:
        for name, arr in (("base_point[", a), ("platform_point[", b)):
            if v.name.startswith(name):
                i, k = (int(x) for x in v.name[len(name):-1].split(","))
                arr[i - 1, k - 1] = float(v.start)
    return a, b


def _case_label(path):
    s = Path(path).stem.lower()
    if "case-a" in s or "case_a" in s:
        return "Case (A)"
    if "case-b" in s or "case_b" in s:
        return "Case (B)"
    return Path(path).stem


def _lines(res, name, ylabel, title, path, scale=1.0, labels=None):
    t = res.time
    y = res[name] * scale
    fig, ax = plt.subplots(figsize=(8, 4.2))
    for j in range(y.shape[1]):
        ax.plot(t, y[:, j], lw=0.8, label=(labels[j] if labels else f"{j + 1}"))
    ax.set_xlabel("time [s]")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend(ncol=4, fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def time_figures(res, out, label):
    out = Path(out)
    files = [
        _lines(res, "plant.tension", "tension [N]", f"Cable tensions: {label}", out / "tensions.png",
               labels=[f"t{i}" for i in range(1, 9)]),
        _lines(res, "controller.torque", "torque [N.m]", f"Control input torques: {label}",
               out / "torques.png", labels=[f"τ{i}" for i in range(1, 9)]),
    ]
    e = res["controller.tracking_error"]
    for sl, scale, unit, name, labels in ((slice(0, 3), 1e3, "mm", "Position", ["x", "y", "z"]),
                                          (slice(3, 6), 180 / np.pi, "deg", "Orientation", ["φ", "θ", "ψ"])):
        fig, ax = plt.subplots(figsize=(8, 4.2))
        for j, lab in enumerate(labels):
            ax.plot(res.time, e[:, sl][:, j] * scale, lw=0.8, label=f"e_{lab}")
        ax.set_xlabel("time [s]")
        ax.set_ylabel(f"error [{unit}]")
        ax.set_title(f"{name} error: {label}")
        ax.grid(True, alpha=0.3)
        ax.legend()
        fig.tight_layout()
        p = out / f"{name.lower()}_error.png"
        fig.savefig(p, dpi=110)
        plt.close(fig)
        files.append(p)
    chi = res["controller.chi_hat"]
    fig, axes = plt.subplots(2, 2, figsize=(11, 7), sharex=True)
    for ax, (title, idx, labels) in zip(axes.flat, PARAM_GROUPS):
        for n, j in enumerate(idx):
            ax.plot(res.time, chi[:, j], lw=0.8, label=(labels[n] if labels else f"{n + 1}"))
        ax.set_title(title, fontsize=10)
        ax.grid(True, alpha=0.3)
        ax.legend(ncol=5, fontsize=7)
    for ax in axes[1]:
        ax.set_xlabel("time [s]")
    fig.suptitle(f"Parameter estimates: {label}")
    fig.tight_layout()
    p = out / "parameter_estimates.png"
    fig.savefig(p, dpi=110)
    plt.close(fig)
    files.append(p)
    return files


class Robot3D:
    """Draws CoGiRo on a 3D axis: frame, exit points A_i, platform, cables."""

    def __init__(self, a, b, t_max):
        self.a, self.b = a, b
        self.cmap = plt.get_cmap("plasma")
        self.norm = matplotlib.colors.Normalize(0.0, t_max)
        lo, hi = b.min(axis=0), b.max(axis=0)
        self.box = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1])
                             for z in (lo[2], hi[2])])
        self.edges = [(i, j) for i in range(8) for j in range(i + 1, 8)
                      if np.sum(self.box[i] != self.box[j]) == 1]

    def draw(self, ax, pose, tension, title=""):
        ax.cla()
        a = self.a
        lo, hi = a.min(axis=0), a.max(axis=0)
        # frame: the box through the exit points, posts at the corners
        for x in (lo[0], hi[0]):
            for y in (lo[1], hi[1]):
                ax.plot([x, x], [y, y], [0, hi[2]], color="0.55", lw=1.5)
        for z in (hi[2],):
            ax.plot([lo[0], hi[0], hi[0], lo[0], lo[0]], [lo[1], lo[1], hi[1], hi[1], lo[1]],
                    [z] * 5, color="0.55", lw=1.5)
        ax.plot([lo[0], hi[0], hi[0], lo[0], lo[0]], [lo[1], lo[1], hi[1], hi[1], lo[1]],
                [0] * 5, color="0.8", lw=1)
        ax.scatter(a[:, 0], a[:, 1], a[:, 2], color="k", s=12, depthshade=False)
        r = rotation(*pose[3:6])
        p = pose[:3]
        bw = p + self.b @ r.T
        box = p + self.box @ r.T
        for i, j in self.edges:
            ax.plot(*zip(box[i], box[j]), color="tab:blue", lw=1.5)
        for i in range(8):
            ax.plot(*zip(a[i], bw[i]), color=self.cmap(self.norm(tension[i])), lw=2)
        ax.set_xlim(lo[0] - 0.5, hi[0] + 0.5)
        ax.set_ylim(lo[1] - 0.5, hi[1] + 0.5)
        ax.set_zlim(0, hi[2] + 0.5)
        ax.set_box_aspect((hi[0] - lo[0] + 1, hi[1] - lo[1] + 1, hi[2] + 0.5))
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_zlabel("z [m]")
        ax.set_title(title, fontsize=9)

    def colorbar(self, fig, axes):
        sm = matplotlib.cm.ScalarMappable(norm=self.norm, cmap=self.cmap)
        fig.colorbar(sm, ax=axes, shrink=0.6, label="cable tension [N]")


def _row(res, t):
    return int(np.argmin(np.abs(res.time - t)))


def snapshots(res, out, instants, label, plant_fmu=PLANT_FMU):
    a, b = geometry(plant_fmu)
    tens = res["plant.tension"]
    robot = Robot3D(a, b, float(np.max(tens)))
    pose = res["plant.pose"]
    n = len(instants)
    cols = min(n, 3)
    rows = int(np.ceil(n / cols))
    fig = plt.figure(figsize=(5 * cols, 4.4 * rows))
    axes = []
    for k, t in enumerate(instants):
        ax = fig.add_subplot(rows, cols, k + 1, projection="3d")
        i = _row(res, t)
        robot.draw(ax, pose[i], tens[i], f"{label}, t = {res.time[i]:.1f} s")
        axes.append(ax)
    robot.colorbar(fig, axes)
    p = Path(out) / "robot_3d.png"
    fig.savefig(p, dpi=100)
    plt.close(fig)
    return p


def animation(res, out, label, frame_dt=1.0, fps=10, plant_fmu=PLANT_FMU, name="pick_and_place.gif"):
    from matplotlib.animation import FuncAnimation, PillowWriter

    a, b = geometry(plant_fmu)
    tens = res["plant.tension"]
    pose = res["plant.pose"]
    robot = Robot3D(a, b, float(np.max(tens)))
    times = np.arange(res.time[0], res.time[-1] + 1e-9, frame_dt)
    rows = [_row(res, t) for t in times]
    fig = plt.figure(figsize=(6, 5))
    ax = fig.add_subplot(111, projection="3d")
    robot.colorbar(fig, [ax])
    attached = res["plant.payload_attached"] if "plant.payload_attached" in res.columns else None

    def frame(k):
        i = rows[k]
        extra = ""
        if attached is not None and attached[i] > 0.5:
            extra = " (payload attached)"
        robot.draw(ax, pose[i], tens[i], f"{label}, t = {res.time[i]:5.1f} s{extra}")
        return []

    anim = FuncAnimation(fig, frame, frames=len(rows), blit=False)
    p = Path(out) / name
    anim.save(p, writer=PillowWriter(fps=fps), dpi=70)
    plt.close(fig)
    return p


def main(argv=None):
    ap = argparse.ArgumentParser(description="Figures (PNG) and an animation (GIF) of a CoGiRo run")
    ap.add_argument("csv", help="CSV of the Rust or the Python master")
    ap.add_argument("--out", default="results/figures", help="output folder")
    ap.add_argument("--label", default=None, help="case label in the titles (default: from the file name)")
    ap.add_argument("--instants", type=float, nargs="+", default=None,
                    help="times of the 3D pictures (default: 6 instants over the run)")
    ap.add_argument("--no-animation", action="store_true")
    ap.add_argument("--frame-dt", type=float, default=1.0, help="simulated seconds per GIF frame")
    ap.add_argument("--fps", type=int, default=10)
    ap.add_argument("--plant", default=str(PLANT_FMU), help="plant FMU (geometry for the 3D pictures)")
    a = ap.parse_args(argv)
    res = read_csv(a.csv)
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    label = a.label or _case_label(a.csv)
    files = time_figures(res, out, label)
    instants = a.instants or list(np.linspace(res.time[0], res.time[-1], 6))
    files.append(snapshots(res, out, instants, label, a.plant))
    if not a.no_animation:
        files.append(animation(res, out, label, a.frame_dt, a.fps, a.plant))
    for f in files:
        print("wrote", f)
    return 0


if __name__ == "__main__":
    sys.exit(main())
