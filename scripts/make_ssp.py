#!/usr/bin/env python3
"""The coupled CoGiRo loop as an SSP 1.0 package (``.ssp``).

Contents of ``build/ssp/cogiro.ssp`` (a zip)::

    SystemStructure.ssd            system "CoGiRo": components plant and controller,
                                   their connectors, the 20 connections of
                                   master/connections/cogiro.txt
                                   (plant.pose/velocity -> controller.pose/velocity,
                                   controller.torque -> plant.torque), or with a
                                   preset setting feedback = 1 the 24 of
                                   cogiro-encoders.txt (the winch encoders instead
                                   of the pose)
    resources/cogiro_plant.fmu
    resources/cogiro_controller.fmu
    resources/controller_<preset>.ssv   the controller's gain preset (bound to the
                                   controller with a ParameterBinding)

Usage::

    python scripts/make_ssp.py [--preset tuned] [--out build/ssp/cogiro.ssp] [--check]

The SSD carries OMSimulator's vendor annotations (other readers ignore them):
on ``ssd:System`` the fixed-step master (``oms:FixedStepMaster`` "oms-ma" with
the FMUs' step), without which OMSimulator cannot add the system, and on
``ssd:DefaultExperiment`` its run settings (result file, logging), without
which it warns about deprecated content.

``--check`` checks the structure OMSimulator reads (:func:`check_omsimulator`),
reads the file back with fmpy's SSP reader (SSP 1.0 schema validation included)
and runs fmpy's ``simulate_ssp`` for a short time. Note that fmpy's SSP master is
basic: Jacobi coupling (each FMU gets the other's outputs of the previous
point, the controller's first step sees the connectors' initial 0.0), fixed
step, parameter bindings not applied by itself (we pass the .ssv as its
``parameter_set``). Its results are therefore *not* those of
scripts/cosim_fmpy.py or the Rust master; the SSP file is the portable
description of the system for SSP tools.
"""

from __future__ import annotations

import argparse
import sys
import zipfile
from decimal import Decimal
from pathlib import Path
from xml.sax.saxutils import quoteattr

sys.path.insert(0, str(Path(__file__).resolve().parent))
from cosim_fmpy import (ROOT, PLANT_FMU, CONTROLLER_FMU, CONNECTIONS as POSE_LOOP,  # noqa: E402
                        ENCODER_CONNECTIONS as ENCODER_LOOP, load_connections, load_preset,
                        _Vars)

SSC = "http://ssp-standard.org/SSP1/SystemStructureCommon"
SSD = "http://ssp-standard.org/SSP1/SystemStructureDescription"
SSV = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"
#: OMSimulator's vendor namespace (the targetNamespace of its schema/oms.xsd)
#: and annotation type: it reads a system's type and master from them only.
OMS = "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd"
OMS_ANNOTATION = "org.openmodelica"
#: OMSimulator's fixed-step co-simulation master (a "weakly coupled" system).
OMS_MASTER = "oms-ma"
#: The loop with pose feedback, (instance, variable, instance, variable) tuples
#: from master/connections/cogiro.txt (the file the masters read).
CONNECTIONS = load_connections(POSE_LOOP)
#: The loop with encoder feedback (the controller's feedback = 1).
ENCODER_CONNECTIONS = load_connections(ENCODER_LOOP)


def loop_connections(preset):
    """The loop a preset asks for: encoders when it sets feedback = 1."""
    feedback = load_preset(preset).get("feedback", 0) if preset else 0
    return ENCODER_CONNECTIONS if int(feedback) == 1 else CONNECTIONS


def _connectors(md):
    """Every input and output of an FMU as SSD connectors (with their types)."""
    lines = []
    for v in md.modelVariables:
        if v.causality not in ("input", "output"):
            continue
        unit = f" unit={quoteattr(v.unit)}" if v.type == "Real" and getattr(v, "unit", None) else ""
        lines.append(f'          <ssd:Connector name={quoteattr(v.name)} kind="{v.causality}">'
                     f"<ssc:{v.type}{unit}/></ssd:Connector>")
    return "\n".join(lines)


