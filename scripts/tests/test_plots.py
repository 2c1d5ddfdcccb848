"""Figures and the animation from a CSV of either master."""
import matplotlib

import plot_results
from conftest import run_rust


def test_figures_from_fmpy_csv(short_case_b, tmp_path):
    assert plot_results.main([str(short_case_b), "--out", str(tmp_path), "--frame-dt", "1.0",
                              "--instants", "0", "1.5", "3"]) == 0
    assert matplotlib.get_backend().lower() == "agg"
    for f in ("tensions.png", "torques.png", "position_error.png", "orientation_error.png",
              "parameter_estimates.png", "robot_3d.png"):
        data = (tmp_path / f).read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n", f
    gif = (tmp_path / "pick_and_place.gif").read_bytes()
    assert gif[:6] in (b"GIF89a", b"GIF87a")


def test_figures_from_rust_csv(fmus, tmp_path):
    csv = run_rust(tmp_path / "case-a-tuned.csv", "a", "tuned", 0.5)
    assert plot_results.main([str(csv), "--out", str(tmp_path / "fig"), "--no-animation"]) == 0
    assert (tmp_path / "fig" / "tensions.png").stat().st_size > 1000


def test_rotation_is_eq_2():
    import numpy as np

    phi, th, psi = 0.1, -0.2, 0.3
    r = plot_results.rotation(phi, th, psi)
    c, s = np.cos, np.sin
    assert np.isclose(r[0, 2], s(th)) and np.isclose(r[1, 2], -s(phi) * c(th))
    assert np.allclose(r @ r.T, np.eye(3))
