"""Tall columns on a pedestal (the paper's Fig. 5a-b): do the loops' final spacings close
to S_c? Pure functions of the pedestal dataset (kinds/pedestal.py) and the main study's
critical_spacing.nc; the docs block and the figures draw from them.

Each seed is one sample: its S_f statistic pools its spacings and azimuths (they share a
packing, so they are not independent), and a line's interval is a t-interval over its
seeds. Dividing by S_c, the interval also spans S_c's own: [S_f lo / S_c hi, S_f hi / S_c
lo]; where the main study only bounds S_c, the ratio is a bound.
"""

from __future__ import annotations

import numpy as np
import xarray as xr
from scipy import stats

# the S_c readings a line is normalised by (critical_spacing.nc variable prefixes)
READINGS = {"S_c_escape": "by escape", "S_c_mle": "by height at γ"}


def t_interval(x, level: float = 0.9, floor: float | None = None
               ) -> tuple[float, float, float]:
    """(mean, lo, hi) of the seeds' values; lo = hi = NaN with fewer than 2 seeds. With
    ``floor`` (a quantity that cannot be below it: a spacing, a height) lo is cut there."""
    x = np.asarray(x, float)
    x = x[np.isfinite(x)]
    if len(x) == 0:
        return (np.nan, np.nan, np.nan)
    m = float(x.mean())
    if len(x) < 2:
        return (m, np.nan, np.nan)
    h = float(stats.t.ppf(0.5 + level / 2, len(x) - 1) * x.std(ddof=1) / np.sqrt(len(x)))
    return (m, m - h if floor is None else max(m - h, floor), m + h)


def s_c(crit: xr.Dataset, mu: float, B: float, reading: str) -> dict:
    """One reading of the main study's S_c / d at (mu, B): value, lo, hi, or its bound."""
    c = crit.sel(mu=mu, B=B, method="nearest")
    v = float(c[f"{reading}_over_d"])
    if np.isfinite(v):
        return {"value": v, "lo": float(c[f"{reading}_lo_over_d"]),
                "hi": float(c[f"{reading}_hi_over_d"]), "bound": ""}
    b = str(c[f"{reading}_bound"].values)
    return {"value": np.nan, "lo": np.nan, "hi": np.nan, "bound": b,
            "bound_value": float(c[f"{reading}_bound_over_d"]) if b else np.nan}


def ratio(x: tuple[float, float, float], sc: dict) -> dict:
    """x / S_c for x = (mean, lo, hi): the value with the interval both spans give, or, where
    S_c is only bounded, the bound that gives (S_c < b: x / S_c > x lo / b)."""
    m, lo, hi = x
    if np.isfinite(sc["value"]):
        return {"value": m / sc["value"], "lo": lo / sc["hi"], "hi": hi / sc["lo"],
                "bound": ""}
    if sc["bound"]:
        flip = {"<": ">", ">": "<"}[sc["bound"]]
        edge = lo if flip == ">" else hi
        edge = edge if np.isfinite(edge) else m  # one seed: its value
        return {"value": np.nan, "lo": np.nan, "hi": np.nan, "bound": flip,
                "bound_value": edge / sc["bound_value"]}
    return {"value": np.nan, "lo": np.nan, "hi": np.nan, "bound": ""}


NEEDS = ("S_f_mean_over_d", "S_f_median_over_d", "N_S", "H_top_over_d")


def check(ped: xr.Dataset) -> None:
    """A pedestal dataset collected before S_f and the height series were read has none of
    NEEDS: say so, and how to collect it again, rather than fail on a missing key."""
    miss = [v for v in NEEDS if v not in ped]
    if miss:
        raise ValueError(f"this pedestal dataset has no {', '.join(miss)}: it was collected "
                         "before the final spacings were read at 8 azimuths; collect it "
                         "again from its records (snakemake -R collect_pedestal ...)")


