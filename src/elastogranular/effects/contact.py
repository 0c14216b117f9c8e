"""Grain contact (pair_style granular) and its friction sub-models.

Normal: hertz/material E e nu, damping coeff_restitution (LAMMPS maps the damping to the
configured restitution coefficient). Each friction part is present only when it acts:
- sliding: tangential mindlin NULL 1 mu (k_t = 8 G* a, the paper's K_t per unit contact
  radius); mu = 0 gives tangential linear_nohistory 0 0, which keeps no contact history;
- rolling: rolling sds K_r gamma_r mu_r, only when mu_r > 0 and K_r > 0;
- twisting: twisting marshall, only when mu > 0 (it is capped by the sliding friction).
``everything=True`` writes every part even when it does nothing (the all-on baseline of
benchmarks/effects_cost.py).
"""

from __future__ import annotations

from . import Block


def model(E: float, e: float, nu: float, mu: float, k_r: float = 0.0, gamma_r: float = 0.0,
          mu_r: float = 0.0, everything: bool = False) -> str:
    s = f"hertz/material {E:.6g} {e:.6g} {nu:.6g}"
    if mu > 0 or everything:
        s += f" tangential mindlin NULL 1.0 {mu:.6g}"
    else:
        s += " tangential linear_nohistory 0.0 0.0"
    if (mu_r > 0 and k_r > 0) or everything:
        s += f" rolling sds {k_r:.6g} {gamma_r:.6g} {mu_r:.6g}"
    if mu > 0 or everything:
        s += " twisting marshall"
    return s + " damping coeff_restitution"


def parts(mu: float, k_r: float, mu_r: float, everything: bool = False) -> tuple[str, ...]:
    on = {"sliding_friction": mu > 0, "rolling_friction": mu_r > 0 and k_r > 0,
          "twisting_friction": mu > 0}
    return tuple(k for k, v in on.items() if v or everything)


def grain_contact(sc, *, beads: bool, everything: bool = False) -> Block:
    """Grain-grain (and grain-bead, bead-bead) contacts; bead pairs mix with grains."""
    p = sc.params
    mu, mu_r = p["mu"], p["mu"] * p["mu_r_ratio"]
    g = model(sc.E_contact, p["e_g"], p["nu_g"], mu, sc.K_r, p["gamma_r"], mu_r, everything)
    styles = ["pair_style granular", f"pair_coeff 1 1 {g}"]
    if beads or everything:
        b = model(p["E_l"], p["e_g"], p["nu_l"], mu, sc.K_r, p["gamma_r"], mu_r, everything)
        styles.append(f"pair_coeff 2 2 {b}")
    return Block("grain_contact", parts(mu, sc.K_r, mu_r, everything), styles=tuple(styles))


def wall_model(sc, mu: float | None = None, everything: bool = False) -> str:
    """The grains' contact model against a wall (friction mu; grain friction by default)."""
    p = sc.params
    if mu is None:
        mu, mu_r = p["mu"], p["mu"] * p["mu_r_ratio"]
        return model(sc.E_contact, p["e_g"], p["nu_g"], mu, sc.K_r, p["gamma_r"], mu_r,
                     everything)
    return model(sc.E_contact, p["e_g"], p["nu_g"], mu, everything=everything)
