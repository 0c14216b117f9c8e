"""The accuracy-cost study scored: each variant's S_c against its reference, paired on the
same pours, and the error budget (seeds and core-hours to know S_c within a target).
Pure functions; the variants and their chains are in accuracy, the tables in
accuracy_table."""

from __future__ import annotations

import numpy as np
import xarray as xr

from . import accuracy, cf, differences

TARGETS = (0.05, 0.1, 0.2)  # S_c error targets of the budget table [d]


# score's estimate keys -> the variables of estimates.fit_all they are read from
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


def _runs(vs: list, lns: list, seeds: list, S_all: list, heights: dict, crit: dict) -> dict:
    """Per (variant, line[, spacing], seed): the runs' heights, steps and cost, each seed's
    bracket, and both S_c estimates per (variant, line) as fit_all gave them."""
    V, L, N, M = len(vs), len(lns), len(seeds), len(S_all)
    o = {"ratio": np.full((V, L, M, N), np.nan), "run_steps": np.full((V, L, M, N), np.nan),
         "core": np.full((V, L, N), np.nan), "steps": np.full((V, L, N), np.nan),
         "nruns": np.zeros((V, L, N), int), "blo": np.full((V, L, N), np.nan),
         "bhi": np.full((V, L, N), np.nan), "bkind": np.full((V, L, N), "not run", dtype=object),
         "est": {k: np.full((V, L), np.nan) for k in (
             "tr", "tr_lo", "tr_hi", "tr_bv", "A", "A_lo", "A_hi", "A_bv", "sigma")},
         "est_t": {k: np.full((V, L), "", dtype=object) for k in ("tr_b", "tr_r", "A_b", "A_r")},
         "spent_runs": 0.0, "spent_pours": {}}
    for i, v in enumerate(vs):
        h, c = heights[v["id"]], crit[v["id"]]
        for j, ln in enumerate(lns):
            if not (np.isclose(h["mu"], ln["mu"]).any() and np.isclose(h["B"], ln["B"]).any()):
                continue
            hs = h.sel(mu=ln["mu"], B=ln["B"], method="nearest")
            cs = c.sel(mu=ln["mu"], B=ln["B"], method="nearest")
            for n, s in enumerate(seeds):
                if s in hs["seed"].values:
                    _seed_into(o, (i, j, n), hs.sel(seed=s), cs.sel(seed=s), S_all,
                               ("paired" if v["paired"] else v["id"], ln["mu"], s))
            _line_into(o, (i, j), cs)
    return o


def _seed_into(o: dict, ijn: tuple, x, cb, S_all: list, pour_key: tuple) -> None:
    """One seed's chain of one (variant, line): its runs' heights and steps, its cost and
    its bracket."""
    i, j, n = ijn
    ran = x["status"].values != "not run"
    if not ran.any():
        return
    for m, S in enumerate(x["S_i"].values):
        o["ratio"][i, j, S_all.index(float(S)), n] = float(x["H_f_over_H_i"][m])
        o["run_steps"][i, j, S_all.index(float(S)), n] = float(x["steps"][m])
    # standalone cost of the seed's chain: its runs plus its own pour, in CPU seconds where
    # recorded (robust to other load), else wall x ranks
    cost = _cost(x, "cpu_seconds", "core_seconds")[ran]
    pour = _cost(x, "pour_cpu_seconds", "pour_wall_time")[ran]
    pour = pour[np.isfinite(pour)]
    o["core"][ijn] = float(np.nansum(cost)) + (float(pour.max()) if len(pour) else 0.0)
    o["spent_runs"] += float(np.nansum(cost))
    if len(pour):  # a pour is shared by every paired variant: count it once
        o["spent_pours"][pour_key] = max(o["spent_pours"].get(pour_key, 0.0),
                                         float(pour.max()))
    o["steps"][ijn] = float(np.nansum(x["steps"].values[ran]))
    o["nruns"][ijn] = int(ran.sum())
    o["blo"][ijn] = float(cb["seed_bracket_lo_over_d"])
    o["bhi"][ijn] = float(cb["seed_bracket_hi_over_d"])
    o["bkind"][ijn] = str(cb["seed_bracket_kind"].values)


