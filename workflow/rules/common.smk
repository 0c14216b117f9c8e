# Config loading, validation, the run grid and input functions.
import json

import pandas as pd
from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

from elastogranular import accuracy as eg_accuracy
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


# Side studies (scenes.smk): one grid per study, checked like the main grid.
SCENE_CFG = dict(config.get("scenes", {}))
for _study in ("loop_bending", "animation"):
    if config.get(_study):
        SCENE_CFG[_study] = config[_study]
# Study -> the scene it runs (loop_bending runs columns of several geometries).
STUDY_SCENE = {"rigid_rings": "rigid_rings", "pedestal": "pedestal", "pile": "pile",
               "ring_compression": "ring_compression", "loop_bending": "column",
               "animation": "column"}
GEOMETRY_KEYS = ("H_i", "R_mold", "d", "h")


def study_preset(name):
    """A side study's numerics preset: its own ``preset:``, else the top-level one."""
    return SCENE_CFG[name].get("preset", PRESET)


def _scene_blocks(name, geometry=None):
    """Run blocks of a side study: the study's, with the scene's own overrides on top."""
    c = SCENE_CFG[name]
    return {"preset": study_preset(name),
            "scene": {**config["scene"], **c.get("scene", {}), **(geometry or {})},
            "numerics": {**config["numerics"], **c.get("numerics", {})}}


def _geometry(name, row):
    """A loop_bending run carries its own geometry; other studies' runs do not."""
    return {k: float(row[k]) for k in GEOMETRY_KEYS} if name == "loop_bending" else None


def _study_rows(name, c) -> list[dict]:
    """One dict per run: loop_bending moves each of c['vary'] alone from c['base'];
    the other studies take every combination of their sweep lists."""
    if name == "loop_bending":
        cases = [("base", dict(c["base"]))]
        for var, values in c["vary"].items():
            cases += [(var, {**c["base"], var: v}) for v in values]
        return [{"run_id": f"H{g['H_i']:.3f}_R{g['R_mold']:.3f}_d{g['d']:.4f}_h{g['h']:.4f}"
                           f"_s{int(seed)}", "mu": c["mu"], "B": c["B"], "S_i": c["S_i"],
                 "seed": int(seed), "varied": varied, **g}
                for varied, g in cases for seed in c["seeds"]]
    B = c.get("B", [None])
    rows = [{"mu": mu, "B": b, "S_i": S, "seed": seed} for mu in c.get("mu", [None])
            for b in (B if isinstance(B, list) else [B]) for S in c.get("S_i", [None])
            for seed in c.get("seeds", [None])]
    for r in rows:
        r["run_id"] = eg_params.scene_run_id(STUDY_SCENE[name], r["mu"] or 0, r["B"] or 0,
                                             r["S_i"] or 0, r["seed"] or 0)
    return rows


def _scene_grid(name) -> pd.DataFrame:
    kind = STUDY_SCENE[name]
    keys = eg_cli.SCENE_KEYS[kind]
    df = pd.DataFrame(_study_rows(name, SCENE_CFG[name]))
    if df["run_id"].duplicated().any():
        raise WorkflowError(f"{name}: runs collide after rounding the run id")
    for r in df.to_dict("records"):
        try:
            eg_cli.resolve(_scene_blocks(name, _geometry(name, r)), {k: r[k] for k in keys},
                           scene=kind)
        except eg_params.ParameterError as exc:
            raise WorkflowError(f"invalid {name} run {r['run_id']}: {exc}") from None
    return df.set_index("run_id", drop=False)


SCENE_GRIDS = {name: _scene_grid(name) for name in SCENE_CFG}
if "pedestal" in SCENE_GRIDS:  # its S/S_c needs the main study's S_c at the same mu, B
    _p = SCENE_GRIDS["pedestal"]
    for _k, _g in (("mu", "mu"), ("B", "B")):
        _miss = sorted(set(_p[_k]) - set(float(x) for x in config["grid"][_g]))
        if _miss:
            raise WorkflowError(f"scenes.pedestal.{_k} values {_miss} are not in grid.{_g} "
                                f"(allowed: {config['grid'][_g]})")


