"""The Snakemake workflow: a tiny real study end to end, rerun scope, config rejection."""

import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
import yaml
from tiny_study import make_workdir, reuse_or_run, smk

from elastogranular import estimates

ROOT = Path(__file__).resolve().parents[1]

pytestmark = pytest.mark.workflow


def job_counts(proc) -> dict[str, int]:
    """Rule -> job count from a dry run's 'Job stats' table (empty if nothing to do)."""
    text = proc.stdout + proc.stderr
    if "Job stats" not in text:
        return {}
    table = text.split("Job stats:", 1)[1]
    out = {}
    for line in table.splitlines()[3:]:
        m = re.match(r"^(\S+)\s+(\d+)$", line.strip())
        if not m:
            break
        out[m.group(1)] = int(m.group(2))
    out.pop("total", None)
    out.pop("all", None)
    return out


def edit_config(workdir: Path, edit) -> None:
    cfg = yaml.safe_load((workdir / "study.yaml").read_text())
    edit(cfg)
    (workdir / "study.yaml").write_text(yaml.safe_dump(cfg))


def dry_run_with(workdir: Path, edit) -> dict[str, int]:
    """The jobs a dry run plans with ``edit`` applied to the config (then undone)."""
    before = (workdir / "study.yaml").read_text()
    edit_config(workdir, edit)
    try:
        return job_counts(smk(workdir, "-n", "--configfile", "study.yaml"))
    finally:
        (workdir / "study.yaml").write_text(before)


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    return reuse_or_run(tmp_path_factory.mktemp("tiny"))


def test_tiny_study_outputs(study):
    res = study / "results/test"
    h = xr.open_dataset(res / "heights.nc")
    # The refined study: the start grid's 4 spacings plus the bisection spacings.
    assert {k: h.sizes[k] for k in ("mu", "B", "seed")} == {"mu": 1, "B": 1, "seed": 2}
    assert {1.0, 1.5, 2.0, 3.0} <= set(h["S_i"].values.tolist()) and h.sizes["S_i"] > 4
    run = h["round"].values >= 0
    assert (h["status"].values[run] == "ok").all()
    assert (h["status"].values[~run] == "not run").all()
    assert h["H_f_over_H_i"].values[run].size and np.isfinite(h["H_f_over_H_i"].values[run]).all()
    assert (h["round"].sel(S_i=[1.0, 1.5, 2.0, 3.0]) == 0).all() and int(h["round"].max()) >= 1
    assert all(e for e in h["chain_end"].values.ravel())  # every chain says how it ended
    assert float(h["H_f_over_H_i"].min()) < 0.9  # the sparsest loops lose grains
    # S_i in units of d, stored dimensionless (UDUNITS would read "d" as days), and in m
    assert h["H_f"].attrs["units"] == "m" and h["S_i"].attrs["units"] == "1"
    assert "grain diameter" in h["S_i"].attrs["long_name"] and h["S_i_m"].attrs["units"] == "m"
    for key in ("config_hash", "package_version", "lammps_version", "geometry_d"):
        assert key in h.attrs
    assert h.attrs["geometry_d_units"] == "m" and h.attrs["geometry_rho_g_units"] == "kg m-3"
    # each run folder holds its state point, resolved once by the planner, and the record
    # the runner made from it
    for rec in study.glob("results/test/runs/*/*/record.nc"):
        point = json.loads((rec.parent / "state_point.json").read_text())
        r = xr.open_dataset(rec)
        assert point["run_id"] == r.attrs["run_id"] == rec.parent.name
        assert float(r.attrs["param_S_i"]) == point["params"]["S_i"]
    # CF global attributes on every file the study writes, a run's record included
    for path in (res / "heights.nc", res / "critical_spacing.nc",
                 next(study.glob("results/test/runs/*/*/record.nc"))):
        a = xr.open_dataset(path).attrs
        assert a["Conventions"] == "CF-1.10" and "10.1039/D1SM00787D" in a["references"]
        assert a["title"].startswith("elastogranular") and "LAMMPS" in a["source"]
        assert "elastogranular" in a["history"]
    c = xr.open_dataset(res / "critical_spacing.nc")
    for var in ("S_c", "S_c_over_d", "S_c_over_d_sigma", "S_c_over_d_boot_lo", "slope",
                "n_points", "theory_S_c_f_over_d", "theory_S_c_B_over_d", "beta_he",
                "theory_branch", "S_c_transition_over_d", "S_c_transition_lo_over_d",
                "S_c_transition_bound", "S_c_bound", "S_c_in_bracket",
                "seed_bracket_lo_over_d"):
        assert var in c, var
    assert c["S_c"].attrs["units"] == "m"
    assert c.attrs["theory_H_i"] == 0.06 and c.attrs["theory_phi_rlp"] == 0.55
    # each seed's bracket was bisected to the tolerance (or the rounds ran out)
    width = (c["seed_bracket_hi_over_d"] - c["seed_bracket_lo_over_d"]).values
    ends = " ".join(h["chain_end"].values.ravel())
    assert np.nanmax(width) <= 0.15 + 1e-9 or "max_rounds" in ends
    for fig in ("heights_vs_spacings", "critical_vs_alpha", "sim_vs_theory", "column_snapshots"):
        for ext in ("png", "pdf"):
            f = res / "figures" / f"{fig}.{ext}"
            assert f.stat().st_size > 5000, f
    recs = sorted((res / "runs/standard").glob("*/record.nc"))
    assert len(recs) == int(run.sum())
    assert (res / "logs/simulate/runs/standard").is_dir() and (res / "benchmarks/gather").is_dir()
    # the record holds what figures need (no figure reads a run's working files)
    r = xr.open_dataset(recs[0])
    assert r["final_position"].dims == ("particle", "xyz")
    assert int((r["particle_type"] == 1).sum()) >= int(r["n_grains"]) - int(r["lost_atoms"])
    assert "snakemake" in r.attrs["package_versions"] and r.attrs["preset"] == "standard"
    # scene overrides (test.yaml's R_mold, H_i) give the runs their own folders
    assert all(p.parent.name == r2.attrs["run_id"] and len(p.parent.name.split("_")) == 5
               for p in recs[:1] for r2 in [r])
    listing = (res / "records/main.txt").read_text().split()
    assert sorted(listing) == sorted(str(p.relative_to(study)) for p in recs)


