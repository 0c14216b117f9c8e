"""Viscous drag on grains and loops (the authors' protocol: fix viscous on both).

A drag on every moving body, as a rate: grain force -damp_grains m_grain v, bead force
-damp_loops m_bead,true v, the true bead mass (linear density times bead spacing) so
that the drag per length of loop does not follow the bead-inertia knob. Held from the
loops' release (relax) to the end: the pour stays shared and undamped.
"""

from __future__ import annotations

from . import Block, Span


def drag(sc, phases) -> Block:
    p = sc.params
    spans = []
    if p["damp_grains"] > 0:
        spans.append(Span(("draggrains",), (
            f"fix draggrains grains viscous {p['damp_grains'] * sc.grain_mass:.9g}",),
            frozenset(phases)))
    if p["damp_loops"] > 0 and sc.has_loops:
        spans.append(Span(("dragloops",), (
            f"fix dragloops beads viscous {p['damp_loops'] * sc.loops.true_bead_mass:.9g}",),
            frozenset(phases)))
    return Block("viscous_drag", spans=tuple(spans))
