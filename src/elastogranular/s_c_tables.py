"""critical_spacing.nc as markdown tables: a study's S_c table and the S_c map's."""

from __future__ import annotations

import numpy as np
import xarray as xr


def _estimate_cell(v: float, lo: float, hi: float, bound: str, bval: float) -> str:
    if bound:
        return f"{bound} {bval:.2f}"
    if not np.isfinite(v):
        return "n/a"
    return f"{v:.2f} [{lo:.2f}, {hi:.2f}]" if np.isfinite(lo) else f"{v:.2f}"


def _row(c: xr.Dataset, h: xr.Dataset) -> dict:
    """One (mu, B) of critical_spacing.nc and heights.nc as the tables' cells: both
    estimates (value [interval] or bound), the transition's parts, the theory, the runs."""
    f = {k: float(c[k]) for k in ("S_c_transition_over_d", "S_c_transition_lo_over_d",
                                  "S_c_transition_hi_over_d", "S_c_transition_bound_over_d",
                                  "S_c_over_d", "S_c_over_d_boot_lo", "S_c_over_d_boot_hi",
                                  "S_c_bound_over_d", "theory_S_c_over_d")}
    tr = (f["S_c_transition_over_d"], f["S_c_transition_lo_over_d"],
          f["S_c_transition_hi_over_d"], str(c["S_c_transition_bound"].values),
          f["S_c_transition_bound_over_d"])
    return {"transition": tr, "tr": _estimate_cell(*tr),
            "app": _estimate_cell(f["S_c_over_d"], f["S_c_over_d_boot_lo"],
                                  f["S_c_over_d_boot_hi"], str(c["S_c_bound"].values),
                                  f["S_c_bound_over_d"]),
            "half": (tr[2] - tr[1]) / 2, "theory": f["theory_S_c_over_d"],
            "theory_cell": f"{f['theory_S_c_over_d']:.2f} ({str(c['theory_branch'].values)})",
            "alpha": float(c["alpha"]), "n_ok": int((h["status"].values == "ok").sum())}


def critical_table(crit: xr.Dataset, heights: xr.Dataset) -> str:
    """critical_spacing.nc as a markdown table (docs/critical_spacing.md's): per (mu, B)
    both estimates with their intervals or bounds, the theory and its branch, and the runs
    behind them."""
    lev = f"{100 * float(crit.attrs.get('level', 0.9)):g} %"
    rows = [f"| μ | α (°) | transition S_c/d [{lev}] | half-width | seeds bracketed "
            f"(non-monotone) | Appendix A S_c/d [{lev}] | in bracket | theory S_c/d (branch) "
            "| runs |", "|---|---|---|---|---|---|---|---|---|"]
    for mu in crit["mu"].values:
        for B in crit["B"].values:
            c = crit.sel(mu=mu, B=B)
            r = _row(c, heights.sel(mu=mu, B=B))
            half = r["half"]
            label = f"{mu:g}" if len(crit["B"]) == 1 else f"{mu:g}, B = {B:g} J"
            rows.append(
                f"| {label} | {r['alpha']:.1f} | {r['tr']} | "
                f"{f'{half:.3f}' if np.isfinite(half) else '–'} | "
                f"{int(c['n_seeds_bracketed'])} of {int(c['n_seeds'])} "
                f"({int(c['n_seeds_non_monotone'])}) | {r['app']} | "
                f"{'yes' if int(c['S_c_in_bracket']) else 'no'} | {r['theory_cell']} | "
                f"{r['n_ok']} |")
    return "\n".join(rows) + "\n"


def _versus_theory(v: float, lo: float, hi: float, bound: str, bval: float, th: float) -> str:
    """The simulated S_c minus the theory's, with its interval; a bound as what it implies."""
    if bound:
        gap = th - bval if bound == "<" else bval - th
        side = "below" if bound == "<" else "above"
        return ("theory inside the bound" if gap < 0
                else f"{side} theory by more than {gap:.2f}")
    if not np.isfinite(v):
        return "n/a"
    ends = f" [{lo - th:+.2f}, {hi - th:+.2f}]" if np.isfinite(lo) else ""
    return f"{v - th:+.2f}{ends}"


def map_table(pairs: list[tuple[xr.Dataset, xr.Dataset]]) -> str:
    """S_c over (mu, B, rho_g) from several (critical_spacing, heights) datasets (the main
    study and the beta_he sweep): per line its B/rho and 1/beta_he, both estimates with
    their intervals or bounds, the theory and its branch, and the transition S_c minus the
    theory's (its interval is the estimate's: the theory has none)."""
    lev = f"{100 * float(pairs[0][0].attrs.get('level', 0.9)):g} %"
    rows = [f"| ρ_g (kg/m³) | B (J) | B/ρ (J m³/kg) | 1/β_he | μ | α (°) | transition S_c/d "
            f"[{lev}] | Appendix A S_c/d [{lev}] | theory S_c/d (branch) | transition − "
            "theory | runs |", "|---|---|---|---|---|---|---|---|---|---|---|"]
    for crit, heights in pairs:
        rho = float(crit.attrs["theory_rho_g"])
        for B in crit["B"].values:
            for mu in crit["mu"].values:
                c = crit.sel(mu=mu, B=B)
                r = _row(c, heights.sel(mu=mu, B=B))
                rows.append(
                    f"| {rho:g} | {B:.3g} | {B / rho:.2g} | {1 / float(c['beta_he']):.3g} | "
                    f"{mu:g} | {r['alpha']:.1f} | {r['tr']} | {r['app']} | "
                    f"{r['theory_cell']} | {_versus_theory(*r['transition'], r['theory'])} | "
                    f"{r['n_ok']} |")
    return "\n".join(rows) + "\n"