def test_every_spacing_of_a_seed_starts_from_its_one_pour(study):
    """Pour once, lift many: all spacings of a (mu, seed) share bit-identical grains."""
    from elastogranular import runner

    res = study / "results/test"
    pours = sorted((res / "pours").glob("*/record.nc"))
    assert len(pours) == 2  # one per seed, for every spacing and round
    by_seed: dict[int, set] = {}
    for path in sorted((res / "runs/standard").glob("*/record.nc")):
        r = xr.open_dataset(path)
        assert r.attrs["pour_protocol"] == "shared" and r.attrs["pour_status"] == "ok"
        by_seed.setdefault(int(r.attrs["param_seed"]), set()).add(
            (r.attrs["packing_sha256"], r.attrs["pour_run_id"]))
    assert all(len(v) == 1 for v in by_seed.values()) and len(by_seed) == 2
    hashes = {}
    for path in pours:
        p = xr.open_dataset(path)
        hashes[int(p.attrs["param_seed"])] = runner.packing_hash(p["final_position"].values)
        assert int(p["n_grains"]) < int(p["n_poured"])  # trimmed to H_i
    assert {s: next(iter(v))[0] for s, v in by_seed.items()} == hashes
    assert hashes[1] != hashes[2]


def test_rerun_scope_loop_knob_reuses_the_pours_grain_knob_does_not(study):
    loop = dry_run_with(study, lambda c: c["numerics"].update(bead_mass_scale=1.0))
    grain = dry_run_with(study, lambda c: c["numerics"].update(E_g_scale=0.5))
    assert loop["simulate"] == 8 and grain["simulate"] == 8 + 2  # + one pour per seed
    assert loop["refine"] == 1 and grain["refine"] == 1


def test_nothing_to_do_after_a_complete_run(study):
    assert job_counts(smk(study, "-n", "--configfile", "study.yaml")) == {}


