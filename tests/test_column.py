"""Whole column runs on a small geometry (real LAMMPS, seconds each)."""

import subprocess
import sys

import numpy as np
import pytest

from elastogranular import record, runner

SMALL = {"R_mold": 0.025, "H_i": 0.06}

pytestmark = pytest.mark.lammps


def run(tmp_path, name, **kw):
    return record.read(runner.run_column(kw, tmp_path / name, progress=lambda s: None))


@pytest.fixture(scope="module")
def standing(tmp_path_factory):
    return record.read(runner.run_column({**SMALL, "mu": 0.5, "S_i": 0.75, "seed": 1},
                                         tmp_path_factory.mktemp("stand"),
                                         progress=lambda s: None))


@pytest.mark.smoke
def test_dense_loops_stand(standing):
    assert standing.attrs["status"] == "ok"
    assert float(standing["H_f_over_H_i"]) >= 0.9
    assert float(standing["lost_atoms"]) == 0
    assert float(standing["max_bond_strain"]) < 0.05


@pytest.mark.smoke
def test_sparse_loops_collapse(tmp_path, small):
    ds = run(tmp_path, "collapse", **small, mu=0.5, S_i=4.0, seed=1)
    assert ds.attrs["status"] == "ok"
    assert float(ds["H_f_over_H_i"]) < 0.7
    assert float(ds["n_remaining"]) < float(ds["n_grains"])


def test_same_seed_same_result_and_record_round_trip(tmp_path, small, standing):
    again = run(tmp_path, "again", **small, mu=0.5, S_i=0.75, seed=1)
    assert float(again["H_f"]) == float(standing["H_f"])
    np.testing.assert_array_equal(again["H_top"].values, standing["H_top"].values)
    other = run(tmp_path, "other", **small, mu=0.5, S_i=0.75, seed=2)
    assert float(other["H_i"]) != float(standing["H_i"])  # the seed changes the packing
    # round trip: parameters and provenance travel with the data
    p = record.params_of(again)
    assert p["mu"] == 0.5 and p["S_i"] == 0.75 and p["seed"] == 1 and p["R_mold"] == 0.025
    for key in ("lammps_version", "dt_limited_by", "dt_candidates", "git_commit", "status"):
        assert key in again.attrs
    assert float(again["steps"]) > 0 and float(again["wall_time"]) > 0
    assert again["H_top"].attrs["units"] == "m"
    assert again.sizes["loop"] == int(again["n_loops"])
    effects = again.attrs["effects"]
    assert "rolling_friction" in effects and "mold_lift" in effects
    assert "drop_impact" not in effects


@pytest.mark.smoke
def test_loop_beads_do_not_spin(standing):
    """Beads are integrated without rotation (no ball bearings), by decision."""
    assert standing.attrs["beads_spin"] == 0
    assert float(standing["max_bead_omega"]) == 0.0


@pytest.mark.smoke
def test_blown_up_run_is_marked_failed_not_complete(tmp_path, small):
    ds = run(tmp_path, "boom", **small, mu=0.5, S_i=1.0, seed=1, dt=2e-4, dt_override=True,
             shared_pour=False)  # inline: this run's own monitors stop it
    assert ds.attrs["status"].startswith("failed")
    assert "health check health_ke" in ds.attrs["status"]  # names what broke
    assert np.isnan(float(ds["H_f"])) and np.isnan(float(ds["H_f_over_H_i"]))
    assert ds.attrs["dt_override"] == 1


@pytest.mark.smoke
def test_cli_run_prints_result_and_progress(tmp_path):
    out = tmp_path / "cli"
    proc = subprocess.run([sys.executable, "-m", "elastogranular.cli", "run", "--mu", "0.5",
                           "--B", "0.166", "--S-i", "4", "--seed", "3", "--out", str(out),
                           "--set", "R_mold=0.025", "--set", "H_i=0.06", "--strict"],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert '"status": "ok"' in proc.stdout
    assert "phase lift" in proc.stderr and "dt =" in proc.stderr
    assert (out / "record.nc").exists() and not (out / "record.nc.partial").exists()


def test_a_pour_from_other_grains_is_refused_and_a_failed_pour_fails_the_run(tmp_path, small):
    from elastogranular import params

    pour = runner.run_scene({**small, "mu": 0.5, "seed": 1}, tmp_path / "pour", "pour",
                            progress=lambda s: None)
    # Same pour, another spacing and loop knob: accepted (the run's record names it).
    ok = run(tmp_path, "from_pour", **small, mu=0.5, S_i=2.0, seed=1, bead_mass_scale=1.0)
    assert ok.attrs["pour_protocol"] == "own"  # run() pours itself: same packing hash
    assert ok.attrs["packing_sha256"] == runner.packing_hash(
        record.read(pour)["final_position"].values)
    with pytest.raises(params.ParameterError, match=r"other values of \['mu'\]"):
        runner.run_column({**small, "mu": 0.3, "S_i": 2.0, "seed": 1}, tmp_path / "x",
                          pour=pour, progress=lambda s: None)
    bad = record.read(pour)
    bad.attrs["status"] = "failed: health check health_ke breached"
    record.write(bad, tmp_path / "bad" / "record.nc")
    ds = record.read(runner.run_column({**small, "mu": 0.5, "S_i": 2.0, "seed": 1},
                                       tmp_path / "y", pour=tmp_path / "bad" / "record.nc",
                                       progress=lambda s: None))
    assert ds.attrs["status"].startswith("failed: its pour") and "health_ke" in ds.attrs["status"]
    assert np.isnan(float(ds["H_f_over_H_i"]))
