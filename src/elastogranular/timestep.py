"""Automatic timestep: a fraction of the smallest critical step among the scene's elements.

Every stiff element gives an oscillation period T_i (candidates()) and from it a critical
step, the largest dt explicit (velocity-Verlet) integration of that element survives:
T/pi for springs and contacts (the exact bound for a linear oscillator), and 0.38 t_R for
the grains' Rayleigh time (the usual DEM bound; benchmarks/stability_margin.py measured
0.39-0.48 t_R on this scene). dt = dt_safety * min(critical steps); the default 0.5 keeps
a factor 2 from the measured stability limit.

Candidates (periods):
- grain Rayleigh time t_R = pi R sqrt(rho/G) / (0.1631 nu + 0.8766);
- Hertz contact, grain-grain and grain-bead, at impact speed v: period 2 t_c with
  t_c = 2.87 (m*^2 / (R* E*^2 v))^(1/5);
- a loop bead pinched between an impacting grain and a wall (see _pinched_bead_period);
- loop bonds: the chain's highest mode, omega^2 = 8 K / m_bead;
- loop angles (cosine): the zigzag mode, omega^2 = 16 B_angle / (r0^2 m_bead);
- a bead bent and pinched at once: omega^2 = omega_angle^2 + omega_pinched^2 (both push
  it across the ring; measured on the stiffest loops, angle alone was 15 % optimistic);
- a rigid ring resting flat on the floor and against the mold: a bead's share of the
  ring's mass (its own) on two Hertz wall contacts (without it, rings that reach the floor
  at 0.5 d spacings blew up at dt = 9.6e-6 s and ran at 7e-6 s; tests/test_hard_cases.py);
- under a plate (compression scenes): a bead pressed between a grain and a wall by the
  plate's load on one grain, stress_max d^2, oscillating on the two contacts' tangent
  stiffness at that load (_loaded_bead_period). The plate's load, not an impact, sets
  the overlap: a rigid ring on the floor under 2.5e5 Pa blew up at dt = 6.2e-6 s, whose
  bound at impact speed was 1.2e-5 s, and ran at 3e-6 s (tests/test_hard_cases.py);
- the rolling spring K_r acting on a grain pair (R* = d/4, I* = I/2): omega^2 =
  K_r R*^2 / I*. Its Coulomb cap (mu_r F_n) bounds an unstable spring, but does not
  make it right: above T/pi the rolling torque flips sign every step at the cap
  (tests/test_physics.py measures the bound to within 1 % with probes.rolling). The
  numerics knob rolling_stiffness_scale softens K_r, keeping the cap, so that it does
  not set dt.
"""

from __future__ import annotations

import math

from .params import COMPRESSION_SCENES, ParameterError
from .scene import Scene

RAYLEIGH_CRITICAL = 0.38  # critical step / t_R for the grains (measured: 0.39-0.48)


def critical_steps(cand: dict[str, float]) -> dict[str, float]:
    """Largest stable dt per element, from its period (see the module docstring)."""
    return {k: (RAYLEIGH_CRITICAL * T if k == "grain_rayleigh" else T / math.pi)
            for k, T in cand.items()}


class TimestepError(ParameterError):
    """A requested timestep exceeds the stable bound."""


def _hertz_period(m1, m2, r1, r2, E1, nu1, E2, nu2, v):
    m = m1 * m2 / (m1 + m2)
    R = r1 * r2 / (r1 + r2)
    E = 1.0 / ((1 - nu1**2) / E1 + (1 - nu2**2) / E2)
    t_c = 2.87 * (m**2 / (R * E**2 * v)) ** 0.2
    return 2 * t_c


def _wall_period(m, r, E, nu, v):
    """Hertz contact of a sphere (mass m, radius r) with a flat wall of its own material."""
    E_star = 1.0 / (2 * (1 - nu**2) / E)
    return 2 * 2.87 * (m**2 / (r * E_star**2 * v)) ** 0.2


def _pinched_bead_period(m_grain, m_bead, r_bead, E, nu, v):
    """A light bead squeezed between a grain hitting at v and a wall (or another grain).

    The grain's momentum sets the peak Hertz force, delta = (15 m v^2 / (16 E* sqrt(R)))^0.4,
    F = (4/3) E* sqrt(R) delta^1.5, and the bead oscillates under it as under any load
    (_loaded_bead_period). This is what limits dt for thin, light loops.
    """
    E_star = E / (2 * (1 - nu**2))
    delta = (15 * m_grain * v**2 / (16 * E_star * math.sqrt(r_bead))) ** 0.4
    F = 4 / 3 * E_star * math.sqrt(r_bead) * delta**1.5
    return _loaded_bead_period(F, m_bead, r_bead, E, nu)


def _loaded_bead_period(F, m_bead, r_bead, E, nu):
    """A bead pressed by force F between a grain and a wall: Hertz overlap at F,
    delta = (3 F / (4 E* sqrt(R)))^(2/3), two contacts of tangent stiffness 1.5 F / delta."""
    E_star = E / (2 * (1 - nu**2))
    delta = (3 * F / (4 * E_star * math.sqrt(r_bead))) ** (2 / 3)
    return 2 * math.pi / math.sqrt(2 * 1.5 * F / delta / m_bead)