def test_rerun_scope_new_mu(study):
    jobs = dry_run_with(study, lambda c: c["grid"]["mu"].append(0.3))
    # the new mu's start grid and its pours; refinement round 0 sees it (later rounds are
    # planned once it has run)
    assert jobs == {"simulate": 8 + 2, "refine": 1, "record_list": 1, "gather": 1, "fit": 1,
                    "critical_spacing_table": 1, "figure_heights_vs_spacings": 1,
                    "figure_critical_vs_alpha": 1, "figure_sim_vs_theory": 1}


def test_rerun_scope_figure_style(study):
    jobs = dry_run_with(study, lambda c: c["figures"]["sim_vs_theory"].update(dpi=150))
    assert jobs == {"figure_sim_vs_theory": 1}


def test_rerun_scope_fit_setting(study):
    jobs = dry_run_with(study, lambda c: c["fit"].update(gamma=0.85))
    # gamma says what stands: refinement round 0 is replanned, and what follows it
    assert jobs == {"refine": 1, "record_list": 1, "gather": 1, "fit": 1,
                    "critical_spacing_table": 1, "figure_heights_vs_spacings": 1,
                    "figure_critical_vs_alpha": 1, "figure_sim_vs_theory": 1}


def test_rerun_scope_reading_setting(study):
    # how a column is read (escape threshold): the fit and what reads it, no new runs
    jobs = dry_run_with(study, lambda c: c["fit"].update(keep=0.8))
    assert jobs == {"fit": 1, "critical_spacing_table": 1, "figure_heights_vs_spacings": 1,
                    "figure_critical_vs_alpha": 1, "figure_sim_vs_theory": 1}


def test_rerun_scope_bootstrap_setting(study):
    jobs = dry_run_with(study, lambda c: c["fit"].update(n_boot=60))
    assert jobs == {"fit": 1, "critical_spacing_table": 1, "figure_heights_vs_spacings": 1,
                    "figure_critical_vs_alpha": 1, "figure_sim_vs_theory": 1}


