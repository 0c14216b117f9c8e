"""The compression study's table (standing columns under a plate: peak stress, failure
mode, S_i/S_c), and rigid rings and a helix against strings on the same pours; its dataset
is its kind's (kinds/compression.py)."""

from __future__ import annotations

import math

import numpy as np
import xarray as xr


def compression_table(ds: xr.Dataset, critical: xr.Dataset) -> str:
    """The compression table of docs/compression.md (markdown): per run, by mu, spacing
    and loops, the column's H_f/H_i before the plate came ('collapsed' below gamma: the
    plate then pressed a partly fallen column), the peak plate stress ('>=' where only a
    bound), the strain there, the failure mode, grains escaped, the largest bond tension
    and the CPU time."""
    from .figures.compression_peak import spacing_over_s_c
    from .kinds.compression import forms

    x = spacing_over_s_c(ds, critical)
    form = forms(ds)
    rank = np.array([FORM_ORDER.index(f) for f in form])
    modes = str(ds["failure_mode"].attrs["flag_meanings"]).split()
    head = ("| μ | S_i/d | S_i/S_c | loops | seed | H_f/H_i before | peak stress [kPa] | "
            "strain at peak | failure | grains escaped | max bond tension [N] | CPU [s] |\n"
            "|---|---|---|---|---|---|---|---|---|---|---|---|\n")
    rows = []
    order = np.lexsort((ds["seed"].values, rank, ds["S_i"].values, ds["mu"].values))
    for k in order:
        r = ds.isel(run=int(k))
        loops = {"rigid_rings": "rigid rings",
                 "helix": f"helix (B = {float(r['B']):g} J)"}.get(
                     form[k], f"strings (B = {float(r['B']):g} J)")
        if str(r["status"].values) != "ok":
            rows.append(f"| {float(r['mu']):g} | {float(r['S_i']):g} | {x[k]:.2f} | {loops} | "
                        f"{int(r['seed'])} | {str(r['status'].values)} | | | | | | |")
            continue
        stood = int(r["stood"])
        peak = float(r["peak_stress"]) / 1e3
        peak_s = (f"≥ {peak:.1f}" if float(r["peak_is_bound"]) == 1 else f"{peak:.1f}")
        tension = float(r["max_bond_tension"])
        rows.append(
            f"| {float(r['mu']):g} | {float(r['S_i']):g} | {x[k]:.2f} | {loops} | "
            f"{int(r['seed'])} | {float(r['H_f_over_H_i']):.3f}"
            f"{'' if stood else ' (collapsed)'} | {peak_s} | "
            f"{float(r['strain_at_peak']):.3f} | "
            f"{modes[int(r['failure_mode'])].replace('_', ' ')} | "
            f"{int(r['grains_escaped'])} | {'–' if not np.isfinite(tension) else f'{tension:.1f}'}"
            f" | {float(r['cpu_seconds']):.0f} |")
    return (head + "\n".join(rows) + "\n" + _pairs_table(rigid_vs_strings(ds))
            + _pairs_table(paired_with_strings(ds, "helix"), "helix"))


PAIR_EVEN = 0.1  # |log10 ratio| below which a pair counts as even (a factor 1.26)
FORM_ORDER = ("strings", "rigid_rings", "helix")


def rigid_vs_strings(ds: xr.Dataset) -> list[dict]:
    """Rigid rings against strings on the same pour (paired_with_strings)."""
    return paired_with_strings(ds, "rigid_rings")


def paired_with_strings(ds: xr.Dataset, form: str) -> list[dict]:
    """Columns of ``form`` (rigid_rings, helix) against strings on the same pour (mu, S_i,
    seed): the largest stress each column bore up to the strain both reached (a peak that
    is only a bound compares like with like only there), their ratio and the verdict
    (``form`` / even / strings). The ratio keeps the key ``rigid`` for the other form."""
    from .kinds.compression import forms

    strain, stress = ds["strain"].values, ds["stress"].values
    f = forms(ds)
    rigid, strings = f == form, f == "strings"
    ok = ds["status"].values == "ok"
    key = list(zip(ds["mu"].values.round(6), ds["S_i"].values.round(6), ds["seed"].values,
                   strict=True))
    out = []
    for i in np.flatnonzero(rigid & ok):
        js = [j for j in np.flatnonzero(strings & ok) if key[j] == key[i]]
        if not js:
            continue
        j = js[0]
        e = min(np.nanmax(strain[i]), np.nanmax(strain[j]))
        s_r = float(np.nanmax(np.where(strain[i] <= e, stress[i], np.nan)))
        s_s = float(np.nanmax(np.where(strain[j] <= e, stress[j], np.nan)))
        lr = math.log10(max(s_r, 1e-9) / max(s_s, 1e-9))
        out.append({"mu": float(key[i][0]), "S_i": float(key[i][1]), "seed": int(key[i][2]),
                    "strain": float(e), "rigid": s_r, "strings": s_s, "ratio": 10**lr,
                    "stood": (int(ds["stood"].values[i]), int(ds["stood"].values[j])),
                    "verdict": ("even" if abs(lr) < PAIR_EVEN else
                                "rigid" if lr > 0 else "strings")})
    return out


def sign_test(wins: int, losses: int) -> float:
    """Two-sided binomial sign test: the chance of a split at least this uneven if either
    side were as likely to bear more (ties left out)."""
    n, k = wins + losses, max(wins, losses)
    if n == 0:
        return 1.0
    tail = sum(math.comb(n, m) for m in range(k, n + 1)) / 2**n
    return min(1.0, 2 * tail)


def _pairs_table(pairs: list[dict], form: str = "rigid_rings") -> str:
    if not pairs:
        return ""
    name, short, verb = {"rigid_rings": ("rigid rings", "rings", "bear"),
                         "helix": ("a helix", "helix", "bears")}[form]
    head = (f"\n| μ | S_i/d | seed | strain compared | {name} [kPa] | strings [kPa] | "
            f"{short} / strings | bears more |\n|---|---|---|---|---|---|---|---|\n")
    rows = []
    for q in sorted(pairs, key=lambda q: (q["mu"], q["S_i"], q["seed"])):
        fell = {(1, 1): "", (1, 0): " (strings had collapsed)",
                (0, 1): f" ({short} had collapsed)", (0, 0): " (both had collapsed)"}[q["stood"]]
        verdict = short if q["verdict"] == "rigid" else q["verdict"]
        rows.append(f"| {q['mu']:g} | {q['S_i']:g} | {q['seed']} | {q['strain']:.3f} | "
                    f"{q['rigid'] / 1e3:.1f} | {q['strings'] / 1e3:.1f} | {q['ratio']:.2g} | "
                    f"{verdict}{fell} |")
    n = {v: sum(q["verdict"] == v for q in pairs) for v in ("rigid", "even", "strings")}
    foot = (f"\n{name[0].upper() + name[1:]} {verb} more in {n['rigid']} of {len(pairs)} pairs, "
            f"strings in {n['strings']}, {n['even']} even (within a factor "
            f"{10**PAIR_EVEN:.2f}); two-sided sign test p = "
            f"{sign_test(n['rigid'], n['strings']):.2g}.\n")
    return head + "\n".join(rows) + "\n" + foot
