#!/usr/bin/env python3
"""Closed-loop co-simulation of CoGiRo in Python with fmpy's ``FMU2Slave``.

The master joins ``cogiro_plant.fmu`` and ``cogiro_controller.fmu`` exactly as
the Rust master (``cosim run``, master/README.md) does, so that both give the
same numbers:

* initialization: ``fmi2SetupExperiment(t0, stop)`` (no tolerance), start
  values, ``fmi2EnterInitializationMode``, one exchange,
  ``fmi2ExitInitializationMode``, one more exchange, record the row at t0;
* at every communication point t_k: read the plant's ``pose``/``velocity``
  (no direct feedthrough: the state at t_k) -> set the controller's inputs ->
  read the controller's ``torque`` (direct feedthrough, computed at t_k) ->
  set the plant's ``torque`` -> record -> ``fmi2DoStep(t_k, h)`` on both FMUs,
  both from the same t_k (plant first, then controller);
* ``coupling="jacobi"`` (``--coupling jacobi``; libcosim's and ecos's scheme):
  the same initialization, then after ``fmi2ExitInitializationMode`` one
  Jacobi exchange (every connected output read, then every input set) before
  the row at t0; at every step both FMUs ``fmi2DoStep(t_k, h)`` with the inputs
  they hold, then one Jacobi exchange, then the row at t_{k+1}: each FMU sees
  the other's outputs one step late. Agrees with libcosim and ecos to round-off
  (their time arithmetic differs; scripts/tests/test_cross_masters.py);
* times are ``t0 + k h`` (no drift); the number of steps is
  ``round((stop - t0)/h)`` when that is an integer to 1e-9, otherwise the last
  step is shortened to land on ``stop``; each step size is ``t_{k+1} - t_k``.

Usage as a module::

    from cosim_fmpy import run_closed_loop
    res = run_closed_loop("build/fmus/cogiro_plant.fmu",
                          "build/fmus/cogiro_controller.fmu",
                          case="b", preset="tuned", step=1e-3, stop=20)
    res.time, res["plant.pose[1]"], res.columns, res.data

As a CLI::

    python scripts/cosim_fmpy.py case-b --preset tuned --stop 20 --csv out.csv

The CLI does the Rust ``cosim case-b`` work: the summary inputs
(:data:`SUMMARY_INPUTS`) read at every communication point, the
:data:`RECORDED` variables every ``--csv-every`` points (default 10). It keeps
the monitored series (16 values per point) and prints the max position error
from it; the Rust master reduces the same values online into its summary.
"""

from __future__ import annotations

import argparse
import ctypes
import math
import os
import re
import shutil
import sys
import tempfile
import time as _time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2Real, fmi2Integer, fmi2Boolean, fmi2ValueReference

ROOT = Path(__file__).resolve().parent.parent
FMU_DIR = ROOT / "build" / "fmus"
PLANT_FMU = FMU_DIR / "cogiro_plant.fmu"
CONTROLLER_FMU = FMU_DIR / "cogiro_controller.fmu"
SENSORS_FMU = FMU_DIR / "cogiro_sensors.fmu"
#: The CoGiRo loop with pose feedback, and with encoder feedback (the
#: controller's ``feedback`` = 1); the Rust master reads the same files.
CONNECTIONS = ROOT / "master" / "connections" / "cogiro.txt"
ENCODER_CONNECTIONS = ROOT / "master" / "connections" / "cogiro-encoders.txt"
#: The three-FMU loop plant -> sensors -> controller (the Rust master reads the same file).
SENSORS_CONNECTIONS = ROOT / "master" / "connections" / "cogiro-sensors.txt"
PRESETS = ROOT / "presets"

__all__ = [
    "ClosedLoop",
    "RECORDED",
    "Result",
    "RunStopped",
    "SUMMARY_INPUTS",
    "run_closed_loop",
    "load_preset",
    "start_values",
    "read_csv",
    "write_csv",
    "PLANT_FMU",
    "CONTROLLER_FMU",
    "SENSORS_FMU",
    "CONNECTIONS",
    "ENCODER_CONNECTIONS",
    "SENSORS_CONNECTIONS",
    "load_connections",
]


# --------------------------------------------------------------------------
# presets and start values