def test_side_studies_run_from_config(study):
    """Each scene is reachable from the config by its own target, and runs for real."""
    targets = ["ring_compression", "pile", "pedestal", "rigid_rings", "loop_bending",
               "animation", "compression", "helix", "helix_uncoil"]
    smk(study, "--cores", "2", *targets, "--configfile", "study.yaml")
    res = study / "results/test"
    ring = xr.open_dataset(res / "ring_compression.nc")
    assert ring["F"].attrs["units"] == "N" and ring["Delta"].attrs["units"] == "m"
    for k in ("ring_radius", "circumference", "EI"):
        assert k in ring.attrs
    assert float(abs(ring["relative_error"]).max()) < 0.03
    rep = xr.open_dataset(res / "repose.nc")
    assert rep["repose_angle"].attrs["units"] == "degree" and "arctan_mu" in rep
    ped = xr.open_dataset(res / "pedestal.nc")
    assert (ped["status"].values == "ok").all() and ped["series_mean_over_d"].ndim == 2
    assert ped["S_f"].dims == ("run", "spacing", "sector") and ped.sizes["sector"] == 8
    assert (ped["N_S"] == ped["n_loops"] + 1).all() and ped["H_top_over_d"].ndim == 2
    hx = xr.open_dataset(res / "helix/critical_spacing.nc")
    assert set(hx["mu"].values.tolist()) == {0.5} and float(hx["B"].values[0]) == 1.66
    hh = xr.open_dataset(res / "helix/heights.nc")
    assert sorted(hh["S_i"].values.tolist()) == [1.0, 3.0]  # its pitches
    un = xr.open_dataset(res / "helix_uncoil.nc")
    assert (un["status"].values == "ok").all() and int(un["turns_released"][0]) == 3
    assert np.isfinite(un["drop_over_pitch"].values[0]).sum() == 3
    rig = xr.open_dataset(res / "rigid_rings/critical_spacing.nc")
    assert np.isinf(rig["B"].values).all()  # rigid: the theory's beta_he = 0
    assert float(rig["beta_he"].max()) == 0
    lb = xr.open_dataset(res / "loop_bending.nc")
    assert lb.sizes["run"] == 4 and lb["y_tilde"].attrs["units"] == "m"
    assert np.isfinite(float(lb["slope"].sel(variable="H_i")))  # the varied variable
    assert np.isnan(float(lb["slope"].sel(variable="R_mold")))  # not varied: no slope
    comp = xr.open_dataset(res / "compression.nc")
    # strings, rigid rings and a helix, on one pour
    assert sorted(comp["form"].values.tolist()) == [0, 1, 2]
    assert sorted(comp["rigid"].values.tolist()) == [0, 0, 1]
    assert (comp["status"].values == "ok").all()
    assert comp["stress"].attrs["units"] == "Pa" and comp["stress"].ndim == 2
    strings = comp["form"].values == 0
    assert (comp["peak_stress"].values[strings] > 0).all()
    assert (comp["stood"].values[comp["form"].values < 2] == 1).all()
    assert np.isinf(comp["B"].values[comp["rigid"].values == 1]).all()
    helix = comp.isel(run=int(np.flatnonzero(comp["form"].values == 2)[0]))
    assert float(helix["B"]) == 1.66 and np.isfinite(float(helix["max_loop_tension_final"]))
    table = (res / "compression_table.md").read_text()
    runs, pairs, foot, hpairs, hfoot = table.strip().split("\n\n")
    assert "rigid rings" in runs and "helix (B = 1.66 J)" in runs
    assert runs.count("\n") == 1 + comp.sizes["run"]
    assert pairs.count("\n") == hpairs.count("\n") == 2  # header, rule and the one pair
    assert foot.startswith("Rigid rings bear more in") and "of 1 pairs" in foot
    assert hfoot.startswith("A helix bears more in") and "of 1 pairs" in hfoot
    for fig in ("ring_compression", "repose_angle", "pedestal_spacings", "rigid_vs_strings",
                "loop_bending", "compression_curves", "compression_peak", "pedestal_height",
                "pedestal_final_spacing", "helix_vs_loops", "helix_uncoil",
                "helix_uncoil_snapshots"):
        assert (res / "figures" / f"{fig}.png").stat().st_size > 5000, fig
    from PIL import Image

    for gif in ("lift_animation", "helix_uncoil_animation"):
        with Image.open(res / f"figures/{gif}.gif") as im:
            assert im.n_frames > 5, gif
    # the rigid rings are refined (refine: true): rounds past the start grid, chain ended
    rh = xr.open_dataset(res / "rigid_rings/heights.nc")
    assert rh.attrs["refined"] == 1 and rh["chain_end"].item() != ""
    assert set(rh["round"].values[rh["round"].values >= 0].tolist()) >= {0, 1}
    recs = list((res / "rigid_rings/runs/standard").glob("*/record.nc"))
    assert len(recs) == rh.attrs["n_runs"] > 2
    assert "rigid_rings" in xr.open_dataset(recs[0]).attrs["effects"]
    assert job_counts(smk(study, "-n", *targets, "--configfile", "study.yaml")) == {}


def test_rerun_scope_figure_module_edit(study):
    """A figure module is an input of its rule: editing it reruns that figure alone."""
    import elastogranular.figures as figs

    module = Path(figs.__file__).parent / "sim_vs_theory.py"
    text, st = module.read_text(), module.stat()
    module.write_text(text + "# an edit\n")  # Snakemake reruns on changed content
    try:
        jobs = job_counts(smk(study, "-n", "--configfile", "study.yaml"))
    finally:
        module.write_text(text)
        os.utime(module, (st.st_atime, st.st_mtime))
    assert jobs == {"figure_sim_vs_theory": 1}


