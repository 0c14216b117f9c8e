"""The paper study's passes, from their committed files: what they cost, and what B and
grain density change in S_c.

Cost: per shard the sheet (config/paper_shards.tsv) merges, the columns and CPU seconds
in its heights.nc (``cpu_seconds``, and ``pour_cpu_seconds`` once per pour); a shard not
yet run is estimated from its plan, each of its (mu, B, seed) chains at its line's
measured cost a seed, against the 90-minute target on 2 cores; a shard that has run,
against the cost the sheet says it was planned at (``planned_cpu_s``).

Differences: transition S_c(X) - S_c(R) with its 90 % interval or bound
(differences.difference, at the study's fit.n_boot and level) between the merged lines,
paired where both lift the same pours
(the glass sweep's B values: a pour does not depend on B; the rigid rings and the light
strings, once the rigid passes are merged), seed ensembles across grain densities; beside
the theory's difference.

Seeds: per line whose transition interval is wider than +- 0.1 d (the issue's target), the
seeds that would narrow it there if its half-width falls as 1/sqrt(seeds), and their cost
(``more_seeds`` in config/paper.yaml adds seeds to chosen lines). The committed half-width
is one bootstrap draw (rng seed 0, the fit's n_boot); where other draws of the same data
put it on the other side of the target, their spread is printed beside it.

Gamma: per line, the standing plateau (H_f/H_i at the smallest start spacing) against the
fit's gamma, and the transition S_c refitted at lower gammas on the same runs.

    python benchmarks/paper_passes.py
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import xarray as xr

from elastogranular import config, estimates, refine, shards, study
from elastogranular.differences import difference as sc_difference

ROOT = Path(__file__).resolve().parents[1]
TARGET_S = 90 * 60 * 2  # core-seconds in 90 minutes on 2 cores


SHARES = (("light lines", "main"), ("glass sweep", "beta_he_sweep"),
          ("rigid rings", "rigid_rings"))


def _key(mu, B) -> tuple[float, float]:
    return round(float(mu), 6), round(float(B), 9)


def _per_seed(h: xr.Dataset) -> dict[tuple[float, float], float]:
    """Per (mu, B) line of a heights.nc that has run: its CPU seconds a seed (columns,
    refinement and pour)."""
    out = {}
    for mu in h["mu"].values:
        for B in h["B"].values:
            line = h.sel(mu=mu, B=B)
            n = int(np.isfinite(line["cpu_seconds"]).any("S_i").sum())
            if n:
                _, cpu, pour = shards.cost(line)
                out[_key(mu, B)] = (cpu + pour) / n
    return out


def _estimate(row: dict, h: xr.Dataset) -> float:
    """A shard not yet run: its planned (mu, B, seed) chains at their lines' measured cost
    a seed in the merged study ``h`` (its mean a seed where a line has not run)."""
    cfg = config.deep_merge(
        config.load_workflow_config(ROOT / "config/config.yaml", ROOT / "config/paper.yaml"),
        shards.overlay(row, "results/paper/passes"))
    runs = study.plan_study(cfg, row["study"])
    per = _per_seed(h)
    mean = float(np.mean(list(per.values())))
    B_rigid = h["B"].values[0]  # a rigid-ring run sweeps no B: its study's one B line
    chains = {(r["mu"], B_rigid if r["B"] is None else r["B"], r["seed"]) for r in runs}
    return sum(per.get(_key(mu, B), mean) for mu, B, _ in chains)


def sheet() -> list[dict]:
    return shards.read((ROOT / "config/paper_shards.tsv").read_text())


def cost() -> None:
    by_name = {r["shard"]: r for r in sheet()}
    listed = shards.passes(list(by_name.values()), "results/paper/passes")
    rows = {Path(p).name: shards.cost(xr.open_dataset(ROOT / shards.heights_file(p, st)))
            for st, dirs in listed.items() for p in dirs}
    ratios = {}
    for name, (n, cpu, pour) in rows.items():
        plan = by_name[name]["planned_cpu_s"]
        if plan:
            ratios[name] = (cpu + pour) / plan
        vs = f", {ratios[name]:.2f}x its plan ({plan:.0f})" if plan else ""
        print(f"{name:16s} {n:4d} columns {cpu:8.0f} CPU-s ({cpu / n:4.0f} a column), "
              f"pours {pour:5.0f} CPU-s{vs}")
    n = sum(r[0] for r in rows.values())
    cpu = sum(r[1] for r in rows.values())
    pour = sum(r[2] for r in rows.values())
    by_study = {st: sum(r[1] + r[2] for k, r in rows.items() if by_name[k]["study"] == st)
                for _, st in SHARES}
    share = ", ".join(f"{what} {by_study[st] / 3600:.1f}" for what, st in SHARES)
    print(f"measured: {len(rows)} passes, {n} columns, {cpu:.0f} CPU-s + {pour:.0f} of "
          f"pours = {(cpu + pour) / 3600:.1f} core-h ({share})")
    if ratios:
        r = np.array(list(ratios.values()))
        print(f"against their plans: {len(r)} passes took {r.min():.2f}-{r.max():.2f}x "
              f"(median {np.median(r):.2f}); above 1.1x: "
              + ", ".join(k for k, v in ratios.items() if v > 1.1))
    left = [r for name, r in by_name.items() if name not in rows]
    if left:
        merged = {st: xr.open_dataset(ROOT / shards.heights_file("results/paper", st))
                  for _, st in SHARES}
        est = {r["shard"]: _estimate(r, merged[r["study"]]) for r in left}
        for name, e in est.items():
            print(f"{name:20s} not run: about {e:6.0f} CPU-s (its chains at their lines' "
                  "measured cost a seed)")
        total = cpu + pour + sum(est.values())
        print(f"with them the study is about {total / 3600:.1f} core-h, {total / 7200:.1f} h "
              f"on 2 cores, {total / TARGET_S:.1f}x the 90-min target (an estimate)")


def _limits(cs: xr.Dataset, mu: float, B: float, seeds: np.ndarray) -> tuple:
    """A line's per-seed crossing limits on ``seeds`` (NaN where it has no such seed), so
    two lines with different seeds (more_seeds) pair seed by seed."""
    s = cs.sel(mu=mu, B=B).reindex(seed=seeds)
    return (s["seed_bracket_lo_over_d"].values, s["seed_bracket_hi_over_d"].values,
            s["seed_bracket_kind"].values.astype(str))


def _fmt(d: dict) -> str:
    if d["bound"]:
        return f"{d['bound']} {d['bound_value']:+.2f}"
    if np.isfinite(d["value"]):
        return f"{d['value']:+.2f} [{d['lo']:+.2f}, {d['hi']:+.2f}]"
    return f"n/a ({d['reason']})"


def _fit() -> dict:
    """The paper study's fit settings (gamma, n_boot, level), as its merges use them."""
    return config.load_workflow_config(ROOT / "config/config.yaml",
                                       ROOT / "config/paper.yaml")["fit"]


