"""The helix column (the paper's Fig. 5c): its critical pitch against the loops' S_c, and
what an uncoiling takes per turn. Pure functions of critical_spacing.nc (loops and helix)
and helix_uncoil.nc; the docs blocks draw from them."""

from __future__ import annotations

import numpy as np
import xarray as xr

from .findings_pedestal import READINGS, _num, s_c

# what a release did, by the height it lost (in pitches): held (< 0.5), took one layer
# (0.5 - 1.5), or set off an avalanche of several (> 1.5)
LAYER = (0.5, 1.5)


def helix_table(loops: xr.Dataset, helix: xr.Dataset) -> str:
    """Per (mu, B) line the helix ran: the strings' S_c (the main study's, at its first B)
    and the helix's critical pitch, by each reading (90 % profile intervals, or bounds)."""
    B_loops = float(loops["B"].values[0])
    head = (f"| μ | helix B [J] (strings: {B_loops:g} J) | helix seeds | " + " | ".join(
        f"strings S_c / d {v} | helix P_c / d {v}" for v in READINGS.values())
        + " | helix seeds' brackets by escape / d |")
    out = [head, "|" + "---|" * (4 + 2 * len(READINGS))]
    for mu in helix["mu"].values:
        for B in helix["B"].values:
            h = helix.sel(mu=mu, B=B)
            if int(h["n_seeds"]) == 0:
                continue
            cells = []
            for rd in READINGS:
                cells += [_num(s_c(loops, float(mu), B_loops, rd)),
                          _num(s_c(helix, float(mu), float(B), rd))]
            lo, hi = (h[f"S_c_escape_seed_{e}_over_d"].values for e in ("lo", "hi"))
            brackets = ", ".join(f"[{a:g}, {b:g}]" for a, b in zip(lo, hi, strict=True)
                                 if np.isfinite(a) or np.isfinite(b))
            out.append(f"| {float(mu):g} | {float(B):g} | {int(h['n_seeds'])} | "
                       + " | ".join(cells) + f" | {brackets} |")
    return ("\n".join(out) + "\n\nA seed's bracket: the largest pitch it stood at and "
            "the smallest it fell at (NaN: it stood, or fell, at every pitch). With both "
            "seeds in one bracket the switch points' spread is not identified, and the "
            "estimate is a bound.\n")


def release_kinds(drops: np.ndarray) -> dict:
    """How many releases held, took one layer, or set off an avalanche (LAYER)."""
    d = np.asarray(drops, float)
    d = d[np.isfinite(d)]
    return {"held": int(np.sum(d < LAYER[0])),
            "one_layer": int(np.sum((d >= LAYER[0]) & (d <= LAYER[1]))),
            "avalanche": int(np.sum(d > LAYER[1]))}


def uncoil_table(ds: xr.Dataset) -> str:
    """Per uncoiling run: the turns, the height once it stood, what each release did (in
    pitches lost), the turns released before the first layer went, and its CPU."""
    out = ["| μ | pitch / d | seed | turns | H settled / H_i | height lost a release / pitch "
           "| held, one layer, avalanche | turns off before the first layer went | "
           "H_f / H_i | CPU-s |", "|" + "---|" * 10]
    for k in np.flatnonzero(ds["status"].values == "ok"):
        x = ds.isel(run=k)
        drops = x["drop_over_pitch"].values
        drops = drops[np.isfinite(drops)]
        kinds = release_kinds(drops)
        went = np.flatnonzero(drops >= LAYER[0])
        first = str(int(went[0]) + 1) if len(went) else f"none of {len(drops)}"
        out.append(
            f"| {float(x['mu']):g} | {float(x['pitch_over_d']):g} | {int(x['seed'])} | "
            f"{int(x['n_turns'])} | {float(x['H_settled_over_H_i']):.3f} | "
            f"{' '.join(f'{v:.2f}' for v in drops)} | {kinds['held']}, {kinds['one_layer']}, "
            f"{kinds['avalanche']} | {first} | {float(x['H_f_over_H_i']):.3f} | "
            f"{float(x['cpu_seconds']):.0f} |")
    return ("\n".join(out) + f"\n\nA release holds below {LAYER[0]:g} pitch of height lost, "
            f"takes one layer from {LAYER[0]:g} to {LAYER[1]:g}, and sets off an avalanche "
            f"above {LAYER[1]:g}. Layer by layer, as the paper saw it, is one layer a turn.\n")


def torsion_table(bench: dict) -> str:
    """benchmarks/helix_torsion.py: loops and the helix (no torsion, scaled torsion) on the
    small column, side by side."""
    out = ["| B [J] | seed | loops H_f / H_i | " + " | ".join(
        f"helix, {_torsion(t)}: H_f / H_i (kept)" for t in _scales(bench)) + " | step, "
        "loops → helix at each torsion [µs] |", "|" + "---|" * (4 + len(_scales(bench)))]
    rows = bench["rows"]
    for B, seed in sorted({(r["B"], r["seed"]) for r in rows}):
        sel = [r for r in rows if r["B"] == B and r["seed"] == seed]
        col = next(r for r in sel if r["scene"] == "column")
        hx = {r["torsion_stiffness_scale"]: r for r in sel if r["scene"] == "helix"}
        steps = " → ".join(f"{1e6 * x['dt']:.2f}" for x in [col, *[hx[t] for t in
                                                                    _scales(bench)]])
        out.append(f"| {B:g} | {seed} | {col['H_f_over_H_i']:.3f} | " + " | ".join(
            f"{hx[t]['H_f_over_H_i']:.3f} ({hx[t]['kept']:.2f})" for t in _scales(bench))
            + f" | {steps} |")
    return ("\n".join(out) + f"\n\nμ = {bench['mu']:g}, pitch = S_i = {bench['pitch']:g} d, "
            "on the small column (R_mold 2.5 cm, H_i 6 cm).\n")


