"""What accuracy costs in time: the variants of the accuracy-cost study and their scores.

Pure functions. ``plan`` turns the study's config block into the simulations it needs
(one row per run: size, variant, case, seed and the run's blocks); ``score`` turns their
records into one Dataset: per variant and case H_f/H_i, its error against the reference
preset, core-seconds and steps; per variant the worst error, the cost ratio to the
reference, the S_c on the critical line and its shift, and whether it is on the Pareto
front; the early-stop saving; and the full-size check of the ranking.

Variants:
- a preset (``presets``), e.g. reference, standard, fast;
- ``<base>+<knob>_<value>``: the base preset with one numerics knob moved alone;
- ``<base>+seeds_<n>``: the base preset with n seeds (seed means; cost summed). It reuses
  the base preset's runs at seeds 1..n, which also give each case's seed spread: the
  physical noise floor that no numerics error below it can be told from.
"""

from __future__ import annotations

import json
from collections.abc import Callable

import numpy as np
import xarray as xr

from . import __version__, params, presets, provenance

SIZES = ("reduced", "full_size")


def variant_id(base: str, knob: str | None = None, value=None) -> str:
    """The one place a variant becomes a string (paths, wildcards, coordinates)."""
    return base if knob is None else f"{base}+{knob}_{value:g}"


def variants(cfg: dict) -> list[dict]:
    """Every variant of the study: presets first, then knobs moved alone from ``base``.

    Raises ParameterError naming the key for an unknown preset or knob, or a knob value
    out of its allowed range.
    """
    base = cfg["base"]
    # sim: the folder of the variant's runs (a +seeds variant reuses its preset's)
    out = [{"id": variant_id(p), "sim": p, "preset": p, "numerics": {}, "knob": "",
            "value": np.nan, "n_seeds": 1} for p in cfg["presets"]]
    for p in [base, cfg["reference"], *cfg["presets"]]:
        presets.numerics(p)  # unknown preset -> ParameterError
    base_num = presets.numerics(base)
    for knob, values in cfg.get("knobs", {}).items():
        if knob == "seeds":
            for n in values:
                if int(n) < 2:
                    raise params.ParameterError(f"accuracy_cost.knobs.seeds = {n!r}: allowed "
                                                "n >= 2 (one seed is the base preset itself)")
                out.append({"id": variant_id(base, "seeds", int(n)), "sim": base,
                            "preset": base, "numerics": {}, "knob": "seeds",
                            "value": float(n), "n_seeds": int(n)})
            continue
        if knob not in params.NUMERICS:
            raise params.ParameterError(f"accuracy_cost.knobs.{knob} is not a numerics key; "
                                        f"allowed: {sorted(params.NUMERICS)} or seeds")
        for v in values:
            checked = params.validate({knob: v})[knob]
            if checked == base_num[knob]:
                continue  # the base preset itself
            vid = variant_id(base, knob, checked)
            out.append({"id": vid, "sim": vid, "preset": base, "numerics": {knob: checked},
                        "knob": knob, "value": float(checked), "n_seeds": 1})
    ids = [v["id"] for v in out]
    if len(set(ids)) != len(ids):
        raise params.ParameterError(f"accuracy_cost: duplicate variants in {ids}")
    if cfg["reference"] not in ids:
        raise params.ParameterError(f"accuracy_cost.reference = {cfg['reference']!r} must be "
                                    f"one of accuracy_cost.presets {cfg['presets']}")
    return out


def cases(case_list: list[dict]) -> list[dict]:
    return [{"case": params.case_id(float(c["mu"]), float(c["B"]), float(c["S_i"])),
             "mu": float(c["mu"]), "B": float(c["B"]), "S_i": float(c["S_i"])}
            for c in case_list]


