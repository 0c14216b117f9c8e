"""The docs' findings from the default study's side files: the compression study's summary
and rate check, the light-grain and effects benchmarks, the accuracy study's brackets, the
piles, the shared-pour comparison and a study's cost. Pure functions of datasets and dicts
(docs_blocks.py says which block of which page each one writes).
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from . import shards


def _g(x: float) -> str:
    return f"{x:.3g}"


def _int(x: float) -> str:
    return f"{int(x):,}".replace(",", " ")


def light_grains_table(rows: list[dict]) -> str:
    """benchmarks/light_grains.py: one paper-size column per grain and numerics case."""
    out = ["| grains, numerics | dt [s] (set by) | E_g scale | bead mass scale | steps (+ pour) "
           "| CPU-s with its pour | H_f/H_i |", "|" + "---|" * 7]
    for r in rows:
        out.append(f"| {r['case']} | {r['dt']:.3g} ({r['limited_by'].replace('_', ' ')}) | "
                   f"{r['E_g_scale']:.3g} | {r['bead_mass_scale']:g} | {_int(r['steps'])} "
                   f"(+ {_int(r['pour_steps'])}) | "
                   f"{r['cpu_seconds'] + r['pour_cpu_seconds']:.0f} | {r['H_f_over_H_i']:.3f} |")
    glass, light, knobs = rows[0], rows[1], rows[-1]

    def cost(r):
        return r["cpu_seconds"] + r["pour_cpu_seconds"]

    out.append(f"\nThe physical knobs make the light-grain column {cost(light) / cost(knobs):.1f}× "
               f"cheaper, still {cost(knobs) / cost(glass):.1f}× the glass one.")
    return "\n".join(out) + "\n"


def _bracket(lo: float, hi: float, kind: str) -> str:
    if kind == "not run":
        return "–"
    if kind == "all_fall":
        return f"< {_g(hi)}" if np.isfinite(hi) else "falls"
    if kind == "all_stand":
        return f"> {_g(lo)}" if np.isfinite(lo) else "stands"
    return f"{_g(lo)}–{_g(hi)}"


def accuracy_brackets(ds: xr.Dataset) -> str:
    """The accuracy study's per-seed brackets (where each packing switches under each
    variant) and each variant's CPU seconds a column (its runs' mean per seed: min–max)."""
    seeds = [int(s) for s in ds["seed"].values]
    out = ["| variant | line | " + " | ".join(f"seed {s}" for s in seeds)
           + " | CPU-s a column (each seed's mean, min–max) |", "|" + "---|" * (3 + len(seeds))]
    for v in ds["variant"].values:
        for line in ds["line"].values:
            x = ds.sel(variant=v, line=line)
            kinds = [str(k) for k in x["seed_bracket_kind"].values]
            if all(k == "not run" for k in kinds):
                continue
            cells = [_bracket(float(a), float(b), k) for a, b, k in zip(
                x["seed_bracket_lo_over_d"].values, x["seed_bracket_hi_over_d"].values, kinds,
                strict=True)]
            n = x["n_runs"].values.astype(float)
            per = np.where(n > 0, x["core_seconds"].values / np.where(n > 0, n, 1), np.nan)
            mu = line.split("_")[0].removeprefix("mu")
            out.append(f"| `{v}` | μ = {float(mu):g} | " + " | ".join(cells)
                       + f" | {_range(per, '.0f')} |")
    return "\n".join(out) + "\n"


def effects_cost_table(rows: list[dict]) -> str:
    """benchmarks/effects_cost.py: each scene with only its effects against the same run
    with every effect on (equivalent physics)."""
    out = ["| case | μ | S_i/d | wall s, its effects | wall s, every effect | ratio (wall) | "
           "ratio (steps/s) | H_f/H_i, its effects / every effect |", "|" + "---|" * 8]
    for r in rows:
        n, a = r["needed"], r["all_on"]
        out.append(f"| {r['case']} | {r['mu']:g} | {r['S_i']:g} | {n['wall_s']:.1f} | "
                   f"{a['wall_s']:.1f} | {r['wall_ratio']:.2f}× | {r['steps_per_s_ratio']:.2f}× | "
                   f"{n['H_f_over_H_i']:.2f} / {a['H_f_over_H_i']:.2f} |")
    return "\n".join(out) + "\n"


def repose_table(ds: xr.Dataset, level: float = 0.9) -> str:
    """The piles' angle of repose per mu: the seed mean with its t-interval over piles,
    against arctan mu (what the theory assumes)."""
    from scipy import stats

    out = [f"| μ | piles | angle of repose (°) [{100 * level:.0f} % t-interval] | "
           "arctan μ (°) |", "|---|---|---|---|"]
    for mu in ds["mu"].values:
        a = ds["repose_angle"].sel(mu=mu).values
        a = a[np.isfinite(a)]
        arct = float(ds["arctan_mu"].sel(mu=mu))
        if a.size == 0:
            cell = "no flank to fit"
        elif a.size == 1:
            cell = f"{a[0]:.1f}"
        else:
            h = stats.t.ppf(0.5 + level / 2, a.size - 1) * a.std(ddof=1) / np.sqrt(a.size)
            cell = f"{a.mean():.1f} [{a.mean() - h:.1f}, {a.mean() + h:.1f}]"
        n_runs = int((ds["status"].sel(mu=mu).values != "missing").sum())
        out.append(f"| {mu:g} | {n_runs} | {cell} | {arct:.1f} |")
    return "\n".join(out) + "\n"


def _est(e: dict, key: str) -> str:
    b = e.get(f"{key}_bound") or ["", np.nan]
    if b[0]:
        return f"{b[0]} {b[1]:.2f}"
    v, lo, hi = e[key]
    return f"{v:.2f} [{lo:.2f}, {hi:.2f}]" if np.isfinite(v) else "n/a"


def _wall(s: float) -> str:
    return f"{int(s // 60)} min {int(s % 60)} s"


def shared_pour_table(b: dict) -> str:
    """benchmarks/shared_pour.py's comparison: the default study poured inline on a fixed
    grid against shared pours and refinement (cost, both estimates, and where the two
    protocols' heights agree within their seed spread)."""
    ci, cs, cr = b["cost_inline"], b["cost_shared_start_grid"], b["cost_shared_refined"]
    out = ["| | before: inline pour, fixed grid | after: shared pour, refined |", "|---|---|---|",
           f"| runs | {ci['runs']} | {cr['runs']} + {cr['pours']} pours |",
           f"| wall time, `snakemake --cores 2` | {_wall(b['wall_inline_s'])} | "
           f"{_wall(b['wall_shared_s'])} |",
           f"| LAMMPS steps | {ci['steps']:.3g} | {cr['steps']:.3g} (start grid: "
           f"{cs['steps']:.3g}, {-100 * b['steps_saving_start_grid']:+.1f} %) |",
           f"| core-seconds (LAMMPS) | {ci['core_s']:.0f} | {cr['core_s']:.0f} (start grid: "
           f"{cs['core_s']:.0f}, {100 * (cs['core_s'] / ci['core_s'] - 1):+.0f} %) |"]
    for a, c in zip(b["estimates"]["inline"], b["estimates"]["shared_refined"], strict=True):
        for key, what in (("transition", "transition [90 %]"), ("appendix_a", "Appendix A")):
            out.append(f"| μ = {a['mu']:g}: {what} | {_est(a, key)} | {_est(c, key)} |")
    agree = b["agreement"]
    ok = [r for r in agree if r["within_spread"]]
    out.append(f"\nH_f/H_i agrees within the seeds' spread at {len(ok)} of the {len(agree)} "
               "start-grid (μ, S_i)" + ("; not at " + ", ".join(
                   f"μ = {r['mu']:g}, S_i = {r['S_i_d']:g} d ({r['inline_mean']:.3f} ± "
                   f"{r['inline_sd']:.3f} inline, {r['shared_mean']:.3f} ± "
                   f"{r['shared_sd']:.3f} shared)" for r in agree if not r["within_spread"])
                   if len(ok) < len(agree) else "") + ".")
    return "\n".join(out) + "\n"


def study_cost_line(heights: xr.Dataset) -> str:
    """What a gathered study's heights.nc records it cost: columns, pours, rounds, CPU."""
    n, cpu, pours = shards.cost(heights)
    r = heights["round"].values
    start, rounds = int((r == 0).sum()), int(r.max())
    n_pours = int(np.isfinite(heights["pour_cpu_seconds"].max("S_i").values).sum())
    return (f"{n} columns on {n_pours} pours ({start} start columns, then {rounds} "
            f"refinement rounds): {(cpu + pours) / 3600:.2f} core-hours of CPU, "
            f"{pours / 3600:.2f} of them the pours'.\n")


def compression_summary(ds: xr.Dataset) -> str:
    """What the compression dataset says beyond its table: how many peaks are bounds, the
    strings' largest bond tension and strain, the inertial numbers, the cost."""
    from .kinds.compression import forms

    form = forms(ds)
    bound = int(np.nansum(ds["peak_is_bound"].values))
    s = form == "strings"
    lines = [f"- {bound} of the {ds.sizes['run']} runs end still bearing their largest stress "
             "(their peak is a lower bound).",
             "- The strings' largest bond tension is "
             f"{np.nanmax(ds['max_bond_tension'].values[s]):.3g} N, "
             f"{100 * np.nanmax(ds['max_bond_strain_load'].values[s]):.1f} % strain at the "
             "simulated EA.",
             f"- Inertial number: {_range(ds['inertial_number_weight'].values)} at the "
             f"standing columns' own weight stress, {_range(ds['inertial_number_peak'].values)} "
             "at the peaks."]
    if (form == "helix").any():
        h = form == "helix"
        lines.append("- The helix's largest bond tension is "
                     f"{np.nanmax(ds['max_bond_tension'].values[h]):.3g} N, "
                     f"{100 * np.nanmax(ds['max_bond_strain_load'].values[h]):.1f} % strain.")
    for name, sel in (("string", s), ("rigid-ring", form == "rigid_rings"),
                      ("helix", form == "helix")):
        if sel.any():
            cpu = ds["cpu_seconds"].values[sel]
            lines.append(f"- Cost: {np.nanmean(cpu):.0f} CPU-s a {name} run on average "
                         f"({_range(cpu)}), dt {_range(ds['dt'].values[sel])} s.")
    lines.append(f"- All {ds.sizes['run']} runs: {np.nansum(ds['cpu_seconds'].values):.0f} CPU-s.")
    return "\n".join(lines) + "\n"


def rate_check_table(check: xr.Dataset, main: xr.Dataset) -> str:
    """The same columns at two plate speeds (the same pours): the peak stress (a bound where
    the run ended still bearing it) and the grains escaped, each check run beside its
    main-study twin."""
    from .kinds.compression import forms

    main_form, check_form = forms(main), forms(check)
    out = ["| μ | S_i/d | seed | plate speed (m/s) | H_f/H_i | peak stress (kPa) | "
           "at strain | grains escaped |", "|" + "---|" * 8]
    for k in range(check.sizes["run"]):
        c = check.isel(run=k)
        twin = [j for j in range(main.sizes["run"]) if main_form[j] == check_form[k]
                and np.isclose(float(main["mu"][j]), float(c["mu"]))
                and np.isclose(float(main["S_i"][j]), float(c["S_i"]))
                and int(main["seed"][j]) == int(c["seed"])]
        for x in [c] + [main.isel(run=j) for j in twin]:
            out.append(f"| {float(x['mu']):g} | {float(x['S_i']):g} | {int(x['seed'])} | "
                       f"{float(x['plate_speed']):g} | {float(x['H_f_over_H_i']):.3f} | "
                       f"{'≥ ' if int(x['peak_is_bound']) else ''}"
                       f"{float(x['peak_stress']) / 1e3:.3g} | {float(x['strain_at_peak']):.3f} | "
                       f"{int(x['grains_escaped'])} |")
    return "\n".join(out) + "\n"


def _range(v, fmt: str = ".3g") -> str:
    v = np.asarray(v, float)
    v = v[np.isfinite(v)]
    if not v.size:
        return "–"
    lo, hi = f"{v.min():{fmt}}", f"{v.max():{fmt}}"
    return lo if lo == hi else f"{lo}–{hi}"
