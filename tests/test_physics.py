"""The contact model and the loops against analytic answers (real LAMMPS)."""

import numpy as np
import pytest

from elastogranular import (
    config,
    lammps_process,
    params,
    probes,
    record,
    ring_theory,
    runner,
    timestep,
)
from elastogranular.kinds.ring_compression import ring as ring_dataset
from elastogranular.scene import build_column, build_loops

pytestmark = pytest.mark.lammps

PAPER_LOOPS = {"bead_spacing": 1.0, "bond_stiffness_scale": 1.0, "bead_mass_scale": 1.0}


@pytest.mark.smoke
def test_restitution_matches_configured_e(tmp_path):
    """coeff_restitution damping gives e for a Hertz impact, at the reference dt."""
    p = config.resolve({"preset": "reference"}, {"e_g": 0.35})
    dt = timestep.choose(build_column(p))["dt"]
    for v0 in (0.3, 1.5):
        e = probes.restitution(p, v0, dt, tmp_path / f"v{v0}")
        assert e == pytest.approx(0.35, rel=0.03)
    q = config.resolve({"preset": "reference"}, {"e_g": 0.8})
    assert probes.restitution(q, 1.0, dt, tmp_path / "e08") == pytest.approx(0.8, rel=0.03)


@pytest.mark.smoke
def test_hertz_force_overlap_law(tmp_path):
    p = params.validate({})
    for delta in (1e-7, 1e-6, 1e-5):
        f = probes.hertz_force(p, delta, tmp_path)
        assert f == pytest.approx(probes.hertz_theory(p, delta), rel=0.02)
    # softening scales the force with the modulus, as the fidelity knob claims
    s = params.validate({"E_g_scale": 0.01})
    assert probes.hertz_force(s, 1e-5, tmp_path) == pytest.approx(
        0.01 * probes.hertz_force(p, 1e-5, tmp_path), rel=1e-6)


@pytest.mark.smoke
def test_grains_move_alike_when_their_modulus_scales_with_their_density(tmp_path):
    """max_overlap's premise (config/paper.yaml): with E_g scaled like rho_g, every force
    on a grain (gravity, Hertz, damping at fixed e, friction, the rolling spring) scales
    like its mass, so light softened grains retrace glass grains. Only a dimensional
    damping breaks it: gamma_r, switched off here and measured as the control."""
    base = {"mu": 0.3, "seed": 1, "H_i": 0.1, "R_mold": 0.015, "gamma_r": 0.0,
            "t_pour_max": 0.12, "ke_rest": 0.0}
    glass = params.validate({**base, "rho_g": 2500.0})
    light = params.validate({**base, "rho_g": 70.0, "E_g_scale": 70.0 / 2500.0})
    stiff = params.validate({**base, "rho_g": 70.0})
    grain = ("grain_rayleigh", "hertz_grain_grain", "rolling_spring")  # (no loops here)
    crit = {k: timestep.choose(build_column(p))["critical_steps"] for k, p in
            {"glass": glass, "light": light, "stiff": stiff}.items()}
    for e in grain:
        assert crit["light"][e] == pytest.approx(crit["glass"][e], rel=1e-9), e
    dt = {k: 0.5 * min(c[e] for e in grain) for k, c in crit.items()}
    assert dt["stiff"] < 0.2 * dt["glass"]  # the unsoftened light grains: 6x the steps

    def pour(p, name):
        path = runner.run_scene({**p, "dt": dt["stiff"]}, tmp_path / name, "pour",
                                progress=lambda s: None)
        return record.read(path)["final_position"].values

    x = {"glass": pour(glass, "glass"), "light": pour(light, "light"),
         "stiff": pour(stiff, "stiff")}
    d = glass["d"]
    assert x["light"].shape == x["glass"].shape and len(x["glass"]) >= 5
    assert np.abs(x["light"] - x["glass"]).max() < 1e-3 * d  # 2e-5 d measured: rounding
    # controls: the unsoftened light grains and glass with the paper's gamma_r move apart
    assert x["stiff"].shape != x["glass"].shape or np.abs(x["stiff"] - x["glass"]).max() > 1e-2 * d
    damped = pour({**glass, "gamma_r": 1.0}, "damped")
    assert np.abs(damped - x["glass"]).max() > 1e-4 * d


def ring(tmp_path, name, **kw):
    """The ring_compression scene (one loop, two point loads) as its collected dataset."""
    p = params.validate({**PAPER_LOOPS, **kw}, "ring_compression")
    path = runner.run_scene(p, tmp_path / name, "ring_compression", progress=lambda s: None)
    return ring_dataset(path)


@pytest.mark.smoke
@pytest.mark.parametrize("bead_spacing", [1.0, 2.0])
def test_ring_bending_rigidity_is_B_times_h(tmp_path, bead_spacing):
    """Smallest load (F l^2/EI = 1): the bead chain's EI equals B*h within 2 %."""
    ds = ring(tmp_path, f"r{bead_spacing}", bead_spacing=bead_spacing, B=0.166,
              ring_load_levels=2, ring_load_max=2.0)
    assert float(ds.Delta[0]) > 0  # pinched, not pulled
    th = ring_theory.small_deflection(float(ds.F_l2_over_EI[0]))
    EI_measured = ds.attrs["EI"] * th / float(ds.Delta_over_l[0])
    assert EI_measured == pytest.approx(0.166 * params.defaults()["h"], rel=0.02)


@pytest.mark.smoke
def test_ring_response_scales_with_B(tmp_path):
    """Doubling B halves the compliance Delta/F: the angle term, not stretching, bends."""
    c = []
    for B in (0.1, 0.2):
        ds = ring(tmp_path, f"B{B}", B=B, ring_load_levels=2, ring_load_max=2.0)
        c.append(float(ds.Delta[0] / ds.F[0]))
    assert c[0] / c[1] == pytest.approx(2.0, rel=0.03)