# The accuracy-cost study (accuracy.smk): variants x cases, each run checked here too.
ACCURACY = config.get("accuracy_cost")


def _accuracy_runs() -> pd.DataFrame:
    try:
        rows = eg_accuracy.plan(ACCURACY, config["scene"])
    except eg_params.ParameterError as exc:
        raise WorkflowError(f"invalid accuracy_cost block: {exc}") from None
    for r in rows:
        try:
            eg_cli.resolve(r["blocks"], {k: r[k] for k in ("mu", "B", "S_i", "seed")})
        except eg_params.ParameterError as exc:
            raise WorkflowError(f"invalid accuracy_cost run {r['size']}/{r['sim']}/"
                                f"{r['run_id']}: {exc}") from None
    df = pd.DataFrame(rows)
    df.index = df["size"] + "/" + df["sim"] + "/" + df["run_id"]
    return df


ACCURACY_RUNS = _accuracy_runs() if ACCURACY else None
# every study with its own target and figures (side studies and accuracy_cost)
STUDIES = {*SCENE_GRIDS, *(("accuracy_cost",) if ACCURACY else ())}


def accuracy_records():
    return [f"{RESULTS}/accuracy_cost/{k}/record.nc" for k in ACCURACY_RUNS.index]


def accuracy_param(key):
    return lambda wc: ACCURACY_RUNS.loc[f"{wc.size}/{wc.sim}/{wc.run}", key]


def run_blocks(name, run):
    """The blocks one side-study run is made with."""
    return _scene_blocks(name, _geometry(name, SCENE_GRIDS[name].loc[run]))


def scene_records(name):
    return [f"{RESULTS}/{name}/runs/{study_preset(name)}/{r}/record.nc"
            for r in SCENE_GRIDS[name].index]


def scene_param(key):
    def f(wc):
        v = SCENE_GRIDS[wc.scene].loc[wc.run, key]
        return "" if pd.isna(v) else f"--{key.replace('_', '-')} {v}"

    return f


def scene_rows(name, B_value=None):
    df = SCENE_GRIDS[name].reset_index(drop=True)
    df = df[[c for c in df.columns if c in ("run_id", "mu", "B", "S_i", "seed", "varied",
                                            *GEOMETRY_KEYS)]]
    if B_value is not None:
        df = df.assign(B=B_value)
    return json.dumps(df.where(df.notna(), None).to_dict("records"))


def record_path(run_id):
    return f"{RESULTS}/runs/{PRESET}/{run_id}/record.nc"


def all_records():
    return [record_path(r) for r in GRID.index]


def figure_style(name):
    return {**config["figures"]["common"], **config["figures"].get(name, {})}


FIGURES = ["heights_vs_spacings", "critical_vs_alpha", "sim_vs_theory"]

# Side-study figures: name -> input files (keywords of the figure module's render).
SCENE_FIGURES = {
    "ring_compression": ("ring_compression", {"data": f"{RESULTS}/ring_compression.nc"}),
    "repose_angle": ("pile", {"data": f"{RESULTS}/repose.nc"}),
    "loop_bending": ("loop_bending", {"data": f"{RESULTS}/loop_bending.nc"}),
    "pedestal_spacings": ("pedestal", {"data": f"{RESULTS}/pedestal.nc",
                                       "critical": f"{RESULTS}/critical_spacing.nc"}),
    "accuracy_cost": ("accuracy_cost", {"data": f"{RESULTS}/accuracy_cost.nc"}),
    "rigid_vs_strings": ("rigid_rings", {"critical": f"{RESULTS}/critical_spacing.nc",
                                         "rigid": f"{RESULTS}/rigid_rings/critical_spacing.nc"}),
}


def final_outputs():
    snaps = ["column_snapshots"] if config.get("snapshots") else []
    return [f"{RESULTS}/heights.nc", f"{RESULTS}/critical_spacing.nc"] + [
        f"{RESULTS}/figures/{f}.{ext}" for f in FIGURES + snaps for ext in ("png", "pdf")
    ]