_INDEXED = re.compile(r"^(?P<base>[A-Za-z_][A-Za-z0-9_]*)\[(?P<idx>[0-9, ]+)\]$")


def _parse_value(text: str):
    t = text.strip()
    low = t.lower()
    if low in ("true", "false"):
        return low == "true"
    if t.startswith("[") and t.endswith("]"):
        return [_parse_value(x) for x in t[1:-1].split(",") if x.strip()]
    return float(t)


def load_preset(preset) -> dict:
    """Read a preset (``name = value`` per line, ``#`` comments) into a dict.

    ``preset`` is a path, or a name of a file in ``presets/`` (``"tuned"``,
    ``"paper"``), or already a dict (returned as is), or None (empty dict).
    Values: numbers, ``true``/``false``, or ``[a, b, ...]`` lists (element-wise).
    """
    if preset is None:
        return {}
    if isinstance(preset, dict):
        return dict(preset)
    p = Path(preset)
    if not p.exists():
        p = PRESETS / f"{preset}.txt"
    return {name: _parse_value(value) for _, name, value in _assignments(p, "name = value")}


def _assignments(path: Path, form: str):
    """(line number, name, value text) of each ``name = value`` line of a file
    (``#`` comments, blank lines skipped); another line is an error naming it."""
    for lineno, line in enumerate(path.read_text().splitlines(), 1):
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        if "=" not in line:
            raise ValueError(f"{path}:{lineno}: expected '{form}'")
        name, value = line.split("=", 1)
        yield lineno, name.strip(), value


def load_connections(path) -> list:
    """A connection list (master/connections/*.txt: ``a.y -> b.u`` a line,
    ``#`` comments, arrays element-wise) as ``(a, y, b, u)`` tuples in file order.
    A list that is not at ``path`` is looked for beside this module, where a
    Dask worker holds the files the sweep uploaded (scripts/sweep.py)."""
    path = Path(path)
    if not path.exists() and (Path(__file__).resolve().parent / path.name).exists():
        path = Path(__file__).resolve().parent / path.name
    out = []
    for lineno, line in enumerate(path.read_text().splitlines(), 1):
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        sides = [x.strip() for x in line.split("->")]
        if len(sides) != 2 or not all("." in x for x in sides):
            raise ValueError(f"{path}:{lineno}: expected 'instance.var -> instance.var'")
        (a, y), (b, u) = (x.split(".", 1) for x in sides)
        out.append((a.strip(), y.strip(), b.strip(), u.strip()))
    return out

#: The instances a scenario preset may set (as the Rust master's ``ScenarioPreset``).
SCENARIO_INSTANCES = ("plant", "controller", "sensors")


def load_scenario(path) -> dict:
    """Read a scenario preset (``instance.var = value`` per line, ``#``
    comments; e.g. presets/realistic.txt) into ``{"plant": {...},
    "controller": {...}, "sensors": {...}}``, as ``cosim --scenario`` reads
    it. A line without an instance, or with another instance, is an error
    naming the line."""
    p = Path(path)
    out = {i: {} for i in SCENARIO_INSTANCES}
    for lineno, target, value in _assignments(p, "instance.var = value"):
        inst, dot, var = target.partition(".")
        if not dot or not var:
            raise ValueError(f"{p}:{lineno}: '{target}' does not name its instance "
                             f"(instance.var, with instance one of {', '.join(SCENARIO_INSTANCES)})")
        if inst not in out:
            raise ValueError(f"{p}:{lineno}: unknown instance '{inst}' in '{target}' "
                             f"({', '.join(SCENARIO_INSTANCES)})")
        out[inst][var] = _parse_value(value)
    return out


class _Vars:
    """Name -> ScalarVariable lookup with array expansion."""

    def __init__(self, md):
        self.md = md
        self.by_name = {v.name: v for v in md.modelVariables}
        self.elements = {}
        for v in md.modelVariables:
            m = _INDEXED.match(v.name)
            if m:
                self.elements.setdefault(m.group("base"), []).append(v)

    def expand(self, name: str):
        if name in self.by_name:
            return [self.by_name[name]]
        if name in self.elements:
            return list(self.elements[name])  # model description order = index order
        raise KeyError(f"{self.md.modelName}: no variable '{name}'")

    def vr(self, name: str) -> int:
        return self.by_name[name].valueReference

    def vrs(self, name: str):
        return [v.valueReference for v in self.expand(name)]