def _units(*mds):
    seen, lines = set(), []
    for md in mds:
        for u in md.unitDefinitions:
            if u.name in seen:
                continue
            seen.add(u.name)
            bu = u.baseUnit
            attrs = ""
            if bu is not None:
                for k in ("kg", "m", "s", "A", "K", "mol", "cd", "rad"):
                    val = getattr(bu, k, 0)
                    if val:
                        attrs += f' {k}="{val}"'
                if getattr(bu, "factor", 1.0) != 1.0:
                    attrs += f' factor="{bu.factor!r}"'
                if getattr(bu, "offset", 0.0) != 0.0:
                    attrs += f' offset="{bu.offset!r}"'
            lines.append(f"    <ssc:Unit name={quoteattr(u.name)}><ssc:BaseUnit{attrs}/></ssc:Unit>")
    return "\n".join(lines)


def ssv_text(preset, controller_md, name):
    """A ParameterSet of the preset, element-wise names (``K1[1]``), typed."""
    v = _Vars(controller_md)
    params = []
    for key, value in load_preset(preset).items():
        svs = v.expand(key)
        vals = value if isinstance(value, list) else [value] * len(svs)
        for sv, x in zip(svs, vals):
            if sv.type == "Real":
                params.append(f'    <ssv:Parameter name={quoteattr(sv.name)}><ssv:Real value="{float(x)!r}"/></ssv:Parameter>')
            elif sv.type == "Integer":
                params.append(f'    <ssv:Parameter name={quoteattr(sv.name)}><ssv:Integer value="{int(x)}"/></ssv:Parameter>')
            else:
                params.append(f'    <ssv:Parameter name={quoteattr(sv.name)}><ssv:Boolean value="{str(bool(x)).lower()}"/></ssv:Parameter>')
    return (f'<?xml version="1.0" encoding="UTF-8"?>\n'
            f'<ssv:ParameterSet xmlns:ssv="{SSV}" xmlns:ssc="{SSC}" version="1.0" name="{name}">\n'
            f"  <ssv:Parameters>\n" + "\n".join(params) + "\n  </ssv:Parameters>\n</ssv:ParameterSet>\n")


def _decimal(x: float) -> str:
    """``x`` as an xs:decimal (no exponent: oms.xsd types its numbers so), exact."""
    return format(Decimal(repr(float(x))), "f")


def _oms_annotations(inner: str, indent: str) -> str:
    """An ``ssd:Annotations`` holding OMSimulator's ``oms:Annotations`` with ``inner``."""
    return (f'{indent}<ssd:Annotations>\n'
            f'{indent}  <ssc:Annotation type="{OMS_ANNOTATION}">\n'
            f'{indent}    <oms:Annotations>\n'
            f'{indent}      {inner}\n'
            f'{indent}    </oms:Annotations>\n'
            f'{indent}  </ssc:Annotation>\n'
            f'{indent}</ssd:Annotations>')