def _size_cfg(cfg: dict, size: str) -> tuple[dict, list[dict], list[dict]] | None:
    """(scene overrides, cases, variants) of one study size, or None if not configured."""
    vs = variants(cfg)
    if size == "reduced":
        return cfg.get("scene", {}), cases(cfg["cases"]), vs
    full = cfg.get("full_size")
    if not full:
        return None
    pick = full.get("variants", "all")
    if pick != "all":
        unknown = sorted(set(pick) - {v["id"] for v in vs})
        if unknown:
            raise params.ParameterError(f"accuracy_cost.full_size.variants {unknown} are not "
                                        f"variants of the study; allowed: {[v['id'] for v in vs]}")
        vs = [v for v in vs if v["id"] in pick or v["id"] == cfg["reference"]]
    return full.get("scene", {}), cases(full["cases"]), vs


def plan(cfg: dict, scene: dict | None = None) -> list[dict]:
    """The simulations the study needs, one dict per run (size, sim, run_id, sweep, blocks).

    ``sim`` names the run's folder: the variant, except that ``+seeds_n`` variants share
    the base preset's runs. ``scene`` holds the study-wide physical overrides (the config's
    ``scene:``); each size adds its own on top.
    """
    rows: dict[tuple, dict] = {}

    def add(size, extra_scene, v, c, seed):
        run = params.run_id(c["mu"], c["B"], c["S_i"], seed)
        rows[(size, v["sim"], run)] = {
            "size": size, "sim": v["sim"], "run_id": run, "case": c["case"], "mu": c["mu"],
            "B": c["B"], "S_i": c["S_i"], "seed": seed,
            "blocks": {"preset": v["preset"], "scene": {**(scene or {}), **extra_scene},
                       "numerics": dict(v["numerics"])}}

    for size in SIZES:
        sc = _size_cfg(cfg, size)
        if sc is None:
            continue
        extra_scene, cs, vs = sc
        for v in vs:
            for c in cs:
                for seed in range(1, v["n_seeds"] + 1):
                    add(size, extra_scene, v, c, seed)
    # the reference at another seed on a few cases: its own packing-to-packing spread
    ref = next(v for v in variants(cfg) if v["id"] == cfg["reference"])
    for c in _reference_seed_cases(cfg):
        add("reduced", cfg.get("scene", {}), ref, c, int(cfg["reference_seeds"]["seed"]))
    return list(rows.values())


def _reference_seed_cases(cfg: dict) -> list[dict]:
    """The cases of ``reference_seeds``, each checked to be one of the study's cases."""
    extra = cfg.get("reference_seeds") or {}
    known = {c["case"] for c in cases(cfg["cases"])}
    out = cases(extra.get("cases", []))
    for c in out:
        if c["case"] not in known:
            raise params.ParameterError(f"accuracy_cost.reference_seeds.cases: {c['case']} "
                                        "is not one of accuracy_cost.cases")
    return out


def pareto(cost, error) -> np.ndarray:
    """True where no other point is at most as costly and at most as wrong (one strictly)."""
    cost, error = np.asarray(cost, float), np.asarray(error, float)
    ok = np.isfinite(cost) & np.isfinite(error)
    front = np.zeros(len(cost), bool)
    for i in np.flatnonzero(ok):
        dominated = ok & (cost <= cost[i]) & (error <= error[i]) & (
            (cost < cost[i]) | (error < error[i]))
        front[i] = not dominated.any()
    return front


def crossing(S_i, ratio, gamma: float = 0.9) -> dict:
    """S_c/d where the seed-mean H_f/H_i crosses gamma, interpolated linearly in S_i between
    the largest standing spacing (mean >= gamma) and the next one up.

    The study's short columns span too few spacings for the Appendix A extrapolation (its
    collapsed branch would hold two or three noisy points); the crossing resolves S_c to
    the spacing of the sampled S_i. NaN with a reason if no spacing stands, or none above
    the largest standing one collapses.
    """
    S_i, ratio = np.asarray(S_i, float), np.asarray(ratio, float)
    ok = np.isfinite(S_i) & np.isfinite(ratio)
    S = np.unique(S_i[ok])
    m = np.array([ratio[ok & (S_i == s)].mean() for s in S])
    stand = np.flatnonzero(m >= gamma)
    if not len(stand):
        return {"S_c_over_d": np.nan, "reason": "no sampled spacing stands"}
    k = stand.max()
    if k + 1 >= len(S):
        return {"S_c_over_d": np.nan, "reason": "every sampled spacing stands"}
    s0, s1, r0, r1 = S[k], S[k + 1], m[k], m[k + 1]
    return {"S_c_over_d": float(s0 + (s1 - s0) * (r0 - gamma) / (r0 - r1)), "reason": "",
            "bracket": (float(s0), float(s1))}


