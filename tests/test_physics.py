"""The contact model and the loops against analytic answers (real LAMMPS)."""

import numpy as np
import pytest

from elastogranular import collect, config, params, probes, ring_theory, runner, timestep
from elastogranular.scene import build_column

pytestmark = pytest.mark.lammps

PAPER_LOOPS = {"bead_spacing": 1.0, "bond_stiffness_scale": 1.0, "bead_mass_scale": 1.0}


def test_restitution_matches_configured_e(tmp_path):
    """coeff_restitution damping gives e for a Hertz impact, at the reference dt."""
    p = config.resolve({"preset": "reference"}, {"e_g": 0.35})
    dt = timestep.choose(build_column(p))["dt"]
    for v0 in (0.3, 1.5):
        e = probes.restitution(p, v0, dt, tmp_path / f"v{v0}")
        assert e == pytest.approx(0.35, rel=0.03)
    q = config.resolve({"preset": "reference"}, {"e_g": 0.8})
    assert probes.restitution(q, 1.0, dt, tmp_path / "e08") == pytest.approx(0.8, rel=0.03)


def test_hertz_force_overlap_law(tmp_path):
    p = params.validate({})
    for delta in (1e-7, 1e-6, 1e-5):
        f = probes.hertz_force(p, delta, tmp_path)
        assert f == pytest.approx(probes.hertz_theory(p, delta), rel=0.02)
    # softening scales the force with the modulus, as the fidelity knob claims
    s = params.validate({"E_g_scale": 0.01})
    assert probes.hertz_force(s, 1e-5, tmp_path) == pytest.approx(
        0.01 * probes.hertz_force(p, 1e-5, tmp_path), rel=1e-6)


def ring(tmp_path, name, **kw):
    """The ring_compression scene (one loop, two point loads) as its collected dataset."""
    p = params.validate({**PAPER_LOOPS, **kw}, "ring_compression")
    path = runner.run_scene(p, tmp_path / name, "ring_compression", progress=lambda s: None)
    return collect.ring(path)


@pytest.mark.parametrize("bead_spacing", [1.0, 2.0])
def test_ring_bending_rigidity_is_B_times_h(tmp_path, bead_spacing):
    """Smallest load (F l^2/EI = 1): the bead chain's EI equals B*h within 2 %."""
    ds = ring(tmp_path, f"r{bead_spacing}", bead_spacing=bead_spacing, B=0.166,
              ring_load_levels=2, ring_load_max=2.0)
    assert float(ds.Delta[0]) > 0  # pinched, not pulled
    th = ring_theory.small_deflection(float(ds.F_l2_over_EI[0]))
    EI_measured = ds.attrs["EI"] * th / float(ds.Delta_over_l[0])
    assert EI_measured == pytest.approx(0.166 * params.defaults()["h"], rel=0.02)


def test_ring_response_scales_with_B(tmp_path):
    """Doubling B halves the compliance Delta/F: the angle term, not stretching, bends."""
    c = []
    for B in (0.1, 0.2):
        ds = ring(tmp_path, f"B{B}", B=B, ring_load_levels=2, ring_load_max=2.0)
        c.append(float(ds.Delta[0] / ds.F[0]))
    assert c[0] / c[1] == pytest.approx(2.0, rel=0.03)


def test_ring_compression_follows_elastica_small_to_large_deflection(tmp_path):
    """The standard loops (beads at 2h, EA/10, 15x mass) within 3 % of the elastica
    from F l^2/EI = 1 to 250, where the linear theory is 40 % off."""
    ds = collect.ring(runner.run_scene(params.validate({"B": 0.166}, "ring_compression"),
                                       tmp_path / "std", "ring_compression",
                                       progress=lambda s: None))
    assert float(ds.F_l2_over_EI.max()) == pytest.approx(250)
    assert np.abs(ds.relative_error).max() < 0.03
    lin = ds.small_deflection_Delta_over_l / ds.Delta_over_l - 1
    assert float(lin[-1]) < -0.35  # the large-deflection end is far from linear
    assert float(ds.Delta_over_l.max()) > 0.2


def test_lammps_python_module_loads_without_environment_setup():
    from elastogranular import runner

    lmp = runner.lammps_module()
    try:
        assert lmp.version() >= 20250722
        for pkg in ("GRANULAR", "MOLECULE"):
            assert lmp.has_package(pkg)
    finally:
        lmp.close()