def ssd_text(plant_md, controller_md, ssv_resource, stop, step, tolerance=1e-6,
             connections=CONNECTIONS):
    conns = []
    mds = {"plant": plant_md, "controller": controller_md}
    for a, va, b, vb in connections:
        na = _Vars(mds[a]).expand(va)
        nb = _Vars(mds[b]).expand(vb)
        for x, y in zip(na, nb):
            conns.append(f'      <ssd:Connection startElement="{a}" startConnector="{x.name}" '
                         f'endElement="{b}" endConnector="{y.name}"/>')
    binding = ""
    if ssv_resource:
        binding = (f'\n        <ssd:ParameterBindings>\n'
                   f'          <ssd:ParameterBinding type="application/x-ssp-parameter-set" '
                   f'source="{ssv_resource}"/>\n        </ssd:ParameterBindings>')
    # OMSimulator: the system is a fixed-step co-simulation ("oms-ma", step h);
    # its relativeTolerance goes to fmi2SetupExperiment, which our FMUs ignore.
    system_info = _oms_annotations(
        f'<oms:SimulationInformation><oms:FixedStepMaster description="{OMS_MASTER}" '
        f'stepSize="{_decimal(step)}" relativeTolerance="{_decimal(tolerance)}"/>'
        f'</oms:SimulationInformation>', "    ")
    # OMSimulator's run settings (it warns "Wrong/deprecated content" without them):
    # a result file, every point logged, every signal recorded (signalFilter ".*").
    experiment_info = _oms_annotations(
        '<oms:SimulationInformation resultFile="CoGiRo_res.mat" loggingInterval="0" '
        'bufferSize="10" signalFilter=".*"/>', "    ")
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssc="{SSC}" xmlns:ssd="{SSD}" xmlns:ssv="{SSV}"
    xmlns:oms="{OMS}"
    version="1.0" name="CoGiRo" generationTool="scripts/make_ssp.py"
    description="CoGiRo cable-driven parallel robot: plant FMU and adaptive NTSM controller FMU in closed loop">
  <ssd:System name="CoGiRo" description="The controller reads the platform pose and velocity (or the winch encoders), the plant receives the motor torques">
    <ssd:Elements>
      <ssd:Component name="plant" type="application/x-fmu-sharedlibrary" source="resources/cogiro_plant.fmu">
        <ssd:Connectors>
{_connectors(plant_md)}
        </ssd:Connectors>
      </ssd:Component>
      <ssd:Component name="controller" type="application/x-fmu-sharedlibrary" source="resources/cogiro_controller.fmu">
        <ssd:Connectors>
{_connectors(controller_md)}
        </ssd:Connectors>{binding}
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
{chr(10).join(conns)}
    </ssd:Connections>
{system_info}
  </ssd:System>
  <ssd:Units>
{_units(plant_md, controller_md)}
  </ssd:Units>
  <ssd:DefaultExperiment startTime="0.0" stopTime="{stop!r}">
{experiment_info}
  </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
