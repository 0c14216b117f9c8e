"""The helix column (the paper's Fig. 5c): its geometry and rod model against the loops',
the reading of an uncoiling, and real runs that stand, stay wound and release turns."""

import json
import math

import numpy as np
import pytest
import xarray as xr

from elastogranular import (
    findings_helix,
    lammps_input,
    measure,
    params,
    record,
    runner,
    scene,
    scenes,
    timestep,
)
from elastogranular.kinds import helix_uncoil

SMALL = {"R_mold": 0.025, "H_i": 0.06}


def helix(**kw):
    return scene.build_helix(params.validate({**SMALL, "mu": 0.5, "S_i": 1.0, **kw}, "helix"))


def test_helix_winds_at_its_pitch_with_equal_bonds():
    p = params.validate({**SMALL, "mu": 0.5, "S_i": 1.5}, "helix")
    lp = scene.build_helix(p)
    x = lp.positions
    assert np.allclose(np.hypot(x[:, 0], x[:, 1]), p["R_mold"] - p["h"] / 2)
    assert np.allclose(np.linalg.norm(np.diff(x, axis=0), axis=1), lp.r0)
    n_per = int(np.sum(lp.loop_index == 0))
    assert np.allclose(x[n_per:, 2] - x[:-n_per, 2], 1.5 * p["d"])  # one pitch a turn
    assert x[0, 2] == pytest.approx(p["h"] / 2) and x[-1, 2] <= p["H_i"] - p["h"] / 2
    assert len(lp.bonds) == len(x) - 1 and len(lp.angles) == len(x) - 2  # open ends
    # a turn is one molecule of consecutive beads, counted from the bottom
    assert (np.diff(lp.loop_index) >= 0).all() and scene.helix_turns(lp) == lp.loop_index[-1] + 1
    # every bead's rest angle is the helix's own (stress-free as printed)
    a, b, c = x[lp.angles[:, 0]], x[lp.angles[:, 1]], x[lp.angles[:, 2]]
    cos = np.einsum("ij,ij->i", a - b, c - b) / np.linalg.norm(a - b, axis=1) ** 2
    assert np.allclose(np.degrees(np.arccos(cos)), lp.angle_theta0)


def test_a_helix_of_zero_pitch_is_the_loop_of_the_same_ei():
    p = params.validate({**SMALL, "mu": 0.5, "S_i": 1.0}, "helix")
    ring = scene.build_loops(p, heights=np.array([p["h"] / 2]))
    n = len(ring.positions)
    rise = 1e-6 * p["d"]  # one turn of (nearly) zero pitch
    one = scene.build_helix({**p, "S_i": 1e-6, "H_i": p["h"] + rise * (1 + 1e-6)})
    assert len(one.positions) == n + 1 and scene.helix_turns(one) == 2
    assert np.allclose(one.positions[:n], ring.positions, atol=1e-8)
    assert one.r0 == pytest.approx(ring.r0) and one.bond_k == pytest.approx(ring.bond_k)
    assert one.angle_b == pytest.approx(ring.angle_b)
    assert one.true_bead_mass == pytest.approx(ring.true_bead_mass)
    # the ring's turning angle, at rest in the helix, bent at the ring's stiffness: the
    # loop's cosine E = B (1 + cos th) has E'' = -B cos th at the ring's angle; the helix's
    # cosine/shift with U_min = 2 B has E'' = U_min / 2 at its rest angle
    th = math.radians(one.angle_theta0)
    assert one.angle_theta0 == pytest.approx(180 - 360 / n, abs=1e-3)
    # (they differ by cos(2 pi / n) = 1 - O((2 pi / n)^2 / 2): 0.6 % at this ring's 58 beads)
    assert -ring.angle_b * math.cos(th) == pytest.approx(2 * one.angle_b / 2, rel=0.01)
    assert -ring.angle_b * math.cos(th) / one.angle_b == pytest.approx(
        math.cos(2 * math.pi / n), rel=1e-9)


def test_the_helix_script_rests_its_angles_at_the_helix_and_releases_top_first():
    p = params.validate({**SMALL, "mu": 0.5, "S_i": 1.0, "uncoil_turns": 2}, "helix")
    sc = scene.build("helix", p)
    _, script, names, _ = lammps_input.build(sc, timestep.choose(sc)["dt"], False)
    assert f"angle_style cosine/shift\nangle_coeff 1 {2 * sc.loops.angle_b:.9g}" in script
    n = scene.helix_turns(sc.loops)
    assert scenes.helix_releases(sc) == [n, n - 1]
    assert script.index(f"delete_atoms group turn{n} ") < script.index("PHASE release0")
    assert script.index(f"delete_atoms group turn{n - 1} ") < script.index("PHASE release1")
    assert "pre_curved" in names and "helix_release" in names
    loops_only = scene.build("column", params.validate({**SMALL, "mu": 0.5}, "column"))
    _, s2, _, _ = lammps_input.build(loops_only, timestep.choose(loops_only)["dt"], False)
    assert "angle_style cosine\n" in s2 and "cosine/shift" not in s2


