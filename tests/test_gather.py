"""Gather: records in, coordinates from each record's own parameters; then the fit."""

import json

import numpy as np
import pytest
import xarray as xr

from elastogranular import estimates, gather, params, record, s_c_tables


def fake_record(path, mu, B, S_i, seed, ratio, status="ok", scene="column"):
    p = params.validate({"mu": mu, "B": B, "S_i": S_i, "seed": seed})
    H_i = 0.155
    scal = {"H_i": H_i, "H_f": ratio * H_i, "H_f_over_H_i": ratio, "N_S": 0.16 / (S_i * 0.0115),
            "wall_time": 12.0}
    if status != "ok":
        scal.update(H_i=np.nan, H_f=np.nan, H_f_over_H_i=np.nan)
    ds = record.build(p, scal, {"time": [0, 1], "H_top": [H_i, ratio * H_i],
                                "n_footprint": [400, 300], "ke_per_grain": [1e-3, 1e-8],
                                "bond_strain": [0, 1e-3]},
                      {"loop_height_final": ("loop", [0.01, 0.02])},
                      {"status": status, "lammps_version": "test", "scene": scene,
                       "run_id": path.parent.name})
    record.write(ds, path)
    return path


def test_gather_takes_coordinates_from_the_records(tmp_path):
    paths = []
    for mu in (0.2, 0.4):
        for S in (1.0, 2.0):
            for seed in (1, 2):
                if (mu, S, seed) == (0.4, 2.0, 2):
                    continue  # never run: a hole in the grid
                status = "failed: lost atoms" if (mu, S, seed) == (0.2, 1.0, 1) else "ok"
                rid = params.run_id(mu, 0.1, S, seed)
                paths.append(fake_record(tmp_path / rid / "record.nc", mu, 0.1, S, seed,
                                         1.0 - 0.2 * S + 0.1 * mu, status))
    ds = gather.gather(paths[::-1], {"a": 1})  # order does not matter
    assert dict(ds.sizes) == {"mu": 2, "B": 1, "S_i": 2, "seed": 2}
    assert ds["mu"].values.tolist() == [0.2, 0.4] and ds["S_i"].values.tolist() == [1.0, 2.0]
    assert ds["status"].sel(mu=0.4, B=0.1, S_i=2.0, seed=2).item() == "not run"
    assert ds["run_id"].sel(mu=0.4, B=0.1, S_i=2.0, seed=2).item() == ""
    assert ds["run_id"].sel(mu=0.4, B=0.1, S_i=1.0, seed=2).item() == params.run_id(
        0.4, 0.1, 1.0, 2)
    assert ds["status"].sel(mu=0.2, B=0.1, S_i=1.0, seed=1).item().startswith("failed")
    assert np.isnan(ds["H_f"].sel(mu=0.4, B=0.1, S_i=2.0, seed=2))
    assert np.isnan(ds["H_f"].sel(mu=0.2, B=0.1, S_i=1.0, seed=1))
    assert float(ds["H_f_over_H_i"].sel(mu=0.4, B=0.1, S_i=1.0, seed=1)) == np.float64(
        1.0 - 0.2 + 0.04)
    assert ds.attrs["n_runs_ok"] == 6 and ds.attrs["n_runs"] == 7
    assert ds["H_f"].attrs["units"] == "m" and "long_name" in ds["H_f"].attrs
    assert ds.attrs["lammps_version"] == "test"
    assert "xarray" in ds.attrs["package_versions"] and "netCDF4" in ds.attrs["package_versions"]
    assert ds["S_i_m"].values.tolist() == [0.0115, 0.023]
    out = tmp_path / "heights.nc"
    gather.write_netcdf(ds, out)
    back = xr.open_dataset(out)
    assert back["status"].dtype.kind in "OU"
    assert float(back["H_f"].sel(mu=0.4, B=0.1, S_i=1.0, seed=1)) == float(
        ds["H_f"].sel(mu=0.4, B=0.1, S_i=1.0, seed=1))
    crit = estimates.fit_all(back, min_points=2, n_boot=20)
    assert crit["S_c_over_d"].dims == ("mu", "B")
    assert crit.attrs["theory_d"] == 0.0115 and crit.attrs["gamma"] == 0.9
    assert "package_versions" in crit.attrs
    S = crit["S_c_over_d"].values
    bounded = crit["S_c_bound"].values != ""
    # Appendix A is a value inside the sampled spacings, or NaN with a bound at their edge.
    assert (np.isnan(S) | ((S >= 1.0) & (S <= 2.0))).all()
    assert np.isin(crit["S_c_bound_over_d"].values[bounded], [1.0, 2.0]).all()
    assert ds["round"].sel(mu=0.4, B=0.1, S_i=2.0, seed=2) == -1
    assert ds["round"].sel(mu=0.4, B=0.1, S_i=1.0, seed=2) == 0


