"""Study kinds, one module each: a kind's scene, config block (its JSON schema), plan,
dataset, figures (with their inputs and report captions) and netCDF titles live in
``kinds/<name>.py`` as ``KIND``. Every module of this package is registered when it is
imported; the planner, the rules, the CLI, the schema and the report loop over ``KINDS``.

A new side study over an existing scene is one module here, its figure modules
(``figures/<name>.py``) and, if the default study should run it, its block in
``config/config.yaml``.
"""

from __future__ import annotations

import importlib
import pkgutil
from collections.abc import Callable
from dataclasses import dataclass, field


@dataclass(frozen=True)
class Figure:
    inputs: dict[str, str]  # keyword of the figure module's render -> file below results/
    caption: str  # its report caption (reStructuredText; Jinja sees snakemake.config)
    records: bool = False  # drawn from run records, not from netCDF (inputs stay {})
    trajectory: bool = False  # drawn from its kind's first run's trajectory: planned only
    #                           when that kind's block dumps one (numerics dump_every > 0)
    formats: tuple[str, ...] = ("png", "pdf")


@dataclass(frozen=True)
class Kind:
    """One study kind. ``block``: where its config block sits (``grid`` for the main
    study, ``scenes.<name>``, or top-level ``<name>``)."""

    name: str
    scene: str  # the scene its runs simulate (scenes.py)
    collect: str  # how its records become a dataset: gather (+ fit), accuracy, or the
    #               name of its own dataset (``elastogranular collect <collect>``)
    outputs: tuple[str, ...]  # files it writes under the results folder
    figures: dict[str, Figure] = field(default_factory=dict)
    prefix: str = ""  # its runs' folder below the results folder
    block: str = "scenes"  # grid | scenes | top
    order: int = 100  # where it comes in the plan (and the rules, the report)
    schema: dict | None = None  # JSON schema of its config block
    dataset: Callable | None = None  # (record paths, config) -> xr.Dataset
    summary: Callable | None = None  # dataset -> the lines the CLI prints
    titles: dict[str, str] = field(default_factory=dict)  # output file -> netCDF title
    refined: str = ""  # "" | "always" (by the config's refine:) | "opt_in" (its refine: true)
    more_seeds: bool = False  # its lines can take seeds of their own (more_seeds)
    repose_from: str = ""  # the pile kind whose angle of repose its fit can join (its grains)
    on_grid_lines: bool = False  # its mu and B must be the main study's (normalised by S_c)
    fit_in_provenance: bool = False  # its dataset reads fit: (gamma), so it travels along
    plan: Callable | None = None  # (cfg, name, block) -> runs, else the side-study plan


def _discover() -> dict[str, Kind]:
    kinds = []
    for m in pkgutil.iter_modules(__path__):
        kind = getattr(importlib.import_module(f".{m.name}", __name__), "KIND", None)
        if kind is not None:
            kinds.append(kind)
    names = [k.name for k in kinds]
    if len(set(names)) != len(names):
        raise RuntimeError(f"two study kinds share a name: {sorted(names)}")
    return {k.name: k for k in sorted(kinds, key=lambda k: (k.order, k.name))}


# --- schema fragments shared by the kinds' blocks ---------------------------------------

PRESET_NAMES = ("reference", "standard", "fast")


def numbers(desc: str, lo: float = 0.0, hi: float = 100.0, exclusive: bool = False,
            nonempty: bool = True) -> dict:
    """A list of distinct numbers in [lo, hi] (lo exclusive with ``exclusive``)."""
    out = {"type": "array"}
    if nonempty:
        out["minItems"] = 1
    out["uniqueItems"] = True
    out["items"] = {"type": "number", ("exclusiveMinimum" if exclusive else "minimum"): lo,
                    "maximum": hi}
    out["description"] = desc
    return out


def number(desc: str | None, lo: float = 0.0, hi: float | None = 100.0,
           exclusive: bool = False) -> dict:
    """One number in [lo, hi] (lo exclusive with ``exclusive``; no upper end with hi None)."""
    out = {"type": "number", ("exclusiveMinimum" if exclusive else "minimum"): lo}
    if hi is not None:
        out["maximum"] = hi
    if desc is not None:
        out["description"] = desc
    return out


def integer(desc: str | None, lo: int = 0, hi: int = 10) -> dict:
    out = {"type": "integer", "minimum": lo, "maximum": hi}
    if desc is not None:
        out["description"] = desc
    return out


PRESET = {"type": "string", "enum": list(PRESET_NAMES)}


def mu_list(desc: str = "sliding friction coefficients [1]") -> dict:
    return numbers(desc, 0, 2)


def spacings(desc: str = "initial loop spacings [d]") -> dict:
    return numbers(desc, 0, 100, exclusive=True)


def refine_flag(what: str) -> dict:
    """An opt-in refined kind's refine: switch (Kind.refined = "opt_in")."""
    return {"type": "boolean", "default": False,
            "description": f"refine each {what} by the config's refine block, as the main "
            "study's spacings (false - the S_i grid alone)"}


def seeds(desc: str = "packing seeds") -> dict:
    return {"type": "array", "minItems": 1, "uniqueItems": True,
            "items": {"type": "integer", "minimum": 0}, "description": desc}


MORE_SEEDS_REF = {"$ref": "#/$defs/more_seeds"}


def overrides(what: str = "scene", numerics_note: str = "") -> dict:
    """A block's own scene:, protocol:, numerics: and preset: (its overrides of the
    top-level ones)."""
    return {
        "scene": {"type": "object", "default": {},
                  "description": f"physical overrides for this {what} only (keys of scene:) [SI]"
                  + (", e.g. rho_g" if what == "study" else "")},
        "protocol": {"type": "object", "default": {},
                     "description": f"protocol overrides for this {what} only (keys of "
                     "protocol:, merged over the top-level block's)"},
        "numerics": {"type": "object", "default": {},
                     "description": f"numerics overrides for this {what} only (keys of "
                     f"numerics:){numerics_note}"},
        "preset": {**PRESET, "description": "numerics preset for this study only (default: "
                   "the top-level preset)"},
    }


def block_schema(description: str, required: list[str], properties: dict,
                 nullable: bool = False) -> dict:
    return {"type": ["object", "null"] if nullable else "object",
            "additionalProperties": False, "required": required,
            "description": description, "properties": properties}


KINDS: dict[str, Kind] = _discover()
