"""Adaptive refinement of the loop spacing, and the transition estimate of S_c. Pure.

A chain is one (mu, B, seed): the spacings its columns were run at and how each ended.
Its bracket is where that packing switches from standing (H_f/H_i >= gamma) to collapsed:
the two neighbouring sampled spacings between which a step (stand below, collapse above)
contradicts the data least, contradictions weighted by their distance from gamma (see
``bracket``). A seed with any point on the wrong side of its switch is non-monotone
(packing noise near S_c, or a standing column that settled to just under gamma); it is
flagged. A seed whose switch lies below its smallest spacing is censored below
(S_c < S_min), one whose switch lies above its largest censored above (S_c > S_max):
bounds, never values.

``step`` plans one bisection round: each chain whose bracket is wider than the tolerance
gets its midpoint; a chain ends (with its reason) once converged, censored, out of
rounds, or when one of its runs failed (the run's status is named). Every round halves
each open bracket, so a chain ends after at most log2(width/tolerance) rounds.

With a ``staircase`` (refine.design: staircase), only each line's pilot seeds bisect
from the start grid; once they have all ended, the line's other seeds start at the
pilot's censored-MLE S_c (``pilot_estimate``) and step out and bisect to the step
(``stair``), each chain counting its own runs against ``max_steps``.

``transition`` is the ensemble estimate: S_c as the mean over seeds of each seed's
crossing, the crossing of a seed drawn uniformly inside its bracket; its interval is a
seed bootstrap (seeds resampled with replacement, each crossing redrawn in its bracket),
so it carries both the packing noise and the bracket's resolution. A mean of per-seed
crossings is used rather than a fitted probability of standing because the chains
bracket each packing's own switch directly (paired spacings on one pour); a logistic
fit would need many spacings per seed near S_c to constrain its width.
"""

from __future__ import annotations

import numpy as np

KINDS = ("bracket", "all_stand", "all_fall", "no_data")


def bracket(S, ratio, gamma: float = 0.9) -> dict:
    """One seed's switch from standing to collapsed (see the module docstring).

    ``S`` spacings [d] and ``ratio`` H_f/H_i (NaN: not run or failed, ignored). The switch
    is the step function (stand below, collapse above) that the data contradict least: of
    every threshold between neighbouring sampled spacings (or below all, or above all),
    the one whose contradicting points lie closest to gamma in total, sum |ratio - gamma|
    (the lowest such threshold on a tie). A column that settled to just under gamma at a
    small spacing, or one that barely stood at a large one, thus does not move the switch.
    Returns lo, hi (the sampled spacings either side; NaN where censored), kind (KINDS)
    and non_monotone (some point contradicts the chosen switch)."""
    S, ratio = np.asarray(S, float), np.asarray(ratio, float)
    ok = np.isfinite(S) & np.isfinite(ratio)
    order = np.argsort(S[ok], kind="stable")
    S, ratio = S[ok][order], ratio[ok][order]
    out = {"lo": np.nan, "hi": np.nan, "kind": "no_data", "non_monotone": False}
    n = len(S)
    if n == 0:
        return out
    stand = ratio >= gamma
    # every contradiction costs something: a point exactly at gamma (a plateau's own
    # order statistic, when gamma is read from it) is not free to contradict
    margin = np.abs(ratio - gamma) + 1e-9
    # cost[k]: threshold between S[k-1] and S[k]; points below it should stand, above fall
    fall_below = np.concatenate([[0.0], np.cumsum(np.where(~stand, margin, 0.0))])
    stand_above = np.concatenate([np.cumsum(np.where(stand, margin, 0.0)[::-1])[::-1], [0.0]])
    cost = fall_below + stand_above
    k = int(np.argmin(cost))
    out["non_monotone"] = bool(cost[k] > 0)
    if k == 0:
        return {**out, "hi": float(S[0]), "kind": "all_fall"}
    if k == n:
        return {**out, "lo": float(S[-1]), "kind": "all_stand"}
    return {**out, "lo": float(S[k - 1]), "hi": float(S[k]), "kind": "bracket"}


def _chain_end(b: dict, tolerance: float, failed: str) -> str:
    if failed:
        return f"stopped: {failed}"
    if b["kind"] == "no_data":
        return "stopped: no run of this seed finished"
    if b["kind"] == "all_stand":
        return f"bound: stands at every sampled spacing (S_c > {b['lo']:g} d)"
    if b["kind"] == "all_fall":
        return f"bound: collapses at the smallest sampled spacing (S_c < {b['hi']:g} d)"
    width = b["hi"] - b["lo"]
    if width <= tolerance + 1e-9:
        return f"converged: bracket {b['lo']:g}-{b['hi']:g} d"
    return ""


