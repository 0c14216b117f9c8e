"""The study planner: config in, runs out (folders, sweep values, blocks), checked early."""

import copy
import json
from pathlib import Path

import numpy as np
import pytest

from elastogranular import (
    config,
    identity,
    params,
    refine,
    scene,
    shards,
    sources,
    study,
    study_kinds,
    theory,
    timestep,
)

ROOT = Path(__file__).resolve().parents[1]


def merged(*names, edit=None):
    """config.yaml with each named file deep-merged over it (as snakemake --configfile)."""
    cfg = config.load_workflow_config(ROOT / "config/config.yaml",
                                      *(ROOT / "config" / n for n in names))
    if edit:
        edit(cfg)
    return cfg


def test_default_run_ids_are_readable_and_overrides_add_a_hash():
    p = config.resolve({}, {"mu": 0.3, "B": 0.166, "S_i": 1.5, "seed": 2})
    assert identity.run_id("column", p) == "mu0.300_B1.660e-01_S1.500_s2"
    q = config.resolve({"scene": {"H_i": 0.05}}, {"mu": 0.3, "B": 0.166, "S_i": 1.5, "seed": 2})
    rid = identity.run_id("column", q)
    assert rid.startswith("mu0.300_B1.660e-01_S1.500_s2_") and len(rid.split("_")[-1]) == 8
    r = config.resolve({"scene": {"H_i": 0.06}}, {"mu": 0.3, "B": 0.166, "S_i": 1.5, "seed": 2})
    assert identity.run_id("column", r) != rid  # another value, another hash
    same = config.resolve({"scene": {"H_i": 0.16}}, {"mu": 0.3, "B": 0.166, "S_i": 1.5,
                                                      "seed": 2})
    assert identity.run_id("column", same) == identity.run_id("column", p)  # the default itself
    cad = config.resolve({"numerics": {"output_every": 0.05, "dump_every": 0.02}},
                         {"mu": 0.3, "B": 0.166, "S_i": 1.5, "seed": 2})
    assert identity.run_id("column", cad) == identity.run_id("column", p)  # cadence: no identity
    ref = config.resolve({"preset": "reference"}, {"mu": 0.3, "B": 0.166, "S_i": 1.5,
                                                    "seed": 2})
    assert identity.run_id("column", ref, "reference") == identity.run_id("column", p)
    assert identity.run_id("column", ref, "standard") != identity.run_id("column", p)


def test_scene_ids_hold_only_the_keys_a_scene_sweeps():
    pile = config.resolve({}, {"mu": 0.3, "seed": 1}, scene="pile")
    assert identity.run_id("pile", pile) == "mu0.300_s1"
    ring = config.resolve({}, {"B": 0.166}, scene="ring_compression")
    assert identity.run_id("ring_compression", ring) == "B1.660e-01"


def test_default_study_plan():
    cfg = merged()
    runs = study.plan(cfg)
    main = runs["main"]
    assert len(main) == 3 * 1 * 6 * 3
    assert main[0]["path"] == "runs/standard/mu0.100_B1.660e-01_S0.500_s1"
    assert {r["scene"] for r in main} == {"column"} and main[0]["ranks"] == 1
    assert set(runs) == {"main", "rigid_rings", "pedestal", "pile", "ring_compression",
                         "loop_bending", "animation", "accuracy_cost", "compression", "helix",
                         "helix_uncoil"}
    assert all(r["path"].startswith("pile/runs/standard/") for r in runs["pile"])
    assert len(runs["rigid_rings"]) == 36 and runs["rigid_rings"][0]["B"] is None
    assert len(runs["ring_compression"]) == 1
    table = study.runs_table(runs)
    pours = [k for k, r in table.items() if r["scene"] == "pour"]
    assert all(k.startswith("pours/") for k in pours)
    # No folder shared by two studies (the shared pours are their own folders).
    assert len(table) - len(pours) == sum(len(v) for v in runs.values())


def test_loop_bending_runs_carry_their_geometry_and_what_they_vary():
    runs = study.plan_study(merged(), "loop_bending")
    assert len(runs) == 9 * 2
    base = [r for r in runs if r["varied"] == "base"]
    assert len(base) == 2 and base[0]["run_id"] == "mu0.300_B1.660e-01_S0.600_s1"
    h = [r for r in runs if r["varied"] == "h"]
    assert {r["blocks"]["scene"]["h"] for r in h} == {0.001, 0.0025}
    assert len({r["path"] for r in runs}) == len(runs)


