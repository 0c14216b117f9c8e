"""Run configuration: the blocks a run is made from, resolved into one checked parameter set.

A run is made from ``preset:`` (numerics preset), ``scene:`` (physical overrides),
``protocol:`` (how the mold leaves the column: protocols.py) and ``numerics:`` (numerics
overrides) plus its sweep values (mu, B, S_i, seed). ``resolve``
turns them into a complete parameter dict validated against params.py; the workflow, the
CLI and the benchmarks all go through it.
"""

from __future__ import annotations

from pathlib import Path

import yaml

from . import params, presets, protocols

# The sweep keys each scene depends on (the others are fixed at their defaults).
SCENE_KEYS = {
    "column": ("mu", "B", "S_i", "seed"),
    "pedestal": ("mu", "B", "S_i", "seed"),
    "rigid_rings": ("mu", "S_i", "seed"),
    "pile": ("mu", "seed"),
    "ring_compression": ("B",),
    "pour": ("mu", "seed"),
    "compression": ("mu", "B", "S_i", "seed"),
    "compression_rigid": ("mu", "S_i", "seed"),
    "helix": ("mu", "B", "S_i", "seed"),  # S_i: the helix's pitch
    "compression_helix": ("mu", "B", "S_i", "seed"),
}

RUN_BLOCKS = ("preset", "scene", "protocol", "numerics")
# The workflow config's other blocks: a run takes only RUN_BLOCKS from such a file.
WORKFLOW_BLOCKS = ("results_dir", "grid", "run", "fit", "snapshots", "figures", "scenes",
                   "loop_bending", "animation", "accuracy_cost", "study", "refine")


def load_run_config(path: str | None) -> dict:
    """The blocks preset:, scene:, protocol: and numerics: of a YAML file (a workflow config, e.g.
    config/config.yaml, or a file of just those blocks); its other blocks are ignored."""
    if not path:
        return {}
    cfg = yaml.safe_load(Path(path).read_text()) or {}
    extra = set(cfg) - set(RUN_BLOCKS) - set(WORKFLOW_BLOCKS)
    if extra:
        raise params.ParameterError(f"unknown top-level key(s) {sorted(extra)} in {path}; "
                                    f"allowed: {sorted(RUN_BLOCKS + WORKFLOW_BLOCKS)}")
    return {k: cfg[k] for k in RUN_BLOCKS if k in cfg}


def resolve(cfg: dict, sweep: dict, sets: list[str] | None = None, scene: str = "column"
            ) -> dict:
    """Parameter dict for one run: preset numerics + numerics overrides + the protocol +
    scene overrides + sweep."""
    num = presets.numerics(cfg.get("preset", "standard"), cfg.get("numerics") or {})
    scene_block = cfg.get("scene") or {}
    misplaced = sorted(set(scene_block) - set(params.PHYSICS))
    if misplaced and set(misplaced) <= set(params.ALL):
        moves = ", ".join(f"{k} to {'protocol' if k in params.PROTOCOL else 'numerics'}:"
                          for k in misplaced)
        raise params.ParameterError(f"scene: holds physical keys only: move {moves}")
    vals = {**num, **protocols.values(cfg.get("protocol")), **scene_block}
    for s in sets or []:
        if "=" not in s:
            raise params.ParameterError(f"--set expects key=value, got {s!r}")
        k, v = s.split("=", 1)
        vals[k] = yaml.safe_load(v)
    vals.update({k: v for k, v in sweep.items() if v is not None})
    return params.validate(vals, scene)


def deep_merge(base: dict, over: dict) -> dict:
    """``over`` merged into a copy of ``base``, block by block (as snakemake --configfile
    merges a file over the configfile: directive's)."""
    out = dict(base)
    for k, v in over.items():
        out[k] = deep_merge(out[k], v) if isinstance(v, dict) and isinstance(
            out.get(k), dict) else v
    return out


def load_workflow_config(*paths: str | Path) -> dict:
    """The workflow config the files make, each merged over the ones before it (the first
    is config/config.yaml when Snakemake runs with --configfile the others)."""
    cfg: dict = {}
    for p in paths:
        cfg = deep_merge(cfg, yaml.safe_load(Path(p).read_text()) or {})
    return cfg
