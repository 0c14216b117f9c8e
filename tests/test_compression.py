"""The compression scenes: a plate loads the standing column (params, effects, measurement;
real LAMMPS on a small column)."""

import math

import numpy as np
import pytest
import xarray as xr

from elastogranular import (
    compression_data,
    lammps_input,
    measure,
    params,
    record,
    runner,
    scene,
    timestep,
)
from elastogranular.kinds.compression import compression
from elastogranular.scene import BEAD

SMALL = {"R_mold": 0.025, "H_i": 0.06}
TRUE_EA = {"bond_stiffness_scale": 1.0}


def test_softened_strings_are_refused_with_the_knob_and_its_bound():
    with pytest.raises(params.ParameterError) as exc:
        params.validate({"S_i": 1.5}, "compression")  # the preset's EA/10
    msg = str(exc.value)
    assert "bond_stiffness_scale" in msg and "stress_max" in msg
    # the bound it names is the one that passes, and just below it fails
    need = float(msg.split("bond_stiffness_scale >= ")[1].split(",")[0])
    params.validate({"S_i": 1.5, "bond_stiffness_scale": need * 1.001}, "compression")
    with pytest.raises(params.ParameterError):
        params.validate({"S_i": 1.5, "bond_stiffness_scale": need * 0.99}, "compression")
    # p R S / EA at the true stiffness: 2e5 Pa x 4 cm x 1.5 d over E_l pi h^2 / 4
    p = params.validate({"S_i": 1.5, **TRUE_EA}, "compression")
    assert params.hoop_strain(p) == pytest.approx(
        2e5 * 0.04 * 1.5 * 0.0115 / (1e9 * math.pi * 0.0015**2 / 4))
    # rigid rings carry no bonds: nothing to refuse
    params.validate({"S_i": 1.5}, "compression_rigid")


def test_grains_softened_for_their_weight_are_refused_under_a_plate():
    light = {"S_i": 1.0, "rho_g": 70.0, "max_overlap": 3e-4, **TRUE_EA}
    with pytest.raises(params.ParameterError, match="E_g_scale >= "):
        params.validate(light, "compression")
    params.validate({**light, "max_overlap": 0.0}, "compression")  # unsoftened: accepted
    # Hertz, sphere on a wall: F = 4/3 E* sqrt(d/4) delta^1.5 with F = stress_max d^2
    p = params.validate({"S_i": 1.0, **TRUE_EA}, "compression")
    delta = params.plate_overlap(p) * p["d"]
    E_star = p["E_g"] / (2 * (1 - p["nu_g"] ** 2))
    assert 4 / 3 * E_star * math.sqrt(p["d"] / 4) * delta**1.5 == pytest.approx(
        p["stress_max"] * p["d"] ** 2)


def test_compression_scene_adds_a_plate_phase_and_floor_forces():
    p = params.validate({**SMALL, "mu": 0.5, "S_i": 1.0, **TRUE_EA}, "compression")
    sc = scene.build("compression", p)
    _, script, names, _ = lammps_input.build(sc, timestep.choose(sc)["dt"])
    assert "plate" in names and "loop_stretching" in names
    assert "zplane 0 NULL contacts" in script and "region plate plane" in script
    assert 'print "PHASE compress' in script
    # the loops keep moving while the plate comes down (their integration spans compress)
    compress = script.split('print "PHASE compress')[0].rsplit('print "PHASE settle', 1)[1]
    assert "unfix ib" not in compress
    # a column without a plate keeps its floor as it was
    col = scene.build("column", params.validate({**SMALL, "mu": 0.5, "S_i": 1.0}))
    _, col_script, col_names, _ = lammps_input.build(col, timestep.choose(col)["dt"])
    assert "contacts" not in col_script and "plate" not in col_names
    rigid = scene.build("compression_rigid", params.validate({**SMALL, "mu": 0.5, "S_i": 1.0},
                                                             "compression_rigid"))
    assert rigid.rigid_rings and not len(rigid.loops.bonds)