def chain_step(S, ratio, status, run_ids, gamma: float, tolerance: float, rounds_used: int,
               max_rounds: int, expand: bool = False, floor: float = 0.0
               ) -> tuple[float | None, dict, str]:
    """One chain's next spacing: (S_i of its next run or None, its bracket, its end).

    A chain that is censored ends as a bound, unless ``expand``: then it steps out past
    its sampled range by that range's width (doubling it; down to ``floor`` [d]), so that a
    chain started from another variant's bracket finds its own switch. ``rounds_used``:
    rounds this chain has already had after its first runs."""
    S = np.asarray(S, float)
    bad = [i for i, st in enumerate(status) if st != "ok"]
    failed = f"run {run_ids[bad[0]]} {status[bad[0]]}" if bad else ""
    b = bracket(S, [r if st == "ok" else np.nan for r, st in zip(ratio, status, strict=True)],
                gamma)
    end = _chain_end(b, tolerance, failed)
    if expand and not failed and b["kind"] in ("all_stand", "all_fall"):
        width = max(float(S.max() - S.min()), tolerance)
        nxt = round(float(S.max()) + width if b["kind"] == "all_stand"
                    else max(float(S.min()) - width, floor), 3)
        if b["kind"] == "all_fall" and float(S.min()) <= floor + 5e-4:
            return None, b, end + f" (floor {floor:g} d)"
        end = ""
    elif end:
        return None, b, end
    else:
        nxt = round((b["lo"] + b["hi"]) / 2, 3)
    if rounds_used >= max_rounds:
        return None, b, (f"max_rounds ({max_rounds}) reached: " + (
            f"bracket {b['lo']:g}-{b['hi']:g} d" if b["kind"] == "bracket"
            else _chain_end(b, tolerance, "")))
    if any(abs(x - nxt) < 5e-4 for x in S):
        return None, b, f"converged: bracket {b['lo']:g}-{b['hi']:g} d at the id precision"
    return nxt, b, ""


def step(rows: list[dict], gamma: float, tolerance: float, round_k: int, max_rounds: int,
         staircase: dict | None = None) -> tuple[list[dict], list[dict]]:
    """One refinement round from the runs so far.

    ``rows``: one per run, with mu, B, seed, S_i [d], ratio (H_f/H_i), status and run_id.
    ``staircase`` (optional): {line_seeds: {(mu, B): seeds}, pilot_seeds, step, max_steps,
    floor}; then only each line's pilot seeds bisect from the start grid, and its other
    seeds climb a staircase from the pilot's S_c once the pilot has ended (``stair``).
    Returns (new runs: mu, B, seed, S_i of round ``round_k + 1``; chains: mu, B, seed, lo,
    hi, kind, non_monotone, n_runs and ``end``, '' while the chain goes on)."""
    keys = sorted({(r["mu"], r["B"], r["seed"]) for r in rows})
    new, chains = [], []
    pilots = pilot_keys(staircase)
    for mu, B, seed in keys:
        if staircase and (mu, B, seed) not in pilots:
            continue  # a stair chain: planned below, once its line's pilot has ended
        mine = [r for r in rows if (r["mu"], r["B"], r["seed"]) == (mu, B, seed)]
        nxt, b, end = chain_step([r["S_i"] for r in mine], [r["ratio"] for r in mine],
                                 [r["status"] for r in mine], [r["run_id"] for r in mine],
                                 gamma, tolerance, round_k, max_rounds)
        if nxt is not None:
            new.append({"mu": mu, "B": B, "seed": seed, "S_i": nxt})
        chains.append({"mu": mu, "B": B, "seed": seed, **b, "n_runs": len(mine), "end": end})
    if staircase:
        n, c = stair(rows, chains, gamma, staircase)
        new, chains = new + n, chains + c
    return new, chains


def pilot_keys(staircase: dict | None) -> set:
    """(mu, B, seed) of every line's pilot: its first ``pilot_seeds`` seeds."""
    if not staircase:
        return set()
    k = int(staircase["pilot_seeds"])
    return {(mu, B, sd) for (mu, B), seeds in staircase["line_seeds"].items()
            for sd in sorted(seeds)[:k]}


def pilot_estimate(chains: list[dict], level: float = 0.9) -> float:
    """Where a line's stair chains start: the pilot's censored-MLE S_c, or the bound where
    it only bounds it; NaN where the pilot bounds nothing."""
    from . import switch_mle

    lo = np.array([c["lo"] for c in chains], float)
    hi = np.array([c["hi"] for c in chains], float)
    r = switch_mle.fit(lo, hi, level)
    return r["S_c"] if np.isfinite(r["S_c"]) else r["bound_value"]