def differences() -> None:
    fit = _fit()
    n_boot, level = fit["n_boot"], fit["level"]
    light = xr.open_dataset(ROOT / "results/paper/critical_spacing.nc")
    glass = xr.open_dataset(ROOT / "results/paper/beta_he_sweep/critical_spacing.nc")
    (B_light,) = light["B"].values
    Bs = glass["B"].values
    pairs = [(glass, Bs[j], glass, Bs[i], True) for i in range(len(Bs))
             for j in range(i + 1, len(Bs))]
    pairs += [(glass, B, light, B_light, False) for B in Bs]
    rigid_nc = ROOT / "results/paper/rigid_rings/critical_spacing.nc"
    if rigid_nc.exists():  # rigid rings on the light strings' pours (the same packings)
        pairs.append((xr.open_dataset(rigid_nc), np.inf, light, B_light, True))
    for x, Bx, r, Br, paired in pairs:
        kind = "paired" if paired else "seed ensembles"
        if np.isinf(Bx):
            print(f"light rigid rings - light strings B={Br:.3g} J ({kind})")
        else:
            print(f"glass B={Bx:.3g} J - {'glass' if x is r else 'light'} B={Br:.3g} J "
                  f"({kind})")
        for mu in np.intersect1d(x["mu"].values, r["mu"].values):
            seeds = np.union1d(x["seed"].values, r["seed"].values)
            lx, lr = _limits(x, mu, Bx, seeds), _limits(r, mu, Br, seeds)
            if not (np.isfinite(lx[1]).any() and np.isfinite(lr[1]).any()):
                continue  # a line not run yet
            d = sc_difference(lx, lr, paired, n_boot, level)
            th = float(x["theory_S_c_over_d"].sel(mu=mu, B=Bx)
                       - r["theory_S_c_over_d"].sel(mu=mu, B=Br))
            print(f"  mu={mu:.2f}: {_fmt(d)} d, theory {th:+.2f} d")
    # the light lines' rise with friction over the lines with a value (mu = 0.05 is a bound)
    seeds = light["seed"].values
    lo, hi = 0.15, 0.55
    d = sc_difference(_limits(light, hi, B_light, seeds),
                            _limits(light, lo, B_light, seeds), False, n_boot, level)
    th = float(light["theory_S_c_over_d"].sel(mu=hi, B=B_light)
               - light["theory_S_c_over_d"].sel(mu=lo, B=B_light))
    print(f"light B={B_light:.3g} J mu={hi:.2f} - mu={lo:.2f} (seed ensembles): {_fmt(d)} d, "
          f"theory {th:+.2f} d")


def _half_width_draws(h: xr.Dataset, fit: dict, draws: int) -> np.ndarray:
    """The transition half-width of one line (``h``: its heights) over bootstrap rng
    seeds 0 .. draws-1, with the study's own gamma, n_boot and level (estimates.fit_all's
    inputs; draw 0 is the committed value)."""
    S, ratio, seed = estimates.line_runs(h)
    out = np.empty(draws)
    for k in range(draws):
        t = refine.transition(S, ratio, seed, fit["gamma"], fit["n_boot"], fit["level"],
                              rng_seed=k)
        out[k] = (t["hi"] - t["lo"]) / 2
    return out


