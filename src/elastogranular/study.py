"""The study plan: what a workflow config asks to run, as pure functions of the config.

Everything that turns a config into runs lives here: each study's runs with their folders, sweep
values and blocks (``plan``), the studies and what each writes (``STUDIES``), and the
checks that refuse a bad config before any run starts. The workflow's common.smk only
looks things up in what ``plan`` returns; nothing here touches files.

A run's folder is ``<study prefix>runs/<preset>/<run id>`` (the accuracy study:
``accuracy_cost/<variant>/<run id>``). The run id (``identity.run_id``) is the scene's sweep values
(readable) and, when any other physical or numerical value differs from the paper's
defaults and the preset's numerics, a short hash of those values: two studies with
different overrides never share or overwrite a run, and the default study's ids stay
readable. Output cadence (``output_every``, ``dump_every``) is not part of a run's identity.

Shared pours: a run with ``shared_pour`` names the pour it starts from (``pour``, a folder
``pours/<pour id>``; the id is the pour's (mu, seed) and a hash of its other non-default
POUR_KEYS values), and ``runs_table`` lists each pour once beside the runs. Refinement:
the main study's grid is round 0; ``refine_round`` turns the runs so far into the next
round's runs (refine.step), which the workflow's checkpoint writes as a state file. The
accuracy study is refined the same way (``plan_accuracy``, ``accuracy_round``).
"""

from __future__ import annotations

import math

from . import config, params
from .identity import pour_blocks, pour_id, run_id
from .study_kinds import (
    FIGURE_INPUTS,
    MORE_SEEDS,
    OPT_IN_REFINED,
    REFINED_SIDE,
    STUDIES,
    TRAJECTORY_FIGURES,
    figure_files,
    study_blocks,
)

POURS = "pours"  # the shared pours' folder below the results folder (every study's)


def _as_list(x) -> list:
    return x if isinstance(x, list) else [x]


def sweep_rows(block: dict, keys: tuple[str, ...]) -> list[dict]:
    """Every combination of a block's sweep lists (mu, B, S_i, seeds) the scene uses."""
    names = {"mu": "mu", "B": "B", "S_i": "S_i", "seed": "seeds"}
    rows = [{}]
    for k in keys:
        vals = block.get(names[k])
        if vals is None:
            raise params.ParameterError(f"{names[k]} is missing (the scene sweeps {list(keys)})")
        rows = [{**r, k: (int(v) if k == "seed" else float(v))} for r in rows
                for v in _as_list(vals)]
    return rows


def _more_seeds_rows(block: dict, keys: tuple[str, ...], where: str) -> list[dict]:
    """The extra runs of a block's ``more_seeds`` entries: each gives some of the block's
    lines (its mu, and B where the scene sweeps it) seeds beyond the block's own, at the
    block's start spacings. Each line's seeds are then its own; the transition interval
    narrows where the packing noise is largest, without the other lines paying for it."""
    rows = []
    for k, entry in enumerate(block.get("more_seeds") or []):
        at = f"{where}.more_seeds[{k}]"
        allowed = {"mu", "seeds"} | ({"B"} if "B" in keys else set())
        extra = sorted(set(entry) - allowed)
        if extra or "seeds" not in entry:
            raise params.ParameterError(f"{at}: give seeds and the lines it extends "
                                        f"(allowed keys: {sorted(allowed)}; got {sorted(entry)})")
        for key in sorted(allowed - {"seeds"}):
            have = [float(v) for v in _as_list(block[key])]
            miss = [v for v in _as_list(entry.get(key, have)) if float(v) not in have]
            if miss:
                raise params.ParameterError(f"{at}.{key} values {miss} are not the block's "
                                            f"lines (allowed: {have})")
        both = sorted({int(s) for s in entry["seeds"]} & {int(s) for s in block["seeds"]})
        if both:
            raise params.ParameterError(f"{at}.seeds {both} are the block's own seeds "
                                        f"({where}.seeds: {block['seeds']}); give others")
        rows += sweep_rows({**block, **entry}, keys)
    return rows


