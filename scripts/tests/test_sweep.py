"""A small Monte Carlo sweep: local Dask cluster == serial."""
import math

import numpy as np
import pytest

import sweep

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