def test_accuracy_cost_study_runs_and_writes_its_docs_table(study):
    """The CI-sized accuracy-cost study runs for real: the base's chains bisect, every
    other variant starts from the base's brackets on the same pours; its table, generated
    from accuracy_cost.nc, lands between its page's markers by the splice step."""
    (study / "docs").mkdir(exist_ok=True)
    page = study / "docs" / "numerics_and_cost.md"
    shutil.copy(ROOT / "docs" / "numerics_and_cost.md", page)
    args = ["accuracy_cost", "--configfile", "study.yaml", "config/accuracy_cost_test.yaml"]
    smk(study, "--cores", "2", *args)
    res = study / "results/accuracy_test"
    ds = xr.open_dataset(res / "accuracy_cost.nc")
    assert sorted(ds["variant"].values) == [
        "standard", "standard+lift_speed_0", "standard+lift_speed_0.5",
        "standard+settle_early_stop_0", "true_mass_loops"]
    # every variant ran both seeds; the variants other than the base at least two runs
    n = ds["n_runs"].isel(line=0)
    assert (n >= 2).all() and int(n.sel(variant="standard").min()) == 3
    kinds = set(ds["seed_bracket_kind"].values.ravel())
    assert kinds <= {"bracket", "all_stand", "all_fall"}
    # paired: every variant lifted the base's pours, so at a spacing both ran the packing
    # is the same; the base against itself is exactly zero
    dH = ds["dH_f_over_H_i_vs_numerics_reference"].sel(variant="standard")
    assert np.isfinite(dH.values).sum() >= 4
    assert float(ds["core_seconds_per_chain"].sel(variant="true_mass_loops").isel(line=0)) > \
        float(ds["core_seconds_per_chain"].sel(variant="standard").isel(line=0))
    # the early stop after the lift, from the same pour: the target
    assert ds.attrs["early_stop_step_saving_min"] >= 0.3
    assert ds.attrs["early_stop_max_rel_dH_f"] <= 0.005
    assert ds["core_seconds"].attrs["units"] == "s" and "config" in ds.attrs
    records = [study / p for p in (res / "records/accuracy_cost.txt").read_text().split()]
    pours = {xr.open_dataset(p).attrs["pour_run_id"] for p in records}
    assert len(records) == int(n.sum()) and len(pours) == 2  # one pour per seed, shared
    table = (res / "accuracy_cost_table.md").read_text()
    subprocess.run([sys.executable, "-m", "elastogranular.cli", "splice", "--table",
                    str(res / "accuracy_cost_table.md")],
                   cwd=study, check=True, capture_output=True)
    readme = page.read_text()
    start = readme.index("<!-- accuracy-cost-table:start")
    assert table in readme[start:readme.index("<!-- accuracy-cost-table:end")]
    assert (res / "figures/accuracy_cost.png").stat().st_size > 5000
    assert job_counts(smk(study, "-n", *args)) == {}


def test_report_bundles_figures_with_captions(study):
    smk(study, "--report", "report.html", "--configfile", "study.yaml")
    html = (study / "report.html").read_text(errors="ignore")
    assert "column_snapshots.png" in html and "sim_vs_theory.png" in html
    assert "Final columns across S_i" in html  # the caption, with the config filled in


def test_run_logs_show_progress(study):
    log = next((study / "results/test/logs/simulate/runs/standard").glob("*.log")).read_text()
    assert re.search(r"phase settle at simulated \d+\.\d+ s of at most \d+\.\d+ s", log)


def test_a_study_picks_its_own_preset(tmp_path):
    def edit(c):
        c["scenes"]["pile"]["preset"] = "fast"

    wd = make_workdir(tmp_path, edit)
    out = smk(wd, "-n", "pile", "--configfile", "study.yaml").stdout
    assert "results/test/pile/runs/fast/" in out and "pile/runs/standard/" not in out


def test_paper_config_plans(tmp_path):
    shutil.copytree(ROOT / "config", tmp_path / "config")
    jobs = job_counts(smk(tmp_path, "-n", "--configfile", "config/paper.yaml"))
    # the start grid and one pour per (mu, seed); grid.more_seeds adds 3 + 4 + 14 + 2 seeds'
    # chains (5 start columns and a pour each)
    light = 6 * 5 * 3 + 6 * 3 + (3 + 4 + 14 + 2) * (5 + 1)
    assert jobs["simulate"] == light
    # the beta_he sweep: three B at glass density, on pours of its own (rho_g is a pour key)
    jobs = job_counts(smk(tmp_path, "-n", "beta_he_sweep", "--configfile", "config/paper.yaml"))
    # its more_seeds add 93, 45 and 31 seed lines (B x 0.1, 1, 10) of 5 start columns, on
    # 3, 11, 27, 36 and 19 new glass pours at mu = 0.15-0.55
    more = (93 + 45 + 31) * 5 + (3 + 11 + 27 + 36 + 19)
    # and its fit joins the sweep's pile (fit.measured_alpha): 5 mu, 2 seeds, no pours
    pile = 5 * 2
    assert jobs["simulate"] == light + 3 * (6 * 5 * 3) + 6 * 3 + more + pile
    assert jobs["collect_beta_he_pile"] == 1
    assert jobs["refine"] == 2 and jobs["s_c_map_table"] == 1 and jobs["figure_s_c_map"] == 1


