#!/usr/bin/env python3
"""``cosim compare`` on a Dask cluster: the controller comparison's matrix,
one task per controller, each a ``cosim compare --only NAME`` run through the
Rust master on a worker.

Everything a task needs travels with it, as for scripts/sweep.py: the
``cosim`` binary, the FMUs of build/fmus, the preset files of presets/ and
the ``--row`` files, as bytes scattered to the workers once; a worker lays
them out as the workspace in a temporary folder and runs ``cosim`` there
(cosim reads a workspace file from its working directory first). So a
cluster needs no shared file system and no copy of the repository, only
workers of this machine's platform (the binary is this machine's, Linux
x86-64 here) with the Python packages of scripts/requirements.txt.

The outcome is what ``cosim compare`` writes with the same arguments, in the
same order: ``runs.csv`` (one line per run; the ``wall_s`` column is each
run's wall time on its worker) and ``table.md``, the tables of the tasks
joined under one header.

Usage::

    python scripts/compare_dask.py --out results/compare-dask [cosim compare options]
    python scripts/compare_dask.py --scheduler tcp://host:8786 --cases b --masses 121 --row realistic
"""

from __future__ import annotations

import argparse
import hashlib
import os
import stat
import subprocess
import sys
import tempfile
import time as _time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
COSIM = ROOT / "target" / "release" / "cosim"
CONTROLLERS = ROOT / "presets" / "controllers.txt"


def controller_names(path: Path) -> list:
    """The names of a controller list (``name = preset file`` lines)."""
    names = []
    for line in path.read_text().splitlines():
        line = line.split("#", 1)[0].strip()
        if line:
            names.append(line.split("=", 1)[0].strip())
    return names


def bundle(rows) -> dict:
    """{relative path: bytes} of what the tasks run: the cosim binary, the
    FMUs, every preset file and the ``--row`` files inside the workspace."""
    files = {"cosim": COSIM}
    for p in sorted((ROOT / "build" / "fmus").glob("*.fmu")):
        files[str(p.relative_to(ROOT))] = p
    for p in sorted((ROOT / "presets").glob("*.txt")):
        files[str(p.relative_to(ROOT))] = p
    for r in rows:
        p = Path(r)
        if r in ("rigid", "realistic"):
            continue
        p = p if p.is_absolute() else ROOT / p
        try:
            files[str(p.resolve().relative_to(ROOT))] = p
        except ValueError:
            raise SystemExit(f"--row {r}: only files inside the workspace ({ROOT}) travel to the workers")
    missing = [str(p) for p in files.values() if not p.exists()]
    if missing:
        raise SystemExit(f"missing {', '.join(missing)}: run scripts/setup.sh")
    return {k: p.read_bytes() for k, p in files.items()}


def _workspace(files: dict) -> Path:
    """The files laid out as the workspace, once per process and content."""
    digest = hashlib.sha256()
    for k in sorted(files):
        digest.update(k.encode())
        digest.update(hashlib.sha256(files[k]).digest())
    d = Path(tempfile.gettempdir()) / f"cogiro-compare-{os.getpid()}-{digest.hexdigest()[:16]}"
    if not (d / "cosim").exists():
        for rel, blob in files.items():
            p = d / rel
            p.parent.mkdir(parents=True, exist_ok=True)
            p.write_bytes(blob)
        (d / "cosim").chmod((d / "cosim").stat().st_mode | stat.S_IXUSR)
    return d


def run_task(files: dict, controllers: str, name: str, args: list) -> tuple:
    """One controller's part of the matrix on this worker: (runs.csv, table.md)."""
    ws = _workspace(files)
    with tempfile.TemporaryDirectory() as out:
        cmd = [str(ws / "cosim"), "compare", "--controllers", controllers, "--only", name,
               "--jobs", "1", "--out", out, "-q", *args]
        r = subprocess.run(cmd, cwd=ws, capture_output=True, text=True)
        if r.returncode != 0:
            raise RuntimeError(f"{name}: cosim compare failed ({r.returncode}): {r.stderr[-2000:]}")
        return (Path(out, "runs.csv").read_text(), Path(out, "table.md").read_text())


def merge(parts) -> tuple:
    """The runs.csv and table.md of the tasks, in their order, under one header."""
    csv_head, table_head = None, None
    csv_lines, table_lines = [], []
    for runs, table in parts:
        head, *lines = runs.splitlines()
        if csv_head not in (None, head):
            raise RuntimeError("the tasks' runs.csv headers differ")
        csv_head = head
        csv_lines += lines
        t = table.splitlines()
        # cosim's table: an empty line, the header, the rule, one line per run.
        if table_head not in (None, t[:3]):
            raise RuntimeError("the tasks' tables differ in their columns")
        table_head = t[:3]
        table_lines += t[3:]
    return ("\n".join([csv_head, *csv_lines]) + "\n", "\n".join([*table_head, *table_lines]) + "\n")


def run(args: list, controllers: Path, only: list, client) -> tuple:
    """The matrix of ``cosim compare`` options ``args`` on the Dask ``client``."""
    names = only or controller_names(controllers)
    rows = [args[i + 1] for i, a in enumerate(args) if a == "--row" and i + 1 < len(args)]
    files = client.scatter(bundle(rows), broadcast=True)
    rel = str(controllers.resolve().relative_to(ROOT))
    futures = [client.submit(run_task, files, rel, n, args, pure=False) for n in names]
    return merge(client.gather(futures))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 epilog="Other options go to cosim compare (--cases, --masses, "
                                 "--samples, --uncertainty, --seed, --row, --stop).")
    ap.add_argument("--scheduler", default=None, help="address of a Dask scheduler (default: a local cluster)")
    ap.add_argument("--workers", type=int, default=2, help="local cluster size (default 2)")
    ap.add_argument("--controllers", default=str(CONTROLLERS), help="controller list (inside the workspace)")
    ap.add_argument("--only", default="", help="only these controllers, comma separated")
    ap.add_argument("--out", default=str(ROOT / "results" / "compare-dask"))
    a, rest = ap.parse_known_args(argv)
    if __name__ == "__main__":  # the workers import the module's functions
        import compare_dask as mod
        return mod.main(argv)
    from sweep import connect

    only = [n.strip() for n in a.only.split(",") if n.strip()]
    t0 = _time.perf_counter()
    with connect(a.scheduler, a.workers) as client:
        if a.scheduler:
            client.upload_file(str(Path(__file__).resolve()))
        runs, table = run(rest, Path(a.controllers), only, client)
    wall = _time.perf_counter() - t0
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "runs.csv").write_text(runs)
    (out / "table.md").write_text(table)
    print(table, end="")
    n = len(runs.splitlines()) - 1
    failed = sum(1 for line in runs.splitlines()[1:] if ",ok," not in line)
    print(f"{n} runs ({failed} failed) in {wall:.1f} s on the cluster: {60 * n / wall:.1f} runs per "
          f"minute; wrote {out / 'runs.csv'} and {out / 'table.md'}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
