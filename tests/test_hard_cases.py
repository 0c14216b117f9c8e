"""Hard cases stay numerically stable at the automatic timestep (real LAMMPS, small)."""

import numpy as np
import pytest
from hard_cases import BASE, CASES

from elastogranular import params, record, runner
from elastogranular.effects import grains, loops

pytestmark = pytest.mark.lammps


def run(tmp_path, **vals):
    return record.read(runner.run_column(vals, tmp_path, progress=lambda s: None))


@pytest.mark.parametrize("name", sorted(CASES))
def test_hard_case_is_healthy(tmp_path, name):
    ds = run(tmp_path, **CASES[name])
    assert ds.attrs["status"] == "ok", ds.attrs["status"]
    if name == "frictionless":  # the record says which effects were switched on
        assert "sliding_friction" not in ds.attrs["effects"]
        assert "rolling_friction" not in ds.attrs["effects"]
    assert float(ds["lost_atoms"]) == 0
    assert np.isfinite(float(ds["H_f"])) and float(ds["H_f"]) >= 0  # 0: all grains left
    assert float(ds["max_bond_strain"]) < loops.STRAIN_BOUND
    assert float(ds["max_overlap_over_d_run"]) < grains.OVERLAP_BOUND
    assert np.isfinite(ds["ke_per_grain"].values).all()
    # energy stays bounded: never above what falling from the top of the pour could give
    m_g = 2500 * np.pi / 6 * 0.0115**3 * 9.81
    assert float(ds["ke_per_grain"].max()) < m_g * 0.2
    # at the end no grain has more than the energy to climb one diameter (frictionless
    # grains may still roll on the floor)
    assert float(ds["final_ke_per_grain"]) < m_g * 0.0115


def test_too_soft_string_is_stopped_by_the_strain_monitor(tmp_path):
    ds = run(tmp_path, **BASE, bond_stiffness_scale=1e-4)
    status = ds.attrs["status"]
    assert status.startswith("failed: health check health_strain")
    assert "step" in status and "t = " in status
    assert np.isnan(float(ds["H_f"]))


# dt is a pour key: with a shared pour, the pour would blow up first (and the run say so,
# test_column); inline, the whole protocol's monitors are under test.
def test_too_large_dt_is_stopped_by_a_health_monitor(tmp_path):
    ds = run(tmp_path, **BASE, dt=1e-4, dt_override=True, shared_pour=False)
    assert ds.attrs["status"].startswith("failed: health check health_"), ds.attrs["status"]
    assert ds.attrs["dt_override"] == 1


def test_far_too_large_dt_fails_loudly(tmp_path):
    ds = run(tmp_path, **BASE, dt=4e-4, dt_override=True, shared_pour=False)
    assert ds.attrs["status"].startswith(("failed: health check", "failed: numerical blow-up"))
    assert ds.attrs["dt_override"] == 1


def test_a_blown_up_shared_pour_fails_its_run_and_says_so(tmp_path):
    ds = run(tmp_path, **BASE, dt=1e-4, dt_override=True)
    status = ds.attrs["status"]
    assert status.startswith("failed: its pour mu") and "health check health_" in status
    assert ds.attrs["pour_protocol"] == "own" and np.isnan(float(ds["H_f"]))


def test_rigid_rings_that_reach_the_floor_stay_stable(tmp_path):
    """Rings 0.5 d apart: the lowest one falls onto the floor against the mold. Each bead
    then carries its own mass on two wall contacts (timestep candidate ring_on_walls);
    before that candidate the run blew up at the grains' dt (9.6e-6 s here)."""
    vals = {**BASE, "mu": 0.5, "S_i": 0.5}
    p = params.validate(vals, "rigid_rings")
    ds = record.read(runner.run_scene(p, tmp_path, "rigid_rings", progress=lambda s: None))
    assert ds.attrs["status"] == "ok", ds.attrs["status"]
    assert ds.attrs["dt_limited_by"] == "ring_on_walls"
    assert float(ds["lost_atoms"]) == 0
    assert float(ds["final_ke_per_grain"]) < 2500 * np.pi / 6 * 0.0115**3 * 9.81 * 0.0115


def test_rigid_rings_under_the_plate_stay_stable(tmp_path):
    """A rigid ring on the floor under a plate: the plate's load presses its beads into
    the floor far harder than any impact (timestep candidate bead_under_plate). Before
    that candidate this column blew up at 2.5e5 Pa with dt = 6.2e-6 s (ring_on_walls)."""
    vals = {**BASE, "mu": 0.5, "S_i": 1.0, "seed": 4, "bond_stiffness_scale": 1.0,
            "plate_speed": 0.01, "strain_max": 0.08, "stress_max": 5e5}
    p = params.validate(vals, "compression_rigid")
    ds = record.read(runner.run_scene(p, tmp_path, "compression_rigid",
                                      progress=lambda s: None))
    assert ds.attrs["status"] == "ok", ds.attrs["status"]
    assert ds.attrs["dt_limited_by"] == "bead_under_plate"
    assert float(ds["lost_atoms"]) == 0
    assert float(ds["final_strain"]) >= 0.079  # loaded to its strain limit