def start_values(md, names) -> dict:
    """The modelDescription ``md``'s start values of ``names`` (arrays expanded:
    ``"chi_p"`` gives its ten elements in index order), ``{name: [float, ...]}``."""
    v = _Vars(md)
    out = {}
    for name in names:
        svs = v.expand(name)
        missing = [sv.name for sv in svs if sv.start is None]
        if missing:
            raise ValueError(f"{md.modelName}: no start value for {', '.join(missing)}")
        out[name] = [float(sv.start) for sv in svs]
    return out


def _set_values(fmu: FMU2Slave, variables: _Vars, values: dict):
    """Apply start values (scalars broadcast to every element of an array)."""
    for name, value in values.items():
        svs = variables.expand(name)
        vals = value if isinstance(value, (list, tuple, np.ndarray)) else [value] * len(svs)
        if len(vals) != len(svs):
            raise ValueError(f"{name}: {len(vals)} values for {len(svs)} elements")
        for sv, x in zip(svs, vals):
            if sv.type == "Real":
                fmu.setReal([sv.valueReference], [float(x)])
            elif sv.type == "Integer":
                fmu.setInteger([sv.valueReference], [int(x)])
            elif sv.type == "Boolean":
                fmu.setBoolean([sv.valueReference], [bool(x)])
            else:
                raise TypeError(f"{name}: unsupported type {sv.type}")


# --------------------------------------------------------------------------
# results


@dataclass
class Result:
    """Recorded series: ``data[:, 0]`` is time, ``columns`` the CSV header."""

    columns: list
    data: np.ndarray
    #: Series of the monitored variables, one row per communication point.
    monitor: np.ndarray = None
    monitor_columns: list = field(default_factory=list)
    wall_time: float = 0.0
    info: dict = field(default_factory=dict)

    @property
    def time(self) -> np.ndarray:
        return self.data[:, 0]

    def __getitem__(self, name):
        """One column by name, or an (n, k) array for an array name such as
        ``plant.pose`` (every ``plant.pose[i]`` in index order)."""
        if name in self._index:
            return self.data[:, self._index[name]]
        cols = [i for c, i in self._index.items() if c.startswith(name + "[")]
        if not cols:
            raise KeyError(name)
        return self.data[:, cols]

    @property
    def _index(self):
        idx = self.__dict__.get("_idx")
        if idx is None:
            idx = {c: i for i, c in enumerate(self.columns)}
            self.__dict__["_idx"] = idx
        return idx

    def save_csv(self, path):
        write_csv(path, self.columns, self.data)


