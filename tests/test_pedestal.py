"""Tall columns on a pedestal: final spacings at several azimuths, and their reading
against S_c (findings_pedestal), on synthetic loops and datasets whose answer is known."""

import math

import numpy as np
import pytest
import xarray as xr

from elastogranular import findings_pedestal as fp
from elastogranular import measure

PHI = np.linspace(0, 2 * np.pi, 96, endpoint=False)


def ring(z, tilt=0.0, R=0.04, dphi=0.0):
    """A loop of 96 beads at height z, tilted by ``tilt`` [m] of height per cos(phi)."""
    return np.column_stack([R * np.cos(PHI), R * np.sin(PHI), z + tilt * np.cos(PHI - dphi)])


def loops(*rings):
    xyz = np.vstack(rings)
    idx = np.concatenate([np.full(len(r), k + 1) for k, r in enumerate(rings)])
    return xyz, idx


def test_sector_heights_of_a_tilted_loop():
    xyz, idx = loops(ring(0.05, tilt=0.01))
    z = measure.loop_sector_heights(xyz, idx, 8)
    assert z.shape == (1, 8)
    # sector j spans phi in [-pi + j pi/4, ...): its mean height is z + tilt <cos phi>
    centres = -np.pi + (np.arange(8) + 0.5) * np.pi / 4
    expect = 0.05 + 0.01 * np.cos(centres) * math.sin(np.pi / 8) / (np.pi / 8)
    assert np.allclose(z[0], expect, atol=6e-4)  # 12 beads a sector, not a continuum


def test_final_spacings_from_the_ground_and_between_loops():
    xyz, idx = loops(ring(0.02), ring(0.05), ring(0.09), ring(-0.3))  # the last fell off
    s = measure.final_spacings(measure.loop_sector_heights(xyz, idx, 8), ground=0.0)
    assert s.shape == (3, 8)
    assert np.allclose(s[:, 0], [0.02, 0.03, 0.04]) and np.allclose(s, s[:, :1])
    between = measure.final_spacings(measure.loop_sector_heights(xyz, idx, 8), ground=None)
    assert np.allclose(between, [[0.03] * 8, [0.04] * 8])


def test_crossed_loops_are_neighbours_where_they_are():
    # two loops tilted opposite ways cross: ordered by mean height they would give
    # negative spacings on one side; ordered where they are, none is negative
    xyz, idx = loops(ring(0.03, tilt=0.01), ring(0.031, tilt=-0.01))
    s = measure.final_spacings(measure.loop_sector_heights(xyz, idx, 8), ground=0.0)
    assert np.nanmin(s) >= 0
    # at phi = 0 the first loop is 0.04 high and the second 0.021: the ground spacing is
    # the second's there, the next is their gap
    z = measure.loop_sector_heights(xyz, idx, 8)
    j = 4  # the sector just above phi = 0
    assert math.isclose(s[0, j], min(z[:, j])) and math.isclose(s[1, j], abs(np.diff(z[:, j])[0]))


def test_a_loop_off_centre_leaves_its_empty_sectors_out():
    far = ring(0.06)
    far[:, 0] += 0.2  # slid off to one side: seen from the axis it spans a few sectors
    xyz, idx = loops(ring(0.02), far)
    z = measure.loop_sector_heights(xyz, idx, 8)
    assert np.isnan(z[1]).sum() >= 5
    s = measure.final_spacings(z, ground=0.0)
    filled = np.isfinite(z[1])
    assert np.allclose(s[1, filled], 0.04) and np.isnan(s[1, ~filled]).all()


def test_t_interval_is_the_textbook_one():
    m, lo, hi = fp.t_interval([1.0, 2.0, 3.0], 0.9)
    assert m == 2.0 and math.isclose(hi - m, 2.919986 * 1.0 / math.sqrt(3), rel_tol=1e-5)
    assert np.isnan(fp.t_interval([1.0])[1]) and np.isnan(fp.t_interval([])[0])
    # a spacing cannot be negative: two spread seeds' interval is cut at the floor
    m, lo, hi = fp.t_interval([0.4, 1.6], 0.9, floor=0.0)
    assert lo == 0.0 and math.isclose(hi, 1.0 + 6.313752 * 0.6, rel_tol=1e-5)
    assert fp.t_interval([0.4, 1.6], 0.9)[1] < 0  # a difference keeps its sign


def test_ratio_spans_both_intervals_and_turns_a_bound():
    r = fp.ratio((1.0, 0.8, 1.2), {"value": 2.0, "lo": 1.6, "hi": 2.5, "bound": ""})
    assert (r["value"], r["lo"], r["hi"]) == (0.5, 0.8 / 2.5, 1.2 / 1.6)
    # S_c < 0.8 d only: S_f / S_c > S_f lo / 0.8
    b = fp.ratio((1.0, 0.8, 1.2), {"value": np.nan, "bound": "<", "bound_value": 0.8})
    assert b["bound"] == ">" and math.isclose(b["bound_value"], 1.0)
    b = fp.ratio((1.0, 0.8, 1.2), {"value": np.nan, "bound": ">", "bound_value": 2.0})
    assert b["bound"] == "<" and math.isclose(b["bound_value"], 0.6)