def _line_into(o: dict, ij: tuple, cs) -> None:
    """A (variant, line)'s two S_c estimates and one seed's spread."""
    for key, var in READ.items():  # both estimates, as fit_all names them
        if key.endswith(("_b", "_r")):
            o["est_t"][key][ij] = str(cs[var].values)
        else:
            o["est"][key][ij] = float(cs[var])
    # one seed's crossing: the spread of the bracket midpoints and, inside each bracket, a
    # uniform position (width^2/12), so a coarse bracket is not no spread
    mids, width = (o["blo"][ij] + o["bhi"][ij]) / 2, o["bhi"][ij] - o["blo"][ij]
    okm = o["bkind"][ij] == "bracket"
    o["est"]["sigma"][ij] = float(np.sqrt(np.var(mids[okm], ddof=1) + np.mean(
        width[okm] ** 2) / 12)) if okm.sum() > 1 else np.nan


def _references(cfg: dict, vs: list) -> dict:
    """What each variant's S_c is measured against: the two references, and the base (a
    knob's own effect, where no reference ran)."""
    every = accuracy.variants(cfg)  # the references' ids, whether or not they have runs yet
    return {"numerics": next(v["id"] for v in every if v["part"] == "reference"),
            "protocol": next(v["id"] for v in every if v["part"] == "protocol_reference"),
            "base": next(v for v in vs if v["part"] == "base")["id"]}


def _differences(vs: list, refs: dict, o: dict, n_boot: int, level: float) -> tuple:
    """(diff, diff_t, dH): each variant's S_c minus each reference's per line, and its
    paired H_f/H_i differences."""
    ids = [v["id"] for v in vs]
    V, L = o["blo"].shape[:2]
    blo, bhi, bkind = o["blo"], o["bhi"], o["bkind"]
    diff = {k: {f: np.full((V, L), np.nan) for f in ("value", "lo", "hi", "bound_value", "n")}
            for k in refs}
    diff_t = {k: {f: np.full((V, L), "", dtype=object) for f in ("bound", "reason")}
              for k in refs}
    dH = {k: np.full(o["ratio"].shape, np.nan) for k in refs}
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
                    lim = differences.crossing_limits(blo[i, j], bhi[i, j], bkind[i, j])
                    n = int(np.isfinite(lim[0]).sum())
                    z = 0.0 if n else np.nan
                    d = {"value": z, "lo": z, "hi": z, "bound": "", "bound_value": np.nan,
                         "n": n, "reason": "itself" if n else "no seed with finished runs"}
                else:
                    d = differences.difference((blo[i, j], bhi[i, j], bkind[i, j]),
                                               (blo[r, j], bhi[r, j], bkind[r, j]), paired,
                                               n_boot, level, rng_seed=i * 31 + j)
                for f in diff[k]:
                    diff[k][f][i, j] = d[f]
                for f in diff_t[k]:
                    diff_t[k][f][i, j] = d[f]
            if paired:
                dH[k][i] = o["ratio"][i] - o["ratio"][r]
    return diff, diff_t, dH


def _budget(vs: list, base_id: str, diff: dict, o: dict) -> dict:
    """Each variant's total S_c error against the paper-faithful numerics and protocol
    (its own part's difference plus the base's in the other part, additive), and the
    seeds and core-hours to know its S_c within each target."""
    ids = [v["id"] for v in vs]
    V, L = o["blo"].shape[:2]
    ib = ids.index(base_id)
    tot_lo, tot_hi = np.full((V, L), np.nan), np.full((V, L), np.nan)
    for i, v in enumerate(vs):
        own = "protocol" if v["part"] in ("protocol", "protocol_reference") else "numerics"
        other = "numerics" if own == "protocol" else "protocol"
        tot_lo[i] = diff[own]["lo"][i] + diff[other]["lo"][ib]
        tot_hi[i] = diff[own]["hi"][i] + diff[other]["hi"][ib]
    bias_max = np.fmax(np.abs(tot_lo), np.abs(tot_hi))
    nruns, core = o["nruns"], o["core"]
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
                need[i, j, t] = seeds_needed(bias_max[i, j], o["est"]["sigma"][i, j], target)
    return {"tot_lo": tot_lo, "tot_hi": tot_hi, "runs_per_chain": runs_per_chain,
            "chain_standalone": chain_standalone, "need": need,
            "hours": need * chain_standalone[:, :, None] / 3600}