def write_csv(path, columns, data):
    """CSV with shortest round-trip floats (``repr``), as the Rust master writes."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w") as f:
        f.write(",".join(f'"{c}"' if "," in c else c for c in columns) + "\n")
        for row in data:
            f.write(",".join(repr(float(x)) for x in row) + "\n")


def read_csv(path) -> Result:
    """Read a CSV written by either master (header ``time,inst.var,...``)."""
    import csv

    with open(path, newline="") as f:
        header = next(csv.reader(f))
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return Result(columns=header, data=data)


class RunStopped(RuntimeError):
    """An FMU stopped a run: ``call`` (``"fmi2DoStep"``, ``"fmi2GetReal"``, ...) on
    ``instance`` (``"plant"``/``"controller"``) returned ``status`` (2 = fmi2Discard,
    3 = fmi2Error, 4 = fmi2Fatal) at the communication point ``time`` [s].

    ``result`` is the :class:`Result` of the run until then (the rows recorded,
    the monitored points read, ``info["steps"]`` the steps done), as the Rust
    master's ``Error::Stopped`` keeps them. The fmpy exception is ``__cause__``.
    """

    _STATUS = {2: "fmi2Discard", 3: "fmi2Error", 4: "fmi2Fatal", 5: "fmi2Pending"}

    def __init__(self, instance: str, call: str, status: int, time: float, result: Result):
        name = self._STATUS.get(status, f"status {status}")
        super().__init__(f"{instance}: {call} returned {name} at t = {time}")
        self.instance, self.call, self.status = instance, call, status
        self.time, self.result = time, result


class _CallFailed(Exception):
    """An FMI call of the run failed (fmpy raised ``error``): which instance,
    for :meth:`ClosedLoop.run` to turn into :class:`RunStopped`."""

    def __init__(self, instance: str, error: FMICallException):
        super().__init__(f"{instance}: {error}")
        self.instance, self.error = instance, error


# --------------------------------------------------------------------------
# the master


def _carray(ctype, values):
    return (ctype * len(values))(*values)


class _Member:
    """One FMU: extracted, instantiated once, reused across runs (fmi2Reset)."""

    def __init__(self, name: str, path, unzip_dir=None):
        self.name = name
        self.path = str(path)
        self.md = read_model_description(self.path)
        self.unzipdir = extract(self.path, unzipdir=unzip_dir)
        try:
            self.vars = _Vars(self.md)
            self.fmu = FMU2Slave(
                guid=self.md.guid,
                unzipDirectory=self.unzipdir,
                modelIdentifier=self.md.coSimulation.modelIdentifier,
                instanceName=name,
            )
            self.fmu.instantiate(visible=False, loggingOn=False)
        except BaseException:
            # Nothing of a member that could not be made stays behind.
            shutil.rmtree(self.unzipdir, ignore_errors=True)
            raise
        self.fresh = True
        self.outputs = [v for v in self.md.modelVariables if v.causality == "output"]

    def default_stop(self):
        de = self.md.defaultExperiment
        return float(de.stopTime) if de is not None and de.stopTime is not None else None

    def close(self):
        try:
            self.fmu.freeInstance()
        finally:
            shutil.rmtree(self.unzipdir, ignore_errors=True)


class _Link:
    """A batch of Real connections src.outputs -> dst.inputs (one get, one set)."""

    def __init__(self, src: _Member, dst: _Member, pairs):
        self.src, self.dst = src, dst
        svr = [vr for a, _ in pairs for vr in src.vars.vrs(a)]
        dvr = [vr for _, b in pairs for vr in dst.vars.vrs(b)]
        assert len(svr) == len(dvr)
        self.n = len(svr)
        self.svr = _carray(fmi2ValueReference, svr)
        self.dvr = _carray(fmi2ValueReference, dvr)
        self.buf = (fmi2Real * self.n)()

    def read(self):
        """The source's outputs into the buffer."""
        s = self.src.fmu
        try:
            s.fmi2GetReal(s.component, self.svr, self.n, self.buf)
        except FMICallException as e:
            raise _CallFailed(self.src.name, e) from e

    def write(self):
        """The buffer into the destination's inputs."""
        d = self.dst.fmu
        try:
            d.fmi2SetReal(d.component, self.dvr, self.n, self.buf)
        except FMICallException as e:
            raise _CallFailed(self.dst.name, e) from e

    def transfer(self):
        self.read()
        self.write()


class _Readout:
    """Variables of several FMUs read into a row: one fmi2GetReal /
    fmi2GetInteger / fmi2GetBoolean per FMU and type, as the Rust master's
    batched reads."""

    _TYPES = {"Real": (fmi2Real, "fmi2GetReal"), "Integer": (fmi2Integer, "fmi2GetInteger"),
              "Boolean": (fmi2Boolean, "fmi2GetBoolean")}

    def __init__(self, members, names=None):
        """``names``: ``instance.var`` (arrays expanded: ``plant.pose``);
        None = every output of every member, in model description order."""
        by_name = {m.name: m for m in members}
        svs = []  # (member, ScalarVariable) in column order
        if names is None:
            svs = [(m, v) for m in members for v in m.outputs]
        else:
            for n in names:
                inst, var = n.split(".", 1)
                m = by_name[inst]
                svs += [(m, v) for v in m.vars.expand(var)]
        self.columns = [f"{m.name}.{v.name}" for m, v in svs]
        self.reads = []  # (instance, fmu, get function name, vrs, n, buffer, column positions)
        for m in members:
            for type_name, (ctype, get) in self._TYPES.items():
                cols = [i for i, (mm, v) in enumerate(svs) if mm is m and v.type == type_name]
                if not cols:
                    continue
                vrs = _carray(fmi2ValueReference, [svs[i][1].valueReference for i in cols])
                where = cols
                if cols == list(range(cols[0], cols[-1] + 1)):
                    where = slice(cols[0], cols[-1] + 1)  # contiguous: a cheaper copy
                self.reads.append((m.name, m.fmu, get, vrs, len(cols), (ctype * len(cols))(),
                                   where))

    def read(self, row: np.ndarray):
        """Fill ``row`` (one value per column; Integer and Boolean as numbers)."""
        for name, f, get, vrs, n, buf, where in self.reads:
            try:
                getattr(f, get)(f.component, vrs, n, buf)
            except FMICallException as e:
                raise _CallFailed(name, e) from e
            row[where] = buf


