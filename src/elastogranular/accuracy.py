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
import xarray as xr

from . import cf, params, presets, refine

PROTOCOL_KNOBS = ("lift_speed", "ke_rest", "t_settle_max", "settle_early_stop", "t_relax")
# Numerics knobs that change the pour: variants moving them are compared as ensembles.
GRAIN_KNOBS = tuple(k for k in params.POUR_KEYS if k in params.NUMERICS)
FOLDER = "accuracy_cost"


def variant_id(base: str, moved: dict | None = None) -> str:
    """The one place a variant becomes a string (paths, wildcards, coordinates)."""
    return base + "".join(f"+{k}_{v:g}" for k, v in sorted((moved or {}).items()))


def _check_numerics(where: str, moved: dict) -> dict:
    out = {}
    for k, v in moved.items():
        if k not in params.NUMERICS:
            raise params.ParameterError(f"{where}.{k} is not a numerics key; allowed: "
                                        f"{sorted(params.NUMERICS)}")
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


def variants(cfg: dict) -> list[dict]:
    """Every variant: id, preset, numerics (moved from the preset), part, seeds, start
    (the variant whose final brackets its chains start from; None for the base), lines
    (indices into ``lines``) and max_rounds.

    Raises ParameterError naming the key for an unknown preset or knob, a value out of
    range, or a variant listed twice."""
    base = cfg["base"]
    seeds = _seeds("accuracy_cost.seeds", cfg["seeds"])
    n_lines = len(lines(cfg))
    rounds = int(cfg["refine"]["max_rounds"])
    # chains started from another variant's bracket may first have to step out to it
    rounds_started = int(cfg["refine"].get("max_rounds_started", rounds))
    for p in [base, *cfg.get("presets", []), cfg["reference"]["preset"]]:
        presets.numerics(p)  # unknown preset -> ParameterError
    ref = cfg["reference"]
    ref_num = _check_numerics("accuracy_cost.reference.numerics", ref.get("numerics", {}))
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
    proto = _check_numerics("accuracy_cost.protocol_reference", pr)
    bad = sorted(set(proto) - set(PROTOCOL_KNOBS))
    if bad:
        raise params.ParameterError(f"accuracy_cost.protocol_reference moves {bad}: allowed "
                                    f"protocol knobs {list(PROTOCOL_KNOBS)}")
    out.append({"id": variant_id(base, proto), "preset": base, "numerics": proto,
                "part": "protocol_reference", "seeds": pr_seeds, "start": base,
                "lines": pr_lines})
    for p in cfg.get("presets", []):
        out.append({"id": p, "preset": p, "numerics": {}, "part": "numerics", "seeds": seeds,
                    "start": base})
    base_num = presets.numerics(base)
    for knob, values in (cfg.get("knobs") or {}).items():
        for v in values:
            moved = _check_numerics("accuracy_cost.knobs", {knob: v})
            if moved[knob] == base_num[knob]:
                continue  # the base itself
            out.append({"id": variant_id(base, moved), "preset": base, "numerics": moved,
                        "part": "protocol" if knob in PROTOCOL_KNOBS else "numerics",
                        "seeds": seeds, "start": base})
    for v in out:
        if v.get("lines") is None:
            v["lines"] = list(range(n_lines))
        v["max_rounds"] = rounds if v["start"] is None else rounds_started
    full = cfg.get("full_reference")
    if full:
        where = [i for i, ln in enumerate(lines(cfg))
                 if np.isclose(ln["mu"], full["mu"]) and np.isclose(ln["B"], full["B"])]
        if not where:
            raise params.ParameterError(f"accuracy_cost.full_reference (mu {full['mu']}, B "
                                        f"{full['B']}) is not one of accuracy_cost.lines")
        if not set(where) <= set(out[1]["lines"] or range(n_lines)):
            raise params.ParameterError(f"accuracy_cost.full_reference (mu {full['mu']}, B "
                                        f"{full['B']}) is not one of accuracy_cost.reference."
                                        "lines (it starts from the reference's brackets)")
        fseeds = _seeds("accuracy_cost.full_reference.seeds", full["seeds"])
        missing = sorted(set(fseeds) - set(out[1]["seeds"]))
        if missing:
            raise params.ParameterError(f"accuracy_cost.full_reference.seeds {missing} are not "
                                        "seeds of accuracy_cost.reference")
        out.append({"id": full["preset"], "preset": full["preset"], "numerics": {},
                    "part": "full_reference", "seeds": fseeds, "start": ref_id,
                    "lines": where, "max_rounds": int(full.get("max_rounds", 0))})
        presets.numerics(full["preset"])
    ids = [v["id"] for v in out]
    dup = sorted({i for i in ids if ids.count(i) > 1})
    if dup:
        raise params.ParameterError(f"accuracy_cost: variants {dup} are listed twice (the "
                                    "base, the references, presets and knobs must differ)")
    for v in out:  # paired: lifts the base's pours (the same grain numerics)
        num = presets.numerics(v["preset"], v["numerics"])
        v["paired"] = all(num[k] == base_num[k] for k in GRAIN_KNOBS)
    return out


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