def _vl(x, units, long):
    return (("variant", "line"), x, {"units": units, "long_name": long})


def _run_vars(o: dict, dH: dict) -> dict:
    """The runs' variables: per spacing and seed, and per seed's chain."""
    vlsn, vln = ("variant", "line", "S_i", "seed"), ("variant", "line", "seed")
    return {
        "H_f_over_H_i": (vlsn, o["ratio"], {
            "units": "1", "long_name": "final over initial height (NaN: not run)"}),
        **{f"dH_f_over_H_i_vs_{VS[k]}": (vlsn, dH[k], {
            "units": "1", "long_name": f"H_f/H_i minus the {VS[k].replace('_', ' ')}'s on the "
            "same pour and spacing (paired variants only)"}) for k in dH},
        "run_steps": (vlsn, o["run_steps"], {
            "units": "1", "long_name": "timesteps of the run (NaN: not run)"}),
        "seed_bracket_lo_over_d": (vln, o["blo"], {
            "units": "1", "long_name": "the seed's largest standing spacing / d"}),
        "seed_bracket_hi_over_d": (vln, o["bhi"], {
            "units": "1", "long_name": "the seed's smallest collapsed spacing / d"}),
        "seed_bracket_kind": (vln, o["bkind"].astype(str), {
            "long_name": "bracket | all_stand | all_fall | not run"}),
        "core_seconds": (vln, o["core"], {
            "units": "s", "long_name": "cost of the seed's chain: its runs and its pour (CPU "
            "seconds where recorded, else wall x ranks)"}),
        "steps": (vln, o["steps"], {
            "units": "1", "long_name": "timesteps of the seed's chain runs"}),
        "n_runs": (vln, o["nruns"], {
            "units": "1", "long_name": "runs of the seed's chain"}),
    }