#: The variables ``cosim case-a/case-b`` records (the Rust master's ``scenario::RECORDED``).
RECORDED = [
    "plant.pose", "plant.velocity", "plant.tension", "plant.slack_cables",
    "plant.payload_attached", "plant.integrator_steps", "plant.integrator_rejected_steps",
    "controller.torque", "controller.tension_command",
    "controller.pose_desired", "controller.velocity_desired", "controller.tracking_error",
    "controller.sliding_variable", "controller.chi_hat", "controller.tension_status",
    "controller.wrench_residual",
]

#: What the Rust master's summary reads at every communication point
#: (``summary::INPUTS``).
SUMMARY_INPUTS = ["controller.tracking_error", "plant.tension", "controller.tension_status",
                  "plant.slack_cables"]


CASES = {"a": {"payload_enabled": False}, "b": {}}

#: The coupling schemes (master/README.md). ``gauss-seidel``: at t_k the plant's
#: state goes to the controller, whose torque (computed from it) goes to the plant,
#: then both step. ``jacobi`` (as libcosim and ecos): both step with the inputs
#: they hold, then every output is read and every input set, so each FMU sees
#: the other's outputs one communication step late; after
#: fmi2ExitInitializationMode one such exchange comes before the first step.
COUPLINGS = ("gauss-seidel", "jacobi")


def _case_starts(case) -> dict:
    c = str(case).lower().replace("case-", "").replace("case_", "")
    if c not in CASES:
        raise ValueError(f"case must be 'a' or 'b', got {case!r}")
    return dict(CASES[c])


def _n_steps(t0, stop, h):
    ratio = (stop - t0) / h
    if abs(ratio - round(ratio)) <= 1e-9 * max(ratio, 1.0):
        return int(round(ratio))
    return int(math.ceil(ratio))


