"""docs/s_c_reading.md's pieces: differences with their intervals and bounds, and a page
built from a real fit of synthetic heights."""

import numpy as np
import pytest
import xarray as xr

from elastogranular import estimates, reading_report


def _line(v, lo, hi, bound="", bval=np.nan, p="S_c_mle"):
    return xr.Dataset({f"{p}_over_d": v, f"{p}_lo_over_d": lo, f"{p}_hi_over_d": hi,
                       f"{p}_bound": bound, f"{p}_bound_over_d": bval})


def test_difference_of_two_values_adds_half_widths_in_quadrature():
    a, b = _line(1.5, 1.2, 1.8), _line(1.0, 0.6, 1.4)
    assert reading_report.difference(a, b, "S_c_mle") == "+0.50 [+0.00, +1.00]"


def test_difference_with_a_bound_is_a_bound():
    a, b = _line(np.nan, np.nan, np.nan, ">", 2.0), _line(1.0, 0.8, 1.2)
    assert reading_report.difference(a, b, "S_c_mle") == "> +0.80"
    assert reading_report.difference(b, a, "S_c_mle") == "< -0.80"
    none = _line(np.nan, np.nan, np.nan)
    assert reading_report.difference(none, b, "S_c_mle") == "n/a"


def _heights(truth, n_seeds, rng):
    """A line of heights.nc: seeds switch at N(truth, 0.2) d; standing columns keep their
    grains and settle to 0.95, collapsed ones keep 50 %."""
    S = np.round(np.arange(0.5, 2.76, 0.125), 3)
    x = rng.normal(truth, 0.2, n_seeds)
    stand = S[:, None] < x[None, :]
    ratio = np.where(stand, 0.95, 0.5)[None, None]
    kept = np.where(stand, 1.0, 0.5)[None, None]
    dims = ("mu", "B", "S_i", "seed")
    return xr.Dataset(
        {"H_f_over_H_i": (dims, ratio), "N_S": (dims, 13.9 / S[None, None, :, None] + 0 * ratio),
         "n_remaining": (dims, 1000 * kept), "n_grains": (dims, 1000 + 0 * kept),
         "status": (dims, np.full(ratio.shape, "ok"))},
        coords={"mu": [0.3], "B": [0.166], "S_i": S, "seed": np.arange(n_seeds)},
        attrs={"geometry_d": 0.0115, "geometry_H_i": 0.16, "geometry_R_mold": 0.04,
               "geometry_h": 0.0015, "geometry_rho_g": 2500.0, "geometry_g": 9.81})


def test_the_page_reads_an_injected_s_c():
    h = _heights(1.4, 8, np.random.default_rng(5))
    c = estimates.fit_all(h, n_boot=50)
    line = c.isel(mu=0, B=0)
    for p in ("S_c_mle", "S_c_escape"):
        assert float(line[f"{p}_lo_over_d"]) <= 1.4 <= float(line[f"{p}_hi_over_d"])
    assert float(line["gamma_line"]) == pytest.approx(0.95)
    page = reading_report.report([("synthetic", c, h)], None, None)
    row = next(r for r in page.splitlines() if r.startswith("| 0.3 |"))
    assert reading_report._cell(line, "S_c_escape") in row
    assert "0.950" in row  # the line's gamma


def test_a_measured_alpha_moves_the_theory_to_it():
    h = _heights(1.4, 4, np.random.default_rng(6))
    rep = xr.Dataset({"repose_angle": (("mu", "seed"), [[28.0, 30.0, 29.0]])},
                     coords={"mu": [0.3], "seed": [1, 2, 3]})
    c = estimates.fit_all(h, n_boot=50, repose=rep).isel(mu=0, B=0)
    assert float(c["alpha_measured"]) == pytest.approx(29.0)
    half = 2.919986 * 1.0 / np.sqrt(3)  # t(0.95, 2) x sd / sqrt(n)
    assert float(c["alpha_measured_hi"]) == pytest.approx(29.0 + half, rel=1e-5)
    from elastogranular import theory
    at = theory.critical_spacing_at_alpha(np.radians(29.0), 0.166, 2500.0, 9.81, 0.16, 0.04,
                                          0.0015)
    assert float(c["theory_S_c_at_alpha_measured_over_d"]) == pytest.approx(float(at))
    assert float(at) > float(c["theory_S_c_over_d"])  # 29 deg is steeper than arctan 0.3
    none = estimates.fit_all(h, n_boot=50).isel(mu=0, B=0)
    assert np.isnan(float(none["alpha_measured"]))


def test_theory_at_arctan_mu_is_the_theory_of_mu():
    from elastogranular import theory
    mu = np.array([0.1, 0.3, 0.55])
    a = theory.critical_spacing(mu, 0.166, 2500.0, 9.81, 0.16, 0.04, 0.0015)["S_c_over_d"]
    b = theory.critical_spacing_at_alpha(np.arctan(mu), 0.166, 2500.0, 9.81, 0.16, 0.04,
                                         0.0015)
    assert np.allclose(a, b)
