"""The docs' findings, written from result datasets: each (mu, B) line read every way, the
shard sheet as run, and the paper study's tables (its cost, the rest-criterion checks,
what B and grain density change, loop bending, the ring). Pure functions of datasets,
dicts and text; docs_blocks.py says which block of which page each one writes.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from . import shards
from .findings_side import _g, _range
from .reading_report import _cell, _gamma, _old, lines_run


def _brackets(c, p: str) -> str:
    """Each seed's switch bracket of reading ``p`` ('< a' or '> b' where censored)."""
    lo, hi = c[f"{p}_seed_lo_over_d"].values, c[f"{p}_seed_hi_over_d"].values
    out = []
    for a, b in zip(lo, hi, strict=True):
        if np.isnan(a) and np.isnan(b):
            continue  # seed not run on this line
        out.append(f"< {_g(b)}" if np.isnan(a) else f"> {_g(a)}" if np.isnan(b)
                   else f"{_g(a)}–{_g(b)}")
    return ", ".join(out)


def _theory(c) -> str:
    th = float(c["theory_S_c_over_d"])
    out = f"theory {th:.2f} d ({c['theory_branch'].values} branch) at α = arctan μ"
    if "theory_S_c_at_alpha_measured_over_d" in c:
        tm = float(c["theory_S_c_at_alpha_measured_over_d"])
        if np.isfinite(tm):
            out += (f", {tm:.2f} d at the measured α = {float(c['alpha_measured']):.1f}° "
                    f"({int(c['alpha_measured_n_piles'])} piles){_gap(c, tm)}")
    return out


def _upper_first(text: str) -> str:
    return text[:1].upper() + text[1:]


def _gap(c, tm: float) -> str:
    """S_c by escape minus the theory at the measured alpha, its interval conservative: the
    ends of S_c's interval against the theory at the ends of alpha's."""
    s, lo, hi = (float(c[f"S_c_escape{k}_over_d"]) for k in ("", "_lo", "_hi"))
    t_lo = float(c["theory_S_c_at_alpha_measured_lo_over_d"])
    t_hi = float(c["theory_S_c_at_alpha_measured_hi_over_d"])
    if not (np.isfinite(s) and np.isfinite(lo) and np.isfinite(t_lo) and np.isfinite(t_hi)):
        return ""
    return f"; S_c by escape minus it: {s - tm:+.2f} [{lo - t_hi:+.2f}, {hi - t_lo:+.2f}] d"


def line_findings(crit: xr.Dataset) -> str:
    """One bullet per (mu, B) line of a critical_spacing.nc: S_c by escape, by height at
    the line's gamma and at the fixed gamma, the earlier estimates, each seed's bracket
    and the theory."""
    rows = []
    for mu, B, c, n in lines_run(crit):
        rows.append(
            f"- **μ = {mu:g}, B = {B:.3g} J** ({n} seeds): by escape "
            f"{_cell(c, 'S_c_escape')} d (seeds switch at "
            f"{_brackets(c, 'S_c_escape')} d); by height at the line's γ = {_gamma(c)}: "
            f"{_cell(c, 'S_c_mle')} d; at the fixed γ: "
            f"{_cell(c, 'S_c_mle_fixed_gamma')} d. Earlier estimates: the transition "
            f"{_old(c)} d (percentile bootstrap), Appendix A "
            f"{_appendix(c)} d. {_upper_first(_theory(c))}.")
    return "\n".join(rows) + "\n"


def _appendix(c) -> str:
    b = str(c["S_c_bound"].values)
    if b:
        return f"{b} {float(c['S_c_bound_over_d']):.2f}"
    v = float(c["S_c_over_d"])
    if not np.isfinite(v):
        return "n/a"
    return f"{v:.2f} [{float(c['S_c_over_d_boot_lo']):.2f}, {float(c['S_c_over_d_boot_hi']):.2f}]"


def _lines(r: dict) -> str:
    mu = ", ".join(f"{m:g}" for m in r["mu"]) or "all"
    B = f"; B {', '.join(f'{b:g}' for b in r['B'])} J" if r["B"] else ""
    return f"μ {mu}{B}"