Z90 = 1.645  # two-sided 90 % normal quantile (seeds needed for a target error)
TARGETS = (0.05, 0.1, 0.2)  # S_c error targets of the budget table [d]


def crossing_limits(lo, hi, kind) -> tuple[np.ndarray, np.ndarray]:
    """Per seed, the interval holding its crossing [d]: its bracket; (0, hi) when it
    collapses at every sampled spacing; (lo, inf) when it stands at every one; NaN when
    the seed has no finished run."""
    lo, hi, kind = np.asarray(lo, float), np.asarray(hi, float), np.asarray(kind)
    a = np.where(kind == "all_fall", 0.0, lo)
    b = np.where(kind == "all_stand", np.inf, hi)
    none = ~np.isin(kind, ("bracket", "all_fall", "all_stand"))
    return np.where(none, np.nan, a), np.where(none, np.nan, b)


def difference(x: tuple, r: tuple, paired: bool, n_boot: int = 400, level: float = 0.9,
               rng_seed: int = 0) -> dict:
    """S_c(X) - S_c(R) [d] from per-seed crossing limits ((lo, hi, kind) of each, as in
    crossing_limits).

    Paired (X lifted R's pours): the mean over their common seeds of each seed's
    difference; its interval is a bootstrap over those seeds with both crossings redrawn
    inside their brackets. Unpaired: the difference of the two seed means, each
    bootstrapped on its own. A censored crossing makes the difference a bound: '<' when X
    collapses at its smallest spacing or R stands at its largest (the bootstrap's upper
    quantile of the seeds' largest possible differences), '>' the other way round; both
    ways at once give no bound."""
    xa, xb = crossing_limits(*x)
    ra, rb = crossing_limits(*r)
    xk, rk = np.asarray(x[2]), np.asarray(r[2])
    out = {"value": np.nan, "lo": np.nan, "hi": np.nan, "bound": "", "bound_value": np.nan,
           "n": 0, "reason": ""}
    if paired:
        ok = np.isfinite(xa) & np.isfinite(ra)
        okx = okr = ok
    else:
        okx, okr = np.isfinite(xa), np.isfinite(ra)
    if not okx.any() or not okr.any():
        return {**out, "reason": "no seed with finished runs of both"}
    xa, xb, xk, ra, rb, rk = xa[okx], xb[okx], xk[okx], ra[okr], rb[okr], rk[okr]
    out["n"] = int(okx.sum()) if paired else int(min(okx.sum(), okr.sum()))
    upper = (xk == "all_fall").any() or (rk == "all_stand").any()  # only bounded above
    lower = (xk == "all_stand").any() or (rk == "all_fall").any()  # only bounded below
    if upper and lower:
        return {**out, "reason": "crossings censored both ways: no bound"}
    rng = np.random.default_rng(rng_seed)
    q = ((1 - level) / 2, (1 + level) / 2)
    boot = np.empty(n_boot)
    for i in range(n_boot):
        kx = rng.integers(0, len(xa), len(xa))
        kr = kx if paired else rng.integers(0, len(ra), len(ra))
        if upper:  # the largest each seed's difference can be
            boot[i] = xb[kx].mean() - ra[kr].mean()
        elif lower:
            boot[i] = xa[kx].mean() - rb[kr].mean()
        else:
            boot[i] = rng.uniform(xa[kx], xb[kx]).mean() - rng.uniform(ra[kr], rb[kr]).mean()
    if upper or lower:
        val = float(np.quantile(boot, q[1] if upper else q[0]))
        return {**out, "bound": "<" if upper else ">", "bound_value": val,
                "reason": "a crossing lies outside its chain's sampled spacings: a bound"}
    out["value"] = float(((xa + xb) / 2).mean() - ((ra + rb) / 2).mean())
    if out["n"] < 2:
        return {**out, "reason": "one seed: no interval"}
    out["lo"], out["hi"] = (float(v) for v in np.quantile(boot, q))
    return out