def test_helix_pitch_is_checked_before_a_run():
    with pytest.raises(params.ParameterError, match="S_i >= 2 h/d"):
        params.validate({**SMALL, "S_i": 0.2}, "helix")
    with pytest.raises(params.ParameterError, match="less than one turn"):
        params.validate({**SMALL, "S_i": 5.5}, "helix")
    with pytest.raises(params.ParameterError, match="uncoil_turns"):
        params.validate({**SMALL, "uncoil_turns": -1}, "helix")


def test_helix_turn_heights_and_tensions():
    # two turns of 4 beads in a line, bonds stretched by 1 %: tension EA x 0.01
    ids = np.arange(1, 9)
    mol = np.repeat([1, 2], 4)
    xyz = np.column_stack([np.arange(8) * 1.01, np.zeros(8), np.zeros(8)])
    z, t = measure.helix_turns(ids, mol, xyz, r0=1.0, EA=100.0, n_turns=3)
    assert z[:2] == pytest.approx([0.0, 0.0]) and np.isnan(z[2]) and np.isnan(t[2])
    assert t[:2] == pytest.approx([1.0, 1.0])
    # a missing bead (released) breaks the bonds it held, and no other
    keep = ids != 6
    xyz2 = xyz.copy()
    xyz2[6:, 0] += 0.5  # the beads past the gap moved: a bond across it would read 50 %
    z, t = measure.helix_turns(ids[keep], mol[keep], xyz2[keep], 1.0, 100.0, 2)
    assert t == pytest.approx([1.0, 1.0])
    xyz2[4:, 2] = 0.01  # the second turn lifted
    assert measure.helix_turns(ids, mol, xyz2, 1.0, 100.0, 2)[0] == pytest.approx([0, 0.01])


def synthetic_uncoil(H_steps, pitch=0.01):
    """A record of an uncoiling whose top falls by H_steps[j] after release j."""
    t = np.arange(0, 1.0 + 1e-9, 0.01)
    starts = {"relax": 0.0, "settle": 0.1}
    H = np.full(len(t), 0.05)
    for j, drop in enumerate(H_steps):
        t0 = 0.2 + 0.2 * j
        starts[f"release{j}"] = t0
        H[t > t0 + 0.05] -= drop
    starts["done"] = 1.0
    n = len(H_steps) + 2
    ten = np.tile(np.arange(n, dtype=float), (len(H_steps), 1))
    return xr.Dataset({"H_top": ("time", H), "pitch": pitch, "n_turns": n,
                       "release_turn_tension": (("release", "turn"), ten)},
                      coords={"time": t}, attrs={"phase_start_times": json.dumps(starts)})


def test_uncoil_rows_read_each_release():
    r = helix_uncoil.uncoil_rows(synthetic_uncoil([0.01, 0.0, 0.02]))
    assert r["t"] == pytest.approx([0.2, 0.4, 0.6])
    assert r["drop_over_pitch"] == pytest.approx([1.0, 0.0, 2.0])
    # release j takes the top remaining turn: turn n - 1 - j (0-based)
    assert r["tension"].tolist() == [4.0, 3.0, 2.0]


@pytest.mark.lammps
def test_a_stiff_helix_stands_wound_and_releases_its_turns(tmp_path):
    """A stiff helix of pitch 1 d (the small loops' column stands there) holds the column:
    no bead leaves the column's radius, and released turns are gone, top first."""
    path = runner.run_scene({**SMALL, "mu": 0.5, "B": 1.66, "S_i": 1.0, "seed": 1,
                             "uncoil_turns": 2, "t_turn_max": 0.3}, tmp_path / "h", "helix")
    ds = record.read(path)
    assert ds.attrs["status"] == "ok"
    assert float(ds["H_settled_over_H_i"]) > 0.9
    z = ds["release_turn_z"].values
    n = int(ds["n_turns"])
    assert np.isfinite(z[0]).all() and np.isnan(z[1, n - 1]) and np.isfinite(z[1, :n - 1]).all()
    bead = ds["particle_type"].values == scene.BEAD
    xyz = ds["final_position"].values[bead]
    R = float(ds.attrs["param_R_mold"])
    assert np.hypot(xyz[:, 0], xyz[:, 1]).max() < R + float(ds.attrs["param_h"])
    kept = set(ds["particle_loop"].values[bead].astype(int))
    assert kept == set(range(1, n - 1))  # the top two turns were released


@pytest.mark.lammps
def test_without_torsion_the_open_helix_lets_the_column_go(tmp_path):
    """An open rod with no torsion turns its bending plane freely from bead to bead, so the
    helix opens at no cost in bending (a closed loop cannot: its length bounds what it
    encloses). The same stiff helix that holds with torsion (the test above) fails
    without it."""
    base = {**SMALL, "mu": 0.5, "B": 1.66, "S_i": 1.0, "seed": 1}
    held = record.read(runner.run_scene(base, tmp_path / "t", "helix"))
    free = record.read(runner.run_scene({**base, "torsion_stiffness_scale": 0.0},
                                        tmp_path / "f", "helix"))
    assert float(held["H_f_over_H_i"]) > 0.9 > 0.8 > float(free["H_f_over_H_i"])
    assert "rod_torsion" in held.attrs["effects"] and "rod_torsion" not in free.attrs["effects"]