def synthetic_heights(S_c_seeds, spacings, collapsed=lambda N: 0.04 * N, H_d=13.9):
    """heights.nc-like data: seed k stands (0.95) below S_c_seeds[k], else follows
    ``collapsed`` (H_f/H_i vs N_S); NaN where a seed has no run at a spacing."""
    S = np.array(sorted({x for sp in spacings for x in sp}))
    ratio = np.full((1, 1, len(S), len(S_c_seeds)), np.nan)
    for k, (sc, sp) in enumerate(zip(S_c_seeds, spacings, strict=True)):
        for x in sp:
            i = int(np.searchsorted(S, x))
            ratio[0, 0, i, k] = 0.95 if x < sc else min(collapsed(H_d / x), 0.85)
    N = np.broadcast_to((H_d / S)[None, None, :, None], ratio.shape)
    dims = ("mu", "B", "S_i", "seed")
    ds = xr.Dataset({"H_f_over_H_i": (dims, ratio), "N_S": (dims, np.where(np.isnan(ratio),
                                                                           np.nan, N)),
                     "H_i": (dims, np.where(np.isnan(ratio), np.nan, 0.16))},
                    coords={"mu": [0.3], "B": [0.166], "S_i": S,
                            "seed": np.arange(1, len(S_c_seeds) + 1)})
    ds.attrs.update({"geometry_d": 0.16 / H_d, "geometry_H_i": 0.16, "geometry_R_mold": 0.04,
                     "geometry_h": 0.0015, "geometry_rho_g": 2500.0, "geometry_g": 9.81})
    return ds


def test_fit_all_transition_on_refined_spacings():
    grid = [0.5, 1.0, 1.5, 2.0, 3.0, 4.0]
    truth = [1.55, 1.62, 1.71, 1.8]
    # Each seed refined around its own switch (a union of spacings, NaN elsewhere).
    extra = [[1.75, 1.625, 1.5625], [1.75, 1.625, 1.5625], [1.75, 1.625, 1.6875],
             [1.75, 1.875, 1.8125]]
    h = synthetic_heights(truth, [grid + e for e in extra])
    c = estimates.fit_all(h, n_boot=2000, level=0.9, min_points=3).sel(mu=0.3, B=0.166)
    tr = float(c["S_c_transition_over_d"])
    assert tr == pytest.approx(np.mean(truth), abs=0.04)
    assert float(c["S_c_transition_lo_over_d"]) < np.mean(truth) < float(
        c["S_c_transition_hi_over_d"])
    assert int(c["n_seeds_bracketed"]) == 4 and str(c["S_c_transition_bound"].values) == ""
    assert c["seed_bracket_kind"].values.tolist() == ["bracket"] * 4
    assert (c["seed_bracket_hi_over_d"] - c["seed_bracket_lo_over_d"]).max() <= 0.1
    assert float(c["bracket_lo_over_d"]) <= min(truth) and float(c["bracket_hi_over_d"]) >= max(
        truth)