def seeds_needed(target: float = 0.1, draws: int = 50) -> None:
    """Per line with an interval wider than +- target: the seeds it would take if the
    half-width falls as 1/sqrt(seeds) (the seeds' spread and each bracket's width both
    average down so; an estimate), and what they would cost at the line's own cost per
    seed (columns, refinement rounds and pour). Beside a line whose half-width ``draws``
    bootstrap draws put on both sides of the target: their median, range and the share
    above it."""
    fit = _fit()
    rows = []
    for name in ("", "beta_he_sweep/"):
        cs = xr.open_dataset(ROOT / f"results/paper/{name}critical_spacing.nc")
        hs = xr.open_dataset(ROOT / f"results/paper/{name}heights.nc")
        per = _per_seed(hs)
        rho = float(hs.attrs["geometry_rho_g"])
        for mu in cs["mu"].values:
            for B in cs["B"].values:
                c = cs.sel(mu=mu, B=B)
                lo, hi = (float(c[f"S_c_transition_{e}_over_d"]) for e in ("lo", "hi"))
                if not np.isfinite(hi - lo):
                    continue  # a bound, or not run
                half, n = (hi - lo) / 2, int(c["n_seeds"])
                cols = shards.cost(hs.sel(mu=mu, B=B))[0]
                need = max(n, int(np.ceil(n * (half / target) ** 2)))
                extra = (need - n) * per[_key(mu, B)]
                hw = _half_width_draws(hs.sel(mu=mu, B=B), fit, draws)
                spread = "" if (hw > target).all() or (hw <= target).all() else (
                    f"; over {draws} bootstrap draws {np.median(hw):.3f} d "
                    f"({hw.min():.3f}-{hw.max():.3f}), {np.mean(hw > target):.0%} above "
                    f"+-{target:g}")
                rows.append((rho, B, mu, half, n, need, cols / n, extra, spread))
    print(f"seeds for a +-{target:g} d transition interval (half-width ~ 1/sqrt(seeds)):")
    for rho, B, mu, half, n, need, cols_a_seed, extra, spread in rows:
        mark = "" if need == n else f" -> {need} seeds, +{extra:.0f} CPU-s"
        print(f"  rho_g={rho:4.0f} B={B:.3g} mu={mu:.2f}: +-{half:.4f} d at {n} seeds "
              f"({cols_a_seed:.1f} columns a seed){mark}{spread}")
    wide = [r for r in rows if r[5] > r[4]]
    total = sum(r[7] for r in wide)
    print(f"{len(wide)} of {len(rows)} lines wider; their extra seeds: {total:.0f} CPU-s, "
          f"{total / 3600:.1f} core-h, {total / 7200:.1f} h on 2 cores (an estimate)")


def gamma_sensitivity(gammas: tuple = (0.85, 0.8), near: float = 0.03) -> None:
    """What the transition S_c owes to gamma (the paper's 0.9 for simulations, chosen as
    the fraction of H_i that most columns surpass at S_i << S_c). Per line: the standing
    plateau, H_f/H_i at the smallest start spacing over seeds (median, lowest, and the
    seeds within ``near`` of gamma or below it there), and the transition S_c refitted at
    each of ``gammas`` on the same runs, with its seeds' mean bracket width (the study
    refines around gamma = 0.9, so other gammas' brackets are coarser)."""
    fit = _fit()
    g0 = fit["gamma"]
    print(f"gamma sensitivity (plateau: H_f/H_i at the smallest start spacing; transition "
          f"S_c/d [{fit['level']:.0%}], mean bracket width w):")
    for name in ("", "beta_he_sweep/"):
        hs = xr.open_dataset(ROOT / f"results/paper/{name}heights.nc")
        rho = float(hs.attrs["geometry_rho_g"])
        for B in hs["B"].values:
            for mu in hs["mu"].values:
                h = hs.sel(mu=mu, B=B)
                plateau = h["H_f_over_H_i"].isel(S_i=0).values
                plateau = plateau[np.isfinite(plateau)]
                if not plateau.size or np.median(plateau) < g0:
                    continue  # not run, or nothing stands
                runs, cols = estimates.line_runs(h), []
                for g in (g0, *gammas):
                    t = refine.transition(*runs, g, fit["n_boot"], fit["level"])
                    w = [b["hi"] - b["lo"] for b in t["brackets"].values()
                         if b["kind"] == "bracket"]
                    val = (f"{t['bound']} {t['bound_value']:.2f}" if t["bound"] else
                           f"{t['S_c']:.2f} [{t['lo']:.2f}, {t['hi']:.2f}]")
                    width = f"w {np.mean(w):.2f}" if w else "no seed bracketed"
                    cols.append(f"gamma {g:g}: {val} ({width})")
                print(f"  rho_g={rho:4.0f} B={B:.3g} mu={mu:.2f}: plateau "
                      f"{np.median(plateau):.3f} (lowest {plateau.min():.3f}; "
                      f"{int(np.sum(plateau < g0 + near))} of {plateau.size} seeds below "
                      f"{g0 + near:g}); " + "; ".join(cols))


if __name__ == "__main__":
    cost()
    differences()
    seeds_needed()
    gamma_sensitivity()
