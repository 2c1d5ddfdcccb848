"""A small Monte Carlo sweep: local Dask cluster == serial, an external
cluster (separate scheduler and worker processes) == serial, failures reported."""
import csv
import math
import os
import signal
import socket
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import sweep
from conftest import ROOT

KW = dict(case="b", preset="tuned", step=1e-3, stop=1.5)


@pytest.fixture(scope="module")
def samples():
    return sweep.make_samples(2, [0.0, 121.0], uncertainty=0.2, seed=3, attach_time=0.5)


def _strip(results):
    return [{k: v for k, v in r.items() if k not in ("pid", "instance_runs", "wall_s")}
            for r in results]


def test_samples_are_reproducible(samples):
    again = sweep.make_samples(2, [0.0, 121.0], uncertainty=0.2, seed=3, attach_time=0.5)
    assert again == samples
    assert len(samples) == 4
    s = samples[3]
    assert math.isclose(s["plant"]["payload_chi_p"][9] - s["plant"]["chi_p"][9], 121.0)


def test_dask_equals_serial(fmus, samples):
    serial = sweep.run_sweep(samples, None, *fmus, progress=False, **KW)
    with sweep.local_client(2) as client:
        dist = sweep.run_sweep(samples, client, *fmus, progress=True, **KW)
    assert all(r["ok"] for r in serial), serial
    assert _strip(dist) == _strip(serial)  # bit-identical metrics
    # instances reused: one ClosedLoop per process, fmi2Reset between runs
    assert max(r["instance_runs"] for r in serial) == len(samples)
    assert max(r["instance_runs"] for r in dist) >= 2
    assert len({r["pid"] for r in dist}) <= 2
    rows = sweep.summarize(serial)
    print("\n" + sweep.format_table(rows))
    # the payload makes the error worse
    assert rows[1]["worst_pos_error_mm"] > rows[0]["worst_pos_error_mm"]


def test_cli_serial_outputs(fmus, tmp_path):
    rc = sweep.main(["--serial", "--samples", "1", "--payload", "0", "60", "--stop", "0.5",
                     "--attach-time", "0.2", "--out", str(tmp_path)])
    assert rc == 0
    for f in ("runs.csv", "summary.csv", "worst_error_vs_payload.png"):
        assert (tmp_path / f).stat().st_size > 0


# ---------------------------------------------------------------------------
# a real cluster: a scheduler and two workers as separate processes on loopback,
# started in a temporary folder that holds no copy of the repository

SWEEP = Path(__file__).resolve().parent.parent / "sweep.py"
CLUSTER_WAIT = 60.0  # s for the scheduler to listen and the workers to join


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _stop(procs):
    """End the processes this test started (each its own process group, so a
    worker's nanny and its child go together), forcefully if they linger."""
    for p in procs:
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGTERM)
    for p in procs:
        try:
            p.wait(timeout=15)
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
            p.wait(timeout=15)


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    dask = Path(sys.executable).parent / "dask"
    if not dask.exists():
        pytest.fail(f"{dask} not found: install distributed (scripts/setup.sh)")
    base = tmp_path_factory.mktemp("cluster")
    port = _free_port()
    address = f"tcp://127.0.0.1:{port}"
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    procs, logs = [], []

    def start(name, args):
        d = base / name
        d.mkdir()
        log = open(d / "log.txt", "w")
        logs.append(log)
        procs.append(subprocess.Popen([str(dask), *args], cwd=d, env=env, stdout=log,
                                      stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                      start_new_session=True))

    try:
        start("scheduler", ["scheduler", "--host", "127.0.0.1", "--port", str(port),
                            "--no-dashboard"])
        for i in (1, 2):
            start(f"worker{i}", ["worker", address, "--name", f"worker{i}", "--nworkers", "1",
                                 "--nthreads", "1", "--no-dashboard", "--local-directory", "."])
        from distributed import Client

        try:
            with Client(address, timeout=CLUSTER_WAIT) as client:
                client.wait_for_workers(2, timeout=CLUSTER_WAIT)
        except (OSError, TimeoutError) as e:
            for log in logs:
                log.flush()
            tails = "\n".join(f"--- {p.parent.name}:\n" + p.read_text()[-1500:]
                              for p in sorted(base.glob("*/log.txt")))
            pytest.fail(f"the Dask cluster at {address} did not come up ({e}):\n{tails}")
        yield address, base
    finally:
        _stop(procs)
        for log in logs:
            log.close()


def _sweep_cli(args, cwd, timeout=300):
    return subprocess.run([sys.executable, str(SWEEP), *args], cwd=cwd, capture_output=True,
                          text=True, timeout=timeout, stdin=subprocess.DEVNULL)


def _runs(path):
    with open(path, newline="") as f:
        return [{k: v for k, v in r.items() if k not in ("pid", "instance_runs", "wall_s")}
                for r in csv.DictReader(f)]