@pytest.mark.smoke
def test_ring_compression_follows_elastica_small_to_large_deflection(tmp_path):
    """The standard loops (beads at 2h, EA/10, 15x mass) within 3 % of the elastica
    from F l^2/EI = 1 to 250, where the linear theory is 40 % off."""
    ds = ring_dataset(runner.run_scene(params.validate({"B": 0.166}, "ring_compression"),
                                       tmp_path / "std", "ring_compression",
                                       progress=lambda s: None))
    assert float(ds.F_l2_over_EI.max()) == pytest.approx(250)
    assert np.abs(ds.relative_error).max() < 0.03
    lin = ds.small_deflection_Delta_over_l / ds.Delta_over_l - 1
    assert float(lin[-1]) < -0.35  # the large-deflection end is far from linear
    assert float(ds.Delta_over_l.max()) > 0.2


@pytest.mark.smoke
def test_lammps_python_module_loads_without_environment_setup():

    lmp = lammps_process.lammps_module()
    try:
        assert lmp.version() >= 20250722
        for pkg in ("GRANULAR", "MOLECULE"):
            assert lmp.has_package(pkg)
    finally:
        lmp.close()


@pytest.mark.smoke
def test_rolling_spring_critical_step_is_its_period_over_pi(tmp_path):
    """The rolling spring's critical step (timestep.py) is LAMMPS's: just below it the
    counter-spun pair only oscillates; just above, it grows to the cap and chatters."""
    p = params.validate({"mu": 0.3, "rolling_stiffness_scale": 1.0})
    crit = probes.rolling_period(p) / np.pi
    below, _ = probes.rolling(p, 0.99 * crit, tmp_path / "below")
    above, _ = probes.rolling(p, 1.02 * crit, tmp_path / "above")
    assert below.max() <= 1.0 + 1e-9
    assert above.max() > 1.3


@pytest.mark.parametrize("preset", ["reference", "standard", "fast"])
@pytest.mark.parametrize("rho_g", [2500.0, 70.0])
def test_rolling_spring_stable_at_every_presets_dt(tmp_path, preset, rho_g):
    """At the dt a column gets, the rolling torque does not oscillate: a small rolling
    perturbation never grows (glass grains and the paper's light grains)."""
    p = config.resolve({"preset": preset}, {"mu": 0.3, "rho_g": rho_g})
    dt = timestep.choose(build_column(p))
    assert "rolling_spring" in dt["critical_steps"]
    w, _ = probes.rolling(p, dt["dt"], tmp_path)
    assert w.max() <= 1.0 + 1e-9


@pytest.mark.smoke
def test_rolling_cap_torque_kept_by_softened_spring(tmp_path):
    """A pair spun far past the cap decelerates at mu_r F_n R* / I, whatever the rolling
    stiffness: rolling_stiffness_scale changes only the elastic rolling before the cap."""
    decel = {}
    for scale in (1.0, 0.1):
        p = params.validate({"mu": 0.3, "rolling_stiffness_scale": scale})
        dt = 0.5 * probes.rolling_period(p) / np.pi
        w, omega0 = probes.rolling(p, dt, tmp_path / f"s{scale}", amplitude=1e4, steps=2000)
        slope = np.polyfit(np.arange(len(w)) * dt, w * omega0, 1)[0]  # d|omega|/dt
        decel[scale] = -slope
    inertia = 0.1 * p["rho_g"] * np.pi / 6 * p["d"] ** 5
    expect = probes.rolling_cap_torque(p, 1e-6) / inertia
    assert decel[1.0] == pytest.approx(expect, rel=0.02)
    assert decel[0.1] == pytest.approx(expect, rel=0.02)


@pytest.mark.smoke
@pytest.mark.parametrize("preset", ["reference", "standard", "fast"])
def test_loops_weigh_what_the_string_weighs(tmp_path, preset):
    """Scaled bead inertia does not scale the loops' weight: gravity on one loop equals
    rho_l (pi h^2/4) L g in every preset (before, x15 beads weighed 15x)."""
    p = config.resolve({"preset": preset}, {"mu": 0.3})
    lp = build_loops(p, heights=np.array([0.0]))
    string = p["rho_l"] * np.pi * p["h"] ** 2 / 4 * lp.r0 * len(lp.positions) * p["g"]
    assert probes.loop_weight(p, tmp_path) == pytest.approx(string, rel=1e-6)


@pytest.mark.parametrize("mode", ["press", "drag"])
@pytest.mark.parametrize("preset", ["reference", pytest.param("standard", marks=pytest.mark.smoke),
                                    "fast"])
def test_loops_do_not_pass_through_each_other(tmp_path, preset, mode):
    """Two loops pressed together with 1 N (about the weight of the grains one loop
    holds at S_i = d, 200x a loop's weight), and dragged across each other, stay stacked
    at every preset's bead spacing: the upper one rests on the lower one's beads."""
    p = config.resolve({"preset": preset}, {"mu": 0.3})
    assert probes.loop_pair(p, mode, tmp_path) > 0.3 * p["h"]


def test_loops_at_twice_the_bead_diameter_pass_through(tmp_path):
    """The crossing check can fail: at r0 = 2h a bead fits through the gap between two
    beads of the other loop, and the pressed loop falls through."""
    p = config.resolve({"preset": "standard"}, {"mu": 0.3, "bead_spacing": 2.0})
    assert probes.loop_pair(p, "press", tmp_path) < 0.0