def test_accuracy_round_zero_is_the_base_on_shared_pours():
    cfg = merged()
    runs = study.plan_study(cfg, "accuracy_cost")
    block = cfg["accuracy_cost"]
    n = sum(len(ln["S_i"]) for ln in block["lines"]) * len(block["seeds"])
    assert len(runs) == n and {r["variant"] for r in runs} == {block["base"]}
    assert all(r["ranks"] == 1 and r["timeout_s"] == 10800 and r["round"] == 0 for r in runs)
    assert all(r["path"].startswith(f"accuracy_cost/{block['base']}/") for r in runs)
    # the accuracy study pours where the main study does: the same packings
    main = {r["pour"] for r in study.plan_study(cfg, "main")}
    assert {r["pour"] for r in runs if r["mu"] in (0.1, 0.3)} <= main | {
        f"pours/mu{m:.3f}_s4" for m in (0.1, 0.3)}


def test_configs_that_differ_in_one_override_share_no_run():
    a = study.plan(merged("test.yaml"))
    b = study.plan(merged("test.yaml", edit=lambda c: c["scene"].update(H_i=0.05)))
    pa = {r["path"] for r in a["main"]}
    pb = {r["path"] for r in b["main"]}
    assert len(pa) == len(pb) == 8 and not pa & pb


@pytest.mark.parametrize("edit, needle", [
    (lambda c: c["grid"].update(mu=[3.0]), "invalid grid run"),
    (lambda c: c["grid"].update(S_i=[20.0]), "S_i = 20 d leaves no loop below H_i"),
    (lambda c: c["scenes"]["pile"].update(mu=[-1]), "invalid pile run"),
    (lambda c: c["scenes"]["pedestal"].update(mu=[0.2]), "scenes.pedestal.mu values [0.2]"),
    (lambda c: c["scenes"]["rigid_rings"].pop("S_i"), "rigid_rings: S_i is missing"),
    (lambda c: c["grid"].update(S_i=[1.0, 1.0001]), "runs collide"),
    (lambda c: c["loop_bending"]["vary"].update(h=[0.02]), "invalid loop_bending run"),
    (lambda c: c["scenes"]["compression"].update(mu=[0.2], helix=None),
     "scenes.compression.mu values"),
    # the helix pairs with the strings: its mu and seeds are theirs
    (lambda c: c["scenes"]["compression"].update(helix={"S_i": [1.0], "B": [1.66],
                                                        "seeds": [7]}),
     "scenes.compression.helix.seeds = [7]"),
    # the preset's softened strings under a plate: refused, naming the knob, before any run
    (lambda c: c["scenes"]["compression"]["numerics"].pop("bond_stiffness_scale"),
     "invalid compression run"),
    # a fate bound that a standing column could meet
    (lambda c: c["numerics"].update(fate_stop=True, fate_height=0.95), "fate_height < 0.9"),
    (lambda c: c["protocol"].update(name="slow"), "protocol.name = 'slow' is unknown"),
])
def test_bad_values_are_refused_with_the_study_named(edit, needle):
    cfg = merged()
    edit(cfg)
    with pytest.raises(params.ParameterError, match=None) as exc:
        study.plan(cfg)
    assert needle in str(exc.value)


def test_snapshot_runs_and_state_points():
    cfg = merged()
    main = study.plan(cfg)["main"]
    snap = study.snapshot_runs(cfg, main)
    assert [r["S_i"] for r in snap] == [0.5, 1.0, 1.5, 2.0, 3.0, 4.0]
    # a run's state point: resolved and validated once, its id the planner's
    point = study.state_point(snap[0])
    assert point["run_id"] == snap[0]["run_id"] and point["scene"] == "column"
    assert point["params"] == params.validate(point["params"], "column")
    assert {k: point["params"][k] for k in ("mu", "B", "S_i", "seed")} == {
        "mu": 0.3, "B": 0.166, "S_i": 0.5, "seed": 1}
    assert identity.run_id("column", point["params"], point["preset"]) == point["run_id"]
    json.dumps(point)  # what the simulate rule writes
    pile = study.plan_study(cfg, "pile")[0]
    assert study.state_point(pile)["params"]["R_mold"] == 0.06  # the pile's own block
    pour = study.state_point(study.pour_run(snap[0]))
    assert pour["scene"] == "pour" and pour["run_id"] == snap[0]["pour"].split("/")[-1]
    bad = copy.deepcopy(cfg)
    bad["snapshots"]["seed"] = 9
    with pytest.raises(params.ParameterError, match="snapshots: no runs"):
        study.snapshot_runs(bad, main)


