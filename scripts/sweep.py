#!/usr/bin/env python3
"""Monte Carlo sweep of the CoGiRo closed loop on Dask.

Each sample perturbs the *plant* (the controller keeps its nominal model and
adapts): the platform's inertial parameters ``chi_p`` and the winch parameters
``Ia``, ``Fv``, ``Fc`` (their nominal values are the plant FMU's start values,
Tables 2 and 3 of the paper) are multiplied element-wise by ``1 + u U(-1, 1)``
(``--uncertainty u``, default 0.2), and the payload mass is one of
``--payload`` (kg; the payload's inertial contribution ``payload_chi_p - chi_p``
of the FMU, a 121 kg payload, is scaled by mass/121). Case B schedule: the
payload is attached at ``--attach-time`` and released at ``--release-time``
(defaults: the FMU's, the trajectory's x3 and x6; a short sweep sets an early
attach time so that the payload is felt).

Workers keep one plant and one controller instance each (instantiated once per
worker, ``fmi2Reset`` between runs). Everything a run needs travels with the
task: the start values, the preset's contents (read on this machine) and the
FMUs as bytes (scattered to the workers once), so a remote cluster needs no
shared file system and no copy of the repository; it only needs the same Python
packages (``scripts/requirements.txt``); this module and cosim_fmpy.py are
uploaded to it. A sweep with failed runs lists them on stderr and exits 1.

Usage::

    python scripts/sweep.py --samples 40 --payload 0 60 121 180 --out results/sweep
    python scripts/sweep.py --scheduler tcp://host:8786 ...   # an existing cluster
    python scripts/sweep.py --serial ...                      # no Dask, one process

Writes ``runs.csv`` (one line per sample), ``summary.csv`` (per payload mass)
and ``worst_error_vs_payload.png`` into ``--out``; prints the summary table.
"""

from __future__ import annotations

import argparse
import hashlib
import math
import os
import sys
import tempfile
import time as _time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import cosim_fmpy  # noqa: E402
from cosim_fmpy import PLANT_FMU, CONTROLLER_FMU, ClosedLoop, ROOT  # noqa: E402

#: The perturbed plant parameters: the platform's inertial parameters with and
#: without the payload (Table 2) and the winch parameters (Table 3).
PLATFORM = ("chi_p", "payload_chi_p")
WINCH = ("Ia", "Fv", "Fc")
#: The payload mass the FMU's payload_chi_p holds [kg] is its last element
#: minus chi_p's (the mass is the 10th inertial parameter, eq. 13).
MASS = 9

METRICS = ["max_pos_error_mm", "rms_pos_error_mm", "max_ori_error_deg",
           "max_tension_N", "min_tension_N", "saturated_steps", "final_mass_estimate_kg"]


def nominal_plant(plant=PLANT_FMU) -> dict:
    """The nominal values of the perturbed parameters: the plant FMU's start
    values (its modelDescription), ``{name: np.ndarray}``."""
    from fmpy import read_model_description

    return {name: np.array(values) for name, values in
            cosim_fmpy.start_values(read_model_description(str(plant)), PLATFORM + WINCH).items()}


def make_samples(n, payload_masses, uncertainty=0.2, seed=1, attach_time=None,
                 release_time=None, plant=PLANT_FMU):
    """``n`` samples per payload mass; each sample is a dict of plant start values,
    the nominal ones (:func:`nominal_plant` of ``plant``) perturbed."""
    nominal = nominal_plant(plant)
    chi_p, payload = nominal["chi_p"], nominal["payload_chi_p"]
    payload_mass = payload[MASS] - chi_p[MASS]
    rng = np.random.default_rng(seed)
    samples = []
    for m in payload_masses:
        for _ in range(n):
            f = lambda k: 1.0 + uncertainty * rng.uniform(-1.0, 1.0, k)  # noqa: E731
            chi = chi_p * f(len(chi_p))
            delta = (payload - chi_p) * (m / payload_mass)
            params = {"chi_p": chi.tolist(), "payload_chi_p": (chi + delta).tolist()}
            for name in WINCH:
                params[name] = (nominal[name] * f(len(nominal[name]))).tolist()
            if attach_time is not None:
                params["payload_attach_time"] = float(attach_time)
            if release_time is not None:
                params["payload_release_time"] = float(release_time)
            samples.append({"id": len(samples), "payload_mass": float(m), "plant": params})
    return samples


# one ClosedLoop per process (a Dask worker with one thread, or the serial run)
_LOOPS: dict = {}


def _materialize(blob: bytes, name: str) -> str:
    digest = hashlib.sha256(blob).hexdigest()[:16]
    d = Path(tempfile.gettempdir()) / f"cogiro-sweep-{os.getpid()}"
    d.mkdir(exist_ok=True)
    p = d / f"{name}-{digest}.fmu"
    if not p.exists():
        p.write_bytes(blob)
    return str(p)