def lines(ped: xr.Dataset, crit: xr.Dataset, level: float = 0.9) -> list[dict]:
    """Per (mu, B, S_i): the seeds that ran, S_f mean and median / d (t-intervals over the
    seeds), each over S_c of every reading, the final height over S_c N_S, the loops and
    spacings, and the measured angle of repose where the main study has one."""
    check(ped)
    ok = ped["status"].values == "ok"
    keys = sorted({(float(m), float(b), float(s)) for m, b, s, o in zip(
        ped["mu"].values, ped["B"].values, ped["S_i"].values, ok, strict=True) if o})
    out = []
    for mu, B, S in keys:
        sel = ok & (ped["mu"].values == mu) & (ped["B"].values == B) & (ped["S_i"].values
                                                                       == S)
        x = ped.isel(run=np.flatnonzero(sel))
        c = crit.sel(mu=mu, B=B, method="nearest")
        H_f = _final(x["H_top_over_d"].values)
        row = {"mu": mu, "B": B, "S_i": S, "seeds": int(sel.sum()),
               "seeds_with_S_f": int(np.isfinite(x["S_f_mean_over_d"].values).sum()),
               "n_loops": int(np.nanmax(x["n_loops"].values)),
               "N_S": int(np.nanmax(x["N_S"].values)),
               "spacings_final": [int(v) for v in x["n_spacings_final"].values],
               "mean": t_interval(x["S_f_mean_over_d"].values, level, floor=0.0),
               "median": t_interval(x["S_f_median_over_d"].values, level, floor=0.0),
               "alpha_measured": float(c["alpha_measured"]) if "alpha_measured" in c
               else np.nan, "alpha_arctan_mu": float(np.degrees(np.arctan(mu)))}
        for rd in READINGS:
            sc = s_c(crit, mu, B, rd)
            row[rd] = sc
            row[f"mean_over_{rd}"] = ratio(row["mean"], sc)
            row[f"median_over_{rd}"] = ratio(row["median"], sc)
            row[f"S_i_over_{rd}"] = ratio((S, S, S), sc)
            row[f"H_f_over_{rd}_N_S"] = ratio(
                t_interval(H_f / x["N_S"].values, level, floor=0.0), sc)
        out.append(row)
    return out


def _final(series: np.ndarray) -> np.ndarray:
    """The last finite value of each run's series."""
    out = np.full(len(series), np.nan)
    for k, s in enumerate(series):
        f = s[np.isfinite(s)]
        if len(f):
            out[k] = f[-1]
    return out


def _num(r: dict, fmt: str = ".2f") -> str:
    if r.get("bound"):
        return f"{r['bound']} {r['bound_value']:{fmt}}"
    if not np.isfinite(r["value"]):
        return "n/a"
    if not np.isfinite(r["lo"]):
        return f"{r['value']:{fmt}}"
    return f"{r['value']:{fmt}} [{r['lo']:{fmt}}, {r['hi']:{fmt}}]"


def _t(x: tuple[float, float, float]) -> str:
    return _num({"value": x[0], "lo": x[1], "hi": x[2]})


def table(rows: list[dict], level: float = 0.9) -> str:
    """The docs' table: one line per (mu, S_i), S_f against S_c by escape and by height."""
    head = ("| μ | α measured (arctan μ) [°] | S_i / d (/ S_c by escape) | loops | seeds (with "
            "a loop left) | "
            "S_f mean / d | S_f median / d | S_f mean / S_c by escape | S_f median / S_c "
            "by escape | S_f median / S_c by height at γ | H_f / (S_c N_S) by escape |")
    out = [head, "|" + "---|" * 11]
    for r in rows:
        a = r["alpha_measured"]
        alpha = (f"{a:.1f} ({r['alpha_arctan_mu']:.1f})" if np.isfinite(a)
                 else f"n/a ({r['alpha_arctan_mu']:.1f})")
        out.append(
            f"| {r['mu']:g} | {alpha} | {r['S_i']:g} ({_num(r['S_i_over_S_c_escape'])}) | "
            f"{r['n_loops']} | {r['seeds']} ({r['seeds_with_S_f']}) | {_t(r['mean'])} | "
            f"{_t(r['median'])} | "
            f"{_num(r['mean_over_S_c_escape'])} | {_num(r['median_over_S_c_escape'])} | "
            f"{_num(r['median_over_S_c_mle'])} | {_num(r['H_f_over_S_c_escape_N_S'])} |")
    return ("\n".join(out) + f"\n\nIntervals: {100 * level:g} % t-intervals over the seeds "
            "with a loop left on the column (a seed whose loops all fell off has no S_f), "
            "divided by S_c's own interval (both spans). A bound: the main study only "
            "bounds S_c on that line.\n")