def side_blocks(cfg: dict, block: dict, geometry: dict | None = None) -> dict:
    """A side study's run blocks: the config's, with the study's own overrides on top."""
    return {"preset": block.get("preset", cfg["preset"]),
            "scene": {**cfg.get("scene", {}), **block.get("scene", {}), **(geometry or {})},
            "protocol": {**cfg.get("protocol", {}), **block.get("protocol", {})},
            "numerics": {**cfg.get("numerics", {}), **block.get("numerics", {})}}


def planned_run(cfg: dict, study: str, scene: str, sweep: dict, blocks: dict, folder: str,
         **extra) -> dict:
    """One planned run, checked: its resolved parameters must pass params.validate."""
    try:
        p = config.resolve(blocks, sweep, scene=scene)
    except params.ParameterError as exc:
        where = "grid" if study == "main" else study
        raise params.ParameterError(f"invalid {where} run {sweep}: {exc}") from None
    _check_fate(cfg.get("fit") or {}, p)
    rid = run_id(scene, p, blocks["preset"])
    pour = f"{POURS}/{pour_id(p)}" if params.uses_shared_pour(p, scene) else None
    return {"path": f"{folder}/{rid}", "run_id": rid, "study": study, "scene": scene,
            "preset": blocks["preset"], **{k: sweep.get(k) for k in params.SWEEP_KEYS},
            "blocks": blocks, "ranks": int(cfg["run"]["ranks"]),
            "timeout_s": float(cfg["run"]["timeout_s"]), "pour": pour, **extra}


def _check_fate(fit: dict, p: dict) -> None:
    """A fate bound must lie below what the fit reads as standing, or a column stopped at
    it could still stand (the plateau gamma, known only from the runs, is checked again
    when the fit reads them)."""
    if not p["fate_stop"]:
        return
    gamma, keep = float(fit.get("gamma", 0.9)), float(fit.get("keep", 0.9))
    if p["fate_height"] >= gamma or p["fate_kept"] >= keep:
        raise params.ParameterError(
            f"numerics.fate_height = {p['fate_height']:g}, fate_kept = {p['fate_kept']:g}: a "
            f"column stopped there could still stand by height at fit.gamma = {gamma:g} or by "
            f"escape at fit.keep = {keep:g}; allowed: fate_height < {gamma:g} and fate_kept < "
            f"{keep:g}")


def pour_run(run: dict) -> dict:
    """The planned pour a planned run starts from (run["pour"] must be set)."""
    p = config.resolve(run["blocks"], {k: run[k] for k in params.SWEEP_KEYS}, scene=run["scene"])
    blocks = pour_blocks(p)
    return {"path": run["pour"], "run_id": pour_id(p), "study": "pours", "scene": "pour",
            "preset": "standard", "mu": p["mu"], "B": None, "S_i": None, "seed": p["seed"],
            "blocks": blocks, "ranks": run["ranks"], "timeout_s": run["timeout_s"],
            "pour": None}


STATE_POINT = "state_point.json"  # a run folder's resolved parameters (signac-style)


def state_point(run: dict) -> dict:
    """What a planned run is, resolved and validated once: its scene, preset, run id and
    every parameter. The simulate rule writes it into the run folder and the runner reads
    it from there (``elastogranular run --state-point``), re-resolving nothing."""
    sweep = {k: run[k] for k in params.SWEEP_KEYS}
    p = params.for_scene(config.resolve(run["blocks"], sweep, scene=run["scene"]),
                         run["scene"])
    return {"scene": run["scene"], "preset": run["preset"], "run_id": run["run_id"],
            "params": p}


def plan_study(cfg: dict, name: str) -> list[dict]:
    """The runs of one study (see plan): with refine.design staircase, a refined study's
    start grid holds only each line's pilot seeds (the others start later, refine.stair)."""
    runs = _plan_all(cfg, name)
    st = staircase(cfg, name, runs)
    if st is None:
        return runs
    from . import refine

    pilots = refine.pilot_keys(st)
    return [r for r in runs if (r["mu"], r["B"], r["seed"]) in pilots]