def test_paper_passes_merge_into_the_committed_study_without_a_run(tmp_path):
    """--config merge_shards=true builds the paper study's heights, S_c and table from its
    committed shards alone (config/paper_shards.tsv): no column runs, a mu line run by one
    shard comes back with the shard's own S_c (its intervals as the shard's heights give
    them at the study's n_boot, which the shards' own files may predate), a line that
    shards of more seeds extend with all their seeds, and the table is the committed one."""
    from elastogranular import config, shards

    shutil.copytree(ROOT / "config", tmp_path / "config")
    shutil.copytree(ROOT / "results/paper/passes", tmp_path / "results/paper/passes")
    args = ("--configfile", "config/paper.yaml", "--config", "merge_shards=true")
    # the sweep's fit joins its pile, which a merge reads as committed, and refuses without
    proc = smk(tmp_path, "-n", "beta_he_sweep", *args, check=False)
    assert proc.returncode != 0 and "beta_he_sweep/repose.nc" in proc.stdout + proc.stderr
    (tmp_path / "results/paper/beta_he_sweep").mkdir(parents=True)
    shutil.copy(ROOT / "results/paper/beta_he_sweep/repose.nc",
                tmp_path / "results/paper/beta_he_sweep/repose.nc")
    jobs = job_counts(smk(tmp_path, "-n", *args))
    assert "simulate" not in jobs and "refine" not in jobs and jobs["gather"] == 1
    smk(tmp_path, "--cores", "1", *args)
    out = tmp_path / "results/paper"
    merged = xr.load_dataset(out / "critical_spacing.nc")
    sheet = shards.read((ROOT / "config/paper_shards.tsv").read_text())
    listed = shards.passes(sheet, "results/paper/passes")["main"]
    owns = [xr.load_dataset(ROOT / d / "critical_spacing.nc") for d in listed]
    mus = [m for own in owns for m in own["mu"].values.tolist()]
    fit = config.load_workflow_config(ROOT / "config/config.yaml",
                                      ROOT / "config/paper.yaml")["fit"]
    assert merged.attrs["n_boot"] == fit["n_boot"] and merged.attrs["bootstrap_rng_seed"] == 0
    for d, own in zip(listed, owns, strict=True):
        for mu in own["mu"].values:
            if mus.count(mu) == 1:
                for v in ("S_c_transition_over_d", "S_c_over_d"):  # no resampling in these
                    np.testing.assert_array_equal(merged[v].sel(mu=mu).values,
                                                  own[v].sel(mu=mu).values)
                refit = estimates.fit_all(xr.load_dataset(ROOT / d / "heights.nc").sel(mu=[mu]),
                                          fit["gamma"], fit["min_points"], fit["n_boot"],
                                          level=fit["level"])
                for v in ("S_c_transition_lo_over_d", "S_c_transition_hi_over_d"):
                    np.testing.assert_array_equal(merged[v].sel(mu=mu).values,
                                                  refit[v].sel(mu=mu).values)
    for mu in {m for m in mus if mus.count(m) > 1}:  # lines extended by more_seeds
        n = sum(int(own["n_seeds"].sel(mu=mu).sum()) for own in owns if mu in own["mu"])
        assert int(merged["n_seeds"].sel(mu=mu).sum()) == n > 3
    assert mus.count(0.45) > 1 and merged["mu"].values.tolist() == sorted(set(mus))
    assert (out / "critical_spacing_table.md").read_text() == (
        ROOT / "results/paper/critical_spacing_table.md").read_text()
    # the sweep's passes give the S_c map's table, the committed one, again without a run
    jobs = job_counts(smk(tmp_path, "-n", "beta_he_sweep", *args))
    assert "simulate" not in jobs and jobs["gather_beta_he_sweep"] == 1
    smk(tmp_path, "--cores", "1", "beta_he_sweep", *args)
    assert (out / "s_c_map_table.md").read_text() == (
        ROOT / "results/paper/s_c_map_table.md").read_text()