def runs_table(ped: xr.Dataset) -> str:
    """Every run: its loops (still on the column at the end), S_f mean and median, the final
    height, the grains that fell off, and its CPU time."""
    out = ["| μ | S_i / d | seed | status | loops (on at the end) | S_f mean / d | S_f median / d "
           "| H_f / d | H_f / H_i | grains fallen off | CPU-s (simulated s) |", "|" + "---|" * 11]
    order = np.lexsort((ped["seed"].values, ped["S_i"].values, ped["mu"].values))
    H_f = _final(ped["H_top_over_d"].values)
    for k in order:
        x = ped.isel(run=k)
        if str(x["status"].values) != "ok":
            out.append(f"| {float(x['mu']):g} | {float(x['S_i']):g} | {int(x['seed'])} | "
                       f"{x['status'].values} |" + " |" * 7)
            continue
        out.append(
            f"| {float(x['mu']):g} | {float(x['S_i']):g} | {int(x['seed'])} | ok | "
            f"{int(x['n_loops'])} ({int(x['n_spacings_final'])}) | "
            f"{float(x['S_f_mean_over_d']):.2f} | {float(x['S_f_median_over_d']):.2f} | "
            f"{H_f[k]:.1f} | {float(x['H_f_over_H_i']):.3f} | {int(x['n_removed'])} | "
            f"{float(x['cpu_seconds']):.0f} ({float(x['simulated_time']):.2f}) |")
    return "\n".join(out) + "\n"


def _by_run(ped: xr.Dataset) -> dict:
    ok = ped["status"].values == "ok"
    return {(float(ped["mu"][k]), float(ped["B"][k]), float(ped["S_i"][k]),
             int(ped["seed"][k])): k for k in np.flatnonzero(ok)}


def paired_table(check: xr.Dataset, base: xr.Dataset, crit: xr.Dataset, level: float = 0.9
                 ) -> str:
    """Runs of ``check`` (another protocol) against ``base``'s on the same pours (the same
    (mu, B, S_i, seed)): per line, S_f mean / S_c by escape of each, their paired
    difference in S_f / d (t-interval over the pairs) and the CPU ratio."""
    a, b = _by_run(check), _by_run(base)
    pairs = sorted(set(a) & set(b))
    lifts = (check.attrs.get("param_lift_speed", "?"), base.attrs.get("param_lift_speed", "?"))
    out = [f"| μ | S_i / d | pairs | S_f mean / S_c, lift {lifts[0]} m/s | "
           f"S_f mean / S_c, lift {lifts[1]} m/s | Δ S_f mean / d (check − study) | Δ H_f / d | "
           "CPU check ÷ study |", "|" + "---|" * 8]
    Ha, Hb = _final(check["H_top_over_d"].values), _final(base["H_top_over_d"].values)
    for line in sorted({p[:3] for p in pairs}):
        ps = [p for p in pairs if p[:3] == line]
        ka, kb = [a[p] for p in ps], [b[p] for p in ps]
        sa = check["S_f_mean_over_d"].values[ka]
        sb = base["S_f_mean_over_d"].values[kb]
        sc = s_c(crit, line[0], line[1], "S_c_escape")
        ca, cb = check["cpu_seconds"].values[ka], base["cpu_seconds"].values[kb]
        out.append(f"| {line[0]:g} | {line[2]:g} | {len(ps)} | "
                   f"{_num(ratio(t_interval(sa, level, floor=0.0), sc))} | "
                   f"{_num(ratio(t_interval(sb, level, floor=0.0), sc))} | "
                   f"{_num(_signed(t_interval(sa - sb, level)), '+.2f')} | "
                   f"{_num(_signed(t_interval(Ha[ka] - Hb[kb], level)), '+.1f')} | "
                   f"{np.sum(ca) / np.sum(cb):.1f}× |")
    return ("\n".join(out) + f"\n\n{100 * level:g} % t-intervals over the pairs (one pour "
            "each); S_f / S_c also spans S_c's interval.\n")


def _signed(x: tuple[float, float, float]) -> dict:
    return {"value": x[0], "lo": x[1], "hi": x[2], "bound": ""}
