"""A run's identity as a string: its sweep values, then a hash of what else differs.

The one place a run's physical and numerical values become a folder name (signac-style:
output cadence is not identity). The planner (study) names runs with it, the runner labels
its records with it; neither parses it back.
"""

from __future__ import annotations

import hashlib
import json

from . import config, params, presets

CADENCE = ("output_every", "dump_every")


def _readable(scene: str, mu: float, B: float, S_i: float, seed: int) -> str:
    if scene in ("pile", "pour"):
        return f"mu{mu:.3f}_s{int(seed)}"
    if scene == "ring_compression":
        return f"B{B:.3e}"
    if scene in ("rigid_rings", "compression_rigid"):
        return f"mu{mu:.3f}_S{S_i:.3f}_s{int(seed)}"
    if scene == "compression_helix":  # beside the strings' runs of the same values
        return "helix_" + params.run_id(mu, B, S_i, seed)
    return params.run_id(mu, B, S_i, seed)


def overrides(p: dict, scene: str = "column", preset: str = "standard") -> dict:
    """The values of a resolved run that differ from the defaults of its preset, except its
    scene's sweep keys (in the readable id) and output cadence (not identity)."""
    base = {**params.defaults(), **presets.numerics(preset)}
    skip = set(config.SCENE_KEYS[scene]) | set(CADENCE)
    return {k: p[k] for k in sorted(p) if k not in skip and p[k] != base.get(k)}


def identity_hash(values: dict) -> str:
    """Eight hex digits of the SHA-256 of the values (sorted keys, exact reprs)."""
    text = json.dumps(values, sort_keys=True, default=repr)
    return hashlib.sha256(text.encode()).hexdigest()[:8]


def run_id(scene: str, p: dict, preset: str = "standard") -> str:
    """The id of a run with resolved parameters ``p`` (params.validate) under ``preset``."""
    rid = _readable(scene, p["mu"], p["B"], p["S_i"], p["seed"])
    extra = overrides(p, scene, preset)
    return f"{rid}_{identity_hash(extra)}" if extra else rid


def _pour_overrides(p: dict) -> dict:
    """The pour's POUR_KEYS values (besides mu, seed) that differ from the defaults."""
    pv, base = params.pour_values(p), params.defaults()
    return {k: pv[k] for k in params.POUR_KEYS if k not in ("mu", "seed") and pv[k] != base[k]}


def pour_id(p: dict) -> str:
    """The id of the pour behind run ``p``: its (mu, seed) and a hash of its other POUR_KEYS
    values that differ from the paper's defaults (presets do not enter: two presets with
    the same grain numerics share their pours)."""
    extra = _pour_overrides(p)
    rid = _readable("pour", p["mu"], 0.0, 0.0, p["seed"])
    return f"{rid}_{identity_hash(extra)}" if extra else rid


def pour_blocks(p: dict) -> dict:
    """The blocks a pour resolves from (config.resolve): its non-default POUR_KEYS only."""
    diff = _pour_overrides(p)
    return {"preset": "standard",
            "scene": {k: v for k, v in diff.items() if k in params.PHYSICS},
            "numerics": {k: v for k, v in diff.items() if k in params.NUMERICS}}