def test_targets_and_figures_follow_the_studies_table():
    cfg = merged("test.yaml")
    runs = study.plan(cfg)
    assert study.targets(cfg, runs, "animation") == ["figures/lift_animation.gif"]
    assert "rigid_rings/critical_spacing.nc" in study.targets(cfg, runs, "rigid_rings")
    assert study.figure_inputs("rigid_vs_strings", runs) == {
        "critical": "critical_spacing.nc", "rigid": "rigid_rings/critical_spacing.nc"}
    assert study.figure_inputs("rigid_vs_strings", {"main": []}) == {}
    figs = study.study_figures(cfg, runs)
    assert "column_snapshots" in figs and "lift_animation" in figs
    assert "helix_uncoil_snapshots" in figs  # config.yaml's uncoiling dumps a trajectory
    rules = (ROOT / "workflow/rules/figures.smk").read_text()
    for name, s in study_kinds.STUDIES.items():
        for f in s.figures:
            assert f in study_kinds.FIGURE_INPUTS or f in study_kinds.TRAJECTORY_FIGURES or (
                f in study_kinds.RECORD_FIGURES and f'"{f}"' in rules), name
    assert study_kinds.TRAJECTORY_FIGURES == {"lift_animation": "animation",
                                              "helix_uncoil_snapshots": "helix_uncoil",
                                              "helix_uncoil_animation": "helix_uncoil"}
    # a figure drawn from a trajectory needs one: none dumped, none asked for
    cfg["scenes"]["helix_uncoil"]["numerics"]["dump_every"] = 0.0
    figs = study.study_figures(cfg, runs)
    assert "helix_uncoil" in figs and "helix_uncoil_snapshots" not in figs
    assert "figures/helix_uncoil_animation.gif" not in study.targets(cfg, runs, "helix_uncoil")


def test_a_large_grid_plans_quickly_and_uniquely():
    cfg = merged(edit=lambda c: c["grid"].update(
        mu=[round(0.05 * k, 2) for k in range(1, 11)], B=[0.0166, 0.166, 1.66, 16.6, 50.0],
        S_i=[0.5 + 0.25 * k for k in range(20)], seeds=list(range(1, 6))))
    for k in ("scenes", "loop_bending", "animation", "accuracy_cost"):
        cfg.pop(k)
    # the default config's staircase: the start grid holds each line's 3 pilot seeds
    assert len(study.plan(cfg)["main"]) == 10 * 5 * 20 * 3
    cfg["refine"]["design"] = "bisect"
    main = study.plan(cfg)["main"]
    assert len(main) == 10 * 5 * 20 * 5 == 5000
    assert len({r["path"] for r in main}) == 5000


def test_a_run_takes_only_its_blocks_from_a_workflow_config():
    blocks = config.load_run_config(str(ROOT / "config/config.yaml"))
    assert set(blocks) == {"preset", "scene", "protocol", "numerics"}
    p = config.resolve(blocks, {"mu": 0.4, "B": 0.166, "S_i": 1.2, "seed": 1})
    assert p["H_i"] == 0.16 and p["lift_speed"] == 0.2 and p["lift_stage"] == 0.0


def test_an_unknown_top_level_key_is_refused(tmp_path):
    f = tmp_path / "c.yaml"
    f.write_text("preset: standard\nscenee: {}\n")
    with pytest.raises(params.ParameterError, match="unknown top-level key"):
        config.load_run_config(str(f))


def test_spacings_and_loop_knobs_share_a_pour_grain_knobs_do_not():
    def pour(numerics=None, scene=None, protocol=None, **sweep):
        s = {"mu": 0.3, "B": 0.166, "S_i": 1.5, "seed": 1, **sweep}
        p = config.resolve({"numerics": numerics or {}, "scene": scene or {},
                            "protocol": protocol or {}}, s)
        return identity.pour_id(p)

    base = pour()
    assert base == "mu0.300_s1"
    # Loops, lift and settle do not touch the grains' pour.
    for same in (pour(S_i=3.0), pour(B=1.66), pour({"bead_mass_scale": 1.0}),
                 pour({"bead_spacing": 1.0, "bond_stiffness_scale": 1.0}),
                 pour({"t_settle_max": 3.0}, protocol={"lift_speed": 0.02}),
                 pour(protocol={"name": "staged"}), pour(scene={"E_l": 5e8}),
                 pour(scene={"rho_l": 500.0})):
        assert same == base
    # Friction, seed, geometry and grain numerics make another pour.
    others = [pour(mu=0.5), pour(seed=2), pour({"E_g_scale": 0.1}), pour({"dt_safety": 0.25}),
              pour({"ke_rest": 1e-7}), pour(scene={"H_i": 0.08}), pour(scene={"h": 0.002}),
              pour(scene={"rho_g": 70.0})]
    assert base not in others and len(set(others)) == len(others)


def test_plan_lists_each_shared_pour_once_and_inline_runs_have_none():
    cfg = merged()
    runs = study.plan(cfg)
    table = study.runs_table(runs)
    pours = {k: r for k, r in table.items() if r["scene"] == "pour"}
    main = runs["main"]
    # 3 mu x 3 seeds pours for 54 main runs; rigid rings share the main geometry's pours.
    assert {r["pour"] for r in main} <= set(pours)
    assert len({r["pour"] for r in main}) == 9
    assert all(r["pour"] is None for r in runs["pile"] + runs["ring_compression"])
    inline = merged(edit=lambda c: c.update(numerics={"shared_pour": False}))
    assert all(r["pour"] is None for r in study.plan(inline)["main"])
    p = pours[main[0]["pour"]]
    assert p["blocks"] == {"preset": "standard", "scene": {}, "numerics": {}}