def _score_size(cfg, size, read: Callable[[str, str, str], dict], gamma):
    extra_scene, cs, vs = _size_cfg(cfg, size)
    V, C = len(vs), len(cs)
    ratio = np.full((V, C), np.nan)
    core, steps = ratio.copy(), ratio.copy()
    status = np.full((V, C), "missing", dtype=object)
    per_seed: dict[tuple[int, int], list[float]] = {}
    lammps = set()
    H_i_over_d = np.nan
    for i, v in enumerate(vs):
        for j, c in enumerate(cs):
            rs, cs_, st_, bad = [], 0.0, 0.0, []
            for seed in range(1, v["n_seeds"] + 1):
                r = read(size, v["sim"], params.run_id(c["mu"], c["B"], c["S_i"], seed))
                lammps.add(r["lammps_version"])
                H_i_over_d = r["H_i_over_d"]
                cs_ += r["core_seconds"]
                st_ += r["steps"]
                if r["status"] != "ok":
                    bad.append(r["status"])
                rs.append(r["H_f_over_H_i"] if r["status"] == "ok" else np.nan)
            per_seed[(i, j)] = rs
            ratio[i, j] = np.mean(rs) if not bad else np.nan
            core[i, j], steps[i, j] = cs_, st_
            status[i, j] = "ok" if not bad else bad[0]
    ids = [v["id"] for v in vs]
    iref = ids.index(cfg["reference"])
    err = ratio - ratio[iref]
    worst = np.array([np.nanmax(np.abs(e)) if np.isfinite(e).all() else np.nan for e in err])
    total, total_steps = core.sum(axis=1), steps.sum(axis=1)
    dims = ("variant", "case")
    coords = {"variant": ids, "case": [c["case"] for c in cs],
              "mu": ("case", [c["mu"] for c in cs], {"units": "1", "long_name": "mu_s"}),
              "B": ("case", [c["B"] for c in cs], {"units": "J", "long_name": "bending B"}),
              "S_i": ("case", [c["S_i"] for c in cs], {"units": "d",
                                                        "long_name": "initial loop spacing"}),
              "preset": ("variant", [v["preset"] for v in vs]),
              "knob": ("variant", [v["knob"] for v in vs],
                       {"long_name": "knob moved from the base preset ('' = a preset)"}),
              "knob_value": ("variant", [v["value"] for v in vs],
                             {"long_name": "the knob's value (units of params.NUMERICS)"})}
    ds = xr.Dataset({
        "H_f_over_H_i": (dims, ratio, {"units": "1", "long_name": "final over initial height "
                                       "(seed mean for +seeds variants)"}),
        "error": (dims, err, {"units": "1", "long_name": "H_f/H_i minus the reference's"}),
        "core_seconds": (dims, core, {"units": "s", "long_name": "wall time x ranks, summed "
                                      "over the variant's seeds"}),
        "steps": (dims, steps, {"units": "1", "long_name": "timesteps (summed over seeds)"}),
        "status": (dims, status.astype(str), {"long_name": "run status"}),
        "worst_abs_error": ("variant", worst, {"units": "1", "long_name":
                            "largest |H_f/H_i error| over the cases (NaN if a run failed)"}),
        "core_seconds_total": ("variant", total, {"units": "s",
                               "long_name": "core-seconds over all cases"}),
        "steps_total": ("variant", total_steps, {"units": "1", "long_name": "steps, all cases"}),
        "cost_ratio": ("variant", total[iref] / total, {"units": "1", "long_name":
                       "times cheaper than the reference (core-seconds, all cases)"}),
        "steps_ratio": ("variant", total_steps[iref] / total_steps, {"units": "1",
                        "long_name": "times fewer steps than the reference"}),
        "pareto": ("variant", pareto(total, worst).astype(np.int8), {"units": "1",
                   "long_name": "on the Pareto front of cost and worst error (1 = yes)"}),
    }, coords=coords)
    # S_c on the critical line: the cases at (mu, B) of critical_line, every S_i there
    line = cfg.get("critical_line")
    S_c = np.full(V, np.nan)
    S_c_lo, S_c_hi, reason = S_c.copy(), S_c.copy(), [""] * V
    if line and size == "reduced":
        on = [j for j, c in enumerate(cs) if np.isclose(c["mu"], line["mu"])
              and np.isclose(c["B"], line["B"])]
        for i in range(V):
            rr, SS = [], []
            for j in on:
                rr += per_seed[(i, j)]
                SS += [cs[j]["S_i"]] * len(per_seed[(i, j)])
            f = crossing(SS, rr, gamma)
            S_c[i], reason[i] = f["S_c_over_d"], f["reason"]
            S_c_lo[i], S_c_hi[i] = f.get("bracket", (np.nan, np.nan))
        ds.attrs["critical_line"] = f"mu = {line['mu']:g}, B = {line['B']:g} J, S_i = " + \
            ", ".join(f"{cs[j]['S_i']:g}" for j in on) + " d"
    ds["S_c_over_d"] = ("variant", S_c, {"units": "1", "long_name": "critical spacing S_c/d:"
                                         " where H_f/H_i crosses gamma on the critical line"})
    ds["S_c_bracket_low"] = ("variant", S_c_lo, {"units": "d", "long_name":
                             "largest standing S_i on the critical line"})
    ds["S_c_bracket_high"] = ("variant", S_c_hi, {"units": "d", "long_name":
                              "the next sampled S_i (collapsed)"})
    ds["S_c_shift"] = ("variant", S_c / S_c[iref] - 1, {"units": "1", "long_name":
                       "S_c relative to the reference's, minus 1"})
    ds["S_c_reason"] = ("variant", np.array(reason, dtype=str),
                        {"long_name": "why S_c is NaN ('' if fitted)"})
    ds["standing"] = ("case", (ratio[iref] >= gamma).astype(np.int8), {"units": "1",
                      "long_name": f"the reference column stands (H_f/H_i >= {gamma:g})"})
    # seed spread of the base preset (physical noise floor), from its +seeds runs
    nmax = max((v["n_seeds"] for v in vs), default=1)
    if nmax > 1:
        i = next(i for i, v in enumerate(vs) if v["n_seeds"] == nmax)
        spread = [np.std(per_seed[(i, j)], ddof=1) for j in range(C)]
        ds["seed_spread"] = ("case", spread, {"units": "1", "long_name":
                             f"std of H_f/H_i over {nmax} seeds of the {cfg['base']} preset"})
        z = np.abs(err) / np.asarray(spread)[None, :]
        ds["worst_error_over_spread"] = ("variant", np.array(
            [np.nanmax(r) if np.isfinite(r).all() else np.nan for r in z]), {"units": "1",
            "long_name": "largest |H_f/H_i error| / the case's seed spread: errors near 1 "
                         "cannot be told from a different packing"})
    extra_cases = _reference_seed_cases(cfg) if size == "reduced" else []
    if extra_cases:
        seed = int(cfg["reference_seeds"]["seed"])
        other = np.full(C, np.nan)
        for c in extra_cases:
            r = read(size, cfg["reference"], params.run_id(c["mu"], c["B"], c["S_i"], seed))
            other[[x["case"] for x in cs].index(c["case"])] = (
                r["H_f_over_H_i"] if r["status"] == "ok" else np.nan)
        ds["reference_other_seed"] = ("case", other, {"units": "1", "long_name":
                                      f"H_f/H_i of the reference at seed {seed} "
                                      "(NaN where not run)"})
        ds["reference_seed_difference"] = ("case", other - ratio[iref], {"units": "1",
                                           "long_name": "reference H_f/H_i at that seed minus "
                                                        "at seed 1: its own noise floor"})
    ds.attrs["H_i_over_d"] = H_i_over_d
    ds.attrs["scene_overrides"] = json.dumps(extra_scene, sort_keys=True)
    ds.attrs["lammps_version"] = ",".join(sorted(str(x) for x in lammps))
    return ds


