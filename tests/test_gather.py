"""Gather: records in, coordinates from each record's own parameters; then the fit."""

import numpy as np
import pytest
import xarray as xr

from elastogranular import gather, params, record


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
    crit = gather.fit_all(back, min_points=2, n_boot=20)
    assert crit["S_c_over_d"].dims == ("mu", "B")
    assert crit.attrs["theory_d"] == 0.0115 and crit.attrs["gamma"] == 0.9
    assert "package_versions" in crit.attrs
    inside = crit["S_c_in_sampled_range"].values
    S = crit["S_c_over_d"].values
    assert ((inside == 1) == ((S >= 1.0) & (S <= 2.0))).all()


def test_rigid_rings_are_gathered_at_infinite_B(tmp_path):
    paths = [fake_record(tmp_path / f"r{S}" / "record.nc", 0.3, 0.166, S, 1, 0.9,
                         scene="rigid_rings") for S in (1.0, 2.0)]
    ds = gather.gather(paths)
    assert ds["B"].values.tolist() == [np.inf]


def test_two_records_of_one_point_are_an_error(tmp_path):
    a = fake_record(tmp_path / "a" / "record.nc", 0.3, 0.166, 1.0, 1, 0.9)
    b = fake_record(tmp_path / "b" / "record.nc", 0.3, 0.166, 1.0, 1, 0.8)
    with pytest.raises(ValueError, match="two records at"):
        gather.gather([a, b])
