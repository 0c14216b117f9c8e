"""The default study poured inline (every run pours around its loops) against the shared
pour with refinement: physics agreement, steps, core-seconds, wall time and S_c intervals.

Give each study's results folder (made one after the other on the same machine, e.g.
``snakemake --cores 2 --config results_dir=A numerics='{shared_pour: false}'
refine=false`` and ``snakemake --cores 2 --config results_dir=C``) and the wall time
each took. Prints:
- per (mu, S_i) of the start grid: H_f/H_i over seeds for both protocols (mean, sd, n),
  the difference of the means and whether it lies within the larger seed spread;
- LAMMPS steps (runs plus each shared pour once), core-seconds and the wall times; the
  steps the shared pour saves on the start grid (same runs, both protocols);
- per mu, the transition S_c and Appendix A with their intervals, both studies.
Writes results/benchmarks/shared_pour.json.

    python benchmarks/shared_pour.py --inline A --shared C --wall-inline-s 2400 \
        --wall-shared-s 2300
"""

from __future__ import annotations

import argparse
from pathlib import Path

import _output  # noqa: E402  (benchmarks/ is on sys.path when run as a script)
import numpy as np
import xarray as xr

from elastogranular import record


def costs(results: Path, heights: xr.Dataset, start_only: bool) -> dict:
    """Steps and core-seconds of a study's runs (start grid only, or every run) and of
    the distinct pours they started from, read from the records."""
    steps = core = 0.0
    pours: dict[str, tuple[float, float]] = {}
    n = 0
    for rid in np.unique(heights["run_id"].values):
        if not rid:
            continue
        if start_only and int(heights["round"].where(heights["run_id"] == rid).max()) != 0:
            continue
        path = next(results.glob(f"runs/*/{rid}/record.nc"))
        ds = record.read(path)
        n += 1
        steps += float(ds["steps"])
        core += float(ds["core_seconds"])
        if ds.attrs.get("pour_protocol") == "shared":
            pours[ds.attrs["pour_run_id"]] = (float(ds["pour_steps"]),
                                              float(ds["pour_wall_time"]))
    p_steps = sum(s for s, _ in pours.values())
    p_core = sum(w for _, w in pours.values())
    return {"runs": n, "pours": len(pours), "run_steps": steps, "pour_steps": p_steps,
            "steps": steps + p_steps, "core_s": core + p_core}


def agreement(a: xr.Dataset, c: xr.Dataset, gamma: float) -> list[dict]:
    rows = []
    for mu in a["mu"].values:
        for S in a["S_i"].values:
            x = a["H_f_over_H_i"].sel(mu=mu, S_i=S).values.ravel()
            y = c["H_f_over_H_i"].sel(mu=mu, S_i=S).values.ravel()
            x, y = x[np.isfinite(x)], y[np.isfinite(y)]
            sa, sc = float(np.std(x, ddof=1)), float(np.std(y, ddof=1))
            diff = float(y.mean() - x.mean())
            rows.append({"mu": float(mu), "S_i_d": float(S), "inline_mean": float(x.mean()),
                         "inline_sd": sa, "shared_mean": float(y.mean()), "shared_sd": sc,
                         "n_seeds": [len(x), len(y)], "diff": diff,
                         "within_spread": bool(abs(diff) <= max(sa, sc)),
                         "regime": ("stands" if min(x.mean(), y.mean()) >= gamma else
                                    "collapses" if max(x.mean(), y.mean()) < gamma else
                                    "near-critical")})
    return rows


