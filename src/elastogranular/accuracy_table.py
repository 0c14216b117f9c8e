"""The accuracy-cost study's tables (markdown), from accuracy_cost.nc."""

from __future__ import annotations

import numpy as np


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
    each target); then what the dataset says of itself (partial, references, cost)."""
    return ("\n".join(_estimates_rows(ds) + [""] + _budget_rows(ds)) + "\n\n"
            + "\n".join(_notes(ds)) + "\n")


def _estimate_cells(y, v, ds, k: str) -> tuple[str, str, str, str]:
    """One (variant, line)'s transition, Appendix A, and ΔS_c against its reference and
    against the base."""
    tr = _estimate(*(float(y[f"S_c_transition{s}"]) for s in ("_over_d", "_lo_over_d",
                   "_hi_over_d")), str(y["S_c_transition_bound"].values),
                   float(y["S_c_transition_bound_over_d"]))
    ap = _estimate(*(float(y[f"S_c_appendix_A{s}"]) for s in ("_over_d", "_lo_over_d",
                   "_hi_over_d")), str(y["S_c_appendix_A_bound"].values),
                   float(y["S_c_appendix_A_bound_over_d"]))
    dd, db = ("(itself)" if v == ds.attrs[against] else _signed(
        *(float(y[f"dS_c_vs_{against}{s}"]) for s in ("_over_d", "_lo_over_d", "_hi_over_d")),
        str(y[f"dS_c_vs_{against}_bound"].values),
        float(y[f"dS_c_vs_{against}_bound_over_d"])) for against in (f"{k}_reference", "base"))
    return tr, ap, dd, db


def _estimates_rows(ds) -> list[str]:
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
            tr, ap, dd, db = _estimate_cells(y, v, ds, k)
            c = float(y["core_seconds_per_chain"])
            cr = (float(ds.sel(variant=ref, line=ln)["core_seconds_per_chain"]) / c
                  if ref in ds["variant"].values else np.nan)
            out.append(f"| `{v}` | {part} | {'yes' if int(x['paired']) else 'no'} | "
                       f"μ = {float(y['mu']):g} | {tr} | {ap} | {dd} | {db} | "
                       f"{_num(c / 60, '.1f')} | "
                       f"{_num(cr, '.1f')}× |")
    return out


def _budget_rows(ds) -> list[str]:
    tg = ds["target"].values
    out = ["| variant | line | total S_c error [90 %] (own part + the base's other) | "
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
    return out


def _notes(ds) -> list[str]:
    ref = ds.attrs["numerics_reference"]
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
    return notes
