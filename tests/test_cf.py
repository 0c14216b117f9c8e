"""CF global attributes: what record.write stamps on every netCDF file."""

import numpy as np
import pytest
import xarray as xr

from elastogranular import cf, gather, record, study_kinds


def test_every_written_file_carries_the_cf_globals_and_history_grows(tmp_path):
    ds = xr.Dataset({"x": ("n", np.arange(3.0), {"units": "m", "long_name": "x"})})
    first = record.read(record.write(ds, tmp_path / "heights.nc"))
    assert first.attrs["Conventions"] == "CF-1.10"
    assert first.attrs["title"] == study_kinds.TITLES["heights.nc"]
    assert "Soft Matter 17" in first.attrs["references"]
    assert first.attrs["source"].startswith("elastogranular ")
    assert len(first.attrs["history"].splitlines()) == 1
    # a file derived from another keeps its parent's history and adds a line
    second = record.read(record.write(first, tmp_path / "critical_spacing.nc"))
    assert second.attrs["title"] == study_kinds.TITLES["critical_spacing.nc"]
    assert len(second.attrs["history"].splitlines()) == 2
    assert "history" not in ds.attrs  # the caller's dataset is left alone
    assert cf.title("other.nc") == "elastogranular dataset other.nc"


def _pass(d: float, units: bool) -> xr.Dataset:
    dims = ("mu", "B", "S_i", "seed")
    ds = xr.Dataset({"H_f": (dims, np.ones((1, 1, 1, 1))),
                     "status": (dims, np.full((1, 1, 1, 1), "ok")),
                     "run_id": (dims, np.full((1, 1, 1, 1), "a")),
                     "round": (dims, np.zeros((1, 1, 1, 1), int))},
                    coords={"mu": [0.3], "B": [0.1], "S_i": [1.0], "seed": [1]})
    ds = ds.assign_coords(S_i_m=("S_i", [d], {"units": "m"}))
    ds.attrs = {"geometry_d": d, "refined": 0}
    if units:
        ds.attrs["geometry_d_units"] = "m"
    return ds


def test_passes_written_before_and_after_the_geometry_units_merge():
    a, b = _pass(0.0115, False), _pass(0.0115, True).assign_coords(seed=[2])
    merged = gather.merge([a, b], ["old", "new"])
    assert merged.sizes["seed"] == 2
    # a different geometry is still another study
    c = _pass(0.02, True).assign_coords(seed=[3])
    with pytest.raises(ValueError, match="geometry_d"):
        gather.merge([a, c], ["old", "other"])
