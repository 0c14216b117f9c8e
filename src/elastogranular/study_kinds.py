"""The registry's views (kinds/: one module a study kind): each study's scene, outputs,
figures and runs' folder; which config block switches each on; each figure's input files
and caption; each dataset's collector. The planner (study), the rules, the CLI, the schema
and the report read them from here.
"""

from __future__ import annotations

import copy

from .collect import GEOMETRY as GEOMETRY_KEYS
from .kinds import KINDS, Kind

__all__ = ["GEOMETRY_KEYS", "KINDS", "Kind"]

# Every study, by name ("main" is the config's grid:): scene, collect, outputs, figures
# and prefix are a Kind's own fields.
STUDIES: dict[str, Kind] = KINDS

SIDE_BLOCKS = tuple(n for n, k in KINDS.items() if k.block == "scenes")
TOP_BLOCKS = tuple(n for n, k in KINDS.items() if k.block == "top")  # top-level blocks

# Side studies whose spacings can be refined by the config's refine: block, like the main
# one: some always, the opt-in ones with their block's refine: true.
REFINED_SIDE = tuple(n for n, k in KINDS.items() if k.refined and k.block != "grid")
OPT_IN_REFINED = tuple(n for n, k in KINDS.items() if k.refined == "opt_in")

# Blocks whose lines can take seeds of their own (more_seeds): the refined, gathered ones.
MORE_SEEDS = tuple(n for n, k in KINDS.items() if k.more_seeds)

# Studies whose fit can join a pile's measured angle of repose -> that pile's kind (the
# pile pours their grains).
REPOSE_FROM: dict[str, str] = {n: k.repose_from for n, k in KINDS.items() if k.repose_from}


def measured_alpha(cfg: dict, study: str) -> bool:
    """Does ``study``'s fit join its pile's angle of repose? fit.measured_alpha: true (every
    study that has a pile) or a list of the studies that do."""
    on = (cfg.get("fit") or {}).get("measured_alpha", False)
    return study in REPOSE_FROM and (on is True or (isinstance(on, list) and study in on))

# Figure -> input files (keyword of the figure module's render -> file below results/).
# column_snapshots and the trajectory figures take run records instead (Figure.records).
FIGURE_INPUTS: dict[str, dict[str, str]] = {
    f: fig.inputs for k in KINDS.values() for f, fig in k.figures.items() if not fig.records}
RECORD_FIGURES = tuple(f for k in KINDS.values() for f, fig in k.figures.items() if fig.records)
# Figures drawn from a trajectory -> the kind whose first run's trajectory they draw.
TRAJECTORY_FIGURES: dict[str, str] = {f: k.name for k in KINDS.values()
                                      for f, fig in k.figures.items() if fig.trajectory}
CAPTIONS: dict[str, str] = {f: fig.caption for k in KINDS.values()
                            for f, fig in k.figures.items()}

# How each side study's records become its dataset (``elastogranular collect <name>``).
COLLECTORS: dict[str, Kind] = {k.collect: k for k in KINDS.values() if k.dataset is not None}

# netCDF titles by file name (cf.stamp)
TITLES: dict[str, str] = {f: t for k in KINDS.values() for f, t in k.titles.items()}

FIGURE_FORMATS = {f: fig.formats for k in KINDS.values() for f, fig in k.figures.items()}


def figure_files(name: str) -> list[str]:
    return [f"figures/{name}.{e}" for e in FIGURE_FORMATS[name]]


def study_blocks(cfg: dict) -> dict[str, dict]:
    """Study name -> its config block, for every study the config switches on."""
    out = {"main": {"grid": cfg["grid"]}}
    for name in SIDE_BLOCKS:
        if (cfg.get("scenes") or {}).get(name):
            out[name] = cfg["scenes"][name]
    for name in TOP_BLOCKS:
        if cfg.get(name):
            out[name] = cfg[name]
    return out


def workflow_schema(base: dict) -> dict:
    """The workflow config's JSON schema: ``base`` (workflow/schemas/config.schema.yaml,
    the blocks every study shares) with each kind's block filled in, side studies under
    scenes:, the others at the top level."""
    out = copy.deepcopy(base)
    props = out["properties"]
    props["fit"]["properties"]["measured_alpha"]["items"]["enum"] = list(REPOSE_FROM)
    for name, k in KINDS.items():
        if k.schema is None:
            continue
        if k.block == "scenes":
            props["scenes"]["properties"][name] = copy.deepcopy(k.schema)
        else:
            props[name] = copy.deepcopy(k.schema)
    return out