@pytest.mark.parametrize(
    "edit, needle",
    [
        (lambda c: c["grid"].update(mu=[-0.5]), "mu"),
        (lambda c: c["numerics"].update(lift_sped=0.1), "lift_sped"),
        (lambda c: c["scene"].update(d=0.05), "d = 0.05"),
        (lambda c: c["grid"].update(S_i=[0.1]), "S_i >= h/d"),
        (lambda c: c["fit"].update(gamma=1.5), "gamma"),
        (lambda c: c.update(refine={"tolerance": 0.001, "max_rounds": 2}), "tolerance"),
        (lambda c: c.update(refine={"tolerance": 0.1, "max_rounds": 50}), "max_rounds"),
        (lambda c: c["scenes"]["pedestal"].update(mu=[0.2]), "scenes.pedestal.mu"),
        (lambda c: c["scenes"]["ring_compression"]["scene"].update(ring_load_max=900),
         "ring_load_max"),
        (lambda c: c["loop_bending"]["base"].update(d=0.03), "d = 0.03"),
        (lambda c: c["snapshots"].update(seed=7), "snapshots: no runs"),
        (lambda c: c.update(accuracy_cost={"knobs": {"lift_speed": [50.0]}}),
         "lift_speed = 50.0 is out of range"),
        (lambda c: c.update(accuracy_cost={"lines": [{"mu": 0.3, "B": 0.166,
                                                       "S_i": [0.1, 1.0]}],
                                           "reference": {"lines": [0]},
                                           "protocol_reference": {"lines": [0]}}),
         "invalid accuracy_cost run"),
        (lambda c: c.update(accuracy_cost={"protocol_reference": {"bead_spacing": 1.0}}),
         "protocol_reference moves"),
        (lambda c: c.update(accuracy_cost={"lines": [{"mu": 0.3, "B": 0.166,
                                                       "S_i": [1.0, 2.0]}]}),
         "accuracy_cost.reference.lines = [1]"),
    ],
)
def test_invalid_config_rejected_before_any_run(tmp_path, edit, needle):
    wd = make_workdir(tmp_path, edit)
    proc = smk(wd, "-n", "--configfile", "study.yaml", check=False)
    assert proc.returncode != 0
    assert needle in proc.stdout + proc.stderr
    assert not (wd / "results").exists()


def test_a_staircase_study_starts_with_its_pilot_alone(tmp_path):
    """refine.design staircase, one pilot seed: the start grid runs seed 1 only (4 main
    columns, 1 pour, against 8 and 2), before any LAMMPS run."""
    def stairs(c):
        c["refine"].update(design="staircase", pilot_seeds=1)
    bisect = job_counts(smk(make_workdir(tmp_path / "b"), "-n", "--configfile", "study.yaml",
                            "--", "results/test/heights.nc"))
    stair = job_counts(smk(make_workdir(tmp_path / "s", stairs), "-n", "--configfile",
                           "study.yaml", "--", "results/test/heights.nc"))
    assert bisect["simulate"] - stair["simulate"] == 5  # seed 2's 4 columns and its pour


def test_a_config_typo_names_the_key_without_the_schema(tmp_path):
    for edit, needle in ((lambda c: c.update(gird={"mu": [0.3]}), "'gird' was unexpected"),
                         (lambda c: c["fit"].update(keep=1.5), "['fit']['keep']")):
        wd = make_workdir(tmp_path / needle[:4].strip("'[]"), edit)
        proc = smk(wd, "-n", "--configfile", "study.yaml", check=False)
        out = proc.stdout + proc.stderr
        assert proc.returncode != 0 and needle in out
        assert len(out.splitlines()) < 40  # not the schema


