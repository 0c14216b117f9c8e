"""Scenes simulate only the effects they call for; each scene runs (real LAMMPS)."""

import math
import re

import numpy as np
import pytest

from elastogranular import (
    lammps_input,
    lammps_process,
    measure,
    params,
    record,
    runner,
    scene,
    timestep,
)

SMALL = {"R_mold": 0.025, "H_i": 0.06}


def built(kind, everything=False, **kw):
    p = params.validate({**SMALL, "mu": 0.5, "S_i": 1.5, **kw}, kind)
    sc = scene.build(kind, p)
    data, script, names, _ = lammps_input.build(sc, timestep.choose(sc)["dt"], everything)
    return data, script, names


def styles(script):
    """The LAMMPS commands used, as 'command style' pairs (fix styles by their style)."""
    out = set()
    for line in script.splitlines():
        tok = line.split()
        if not tok or tok[0].startswith("#"):
            continue
        if tok[0] == "fix" and len(tok) > 3:
            out.add(f"fix {tok[3]}")
        elif tok[0] in ("pair_style", "bond_style", "angle_style", "atom_style"):
            out.add(" ".join(tok[:3]) if tok[1] == "hybrid" else " ".join(tok[:2]))
    return out


def test_column_switches_on_what_it_needs():
    data, script, names = built("column")
    s = styles(script)
    assert {"pair_style granular", "bond_style harmonic", "angle_style cosine",
            "fix gravity", "fix wall/gran", "fix wall/gran/region", "fix nve",
            "fix nve/sphere"} <= s
    assert "fix rigid" not in s and "fix evaporate" not in s and "fix addforce" not in s
    assert "tangential mindlin" in script and "rolling sds" in script
    assert {"sliding_friction", "rolling_friction", "twisting_friction", "loop_bending"} <= set(
        names)
    assert re.search(r"^\d+ angles$", data, re.M)


def test_unused_effects_are_left_out():
    _, script, names = built("column", B=0.0)
    data = built("column", B=0.0)[0]
    assert "angle_style" not in script and "Angles" not in data and "angles" not in data
    assert "atom_style hybrid sphere bond" in script and "loop_bending" not in names
    _, script, names = built("column", mu_r_ratio=0.0)
    assert "rolling" not in script and "rolling_friction" not in names
    _, script, names = built("column", mu=0.0)
    assert "mindlin" not in script and "twisting" not in script
    assert "tangential linear_nohistory" in script and "sliding_friction" not in names
    _, script, names = built("column", lift_speed=0.0)
    assert "wall/gran/region" not in script and "PHASE lift" not in script
    _, script, names = built("column", ke_rest=0.0)
    assert "v_rested" not in script and "settle_stop" not in names
    assert "v_poured" not in script and "pour_stop" not in names
    # no early stop after the lift, but the same pour (same packing as with it)
    _, script, names = built("column", settle_early_stop=False)
    assert "v_rested" not in script and "settle_stop" not in names
    assert "v_poured > 0.5" in script and "pour_stop" in names
    _, script, names = built("column")
    assert "v_rested > 0.5" in script and "v_poured > 0.5" in script


def test_the_shared_pour_has_only_grains_and_a_column_from_it_no_pour():
    data, script, names = built("pour")
    assert "atom_style sphere" in script and "1 atom types" in data
    assert names[:1] == ["gravity"] and "pour_wall" in names and "trim_to_height" in names
    assert not any(n.startswith(("loop", "mold")) for n in names)
    r_wall = SMALL["R_mold"] - params.defaults()["h"]
    assert f"zcylinder {r_wall:.9g}" in script  # the loops' inner surface, as inline
    assert "PHASE pour" in script and "PHASE trimmed 0" in script
    assert "packing.dump" in script and "%.17g" in script
    # A column that starts from a packing: no pour, no pour wall, no trim; exact positions.
    p = params.validate({**SMALL, "mu": 0.5, "S_i": 1.5})
    rng = np.random.default_rng(3)
    xyz = rng.uniform(-0.01, 0.01, (20, 3)) + [0, 0, 0.02]
    pk = scene.Packing(xyz, rng.normal(0, 1e-3, (20, 3)), rng.normal(0, 1e-2, (20, 3)), 31)
    sc = scene.build("column", p, packing=pk)
    data, script, names, _ = lammps_input.build(sc, timestep.choose(sc)["dt"])
    assert "PHASE pour" not in script and "pour_wall" not in names
    assert "trim_to_height" not in names and "pour_stop" not in names
    assert "PHASE relax" in script and "PHASE lift" in script
    atoms = data.split("Atoms # hybrid")[1].split("Velocities")[0].split()
    rows = np.array(atoms, float).reshape(-1, 8)
    grains = rows[rows[:, 1] == scene.GRAIN]
    assert np.array_equal(grains[:, 2:5], xyz)  # bit for bit
    vel = np.array(data.split("Velocities")[1].split("Bonds")[0].split(), float).reshape(-1, 7)
    assert np.array_equal(vel[:20, 1:4], pk.velocities) and not vel[20:, 1:].any()