def _scales(bench: dict) -> list[float]:
    return sorted({r["torsion_stiffness_scale"] for r in bench["rows"]
                   if r["scene"] == "helix"})


def _torsion(t: float) -> str:
    return "no torsion" if t == 0 else f"torsion {t:g} GJ"


def compression_torsion_table(bench: dict) -> str:
    """benchmarks/helix_compression.py: the strings and the stiff helix at each torsion
    scale under the plate, on the small column, side by side."""
    out = ["| seed | column | torsion [GJ] | H_f / H_i before the plate | peak stress [kPa] | "
           "failure | step [µs] | CPU-s |", "|" + "---|" * 8]
    for r in sorted(bench["rows"], key=lambda r: (r["seed"], r["scene"] != "compression",
                                                   r["torsion_stiffness_scale"] or 0)):
        what = ("strings" if r["scene"] == "compression" else "helix") + f", B {r['B']:g} J"
        t = "–" if r["torsion_stiffness_scale"] is None else f"{r['torsion_stiffness_scale']:g}"
        if r["status"] != "ok":
            out.append(f"| {r['seed']} | {what} | {t} | {r['status']} | | | | |")
            continue
        peak = f"{'≥ ' if r['peak_is_bound'] else ''}{r['peak_stress'] / 1e3:.3g}"
        out.append(f"| {r['seed']} | {what} | {t} | {r['H_f_over_H_i']:.3f} | {peak} | "
                   f"{r['failure_mode']} | {1e6 * r['dt']:.2f} | {r['cpu_s']:.0f} |")
    return ("\n".join(out) + f"\n\nμ = {bench['mu']:g}, spacing = pitch = {bench['pitch']:g} "
            "d, on the small column (R_mold 2.5 cm, H_i 6 cm); the plate at 0.01 m/s to "
            "strain 0.08. ≥: the column still bore its largest stress at the end.\n")


STRAINS = (0.005, 0.01, 0.02, 0.04, 0.08)  # where the compression table samples a curve


def envelope(strain: np.ndarray, stress: np.ndarray, at=STRAINS) -> np.ndarray:
    """The largest stress a column bore up to each strain in ``at`` (NaN past its end, with
    1 % of slack: a plate stopped at strain_max ends within a row of it): a stress-strain
    curve sampled robustly (a slip does not hide what it bore before)."""
    ok = np.isfinite(strain) & np.isfinite(stress)
    e, s = strain[ok], stress[ok]
    out = np.full(len(at), np.nan)
    for k, x in enumerate(at):
        if len(e) and e.max() >= 0.99 * x:
            out[k] = s[e <= x].max() if (e <= x).any() else np.nan
    return out


def compression_table(ds: xr.Dataset, critical: xr.Dataset) -> str:
    """A helix and strings under the plate on the same pours (compression.nc of
    config/compression_helix.yaml): per run its stress-strain curve sampled at STRAINS
    (envelope), its peak, failure mode and largest bond tension; then each helix against
    its strings at the strain both reached (compression_data.paired_with_strings)."""
    from .compression_data import _pairs_table, paired_with_strings
    from .figures.compression_peak import spacing_over_s_c
    from .kinds.compression import forms

    form = forms(ds)
    x = spacing_over_s_c(ds, critical)
    modes = str(ds["failure_mode"].attrs["flag_meanings"]).split()
    out = ["| μ | S_i / d (/ S_c) | seed | column | H_f / H_i before | " + " | ".join(
        f"stress to strain {e:g} [kPa]" for e in STRAINS) + " | peak [kPa] | failure | "
        "max bond tension [N] | CPU-s |", "|" + "---|" * (9 + len(STRAINS))]
    order = np.lexsort((form != "strings", ds["seed"].values, ds["S_i"].values,
                        ds["mu"].values))
    for k in order:
        r = ds.isel(run=int(k))
        what = f"{form[k].replace('_', ' ')}, B {float(r['B']):g} J"
        if str(r["status"].values) != "ok":
            out.append(f"| {float(r['mu']):g} | {float(r['S_i']):g} | {int(r['seed'])} | "
                       f"{what} | {str(r['status'].values)} |" + " |" * (4 + len(STRAINS)))
            continue
        env = envelope(r["strain"].values, r["stress"].values)
        peak = f"{'≥ ' if int(r['peak_is_bound']) else ''}{float(r['peak_stress']) / 1e3:.3g}"
        stood = "" if int(r["stood"]) else " (fallen)"
        out.append(
            f"| {float(r['mu']):g} | {float(r['S_i']):g} ({x[k]:.2f}) | {int(r['seed'])} | "
            f"{what} | {float(r['H_f_over_H_i']):.3f}{stood} | "
            + " | ".join("–" if not np.isfinite(v) else f"{v / 1e3:.3g}" for v in env)
            + f" | {peak} | {modes[int(r['failure_mode'])].replace('_', ' ')} | "
            f"{float(r['max_bond_tension']):.3g} | {float(r['cpu_seconds']):.0f} |")
    return ("\n".join(out) + "\n\nS_c: the main study's by its transition, at the strings' "
            "B. Stress to a strain: the largest the column bore up to it (– : the plate "
            "stopped before). ≥: the column still bore its largest stress at the end.\n"
            + _pairs_table(paired_with_strings(ds, "helix"), "helix"))
