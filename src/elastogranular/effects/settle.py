"""Early stops: a phase ends once the mean grain kinetic energy is below ke_rest.

The pour may stop after a minimum of 0.15 s, the final settling after 0.05 s (so a
column that is momentarily still at the start of its collapse is not taken as at rest).
"""

from __future__ import annotations

from . import Block


def pour_stop(ke_rest: float) -> Block:
    return Block("pour_stop", setup=(
        f"variable poured equal (time>0.15)*(v_kepg<{ke_rest:.6g})",))


def settle_stop(ke_rest: float) -> Block:
    return Block("settle_stop", setup=(
        "variable t1 equal 0.0",
        f"variable rested equal (time-v_t1>0.05)*(v_kepg<{ke_rest:.6g})"),
        actions=(("before:settle", "variable t1 equal $(time)"),))
