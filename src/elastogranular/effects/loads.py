"""Point loads and viscous damping (the ring-compression scene, Appendix B).

Two opposite beads of the ring are pushed towards each other with +-F along x; the
load is raised level by level (one protocol phase each); after each level the loaded
diameter is appended to loads.txt. A viscous drag takes every level to static rest.
"""

from __future__ import annotations

from . import Block, Span


def pinch(i0: int, i1: int, forces) -> Block:
    spans, acts = [], []
    for k, F in enumerate(forces):
        ph = f"load{k}"
        spans.append(Span((f"fa{k}", f"fb{k}"), (
            f"fix fa{k} pa addforce {-F:.12g} 0 0",
            f"fix fb{k} pb addforce {F:.12g} 0 0"), frozenset({ph})))
        acts.append((f"after:{ph}",
                     f'print "{k} {F:.12g} $(v_Dload:%.15g) $(v_kebead:%.6g)" append loads.txt '
                     "screen no"))
    return Block("point_loads", setup=(
        f"group pa id {i0}", f"group pb id {i1}",
        f"variable Dload equal x[{i0}]-x[{i1}]",
        "compute kb beads ke",
        "variable kebead equal c_kb"),
        spans=tuple(spans), actions=(("before:load0", "variable D0 equal $(v_Dload)"),
                                     ("before:load0", 'print "$(v_D0:%.15g)" file d0.txt '
                                      "screen no"), *acts),
        series=(("D_loaded", "v_Dload"),))


def viscous(gamma: float) -> Block:
    return Block("viscous_damping", setup=(f"fix visc beads viscous {gamma:.12g}",))
