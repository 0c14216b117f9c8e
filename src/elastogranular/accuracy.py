"""What S_c's accuracy costs: the variants of the accuracy-cost study, their chains, and
the error budget. Pure functions (the workflow and CLI do the I/O).

The study measures each variant's critical spacing S_c on a few (mu, B) lines at the
paper's full geometry, by the same refinement as the main study, on shared pours: every
variant that keeps the grain numerics lifts the same packings, so a difference is the
knob's, not the packing's (a paired design).

Variants (``variants``), each with its ``part`` of the error:
- ``base`` (the cheap preset under test, e.g. standard): its chains bisect from the
  lines' start grids;
- the numerics reference (``reference``: e.g. the reference preset at the base's lift
  speed) and every numerics variant (other presets, numerics knobs moved alone from the
  base): part (a), numerics at the base's protocol, scored against the reference;
- the protocol reference (the base with ``protocol_reference`` moved, e.g. the paper's
  20 mm/s lift) and every protocol knob (lift, settle): part (b), scored against it;
- ``full_reference`` (the paper-faithful preset and protocol, on one line): checks that
  parts (a) and (b) add up.
Every variant but the base starts each (line, seed) chain from the base's (or, for the
full reference, the numerics reference's) final bracket of that packing, then steps out
(doubling) or bisects until its own switch is bracketed: a variant that agrees costs two
runs per chain.
"""

from __future__ import annotations

import numpy as np

from . import params, presets, protocols, refine, study

# The protocol's keys, and the rest criterion and settle that end the column after it.
PROTOCOL_KNOBS = (*params.PROTOCOL, "ke_rest", "t_settle_max", "settle_early_stop", "t_relax")
# Numerics knobs that change the pour: variants moving them are compared as ensembles.
GRAIN_KNOBS = tuple(k for k in params.POUR_KEYS if k in params.NUMERICS)
FOLDER = "accuracy_cost"


def variant_id(base: str, moved: dict | None = None) -> str:
    """The one place a variant becomes a string (paths, wildcards, coordinates)."""
    return base + "".join(f"+{k}_{v:g}" for k, v in sorted((moved or {}).items()))


def _check_moved(where: str, moved: dict) -> dict:
    """Keys a variant moves from the base: numerics keys, or protocol keys (the lift)."""
    out = {}
    for k, v in moved.items():
        if k not in params.NUMERICS and k not in params.PROTOCOL:
            allowed = sorted({**params.NUMERICS, **params.PROTOCOL})
            raise params.ParameterError(f"{where}.{k} is not a numerics or protocol key; "
                                        f"allowed: {allowed}")
        try:
            out[k] = params.validate({k: v})[k]
        except params.ParameterError as exc:
            raise params.ParameterError(f"{where}: {exc}") from None
    return out


def _seeds(where: str, seeds) -> list[int]:
    out = [int(s) for s in seeds]
    if not out or len(set(out)) != len(out) or min(out) < 0:
        raise params.ParameterError(f"{where} = {seeds!r}: allowed a non-empty list of "
                                    "distinct seeds >= 0")
    return out


def _line_indices(key: str, value, n_lines: int) -> list[int] | None:
    """A reference's lines (indices into ``lines``, sorted), or None for every line."""
    if value is None:
        return None
    if not value or any(not isinstance(i, int) or not 0 <= i < n_lines for i in value):
        raise params.ParameterError(f"{key} = {value!r}: allowed a non-empty list of line "
                                    f"indices 0..{n_lines - 1}")
    return sorted(set(value))


def lines(cfg: dict) -> list[dict]:
    """The study's (mu, B) lines with their start grids S_i [d] (sorted)."""
    out = []
    for i, ln in enumerate(cfg["lines"]):
        grid = sorted(float(s) for s in ln["S_i"])
        if len(grid) < 2:
            raise params.ParameterError(f"accuracy_cost.lines[{i}].S_i = {ln['S_i']!r}: "
                                        "allowed at least two spacings (a bracket)")
        out.append({"mu": float(ln["mu"]), "B": float(ln["B"]), "S_i": grid})
    return out