def _series(strain, stress, H=0.1, R=0.04, n_fp=None):
    strain = np.asarray(strain, float)
    A = math.pi * R**2
    n = len(strain)
    return {"time": np.arange(n) * 0.01, "z_plate": H * (1 - strain),
            "F_plate": np.asarray(stress, float) * A, "F_floor": np.asarray(stress) * A + 1.0,
            "bond_strain": np.linspace(0, 0.01, n), "H_c": np.full(n, H),
            "n_footprint": np.full(n, 100.0) if n_fp is None else np.asarray(n_fp, float)}


def _ring_set(z, n=40, R=0.039, stretch=0.0):
    """Particle sets of flat loops at heights z (ring order within each loop)."""
    phi = 2 * np.pi * np.arange(n) / n
    xyz, mol = [], []
    for k, zk in enumerate(z):
        r = R * (1 + stretch)
        xyz.append(np.column_stack([r * np.cos(phi), r * np.sin(phi), np.full(n, zk)]))
        mol.append(np.full(n, k + 1))
    xyz = np.vstack(xyz)
    return {"xyz": xyz, "type": np.full(len(xyz), BEAD), "mol": np.concatenate(mol)}


P = {"d": 0.0115, "R_mold": 0.04, "rho_g": 2500.0, "g": 9.81, "plate_speed": 0.005}


def test_measured_curve_peak_bound_and_failure_modes():
    strain = np.linspace(-0.01, 0.15, 81)
    rising = np.clip(strain, 0, None) * 1e6
    loops0 = _ring_set([0.02, 0.04, 0.06])
    affine = _ring_set(np.array([0.02, 0.04, 0.06]) * (1 - 0.15))
    # still rising at the end: the peak is a bound
    res, arr = measure.compression(P, _series(strain, rising), loops0, affine, 0.0026, 1767.0,
                                   rigid=False)
    assert res["peak_is_bound"] == 1
    assert measure.FAILURE_MODES[res["failure_mode"]] == "bound reached"
    assert res["peak_stress"] == pytest.approx(0.15e6)
    assert arr["plate_strain"][1] == pytest.approx(strain)
    # a peak, then a fall: the strain at the peak, and the mode by what moved
    peaked = np.where(strain < 0.08, rising, 0.08e6 * np.exp(-(strain - 0.08) * 50))
    res, _ = measure.compression(P, _series(strain, peaked), loops0, affine, 0.0026, 1767.0,
                                 rigid=False)
    assert res["peak_is_bound"] == 0 and res["strain_at_peak"] == pytest.approx(0.08, abs=0.002)
    assert measure.FAILURE_MODES[res["failure_mode"]] == "yield"
    slid = _ring_set(np.array([0.02, 0.04 - 0.01, 0.06]) * (1 - 0.15))  # one loop 0.87 d off
    res, _ = measure.compression(P, _series(strain, peaked), loops0, slid, 0.0026, 1767.0,
                                 rigid=False)
    assert measure.FAILURE_MODES[res["failure_mode"]] == "loops slide"
    assert res["max_loop_slip_over_d"] == pytest.approx(0.01 * 0.85 / 0.0115, rel=1e-6)
    fp = np.where(strain < 0.1, 100, 97)  # 3 % of the grains left the footprint
    res, _ = measure.compression(P, _series(strain, peaked, n_fp=fp), loops0, affine, 0.0026,
                                 1767.0, rigid=False)
    assert measure.FAILURE_MODES[res["failure_mode"]] == "grains squeeze out"
    assert res["grains_escaped"] == 3


def test_a_compressed_helix_reads_its_turns_tensions_with_no_closing_bond():
    """A helix's turns are open: bonds join consecutive atom ids only. At rest length it
    carries no tension; read as closed loops, each turn's last-to-first gap (a pitch away)
    would read as a stretched bond."""
    p = params.validate({"mu": 0.5, "S_i": 1.0, "B": 0.166, **TRUE_EA}, "compression_helix")
    lp = scene.build_helix(p)
    n = scene.helix_turns(lp)
    beads = {"xyz": lp.positions, "type": np.full(len(lp.positions), BEAD),
             "mol": lp.loop_index + 1, "id": np.arange(len(lp.positions)) + 1}
    strain = np.linspace(-0.01, 0.15, 81)
    EA = 2 * lp.bond_k * lp.r0
    res, arr = measure.compression(P, _series(strain, np.clip(strain, 0, None) * 1e6), beads,
                                   beads, lp.r0, EA, rigid=False, n_turns=n)
    assert abs(res["max_loop_tension_final"]) < 1e-6 * EA
    assert arr["loop_tension_final"][1].shape == (n,)
    closed, _ = measure.compression(P, _series(strain, strain * 1e6), beads, beads, lp.r0, EA,
                                    rigid=False)
    assert closed["max_loop_tension_final"] > 1e-3 * EA  # what n_turns guards against