def early_stop(ds: xr.Dataset, base: str) -> dict:
    """Steps saved by the early stop after the lift (base preset vs
    base+settle_early_stop_0, which settles for the full t_settle_max from the same pour)
    on standing columns, and the largest relative change of H_f it makes there."""
    never = variant_id(base, "settle_early_stop", False)
    if never not in ds["variant"].values or base not in ds["variant"].values:
        return {}
    stand = ds["standing"].values.astype(bool)
    if not stand.any():
        return {}
    s_on = ds["steps"].sel(variant=base).values[stand]
    s_off = ds["steps"].sel(variant=never).values[stand]
    h_on = ds["H_f_over_H_i"].sel(variant=base).values[stand]
    h_off = ds["H_f_over_H_i"].sel(variant=never).values[stand]
    return {"early_stop_step_saving_min": float(np.min(1 - s_on / s_off)),
            "early_stop_step_saving_mean": float(np.mean(1 - s_on / s_off)),
            "early_stop_max_rel_dH_f": float(np.max(np.abs(h_on / h_off - 1))),
            "early_stop_n_standing": int(stand.sum())}


def _spearman(a, b) -> float:
    a, b = np.asarray(a, float), np.asarray(b, float)
    ok = np.isfinite(a) & np.isfinite(b)
    if ok.sum() < 3:
        return np.nan
    ra = np.argsort(np.argsort(a[ok]))
    rb = np.argsort(np.argsort(b[ok]))
    return float(np.corrcoef(ra, rb)[0, 1])