def test_appendix_a_maps_the_crossing_back_with_the_h_i_of_n_s():
    # collapsed branch H_f/H_i = 0.2 + 0.02 N_S crosses 0.9 at N_c = 35, i.e. S_c/d =
    # (H_i/d)/N_c with the nominal H_i that N_S is made of (13.9/35 = 0.397). The measured
    # H_i (here 5 % short) must not enter: it would put S_c at 0.377.
    grid = [[0.3, 0.35, 0.45, 0.5, 0.6, 0.7, 0.8]] * 3
    h = synthetic_heights([0.4] * 3, grid, collapsed=lambda N: 0.2 + 0.02 * N)
    h["H_i"] = h["H_i"] * 0.95
    c = estimates.fit_all(h, n_boot=200, min_points=3).sel(mu=0.3, B=0.166)
    assert float(c["S_c_over_d"]) == pytest.approx(13.9 / 35, abs=2e-3)


def test_the_fit_records_its_bootstrap_and_another_rng_seed_redraws_it():
    # the intervals are one bootstrap draw: n_boot and its rng seed travel with them, and
    # the point estimates do not depend on the draw
    h = synthetic_heights([0.35, 0.45, 0.5], [[0.3, 0.4, 0.5, 0.6, 0.7, 0.8]] * 3,
                          collapsed=lambda N: 0.2 + 0.02 * N)
    a, b = (estimates.fit_all(h, n_boot=200, min_points=3, rng_seed=k) for k in (0, 7))
    assert (a.attrs["n_boot"], a.attrs["bootstrap_rng_seed"]) == (200, 0)
    assert b.attrs["bootstrap_rng_seed"] == 7
    for v in ("S_c_transition_over_d", "S_c_over_d"):
        np.testing.assert_array_equal(a[v].values, b[v].values)
    assert not np.array_equal(a["S_c_transition_lo_over_d"].values,
                              b["S_c_transition_lo_over_d"].values)


def test_appendix_a_past_the_data_is_a_bound_not_a_value():
    # Every spacing collapses to a flat heap (the low-friction case): a fit of that branch
    # extrapolates to S_c far below the smallest spacing; it must be NaN with '<' S_min.
    h = synthetic_heights([0.1, 0.1, 0.1], [[0.5, 1.0, 1.5, 2.0, 3.0]] * 3,
                          collapsed=lambda N: 0.2 + 0.004 * N)
    rng = np.random.default_rng(1)
    h["H_f_over_H_i"] = h["H_f_over_H_i"] + rng.normal(0, 0.002, h["H_f_over_H_i"].shape)
    c = estimates.fit_all(h, n_boot=200, min_points=3).sel(mu=0.3, B=0.166)
    assert np.isnan(float(c["S_c_over_d"])) and str(c["S_c_bound"].values) == "<"
    assert float(c["S_c_bound_over_d"]) == 0.5 and "below the smallest" in str(
        c["fit_reason"].values)
    assert str(c["S_c_transition_bound"].values) == "<"
    assert float(c["S_c_transition_bound_over_d"]) == pytest.approx(0.5)
    assert int(c["S_c_in_bracket"]) == 0


def test_rigid_rings_are_gathered_at_infinite_B(tmp_path):
    paths = [fake_record(tmp_path / f"r{S}" / "record.nc", 0.3, 0.166, S, 1, 0.9,
                         scene="rigid_rings") for S in (1.0, 2.0)]
    ds = gather.gather(paths)
    assert ds["B"].values.tolist() == [np.inf]
    # refined: their chains carry no B (the scene does not sweep it) and land at B = inf
    state = {"runs": [{"run_id": f"r{S}", "round": k} for k, S in enumerate((1.0, 2.0))],
             "chains": [{"mu": 0.3, "B": None, "seed": 1, "end": "converged"}],
             "tolerance": 0.15, "max_rounds": 2, "round": 1}
    ds = gather.gather(paths, refine_state=state)
    assert ds["chain_end"].sel(mu=0.3, B=np.inf, seed=1).item() == "converged"
    assert ds["round"].sel(mu=0.3, B=np.inf, S_i=2.0, seed=1).item() == 1