def staircase(cfg: dict, name: str, runs: list[dict] | None = None) -> dict | None:
    """A refined study's staircase settings for refine.step (each line's seeds from its
    full start grid), or None where it bisects every seed."""
    rs = refine_settings(cfg)
    if rs is None or rs["design"] != "staircase" or name not in ("main", *REFINED_SIDE) or (
            name != "main" and not _side_refined(cfg, name)):
        return None
    runs = _plan_all(cfg, name) if runs is None else runs
    lines: dict = {}
    for r in runs:
        lines.setdefault((r["mu"], r["B"]), set()).add(r["seed"])
    return {"line_seeds": {k: sorted(v) for k, v in lines.items()},
            **{k: rs[k] for k in ("pilot_seeds", "step", "max_steps", "floor")}}


def _plan_all(cfg: dict, name: str) -> list[dict]:
    block = study_blocks(cfg)[name]
    s = STUDIES[name]
    if name == "main":
        refine_settings(cfg)  # checked before any run starts
        keys = config.SCENE_KEYS[s.scene]
        blocks = main_blocks(cfg)
        rows = (sweep_rows({**block["grid"]}, keys)
                + _more_seeds_rows(block["grid"], keys, "grid"))
        return [planned_run(cfg, name, s.scene, r, blocks, f"runs/{blocks['preset']}", round=0)
                for r in rows]
    return (s.plan or side_runs)(cfg, name, block)


def side_runs(cfg: dict, name: str, block: dict) -> list[dict]:
    """A side study's runs: every combination of its block's sweep lists the scene uses,
    and its more_seeds (a kind with a plan of its own may start from these)."""
    s = STUDIES[name]
    keys = config.SCENE_KEYS[s.scene]
    b = side_blocks(cfg, block)
    if block.get("more_seeds") and name not in MORE_SEEDS:
        raise params.ParameterError(f"scenes.{name}.more_seeds: only {', '.join(MORE_SEEDS)} "
                                    "lines take seeds of their own")
    try:
        sweeps = sweep_rows(block, keys)
    except params.ParameterError as exc:
        raise params.ParameterError(f"{name}: {exc}") from None
    extra = {"round": 0} if _side_refined(cfg, name) else {}
    # the block's own runs are checked first: a bad value is named before its more_seeds
    runs = [planned_run(cfg, name, s.scene, r, b, f"{s.prefix}runs/{b['preset']}", **extra)
            for r in sweeps]
    runs += [planned_run(cfg, name, s.scene, r, b, f"{s.prefix}runs/{b['preset']}", **extra)
             for r in _more_seeds_rows(block, keys, f"scenes.{name}")]
    return runs


def refined_studies(cfg: dict, names) -> list[str]:
    """Which of the studies ``names`` are refined by checkpoint rounds: the main study and
    REFINED_SIDE when the config has a refine: block; the accuracy study always."""
    on = refine_settings(cfg) is not None
    return [n for n in names
            if n == "accuracy_cost" or (on and (n == "main" or _side_refined(cfg, n)))]


def _side_refined(cfg: dict, name: str) -> bool:
    """A side study refined when the config refines (REFINED_SIDE; the opt-in ones with
    their block's refine: true)."""
    if name not in REFINED_SIDE or refine_settings(cfg) is None:
        return False
    return name not in OPT_IN_REFINED or bool(study_blocks(cfg)[name].get("refine"))


# refine: keys of the staircase design, with their defaults and allowed ranges
STAIRCASE = {"pilot_seeds": (3, 1, 1000), "step": (0.125, 0.01, 5.0),
             "max_steps": (8, 1, 20), "floor": (0.25, 0.0, 10.0)}


def refine_settings(cfg: dict) -> dict | None:
    """The refine: block (tolerance [d], max_rounds; design bisect | staircase and the
    staircase's keys), or None for the fixed grid."""
    r = cfg.get("refine") or None
    if r is None:
        return None
    for k, lo, hi in (("tolerance", 0.01, 10.0), ("max_rounds", 0, 10)):
        if k not in r or not lo <= r[k] <= hi:
            raise params.ParameterError(f"refine.{k} = {r.get(k)!r}; allowed: {lo:g} <= "
                                        f"refine.{k} <= {hi:g}")
    design = r.get("design", "bisect")
    if design not in ("bisect", "staircase"):
        raise params.ParameterError(f"refine.design = {design!r}; allowed: bisect, staircase")
    out = {"tolerance": float(r["tolerance"]), "max_rounds": int(r["max_rounds"]),
           "design": design}
    for k, (default, lo, hi) in STAIRCASE.items():
        v = r.get(k, default)
        if not lo <= v <= hi:
            raise params.ParameterError(f"refine.{k} = {v!r}; allowed: {lo:g} <= "
                                        f"refine.{k} <= {hi:g}")
        out[k] = type(default)(v)
    return out