# score's estimate keys -> the variables of gather.fit_all they are read from
READ = {"tr": "S_c_transition_over_d", "tr_lo": "S_c_transition_lo_over_d",
        "tr_hi": "S_c_transition_hi_over_d", "tr_bv": "S_c_transition_bound_over_d",
        "tr_b": "S_c_transition_bound", "tr_r": "S_c_transition_reason",
        "A": "S_c_over_d", "A_lo": "S_c_over_d_boot_lo", "A_hi": "S_c_over_d_boot_hi",
        "A_bv": "S_c_bound_over_d", "A_b": "S_c_bound", "A_r": "fit_reason"}


def _line_ids(lns: list[dict]) -> list[str]:
    return [f"mu{ln['mu']:.3f}_B{ln['B']:.3e}" for ln in lns]


def _cost(x, primary: str, fallback: str) -> np.ndarray:
    """Per-run cost [s]: ``primary`` where recorded, else ``fallback``."""
    fb = x[fallback].values if fallback in x else np.full(x["S_i"].shape, np.nan)
    if primary not in x:
        return np.asarray(fb, float)
    return np.where(np.isfinite(x[primary].values), x[primary].values, fb)


def seeds_needed(bias_max: float, sigma: float, target: float) -> float:
    """Seeds n with bias_max + Z90 sigma / sqrt(n) <= target (at least 2); inf if the bias
    alone reaches the target, NaN if sigma is unknown."""
    if not np.isfinite(bias_max) or not np.isfinite(sigma):
        return np.nan
    room = target - bias_max
    if room <= 0:
        return np.inf
    return float(max(2, int(np.ceil((Z90 * sigma / room) ** 2))))


# the dataset's name of what a difference is against (dS_c_vs_<name>_over_d)
VS = {"numerics": "numerics_reference", "protocol": "protocol_reference", "base": "base"}