def _resolved(run):
    return config.resolve(run["blocks"], {k: run[k] for k in params.SWEEP_KEYS})


def test_paper_config_is_the_authors_input_and_a_beta_he_sweep_across_both_branches():
    cfg = merged("paper.yaml")
    plan = study.plan(cfg)
    main, sweep = plan["main"], plan["beta_he_sweep"]
    p, ps = _resolved(main[0]), _resolved(sweep[0])
    for k, v in sources.AUTHORS_INPUT.items():
        assert p[k] == pytest.approx(v, rel=1e-12), k
        assert ps[k] == pytest.approx(2500.0 if k == "rho_g" else v, rel=1e-12), k
        # the provenance table names what the authors used wherever it is not the default
        if v != params.PHYSICS[k].default:
            assert f"the authors' input: {v:.4g}" in sources.SOURCE[k], k
    B_authors = sources.bending_coefficient(p["E_l"], p["h"])
    assert cfg["grid"]["B"] == [pytest.approx(B_authors, rel=1e-6)]
    mus = cfg["grid"]["mu"]
    assert len(mus) >= 6 and set(mus) <= set(sources.AUTHORS_MU)
    assert min(mus) <= 0.1 and max(mus) >= 0.5  # both alpha ranges the paper simulated
    assert len(cfg["grid"]["seeds"]) >= 3
    block = cfg["scenes"]["beta_he_sweep"]
    assert block["mu"] == mus and max(block["B"]) / min(block["B"]) >= 99
    th = theory.critical_spacing(np.array(mus)[:, None], np.array(block["B"])[None, :],
                                 ps["rho_g"], ps["g"], ps["H_i"], ps["R_mold"], ps["h"])
    assert set(th["branch"].ravel()) == {"friction", "bending"}
    # the authors' regime is bending-controlled at every mu (1/beta_he ~ 50)
    th_a = theory.critical_spacing(np.array(mus), B_authors, p["rho_g"], p["g"], p["H_i"],
                                   p["R_mold"], p["h"])
    assert set(th_a["branch"]) == {"bending"} and 45 < 1 / th_a["beta_he"] < 55
    assert study.refined_studies(cfg, plan) == ["main", "rigid_rings", "beta_he_sweep"]
    assert not {r["path"] for r in main} & {r["path"] for r in sweep}
    # the light grains are no stiffer than glass under their own weight; glass is unsoftened
    def overlap(q):  # Hertz overlap / d under the weight of a stack of H_i/d grains
        E_star = q["E_g"] * q["E_g_scale"] / (2 * (1 - q["nu_g"] ** 2))
        F = params.column_weight_force(q)
        return (3 * F / (4 * E_star * np.sqrt(q["d"] / 4))) ** (2 / 3) / q["d"]

    assert ps["E_g_scale"] == 1.0 and overlap(ps) == pytest.approx(3.08e-4, rel=0.01)
    assert p["E_g_scale"] < 0.03 and overlap(p) == pytest.approx(p["max_overlap"], rel=1e-9)
    # ... and at rest at the same mean speed: ke_rest scales with the grain mass
    assert ps["ke_rest"] == params.NUMERICS["ke_rest"].default
    assert p["ke_rest"] / p["rho_g"] == pytest.approx(ps["ke_rest"] / ps["rho_g"], rel=1e-9)
    dt_light = timestep.choose(scene.build_column(p))["dt"]
    dt_glass = timestep.choose(scene.build_column(ps))["dt"]
    assert dt_light == pytest.approx(dt_glass, rel=0.05)


def test_paper_config_steps_only_the_seeds_its_committed_runs_did_not_bisect():
    """The paper config takes the staircase, with every seed its committed runs bisected a
    pilot: each refined study plans the runs bisection planned (so its committed files are
    still this config's), and a line's seeds past pilot_seeds would step instead."""
    cfg = merged("paper.yaml")
    bis = merged("paper.yaml", edit=lambda c: c["refine"].update(design="bisect"))
    assert cfg["refine"]["design"] == "staircase"
    plan, plan_bis = study.plan(cfg), study.plan(bis)
    names = [n for n in study.refined_studies(cfg, plan) if study.staircase(cfg, n)]
    assert names == ["main", "rigid_rings", "beta_he_sweep"]
    for name in names:
        seeds = {(r["mu"], r["B"], r["seed"]) for r in plan[name]}
        assert seeds <= refine.pilot_keys(study.staircase(cfg, name)), name
        assert [r["path"] for r in plan[name]] == [r["path"] for r in plan_bis[name]], name
    # with the default's 3 pilot seeds the lines with more seeds would start only those 3
    few = study.plan(merged("paper.yaml", edit=lambda c: c["refine"].update(pilot_seeds=3)))
    for name in ("main", "beta_he_sweep"):
        assert len(few[name]) < len(plan[name]), name