def test_pile_has_no_loops_at_all():
    data, script, names = built("pile")
    assert "atom_style sphere" in script
    assert not {"bond_style", "angle_style"} & {x.split()[0] for x in styles(script)}
    assert "1 atom types" in data and "group beads" not in script
    assert "Bonds" not in data and not any(n.startswith("loop") for n in names)


def test_ring_compression_has_no_grains_gravity_or_walls():
    data, script, names = built("ring_compression", B=0.166)
    s = styles(script)
    assert not any(x.startswith("pair_style") for x in s)
    assert "fix gravity" not in s and not any("wall" in x for x in s)
    assert {"fix addforce", "fix viscous", "bond_style harmonic", "angle_style cosine"} <= s
    assert set(names) >= {"loop_stretching", "loop_bending", "point_loads", "viscous_damping"}
    assert "grain_contact" not in names


def test_rigid_rings_are_rigid_bodies_without_bonds():
    data, script, names = built("rigid_rings")
    s = styles(script)
    assert "fix rigid" in s and "atom_style sphere" in s
    assert "bond_style" not in script and "angle_style" not in script
    assert "Molecules" in data and "Bonds" not in data
    assert "fix nve" not in s  # the beads move only as rings
    assert "rigid_rings" in names and "loop_stretching" not in names


def test_pedestal_removes_fallen_grains_and_all_on_keeps_them():
    data, script, names = built("pedestal")
    assert "region pedestal" in script and "fix removal grains evaporate" in script
    assert "loop_tracking" in names and "floor" not in names
    # fallen loops land at the pedestal's foot, the box's floor: it stays bounded
    p = params.validate({**SMALL, "mu": 0.5, "S_i": 1.5}, "pedestal")
    foot = f"zplane {-p['H_i']:.9g} NULL"
    assert "fix floor_beads beads wall/gran granular" in script and foot in script
    zlo = float(next(ln for ln in data.splitlines() if ln.endswith("zlo zhi")).split()[0])
    assert -p["H_i"] - 2 * p["h"] < zlo < -p["H_i"]
    _, script_all, names_all = built("pedestal", everything=True)
    assert "evaporate" not in script_all and "zplane" in script_all
    assert "floor" in names_all and "fallen_grain_removal" not in names_all


def test_everything_on_writes_null_effects():
    _, script, names = built("column", everything=True, mu=0.0, B=0.0)
    assert "tangential mindlin NULL 1.0 0 " in script and "rolling sds" in script
    assert "angle_style cosine" in script and "loop_bending" in names


def _setup_in_lammps(tmp_path, kind, **kw):
    """Execute a scene's generated input up to its first run, then query LAMMPS."""
    data, script, _ = built(kind, **kw)
    (tmp_path / "data.lmp").write_text(data)
    lmp = lammps_process.lammps_module("-screen", "none", "-log", "none", "-nocite")
    lines = script.splitlines()
    first_run = next(i for i, s in enumerate(lines) if s.startswith("run "))
    import os

    cwd = os.getcwd()
    os.chdir(tmp_path)
    try:
        for line in lines[:first_run]:
            lmp.command(line)
        lmp.command("run 0")
    finally:
        os.chdir(cwd)
    return lmp


@pytest.mark.lammps
def test_frictionless_scene_keeps_no_tangential_history(tmp_path):
    """Behaviour, not text: LAMMPS allocates contact history only when friction acts."""
    fr = _setup_in_lammps(tmp_path, "column", mu=0.0)
    try:
        assert "NEIGH_HISTORY_GRANULAR" not in fr.available_ids("fix")
        assert fr.extract_global("nangles") > 0
    finally:
        fr.close()
    wf = _setup_in_lammps(tmp_path, "column", mu=0.5, B=0.0)
    try:
        assert "NEIGH_HISTORY_GRANULAR" in wf.available_ids("fix")
        assert wf.extract_global("nangles") == 0 and wf.extract_global("nbonds") > 0
    finally:
        wf.close()


def test_repose_angle_of_a_synthetic_cone():
    """Grains stacked under a cone surface of known slope give that slope back."""
    d = 0.01
    rng = np.random.default_rng(0)
    for alpha_deg in (10.0, 20.0, 30.0):
        t = math.tan(math.radians(alpha_deg))
        H = 12 * d
        pts = []
        for r in np.arange(0, H / t, d / 2):
            for phi in np.linspace(0, 2 * np.pi, max(8, int(2 * np.pi * r / d)), endpoint=False):
                top = max(H - r * t, d / 2)
                for z in np.arange(d / 2, top - d / 2 + 1e-12, d):
                    pts.append((r * np.cos(phi), r * np.sin(phi), z))
                pts.append((r * np.cos(phi), r * np.sin(phi), top - d / 2))
        xyz = np.array(pts) + rng.normal(0, 0.02 * d, (len(pts), 3))
        rep = measure.repose_angle(xyz, d)
        assert math.degrees(rep["alpha"]) == pytest.approx(alpha_deg, abs=1.5)
        assert rep["n_bins"] >= 4