def synthetic(S_f_by_seed, N_S=7, H_f=None):
    """A pedestal dataset of one line (mu 0.3, B 0.166, S_i 4.5 d), one run a seed, each
    run's S_f all equal to its seed's value (and one failed run that must be ignored)."""
    n = len(S_f_by_seed) + 1
    sf = np.array([*S_f_by_seed, np.nan])
    top = np.tile(np.linspace(28.0, 1.0, 5), (n, 1))
    if H_f is not None:
        top[:, -1] = H_f
    return xr.Dataset({
        "mu": ("run", np.full(n, 0.3)), "B": ("run", np.full(n, 0.166)),
        "S_i": ("run", np.full(n, 4.5)), "seed": ("run", np.arange(n)),
        "status": ("run", ["ok"] * (n - 1) + ["failed"]),
        "n_loops": ("run", np.full(n, N_S - 1.0)), "N_S": ("run", np.full(n, float(N_S))),
        "n_spacings_final": ("run", np.full(n, 6.0)),
        "S_f_mean_over_d": ("run", sf), "S_f_median_over_d": ("run", sf),
        "H_top_over_d": (("run", "tick"), top)})


def critical(value=1.6, lo=1.4, hi=1.8, bound=""):
    one = {"mu": [0.3], "B": [0.166]}
    arr = (("mu", "B"),)
    v = {}
    for rd in fp.READINGS:
        v[f"{rd}_over_d"] = (*arr, [[value if not bound else np.nan]])
        v[f"{rd}_lo_over_d"] = (*arr, [[lo if not bound else np.nan]])
        v[f"{rd}_hi_over_d"] = (*arr, [[hi if not bound else np.nan]])
        v[f"{rd}_bound"] = (*arr, [[bound]])
        v[f"{rd}_bound_over_d"] = (*arr, [[value if bound else np.nan]])
    v["alpha_measured"] = (*arr, [[29.0]])
    return xr.Dataset(v, coords=one)


def test_lines_read_s_f_against_s_c():
    rows = fp.lines(synthetic([1.5, 1.6, 1.7], H_f=11.2), critical())
    assert len(rows) == 1
    r = rows[0]
    assert r["seeds"] == 3 and r["N_S"] == 7 and r["alpha_measured"] == 29.0
    m, lo, hi = r["mean"]
    assert math.isclose(m, 1.6) and lo < 1.5 < 1.7 < hi
    x = r["mean_over_S_c_escape"]
    assert math.isclose(x["value"], 1.0) and math.isclose(x["lo"], lo / 1.8)
    assert math.isclose(x["hi"], hi / 1.4)
    # H_f = S_c N_S exactly: 1
    assert math.isclose(r["H_f_over_S_c_escape_N_S"]["value"], 11.2 / 7 / 1.6)
    assert math.isclose(r["S_i_over_S_c_mle"]["value"], 4.5 / 1.6)
    text = fp.table(rows)
    assert "| 0.3 | 29.0 (16.7) | 4.5 (2.81" in text and "1.00 [" in text


def test_lines_give_a_bound_where_s_c_is_bounded():
    r = fp.lines(synthetic([0.6, 0.7, 0.8]), critical(value=0.85, bound="<"))[0]
    x = r["median_over_S_c_escape"]
    assert x["bound"] == ">" and math.isclose(x["bound_value"], r["median"][1] / 0.85)
    assert "> " in fp.table([r])


def test_an_old_pedestal_dataset_is_named_not_misread():
    old = synthetic([1.0, 1.1]).drop_vars(["S_f_mean_over_d", "N_S"])
    with pytest.raises(ValueError, match="S_f_mean_over_d, N_S.*collect it again"):
        fp.lines(old, critical())


def test_paired_table_pairs_runs_on_the_same_pours():
    base = synthetic([1.0, 1.2, 1.4], H_f=10.0)
    slow = synthetic([1.5, 1.7, 1.9], H_f=12.0)
    for ds, cpu in ((base, 10.0), (slow, 40.0)):
        ds["cpu_seconds"] = ("run", np.full(ds.sizes["run"], cpu))
    slow.attrs["param_lift_speed"], base.attrs["param_lift_speed"] = 0.02, 0.2
    text = fp.paired_table(slow, base, critical())
    # every pair differs by +0.5 d in S_f and +2 d in height: zero spread, a point interval
    assert "| 0.3 | 4.5 | 3 |" in text and "+0.50 [+0.50, +0.50]" in text
    assert "+2.0 [+2.0, +2.0]" in text and "4.0×" in text and "lift 0.02 m/s" in text
