"""What the paper study (config/paper.yaml) costs: measured per column, extrapolated to it.

Reads the records the study has written so far (its start grid's runs and pours, wherever
it stopped; records of its planned runs and pours made elsewhere count too, found by run
id under ``--also``) and groups their CPU seconds by study, grain density and B. From the plan it
takes how many start runs and pours each group has, and bounds the refinement by one run
per chain and round (refine.max_rounds; a chain that converges or is censored earlier
costs less). Prints, per group, the measured CPU seconds a column (mean, range, how many
runs) and dt, and the study's estimated core-hours and its wall time on 2 cores, against
the 90-minute target; and, computed, the timestep at the paper's K_r and without the
grains' softening (max_overlap), and the rolling damping ratio with and without it.
Writes results/benchmarks/paper_cost.json.

    python benchmarks/paper_cost.py [--results results/paper] [--also DIR ...]
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np
from _output import write

from elastogranular import config, record, scene, study, timestep

ROOT = Path(__file__).resolve().parents[1]
STUDIES = ("main", "beta_he_sweep")


def _cost(path: Path | None) -> dict | None:
    if path is None or not path.exists():
        return None
    ds = record.read(path)
    return {"cpu_s": float(ds["cpu_seconds"]) if "cpu_seconds" in ds else math.nan,
            "dt": float(ds["dt"]), "status": ds.attrs.get("status", "")}


def dt_at(p: dict, **change) -> tuple[float, str]:
    """The automatic timestep of a column with ``change`` applied, and what limits it."""
    ch = timestep.choose(scene.build("column", {**p, **change}))
    return ch["dt"], ch["limited_by"]


def rolling_damping_ratio(p: dict) -> float:
    """gamma_r R* / (2 sqrt(K_r I*)) of a grain pair's rolling spring (timestep.py's
    omega^2 = K_r R*^2 / I*): gamma_r is dimensional, so it damps light grains more."""
    _, _, K_r = scene.grain_stiffness(p)
    m = p["rho_g"] * math.pi / 6 * p["d"] ** 3
    I_red = 0.5 * (0.4 * m * (p["d"] / 2) ** 2)
    return p["gamma_r"] * (p["d"] / 4) / (2 * math.sqrt(K_r * I_red))


def _stats(cpu: list[float]) -> dict:
    """Mean, min and max of CPU seconds (None each when nothing was measured)."""
    a = np.array(cpu)
    return {k: (float(f(a)) if a.size else None)
            for k, f in (("mean", np.mean), ("min", np.min), ("max", np.max))}


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--results", default=str(ROOT / "results/paper"))
    ap.add_argument("--also", nargs="*", default=[], help="folders holding records of the "
                    "study's planned runs made outside it (matched by run id)")
    a = ap.parse_args()
    elsewhere = {record.read(f).attrs.get("run_id"): f for d in a.also
                 for f in Path(d).rglob("record.nc")}
    cfg = config.load_workflow_config(ROOT / "config/config.yaml", ROOT / "config/paper.yaml")
    plan = study.plan(cfg)
    rounds = int(cfg["refine"]["max_rounds"])
    groups: dict[tuple, dict] = {}
    pours: dict[str, float] = {}  # pour -> rho_g (a pour serves every B of its density)
    p_of: dict[tuple, dict] = {}  # a group's resolved parameters (its first run's)
    for name in STUDIES:
        for r in plan[name]:
            p = config.resolve(r["blocks"], {k: r[k] for k in ("mu", "B", "S_i", "seed")})
            g = groups.setdefault((name, p["rho_g"], r["B"]), {
                "runs": 0, "chains": set(), "cpu": [],
                "dt": dt_at(p), "dt_paper_k_r": dt_at(p, k_r_ratio=0.1),
                "dt_unsoftened": dt_at(p, E_g_scale=1.0),
                "zeta_r": (rolling_damping_ratio(p),
                           rolling_damping_ratio({**p, "E_g_scale": 1.0}))})
            p_of.setdefault((name, p["rho_g"], r["B"]), p)
            g["runs"] += 1
            g["chains"].add((r["mu"], r["seed"]))
            pours[r["pour"]] = p["rho_g"]
            here = Path(a.results) / r["path"] / "record.nc"
            c = _cost(here if here.exists() else elsewhere.get(r["run_id"]))
            if c and c["status"] == "ok":
                g["cpu"].append(c["cpu_s"])
    pour_cpu: dict[float, list[float]] = {}
    for pour, rho in pours.items():
        here = Path(a.results) / pour / "record.nc"
        c = _cost(here if here.exists() else elsewhere.get(Path(pour).name))
        pour_cpu.setdefault(rho, []).extend([c["cpu_s"]] if c else [])
    rows, total_s, total_paper_k_r_s, known = [], 0.0, 0.0, True
    print(f"{'study':14s} {'rho_g':>6s} {'B [J]':>8s} {'measured':>9s} {'CPU-s a column':>24s} "
          f"{'dt [s]':>9s} {'runs (start + refine)':>22s} {'core-h':>7s}")
    for (name, rho, B), g in sorted(groups.items()):
        st = _stats(g["cpu"])
        n_refine = len(g["chains"]) * rounds
        dt, dt1 = g["dt"][0], g["dt_paper_k_r"][0]
        if st["mean"] is None:
            est, span, known = math.nan, "not yet run", False
        else:
            est = (g["runs"] + n_refine) * st["mean"]
            total_s += est
            total_paper_k_r_s += est * dt / dt1  # the same runs in fewer, equal-cost steps
            span = f"{st['mean']:7.0f} ({st['min']:.0f}-{st['max']:.0f})"
        print(f"{name:14s} {rho:6g} {B:8.3g} {len(g['cpu']):9d} {span:>24s} {dt:9.3g} "
              f"{g['runs']:>12d} + {n_refine:<8d} {est / 3600:7.1f}")
        rows.append({"study": name, "rho_g": rho, "B": B, "n_measured": len(g["cpu"]),
                     **{f"cpu_s_{k}": v for k, v in st.items()},
                     "dt": dt, "dt_limited_by": g["dt"][1], "dt_with_paper_k_r": dt1,
                     "dt_with_paper_k_r_limited_by": g["dt_paper_k_r"][1],
                     "E_g_scale": p_of[(name, rho, B)]["E_g_scale"],
                     "dt_unsoftened": g["dt_unsoftened"][0],
                     "rolling_damping_ratio": g["zeta_r"][0],
                     "rolling_damping_ratio_unsoftened": g["zeta_r"][1],
                     "n_start_runs": g["runs"], "n_refine_runs_max": n_refine,
                     "est_core_hours": est / 3600 if math.isfinite(est) else None})
    for rho, cpu in sorted(pour_cpu.items()):
        st = _stats(cpu)
        n = sum(1 for r in pours.values() if r == rho)
        print(f"pours at rho_g {rho:g}: {len(cpu)} of {n} measured"
              + (f", {st['mean']:.0f} ({st['min']:.0f}-{st['max']:.0f}) CPU-s each"
                 if cpu else ""))
        mean = st["mean"] or 0.0
        total_s += n * mean
        total_paper_k_r_s += n * mean  # left as measured: a pour is a small share
        rows.append({"pours_rho_g": rho, "n_pours": n, "n_measured": len(cpu),
                     **{f"cpu_s_{k}": v for k, v in st.items()}})
    print("the timestep, and what sets it, at the authors' K_r = K_t and at the paper's "
          "K_r = 0.1 K_t (computed, the same scene otherwise):")
    for (name, rho, B), g in sorted(groups.items()):
        (dt, by), (dt1, by1) = g["dt"], g["dt_paper_k_r"]
        print(f"  {name:14s} rho_g {rho:6g} B {B:8.3g}: {dt:.3g} s ({by}) against "
              f"{dt1:.3g} s ({by1}): {dt1 / dt:.2f}x fewer steps")
    print("the grains' softening (max_overlap) and what it changes (computed):")
    for (name, rho, B), g in sorted(groups.items()):
        dt, dt0 = g["dt"][0], g["dt_unsoftened"][0]
        z, z0 = g["zeta_r"]
        print(f"  {name:14s} rho_g {rho:6g} B {B:8.3g}: E_g x "
              f"{p_of[(name, rho, B)]['E_g_scale']:.3g}; dt {dt:.3g} s against {dt0:.3g} s "
              f"unsoftened ({dt / dt0:.2f}x fewer steps); rolling damping ratio {z:.2g} "
              f"against {z0:.2g}")
    note = "" if known else " (groups not yet run are left out: a lower bound)"
    for what, t in (("estimated", total_s),
                    ("at the paper's K_r, scaled by the step counts", total_paper_k_r_s)):
        print(f"{what}: {t / 3600:.1f} core-hours, {t / 120:.0f} min on 2 cores: "
              f"{t / 120 / 90:.1f}x the 90-minute target{note}")
    out = write("paper_cost", rows + [{"est_core_hours_total": total_s / 3600,
                                       "est_wall_min_2_cores": total_s / 120,
                                       "est_core_hours_at_paper_k_r": total_paper_k_r_s / 3600,
                                       "complete": known}])
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