def test_repose_angle_is_nan_for_a_monolayer():
    xyz = np.column_stack([np.random.default_rng(1).uniform(-0.1, 0.1, (400, 2)),
                           np.full(400, 0.005)])
    assert math.isnan(measure.repose_angle(xyz, 0.01)["alpha"])


def test_loop_spacings_of_tilted_loops():
    phi = np.linspace(0, 2 * np.pi, 64, endpoint=False)
    xyz, idx = [], []
    for k, z in enumerate((0.02, 0.05, 0.09)):
        tilt = 0.002 * np.cos(phi)  # every loop tilted alike: local spacing unchanged
        xyz.append(np.column_stack([np.cos(phi), np.sin(phi), z + tilt]))
        idx.append(np.full(64, k))
    xyz.append(np.column_stack([np.cos(phi), np.sin(phi), np.full(64, -0.3)]))  # fell off
    idx.append(np.full(64, 3))
    s = measure.loop_spacings(np.vstack(xyz), np.concatenate(idx))
    assert len(s) == 16
    assert np.sort(np.unique(np.round(s, 9))).tolist() == [0.03, 0.04]



@pytest.mark.lammps
@pytest.mark.parametrize("kind, extra", [
    ("pile", {"mu": 0.5, "seed": 1}),
    ("rigid_rings", {"mu": 0.5, "S_i": 1.5, "seed": 1}),
    ("pedestal", {"mu": 0.1, "B": 0.166, "S_i": 1.5, "seed": 1}),
])
def test_scene_runs_and_records_its_effects(tmp_path, kind, extra):
    p = params.validate({**SMALL, **extra}, kind)
    ds = record.read(runner.run_scene(p, tmp_path, kind, progress=lambda s: None))
    assert ds.attrs["status"] == "ok", ds.attrs["status"]
    assert ds.attrs["scene"] == kind
    eff = ds.attrs["effects"]
    assert float(ds["lost_atoms"]) == 0
    if kind == "pile":
        assert "loop" not in eff and 0 < float(ds["H_f"]) < float(ds["H_i"])
        assert float(ds["heap_apex"]) > 0
    if kind == "rigid_rings":
        assert "rigid_rings" in eff and "loop_stretching" not in eff
        assert float(ds["H_f_over_H_i"]) > 0.5
    if kind == "pedestal":
        # low friction, wide loops: grains escape and fall off; none is simulated after
        assert float(ds["n_removed"]) > 0
        assert float(ds["n_remaining"]) + float(ds["n_removed"]) <= float(ds["n_grains"])
        assert "loop_com_z" in ds and ds["loop_com_z"].shape[1] == int(ds["n_loops"])
        # a loop that falls off lands at the pedestal's foot, not below it
        assert float(ds["loop_com_z"].min()) >= -p["H_i"] - p["h"]


def test_cli_names_the_sweep_keys_a_scene_needs(tmp_path, capsys):
    from elastogranular import cli

    assert cli.main(["run", "--scene", "pile", "--seed", "1", "--out", str(tmp_path)]) == 2
    assert "scene pile needs --mu" in capsys.readouterr().err
    assert cli.main(["run", "--scene", "ring_compression", "--B", "0", "--out",
                     str(tmp_path)]) == 2
    assert "ring_compression needs 0 < B" in capsys.readouterr().err
    assert not (tmp_path / "record.nc").exists()


def test_loop_bending_of_a_synthetic_ring():
    """Height and tilt are not bending; a saddle (m = 2) plus m = 6 ripples are."""
    n = 120
    phi = 2 * np.pi * np.arange(n) / n
    R = 0.04
    x, y = R * np.cos(phi), R * np.sin(phi)
    ripple = 0.001 * np.cos(6 * phi)
    z = 0.05 + 0.1 * x - 0.05 * y + 0.003 * np.cos(2 * phi) + ripple
    z2 = 0.10 + ripple  # a second, flat loop with the ripple alone
    xyz = np.vstack([np.column_stack([x, y, z]), np.column_stack([x, y, z2])])
    lb = measure.loop_bending(xyz, np.repeat([1, 2], n))
    assert lb["y_tilde"][0] == pytest.approx(0.004, rel=1e-3)  # both modes add at phi = 0
    assert lb["y_local"][0] == pytest.approx(0.001, rel=1e-3)  # the saddle removed
    assert lb["mode"].tolist() == [2, 6]
    assert lb["wavelength"][1] == pytest.approx(2 * np.pi * R / 6, rel=1e-3)


def test_loglog_slope_recovers_a_power_law():
    x = np.array([0.5, 0.5, 1, 1, 2, 2])
    y = 3 * x**-1.0 * np.array([1.02, 0.98, 1.01, 0.99, 1.02, 0.98])
    s, e = measure.loglog_slope(x, y)
    assert s == pytest.approx(-1.0, abs=0.03) and 0 < e < 0.05
    assert np.isnan(measure.loglog_slope(x[:3], y[:3])[0])  # too few points