def _stand_below(runs, S=1.2):
    """Outcomes of ``runs`` where every column stands below S [d] and falls above."""
    return {r["path"]: {"ratio": 0.95 if r["S_i"] < S else 0.5, "status": "ok"}
            for r in runs}


SHEET = shards.read((ROOT / "config/paper_shards.tsv").read_text())


def shard_cfg(row: dict) -> dict:
    """The paper study's config for one shard of its sheet (as --config shard=... makes)."""
    return config.deep_merge(merged("paper.yaml"), shards.overlay(row, "results/paper/passes"))


def merge_cfg() -> dict:
    """The paper study's config as the merge of its shards (--config merge_shards=true)."""
    cfg = merged("paper.yaml")
    cfg["passes"] = shards.passes(SHEET, "results/paper/passes")
    cfg.pop("snapshots", None)
    return cfg


def test_paper_shards_split_the_full_studys_runs_and_merge_back():
    """The sheet's line_mu* shards run the paper study's mu lines one shard each, its seeds_*
    the seeds its more_seeds adds: together their runs, pours and refinement rounds are the
    full study's (same folders below their results folders, none twice), and the merge
    takes them."""
    full = merged("paper.yaml")
    pf = study.plan(full)
    lines = [r for r in SHEET if r["shard"].startswith("line_mu")]
    rows = lines + [r for r in SHEET if r["shard"].startswith("seeds_")]
    cfgs = [shard_cfg(r) for r in rows]
    assert sorted(m for c in cfgs[:len(lines)] for m in c["grid"]["mu"]) == sorted(
        full["grid"]["mu"])
    assert {r["seed"] for r in pf["main"]} > set(full["grid"]["seeds"])  # more_seeds
    n_seeds = {mu: len({r["seed"] for r in pf["main"] if r["mu"] == mu}) for mu in
               full["grid"]["mu"]}
    assert n_seeds == {0.05: 3, 0.15: 6, 0.25: 3, 0.35: 5, 0.45: 21, 0.55: 3}
    paths, nxt = [], []
    for cfg in cfgs:
        p = study.plan(cfg)
        paths += [r["path"] for r in p["main"]]
        assert {r["pour"] for r in p["main"]} <= {r["pour"] for r in pf["main"]}
        nxt += [r["path"] for r in study.refine_round(cfg, p["main"], _stand_below(p["main"]),
                                                      0)["next"]]
    assert sorted(paths) == sorted(r["path"] for r in pf["main"])
    nxt_full = study.refine_round(full, pf["main"], _stand_below(pf["main"]), 0)["next"]
    assert sorted(nxt) == sorted(r["path"] for r in nxt_full)

    merge = merge_cfg()
    dirs = {c["results_dir"] for c in cfgs}
    assert len(dirs) == len(cfgs) and merge["results_dir"] not in dirs
    listed = study.passes(merge, study.plan(merge))["main"]
    assert listed and {f.removesuffix("/heights.nc") for f in listed} <= dirs


@pytest.mark.parametrize("name, prefix, n, seeds", [("beta_he_sweep", "sweep_b", 6, "sweep_seeds_"),
                                                     ("rigid_rings", "rigid_", 2, None)])
def test_the_side_shards_run_every_line_of_their_study_once(name, prefix, n, seeds):
    """The sheet's sweep_b* shards split the beta_he sweep into six, its rigid_* the rigid
    rings into two, of three (mu, B) lines each at the block's own seeds; sweep_seeds_*
    add the seeds its more_seeds gives some lines. Together their runs and first
    refinement rounds are the full study's, each shard in a folder of its own, none
    twice."""
    cfg_full = merged("paper.yaml")
    full = study.plan_study(cfg_full, name)
    files = [r for r in SHEET if r["shard"].startswith(prefix)]
    assert len(files) == n
    extra = [r for r in SHEET if seeds and r["shard"].startswith(seeds)]
    paths, nxt, dirs = [], [], set()
    for f in files + extra:
        cfg = shard_cfg(f)
        runs = study.plan_study(cfg, name)
        if f in files:
            assert len({(r["mu"], r["B"]) for r in runs}) == 3
            assert {r["seed"] for r in runs} == set(cfg_full["scenes"][name]["seeds"])
        assert runs and {r["round"] for r in runs} == {0}  # refined
        paths += [r["path"] for r in runs]
        nxt += [r["path"] for r in study.refine_round(cfg, runs, _stand_below(runs), 0,
                                                      name)["next"]]
        dirs.add(cfg["results_dir"])
        assert cfg["results_dir"] == f"results/paper/passes/{f['shard']}"
    assert sorted(paths) == sorted(r["path"] for r in full) and len(dirs) == len(files + extra)
    nxt_full = study.refine_round(cfg_full, full, _stand_below(full), 0, name)["next"]
    assert sorted(nxt) == sorted(r["path"] for r in nxt_full)
    if seeds:  # more_seeds' lines end with the seeds they name, the others with 3
        n_seeds = {(r["mu"], r["B"]): len({s["seed"] for s in full if (s["mu"], s["B"]) == (
            r["mu"], r["B"])}) for r in full}
        assert n_seeds[(0.35, 0.00838456)] == 30 and n_seeds[(0.55, 0.838456)] == 16
        assert n_seeds[(0.45, 0.00838456)] == 39 and n_seeds[(0.25, 0.00838456)] == 14
        assert n_seeds[(0.05, 0.0838456)] == 3 and n_seeds[(0.45, 0.0838456)] == 3
        assert n_seeds[(0.25, 0.0838456)] == 13 and n_seeds[(0.55, 0.0838456)] == 22


