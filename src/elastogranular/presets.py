"""Named numerics presets: how faithfully the physics is simulated.

- reference: paper-faithful (beads of spacing h with their own mass, full bond
  stiffness Y = E_l*pi*h/8, the paper's rolling spring, a 3 s settle, a tight rest
  criterion); dt ~ 8e-7 s, set by the bonds: about half an hour per paper-size column
  on one core at a 0.2 m/s lift, hours at 20 mm/s.
- standard (the default): beads at 1.75h (below 2h, where a bead of another loop fits
  through the gap between two beads) carrying the string's EI, EA/10 and 15x inertia but
  their true weight, the rolling spring softened 10x (its Coulomb cap kept); dt ~ 8e-6
  s, set by a loop bead bent and pinched at once: 2-4 core-minutes per paper-size column
  here.
- fast: softened grains (E_g x 0.01), beads at 1.75h with 30x inertia, EA/100, a loose
  rest criterion: for exploration and tests.
Each preset overrides only numerics keys (params.NUMERICS): the physics and the protocol
(how the mold is removed, protocols.py) are untouched. Before the protocol was its own
block, reference lifted at 20 mm/s and fast at 0.5 m/s. What
each costs and how far its S_c lands from the reference's is measured by the
accuracy_cost study (accuracy.py, workflow/rules/accuracy.smk), not assumed.
"""

from __future__ import annotations

from . import params

PRESETS: dict[str, dict] = {
    "reference": {
        "dt_safety": 0.5, "E_g_scale": 1.0, "bead_spacing": 1.0, "bead_mass_scale": 1.0,
        "bond_stiffness_scale": 1.0, "rolling_stiffness_scale": 1.0, "t_settle_max": 3.0,
        "torsion_stiffness_scale": 1.0,
        "ke_rest": 1e-7,
    },
    "standard": {},
    "fast": {
        "dt_safety": 0.5, "E_g_scale": 0.01, "bead_spacing": 1.75, "bead_mass_scale": 30.0,
        "bond_stiffness_scale": 0.01, "t_pour_max": 0.4, "t_settle_max": 1.0,
        "ke_rest": 1e-5,
    },
}


def numerics(name: str, overrides: dict | None = None) -> dict:
    if name not in PRESETS:
        raise params.ParameterError(f"preset = {name!r} is unknown; allowed: {sorted(PRESETS)}")
    out = {k: p.default for k, p in params.NUMERICS.items()}
    out.update(PRESETS[name])
    out.update(overrides or {})
    bad = sorted(set(out) - set(params.NUMERICS))
    moved = [k for k in bad if k in params.PROTOCOL]
    if moved:
        raise params.ParameterError(f"{moved} belong to the protocol, not the numerics: set "
                                    "them in a protocol: block (protocols.py)")
    if bad:
        raise params.ParameterError(f"unknown numerics key(s) {bad}; allowed: "
                                    f"{sorted(params.NUMERICS)}")
    return out