def _references(cfg: dict, seeds: list, n_lines: int) -> list[dict]:
    """The base, the numerics reference and the protocol reference."""
    base, ref = cfg["base"], cfg["reference"]
    ref_num = _check_moved("accuracy_cost.reference.numerics", ref.get("numerics", {}))
    ref_id = ref.get("name") or variant_id(ref["preset"], ref_num)
    # both references may run on fewer lines and seeds than the base: each costs several
    # base runs a column (the numerics reference's beads at h, the paper's slow lift)
    out = [{"id": base, "preset": base, "numerics": {}, "part": "base", "seeds": seeds,
            "start": None},
           {"id": ref_id, "preset": ref["preset"], "numerics": ref_num, "part": "reference",
            "seeds": _seeds("accuracy_cost.reference.seeds", ref.get("seeds", seeds)),
            "start": base, "lines": _line_indices("accuracy_cost.reference.lines",
                                                  ref.get("lines"), n_lines)}]
    # the protocol reference's keys besides lines and seeds are protocol knobs
    pr = dict(cfg["protocol_reference"])
    pr_seeds = _seeds("accuracy_cost.protocol_reference.seeds", pr.pop("seeds", seeds))
    pr_lines = _line_indices("accuracy_cost.protocol_reference.lines", pr.pop("lines", None),
                             n_lines)
    proto = _check_moved("accuracy_cost.protocol_reference", pr)
    bad = sorted(set(proto) - set(PROTOCOL_KNOBS))
    if bad:
        raise params.ParameterError(f"accuracy_cost.protocol_reference moves {bad}: allowed "
                                    f"protocol knobs {list(PROTOCOL_KNOBS)}")
    out.append({"id": variant_id(base, proto), "preset": base, "numerics": proto,
                "part": "protocol_reference", "seeds": pr_seeds, "start": base,
                "lines": pr_lines})
    return out


def _moved(cfg: dict, seeds: list) -> list[dict]:
    """The presets and the knobs moved alone from the base."""
    base = cfg["base"]
    out = [{"id": p, "preset": p, "numerics": {}, "part": "numerics", "seeds": seeds,
            "start": base} for p in cfg.get("presets", [])]
    # the base's values of every knob: its preset's numerics, the default protocol's keys
    base_num = {**params.defaults(), **protocols.values({}), **presets.numerics(base)}
    for knob, values in (cfg.get("knobs") or {}).items():
        for v in values:
            moved = _check_moved("accuracy_cost.knobs", {knob: v})
            if moved[knob] == base_num[knob]:
                continue  # the base itself
            out.append({"id": variant_id(base, moved), "preset": base, "numerics": moved,
                        "part": "protocol" if knob in PROTOCOL_KNOBS else "numerics",
                        "seeds": seeds, "start": base})
    return out


def variants(cfg: dict) -> list[dict]:
    """Every variant: id, preset, numerics (moved from the preset), part, seeds, start
    (the variant whose final brackets its chains start from; None for the base), lines
    (indices into ``lines``) and max_rounds.

    Raises ParameterError naming the key for an unknown preset or knob, a value out of
    range, or a variant listed twice."""
    seeds = _seeds("accuracy_cost.seeds", cfg["seeds"])
    n_lines = len(lines(cfg))
    rounds = int(cfg["refine"]["max_rounds"])
    # chains started from another variant's bracket may first have to step out to it
    rounds_started = int(cfg["refine"].get("max_rounds_started", rounds))
    for p in [cfg["base"], *cfg.get("presets", []), cfg["reference"]["preset"]]:
        presets.numerics(p)  # unknown preset -> ParameterError
    out = _references(cfg, seeds, n_lines) + _moved(cfg, seeds)
    for v in out:
        if v.get("lines") is None:
            v["lines"] = list(range(n_lines))
        v["max_rounds"] = rounds if v["start"] is None else rounds_started
    full = cfg.get("full_reference")
    if full:
        out.append(_full_reference(cfg, full, out[1], out[1]["id"], n_lines))
    ids = [v["id"] for v in out]
    dup = sorted({i for i in ids if ids.count(i) > 1})
    if dup:
        raise params.ParameterError(f"accuracy_cost: variants {dup} are listed twice (the "
                                    "base, the references, presets and knobs must differ)")
    base_num = presets.numerics(cfg["base"])
    for v in out:  # paired: lifts the base's pours (the same grain numerics)
        num = presets.numerics(v["preset"], split_moved(v["numerics"])[0])
        v["paired"] = all(num[k] == base_num[k] for k in GRAIN_KNOBS)
    return out