class ClosedLoop:
    """The plant and the controller (and, with ``sensors_fmu``, the sensors
    between them), instantiated once; ``run`` can be called many times
    (``fmi2Reset`` between runs), e.g. once per Monte Carlo sample."""

    def __init__(self, plant_fmu=PLANT_FMU, controller_fmu=CONTROLLER_FMU, sensors_fmu=None,
                 connections=None):
        """``sensors_fmu``: the sensors FMU as instance ``sensors``, connected by
        ``connections`` (default :data:`SENSORS_CONNECTIONS`), whose lines are in
        the Gauss-Seidel order (no-feedthrough outputs first, then each
        feedthrough level after the inputs it depends on)."""
        specs = [("plant", plant_fmu)]
        if sensors_fmu is not None:
            specs.append(("sensors", sensors_fmu))
        specs.append(("controller", controller_fmu))
        self.members = []
        try:
            for name, path in specs:
                self.members.append(_Member(name, path))
        except BaseException:
            for m in self.members:  # no member outlives a loop that failed
                m.close()
            raise
        by_name = {m.name: m for m in self.members}
        self.plant, self.controller = by_name["plant"], by_name["controller"]
        self.sensors = by_name.get("sensors")
        # None: the two-FMU loop chosen at each run by the controller's feedback
        # (CONNECTIONS or ENCODER_CONNECTIONS); else the given list, fixed.
        self._fixed = None
        if self.sensors is not None or connections is not None:
            self._fixed = self._links(connections or SENSORS_CONNECTIONS)
        self.levels = self._fixed or self._links(CONNECTIONS)

    def _links(self, path):
        """The lines of a connection list as batched links in file order: consecutive
        lines between the same two instances make one link. The lists are written in
        the Gauss-Seidel order (no-feedthrough outputs first, then each feedthrough
        level after the inputs it depends on)."""
        by_name = {m.name: m for m in self.members}
        groups = []
        for a, y, b, u in load_connections(path):
            if groups and groups[-1][0] == (a, b):
                groups[-1][1].append((y, u))
            else:
                groups.append(((a, b), [(y, u)]))
        return [_Link(by_name[a], by_name[b], pairs) for (a, b), pairs in groups]

    def _feedback(self, controller_starts) -> int:
        """The controller's ``feedback`` start value of a run (0 without one)."""
        if "feedback" in controller_starts:
            return int(controller_starts["feedback"])
        sv = self.controller.vars.by_name.get("feedback")
        return int(sv.start) if sv is not None and sv.start is not None else 0

    def default_stop(self):
        return self.plant.default_stop() or 1.0

    def close(self):
        """Free every member, even when one fails; then raise the first failure."""
        first = None
        for m in self.members:
            try:
                m.close()
            except Exception as e:  # the first one is raised below
                first = first or e
        if first is not None:
            raise first

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def _exchange(self):
        """Gauss-Seidel: each link in dependency order, read then written, so a
        feedthrough output (the torque) is read after its inputs are set."""
        for link in self.levels:
            link.transfer()

    def _exchange_jacobi(self):
        """Jacobi: every connected output read, then every input set."""
        for link in self.levels:
            link.read()
        for link in self.levels:
            link.write()

    def run(
        self,
        case="b",
        preset="tuned",
        step=1e-3,
        stop=None,
        start=0.0,
        plant_params=None,
        controller_params=None,
        sensors_params=None,
        record_every=1,
        record=None,
        monitor=None,
        progress=False,
        observer=None,
        coupling="gauss-seidel",
    ) -> Result:
        """One closed-loop run; returns a :class:`Result` with the ``record``
        variables (default: every output) at every ``record_every``-th
        communication point (first and last always).

        ``monitor``: variables read at every communication point, e.g.
        :data:`SUMMARY_INPUTS` (what the Rust master's online summary reads);
        their series is ``Result.monitor`` (columns ``Result.monitor_columns``).
        ``plant_params``/``controller_params``/``sensors_params``: extra start
        values (dicts), applied after the case and the preset. ``observer(k, t, loop)`` is
        called after initialization (k = 0) and after every step.
        ``coupling``: ``"gauss-seidel"`` (default) or ``"jacobi"`` (see
        :data:`COUPLINGS`).

        When an FMI call fails from the first exchange on (an ``fmi2DoStep``, a
        get or a set), raises :class:`RunStopped` with what was recorded until
        then; the instances stay usable for the next ``run``.
        """
        if coupling not in COUPLINGS:
            raise ValueError(f"coupling must be one of {', '.join(COUPLINGS)}, got {coupling!r}")
        jacobi = coupling == "jacobi"
        stop = self.default_stop() if stop is None else float(stop)
        h = float(step)
        if not (h > 0 and math.isfinite(h)):
            raise ValueError(f"step must be > 0, got {step}")
        for m in self.members:
            if not m.fresh:
                m.fmu.reset()
            m.fresh = False
        starts = {
            "plant": {**_case_starts(case), **(plant_params or {})},
            "controller": {**load_preset(preset), **(controller_params or {})},
            "sensors": dict(sensors_params or {}),
        }
        if self._fixed is None:
            encoders = self._feedback(starts["controller"]) == 1
            self.levels = self._links(ENCODER_CONNECTIONS if encoders else CONNECTIONS)
        total = _n_steps(start, stop, h)
        recorded = _Readout(self.members, record)
        data = np.empty((total // record_every + 2, 1 + len(recorded.columns)))
        watched = _Readout(self.members, monitor) if monitor else None
        mon = np.empty((total + 1, len(watched.columns))) if watched else None
        # What is filled so far: a stopped run returns exactly that.
        nrec = n_mon = steps = 0
        t = start
        initialized = False
        bar = None
        wall0 = _time.perf_counter()

        def result():
            wall = _time.perf_counter() - wall0
            return Result(
                columns=["time"] + recorded.columns,
                data=data[:nrec].copy(),
                monitor=mon[:n_mon].copy() if watched else None,
                monitor_columns=watched.columns if watched else [],
                wall_time=wall,
                info={"case": case, "preset": preset, "step": h, "stop": stop, "steps": steps,
                      "real_time_factor": (t - start) / wall if wall > 0 else math.inf},
            )

        for m in self.members:
            m.fmu.setupExperiment(tolerance=None, startTime=start, stopTime=stop)
            _set_values(m.fmu, m.vars, starts[m.name])
            m.fmu.enterInitializationMode()
        try:
            # In initialization mode Gauss-Seidel for both couplings: libcosim and
            # ecos iterate Jacobi exchanges there, which for these FMUs (the plant's
            # outputs depend on no input) ends with the same inputs.
            self._exchange()
            for m in self.members:
                m.fmu.exitInitializationMode()
            initialized = True
            exchange = self._exchange_jacobi if jacobi else self._exchange
            exchange()
            data[0, 0] = start
            recorded.read(data[0, 1:])
            nrec = 1
            if watched:
                watched.read(mon[0])
                n_mon = 1
            if observer:
                observer(0, start, self)
            if progress:
                from tqdm import tqdm

                bar = tqdm(total=total, unit="step", mininterval=0.5, leave=False)
            # Every member steps from t_k with the inputs it holds (plant first).
            steppers = [(m.name, m.fmu.fmi2DoStep, m.fmu.component) for m in self.members]
            read_row = recorded.read
            read_monitor = watched.read if watched else None
            for k in range(total):
                t_next = stop if k + 1 == total else start + (k + 1) * h
                hk = t_next - t
                # fmpy raises on a status above fmi2Warning (its return is then OK/Warning).
                for name, do_step, component in steppers:
                    try:
                        do_step(component, t, hk, 1)
                    except FMICallException as e:
                        raise _CallFailed(name, e) from e
                t = t_next
                steps = k + 1
                exchange()
                if read_monitor:
                    read_monitor(mon[n_mon])
                    n_mon += 1
                if steps % record_every == 0 or steps == total:
                    row = data[nrec]
                    row[0] = t
                    read_row(row[1:])
                    nrec += 1
                if observer:
                    observer(steps, t, self)
                if bar is not None and (k & 63) == 63:
                    bar.update(64)
        except _CallFailed as failed:
            stopped = RunStopped(failed.instance, failed.error.function, failed.error.status, t,
                                 result())
            if initialized:
                self._terminate_after(failed.instance, failed.error.status, stopped)
            raise stopped from failed.error
        finally:
            if bar is not None:
                bar.close()
        for m in self.members:
            m.fmu.terminate()
        return result()

    def _terminate_after(self, instance, status, stopped: RunStopped):
        """fmi2Terminate what the FMI state machine allows after ``instance``
        failed with ``status``: every instance but one in fmi2Error/fmi2Fatal
        (there only fmi2Reset/fmi2FreeInstance are allowed). A refusal becomes
        a note on ``stopped``, which it must not replace."""
        for m in self.members:
            if m.name == instance and status > 2:
                continue
            try:
                m.fmu.terminate()
            except FMICallException as e:
                stopped.add_note(f"{m.name}: fmi2Terminate failed too ({e})")


def run_closed_loop(plant_fmu=PLANT_FMU, controller_fmu=CONTROLLER_FMU, case="b",
                    preset="tuned", step=1e-3, stop=None, **kw) -> Result:
    """Load both FMUs, run one closed loop (Case ``"a"`` or ``"b"``, preset
    ``"tuned"``/``"paper"``/path/dict/None), free them, return a :class:`Result`.

    ``stop=None`` is the FMUs' DefaultExperiment stopTime (trajectory_duration + 2).
    """
    sensors = {k: kw.pop(k) for k in ("sensors_fmu", "connections") if k in kw}
    with ClosedLoop(plant_fmu, controller_fmu, **sensors) as loop:
        return loop.run(case=case, preset=preset, step=step, stop=stop, **kw)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case", choices=["case-a", "case-b"], help="case-a: no payload; case-b: payload picked and placed")
    ap.add_argument("--preset", default="tuned", help="controller gain preset: tuned, paper or a file (default tuned)")
    ap.add_argument("--plant", default=str(PLANT_FMU))
    ap.add_argument("--controller", default=str(CONTROLLER_FMU))
    ap.add_argument("--sensors", default=None, metavar="FMU",
                    help="put this sensors FMU (e.g. build/fmus/cogiro_sensors.fmu) between plant "
                    "and controller, connected by --connections")
    ap.add_argument("--scenario", default=None, metavar="FILE",
                    help="scenario preset: lines 'instance.var = value' (plant., controller., "
                    "sensors.; e.g. presets/realistic.txt), applied after the gain preset and "
                    "before --set; a sensors. line puts the sensors FMU into the loop "
                    f"(--sensors, default {SENSORS_FMU.relative_to(ROOT)})")
    ap.add_argument("--connections", default=None, metavar="FILE",
                    help=f"connection list with --sensors (default {SENSORS_CONNECTIONS.relative_to(ROOT)})")
    ap.add_argument("--step", type=float, default=1e-3, help="communication step [s] (default 1e-3)")
    ap.add_argument("--stop", type=float, default=None, help="stop time [s] (default: DefaultExperiment stopTime)")
    ap.add_argument("--csv", default=None, help="write the recorded rows to this CSV")
    ap.add_argument("--csv-every", "--record-every", dest="csv_every", type=int, default=10,
                    metavar="N", help="record every N-th communication point (default 10, as "
                    "cosim case-a/case-b; first and last always)")
    ap.add_argument("--all-outputs", action="store_true",
                    help="record every output (default: RECORDED, as cosim case-a/case-b)")
    ap.add_argument("--set", action="append", default=[], metavar="INSTANCE.VAR=VALUE",
                    help="extra start value, e.g. plant.wrench_disturbance[3]=-5")
    ap.add_argument("--coupling", choices=COUPLINGS, default="gauss-seidel",
                    help="gauss-seidel (default): the controller's torque from the pose at t_k "
                    "drives the plant over [t_k, t_k+h]; jacobi: step both, then exchange "
                    "(as libcosim and ecos; each FMU sees the other one step late)")
    ap.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    a = ap.parse_args(argv)
    params = load_scenario(a.scenario) if a.scenario else {i: {} for i in SCENARIO_INSTANCES}
    if params["sensors"] and a.sensors is None:
        a.sensors = str(SENSORS_FMU)
    for s in a.set:
        target, value = s.split("=", 1)
        inst, var = target.split(".", 1)
        params[inst][var] = _parse_value(value)
    try:
        res = run_closed_loop(a.plant, a.controller, case=a.case, preset=a.preset, step=a.step,
                              stop=a.stop, plant_params=params["plant"],
                              controller_params=params["controller"],
                              sensors_params=params["sensors"], sensors_fmu=a.sensors,
                              connections=a.connections,
                              record_every=max(1, a.csv_every),
                              record=None if a.all_outputs else RECORDED,
                              monitor=SUMMARY_INPUTS, coupling=a.coupling,
                              progress=not a.quiet and sys.stderr.isatty())
    except RunStopped as stopped:
        # The rows show how the run got there: keep them, as the Rust master does.
        rows = len(stopped.result.data)
        if a.csv:
            try:
                stopped.result.save_csv(a.csv)
                print(f"the run stopped at t = {stopped.time} s: wrote the {rows} rows recorded "
                      f"until then to {a.csv}", file=sys.stderr)
            except OSError as e:  # reported, not raised over the run's own error
                print(f"the run stopped at t = {stopped.time} s; cannot save its rows: {e}",
                      file=sys.stderr)
        else:
            print(f"the run stopped at t = {stopped.time} s after {rows} recorded rows "
                  f"(no --csv: not written)", file=sys.stderr)
        print(f"error: {stopped}", file=sys.stderr)
        return 1
    if a.csv:
        res.save_csv(a.csv)
        print(f"wrote {a.csv}", file=sys.stderr)
    sim = res.time[-1] - res.time[0]
    e = res.monitor[:, [res.monitor_columns.index(f"controller.tracking_error[{i}]")
                        for i in (1, 2, 3)]]
    print(f"simulated {sim:g} s in {res.wall_time:.3f} s wall "
          f"({res.info['real_time_factor']:.2f}x real time), {res.info['steps']} steps, "
          f"{len(res.data)} rows x {len(res.columns)} columns; "
          f"max position error {1e3 * np.sqrt((e ** 2).sum(axis=1)).max():.4f} mm", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