def test_two_records_of_one_point_are_an_error(tmp_path):
    a = fake_record(tmp_path / "a" / "record.nc", 0.3, 0.166, 1.0, 1, 0.9)
    b = fake_record(tmp_path / "b" / "record.nc", 0.3, 0.166, 1.0, 1, 0.8)
    with pytest.raises(ValueError, match="two records at"):
        gather.gather([a, b])


def _pass(tmp_path, name, mus, spacings=(1.0, 2.0), skip=()):
    paths = [fake_record(tmp_path / name / params.run_id(mu, 0.1, S, seed) / "record.nc",
                         mu, 0.1, S, seed, 1.0 - 0.3 * S + 0.2 * mu + 0.01 * seed)
             for mu in mus for S in spacings for seed in (1, 2) if (mu, S, seed) not in skip]
    return paths


def test_passes_merge_into_what_one_gather_of_all_their_runs_gives(tmp_path):
    a = _pass(tmp_path, "a", (0.2, 0.6), skip={(0.6, 2.0, 2)})
    a.append(fake_record(tmp_path / "a" / "failed" / "record.nc", 0.6, 0.1, 2.0, 2, 0.5,
                         status="failed: lost atoms after the lift"))
    b = _pass(tmp_path, "b", (0.4,), spacings=(1.0, 1.5, 2.0))
    whole = gather.gather(a + b)
    m = gather.merge([gather.gather(b), gather.gather(a)], ["b.nc", "a.nc"])
    assert dict(m.sizes) == dict(whole.sizes) == {"mu": 3, "B": 1, "S_i": 3, "seed": 2}
    for v in whole.data_vars:
        x, y = whole[v].values, m[v].values
        assert (np.array_equal(x, y, equal_nan=True) if x.dtype.kind == "f"
                else (x == y).all()), v
    # a pass's longer strings survive the merge whole
    assert m["status"].sel(mu=0.6, B=0.1, S_i=2.0, seed=2).item() == (
        "failed: lost atoms after the lift")
    assert m["status"].sel(mu=0.2, B=0.1, S_i=1.5, seed=1).item() == "not run"
    assert m["round"].sel(mu=0.2, B=0.1, S_i=1.5, seed=1).item() == -1
    assert m["S_i_m"].values.tolist() == whole["S_i_m"].values.tolist()
    assert m.attrs["n_runs"] == whole.attrs["n_runs"] == len(a) + len(b)
    assert [p["source"] for p in json.loads(m.attrs["passes"])] == ["b.nc", "a.nc"]
    # and the fit of the merge is the fit of the whole
    fa, fw = (estimates.fit_all(x, min_points=2, n_boot=20) for x in (m, whole))
    np.testing.assert_array_equal(fa["S_c_over_d"].values, fw["S_c_over_d"].values)
    out = tmp_path / "merged.nc"
    gather.write_netcdf(m, out)
    assert xr.load_dataset(out)["status"].sel(mu=0.2, B=0.1, S_i=1.5, seed=1).item() == (
        "not run")