def score(cfg: dict, read: Callable[[str, str, str], dict], gamma: float = 0.9
          ) -> xr.Dataset:
    """The study's dataset. ``read(size, sim, run_id)`` returns a run's scalars
    (H_f_over_H_i, core_seconds, steps, status, H_i_over_d, lammps_version)."""
    ds = _score_size(cfg, "reduced", read, gamma)
    ds.attrs.update(early_stop(ds, cfg["base"]))
    if cfg.get("full_size"):
        full = _score_size(cfg, "full_size", read, gamma)
        full = full.rename({"case": "full_case", "mu": "full_mu", "B": "full_B",
                            "S_i": "full_S_i"})
        keep = ["H_f_over_H_i", "error", "core_seconds", "steps", "status", "worst_abs_error",
                "cost_ratio", "steps_ratio", "pareto"]
        full = full[keep].reindex(variant=ds["variant"].values)
        for k in keep:
            ds[f"full_{k}"] = full[k]
            ds[f"full_{k}"].attrs = {**full[k].attrs, "long_name": "full size: "
                                     + full[k].attrs.get("long_name", k)}
        # ranking check: |error| per variant at full size vs the same case reduced
        rho = []
        for fc in full["full_case"].values:
            if fc in ds["case"].values:
                rho.append(_spearman(np.abs(ds["error"].sel(case=fc).values),
                                     np.abs(ds["full_error"].sel(full_case=fc).values)))
        ds.attrs["full_size_rank_correlation"] = float(np.nanmean(rho)) if rho else np.nan
        ds.attrs["full_size_scene_overrides"] = full.attrs["scene_overrides"]
    ds.attrs.update({k: v for k, v in provenance.attrs().items() if k != "lammps_version"})
    ds.attrs.update({"reference": cfg["reference"], "base": cfg["base"], "gamma": gamma,
                     "package_version": __version__,
                     "config": json.dumps(cfg, sort_keys=True, default=str)})
    return ds