def test_one_slip_near_the_end_does_not_make_a_peak():
    strain = np.linspace(0, 0.15, 151)
    stress = strain * 1e6
    slip = stress.copy()
    slip[-3:] *= 0.8  # a slip in the last 0.003 of strain: the column may still climb back
    assert measure.peak_state(strain, slip) == (147, True)
    slip[-12:] *= 0.8  # below the peak for more than PEAK_WINDOW: passed
    assert measure.peak_state(strain, slip) == (138, False)


def test_loop_tension_of_a_uniformly_stretched_ring():
    n, R, EA = 40, 0.039, 1767.0
    r0 = 2 * R * math.sin(math.pi / n)
    t = measure.loop_tensions(_ring_set([0.05], n, R, 0.01)["xyz"], np.ones(n), r0, EA)
    assert t == pytest.approx([EA * 0.01], rel=1e-9)  # chords scale with the radius


def test_inertial_number_is_the_strain_rate_over_the_rearrangement_rate():
    inertial = measure.inertial_number(P, 0.15, 1e4)
    assert inertial == pytest.approx(0.005 / 0.15 * 0.0115 * math.sqrt(2500 / 1e4))
    assert measure.inertial_number(P, 0.15, 0.0) == math.inf


def _pairs_dataset():
    """Three pours, each loaded with rigid rings and with strings: the rings reach the
    stress bound at 5 % strain (strings: 2 kPa there), the same curve, and rings that slide."""
    e = np.linspace(0, 0.15, 151)
    hard = 1e3 * np.exp(e / 0.01)  # 1 kPa at 0, a decade per 2.3 % strain
    bound = np.where(e <= 0.05, hard, np.nan)  # stopped at the stress bound at 5 %
    soft = 2e3 * np.ones_like(e)
    curves = [bound, hard, hard, hard, soft, hard]
    rigid = [1, 0, 1, 0, 1, 0]
    seed = [1, 1, 2, 2, 3, 3]
    return xr.Dataset({
        "strain": (("run", "sample"), np.array([np.where(np.isfinite(c), e, np.nan)
                                                for c in curves])),
        "stress": (("run", "sample"), np.array(curves)),
        "rigid": ("run", rigid), "seed": ("run", seed), "mu": ("run", [0.3] * 6),
        "S_i": ("run", [1.5] * 6), "status": ("run", ["ok"] * 6), "stood": ("run", [1] * 6)})


def test_rigid_rings_and_strings_compare_on_the_same_pour_at_the_strain_both_reached():
    pairs = {q["seed"]: q for q in compression_data.rigid_vs_strings(_pairs_dataset())}
    assert sorted(pairs) == [1, 2, 3]
    # seed 1: the rings stopped at 5 %; the strings are read there, not at 15 %
    assert pairs[1]["strain"] == pytest.approx(0.05)
    assert pairs[1]["strings"] == pytest.approx(1e3 * math.exp(5), rel=1e-9)
    assert pairs[1]["verdict"] == "even"
    assert pairs[2]["verdict"] == "even" and pairs[2]["ratio"] == pytest.approx(1)
    assert pairs[3]["verdict"] == "strings"
    assert pairs[3]["ratio"] == pytest.approx(2e3 / (1e3 * math.exp(15)))


def test_sign_test_of_the_pairs():
    assert compression_data.sign_test(0, 0) == 1.0
    assert compression_data.sign_test(6, 0) == pytest.approx(2 / 64)
    assert compression_data.sign_test(1, 5) == pytest.approx(2 * 7 / 64)
    assert compression_data.sign_test(3, 3) == 1.0


