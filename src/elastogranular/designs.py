"""Synthetic studies: a line's seeds bracketed by a design, for coverage checks and replays.

A design is how a line's spacings are chosen: a start grid (fixed, or placed around a
pilot estimate of S_c) and then refine.chain_step per seed, exactly as the workflow's
refinement checkpoint runs it, until each chain ends (converged, censored, out of
rounds). A seed is its switch point x: its column stands at S_i < x and collapses at
S_i >= x, the idealised, noise-free packing (H_f/H_i = 1 or 0). Pure and seeded.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import refine, switch_mle


@dataclass(frozen=True)
class Design:
    """A line's spacing plan. ``start``: start spacings [d], absolute, or offsets from a
    pilot S_c when ``around_pilot``; ``tolerance`` [d] and ``max_rounds``: the bisection;
    ``expand``: a censored chain steps out past its range (refine.chain_step) rather than
    ending as a bound; ``floor`` [d]: the smallest spacing it may step down to."""

    name: str
    start: tuple[float, ...]
    tolerance: float
    max_rounds: int
    around_pilot: bool = False
    expand: bool = False
    floor: float = 0.25

    def start_grid(self, pilot: float = np.nan) -> np.ndarray:
        g = np.asarray(self.start, float)
        if self.around_pilot:
            g = np.maximum(np.round(pilot + g, 3), self.floor)
        return np.unique(g)


def chain(x: float, design: Design, pilot: float = np.nan) -> dict:
    """One seed with switch point ``x`` [d] run through ``design``: its bracket (lo, hi,
    kind, as refine.bracket) and n_runs, the columns it took."""
    S = list(design.start_grid(pilot))
    rounds = 0
    while True:
        ratio = [1.0 if s < x else 0.0 for s in S]
        nxt, b, _ = refine.chain_step(S, ratio, ["ok"] * len(S), [""] * len(S), 0.5,
                                      design.tolerance, rounds, design.max_rounds,
                                      expand=design.expand, floor=design.floor)
        if nxt is None:
            return {**b, "n_runs": len(S), "S_min": min(S), "S_max": max(S)}
        S.append(nxt)
        rounds += 1


def study(xs, design: Design, pilot: float = np.nan) -> dict:
    """A line of seeds with switch points ``xs`` [d]: each seed's bracket (lo, hi as
    switch_mle.fit takes them), the columns run, and the sampled range [d]."""
    chains = [chain(float(x), design, pilot) for x in xs]
    lo = np.array([c["lo"] for c in chains])
    hi = np.array([c["hi"] for c in chains])
    return {"lo": lo, "hi": hi, "n_runs": int(sum(c["n_runs"] for c in chains)),
            "S_range": (min(c["S_min"] for c in chains), max(c["S_max"] for c in chains))}


def two_stage(xs, design: Design, pilot_design: Design, pilot_seeds: int = 3,
              level: float = 0.9) -> dict:
    """A design placed around a pilot, as refine.design staircase runs it: the first
    ``pilot_seeds`` seeds on ``pilot_design``, their censored-MLE S_c (or bound) as the
    pilot, the others placed around it; every seed's bracket and every column counted."""
    first = study(xs[:pilot_seeds], pilot_design)
    r = switch_mle.fit(first["lo"], first["hi"], level, first["S_range"])
    pilot = r["S_c"] if np.isfinite(r["S_c"]) else r["bound_value"]
    if not np.isfinite(pilot):
        pilot = float(np.nanmean(np.r_[first["lo"], first["hi"]]))
    if len(xs) <= pilot_seeds:
        return first
    rest = study(xs[pilot_seeds:], design, pilot)
    return {"lo": np.r_[first["lo"], rest["lo"]], "hi": np.r_[first["hi"], rest["hi"]],
            "n_runs": first["n_runs"] + rest["n_runs"],
            "S_range": (min(first["S_range"][0], rest["S_range"][0]),
                        max(first["S_range"][1], rest["S_range"][1]))}