def _estimate_vars(o: dict, level: float) -> dict:
    """Both S_c estimates of each (variant, line), with their intervals and bounds."""
    est, est_t = o["est"], o["est_t"]
    return {
        **{f"S_c_{name}{sfx}": _vl(est[f"{k}{key}"] if kind == "f" else est_t[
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
        "seed_sd_over_d": _vl(est["sigma"], "1", "sd of one seed's S_c: the spread of the "
                              "bracket midpoints with each crossing uniform in its bracket"),
    }


def _difference_vars(refs: dict, diff: dict, diff_t: dict, level: float) -> dict:
    """Each variant's S_c difference from each reference, with its interval or bound."""
    return {
        **{f"dS_c_vs_{VS[k]}_over_d": _vl(diff[k]["value"], "1",
           f"S_c minus the {VS[k].replace('_', ' ')}'s ({refs[k]}) / d (paired where both "
           "lift the same pours)") for k in refs},
        **{f"dS_c_vs_{VS[k]}_{e}_over_d": _vl(diff[k][e], "1", f"{level:.0%} "
           f"interval of that difference, {e} end") for k in refs for e in ("lo", "hi")},
        **{f"dS_c_vs_{VS[k]}_bound": _vl(diff_t[k]["bound"].astype(str), "",
           "'<' or '>': the difference is only bounded") for k in refs},
        **{f"dS_c_vs_{VS[k]}_bound_over_d": _vl(diff[k]["bound_value"], "1",
           "the bound / d") for k in refs},
        **{f"dS_c_vs_{VS[k]}_reason": _vl(diff_t[k]["reason"].astype(str), "",
           "why NaN") for k in refs},
    }


def _budget_vars(b: dict) -> dict:
    return {
        "bias_lo_over_d": _vl(b["tot_lo"], "1", "total S_c error against the paper-faithful "
                              "numerics and protocol, lower end (own part + the base's other "
                              "part)"),
        "bias_hi_over_d": _vl(b["tot_hi"], "1", "total S_c error, upper end"),
        "core_seconds_per_chain": _vl(b["chain_standalone"], "s", "core-seconds of one seed's "
                                      "S_c from scratch: the base's runs per chain at this "
                                      "variant's cost per run (pour included)"),
        "seeds_needed": (("variant", "line", "target"), b["need"], {
            "units": "1", "long_name": "seeds for |S_c error| <= target at 90 % (bias upper "
            "end + 1.645 sd/sqrt(n)); inf: the bias alone exceeds it"}),
        "core_hours_needed": (("variant", "line", "target"), b["hours"], {
            "units": "h", "long_name": "core-hours for that many seeds"}),
    }


def _coords(vs: list, lns: list, seeds: list, S_all: list) -> dict:
    return {
        "variant": [v["id"] for v in vs], "line": _line_ids(lns), "seed": seeds,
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
    }


def _chain_ends(state: dict, ids: list, lns: list, seeds: list) -> np.ndarray:
    """How each (variant, line, seed) chain ended ('open': still refining)."""
    ends = np.full((len(ids), len(lns), len(seeds)), "", dtype=object)
    for c in state["chains"]:
        if c["variant"] in ids:
            j = next((j for j, ln in enumerate(lns) if np.isclose(ln["mu"], c["mu"])
                      and np.isclose(ln["B"], c["B"])), None)
            if j is not None and c["seed"] in seeds:
                ends[ids.index(c["variant"]), j, seeds.index(c["seed"])] = (
                    c["end"] or ("waiting for its start chain" if c["kind"] == "waiting"
                                 else "open"))
    return ends


def score(cfg: dict, heights: dict, crit: dict, state: dict, n_boot: int = 400,
          level: float = 0.9) -> xr.Dataset:
    """The study's dataset from each variant's gathered heights and fitted S_c
    (gather.gather / estimates.fit_all of its records, keyed by variant id) and the final
    refinement state (chain ends, rounds)."""
    vs = [v for v in accuracy.variants(cfg) if v["id"] in heights]
    ids = [v["id"] for v in vs]
    lns = accuracy.lines(cfg)
    seeds = sorted({s for v in vs for s in v["seeds"]})
    S_all = sorted({float(s) for h in heights.values() for s in h["S_i"].values})
    o = _runs(vs, lns, seeds, S_all, heights, crit)
    refs = _references(cfg, vs)
    diff, diff_t, dH = _differences(vs, refs, o, n_boot, level)
    b = _budget(vs, refs["base"], diff, o)
    ds = xr.Dataset({**_run_vars(o, dH), **_estimate_vars(o, level),
                     **_difference_vars(refs, diff, diff_t, level), **_budget_vars(b)},
                    coords=_coords(vs, lns, seeds, S_all))
    ends = _chain_ends(state, ids, lns, seeds)
    ds["chain_end"] = (("variant", "line", "seed"), ends.astype(str), {
        "long_name": "how the seed's chain ended ('open': still refining)"})
    ds.attrs["n_chains_open"] = int(np.isin(ends, ("open", "waiting for its start chain")).sum())
    ds.attrs.update({"numerics_reference": refs["numerics"],
                     "protocol_reference": refs["protocol"], "base": refs["base"],
                     "level": level, "n_boot": n_boot,
                     "base_runs_per_chain": b["runs_per_chain"],
                     "cpu_hours_spent": (o["spent_runs"] + sum(o["spent_pours"].values()))
                     / 3600,
                     "refine_rounds_run": int(state["round"]),
                     "refine_tolerance_d": float(state["tolerance"])})
    ds.attrs.update(early_stop(ds))
    return ds


def early_stop(ds) -> dict:
    """Steps saved by the early stop after the lift on the base's standing columns (the
    base vs base+settle_early_stop_0 on the same pours and spacings), and the largest
    relative change of H_f it makes there."""
    never = accuracy.variant_id(ds.attrs["base"], {"settle_early_stop": False})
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


Z90 = 1.645  # two-sided 90 % normal quantile (seeds needed for a target error)