@pytest.fixture(scope="module")
def small_compression(tmp_path_factory):
    """One small, standing column at the true string stiffness, loaded until 8 % strain
    (and the same run again: the same seed must give the same curve)."""
    vals = {**SMALL, "mu": 0.5, "B": 0.166, "S_i": 0.5, "seed": 1, **TRUE_EA,
            "plate_speed": 0.01, "strain_max": 0.08, "stress_max": 1e6}
    out = []
    for k in range(2):
        path = runner.run_scene(vals, tmp_path_factory.mktemp(f"c{k}"), "compression",
                                progress=lambda s: None)
        out.append(record.read(path))
    return out


@pytest.mark.lammps
def test_plate_and_floor_balance_the_column_weight(small_compression):
    ds = small_compression[0]
    assert ds.attrs["status"] == "ok", ds.attrs["status"]
    assert float(ds["H_f_over_H_i"]) > 0.9  # it stood before the plate came
    p = record.params_of(ds)
    n_grains = int(ds["n_grains"])
    W = (n_grains * float(p["rho_g"]) * math.pi / 6 * float(p["d"]) ** 3
         + int(ds["n_beads"]) * float(ds.attrs["bead_mass"]) / float(p["bead_mass_scale"])
         ) * float(p["g"])
    area = math.pi * float(p["R_mold"]) ** 2
    F_plate = ds["plate_stress"].values * area
    F_floor = ds["floor_force"].values
    strain = ds["plate_strain"].values
    before = strain < -0.001  # the plate above every grain: it carries nothing
    assert before.any() and np.all(F_plate[before] == 0)
    assert np.median(F_floor[before]) == pytest.approx(W, rel=0.03)
    loaded = F_plate > 20 * W
    assert loaded.sum() >= 3
    # quasi-static: what the plate pushes, the floor carries, plus the weight
    imbalance = (F_floor[loaded] - F_plate[loaded] - W) / F_plate[loaded]
    assert np.median(np.abs(imbalance)) < 0.02
    assert float(ds["peak_stress"]) > 0 and float(ds["lost_atoms"]) == 0
    assert float(ds["final_strain"]) >= 0.079  # the stop at 0.08, rows 0.001 s apart
    assert float(ds["max_bond_strain_load"]) < params.COMPRESSION_BOND_STRAIN


@pytest.mark.lammps
def test_a_fixed_seed_gives_the_same_stress_strain_curve(small_compression):
    a, b = small_compression
    assert a.attrs["status"] == b.attrs["status"] == "ok"
    np.testing.assert_array_equal(a["plate_stress"].values, b["plate_stress"].values)
    np.testing.assert_array_equal(a["plate_strain"].values, b["plate_strain"].values)
    assert a.attrs["run_id"] == b.attrs["run_id"]


@pytest.fixture(scope="module")
def rings_and_strings(tmp_path_factory):
    """Two small pours at 1 d, each loaded with strings and with rigid rings."""
    out = []
    for seed in (1, 2):
        for kind in ("compression", "compression_rigid"):
            vals = {**SMALL, "mu": 0.5, "B": 0.166, "S_i": 1.0, "seed": seed, **TRUE_EA,
                    "plate_speed": 0.01, "strain_max": 0.08, "stress_max": 5e5}
            path = runner.run_scene(vals, tmp_path_factory.mktemp(f"{kind}{seed}"), kind,
                                    progress=lambda s: None)
            out.append(path)
    return compression(out, {"fit": {"gamma": 0.0}})


@pytest.mark.lammps
def test_rigid_rings_bear_more_than_strings_on_the_same_pour(rings_and_strings):
    """Strings stretch and let the column widen; rigid rings do not. At the strain both
    reached, the rings bore more on each pour. (At a step above bead_under_plate's bound
    the rings slid on both and bore a hundredth of the strings' stress.)"""
    ds = rings_and_strings
    assert (ds["status"].values == "ok").all()
    pairs = compression_data.rigid_vs_strings(ds)
    assert [q["seed"] for q in pairs] == [1, 2]
    assert all(q["verdict"] == "rigid" for q in pairs), pairs
    assert all(q["strain"] > 0.05 for q in pairs)  # compared well into the loading
