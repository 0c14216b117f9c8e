"""What the paper study (config/paper.yaml) costs: measured per column, extrapolated to it.

Reads the records the study has written so far (its start grid's runs and pours, wherever
it stopped; records of its planned runs made elsewhere count too, found by run id under
``--also``) and groups their CPU seconds by study, grain density and B. From the plan it
takes how many start runs and pours each group has, and bounds the refinement by one run
per chain and round (refine.max_rounds; a chain that converges or is censored earlier
costs less). Prints, per group, the measured CPU seconds a column (mean, range, how many
runs) and dt, and the study's estimated core-hours and its wall time on 2 cores, against
the 90-minute target. Writes results/benchmarks/paper_cost.json.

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
    for name in STUDIES:
        for r in plan[name]:
            p = config.resolve(r["blocks"], {k: r[k] for k in ("mu", "B", "S_i", "seed")})
            g = groups.setdefault((name, p["rho_g"], r["B"]), {
                "runs": 0, "chains": set(), "pours": set(), "cost": [], "pour_cost": [],
                "dt": dt_at(p), "dt_paper_k_r": dt_at(p, k_r_ratio=0.1)})
            g["runs"] += 1
            g["chains"].add((r["mu"], r["seed"]))
            g["pours"].add(r["pour"])
            here = Path(a.results) / r["path"] / "record.nc"
            c = _cost(here if here.exists() else elsewhere.get(r["run_id"]))
            if c and c["status"] == "ok":
                g["cost"].append(c)
    for g in groups.values():
        for pour in g["pours"]:
            c = _cost(Path(a.results) / pour / "record.nc")
            if c:
                g["pour_cost"].append(c)
    rows, total_s, known = [], 0.0, True
    print(f"{'study':14s} {'rho_g':>6s} {'B [J]':>8s} {'measured':>9s} {'CPU-s a column':>24s} "
          f"{'dt [s]':>9s} {'runs (start + refine)':>22s} {'core-h':>7s}")
    for (name, rho, B), g in sorted(groups.items()):
        cpu = np.array([c["cpu_s"] for c in g["cost"]])
        pours = np.array([c["cpu_s"] for c in g["pour_cost"]])
        n_refine = len(g["chains"]) * rounds
        if cpu.size:
            mean = float(cpu.mean())
            est = (g["runs"] + n_refine) * mean + len(g["pours"]) * (
                float(pours.mean()) if pours.size else 0.0)
            total_s += est
            span = f"{mean:7.0f} ({cpu.min():.0f}-{cpu.max():.0f})"
            dt = f"{g['cost'][0]['dt']:.3g}"
        else:
            est, span, dt, known = math.nan, "not yet run", "", False
        print(f"{name:14s} {rho:6g} {B:8.3g} {cpu.size:9d} {span:>24s} {dt:>9s} "
              f"{g['runs']:>12d} + {n_refine:<8d} {est / 3600:7.1f}")
        rows.append({"study": name, "rho_g": rho, "B": B, "n_measured": int(cpu.size),
                     "cpu_s_mean": float(cpu.mean()) if cpu.size else None,
                     "cpu_s_min": float(cpu.min()) if cpu.size else None,
                     "cpu_s_max": float(cpu.max()) if cpu.size else None,
                     "dt": g["cost"][0]["dt"] if cpu.size else None,
                     "dt_planned": g["dt"][0], "dt_limited_by": g["dt"][1],
                     "dt_with_paper_k_r": g["dt_paper_k_r"][0],
                     "dt_with_paper_k_r_limited_by": g["dt_paper_k_r"][1],
                     "n_start_runs": g["runs"], "n_refine_runs_max": n_refine,
                     "n_pours": len(g["pours"]), "n_pours_measured": int(pours.size),
                     "pour_cpu_s_mean": float(pours.mean()) if pours.size else None,
                     "est_core_hours": est / 3600 if math.isfinite(est) else None})
    print("the timestep, and what sets it, at the authors' K_r = K_t and at the paper's "
          "K_r = 0.1 K_t (computed, the same scene otherwise):")
    for (name, rho, B), g in sorted(groups.items()):
        (dt, by), (dt1, by1) = g["dt"], g["dt_paper_k_r"]
        print(f"  {name:14s} rho_g {rho:6g} B {B:8.3g}: {dt:.3g} s ({by}) against "
              f"{dt1:.3g} s ({by1}): {dt1 / dt:.2f}x fewer steps")
    wall_min = total_s / 2 / 60
    note = "" if known else " (groups not yet run are left out: a lower bound)"
    print(f"estimated {total_s / 3600:.1f} core-hours, {wall_min:.0f} min on 2 cores: "
          f"{wall_min / 90:.1f}x the 90-minute target{note}")
    out = write("paper_cost", rows + [{"est_core_hours_total": total_s / 3600,
                                       "est_wall_min_2_cores": wall_min,
                                       "complete": known}])
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