def main_blocks(cfg: dict) -> dict:
    return {"preset": cfg["preset"], "scene": cfg.get("scene", {}),
            "protocol": cfg.get("protocol", {}), "numerics": cfg.get("numerics", {})}


def plan_round(cfg: dict, points: list[dict], round_k: int, name: str = "main"
               ) -> list[dict]:
    """The runs of study ``name`` (main or one of REFINED_SIDE) in refinement round
    ``round_k`` at ``points`` (mu, B, seed, S_i): planned and checked like its start grid's
    (round 0), with the same blocks and folder."""
    b = main_blocks(cfg) if name == "main" else side_blocks(cfg, study_blocks(cfg)[name])
    return [planned_run(cfg, name, STUDIES[name].scene, {k: pt[k] for k in params.SWEEP_KEYS}, b,
                 f"{STUDIES[name].prefix}runs/{b['preset']}", round=round_k) for pt in points]


def refine_round(cfg: dict, runs: list[dict], results: dict[str, dict], round_k: int,
                 name: str = "main") -> dict:
    """The state after round ``round_k`` of study ``name`` (main or one of REFINED_SIDE):
    every run so far (``runs``, each with its round), the chains, and the runs of the next
    round (``next``; empty when ``done``).

    ``results``: run path -> {ratio, status} of the runs so far (from their records)."""
    from . import refine

    rs = refine_settings(cfg)
    rows = [{"mu": r["mu"], "B": r["B"], "seed": r["seed"], "S_i": r["S_i"],
             "run_id": r["run_id"], **results[r["path"]]} for r in runs]
    new, chains = refine.step(rows, float(cfg["fit"]["gamma"]), rs["tolerance"], round_k,
                              rs["max_rounds"], staircase(cfg, name))
    nxt = plan_round(cfg, new, round_k + 1, name)
    return {"round": round_k, "runs": runs, "next": nxt, "chains": chains, "done": not nxt,
            "tolerance": rs["tolerance"], "max_rounds": rs["max_rounds"]}


def plan(cfg: dict) -> dict[str, list[dict]]:
    """Study name -> its runs, for every study the config switches on.

    A run is a dict: ``path`` (its folder below the results folder, the key every rule
    looks it up by), ``run_id``, ``study``, ``scene``, ``preset``, the sweep values (None
    where the scene does not sweep a key), ``blocks`` (preset/scene/numerics it is made
    with), ``ranks`` and ``timeout_s``; loop_bending runs add ``varied``, accuracy runs
    ``size``, ``sim``, ``key`` and ``case``. Raises ParameterError, naming the study and the
    key, for any bad value, before any run starts.
    """
    out = {name: plan_study(cfg, name) for name in study_blocks(cfg)}
    for name, runs in out.items():
        paths = [r["path"] for r in runs]
        if len(set(paths)) != len(paths):
            dup = sorted({p for p in paths if paths.count(p) > 1})
            raise params.ParameterError(f"{name}: runs collide after rounding the run id "
                                        f"(mu, S_i: 3 decimals; B: 4 significant digits): {dup}")
    _check_grid_lines(cfg, out)
    return out