def _seeds(r: dict) -> str:
    s = r["seeds"] or [x for e in r["more_seeds"] for x in e["seeds"]]
    if not s:
        return "the block's"
    s = sorted(set(s))
    if s == list(range(s[0], s[-1] + 1)) and len(s) > 2:
        return f"{s[0]}–{s[-1]}"
    return ", ".join(str(x) for x in s)


def shard_table(rows: list[dict], heights: dict[str, xr.Dataset]) -> str:
    """The shard sheet as run: each shard's study, lines, seeds, status, the columns and
    CPU its committed heights.nc holds, and the CPU it was planned at."""
    out = ["| shard | study | lines | seeds | status | columns | CPU-h measured | CPU-h planned |",
           "|---|---|---|---|---|---|---|---|"]
    total = [0, 0.0]
    for r in rows:
        h = heights.get(r["shard"])
        if h is not None:
            n, cpu, pours = shards.cost(h)
            total[0] += n
            total[1] += cpu + pours
            ran = f"{n} | {(cpu + pours) / 3600:.2f}"
        else:
            ran = "– | –"
        plan = f"{r['planned_cpu_s'] / 3600:.2f}" if r["planned_cpu_s"] else "–"
        out.append(f"| `{r['shard']}` | {r['study']} | {_lines(r)} | {_seeds(r)} | "
                   f"{r['status']} | {ran} | {plan} |")
    out.append(f"| all | | | | | {total[0]} | {total[1] / 3600:.2f} | |")
    return "\n".join(out) + "\n"


def cost_table(rows: list[dict]) -> str:
    """benchmarks/paper_cost.py's measured cost per regime line and its extrapolation."""
    out = ["| study | ρ_g (kg/m³) | B (J) | columns measured | CPU-s a column, mean (min–max) "
           "| dt (s) | dt at the paper's K_r (s) | E_g scale | start columns planned | "
           "core-hours, the whole line (estimate) |", "|" + "---|" * 10]
    for r in rows:
        if "study" not in r:
            continue
        out.append(f"| {r['study']} | {r['rho_g']:g} | {r['B']:.3g} | {r['n_measured']} | "
                   f"{r['cpu_s_mean']:.0f} ({r['cpu_s_min']:.0f}–{r['cpu_s_max']:.0f}) | "
                   f"{r['dt']:.3g} | {r['dt_with_paper_k_r']:.3g} | {r['E_g_scale']:.3g} | "
                   f"{r['n_start_runs']} | {r['est_core_hours']:.1f} |")
    for r in (r for r in rows if "pours_rho_g" in r):
        out.append(f"| pours | {r['pours_rho_g']:g} | | {r['n_measured']} of "
                   f"{r['n_pours']} pours | {r['cpu_s_mean']:.0f} ({r['cpu_s_min']:.0f}–"
                   f"{r['cpu_s_max']:.0f}) | | | | {r['n_pours']} pours | |")
    return "\n".join(out) + "\n"


def rest_check_table(checks: dict[str, xr.Dataset], loose: xr.Dataset) -> str:
    """Each check column's H_f/H_i (and grains kept) against the loose-rest pass's on the
    same (mu, S_i, seed): the same pour, the same lift, only the settle differs."""
    out = ["| check | μ | S_i/d | seed | H_f/H_i, loose rest | H_f/H_i, the check | "
           "grains kept, the check |", "|" + "---|" * 7]
    for name, h in checks.items():
        for mu in h["mu"].values:
            for S in h["S_i"].values:
                for sd in h["seed"].values:
                    x = h.sel(mu=mu, S_i=S, seed=sd).isel(B=0)
                    lo = loose.sel(mu=mu, S_i=S, seed=sd, method="nearest").isel(B=0)
                    same = np.isclose(float(lo["mu"]), mu) and np.isclose(float(lo["S_i"]), S)
                    ref = f"{float(lo['H_f_over_H_i']):.3f}" if same else "–"
                    kept = float(x["n_remaining"]) / float(x["n_grains"])
                    out.append(f"| {name} | {mu:g} | {S:g} | {int(sd)} | {ref} | "
                               f"{float(x['H_f_over_H_i']):.3f} | {kept:.3f} |")
    return "\n".join(out) + "\n"