def stair(rows: list[dict], chains: list[dict], gamma: float, staircase: dict
          ) -> tuple[list[dict], list[dict]]:
    """The non-pilot seeds' next runs: each line's stair seeds start at its pilot's S_c
    (rounded to the step, at least ``floor``) once every pilot chain of the line has ended,
    then step out by ``step`` (doubling while censored) and bisect to ``step``
    (chain_step with expand), each for at most ``max_steps`` runs after its first."""
    pilots = pilot_keys(staircase)
    h, floor = float(staircase["step"]), float(staircase.get("floor", 0.25))
    new, out = [], []
    for (mu, B), seeds in sorted(staircase["line_seeds"].items()):
        pilot = [c for c in chains if (c["mu"], c["B"]) == (mu, B)]
        pilot_done = bool(pilot) and all(c["end"] for c in pilot)
        start = pilot_estimate(pilot) if pilot_done else np.nan
        for seed in sorted(seeds):
            if (mu, B, seed) in pilots:
                continue
            mine = [r for r in rows if (r["mu"], r["B"], r["seed"]) == (mu, B, seed)]
            base = {"mu": mu, "B": B, "seed": seed}
            if not mine:
                if not pilot_done:
                    continue  # waits for its pilot
                if not np.isfinite(start):
                    out.append({**base, "lo": np.nan, "hi": np.nan, "kind": "no_data",
                                "non_monotone": False, "n_runs": 0,
                                "end": "stopped: the pilot bounds no S_c to start from"})
                    continue
                new.append({**base, "S_i": round(max(floor, round(start / h) * h), 3)})
                continue
            nxt, b, end = chain_step([r["S_i"] for r in mine], [r["ratio"] for r in mine],
                                     [r["status"] for r in mine],
                                     [r["run_id"] for r in mine], gamma, h, len(mine) - 1,
                                     int(staircase["max_steps"]), expand=True, floor=floor)
            if nxt is not None:
                new.append({**base, "S_i": nxt})
            out.append({**base, **b, "n_runs": len(mine), "end": end})
    return new, out


def transition(S, ratio, seed, gamma: float = 0.9, n_boot: int = 400, level: float = 0.9,
               rng_seed: int = 0) -> dict:
    """The ensemble transition estimate of S_c/d over seeds (see the module docstring).

    Flat arrays over runs: spacing ``S`` [d], ``ratio`` (NaN: not run), ``seed``. Returns
    S_c (mean of bracket midpoints), lo/hi (the ``level`` seed-bootstrap interval),
    bound ('<', '>' or '') and bound_value, n_seeds, n_bracketed, n_non_monotone, reason
    (why S_c is NaN) and brackets (seed -> its bracket, for the seeds with finished runs)."""
    S, ratio, seed = (np.asarray(x) for x in (S, ratio, seed))
    seeds = [s for s in np.unique(seed) if np.isfinite(ratio[seed == s]).any()]
    br = [bracket(S[seed == s], ratio[seed == s], gamma) for s in seeds]
    out = {"S_c": np.nan, "lo": np.nan, "hi": np.nan, "bound": "", "bound_value": np.nan,
           "n_seeds": len(br), "n_bracketed": sum(b["kind"] == "bracket" for b in br),
           "n_non_monotone": sum(b["non_monotone"] for b in br), "reason": "",
           "brackets": dict(zip(seeds, br, strict=True))}
    if not br:
        return {**out, "reason": "no finished runs"}
    kinds = {b["kind"] for b in br}
    # Per-seed limits of the crossing: [lo, hi], censored seeds open on one side.
    lo = np.array([b["lo"] for b in br])
    hi = np.array([b["hi"] for b in br])
    rng = np.random.default_rng(rng_seed)
    q = ((1 - level) / 2, (1 + level) / 2)
    if "all_fall" in kinds and "all_stand" in kinds:
        return {**out, "reason": "seeds censored on both sides (some stand at every spacing, "
                                 "some collapse at the smallest)"}
    if kinds & {"all_fall", "all_stand"}:
        # The mean crossing is bounded by the mean of the seeds' limits on the open side.
        upper = "all_fall" in kinds
        lim = hi if upper else lo
        boot = [lim[rng.integers(0, len(lim), len(lim))].mean() for _ in range(n_boot)]
        val = float(np.quantile(boot, q[1] if upper else q[0])) if len(lim) > 1 else float(
            lim[0])
        n_cens = sum(b["kind"] in ("all_fall", "all_stand") for b in br)
        return {**out, "bound": "<" if upper else ">", "bound_value": val,
                "reason": f"{n_cens} of {len(br)} seeds "
                          f"{'collapse at the smallest' if upper else 'stand at every'} "
                          "sampled spacing: a bound"}
    mids = (lo + hi) / 2
    out["S_c"] = float(mids.mean())
    if len(br) < 2:
        return {**out, "reason": "one seed: no seed spread for an interval"}
    boot = np.empty(n_boot)
    for i in range(n_boot):
        k = rng.integers(0, len(br), len(br))
        boot[i] = rng.uniform(lo[k], hi[k]).mean()
    out["lo"], out["hi"] = (float(x) for x in np.quantile(boot, q))
    return out