def _full_reference(cfg: dict, full: dict, ref: dict, ref_id: str, n_lines: int) -> dict:
    """The paper-faithful variant on one line of the numerics reference (``ref``), started
    from its brackets: checked against the reference's lines and seeds."""
    where = [i for i, ln in enumerate(lines(cfg))
             if np.isclose(ln["mu"], full["mu"]) and np.isclose(ln["B"], full["B"])]
    if not where:
        raise params.ParameterError(f"accuracy_cost.full_reference (mu {full['mu']}, B "
                                    f"{full['B']}) is not one of accuracy_cost.lines")
    if not set(where) <= set(ref["lines"] or range(n_lines)):
        raise params.ParameterError(f"accuracy_cost.full_reference (mu {full['mu']}, B "
                                    f"{full['B']}) is not one of accuracy_cost.reference."
                                    "lines (it starts from the reference's brackets)")
    fseeds = _seeds("accuracy_cost.full_reference.seeds", full["seeds"])
    missing = sorted(set(fseeds) - set(ref["seeds"]))
    if missing:
        raise params.ParameterError(f"accuracy_cost.full_reference.seeds {missing} are not "
                                    "seeds of accuracy_cost.reference")
    presets.numerics(full["preset"])
    return {"id": full["preset"], "preset": full["preset"], "numerics": {},
            "part": "full_reference", "seeds": fseeds, "start": ref_id, "lines": where,
            "max_rounds": int(full.get("max_rounds", 0))}


def start_points(cfg: dict) -> list[dict]:
    """Round 0: the base's chains at every line's start grid (variant, mu, B, seed, S_i)."""
    v = variants(cfg)[0]
    return [{"variant": v["id"], "mu": ln["mu"], "B": ln["B"], "seed": s, "S_i": S}
            for ln in lines(cfg) for s in v["seeds"] for S in ln["S_i"]]


def _start_from(src: dict) -> list[float]:
    """Where a chain starts from its source chain's end: the source's bracket, or its two
    sampled spacings next to the open side when it was censored."""
    if src["kind"] == "bracket":
        return [src["lo"], src["hi"]]
    S = sorted(src["S_sampled"])
    return S[:2] if src["kind"] == "all_fall" else S[-2:]


def step(cfg: dict, rows: list[dict], gamma: float, round_k: int
         ) -> tuple[list[dict], list[dict]]:
    """One round of every variant's chains: (next runs, chains).

    ``rows``: every run so far (variant, mu, B, seed, S_i, ratio, status, run_id, round).
    A chain not yet started waits for its source chain (same line and seed) to end; it
    starts from it (``_start_from``) unless the source stopped on a failed run."""
    tol, floor = float(cfg["refine"]["tolerance"]), float(cfg.get("min_S_i", 0.25))
    by_key: dict[tuple, list[dict]] = {}
    for r in rows:
        by_key.setdefault((r["variant"], r["mu"], r["B"], r["seed"]), []).append(r)
    chains: dict[tuple, dict] = {}
    new = []
    lns = lines(cfg)
    for v in variants(cfg):  # sources come before the variants that start from them
        for li in v["lines"]:
            ln = lns[li]
            for seed in v["seeds"]:
                key = (v["id"], ln["mu"], ln["B"], seed)
                mine = by_key.get(key, [])
                c = {"variant": v["id"], "mu": ln["mu"], "B": ln["B"], "seed": seed,
                     "lo": np.nan, "hi": np.nan, "kind": "no_data", "non_monotone": False,
                     "n_runs": len(mine), "S_sampled": sorted(r["S_i"] for r in mine),
                     "end": ""}
                if not mine:
                    src = chains.get((v["start"], ln["mu"], ln["B"], seed))
                    if src is None or not src["end"]:
                        c["end"] = ""  # waiting for its source
                        c["kind"] = "waiting"
                    elif src["end"].startswith("stopped"):
                        c["end"] = f"stopped: its start chain ({v['start']}) {src['end']}"
                    else:
                        new += [{"variant": v["id"], "mu": ln["mu"], "B": ln["B"],
                                 "seed": seed, "S_i": S} for S in _start_from(src)]
                    chains[key] = c
                    continue
                first = min(r["round"] for r in mine)
                nxt, b, end = refine.chain_step(
                    [r["S_i"] for r in mine], [r["ratio"] for r in mine],
                    [r["status"] for r in mine], [r["run_id"] for r in mine], gamma,
                    tol, round_k - first, v["max_rounds"], expand=v["start"] is not None,
                    floor=floor)
                c.update(b)
                c["end"] = end
                if nxt is not None:
                    new.append({"variant": v["id"], "mu": ln["mu"], "B": ln["B"],
                                "seed": seed, "S_i": nxt})
                chains[key] = c
    return new, list(chains.values())