def coverage(mean: float, sd: float, n_seeds: int, design: Design, n_studies: int,
             level: float = 0.9, rng_seed: int = 0, pilot_design: Design | None = None,
             pilot_seeds: int = 3) -> dict:
    """Synthetic studies with switch points N(mean, sd): how often switch_mle's interval
    covers ``mean``, and what they cost. A study reported as a bound counts as covering
    when the truth lies on the bound's side. A design around a pilot is placed at the
    truth, or, with ``pilot_design``, run in two stages (two_stage) as the workflow runs
    it. Returns coverage, n_bound (studies reported as bounds), n_none (neither), the
    median half-width [d] and the mean columns a study."""
    rng = np.random.default_rng(rng_seed)
    fits, runs = [], []
    for _ in range(n_studies):
        xs = rng.normal(mean, sd, n_seeds)
        st = (two_stage(xs, design, pilot_design, pilot_seeds, level) if pilot_design
              else study(xs, design, pilot=mean))
        fits.append(switch_mle.fit(st["lo"], st["hi"], level, st["S_range"]))
        runs.append(st["n_runs"])
    return {**_score(fits, mean), "columns": float(np.mean(runs))}


def _score(fits: list[dict], truth: float) -> dict:
    """How often switch_mle results hold ``truth``: an interval that contains it, or a
    bound with it on the bound's side; n_bound, n_none (neither) and the intervals'
    median half-width."""
    hit, n_bound, n_none, half = 0, 0, 0, []
    for r in fits:
        if r["bound"]:
            n_bound += 1
            hit += (truth > r["bound_value"]) if r["bound"] == ">" else (
                truth < r["bound_value"])
        elif np.isfinite(r["lo"]):
            hit += r["lo"] <= truth <= r["hi"]
            half.append((r["hi"] - r["lo"]) / 2)
        else:
            n_none += 1
    return {"coverage": hit / len(fits), "n_bound": n_bound, "n_none": n_none,
            "half_width": float(np.median(half)) if half else np.nan}


def seeds_for(sd: float, target: float, level: float = 0.9, n_max: int = 200) -> int:
    """Seeds to fix in advance for a ``level`` half-width of at most ``target`` [d] when
    the switch points spread by ``sd`` [d] (a pilot's fitted spread, switch_mle's sigma):
    the smallest n with t_{n-1} sd / sqrt(n) <= target (Stein's two-stage rule), n_max
    where none is."""
    from scipy import stats

    for n in range(2, n_max + 1):
        if stats.t.ppf((1 + level) / 2, n - 1) * sd / np.sqrt(n) <= target:
            return n
    return n_max


def paired_coverage(mean: float, sd: float, shift: float, sd_shift: float, n_seeds: int,
                    design: Design, n_studies: int, level: float = 0.9,
                    rng_seed: int = 0) -> dict:
    """Synthetic paired comparisons, as two protocols on the same pours are compared: each
    pour's switch point under the reference is x ~ N(mean, sd), under the other protocol
    x + shift + N(0, sd_shift) (the pour's own response to the change); both are bracketed
    by ``design`` (placed at the truth when it is around a pilot), and
    reading.paired_difference reads the mean difference. How often its interval (or
    bound, counted as in ``coverage``) holds ``shift``, n_bound, n_none and the median
    half-width [d]."""
    from . import reading

    rng = np.random.default_rng(rng_seed)
    fits = []
    for _ in range(n_studies):
        xb = rng.normal(mean, sd, n_seeds)
        xa = xb + shift + rng.normal(0.0, sd_shift, n_seeds)
        a, b = (study(x, design, pilot=mean) for x in (xa, xb))
        fits.append(reading.paired_difference(
            *({"seed_brackets": dict(enumerate(zip(s["lo"], s["hi"], strict=True)))}
              for s in (a, b)), level))
    return _score(fits, shift)
