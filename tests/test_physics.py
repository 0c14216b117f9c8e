"""The contact model and the loops against analytic answers (real LAMMPS)."""

import numpy as np
import pytest

from elastogranular import cli, params, probes, timestep
from elastogranular.scene import build_column

pytestmark = pytest.mark.lammps

PAPER_LOOPS = {"bead_spacing": 1.0, "bond_stiffness_scale": 1.0, "bead_mass_scale": 1.0}


def test_restitution_matches_configured_e(tmp_path):
    """coeff_restitution damping gives e for a Hertz impact, at the reference dt."""
    p = cli.resolve({"preset": "reference"}, {"e_g": 0.35})
    dt = timestep.choose(build_column(p))["dt"]
    for v0 in (0.3, 1.5):
        e = probes.restitution(p, v0, dt, tmp_path / f"v{v0}")
        assert e == pytest.approx(0.35, rel=0.03)
    q = cli.resolve({"preset": "reference"}, {"e_g": 0.8})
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


@pytest.mark.parametrize("bead_spacing", [1.0, 2.0])
def test_ring_bending_rigidity_is_B_times_h(tmp_path, bead_spacing):
    """Small-deflection pinch of one loop: EI of the bead chain equals B*h (within 5 %)."""
    p = params.validate({**PAPER_LOOPS, "bead_spacing": bead_spacing, "B": 0.166})
    F = 1e-3
    r = probes.ring_pinch(p, F, tmp_path)
    th = probes.ring_small_deflection(F, r["R"], r["EI"])
    assert r["Delta"] > 0  # it was pinched, not pulled
    assert r["Delta"] / r["R"] < 1e-2  # small deflection
    EI_measured = r["EI"] * th / r["Delta"]
    assert EI_measured == pytest.approx(p["B"] * p["h"], rel=0.05)


def test_ring_response_scales_with_B(tmp_path):
    """Doubling B halves the deflection: the angle term, not stretching, carries bending."""
    d = [probes.ring_pinch(params.validate({**PAPER_LOOPS, "B": B}), 1e-3, tmp_path)["Delta"]
         for B in (0.1, 0.2)]
    assert d[0] / d[1] == pytest.approx(2.0, rel=0.03)
    assert np.isfinite(d).all()


def test_lammps_python_module_loads_without_environment_setup():
    from elastogranular import runner

    lmp = runner.lammps_module()
    try:
        assert lmp.version() >= 20250722
        for pkg in ("GRANULAR", "MOLECULE"):
            assert lmp.has_package(pkg)
    finally:
        lmp.close()