def test_a_pass_of_more_seeds_widens_one_line_only(tmp_path):
    """A pass that gives one mu line seeds 4-5 (more_seeds) merges into a study whose other
    line keeps its 3 seeds: that line's estimates are what they were alone, the extended
    line's come from all 5 of its seeds."""
    switch = {1: 1.25, 2: 1.75, 3: 1.25, 4: 1.75, 5: 1.25}  # each seed's crossing [d]

    def ratio(S, sd):  # standing below the seed's crossing, a collapsed branch above
        return 0.95 if S < switch[sd] else 0.85 - 0.3 * (S - switch[sd])

    def runs(name, mus, seeds):
        return [fake_record(tmp_path / name / params.run_id(mu, 0.1, S, sd) / "record.nc",
                            mu, 0.1, S, sd, ratio(S, sd))
                for mu in mus for S in (0.5, 1.0, 1.5, 2.0, 2.5) for sd in seeds]

    base = gather.gather(runs("base", (0.3, 0.5), (1, 2, 3)))
    more = gather.gather(runs("more", (0.5,), (4, 5)))
    m = gather.merge([base, more], ["base.nc", "more.nc"])
    assert m["seed"].values.tolist() == [1, 2, 3, 4, 5]
    fm, fb = (estimates.fit_all(x, min_points=2, n_boot=50) for x in (m, base))
    assert fm["n_seeds"].sel(mu=0.3).item() == 3 and fm["n_seeds"].sel(mu=0.5).item() == 5
    for v in ("S_c_transition_over_d", "S_c_transition_lo_over_d", "S_c_transition_hi_over_d",
              "S_c_over_d", "S_c_over_d_boot_lo", "S_c_over_d_boot_hi"):
        assert np.isfinite(fb[v].sel(mu=0.3).item()), v
        assert fm[v].sel(mu=0.3).item() == pytest.approx(fb[v].sel(mu=0.3).item()), v
    # the extended line's midpoint mean is over its five seeds' brackets
    mids = [(1.0 + 1.5) / 2 if switch[sd] < 1.5 else (1.5 + 2.0) / 2 for sd in range(1, 6)]
    assert fm["S_c_transition_over_d"].sel(mu=0.5).item() == pytest.approx(np.mean(mids))
    assert fm["seed_bracket_kind"].sel(mu=0.3, seed=4).item() == "not run"


def test_passes_of_other_studies_or_overlapping_runs_do_not_merge(tmp_path):
    a = gather.gather(_pass(tmp_path, "a", (0.2,)))
    with pytest.raises(ValueError, match="two passes ran the grid point"):
        gather.merge([a, gather.gather(_pass(tmp_path, "b", (0.2, 0.4)))], ["a", "b"])
    other = a.copy()
    other.attrs = {**a.attrs, "geometry_rho_g": 70.0}
    with pytest.raises(ValueError, match="another study.*geometry_rho_g"):
        gather.merge([a, other], ["a", "c"])


def test_versus_theory_states_a_bound_as_what_it_implies():
    assert s_c_tables._versus_theory(np.nan, np.nan, np.nan, "<", 0.5, 0.15) == (
        "theory inside the bound")
    assert s_c_tables._versus_theory(np.nan, np.nan, np.nan, "<", 0.5, 0.8) == (
        "below theory by more than 0.30")
    assert s_c_tables._versus_theory(np.nan, np.nan, np.nan, ">", 2.5, 1.9) == (
        "above theory by more than 0.60")
    assert s_c_tables._versus_theory(1.2, 1.0, 1.5, "", np.nan, 1.1) == "+0.10 [-0.10, +0.40]"


def _two_regimes():
    grid = [0.5, 1.0, 1.5, 2.0, 3.0, 4.0]
    h = synthetic_heights([1.55, 1.62, 1.71, 1.8], [grid + [1.75, 1.625]] * 4)
    h["status"] = xr.where(np.isfinite(h["H_f_over_H_i"]), "ok", "not run")
    light = h.copy()
    light.attrs = {**h.attrs, "geometry_rho_g": 70.0}
    return [(estimates.fit_all(x, n_boot=300, min_points=3), x) for x in (h, light)]