def score(cfg: dict, heights: dict, crit: dict, state: dict, n_boot: int = 400,
          level: float = 0.9) -> xr.Dataset:
    """The study's dataset from each variant's gathered heights and fitted S_c
    (gather.gather / gather.fit_all of its records, keyed by variant id) and the final
    refinement state (chain ends, rounds)."""

    vs = [v for v in variants(cfg) if v["id"] in heights]
    ids = [v["id"] for v in vs]
    lns = lines(cfg)
    lids = _line_ids(lns)
    seeds = sorted({s for v in vs for s in v["seeds"]})
    S_all = sorted({float(s) for h in heights.values() for s in h["S_i"].values})
    V, L, N, M = len(vs), len(lns), len(seeds), len(S_all)
    ratio = np.full((V, L, M, N), np.nan)
    run_steps = ratio.copy()
    core = np.full((V, L, N), np.nan)
    steps, nruns = core.copy(), np.zeros((V, L, N), int)
    blo, bhi = np.full((V, L, N), np.nan), np.full((V, L, N), np.nan)
    bkind = np.full((V, L, N), "not run", dtype=object)
    est = {k: np.full((V, L), np.nan) for k in (
        "tr", "tr_lo", "tr_hi", "tr_bv", "A", "A_lo", "A_hi", "A_bv", "sigma")}
    est_t = {k: np.full((V, L), "", dtype=object) for k in ("tr_b", "tr_r", "A_b", "A_r")}
    spent_runs, spent_pours = 0.0, {}
    for i, v in enumerate(vs):
        h, c = heights[v["id"]], crit[v["id"]]
        for j, ln in enumerate(lns):
            if not (np.isclose(h["mu"], ln["mu"]).any() and np.isclose(h["B"], ln["B"]).any()):
                continue
            hs = h.sel(mu=ln["mu"], B=ln["B"], method="nearest")
            cs = c.sel(mu=ln["mu"], B=ln["B"], method="nearest")
            for n, s in enumerate(seeds):
                if s not in hs["seed"].values:
                    continue
                x = hs.sel(seed=s)
                ran = x["status"].values != "not run"
                if not ran.any():
                    continue
                for m, S in enumerate(x["S_i"].values):
                    ratio[i, j, S_all.index(float(S)), n] = float(x["H_f_over_H_i"][m])
                    run_steps[i, j, S_all.index(float(S)), n] = float(x["steps"][m])
                # standalone cost of the seed's chain: its runs plus its own pour, in CPU
                # seconds where recorded (robust to other load), else wall x ranks
                cost = _cost(x, "cpu_seconds", "core_seconds")[ran]
                pour = _cost(x, "pour_cpu_seconds", "pour_wall_time")[ran]
                pour = pour[np.isfinite(pour)]
                core[i, j, n] = float(np.nansum(cost)) + (float(pour.max()) if len(pour) else 0.0)
                spent_runs += float(np.nansum(cost))
                if len(pour):  # a pour is shared by every paired variant: count it once
                    pk = ("paired" if v["paired"] else v["id"], ln["mu"], s)
                    spent_pours[pk] = max(spent_pours.get(pk, 0.0), float(pour.max()))
                steps[i, j, n] = float(np.nansum(x["steps"].values[ran]))
                nruns[i, j, n] = int(ran.sum())
                cb = cs.sel(seed=s)
                blo[i, j, n] = float(cb["seed_bracket_lo_over_d"])
                bhi[i, j, n] = float(cb["seed_bracket_hi_over_d"])
                bkind[i, j, n] = str(cb["seed_bracket_kind"].values)
            for key, var in READ.items():  # both estimates, as fit_all names them
                if key.endswith(("_b", "_r")):
                    est_t[key][i, j] = str(cs[var].values)
                else:
                    est[key][i, j] = float(cs[var])
            # one seed's crossing: the spread of the bracket midpoints and, inside each
            # bracket, a uniform position (width^2/12), so a coarse bracket is not no spread
            mids, width = (blo[i, j] + bhi[i, j]) / 2, bhi[i, j] - blo[i, j]
            okm = bkind[i, j] == "bracket"
            est["sigma"][i, j] = float(np.sqrt(np.var(mids[okm], ddof=1) + np.mean(
                width[okm] ** 2) / 12)) if okm.sum() > 1 else np.nan
    every = variants(cfg)  # the references' ids, whether or not they have runs yet
    base = next(v for v in vs if v["part"] == "base")
    # what each variant's S_c is measured against: the two references, and the base (a
    # knob's own effect, where no reference ran)
    refs = {"numerics": next(v["id"] for v in every if v["part"] == "reference"),
            "protocol": next(v["id"] for v in every if v["part"] == "protocol_reference"),
            "base": base["id"]}
    diff = {k: {f: np.full((V, L), np.nan) for f in ("value", "lo", "hi", "bound_value", "n")}
            for k in refs}
    diff_t = {k: {f: np.full((V, L), "", dtype=object) for f in ("bound", "reason")}
              for k in refs}
    dH = {k: np.full((V, L, M, N), np.nan) for k in refs}
    for k, rid in refs.items():
        if rid not in ids:  # a study under way: the reference has no runs yet
            for i in range(V):
                diff_t[k]["reason"][i, :] = (f"the {VS[k].replace('_', ' ')} ({rid}) has "
                                             "no runs yet")
            continue
        r = ids.index(rid)
        for i, v in enumerate(vs):
            paired = v["paired"] and vs[r]["paired"]
            for j in range(L):
                if i == r:  # the same crossings: not two unknowns drawn apart in a bracket
                    n = int(np.isfinite(crossing_limits(blo[i, j], bhi[i, j], bkind[i, j])[0]
                                        ).sum())
                    z = 0.0 if n else np.nan
                    d = {"value": z, "lo": z, "hi": z, "bound": "", "bound_value": np.nan,
                         "n": n, "reason": "itself" if n else "no seed with finished runs"}
                else:
                    d = difference((blo[i, j], bhi[i, j], bkind[i, j]),
                                   (blo[r, j], bhi[r, j], bkind[r, j]), paired, n_boot,
                                   level, rng_seed=i * 31 + j)
                for f in diff[k]:
                    diff[k][f][i, j] = d[f]
                for f in diff_t[k]:
                    diff_t[k][f][i, j] = d[f]
            if paired:
                dH[k][i] = ratio[i] - ratio[r]
    # Total S_c error of each variant against the paper-faithful numerics and protocol:
    # its own part's difference plus the base's difference in the other part (additive).
    ib = ids.index(base["id"])
    tot_lo, tot_hi = np.full((V, L), np.nan), np.full((V, L), np.nan)
    for i, v in enumerate(vs):
        own = "protocol" if v["part"] in ("protocol", "protocol_reference") else "numerics"
        other = "numerics" if own == "protocol" else "protocol"
        tot_lo[i] = diff[own]["lo"][i] + diff[other]["lo"][ib]
        tot_hi[i] = diff[own]["hi"][i] + diff[other]["hi"][ib]
    bias_max = np.fmax(np.abs(tot_lo), np.abs(tot_hi))
    runs_per_chain = float(np.mean(nruns[ib][nruns[ib] > 0])) if (nruns[ib] > 0).any() else np.nan
    per_run = np.where(nruns > 0, core / np.maximum(nruns, 1), np.nan)
    # a variant's S_c from scratch: the base's runs per chain at the variant's cost per run
    with np.errstate(invalid="ignore"):  # no run of a (variant, line) yet: NaN
        n_ok = np.isfinite(per_run).sum(axis=2)
        chain_standalone = np.where(n_ok > 0, np.nansum(per_run, axis=2) / np.maximum(
            n_ok, 1), np.nan) * runs_per_chain
    need = np.full((V, L, len(TARGETS)), np.nan)
    for i in range(V):
        for j in range(L):
            for t, target in enumerate(TARGETS):
                need[i, j, t] = seeds_needed(bias_max[i, j], est["sigma"][i, j], target)
    hours = need * chain_standalone[:, :, None] / 3600

    def v_(x, units, long):
        return (("variant", "line"), x, {"units": units, "long_name": long})

    ds = xr.Dataset({
        "H_f_over_H_i": (("variant", "line", "S_i", "seed"), ratio, {
            "units": "1", "long_name": "final over initial height (NaN: not run)"}),
        **{f"dH_f_over_H_i_vs_{VS[k]}": (("variant", "line", "S_i", "seed"), dH[k], {
            "units": "1", "long_name": f"H_f/H_i minus the {VS[k].replace('_', ' ')}'s on the "
            "same pour and spacing (paired variants only)"}) for k in refs},
        "run_steps": (("variant", "line", "S_i", "seed"), run_steps, {
            "units": "1", "long_name": "timesteps of the run (NaN: not run)"}),
        "seed_bracket_lo_over_d": (("variant", "line", "seed"), blo, {
            "units": "1", "long_name": "the seed's largest standing spacing / d"}),
        "seed_bracket_hi_over_d": (("variant", "line", "seed"), bhi, {
            "units": "1", "long_name": "the seed's smallest collapsed spacing / d"}),
        "seed_bracket_kind": (("variant", "line", "seed"), bkind.astype(str), {
            "long_name": "bracket | all_stand | all_fall | not run"}),
        "core_seconds": (("variant", "line", "seed"), core, {
            "units": "s", "long_name": "cost of the seed's chain: its runs and its pour (CPU "
            "seconds where recorded, else wall x ranks)"}),
        "steps": (("variant", "line", "seed"), steps, {
            "units": "1", "long_name": "timesteps of the seed's chain runs"}),
        "n_runs": (("variant", "line", "seed"), nruns, {
            "units": "1", "long_name": "runs of the seed's chain"}),
        **{f"S_c_{name}{sfx}": v_(est[f"{k}{key}"] if kind == "f" else est_t[
            f"{k}{key}"].astype(str), units, text)
           for k, name, what in (("tr", "transition", "transition S_c / d (mean of the "
                                  "seeds' bracket midpoints)"),
                                 ("A", "appendix_A", "Appendix-A S_c / d (NaN outside the "
                                  "sampled spacings)"))
           for sfx, key, kind, units, text in (
               ("_over_d", "", "f", "1", what),
               ("_lo_over_d", "_lo", "f", "1", f"{level:.0%} interval, lower end"),
               ("_hi_over_d", "_hi", "f", "1", f"{level:.0%} interval, upper end"),
               ("_bound", "_b", "t", "", "'<' or '>': only bounded"),
               ("_bound_over_d", "_bv", "f", "1", "the bound / d"),
               ("_reason", "_r", "t", "", "why NaN or no interval"))},
        "seed_sd_over_d": v_(est["sigma"], "1", "sd of one seed's S_c: the spread of the "
                             "bracket midpoints with each crossing uniform in its bracket"),
        **{f"dS_c_vs_{VS[k]}_over_d": v_(diff[k]["value"], "1",
           f"S_c minus the {VS[k].replace('_', ' ')}'s ({refs[k]}) / d (paired where both "
           "lift the same pours)") for k in refs},
        **{f"dS_c_vs_{VS[k]}_{e}_over_d": v_(diff[k][e], "1", f"{level:.0%} "
           f"interval of that difference, {e} end") for k in refs for e in ("lo", "hi")},
        **{f"dS_c_vs_{VS[k]}_bound": v_(diff_t[k]["bound"].astype(str), "",
           "'<' or '>': the difference is only bounded") for k in refs},
        **{f"dS_c_vs_{VS[k]}_bound_over_d": v_(diff[k]["bound_value"], "1",
           "the bound / d") for k in refs},
        **{f"dS_c_vs_{VS[k]}_reason": v_(diff_t[k]["reason"].astype(str), "",
           "why NaN") for k in refs},
        "bias_lo_over_d": v_(tot_lo, "1", "total S_c error against the paper-faithful "
                             "numerics and protocol, lower end (own part + the base's other "
                             "part)"),
        "bias_hi_over_d": v_(tot_hi, "1", "total S_c error, upper end"),
        "core_seconds_per_chain": v_(chain_standalone, "s", "core-seconds of one seed's S_c "
                                     "from scratch: the base's runs per chain at this "
                                     "variant's cost per run (pour included)"),
        "seeds_needed": (("variant", "line", "target"), need, {
            "units": "1", "long_name": "seeds for |S_c error| <= target at 90 % (bias upper "
            "end + 1.645 sd/sqrt(n)); inf: the bias alone exceeds it"}),
        "core_hours_needed": (("variant", "line", "target"), hours, {
            "units": "h", "long_name": "core-hours for that many seeds"}),
    }, coords={
        "variant": ids, "line": lids, "seed": seeds,
        "S_i": ("S_i", S_all, {"units": "1", "long_name": cf.S_I_LONG_NAME}),
        "target": ("target", list(TARGETS), {"units": "1",
                                             "long_name": "S_c error target / d"}),
        "mu": ("line", [ln["mu"] for ln in lns], {"units": "1", "long_name": "mu_s"}),
        "B": ("line", [ln["B"] for ln in lns], {"units": "J", "long_name": "bending B"}),
        "part": ("variant", [v["part"] for v in vs]),
        "preset": ("variant", [v["preset"] for v in vs]),
        "moved": ("variant", [", ".join(f"{k}={x:g}" for k, x in v["numerics"].items())
                              for v in vs], {"long_name": "numerics moved from the preset"}),
        "paired": ("variant", np.array([v["paired"] for v in vs], np.int8),
                   {"long_name": "1: lifts the base's pours (paired differences)"}),
    })
    ends = np.full((V, L, N), "", dtype=object)
    for c in state["chains"]:
        if c["variant"] in ids:
            j = next((j for j, ln in enumerate(lns) if np.isclose(ln["mu"], c["mu"])
                      and np.isclose(ln["B"], c["B"])), None)
            if j is not None and c["seed"] in seeds:
                ends[ids.index(c["variant"]), j, seeds.index(c["seed"])] = (
                    c["end"] or ("waiting for its start chain" if c["kind"] == "waiting"
                                 else "open"))
    ds["chain_end"] = (("variant", "line", "seed"), ends.astype(str), {
        "long_name": "how the seed's chain ended ('open': still refining)"})
    ds.attrs["n_chains_open"] = int(np.isin(ends, ("open", "waiting for its start chain")).sum())
    ds.attrs.update({"numerics_reference": refs["numerics"],
                     "protocol_reference": refs["protocol"], "base": base["id"],
                     "level": level, "n_boot": n_boot,
                     "base_runs_per_chain": runs_per_chain,
                     "cpu_hours_spent": (spent_runs + sum(spent_pours.values())) / 3600,
                     "refine_rounds_run": int(state["round"]),
                     "refine_tolerance_d": float(state["tolerance"])})
    ds.attrs.update(early_stop(ds))
    return ds