def table_markdown(ds: xr.Dataset) -> str:
    """The README table: one row per variant, cheapest last."""
    has_full, has_z = "full_error" in ds, "worst_error_over_spread" in ds
    order = np.argsort(-ds["core_seconds_total"].values)
    head = ("| variant | times cheaper | steps | worst abs(dH_f/H_i) |"
            + (" worst abs(dH_f/H_i) / seed spread |" if has_z else "")
            + " S_c/d (shift) | Pareto |"
            + (" full size: abs(dH_f/H_i), times cheaper |" if has_full else ""))
    lines = [head, "|" + "---|" * (head.count("|") - 1)]
    for i in order:
        v = ds.isel(variant=i)
        sc = float(v.S_c_over_d)
        sc_txt = "—" if not np.isfinite(sc) else (
            f"{sc:.2f} ({100 * float(v.S_c_shift):+.0f} %)")
        worst = float(v.worst_abs_error)
        row = (f"| `{v.variant.values}` | {float(v.cost_ratio):.1f}× | {int(v.steps_total):,} | "
               f"{'failed' if not np.isfinite(worst) else f'{worst:.3f}'} |"
               + (f" {float(v.worst_error_over_spread):.1f} |" if has_z else "")
               + f" {sc_txt} | {'yes' if int(v.pareto) else ''} |")
        if has_full:
            fe = np.abs(v.full_error.values)
            row += (" — |" if not np.isfinite(fe).any() else
                    f" {np.nanmax(fe):.3f}, {float(v.full_cost_ratio):.1f}× |")
        lines.append(row)
    notes = [f"Reference: `{ds.attrs['reference']}`; cost is core-seconds over "
             f"{ds.sizes['case']} cases ({', '.join(map(str, ds['case'].values))}) on one "
             f"rank, at most one run per core; geometry overrides "
             f"{ds.attrs['scene_overrides']}."]
    if "early_stop_step_saving_min" in ds.attrs:
        notes.append(f"Early stop after the lift (`{ds.attrs['base']}` vs "
                     f"`+settle_early_stop_0`) on "
                     f"{ds.attrs['early_stop_n_standing']} standing cases: "
                     f"{100 * ds.attrs['early_stop_step_saving_min']:.0f}–"
                     f"{100 * ds.attrs['early_stop_step_saving_mean']:.0f} % (min–mean) of the "
                     f"steps saved, H_f changed by at most "
                     f"{100 * ds.attrs['early_stop_max_rel_dH_f']:.2f} %.")
    if "seed_spread" in ds:
        notes.append("Seed spread of H_f/H_i (the noise floor): "
                     + ", ".join(f"{float(s):.3f}" for s in ds["seed_spread"].values) + ".")
    if "reference_other_seed" in ds:
        x = ds["reference_seed_difference"].dropna("case")
        notes.append("The reference itself at another seed moves H_f/H_i by "
                     + ", ".join(f"{float(v):+.3f} ({c})" for c, v in
                                 zip(x["case"].values, x.values, strict=True)) + ".")
    if has_full:
        notes.append(f"Full-size rank correlation of the variants' errors: "
                     f"{ds.attrs['full_size_rank_correlation']:.2f}.")
    return "\n".join(lines) + "\n\n" + "\n".join(notes) + "\n"


MARK = "accuracy-cost-table"


def splice(text: str, table: str, mark: str = MARK) -> str:
    """Replace what lies between the start and end markers of ``mark`` in ``text``."""
    start, end = f"<!-- {mark}:start", f"<!-- {mark}:end -->"
    a, b = text.find(start), text.find(end)
    if a < 0 or b < a:
        raise ValueError(f"markers '{start} ... -->' and '{end}' not found in order")
    a = text.index("-->", a) + 3
    return text[:a] + "\n" + table + text[b:]