def passes(cfg: dict, studies) -> dict[str, list[str]]:
    """Study -> the heights.nc of the passes its heights.nc merges (config ``passes``), for
    a gathered study split into passes (each a results folder of its own, e.g. a few mu
    lines per session). Such a study runs nothing itself: its heights.nc is the passes'
    merge (gather.merge), then fitted and drawn as usual."""
    out = {}
    for name, dirs in (cfg.get("passes") or {}).items():
        if name not in studies or STUDIES[name].collect != "gather":
            ok = [s for s in studies if STUDIES[s].collect == "gather"]
            raise params.ParameterError(f"passes.{name}: not a gathered study this config "
                                        f"switches on (allowed: {', '.join(ok)})")
        if not dirs:
            raise params.ParameterError(f"passes.{name}: list at least one pass folder")
        root = str(cfg["results_dir"]).rstrip("/")
        for d in dirs:
            if str(d).rstrip("/") == root:
                raise params.ParameterError(f"passes.{name}: {d} is this study's own "
                                            "results_dir; a pass writes to a folder of its own")
        if name == "main" and cfg.get("snapshots"):
            raise params.ParameterError("snapshots: draws the main study's runs, which a "
                                        "study merged from passes does not have; set "
                                        "snapshots: null with passes.main")
        out[name] = [f"{str(d).rstrip('/')}/{STUDIES[name].outputs[0]}" for d in dirs]
    return out


def _check_grid_lines(cfg: dict, runs: dict) -> None:
    """Some kinds' figures (the pedestal's, the compression study's) normalise by the main
    study's S_c at the same mu and B (the strings' B: rigid rings have none; a helix is
    placed by the strings' S_c at its mu, its rod's B may be any)."""
    for name in runs:
        if not STUDIES[name].on_grid_lines:
            continue
        for k, g in (("mu", "mu"), ("B", "B")):
            have = {float(x) for x in cfg["grid"][g]}
            miss = sorted({r[k] for r in runs[name] if r[k] is not None
                           and not (k == "B" and r["scene"] == "compression_helix")} - have)
            if miss:
                raise params.ParameterError(f"scenes.{name}.{k} values {miss} are not in "
                                            f"grid.{g} (allowed: {cfg['grid'][g]})")


def runs_table(studies: dict[str, list[dict]]) -> dict[str, dict]:
    """Run folder -> run, over every study and the pours they start from (what the one
    simulate rule looks up)."""
    table = {r["path"]: r for runs in studies.values() for r in runs}
    for r in list(table.values()):
        if r.get("pour") and r["pour"] not in table:
            table[r["pour"]] = pour_run(r)
    return table


def snapshot_runs(cfg: dict, main: list[dict]) -> list[dict]:
    """The main-study runs of the snapshots figure: one (mu, B, seed), every S_i."""
    snap = cfg["snapshots"]
    sel = [r for r in main if math.isclose(r["mu"], float(snap["mu"]))
           and math.isclose(r["B"], float(snap["B"])) and r["seed"] == int(snap["seed"])]
    if not sel:
        raise params.ParameterError(
            f"snapshots: no runs with mu = {snap['mu']}, B = {snap['B']}, seed = "
            f"{snap['seed']} in the grid (allowed: grid.mu {cfg['grid']['mu']}, grid.B "
            f"{cfg['grid']['B']}, grid.seeds {cfg['grid']['seeds']})")
    return sel


def _drawable(cfg: dict, fig: str) -> bool:
    """The snapshots figure needs a snapshots: block; a figure drawn from a trajectory
    needs its kind's block to dump one (numerics dump_every > 0)."""
    if fig == "column_snapshots":
        return bool(cfg.get("snapshots"))
    if fig in TRAJECTORY_FIGURES:
        block = study_blocks(cfg).get(TRAJECTORY_FIGURES[fig]) or {}
        every = side_blocks(cfg, block)["numerics"].get("dump_every", 0)
        return float(every or 0) > 0
    return True


def study_figures(cfg: dict, studies: dict) -> list[str]:
    """Figures the config asks for (the ones _drawable)."""
    return [f for name in studies for f in STUDIES[name].figures if _drawable(cfg, f)]


def figure_inputs(name: str, studies: dict) -> dict[str, str]:
    """A figure's input files below the results folder, or {} if its studies are off."""
    need = FIGURE_INPUTS[name]
    have = {o for s in studies for o in STUDIES[s].outputs}
    return need if set(need.values()) <= have else {}


def targets(cfg: dict, studies: dict, name: str) -> list[str]:
    """What a study's target builds: its outputs and its figures (below results/)."""
    s = STUDIES[name]
    figs = [f for f in s.figures if _drawable(cfg, f)]
    return list(s.outputs) + [x for f in figs for x in figure_files(f)]
