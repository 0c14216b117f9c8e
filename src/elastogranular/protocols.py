"""Named protocols: how the mold leaves the column. Physical, so part of a run's identity
(the presets change numerics only).

- ``lift`` (the default): the mold rises continuously at lift_speed (0.2 m/s, Froude
  number ~0.6: the project's screening lift; the paper's experiments lift at 20 mm/s).
- ``staged``: the mold rises in steps of lift_stage d (1 d) at lift_speed and after each
  step holds still for at least t_hold_min (0.05 s, about 1.5 sqrt(d/g): the grains a step
  leaves unsupported need that long to start to move), then until the grains' mean
  kinetic energy is below ke_hold (1e-7 J: a 20 mm/s lift's columns rest at 1e-8 - 1e-10
  J between the failures its rim sets off, which reach 1e-6 - 5e-6 J), at most
  t_hold_max: quasi-static by construction, it pays only for the settling each step
  needs. Without the least hold, a step's hold ends before the grains have moved and the
  lift acts as a continuous one (benchmarks/lift_protocols.py, docs/numerics_and_cost.md).
- ``quasi_static``: the staged lift with fast steps. Each step of 1 d runs at 0.5 m/s
  (0.023 s, shorter than the sqrt(d/g) = 0.034 s the grains it leaves unsupported take to
  start to move), so the rim never runs ahead of a flow; each hold lasts at least 0.05 s,
  then until the mean grain kinetic energy is below ke_rest (ke_hold 0), which a study
  scales with its grains' mass. The lift pays for the settling, little for the moving
  (benchmarks/lift_protocols.py: qs1v0.5 is this protocol at the default ke_rest).
- ``instant``: the mold is removed at once (lift_speed = 0), as the authors' public
  simulation input removes its mold.
- ``authors``: the authors' public input as it ran (sources.AUTHORS_PROTOCOL): loops and
  grains settle 0.25 s in a mold with the grains' friction, which is then removed at once,
  under viscous drag on the grains (1.96 s-1) and the loops (38.7 s-1) from the loops'
  release on.

A config's ``protocol:`` block names one (``name:``) and may set any protocol key
(params.PROTOCOL) over it; ``values`` resolves the block.
"""

from __future__ import annotations

from . import params, sources

PROTOCOLS: dict[str, dict] = {
    "lift": {},
    "staged": {"lift_stage": 1.0, "t_hold_min": 0.05, "ke_hold": 1e-7},
    "quasi_static": {"lift_speed": 0.5, "lift_stage": 1.0, "t_hold_min": 0.05, "ke_hold": 0.0},
    "instant": {"lift_speed": 0.0},
    "authors": dict(sources.AUTHORS_PROTOCOL),
}
DEFAULT = "lift"


def values(block: dict | None) -> dict:
    """The protocol keys a ``protocol:`` block sets: its named protocol's, then its own."""
    block = dict(block or {})
    name = block.pop("name", DEFAULT)
    if name not in PROTOCOLS:
        raise params.ParameterError(f"protocol.name = {name!r} is unknown; allowed: "
                                    f"{sorted(PROTOCOLS)}")
    bad = sorted(set(block) - set(params.PROTOCOL))
    if bad:
        raise params.ParameterError(f"unknown protocol key(s) {bad}; allowed: name, "
                                    f"{', '.join(sorted(params.PROTOCOL))}")
    return {**PROTOCOLS[name], **block}


def json_schema() -> dict:
    """The ``protocol:`` block's JSON schema (its keys from params.PROTOCOL)."""
    return {"type": "object", "additionalProperties": False, "default": {},
            "description": "how the mold leaves the column (src/elastogranular/protocols.py): "
                           "a named protocol and overrides of its keys; part of a run's "
                           "identity",
            "properties": {"name": {"type": "string", "enum": sorted(PROTOCOLS),
                                    "description": f"the named protocol (default {DEFAULT})"},
                           **params.json_schema_properties(params.PROTOCOL)}}