def impact_speed(p: dict) -> float:
    """Worst expected impact: a grain falling the column height (or the pour height)."""
    return max(math.sqrt(2 * p["g"] * 1.5 * p["H_i"]), p["lift_speed"], 0.1)


def candidates(scene: Scene) -> dict[str, float]:
    """Periods of the scene's elements; only elements the scene has (no grains: no
    contacts; rigid rings: no bonds or angles, and the whole ring's mass meets a grain)."""
    p = scene.params
    E, nu, d = scene.E_contact, p["nu_g"], p["d"]
    G = E / (2 * (1 + nu))
    m = scene.grain_mass
    v = impact_speed(p)
    out = {}
    lp = scene.loops
    if not scene.has_grains:
        if len(lp.bonds):
            out["bond"] = 2 * math.pi / math.sqrt(8 * lp.bond_k / lp.bead_mass)
        if lp.angle_b > 0:
            out["angle"] = 2 * math.pi / math.sqrt(16 * lp.angle_b / (lp.r0**2 * lp.bead_mass))
        return out
    out = {
        "grain_rayleigh": math.pi * (d / 2) * math.sqrt(p["rho_g"] / G) / (0.1631 * nu + 0.8766),
        "hertz_grain_grain": _hertz_period(m, m, d / 2, d / 2, E, nu, E, nu, v),
    }
    if scene.K_r > 0:
        I_red = 0.5 * (0.4 * m * (d / 2) ** 2)
        omega = math.sqrt(scene.K_r * (d / 4) ** 2 / I_red)
        out["rolling_spring"] = 2 * math.pi / omega
    if scene.rigid_rings and len(lp.positions):
        mr = lp.bead_mass * len(lp.positions) / max(len(lp.heights), 1)
        h = p["h"]
        out["hertz_grain_bead"] = _hertz_period(m, mr, d / 2, h / 2, E, nu, p["E_l"], p["nu_l"], v)
        out["bead_pinched"] = _pinched_bead_period(m, mr, h / 2, p["E_l"], p["nu_l"], v)
        # A ring resting flat on the floor against the mold: each bead carries its share of
        # the ring's mass (its own) on two wall contacts at once (stiffnesses add)
        out["ring_on_walls"] = _wall_period(lp.bead_mass, h / 2, E, nu, v) / math.sqrt(2)
    elif len(lp.positions):
        mb, h = lp.bead_mass, p["h"]
        out["hertz_grain_bead"] = _hertz_period(m, mb, d / 2, h / 2, E, nu, p["E_l"], p["nu_l"], v)
        out["bead_pinched"] = _pinched_bead_period(m, mb, h / 2, p["E_l"], p["nu_l"], v)
        out["bond"] = 2 * math.pi / math.sqrt(8 * lp.bond_k / mb)
        if lp.angle_b > 0:
            out["angle"] = 2 * math.pi / math.sqrt(16 * lp.angle_b / (lp.r0**2 * mb))
            # Bending and pinching push the same bead across the ring: their stiffnesses add
            # (a Gershgorin bound on that bead's highest frequency).
            out["bead_transverse"] = 1 / math.sqrt(out["angle"] ** -2 + out["bead_pinched"] ** -2)
        if lp.dihedral_k > 0:
            # a helix's torsion: a bead moved by x across its bond turns a dihedral by about
            # x / (r0 sin psi) (psi: the bond's turning angle); the four dihedrals a bead
            # is in, and the zigzag mode's second differences, raise its stiffness to some
            # tens of K / (r0 sin psi)^2. Measured on a free helix (B 0.166 and 1.66 J):
            # the step 64 K gives is stable, 2x it blows up; 128 K leaves a margin of ~2.4
            psi = math.radians(180.0 - lp.angle_theta0)
            k_d = 128 * lp.dihedral_k / (lp.r0 * math.sin(psi)) ** 2
            out["dihedral"] = 2 * math.pi / math.sqrt(k_d / mb)
            out["bead_transverse"] = 1 / math.sqrt(out["bead_transverse"] ** -2
                                                   + out["dihedral"] ** -2)
    if scene.kind in COMPRESSION_SCENES and len(lp.positions):
        # a bead (its own mass, ring or string) pressed by the plate's load on one grain
        out["bead_under_plate"] = _loaded_bead_period(p["stress_max"] * d**2, lp.bead_mass,
                                                      p["h"] / 2, E, nu)
    return out


def choose(scene: Scene) -> dict:
    """The timestep and why: dt, dt_auto, the limiting element, periods and critical steps."""
    p = scene.params
    cand = candidates(scene)
    crit = critical_steps(cand)
    limiting = min(crit, key=crit.get)
    bound = crit[limiting]
    dt_auto = p["dt_safety"] * bound
    dt = dt_auto
    override = False
    if p["dt"] > 0:
        if p["dt"] > bound and not p["dt_override"]:
            raise TimestepError(
                f"dt = {p['dt']:.3g} s exceeds the stable bound {bound:.3g} s set by "
                f"'{limiting}' (period {cand[limiting]:.3g} s); automatic dt would be "
                f"{dt_auto:.3g} s. Lower dt, set dt = 0, or set dt_override: true."
            )
        dt, override = p["dt"], p["dt"] > bound
    return {
        "dt": dt,
        "dt_auto": dt_auto,
        "limited_by": limiting,
        "candidates": cand,
        "critical_steps": crit,
        "override": override,
    }