# --- scoring: every variant's S_c, its difference from the references, the budget -------


def split_moved(moved: dict) -> tuple[dict, dict]:
    """A variant's moved keys as (numerics, protocol) overrides."""
    return ({k: v for k, v in moved.items() if k in params.NUMERICS},
            {k: v for k, v in moved.items() if k in params.PROTOCOL})


def _accuracy_run(cfg: dict, block: dict, pt: dict, round_k: int) -> dict:
    """One planned accuracy-cost run at ``pt`` (variant, mu, B, seed, S_i): the variant's
    preset with its moved keys, on the config's protocol (with its moved protocol keys)."""
    v = next(x for x in variants(block) if x["id"] == pt["variant"])
    num, proto = split_moved(v["numerics"])
    blocks = {"preset": v["preset"], "scene": {**cfg.get("scene", {}), **block.get("scene", {})},
              "protocol": {**cfg.get("protocol", {}), **proto}, "numerics": num}
    run_cfg = {**cfg, "run": {"ranks": 1, "timeout_s": block.get("timeout_s",
                                                                 cfg["run"]["timeout_s"])}}
    sweep = {k: pt[k] for k in params.SWEEP_KEYS}
    return study.planned_run(run_cfg, "accuracy_cost", "column", sweep, blocks,
                             f"{FOLDER}/{v['id']}", variant=v["id"], part=v["part"],
                             round=round_k)


def plan_accuracy(cfg: dict, block: dict) -> list[dict]:
    """The accuracy study's round 0 (the base's start grids), with folders; ``cfg`` needs
    only scene and run. Every variant is checked here, before any run starts."""
    variants(block)
    if not 0.1 <= float(block["refine"]["tolerance"]) <= 10 or not 0 <= int(
            block["refine"]["max_rounds"]) <= 10:
        raise params.ParameterError(f"accuracy_cost.refine = {block['refine']!r}: allowed "
                                    "0.1 <= tolerance <= 10 [d], 0 <= max_rounds <= 10")
    return [_accuracy_run(cfg, block, pt, 0) for pt in start_points(block)]


def accuracy_round(cfg: dict, block: dict, runs: list[dict], results: dict[str, dict],
                   round_k: int, gamma: float) -> dict:
    """The accuracy study's state after round ``round_k`` (as refine_round's)."""
    rows = [{k: r[k] for k in ("variant", "mu", "B", "seed", "S_i", "run_id", "round")}
            | results[r["path"]] for r in runs]
    new, chains = step(block, rows, gamma, round_k)
    nxt = [_accuracy_run(cfg, block, pt, round_k + 1) for pt in new]
    return {"round": round_k, "runs": runs, "next": nxt, "chains": chains, "done": not nxt,
            "tolerance": float(block["refine"]["tolerance"]),
            "max_rounds": int(block["refine"]["max_rounds"])}


def accuracy_replay(cfg: dict, block: dict, results: dict[str, dict], gamma: float,
                    max_rounds: int = 50) -> dict:
    """The accuracy study's state from whatever runs have finished, wherever they ran:
    the rounds are replayed from the start grid, each round taking the planned runs that
    have a result (``results``: path -> ratio, status) and planning the next, until a
    round adds no finished run. The state's ``runs`` are the finished planned runs, its
    ``next`` the planned runs still missing (a chain with a missing run plans from the
    runs it has). For scoring a study under way (accuracy partial)."""
    runs = list(plan_accuracy(cfg, block))
    seen = {r["path"] for r in runs}
    missing = {r["path"]: r for r in runs if r["path"] not in results}
    for k in range(max_rounds):
        done = [r for r in runs if r["path"] in results]
        state = accuracy_round(cfg, block, done, results, k, gamma)
        # the first round that plans a missing run is the one it belongs to
        for r in state["next"]:
            if r["path"] not in results:
                missing.setdefault(r["path"], r)
        new = [r for r in state["next"] if r["path"] not in seen and r["path"] in results]
        if not new:
            break
        runs += new
        seen |= {r["path"] for r in new}
    state["next"] = list(missing.values())
    state["done"] = not missing
    return state