def test_release_kinds_and_the_uncoil_table():
    assert findings_helix.release_kinds([0.1, 0.9, 1.2, 3.0, np.nan]) == {
        "held": 1, "one_layer": 2, "avalanche": 1}
    ds = xr.Dataset({
        "mu": ("run", [0.3]), "pitch_over_d": ("run", [1.0]), "seed": ("run", [1]),
        "status": ("run", ["ok"]), "n_turns": ("run", [4.0]),
        "H_settled_over_H_i": ("run", [0.95]), "H_f_over_H_i": ("run", [0.4]),
        "cpu_seconds": ("run", [100.0]),
        "drop_over_pitch": (("run", "release"), [[0.2, 0.1, 2.4, np.nan]])})
    row = findings_helix.uncoil_table(ds).splitlines()[2]
    # held, held, then an avalanche: the first layer went with the third turn
    assert "| 0.20 0.10 2.40 | 2, 0, 1 | 3 |" in row


def test_the_helix_table_reads_both_studies():
    def crit(mu, B, value, bound=""):
        v = {}
        for rd in findings_helix.READINGS:
            v[f"{rd}_over_d"] = (("mu", "B"), [[np.nan if bound else value]])
            v[f"{rd}_lo_over_d"] = (("mu", "B"), [[value - 0.1]])
            v[f"{rd}_hi_over_d"] = (("mu", "B"), [[value + 0.1]])
            v[f"{rd}_bound"] = (("mu", "B"), [[bound]])
            v[f"{rd}_bound_over_d"] = (("mu", "B"), [[value]])
        v["n_seeds"] = (("mu", "B"), [[2]])
        v["S_c_escape_seed_lo_over_d"] = (("mu", "B", "seed"), [[[1.0, 1.5]]])
        v["S_c_escape_seed_hi_over_d"] = (("mu", "B", "seed"), [[[1.5, np.nan]]])
        return xr.Dataset(v, coords={"mu": [mu], "B": [B]})

    text = findings_helix.helix_table(crit(0.3, 0.166, 1.6), crit(0.3, 1.66, 2.0, "<"))
    assert "strings: 0.166 J" in text
    assert "| 0.3 | 1.66 | 2 | 1.60 [1.50, 1.70] | < 2.00 |" in text
    assert "| [1, 1.5], [1.5, nan] |" in text


def test_the_compression_envelope_keeps_what_a_column_bore_before_a_slip():
    strain = np.linspace(0, 0.05, 51)
    stress = strain * 1e6
    stress[30:] *= 0.1  # a slip at strain 0.03
    env = findings_helix.envelope(strain, stress, at=(0.01, 0.04, 0.08))
    assert env[0] == pytest.approx(1e4) and env[1] == pytest.approx(0.029 * 1e6)
    assert np.isnan(env[2])  # the plate stopped at 0.05
    # a plate stopped at strain_max ends within a row of it: that is the curve's end
    assert findings_helix.envelope(strain[:-1] * 0.0799 / 0.049, stress[:-1], at=(0.08,))[0] > 0


def test_the_helix_compression_table_pairs_the_helix_with_its_strings():
    e = np.linspace(-0.01, 0.08, 10)
    runs = {"form": [0, 2], "rigid": [0, 0], "mu": [0.3, 0.3], "S_i": [0.8, 0.8],
            "seed": [1, 1], "B": [0.166, 1.66], "status": ["ok", "ok"], "stood": [1, 1],
            "H_f_over_H_i": [0.95, 0.94], "peak_stress": [8e4, 2e3],
            "peak_is_bound": [1, 0], "failure_mode": [0, 2], "max_bond_tension": [40.0, 3.0],
            "cpu_seconds": [300.0, 1500.0]}
    ds = xr.Dataset({k: ("run", v) for k, v in runs.items()} | {
        "stress": (("run", "sample"), [np.clip(e, 0, None) * 1e6, np.clip(e, 0, 0.02) * 1e5]),
        "strain": (("run", "sample"), [e, e])})
    ds["form"].attrs["flag_meanings"] = "strings rigid_rings helix"
    ds["failure_mode"].attrs["flag_meanings"] = ("bound_reached loops_slide grains_squeeze_out "
                                                 "yield")
    crit = xr.Dataset({"S_c_transition_over_d": (("mu", "B"), [[1.6]])},
                      coords={"mu": [0.3], "B": [0.166]})
    text = findings_helix.compression_table(ds, crit)
    lines = text.splitlines()
    strings, helix = lines[2], lines[3]
    assert "strings, B 0.166 J" in strings and "0.8 (0.50)" in strings and "≥ 80" in strings
    assert "helix, B 1.66 J" in helix and "grains squeeze out" in helix
    assert "| 2 | 2 | 2 | 2 |" in helix  # its stress stops rising at strain 0.02: 2 kPa
    assert "A helix bears more in 0 of 1 pairs, strings in 1" in text
