"""Refit every committed heights.nc with the current reading of S_c, and check that what
was there before is unchanged.

The committed studies' runs are not in git, so their critical_spacing.nc cannot be
remade by Snakemake without rerunning them; their heights.nc can be refitted. Each is
refitted with its config's fit: block (config/config.yaml, or config/paper.yaml deep-merged
over it; the paper study's shards too) by estimates.fit_all, exactly as the fit rule runs
it, and the main studies join their pile's repose.nc where it is committed. Every
variable the old file had must come back identical, to 1e-12 (the transition and
Appendix-A estimates: same code, same bootstrap draw, its n_boot read from the old file);
the reading's variables are new. Writes the files in place, and redraws every committed
figure made from committed files.

    python benchmarks/refit_committed.py [--check]   # --check: compare only, write nothing
"""

from __future__ import annotations

import argparse
import copy
from pathlib import Path

import numpy as np
import xarray as xr
import yaml

from elastogranular import estimates, gather

ROOT = Path(__file__).resolve().parents[1]
# heights.nc -> (config files, deep-merged in order; the study whose pile it may join)
STUDIES = {
    "results/heights.nc": (("config/config.yaml",), "results/repose.nc"),
    "results/rigid_rings/heights.nc": (("config/config.yaml",), "results/repose.nc"),
    "results/paper/heights.nc": (("config/config.yaml", "config/paper.yaml"),
                                 "results/paper/repose.nc"),
    "results/paper/rigid_rings/heights.nc": (("config/config.yaml", "config/paper.yaml"),
                                             "results/paper/repose.nc"),
    "results/paper/beta_he_sweep/heights.nc": (("config/config.yaml", "config/paper.yaml"),
                                               "results/paper/beta_he_sweep/repose.nc"),
    "results/paper/loose_rest/heights.nc": (("config/config.yaml", "config/paper.yaml"),
                                            "results/paper/repose.nc"),
}


def _shards() -> dict:
    """Every shard of the paper study that has run (config/paper_shards.tsv): its
    heights.nc, refitted with the paper study's fit: block (no pile joins a shard)."""
    from elastogranular import shards

    out = {}
    for r in shards.read((ROOT / "config/paper_shards.tsv").read_text()):
        h = shards.heights_file(f"results/paper/passes/{r['shard']}", r["study"])
        if (ROOT / h).exists():
            out[h] = (("config/config.yaml", "config/paper.yaml"), None)
    return out


STUDIES.update(_shards())

# the variables the reading adds (reading.variables, reading.measured_alpha)
READING_VARS = ("S_c_mle", "S_c_escape", "gamma_", "n_disagree_", "alpha_measured",
                "theory_S_c_at_alpha")


def merged(files) -> dict:
    out: dict = {}

    def deep(a, b):
        for k, v in b.items():
            a[k] = deep(a.get(k, {}), v) if isinstance(v, dict) and isinstance(
                a.get(k), dict) else copy.deepcopy(v)
        return a
    for f in files:
        deep(out, yaml.safe_load((ROOT / f).read_text()))
    return out


def reading_cfg(fit: dict) -> dict:
    return {"rule": fit.get("gamma_rule", "plateau"), "quantile": fit.get("gamma_quantile", 0.1),
            "plateau_fraction": fit.get("plateau_fraction", 0.6), "keep": fit.get("keep", 0.9)}


def refit(heights: str, cfg_files, repose: str | None) -> tuple[xr.Dataset, list[str]]:
    fit = merged(cfg_files)["fit"]
    rep = xr.load_dataset(ROOT / repose) if repose and (ROOT / repose).exists() else None
    h = xr.load_dataset(ROOT / heights)
    old_path = ROOT / heights.replace("heights.nc", "critical_spacing.nc")
    old = xr.load_dataset(old_path) if old_path.exists() else None
    # the bootstrap draw the file was made with (400 before files recorded n_boot)
    n_boot = int(old.attrs.get("n_boot", 400)) if old is not None else fit["n_boot"]
    new = estimates.fit_all(h, gamma=fit["gamma"], min_points=fit["min_points"],
                            n_boot=n_boot, level=fit.get("level", 0.9),
                            reading_cfg=reading_cfg(fit), repose=rep)
    changed = []
    if old is not None:
        for v in old.data_vars:
            if v.startswith(READING_VARS):
                continue  # the reading's own: they follow its inputs (repose.nc, say)
            a, b = old[v].values, new[v].values
            # least squares may differ in the last bit between BLAS builds
            same = (np.allclose(a, b, rtol=1e-12, atol=1e-12, equal_nan=True)
                    if a.dtype.kind == "f" else np.array_equal(a.astype(str), b.astype(str)))
            if not same:
                changed.append(v)
    return new, changed


# the committed figures drawn from committed files (not from runs), re-drawn from the
# refitted files (results dir -> its configs)
FIGURE_DIRS = {"results": ("config/config.yaml",),
               "results/paper": ("config/config.yaml", "config/paper.yaml")}


def redraw(results: str, cfg_files) -> list[str]:
    """Re-render every committed figure of a results folder that its files make."""
    from elastogranular import figures, study_kinds

    fig_cfg = merged(cfg_files)["figures"]
    done = []
    for name in study_kinds.FIGURE_INPUTS:
        out = ROOT / results / "figures" / name
        inputs = {k: ROOT / results / f for k, f in study_kinds.FIGURE_INPUTS[name].items()}
        if not out.with_suffix(".png").exists() or not all(f.exists() for f in inputs.values()):
            continue
        style = {**fig_cfg["common"], **(fig_cfg.get(name) or {})}
        figures.render(name, str(out), style, **{k: str(f) for k, f in inputs.items()})
        done.append(f"{results}/figures/{name}.png")
    return done


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="compare only")
    a = ap.parse_args()
    bad = 0
    for heights, (cfgs, repose) in STUDIES.items():
        new, changed = refit(heights, cfgs, repose)
        print(f"{heights}: {len(new.data_vars)} variables; "
              + (f"CHANGED: {', '.join(changed)}" if changed
                 else "the earlier estimates' variables identical"))
        bad += bool(changed)
        if not a.check:
            gather.write_netcdf(new, ROOT / heights.replace("heights.nc", "critical_spacing.nc"))
    if not a.check:
        for results, cfgs in FIGURE_DIRS.items():
            print("redrawn:", ", ".join(redraw(results, cfgs)))
    return int(bad > 0)


if __name__ == "__main__":
    raise SystemExit(main())