def _loop_for(plant, controller):
    """The process's ClosedLoop for these FMUs (paths, or bytes), created once."""
    if isinstance(plant, bytes):
        plant = _materialize(plant, "cogiro_plant")
    if isinstance(controller, bytes):
        controller = _materialize(controller, "cogiro_controller")
    key = (str(plant), str(controller))
    loop = _LOOPS.get(key)
    if loop is None:
        loop = ClosedLoop(plant, controller)
        loop.runs = 0
        _LOOPS[key] = loop
    return loop


def metrics(res) -> dict:
    e = res["controller.tracking_error"]
    pos = np.linalg.norm(e[:, :3], axis=1) * 1e3
    ori = np.degrees(np.linalg.norm(e[:, 3:6], axis=1))
    tens = res["plant.tension"]
    return {
        "max_pos_error_mm": float(np.max(pos)),
        "rms_pos_error_mm": float(np.sqrt(np.mean(pos ** 2))),
        "max_ori_error_deg": float(np.max(ori)),
        "max_tension_N": float(np.max(tens)),
        "min_tension_N": float(np.min(tens)),
        "saturated_steps": int(np.sum(res["controller.tension_status"] != 0)),
        "final_mass_estimate_kg": float(res["controller.chi_hat[10]"][-1]),
    }


def run_sample(sample, plant, controller, case="b", preset="tuned", step=1e-3, stop=None):
    """Run one sample on the process's (reused) instances; returns a flat dict."""
    loop = _loop_for(plant, controller)
    loop.runs += 1
    out = {"id": sample["id"], "payload_mass": sample["payload_mass"], "pid": os.getpid(),
           "instance_runs": loop.runs, "ok": True, "error": ""}
    try:
        res = loop.run(case=case, preset=preset, step=step, stop=stop,
                       plant_params=sample["plant"])
        out.update(metrics(res))
        out["wall_s"] = res.wall_time
    except Exception as exc:  # a failed run is a result too (e.g. a slack cable)
        out.update({k: math.nan for k in METRICS})
        out.update(ok=False, error=str(exc)[:200], wall_s=math.nan)
    return out


def run_sweep(samples, client=None, plant=PLANT_FMU, controller=CONTROLLER_FMU, progress=True,
              **run_kw):
    """All samples, serially in this process (client=None) or on a Dask client.
    Returns the list of result dicts sorted by sample id.

    Everything a run needs travels with its task: the samples' start values, the
    controller preset's contents (read here, from a name or a file) and the FMUs'
    bytes, so that a worker resolves no path of this machine."""
    run_kw = dict(run_kw)
    run_kw["preset"] = cosim_fmpy.load_preset(run_kw.get("preset", "tuned"))
    results = []
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(samples), unit="run", desc="sweep")
    if client is None:
        for s in samples:
            results.append(run_sample(s, str(plant), str(controller), **run_kw))
            if bar:
                bar.update(1)
    else:
        from distributed import as_completed

        pf, cf = client.scatter([Path(plant).read_bytes(), Path(controller).read_bytes()],
                                broadcast=True)
        futs = [client.submit(run_sample, s, pf, cf, pure=False, key=f"cogiro-run-{s['id']}",
                              **run_kw) for s in samples]
        for fut in as_completed(futs):
            results.append(fut.result())
            if bar:
                bar.update(1)
    if bar:
        bar.close()
    return sorted(results, key=lambda r: r["id"])


def local_client(n_workers=2):
    """A small local cluster: processes, one thread each (one FMU pair per worker)."""
    from distributed import Client, LocalCluster

    cluster = LocalCluster(n_workers=n_workers, threads_per_worker=1, processes=True,
                           dashboard_address=None, silence_logs=40)
    return Client(cluster)


def connect(scheduler=None, n_workers=2, wait=60.0):
    """A client of the scheduler at ``scheduler`` (waiting up to ``wait`` s for a
    worker, then uploading this module and cosim_fmpy.py to the workers), or of a
    new local cluster of ``n_workers`` processes. The workers get the connection
    lists too (master/connections/*.txt), which they do not have otherwise."""
    from distributed import Client

    if scheduler:
        client = Client(scheduler, timeout=wait)
        try:
            client.wait_for_workers(1, timeout=wait)
        except TimeoutError as e:
            client.close()
            raise RuntimeError(f"no Dask worker joined the scheduler {scheduler} within "
                               f"{wait:g} s (start one: dask worker {scheduler})") from e
        here = Path(__file__).resolve().parent
        # The connection lists first: cosim_fmpy reads them beside itself there.
        for name in ("CONNECTIONS", "ENCODER_CONNECTIONS", "SENSORS_CONNECTIONS"):
            client.upload_file(str(getattr(cosim_fmpy, name)))
        client.upload_file(str(here / "cosim_fmpy.py"))
        client.upload_file(str(here / "sweep.py"))
        return client
    return local_client(n_workers)