"""


def build_ssp(out=ROOT / "build" / "ssp" / "cogiro.ssp", preset="tuned", plant=PLANT_FMU,
              controller=CONTROLLER_FMU):
    from fmpy import read_model_description

    pmd, cmd = read_model_description(str(plant)), read_model_description(str(controller))
    stop = float(pmd.defaultExperiment.stopTime)
    tolerance = float(pmd.defaultExperiment.tolerance or 1e-6)
    step = float(pmd.defaultExperiment.stepSize or 1e-3)
    ssv = f"resources/controller_{Path(str(preset)).stem}.ssv" if preset else None
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", ssd_text(pmd, cmd, ssv, stop, step, tolerance,
                                                    loop_connections(preset)))
        z.write(plant, "resources/cogiro_plant.fmu")
        z.write(controller, "resources/cogiro_controller.fmu")
        if ssv:
            z.writestr(ssv, ssv_text(preset, cmd, Path(str(preset)).stem))
    return out


def check_omsimulator(path):
    """The structure OMSimulator reads from the SSD (its Model/System import code
    and schema/oms.xsd), checked without OMSimulator. Raises ValueError naming
    what is missing; returns the master's (description, stepSize).

    OMSimulator matches element names with their prefixes (``ssd:``, ``ssc:``,
    ``oms:``), so the prefixes are checked too, not only the namespaces."""
    from lxml import etree

    with zipfile.ZipFile(path) as z:
        root = etree.fromstring(z.read("SystemStructure.ssd"))
        names = set(z.namelist())
    ns = {"ssd": SSD, "ssc": SSC, "oms": OMS}
    problems = []

    def need(ok, what):
        if not ok:
            problems.append(what)
        return ok

    for el in root.iter(etree.Element):
        prefix = {v: k for k, v in ns.items()}.get(etree.QName(el).namespace)
        if prefix is not None:
            need(el.prefix == prefix, f"<{el.tag}> must use the prefix '{prefix}:'")
    need(root.get("version") == "1.0", "SystemStructureDescription version must be 1.0")
    children = [etree.QName(c).localname for c in root if isinstance(c.tag, str)]
    need(set(children) <= {"System", "Units", "DefaultExperiment"},
         f"OMSimulator rejects top-level elements other than System, Units and "
         f"DefaultExperiment ('wrong xml schema detected'), got {children}")

    def oms_info(parent, where):
        found = parent.xpath(f"ssd:Annotations/ssc:Annotation[@type='{OMS_ANNOTATION}']"
                             "/oms:Annotations/oms:SimulationInformation", namespaces=ns)
        need(len(found) == 1, f"{where}: one ssd:Annotations/ssc:Annotation type="
             f"'{OMS_ANNOTATION}'/oms:Annotations/oms:SimulationInformation")
        return found[0] if found else None

    def decimal(el, attr, positive=False):
        text = el.get(attr)
        ok = text is not None and all(c in "0123456789.-+" for c in text)
        if ok:
            ok = (not positive) or Decimal(text) > 0
        need(ok, f"oms:{etree.QName(el).localname} {attr}={text!r}: an xs:decimal"
             + (" > 0" if positive else ""))
        return text

    master = None
    system = root.find("ssd:System", ns)
    if need(system is not None, "no ssd:System"):
        last = [c for c in system if isinstance(c.tag, str)][-1]
        need(etree.QName(last).localname == "Annotations",
             "ssd:Annotations must be the last child of ssd:System (SSP 1.0 schema)")
        info = oms_info(system, "ssd:System")
        if info is not None:
            fixed = info.find("oms:FixedStepMaster", ns)
            if need(fixed is not None, "oms:SimulationInformation needs oms:FixedStepMaster"):
                need(fixed.get("description") in ("oms-ma", "oms-mav", "oms-assc"),
                     f"oms:FixedStepMaster description={fixed.get('description')!r}: "
                     "one of OMSimulator's masters oms-ma, oms-mav, oms-assc")
                master = (fixed.get("description"), decimal(fixed, "stepSize", True))
                decimal(fixed, "relativeTolerance", True)
    experiment = root.find("ssd:DefaultExperiment", ns)
    if need(experiment is not None, "no ssd:DefaultExperiment"):
        info = oms_info(experiment, "ssd:DefaultExperiment")
        if info is not None:
            need(Path(info.get("resultFile", "")).suffix in (".mat", ".csv"),
                 "oms:SimulationInformation resultFile: a .mat or .csv file")
            decimal(info, "loggingInterval")
            need((info.get("bufferSize") or "").isdigit() and int(info.get("bufferSize")) > 0,
                 "oms:SimulationInformation bufferSize: an integer > 0")
            sf = info.get("signalFilter")
            need(sf == ".*" or sf in names, f"oms:SimulationInformation signalFilter={sf!r}: "
                 "'.*' or a file of the SSP")
    if problems:
        raise ValueError(f"{path}: not what OMSimulator reads:\n  " + "\n  ".join(problems))
    return master


def check_ssp(path, stop=0.05, step=1e-3):
    """Read with fmpy (schema-validated), then simulate_ssp briefly.
    Returns (ssd, result array)."""
    from fmpy.ssp.ssd import read_ssd, read_ssv, ParameterSet
    from fmpy.ssp.simulation import simulate_ssp

    ssd = read_ssd(str(path), validate=True)
    params = ParameterSet(name="prefixed")
    for comp in ssd.system.elements:
        for b in comp.parameterBindings:
            for ps in b.parameterValues:
                for p in ps.parameters:
                    p.name = f"{comp.name}.{p.name}"  # fmpy matches '<component>.<variable>'
                    params.parameters.append(p)
    result = simulate_ssp(str(path), stop_time=stop, step_size=step, parameter_set=params)
    return ssd, result


def main(argv=None):
    ap = argparse.ArgumentParser(description="Write the CoGiRo loop as an SSP file")
    ap.add_argument("--preset", default="tuned", help="controller preset in the .ssv (default tuned; 'none' for none)")
    ap.add_argument("--out", default=str(ROOT / "build" / "ssp" / "cogiro.ssp"))
    ap.add_argument("--check", action="store_true", help="read back and simulate briefly with fmpy.ssp")
    a = ap.parse_args(argv)
    preset = None if a.preset == "none" else a.preset
    p = build_ssp(a.out, preset)
    print("wrote", p)
    if a.check:
        master = check_omsimulator(p)
        ssd, res = check_ssp(p)
        print(f"OMSimulator structure: a fixed-step system ({master[0]}, step {master[1]} s), "
              "its run settings on the DefaultExperiment")
        comps = [e.name for e in ssd.system.elements]
        print(f"fmpy.ssp: components {comps}, {len(ssd.system.connections)} connections, "
              f"simulate_ssp: {len(res)} rows, columns {len(res.dtype.names)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