def early_stop(ds) -> dict:
    """Steps saved by the early stop after the lift on the base's standing columns (the
    base vs base+settle_early_stop_0 on the same pours and spacings), and the largest
    relative change of H_f it makes there."""
    never = variant_id(ds.attrs["base"], {"settle_early_stop": False})
    if never not in ds["variant"].values:
        return {}
    b, n = ds.sel(variant=ds.attrs["base"]), ds.sel(variant=never)
    hb, hn = b["H_f_over_H_i"].values, n["H_f_over_H_i"].values
    stand = np.isfinite(hb) & np.isfinite(hn) & (hn >= 0.9)
    if not stand.any():
        return {}
    sb, sn = b["run_steps"].values[stand], n["run_steps"].values[stand]
    return {"early_stop_step_saving_min": float(np.min(1 - sb / sn)),
            "early_stop_step_saving_mean": float(np.mean(1 - sb / sn)),
            "early_stop_max_rel_dH_f": float(np.max(np.abs(hb[stand] / hn[stand] - 1))),
            "early_stop_n_standing": int(stand.sum())}


def _num(x: float, fmt: str = ".2f") -> str:
    return "—" if not np.isfinite(x) else format(x, fmt)


def _estimate(value, lo, hi, bound, bound_value) -> str:
    if bound:
        return f"{bound} {_num(bound_value)}"
    if not np.isfinite(value):
        return "—"
    return f"{value:.2f} [{_num(lo)}, {_num(hi)}]" if np.isfinite(lo) else f"{value:.2f}"