def failures(results) -> str:
    """A report of the failed runs (empty if none): how many, and their errors."""
    failed = [r for r in results if not r["ok"]]
    if not failed:
        return ""
    lines = [f"{len(failed)} of {len(results)} runs failed:"]
    lines += [f"  run {r['id']} (payload {r['payload_mass']:g} kg): {r['error']}"
              for r in failed[:10]]
    if len(failed) > 10:
        lines.append(f"  ... and {len(failed) - 10} more (see runs.csv)")
    return "\n".join(lines)


def summarize(results):
    """Per payload mass: runs, failures, mean and worst of each error metric."""
    rows = []
    for m in sorted({r["payload_mass"] for r in results}):
        rs = [r for r in results if r["payload_mass"] == m]
        ok = [r for r in rs if r["ok"]]
        pe = np.array([r["max_pos_error_mm"] for r in ok]) if ok else np.array([math.nan])
        oe = np.array([r["max_ori_error_deg"] for r in ok]) if ok else np.array([math.nan])
        rows.append({
            "payload_mass": m, "runs": len(rs), "failed": len(rs) - len(ok),
            "mean_max_pos_error_mm": float(np.mean(pe)), "worst_pos_error_mm": float(np.max(pe)),
            "worst_ori_error_deg": float(np.max(oe)),
            "worst_max_tension_N": float(max((r["max_tension_N"] for r in ok), default=math.nan)),
            "worst_min_tension_N": float(min((r["min_tension_N"] for r in ok), default=math.nan)),
        })
    return rows


def format_table(rows) -> str:
    cols = list(rows[0].keys())
    head = " ".join(f"{c:>22}" for c in cols)
    lines = [head, "-" * len(head)]
    for r in rows:
        lines.append(" ".join(f"{r[c]:>22.4g}" if isinstance(r[c], float) else f"{r[c]:>22}"
                              for c in cols))
    return "\n".join(lines)


def write_rows(path, rows):
    import csv

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)


def plot_worst_case(results, rows, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 4))
    ok = [r for r in results if r["ok"]]
    ax.scatter([r["payload_mass"] for r in ok], [r["max_pos_error_mm"] for r in ok], s=12,
               alpha=0.5, label="each run (max over time)")
    ax.plot([r["payload_mass"] for r in rows], [r["worst_pos_error_mm"] for r in rows], "o-",
            color="C3", label="worst case")
    ax.set_xlabel("payload mass [kg]")
    ax.set_ylabel("max position error [mm]")
    ax.set_title("Monte Carlo: worst-case position error vs payload")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description="Monte Carlo sweep of the CoGiRo closed loop on Dask")
    ap.add_argument("--samples", type=int, default=10, help="samples per payload mass (default 10)")
    ap.add_argument("--payload", type=float, nargs="+", default=[0, 60, 121, 180],
                    help="payload masses [kg] (default 0 60 121 180)")
    ap.add_argument("--uncertainty", type=float, default=0.2, help="relative uncertainty (default 0.2)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--case", default="b", choices=["a", "b"])
    ap.add_argument("--preset", default="tuned")
    ap.add_argument("--step", type=float, default=1e-3)
    ap.add_argument("--stop", type=float, default=None, help="stop time (default: whole trajectory)")
    ap.add_argument("--attach-time", type=float, default=None)
    ap.add_argument("--release-time", type=float, default=None)
    ap.add_argument("--scheduler", default=None, help="address of a Dask scheduler (default: local cluster)")
    ap.add_argument("--workers", type=int, default=2, help="local cluster size (default 2)")
    ap.add_argument("--serial", action="store_true", help="run in this process, no Dask")
    ap.add_argument("--plant", default=str(PLANT_FMU))
    ap.add_argument("--controller", default=str(CONTROLLER_FMU))
    ap.add_argument("--out", default=str(ROOT / "results" / "sweep"))
    a = ap.parse_args(argv)
    if __name__ == "__main__":  # run the importable module's functions, so that the
        import sweep as mod     # workers import them (and keep their instances)
        return mod.main(argv)
    samples = make_samples(a.samples, a.payload, a.uncertainty, a.seed, a.attach_time,
                           a.release_time, a.plant)
    kw = dict(case=a.case, preset=a.preset, step=a.step, stop=a.stop)
    t0 = _time.perf_counter()
    if a.serial:
        results = run_sweep(samples, None, a.plant, a.controller, **kw)
    else:
        with connect(a.scheduler, a.workers) as client:
            results = run_sweep(samples, client, a.plant, a.controller, **kw)
    wall = _time.perf_counter() - t0
    rows = summarize(results)
    out = Path(a.out)
    write_rows(out / "runs.csv", results)
    write_rows(out / "summary.csv", rows)
    plot_worst_case(results, rows, out / "worst_error_vs_payload.png")
    print(format_table(rows))
    print(f"{len(results)} runs in {wall:.1f} s wall; wrote {out}/runs.csv, summary.csv, "
          "worst_error_vs_payload.png")
    report = failures(results)
    if report:
        print(f"error: {report}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
