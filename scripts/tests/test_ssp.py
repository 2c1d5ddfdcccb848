"""The SSP file of the coupled loop, read back with fmpy.ssp."""
import zipfile

import numpy as np

import make_ssp
from cosim_fmpy import load_preset


def test_ssp_contents_and_fmpy_reader(fmus, tmp_path):
    p = make_ssp.build_ssp(tmp_path / "cogiro.ssp", "tuned", *fmus)
    names = set(zipfile.ZipFile(p).namelist())
    assert {"SystemStructure.ssd", "resources/cogiro_plant.fmu",
            "resources/cogiro_controller.fmu", "resources/controller_tuned.ssv"} <= names
    ssd, res = make_ssp.check_ssp(p, stop=0.02, step=1e-3)  # read_ssd validates the schema
    assert [e.name for e in ssd.system.elements] == ["plant", "controller"]
    conns = {(c.startElement, c.startConnector, c.endElement, c.endConnector)
             for c in ssd.system.connections}
    assert len(conns) == 20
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