def b_pairs_table(sweep: xr.Dataset) -> str:
    """What B changes on the same pours: each sweep line minus the next stiffer one at the
    same mu, every reading, paired seed by seed (reading_report.paired)."""
    from .reading_report import READ, paired

    out = ["| μ | stiffer B (J) | minus B (J) | " + " | ".join(READ.values())
           + " | the theory's change |", "|" + "---|" * (4 + len(READ))]
    Bs = sorted(float(b) for b in sweep["B"].values)
    for mu in sweep["mu"].values:
        for lo, hi in zip(Bs, Bs[1:], strict=False):
            a, b = sweep.sel(mu=mu, B=hi), sweep.sel(mu=mu, B=lo)
            if int(a["n_seeds"]) == 0 or int(b["n_seeds"]) == 0:
                continue
            th = float(a["theory_S_c_over_d"]) - float(b["theory_S_c_over_d"])
            out.append(f"| {mu:g} | {hi:.3g} | {lo:.3g} | "
                       + " | ".join(paired(a, b, p) for p in READ) + f" | {th:+.2f} |")
    return "\n".join(out) + "\n"


def density_table(light: xr.Dataset, glass: xr.Dataset) -> str:
    """What grain density changes at one B: the glass line minus the light one at each mu
    (other pours: seed ensembles, reading_report.difference), with the theory's change."""
    from .reading_report import READ, difference

    out = ["| μ | B (J) | " + " | ".join(READ.values()) + " | the theory's change |",
           "|" + "---|" * (3 + len(READ))]
    for B in light["B"].values:
        if not np.isclose(glass["B"].values, B).any():
            continue
        g = glass.sel(B=B, method="nearest")
        for mu in light["mu"].values:
            if mu not in g["mu"].values:
                continue
            a, b = g.sel(mu=mu), light.sel(mu=mu, B=B)
            if int(a["n_seeds"]) == 0 or int(b["n_seeds"]) == 0:
                continue
            th = float(a["theory_S_c_over_d"]) - float(b["theory_S_c_over_d"])
            out.append(f"| {mu:g} | {B:.3g} | "
                       + " | ".join(difference(a, b, p) for p in READ) + f" | {th:+.2f} |")
    return "\n".join(out) + "\n"


def loop_bending_table(lb: xr.Dataset) -> str:
    """The log-log slopes of y~ against each geometry variable, with the model's."""
    out = ["| variable | slope of y~ ± se | of its maximum | without the saddle (m ≤ 2) | "
           "model | (slope − model) / se |", "|" + "---|" * 6]
    for v in lb["variable"].values:
        x = lb.sel(variable=v)
        s, e, m = float(x["slope"]), float(x["slope_sigma"]), float(x["model_slope"])
        out.append(f"| {v} | {s:.2f} ± {e:.2f} | {float(x['slope_of_max']):.2f} ± "
                   f"{float(x['slope_of_max_sigma']):.2f} | {float(x['slope_of_local']):.2f} ± "
                   f"{float(x['slope_of_local_sigma']):.2f} | {m:g} | {(s - m) / e:+.1f} |")
    n, ok = lb.sizes["run"], int(lb["standing"].sum())
    ratio = lb["H_f_over_H_i"].values
    out.append(f"\n{n} columns, {ok} standing (H_f/H_i {np.nanmin(ratio):.2f}–"
               f"{np.nanmax(ratio):.2f}); y~ {np.nanmin(lb['y_tilde'].values):.2g}–"
               f"{np.nanmax(lb['y_tilde'].values):.2g} m; the dominant out-of-plane mode "
               f"m = {_range(lb['mode'].values, '.0f')} (2: a saddle).")
    return "\n".join(out) + "\n"


def ring_line(ring: xr.Dataset) -> str:
    f = ring["F_l2_over_EI"].values
    return (f"The loop follows the elastica within "
            f"{100 * ring.attrs['max_abs_relative_error']:.1f} % from F l²/EI = {f.min():.3g} "
            f"to {f.max():.3g} (Δ/l up to {float(ring['Delta_over_l'].max()):.2f}; "
            f"attribute `max_abs_relative_error`).\n")
