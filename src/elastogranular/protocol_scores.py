"""S_c of each mold protocol on the same pours, and its paired difference from a reference
protocol: what benchmarks/lift_protocols.py reports at the level of S_c.

Each protocol's columns of a (mu, B) line give each seed's bracket by height (H_f/H_i >=
gamma) and by escape (kept >= keep); reading.estimate turns them into S_c (censored
normal MLE, t-calibrated profile interval, or a bound), and reading.paired_difference
into S_c(protocol) - S_c(reference) seed by seed on the shared pours, so the packings'
own spread cancels. Pure: column rows in, rows out.
"""

from __future__ import annotations

import numpy as np

from . import reading

CRITERIA = {"height": "H_f_over_H_i", "escape": "kept"}


def _arrays(columns: list[dict], mu: float, B: float, proto: str, what: str):
    rows = [(c["S_i"], c[proto][what], c["seed"]) for c in columns
            if c["mu"] == mu and c["B"] == B and (c.get(proto) or {}).get("status") == "ok"]
    S, v, seed = (np.array(x, float) for x in zip(*rows, strict=True)) if rows else ([],) * 3
    return np.asarray(S, float), np.asarray(v, float), np.asarray(seed, float)


def _estimate_row(e: dict) -> dict:
    return {k: (float(e[k]) if isinstance(e[k], (float, np.floating)) else e[k])
            for k in ("S_c", "lo", "hi", "bound", "bound_value", "n_seeds", "n_censored",
                      "reason")}


def _n_ok(columns: list[dict], mu: float, B: float, proto: str) -> int:
    return sum(c["mu"] == mu and c["B"] == B and (c.get(proto) or {}).get("status") == "ok"
               for c in columns)


def s_c_by_protocol(columns: list[dict], protocols: list[str], ref: str, gamma: float,
                    keep: float, level: float = 0.9) -> list[dict]:
    """One row per (line, protocol, criterion): S_c [d] (or a bound) from the protocol's
    own columns, and its paired difference from ``ref``'s (``dS_c``; absent for ``ref``),
    with the columns read (their cost is the benchmark summary's: CPU seconds compare only
    within a machine). ``columns``: rows of {mu, B, S_i, seed, <protocol>: {status,
    H_f_over_H_i, kept}}."""
    out = []
    for mu, B in sorted({(c["mu"], c["B"]) for c in columns}):
        for crit, what in CRITERIA.items():
            thr = gamma if crit == "height" else keep
            est = {}
            for pr in dict.fromkeys([ref, *protocols]):
                S, v, seed = _arrays(columns, mu, B, pr, what)
                if len(S):
                    est[pr] = reading.estimate(S, v, seed, thr, level)
            for pr in protocols:
                if pr not in est:
                    continue
                row = {"mu": mu, "B": B, "protocol": pr, "criterion": crit, "threshold": thr,
                       "columns": _n_ok(columns, mu, B, pr), **_estimate_row(est[pr])}
                if pr != ref and ref in est:
                    d = reading.paired_difference(est[pr], est[ref], level)
                    row["dS_c"] = _estimate_row(d)
                out.append(row)
    return out
