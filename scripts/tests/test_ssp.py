"""The SSP file of the coupled loop, read back with fmpy.ssp."""
import zipfile

import numpy as np
import pytest

import make_ssp
from cosim_fmpy import ROOT, load_preset


def test_ssp_contents_and_fmpy_reader(fmus, tmp_path):
    p = make_ssp.build_ssp(tmp_path / "cogiro.ssp", "tuned", *fmus)
    names = set(zipfile.ZipFile(p).namelist())
    assert {"SystemStructure.ssd", "resources/cogiro_plant.fmu",
            "resources/cogiro_controller.fmu", "resources/controller_tuned.ssv"} <= names
    ssd, res = make_ssp.check_ssp(p, stop=0.02, step=1e-3)  # read_ssd validates the schema
    assert [e.name for e in ssd.system.elements] == ["plant", "controller"]
    conns = {(c.startElement, c.startConnector, c.endElement, c.endConnector)
             for c in ssd.system.connections}
    assert len(conns) == 20  # master/connections/cogiro.txt: pose loop, no encoders
    assert ("plant", "pose[1]", "controller", "pose[1]") in conns
    assert ("controller", "torque[8]", "plant", "torque[8]") in conns
    params = ssd.system.elements[1].parameterBindings[0].parameterValues[0].parameters
    # The bound values are the preset file's, whatever the preset holds today.
    expected = load_preset("tuned")
    bound = {q.name.split(".")[-1]: float(q.value) for q in params}
    assert bound.get("K1[1]") == float(expected["K1[1]"]), (bound.get("K1[1]"), expected["K1[1]"])
    assert len(bound) == len(expected)
    assert len(res) > 0
    for n in res.dtype.names:
        assert np.all(np.isfinite(res[n].astype(float))), n


def test_ssp_has_what_omsimulator_reads(fmus, tmp_path):
    """OMSimulator takes a system's type and master only from its vendor
    annotation (read from its Model.cpp / SystemWC.cpp and schema/oms.xsd):
    the check accepts our file and names what a file without it lacks."""
    p = make_ssp.build_ssp(tmp_path / "cogiro.ssp", "tuned", *fmus)
    assert make_ssp.check_omsimulator(p) == ("oms-ma", "0.001")
    ssd = zipfile.ZipFile(p).read("SystemStructure.ssd").decode()
    # the same file without the system's annotation: what OMSimulator refused
    start = ssd.index("    <ssd:Annotations>")
    bare = ssd[:start] + ssd[ssd.index("</ssd:Annotations>", start) + len("</ssd:Annotations>\n"):]
    broken = tmp_path / "bare.ssp"
    with zipfile.ZipFile(broken, "w") as z:
        z.writestr("SystemStructure.ssd", bare)
    with pytest.raises(ValueError, match="ssd:System: one ssd:Annotations"):
        make_ssp.check_omsimulator(broken)
    # a step in exponent form is no xs:decimal for oms.xsd
    with zipfile.ZipFile(broken, "w") as z:
        z.writestr("SystemStructure.ssd", ssd.replace('stepSize="0.001"', 'stepSize="1e-3"'))
    with pytest.raises(ValueError, match="stepSize='1e-3'"):
        make_ssp.check_omsimulator(broken)


def test_ssp_pyssp_standard_validates(fmus, tmp_path):
    """pyssp-standard reads the SSD and SSV and validates them against its
    SSP 1.0 schemas, the OMSimulator annotations included."""
    from pyssp_standard.ssp import SSP

    p = make_ssp.build_ssp(tmp_path / "cogiro.ssp", "tuned", *fmus)
    with SSP(p, mode="r") as ssp:
        ssd = ssp.system_structure
        ssd.__check_compliance__()
        assert len(ssd.connections()) == 20
        [ssv] = ssp.ssv
        ssv.__check_compliance__()
        written = zipfile.ZipFile(p).read("resources/controller_tuned.ssv").decode()
        assert len(ssv.parameters) == written.count("<ssv:Parameter ") > 0


def test_ssp_of_an_encoder_preset_carries_the_encoder_loop(fmus, tmp_path):
    """A preset with feedback = 1 gets master/connections/cogiro-encoders.txt:
    the winch encoders instead of the pose, 8 + 8 + 8 connections."""
    preset = tmp_path / "encoders.txt"
    preset.write_text((ROOT / "presets" / "tuned.txt").read_text() + "feedback = 1\n")
    p = make_ssp.build_ssp(tmp_path / "cogiro.ssp", preset, *fmus)
    make_ssp.check_omsimulator(p)
    from fmpy.ssp.ssd import read_ssd

    ssd = read_ssd(str(p))
    conns = {(c.startElement, c.startConnector, c.endElement, c.endConnector)
             for c in ssd.system.connections}
    assert len(conns) == 24
    assert ("plant", "winch_angle[8]", "controller", "winch_angle[8]") in conns
    assert not any(c[1].startswith("pose") for c in conns)