def test_a_side_study_switched_off_with_null_is_not_planned(tmp_path):
    wd = make_workdir(tmp_path / "off", lambda c: c["scenes"].update(pedestal=None))
    proc = smk(wd, "--list-target-rules", "--configfile", "study.yaml")
    rules = set(proc.stdout.split())
    assert "pedestal" not in rules and {"rigid_rings", "pile", "scenes"} <= rules
    # the pile off while the fit compares at its measured alpha: named, not silently dropped
    wd = make_workdir(tmp_path / "pile", lambda c: (c["scenes"].update(pile=None),
                                                    c["fit"].update(measured_alpha=True)))
    proc = smk(wd, "-n", "--configfile", "study.yaml", check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0 and "fit.measured_alpha" in out and "scenes.pile" in out


def test_large_grid_commands_stay_far_below_the_argument_limit(tmp_path):
    """A 5000-run grid plans, and no shell command grows with the number of runs (Linux
    caps one argument, and so a whole bash -c command, at 128 KiB). The simulate rule's
    command names its run's state-point file (written by the rule, so a dry run prints no
    command for it), never the run's values."""
    def edit(c):
        c["grid"].update(mu=[round(0.05 * k, 2) for k in range(1, 11)],
                         B=[0.0166, 0.166, 1.66, 16.6, 50.0],
                         S_i=[1.0 + 0.1 * k for k in range(20)], seeds=list(range(1, 6)))
        c["snapshots"]["mu"] = 0.05
        # every seed in the start grid (a staircase plans each line's pilot seeds only)
        c.setdefault("refine", {})["design"] = "bisect"

    wd = make_workdir(tmp_path, edit)
    proc = smk(wd, "-n", "-p", "--configfile", "study.yaml")
    assert job_counts(proc)["simulate"] == 5000 + 10 * 5  # runs + a pour per (mu, seed)
    lines = (proc.stdout + proc.stderr).splitlines()
    cmds = [ln.split("Shell command: ", 1)[1].strip() for ln in lines if "Shell command: " in ln]
    cmds = [c for c in cmds if c and c != "None"]  # record_list runs Python, no shell
    assert {c.split()[1] for c in cmds} >= {"gather", "fit", "plot"}
    longest = max(len(c.encode()) for c in cmds)
    assert longest < 16 * 1024, longest
    from elastogranular import config, study

    cfg = config.load_workflow_config(ROOT / "config/config.yaml", wd / "study.yaml")
    runs = study.plan(cfg)["main"]
    assert len(runs) == 5000
    assert max(len(json.dumps(study.state_point(r))) for r in runs[::250]) < 16 * 1024
    rule = (ROOT / "workflow/rules/simulate.smk").read_text()
    assert "--state-point {params.out}/state_point.json" in rule and "{params.point}" not in rule


def test_studies_with_different_overrides_keep_their_own_runs(tmp_path):
    """Two configs that differ only in scene: H_i write disjoint run folders, and the
    first needs no rerun after the second has run."""
    def small(c, H_i):
        c["grid"].update(S_i=[2.0], seeds=[1])
        c["scene"]["H_i"] = H_i

    wd = make_workdir(tmp_path, lambda c: small(c, 0.06))
    other = yaml.safe_load((wd / "study.yaml").read_text())
    other["scene"]["H_i"] = 0.05
    (wd / "other.yaml").write_text(yaml.safe_dump(other))
    target = "results/test/heights.nc"
    smk(wd, "--cores", "2", target, "--configfile", "study.yaml")
    first = {p.parent.name for p in (wd / "results/test/runs/standard").glob("*/record.nc")}
    smk(wd, "--cores", "2", target, "--configfile", "other.yaml")
    both = {p.parent.name for p in (wd / "results/test/runs/standard").glob("*/record.nc")}
    assert len(first) == 1 and len(both) == 2 and first < both
    jobs = job_counts(smk(wd, "-n", target, "--configfile", "study.yaml"))
    assert "simulate" not in jobs and jobs  # only the gather side reruns
