"""Where every physical default of params.PHYSICS comes from: the paper, the authors'
public simulation input (both of its versions), or a choice of this project with its
reason. docs/parameters.md's table shows it."""

from __future__ import annotations

import math

from .params import PHYSICS

# The authors' public simulation input (LAMMPSStructures 1d/ColumnWithLoops/in.columnWithLoops,
# Feb 2021), as this table's keys: what the paper's simulations most likely used where the
# paper is silent. Its mold is as frictional as the grains (mu_mold = mu_s) and is removed at
# once; k_r_ratio 1: its rolling stiffness is the tangential one.
AUTHORS_INPUT: dict[str, float] = {
    "d": 0.01143, "E_g": 1e9, "nu_g": 0.35, "e_g": 0.4, "rho_g": 70.0, "mu_r_ratio": 1.0,
    "k_r_ratio": 1.0, "gamma_r": 1.0, "R_mold": 0.04, "H_i": 0.16, "h": 0.001506075715629,
    "E_l": 0.5e9, "nu_l": 0.35, "rho_l": 500.0,
}


AUTHORS_MU = tuple(round(0.05 * i, 2) for i in range(1, 12))  # its mu_s = mu_r sweep [1]


# The two public versions of that input. Both use angle_style cosine/shift, whose energy
# LAMMPS documents as -(U_min/2)[1 + cos(theta - theta_0)]: its bending coefficient in the
# paper's B (1 + cos theta) form is U_min/2. Both set theta_0 = pi - 0.0198835 rad, half the
# ring's own turning angle at its N = 158 beads (2 pi/N), so their loops start pre-bent,
# and both damp loops and grains with fix viscous and remove a frictional mold at once
# (AUTHORS_PROTOCOL). Which version the paper's figures came from is not
# known. ``bending_factor``: their B over E_l pi h^3/64 (the paper's B).
AUTHORS_INPUT_VERSIONS: dict[str, dict] = {
    "437cc8b": {"date": "2021-02-24", "U_min_factor": 0.5, "bending_factor": 0.25,
                "note": "U_min = 0.5 E_l pi h^3/64: loops 4x softer than the paper's B"},
    "3f08202": {"date": "2021-02-25", "U_min_factor": 2.0, "bending_factor": 1.0,
                "note": "U_min = 2 E_l pi h^3/64: the paper's B (this project's paper.yaml)"},
}


AUTHORS_INPUT_FILE = "LAMMPSStructures 1d/ColumnWithLoops/in.columnWithLoops"


# How that input takes the mold away (both versions), as protocol keys (params.PROTOCOL):
# the grains settle 0.25 s (loops frozen), the loops are released and settle 0.25 s with
# them in the mold, the mold (a wall as frictional as the grains, sliding and rolling) is
# removed at once, and the column runs 2 s. fix viscous acts throughout, with
# gamma = 0.2 g m_grain on each grain (g = 9.8 there: a rate of 1.96 s-1) and gamma =
# 0.025 g M_ring on each loop bead, M_ring = mass(loops)/numrings being a whole ring's
# mass: on a bead of mass M_ring/158 that is a rate of 0.025 g 158 = 38.7 s-1 (a 26 ms time
# constant, against 0.51 s on the grains). Here the rates act from the loops' release on
# (the pour is this project's, shared and undamped) and the settle ends at rest.
AUTHORS_G = 9.8  # [m s-2] the input's gravity
AUTHORS_RING_BEADS = 158
AUTHORS_PROTOCOL: dict[str, float | bool] = {
    "lift_speed": 0.0, "t_in_mold": 0.25, "mold_as_grains": True,
    "damp_grains": 0.2 * AUTHORS_G, "damp_loops": 0.025 * AUTHORS_G * AUTHORS_RING_BEADS,
}


AUTHORS_THETA0_DEFICIT = 0.019883497807529  # rad: pi - theta_0 in both versions


def authors_bending(version: str) -> float:
    """B [J] of the authors' input ``version`` (a key of AUTHORS_INPUT_VERSIONS)."""
    a = AUTHORS_INPUT
    return AUTHORS_INPUT_VERSIONS[version]["bending_factor"] * bending_coefficient(a["E_l"],
                                                                                   a["h"])


def bending_coefficient(E_l: float, h: float) -> float:
    """The paper's B = E_l pi h^3 / 64 [J] (so that the ring's EI = B h)."""
    return E_l * math.pi * h**3 / 64


PAPER = "paper (simulations, LAMMPS paragraph)"


PAPER_EXP = "paper (experiments: the mold and column)"


def _authors(key: str) -> str:
    """What the authors' input used for ``key`` (from AUTHORS_INPUT, so the two never part)."""
    v, p = AUTHORS_INPUT[key], PHYSICS[key]
    if v == p.default:
        return "the authors' input too"
    units = "" if p.units in ("", "1") else f" {p.units}"
    return f"the authors' input: {v:.4g}{units}"


# Where every physical default comes from: the paper, the authors' public simulation input,
# or a choice of this project (with its reason). docs/parameters.md's table shows it.
SOURCE: dict[str, str] = {
    "mu": "choice: inside the paper's simulated range mu_s = 0.1-0.55 (a sweep key)",
    "B": "choice: E_l pi h^3/64 (the paper's B) at this table's E_l and h (a sweep key)",
    "S_i": "a sweep key (the paper's S_i/d)",
    "seed": "a sweep key",
    "d": f"{PAPER}: d = 1.15 cm ({_authors('d')})",
    "E_g": f"{PAPER}: E_g = 1e9 Pa ({_authors('E_g')})",
    "nu_g": f"{PAPER}: nu = 0.4 ({_authors('nu_g')})",
    "e_g": f"{PAPER}: e = 0.35 ({_authors('e_g')})",
    "rho_g": f"choice: glass; the paper gives no grain density ({_authors('rho_g')}, "
             "1/beta_he 36x larger)",
    "mu_r_ratio": f"{PAPER}: mu_r = mu_s ({_authors('mu_r_ratio')})",
    "k_r_ratio": f"{PAPER}: K_r = 0.1 K_t ({_authors('k_r_ratio')}, K_r = K_t)",
    "gamma_r": f"{PAPER}: gamma_r = 1 ({_authors('gamma_r')})",
    "R_mold": f"{PAPER_EXP}: 8 cm diameter ({_authors('R_mold')})",
    "H_i": f"{PAPER_EXP}: H_i = 16 cm ({_authors('H_i')})",
    "mu_mold": "choice: a frictionless mold, so that the lift does not drag the column; the "
               "paper gives none (the authors' input: the grains' mu_s, on a mold removed "
               "at once)",
    "h": f"choice: the authors' input's h, rounded; the paper gives no h ({_authors('h')})",
    "E_l": f"choice: a stiff nylon-like string; the paper gives no E_l ({_authors('E_l')})",
    "nu_l": f"choice: as the grains; the paper gives none ({_authors('nu_l')})",
    "rho_l": f"choice: nylon twine; the paper gives none ({_authors('rho_l')})",
    "g": "standard gravity",
    "ring_load_max": "choice: the ring_compression check (Appendix B's load range)",
    "ring_load_levels": "choice: the ring_compression check",
    "drop_height": "choice: the impact scene only (0: off)",
    "uncoil_turns": "choice: the helix uncoiling only (0: off); the paper uncoils its helix "
                    "by hand, turn by turn",
}