def test_more_seeds_give_some_lines_seeds_of_their_own():
    """grid.more_seeds and a side block's more_seeds add seeds to the lines they name, at
    the block's start spacings, refined like the rest; a pass of those seeds alone runs
    exactly the added runs (and pours) of the full study."""
    def bare(c):  # no more_seeds anywhere: the blocks' own seeds
        c["grid"]["more_seeds"] = []
        c["scenes"]["beta_he_sweep"]["more_seeds"] = []

    base = merged("paper.yaml", edit=bare)
    more = [{"mu": [0.45], "seeds": [4, 5]}]
    sweep_more = [{"mu": [0.25, 0.45], "B": [0.838456], "seeds": [4]}]

    def edit(c):
        c["grid"]["more_seeds"] = more
        c["scenes"]["beta_he_sweep"]["more_seeds"] = sweep_more
        c["scenes"]["rigid_rings"]["more_seeds"] = more

    full = merged("paper.yaml", edit=edit)
    pb, pf = study.plan(base), study.plan(full)
    for name, n in (("main", 2 * 5), ("beta_he_sweep", 2 * 5), ("rigid_rings", 2 * 6)):
        added = [r for r in pf[name] if r["path"] not in {q["path"] for q in pb[name]}]
        assert len(pf[name]) == len(pb[name]) + n and len(added) == n, name
        assert {r["seed"] for r in added} == ({4} if name == "beta_he_sweep" else {4, 5})
        assert {r["round"] for r in added} == {0}
    added = [r for r in pf["main"] if r["seed"] > 3]
    assert {r["mu"] for r in added} == {0.45} and sorted({r["S_i"] for r in added}) == (
        base["grid"]["S_i"])
    assert {(r["mu"], r["B"]) for r in pf["beta_he_sweep"] if r["seed"] == 4} == {
        (0.25, 0.838456), (0.45, 0.838456)}
    # refined: the next round has chains of the added seeds at mu = 0.45 alone
    nxt = study.refine_round(full, pf["main"], _stand_below(pf["main"]), 0)["next"]
    assert {(r["mu"], r["seed"]) for r in nxt if r["seed"] > 3} == {(0.45, 4), (0.45, 5)}
    # a pass of the added seeds: the full study's runs and pours, nothing else
    def seeds_pass(c):
        edit(c)
        c["grid"].update(mu=[0.45], seeds=[4, 5], more_seeds=[])
        c["scenes"]["pedestal"]["mu"] = [0.45]  # in grid.mu, as the line passes set it
    p = study.plan(merged("paper.yaml", edit=seeds_pass))["main"]
    assert sorted(r["path"] for r in p) == sorted(r["path"] for r in added)
    assert {r["pour"] for r in p} <= {r["pour"] for r in pf["main"]} - {
        r["pour"] for r in pb["main"]}


@pytest.mark.parametrize("where, entry, msg", [
    ("grid", {"mu": [0.3], "seeds": [4]}, r"grid.more_seeds\[0\].mu values \[0.3\] are not"),
    ("grid", {"seeds": [3, 4]}, r"grid.more_seeds\[0\].seeds \[3\] are the block's own"),
    ("grid", {"mu": [0.45]}, r"grid.more_seeds\[0\]: give seeds"),
    ("beta_he_sweep", {"B": [0.1], "seeds": [4]}, r"beta_he_sweep.more_seeds\[0\].B values"),
    ("rigid_rings", {"B": [0.0838456], "seeds": [4]}, r"rigid_rings.more_seeds\[0\]: give"),
    ("pedestal", {"seeds": [4]}, r"pedestal.more_seeds: only main, rigid_rings, pile"),
])
def test_more_seeds_are_checked_before_anything_runs(where, entry, msg):
    def edit(c):
        blk = c["grid"] if where == "grid" else c["scenes"][where]
        blk["more_seeds"] = [entry]

    with pytest.raises(params.ParameterError, match=msg):
        study.plan(merged("paper.yaml", edit=edit))