def _signed(value, lo, hi, bound, bound_value) -> str:
    if bound:
        return f"{bound} {bound_value:+.2f}"
    if not np.isfinite(value):
        return "—"
    return (f"{value:+.2f} [{lo:+.2f}, {hi:+.2f}]" if np.isfinite(lo) else f"{value:+.2f}")


def table_markdown(ds) -> str:
    """The tables of docs/numerics_and_cost.md: every variant's S_c and its difference
    from its reference per line; then the budget (seeds and core-hours to know S_c within
    each target)."""
    ref = ds.attrs["numerics_reference"]
    head = ("| variant | part | paired | line | S_c/d transition [90 %] | S_c/d Appendix A | "
            "ΔS_c/d vs its reference [90 %] | ΔS_c/d vs the base [90 %] | "
            "core-min per seed's S_c | times cheaper |")
    out = [head, "|" + "---|" * 10]
    for v in ds["variant"].values:
        x = ds.sel(variant=v)
        part = str(x["part"].values)
        k = "protocol" if part in ("protocol", "protocol_reference") else "numerics"
        for ln in ds["line"].values:
            y = x.sel(line=ln)
            if int((y["n_runs"] > 0).sum()) == 0:
                continue
            tr = _estimate(*(float(y[f"S_c_transition{s}"]) for s in ("_over_d", "_lo_over_d",
                           "_hi_over_d")), str(y["S_c_transition_bound"].values),
                           float(y["S_c_transition_bound_over_d"]))
            ap = _estimate(*(float(y[f"S_c_appendix_A{s}"]) for s in ("_over_d", "_lo_over_d",
                           "_hi_over_d")), str(y["S_c_appendix_A_bound"].values),
                           float(y["S_c_appendix_A_bound_over_d"]))
            dd, db = ("(itself)" if v == ds.attrs[against] else _signed(
                *(float(y[f"dS_c_vs_{against}{s}"]) for s in ("_over_d", "_lo_over_d",
                                                             "_hi_over_d")),
                str(y[f"dS_c_vs_{against}_bound"].values),
                float(y[f"dS_c_vs_{against}_bound_over_d"])) for against in (
                    f"{k}_reference", "base"))
            c = float(y["core_seconds_per_chain"])
            cr = (float(ds.sel(variant=ref, line=ln)["core_seconds_per_chain"]) / c
                  if ref in ds["variant"].values else np.nan)
            out.append(f"| `{v}` | {part} | {'yes' if int(x['paired']) else 'no'} | "
                       f"μ = {float(y['mu']):g} | {tr} | {ap} | {dd} | {db} | "
                       f"{_num(c / 60, '.1f')} | "
                       f"{_num(cr, '.1f')}× |")
    tg = ds["target"].values
    out += ["", "| variant | line | total S_c error [90 %] (own part + the base's other) | "
            "seed sd of S_c/d | " + " | ".join(f"±{t:g} d: seeds, core-h" for t in tg) + " |",
            "|" + "---|" * (4 + len(tg))]
    for v in ds["variant"].values:
        for ln in ds["line"].values:
            y = ds.sel(variant=v, line=ln)
            if not np.isfinite(float(y["core_seconds_per_chain"])):
                continue
            lo, hi = float(y["bias_lo_over_d"]), float(y["bias_hi_over_d"])
            cells = []
            for t in tg:
                n, hcore = float(y["seeds_needed"].sel(target=t)), float(
                    y["core_hours_needed"].sel(target=t))
                cells.append("bias too large" if np.isinf(n) else "—" if not np.isfinite(n)
                             else f"{int(n)}, {hcore:.1f}")
            out.append(f"| `{v}` | μ = {float(y['mu']):g} | "
                       + (f"[{lo:+.2f}, {hi:+.2f}]" if np.isfinite(lo) else "—")
                       + f" | {_num(float(y['seed_sd_over_d']))} | " + " | ".join(cells) + " |")
    notes = []
    if ds.attrs.get("partial"):
        notes.append(f"**Partial: the study is still under way** ({ds.attrs['n_chains_open']} "
                     f"chains open after round {ds.attrs['refine_rounds_run']}; "
                     f"{ds.attrs.get('n_runs_collected', '?')} runs collected). An open "
                     "chain's bracket is wider than the tolerance, and a variant whose "
                     "chains have not started is missing.")
    notes += [f"Numerics reference `{ref}`; protocol reference "
             f"`{ds.attrs['protocol_reference']}`; base `{ds.attrs['base']}`. Runs per seed's "
             f"chain of the base: {ds.attrs['base_runs_per_chain']:.1f} (a variant's cost "
             "per S_c is that many of its runs and its pour). Refinement rounds run: "
             f"{ds.attrs['refine_rounds_run']}; tolerance {ds.attrs['refine_tolerance_d']:g} d."
             + (f" CPU spent on the runs scored here, each pour once: "
                f"{ds.attrs['cpu_hours_spent']:.1f} core-hours."
                if "cpu_hours_spent" in ds.attrs else "")]
    if "early_stop_step_saving_min" in ds.attrs:
        notes.append(f"Early stop after the lift on {ds.attrs['early_stop_n_standing']} "
                     f"standing columns: {100 * ds.attrs['early_stop_step_saving_min']:.0f}–"
                     f"{100 * ds.attrs['early_stop_step_saving_mean']:.0f} % (min–mean) of "
                     f"the steps saved, H_f changed by at most "
                     f"{100 * ds.attrs['early_stop_max_rel_dH_f']:.2f} %.")
    return "\n".join(out) + "\n\n" + "\n".join(notes) + "\n"


MARK = "accuracy-cost-table"


def splice(text: str, table: str, mark: str = MARK) -> str:
    """Replace what lies between the start and end markers of ``mark`` in ``text``."""
    start, end = f"<!-- {mark}:start", f"<!-- {mark}:end -->"
    a, b = text.find(start), text.find(end)
    if a < 0 or b < a:
        raise ValueError(f"markers '{start} ... -->' and '{end}' not found in order")
    a = text.index("-->", a) + 3
    return text[:a] + "\n" + table + text[b:]