def test_map_table_lists_each_regime_with_its_beta_he_and_gap_to_theory():
    pairs = _two_regimes()
    rows = s_c_tables.map_table(pairs).splitlines()[2:]
    assert len(rows) == 2
    for row, (c, _) in zip(rows, pairs, strict=True):
        cells = [x.strip() for x in row.split("|")[1:-1]]
        c = c.sel(mu=0.3, B=0.166)
        tr, th = float(c["S_c_transition_over_d"]), float(c["theory_S_c_over_d"])
        assert cells[0] == f"{c.attrs['theory_rho_g']:g}"
        assert cells[3] == f"{1 / float(c['beta_he']):.3g}"
        assert cells[9].startswith(f"{tr - th:+.2f} [")
        assert cells[8] == f"{th:.2f} ({c['theory_branch'].values})"
    # beta_he scales with rho_g: the light grains' 1/beta_he is 2500/70 times glass's
    inv = [float(r.split("|")[4]) for r in rows]
    assert inv[1] / inv[0] == pytest.approx(2500 / 70, rel=2e-3)


def test_s_c_map_figures_draw_both_regimes(tmp_path):
    from elastogranular import figures

    files = {}
    for name, (c, _) in zip(("critical", "sweep"), _two_regimes(), strict=True):
        files[name] = str(tmp_path / f"{name}.nc")
        gather.write_netcdf(c, files[name])
    for fig in ("s_c_map", "s_c_map_theory"):
        figures.render(fig, str(tmp_path / fig), {"dpi": 50}, **files)
        assert (tmp_path / f"{fig}.png").stat().st_size > 1000
        assert (tmp_path / f"{fig}.pdf").exists()


def test_a_column_stopped_at_its_fate_counts_as_collapsed_but_not_in_appendix_a():
    grid = [[0.3, 0.35, 0.45, 0.5, 0.6, 0.7, 0.8]] * 3
    h = synthetic_heights([0.4] * 3, grid, collapsed=lambda N: 0.2 + 0.02 * N)
    h["n_remaining"] = xr.where(h["H_f_over_H_i"] > 0.9, 0.97, 0.5) * 100
    h["n_grains"] = h["H_f_over_H_i"] * 0 + 100
    base = estimates.fit_all(h, n_boot=200, min_points=3).sel(mu=0.3, B=0.166)
    # seed 1 at 0.8 d stopped early: its H_f is an upper bound, here far above its rest
    # height (still below gamma): the outcome stays, the fit must not see the height
    fated = h.copy(deep=True)
    fated["fate_stopped"] = h["H_f_over_H_i"] * 0
    fated["fate_stopped"].loc[dict(S_i=0.8, seed=1)] = 1
    fated["H_f_over_H_i"].loc[dict(S_i=0.8, seed=1)] = 0.7
    dropped = h.copy(deep=True)
    dropped["H_f_over_H_i"].loc[dict(S_i=0.8, seed=1)] = np.nan
    a = estimates.fit_all(fated, n_boot=200, min_points=3).sel(mu=0.3, B=0.166)
    b = estimates.fit_all(dropped, n_boot=200, min_points=3).sel(mu=0.3, B=0.166)
    assert float(a["S_c_over_d"]) == float(b["S_c_over_d"])  # Appendix A leaves it out
    assert float(a["S_c_over_d"]) != pytest.approx(float(
        estimates.fit_all(fated.drop_vars("fate_stopped"), n_boot=200, min_points=3).sel(
            mu=0.3, B=0.166)["S_c_over_d"]), abs=1e-6)  # (its height would have moved it)
    # its outcome still counts: the seeds' brackets are the base's
    np.testing.assert_array_equal(a["seed_bracket_lo_over_d"].values,
                                  base["seed_bracket_lo_over_d"].values)
    # a fate bound looser than the line's gamma decided nothing: refused
    loose = fated.copy(deep=True)
    loose["H_f_over_H_i"].loc[dict(S_i=0.8, seed=1)] = 0.93
    with pytest.raises(ValueError, match="fate_height"):
        estimates.fit_all(loose, n_boot=20, min_points=3)
