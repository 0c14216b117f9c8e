"""Gravity along -z: the grains' true weight, and the loop beads' true weight too.

Beads of inertia scaled by bead_mass_scale (a larger dt) get gravity g/bead_mass_scale,
so a loop weighs what the string weighs: heavier beads that also weighed more would
slide down the column under their own weight at low friction.
"""

from __future__ import annotations

from . import Block


def gravity(g: float, bead_mass_scale: float = 1.0) -> Block:
    if bead_mass_scale == 1.0:
        return Block("gravity", setup=(f"fix grav all gravity {g:.6g} vector 0 0 -1",))
    return Block("gravity", setup=(
        f"fix grav grains gravity {g:.6g} vector 0 0 -1",
        f"fix gravb beads gravity {g / bead_mass_scale:.9g} vector 0 0 -1"))