SMALL = ["--samples", "2", "--payload", "0", "121", "--stop", "1.0", "--attach-time", "0.5",
         "--seed", "3"]


def test_sweep_on_external_cluster_equals_serial(fmus, cluster, tmp_path):
    address, base = cluster
    plant, controller = (f"--plant={fmus[0]}", f"--controller={fmus[1]}")
    dist = _sweep_cli([*SMALL, plant, controller, "--scheduler", address,
                       "--out", str(tmp_path / "dist")], cwd=tmp_path)
    assert dist.returncode == 0, dist.stderr[-3000:]
    serial = _sweep_cli([*SMALL, plant, controller, "--serial", "--out", str(tmp_path / "serial")],
                        cwd=tmp_path)
    assert serial.returncode == 0, serial.stderr[-3000:]
    d, s = _runs(tmp_path / "dist" / "runs.csv"), _runs(tmp_path / "serial" / "runs.csv")
    assert len(d) == 4 and all(r["ok"] == "True" for r in d), d
    assert d == s  # the CSVs hold repr() of every metric: equal text is equal bits
    # the runs ran on the workers, in their own folders, not in this process
    with open(tmp_path / "dist" / "runs.csv", newline="") as f:
        pids = {r["pid"] for r in csv.DictReader(f)}
    assert str(os.getpid()) not in pids
    assert not (base / "worker1" / "presets").exists()


def test_sweep_with_failed_runs_exits_nonzero(fmus, cluster, tmp_path):
    """Every run fails (a +-300 % perturbation gives negative inertias, which
    the plant refuses): the sweep says so on stderr and exits 1."""
    address, _ = cluster
    r = _sweep_cli(["--samples", "2", "--payload", "0", "--stop", "0.2", "--uncertainty", "3",
                    f"--plant={fmus[0]}", f"--controller={fmus[1]}", "--scheduler", address,
                    "--out", str(tmp_path / "out")], cwd=tmp_path)
    assert r.returncode == 1, (r.returncode, r.stderr[-3000:])
    assert "error: 2 of 2 runs failed:" in r.stderr, r.stderr[-3000:]
    assert "run 0 (payload 0 kg): plant:" in r.stderr, r.stderr[-3000:]


# ---------------------------------------------------------------------------
# cosim compare on Dask (scripts/compare_dask.py): the same matrix as cosim
# compare run here, one task per controller

COMPARE_DASK = Path(__file__).resolve().parent.parent / "compare_dask.py"
COMPARE_ARGS = ["--cases", "a,b", "--masses", "121", "--stop", "3"]
COMPARED = "tuned NTSM,computed torque,elastic NTSM"


def _compare_here(tmp_path):
    out = tmp_path / "here"
    r = subprocess.run([str(ROOT / "target" / "release" / "cosim"), "compare", "--only", COMPARED,
                        *COMPARE_ARGS, "--out", str(out), "-q"], cwd=ROOT, capture_output=True,
                       text=True, timeout=600)
    assert r.returncode == 0, r.stderr[-3000:]
    return out


def _same_matrix(dask_out, here_out):
    """The same runs in the same order with the same figures (all but each
    run's wall time, the last column), and the same table."""
    def rows(path):
        return [line.rsplit(",", 1)[0] for line in (path / "runs.csv").read_text().splitlines()]

    assert rows(dask_out) == rows(here_out)
    assert len(rows(here_out)) == 1 + 3 * 2
    assert (dask_out / "table.md").read_text() == (here_out / "table.md").read_text()


def test_compare_on_a_local_cluster_equals_cosim_compare(fmus, tmp_path):
    out = tmp_path / "dask"
    r = subprocess.run([sys.executable, str(COMPARE_DASK), "--only", COMPARED, *COMPARE_ARGS,
                        "--out", str(out)], cwd=ROOT, capture_output=True, text=True, timeout=600,
                       stdin=subprocess.DEVNULL)
    assert r.returncode == 0, r.stderr[-3000:]
    _same_matrix(out, _compare_here(tmp_path))


def test_compare_on_an_external_cluster_equals_cosim_compare(fmus, cluster, tmp_path):
    """The workers run in folders that hold no copy of the repository: the
    binary, the FMUs and the presets travel with the tasks."""
    address, _ = cluster
    out = tmp_path / "dask"
    r = subprocess.run([sys.executable, str(COMPARE_DASK), "--scheduler", address, "--only", COMPARED,
                        *COMPARE_ARGS, "--out", str(out)], cwd=tmp_path, capture_output=True,
                       text=True, timeout=600, stdin=subprocess.DEVNULL)
    assert r.returncode == 0, r.stderr[-3000:]
    _same_matrix(out, _compare_here(tmp_path))