def test_rigid_rings_are_refined_only_when_their_block_asks():
    cfg = merged("paper.yaml")
    cfg["scenes"]["rigid_rings"]["refine"] = False
    assert "rigid_rings" not in study.refined_studies(cfg, study.plan(cfg))
    cfg["scenes"]["rigid_rings"]["refine"] = True
    runs = study.plan(cfg)["rigid_rings"]
    assert "rigid_rings" in study.refined_studies(cfg, study.plan(cfg))
    assert {r["round"] for r in runs} == {0} and {r["B"] for r in runs} == {None}
    st = study.refine_round(cfg, runs, _stand_below(runs, S=1.7), 0, "rigid_rings")
    # every chain's start bracket [1.5, 2.0] d is bisected with rigid rings, in their folder
    assert {r["S_i"] for r in runs} == {0.5, 1.0, 1.5, 2.0, 2.5, 3.0}
    assert len(st["next"]) == 6 * 3 and {r["S_i"] for r in st["next"]} == {1.75}
    assert {r["scene"] for r in st["next"]} == {"rigid_rings"}
    assert all(r["path"].startswith("rigid_rings/runs/standard/") for r in st["next"])
    del cfg["refine"]  # no refine block: a fixed grid, whatever the block says
    assert "rigid_rings" not in study.refined_studies(cfg, study.plan(cfg))


def test_passes_are_checked_before_anything_runs():
    cfg = merge_cfg()
    plan = study.plan(cfg)
    for edit, match in (
            (lambda c: c["passes"].update(pile=["x"]), "passes.pile: not a gathered study"),
            (lambda c: c["passes"].update(main=[]), "passes.main: list at least one"),
            (lambda c: c["passes"].update(main=[c["results_dir"] + "/"]), "own results_dir"),
            (lambda c: c.update(snapshots={"mu": 0.25}), "snapshots: null with passes.main")):
        bad = copy.deepcopy(cfg)
        edit(bad)
        with pytest.raises(params.ParameterError, match=match):
            study.passes(bad, plan)


def test_a_refined_side_study_plans_its_rounds_in_its_own_folder_with_its_scene():
    cfg = merged("paper.yaml")
    runs = study.plan_study(cfg, "beta_he_sweep")
    assert {r["round"] for r in runs} == {0}
    # every column stands below 1.2 d: each chain's bracket is [1.0, 1.5] d
    st = study.refine_round(cfg, runs, _stand_below(runs), 0, "beta_he_sweep")
    # one chain per (mu, B, seed): 3 seeds on each of the 18 lines, and the 169 seed lines
    # its more_seeds adds (93, 45 and 31 at B x 0.1, 1 and 10)
    assert len({(r["mu"], r["B"], r["seed"]) for r in runs}) == 6 * 3 * 3 + 169
    assert len(st["next"]) == len(st["chains"]) == 6 * 3 * 3 + 169
    assert {r["S_i"] for r in st["next"]} == {1.25} and {r["round"] for r in st["next"]} == {1}
    assert all(r["path"].startswith("beta_he_sweep/runs/standard/") for r in st["next"])
    assert {_resolved(r)["rho_g"] for r in st["next"]} == {2500.0}
    # the main study's rounds stay in its own folder, at its own density
    main = study.plan_study(cfg, "main")
    st_main = study.refine_round(cfg, main, _stand_below(main), 0)
    assert all(r["path"].startswith("runs/standard/") for r in st_main["next"])
    assert {_resolved(r)["rho_g"] for r in st_main["next"]} == {70.0}
    # without a refine: block neither is refined
    cfg.pop("refine")
    assert study.refined_studies(cfg, ["main", "beta_he_sweep", "accuracy_cost"]) == [
        "accuracy_cost"]


def test_workflow_configs_merge_block_by_block_as_snakemake_does():
    base = {"grid": {"mu": [0.1], "B": [0.166]}, "scene": {}, "animation": {"mu": [0.3]}}
    out = config.deep_merge(base, {"grid": {"mu": [0.2]}, "scene": {"rho_g": 70.0},
                                   "animation": None})
    assert out == {"grid": {"mu": [0.2], "B": [0.166]}, "scene": {"rho_g": 70.0},
                   "animation": None}
    assert base["grid"]["mu"] == [0.1]  # the base is not changed
    cfg = merged("paper.yaml")
    assert cfg["results_dir"] == "results/paper" and cfg["animation"] is None
    assert cfg["scenes"]["beta_he_sweep"]["scene"] == {"rho_g": 2500.0}


