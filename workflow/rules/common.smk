# Config loading, validation, the run grid and input functions.
import json

import pandas as pd
from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

from elastogranular import cli as eg_cli
from elastogranular import params as eg_params

validate(config, workflow.source_path("../schemas/config.schema.yaml"))

RESULTS = config["results_dir"]
PRESET = config["preset"]
RUN_BLOCKS = {"preset": PRESET, "scene": config["scene"], "numerics": config["numerics"]}


def _grid() -> pd.DataFrame:
    g = config["grid"]
    rows = [
        {"mu": float(mu), "B": float(B), "S_i": float(S), "seed": int(seed)}
        for mu in g["mu"]
        for B in g["B"]
        for S in g["S_i"]
        for seed in g["seeds"]
    ]
    df = pd.DataFrame(rows)
    df.insert(0, "run_id", [eg_params.run_id(r.mu, r.B, r.S_i, r.seed) for r in df.itertuples()])
    if df["run_id"].duplicated().any():
        raise WorkflowError("grid values collide after rounding to the run-id precision "
                            "(mu, S_i: 3 decimals; B: 4 significant digits)")
    return df.set_index("run_id", drop=False)


GRID = _grid()

# Every run's full parameter set is checked here, before any simulation starts.
for _r in GRID.itertuples():
    try:
        eg_cli.resolve(RUN_BLOCKS, {"mu": _r.mu, "B": _r.B, "S_i": _r.S_i, "seed": _r.seed})
    except eg_params.ParameterError as exc:
        raise WorkflowError(f"invalid run {_r.run_id}: {exc}") from None


wildcard_constraints:
    run=r"mu\d+\.\d{3}_B\d\.\d{3}e[+-]\d+_S\d+\.\d{3}_s\d+",
    preset=r"[A-Za-z0-9_]+",


def run_param(key):
    """Look a run's parameter up in the grid by its id (never parsed from the path)."""
    return lambda wc: GRID.loc[wc.run, key]


def record_path(run_id):
    return f"{RESULTS}/runs/{PRESET}/{run_id}/record.nc"


def all_records():
    return [record_path(r) for r in GRID.index]


def figure_style(name):
    return {**config["figures"]["common"], **config["figures"].get(name, {})}


FIGURES = ["heights_vs_spacings", "critical_vs_alpha", "sim_vs_theory"]


def final_outputs():
    snaps = ["column_snapshots"] if config.get("snapshots") else []
    return [f"{RESULTS}/heights.nc", f"{RESULTS}/critical_spacing.nc"] + [
        f"{RESULTS}/figures/{f}.{ext}" for f in FIGURES + snaps for ext in ("png", "pdf")
    ]