def estimates(crit: xr.Dataset) -> list[dict]:
    out = []
    for mu in crit["mu"].values:
        c = crit.sel(mu=mu).isel(B=0)
        tr = [float(c[f"S_c_transition{k}_over_d"]) for k in ("", "_lo", "_hi")]
        out.append({"mu": float(mu), "transition": tr,
                    "transition_half_width": (tr[2] - tr[1]) / 2,
                    "transition_bound": [str(c["S_c_transition_bound"].values),
                                         float(c["S_c_transition_bound_over_d"])],
                    "appendix_a": [float(c[k]) for k in ("S_c_over_d", "S_c_over_d_boot_lo",
                                                         "S_c_over_d_boot_hi")],
                    "appendix_a_bound": [str(c["S_c_bound"].values),
                                         float(c["S_c_bound_over_d"])],
                    "level": float(crit.attrs.get("level", np.nan))})
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--inline", required=True, type=Path, help="results folder, inline pour")
    ap.add_argument("--shared", required=True, type=Path, help="results folder, shared pour")
    ap.add_argument("--wall-inline-s", type=float, help="that study's wall time [s]")
    ap.add_argument("--wall-shared-s", type=float, help="that study's wall time [s]")
    ap.add_argument("--inline-critical", type=Path, help="critical_spacing.nc of the inline "
                    "study refitted with this version (default: its own)")
    a = ap.parse_args()
    ha = xr.load_dataset(a.inline / "heights.nc")
    hc = xr.load_dataset(a.shared / "heights.nc")
    if "round" not in ha:
        ha["round"] = xr.zeros_like(ha["H_f"], dtype=int)
    ca = xr.load_dataset(a.inline_critical or a.inline / "critical_spacing.nc")
    cc = xr.load_dataset(a.shared / "critical_spacing.nc")
    gamma = float(cc.attrs["gamma"])
    start = hc.sel(S_i=ha["S_i"].values)
    agree = agreement(ha, start, gamma)
    print("mu    S_i/d  inline H_f/H_i (mean sd)  shared (mean sd)  diff    within  regime")
    for r in agree:
        print(f"{r['mu']:.2f}  {r['S_i_d']:4.1f}   {r['inline_mean']:.3f} {r['inline_sd']:.3f}"
              f"           {r['shared_mean']:.3f} {r['shared_sd']:.3f}     {r['diff']:+.3f}"
              f"  {'yes' if r['within_spread'] else 'NO '}     {r['regime']}")
    cost_a = costs(a.inline, ha, start_only=False)
    cost_c0 = costs(a.shared, hc, start_only=True)
    cost_c = costs(a.shared, hc, start_only=False)
    saving = 1 - cost_c0["steps"] / cost_a["steps"]
    print(f"\nstart grid, same runs: inline {cost_a['steps']:.4g} steps ({cost_a['runs']} runs),"
          f" shared {cost_c0['steps']:.4g} steps ({cost_c0['runs']} runs + "
          f"{cost_c0['pours']} pours): the shared pour saves {100 * saving:.1f} % of the steps")
    print(f"whole studies: inline {cost_a['runs']} runs, {cost_a['steps']:.4g} steps, "
          f"{cost_a['core_s']:.0f} core-s, wall {a.wall_inline_s} s; refined shared "
          f"{cost_c['runs']} runs + {cost_c['pours']} pours, {cost_c['steps']:.4g} steps, "
          f"{cost_c['core_s']:.0f} core-s, wall {a.wall_shared_s} s")
    est = {"inline": estimates(ca), "shared_refined": estimates(cc)}
    for name, rows in est.items():
        for r in rows:
            print(f"{name:15s} mu={r['mu']:.2f}: transition {r['transition']} "
                  f"(half-width {r['transition_half_width']:.3f}, bound {r['transition_bound']})"
                  f"; Appendix A {r['appendix_a']} (bound {r['appendix_a_bound']})")
    out = _output.write("shared_pour", [{"agreement": agree, "cost_inline": cost_a,
                                         "cost_shared_start_grid": cost_c0,
                                         "cost_shared_refined": cost_c,
                                         "steps_saving_start_grid": saving,
                                         "wall_inline_s": a.wall_inline_s,
                                         "wall_shared_s": a.wall_shared_s,
                                         "estimates": est}])
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