def test_compression_loads_strings_and_rigid_rings_on_the_same_pours():
    runs = study.plan(merged())["compression"]
    strings = [r for r in runs if r["scene"] == "compression"]
    rigid = [r for r in runs if r["scene"] == "compression_rigid"]
    block = merged()["scenes"]["compression"]
    assert not [r for r in runs if r["scene"] == "compression_helix"]  # helix: null
    assert len(strings) == len(block["mu"]) * len(block["B"]) * len(block["S_i"]) * len(
        block["seeds"])
    assert len(rigid) == len(block["mu"]) * len(block["rigid_S_i"]) * len(block["seeds"])
    # rings and strings at a spacing start from the very same packing
    pour = {(r["mu"], r["seed"]): r["pour"] for r in strings}
    assert all(r["pour"] == pour[(r["mu"], r["seed"])] for r in rigid)
    # the strings run at their true stretching stiffness, the rings need none
    assert {_resolved(r)["bond_stiffness_scale"] for r in strings} == {1.0}
    assert all(r["B"] is None and r["path"].startswith("compression/runs/") for r in rigid)
    # a helix, its pitch at each helix S_i, on the same pours, with its own numerics
    cfg = merged("compression_helix.yaml")
    block, hx = cfg["scenes"]["compression"], cfg["scenes"]["compression"]["helix"]
    runs = study.plan(cfg)["compression"]
    pour = {(r["mu"], r["seed"]): r["pour"] for r in runs if r["scene"] == "compression"}
    helix = [r for r in runs if r["scene"] == "compression_helix"]
    assert len(helix) == len(hx.get("mu", block["mu"])) * len(hx["B"]) * len(hx["S_i"]) * len(
        hx.get("seeds", block["seeds"]))
    assert all(r["pour"] == pour[(r["mu"], r["seed"])] for r in helix)
    assert {r["B"] for r in helix} == set(hx["B"]) and {r["S_i"] for r in helix} == set(hx["S_i"])
    for key, v in hx.get("numerics", {}).items():
        assert {_resolved(r)[key] for r in helix} == {v}
    assert {_resolved(r)["bond_stiffness_scale"] for r in helix} == {1.0}


def test_both_versions_of_the_authors_input_are_recorded_with_their_beta_he():
    """sources.AUTHORS_INPUT_VERSIONS and config/paper.yaml's header agree on B and 1/beta_he."""
    text = (ROOT / "config" / "paper.yaml").read_text()
    a = sources.AUTHORS_INPUT
    for version, v in sources.AUTHORS_INPUT_VERSIONS.items():
        B = sources.authors_bending(version)
        # cosine/shift's coefficient is U_min/2
        assert B == pytest.approx(v["U_min_factor"] / 2 * sources.bending_coefficient(
            a["E_l"], a["h"]), rel=1e-12)
        inv = 1 / theory.beta_he(B, a["rho_g"], 9.81, a["H_i"], a["R_mold"], a["h"])
        assert f"{version} ({v['date']})" in text
        assert f"B = {B:.4g} J" in text and f"1/beta_he = {inv:.3g}" in text
    assert sources.authors_bending("437cc8b") == pytest.approx(
        sources.authors_bending("3f08202") / 4, rel=1e-12)
    assert merged("paper.yaml")["grid"]["B"] == [pytest.approx(sources.authors_bending(
        "3f08202"), rel=1e-6)]


def test_the_pile_takes_more_seeds_on_the_lines_it_names():
    cfg = merged(edit=lambda c: c["scenes"]["pile"].update(
        seeds=[1, 2], more_seeds=[{"mu": [0.3, 0.55], "seeds": [3, 4, 5]}]))
    runs = study.plan_study(cfg, "pile")
    by_mu = {}
    for r in runs:
        by_mu.setdefault(r["mu"], set()).add(r["seed"])
    assert by_mu[0.3] == by_mu[0.55] == {1, 2, 3, 4, 5}
    assert all(v == {1, 2} for mu, v in by_mu.items() if mu not in (0.3, 0.55))
    bad = merged(edit=lambda c: c["scenes"]["pile"].update(
        more_seeds=[{"mu": [0.35], "seeds": [3]}]))
    with pytest.raises(params.ParameterError, match="not the block's lines"):
        study.plan_study(bad, "pile")


def test_every_study_kind_has_one_way_to_its_dataset():
    """A study's records become its dataset by gather (and fit), the accuracy study's own
    rules, or its kind's own dataset function (study_kinds.COLLECTORS), which the CLI's
    collect choices and the workflow's collect rules loop over; the animation makes none."""
    from elastogranular import cli
    from elastogranular.study_kinds import COLLECTORS

    kinds = {s.collect for s in study_kinds.STUDIES.values()}
    assert kinds - {"gather", "accuracy", ""} == set(COLLECTORS)
    choices = next(a for a in cli.parser()._subparsers._group_actions[0].choices[
        "collect"]._actions if a.dest == "study").choices
    assert tuple(choices) == tuple(COLLECTORS)


@pytest.mark.parametrize("name, results", [
    ("paper_instant_removal", "results/paper/instant_removal"),
    ("paper_settle_check", "results/paper/settle_check")])
def test_the_paper_checks_plan_the_runs_their_committed_heights_hold(name, results):
    """The rest-criterion checks merge over config/paper.yaml, whose more_seeds names other
    lines: each still plans, and plans exactly the runs its committed heights.nc holds."""
    import xarray as xr

    cfg = merged("paper.yaml", f"{name}.yaml")
    ids = {r["run_id"] for r in study.plan(cfg)["main"]}
    h = xr.open_dataset(ROOT / results / "heights.nc")
    assert ids == {x for x in h["run_id"].values.ravel() if x}
