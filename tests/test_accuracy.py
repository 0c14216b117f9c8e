"""The accuracy-cost study: its variants, its chains (each started from the base's
brackets), paired differences of S_c and the budget. Synthetic runs with known answers:
every variant's columns stand below an injected per-seed S_c and collapse above it."""

import json
import shutil

import numpy as np
import pytest
import xarray as xr

from elastogranular import (
    accuracy,
    accuracy_score,
    accuracy_table,
    differences,
    estimates,
    gather,
    params,
    record,
)

BLOCK = {
    "lines": [{"mu": 0.1, "B": 0.166, "S_i": [0.5, 1.0, 1.5]},
              {"mu": 0.3, "B": 0.166, "S_i": [1.0, 1.5, 2.0]}],
    "seeds": [1, 2, 3, 4],
    "refine": {"tolerance": 0.1, "max_rounds": 4, "max_rounds_started": 6},
    "min_S_i": 0.35,
    "base": "standard",
    "reference": {"name": "reference_loops", "preset": "reference",
                  "numerics": {"lift_speed": 0.2, "ke_rest": 1e-6,
                               "rolling_stiffness_scale": 0.1}, "seeds": [1, 2, 3]},
    "protocol_reference": {"lift_speed": 0.02},
    "presets": ["fast"],
    "knobs": {"bead_mass_scale": [1.0, 15.0], "lift_speed": [0.0],
              "settle_early_stop": [False]},
    "full_reference": None,
    "scene": {},
    "timeout_s": 600,
}
CFG = {"scene": {}, "run": {"ranks": 1, "timeout_s": 600}}
# injected per-seed S_c [d] of the base; a variant's shift on top
S_C = {0.1: [0.72, 0.81, 0.66, 0.9], 0.3: [1.21, 1.33, 1.62, 1.44]}
SHIFT = {"standard+bead_mass_scale_1": 0.3, "standard+lift_speed_0.02": -0.12}


def truth(variant, mu, seed):
    return S_C[mu][seed - 1] + SHIFT.get(variant, 0.0)


def test_variants_parts_pairing_and_the_base_value_skipped():
    vs = {v["id"]: v for v in accuracy.variants(BLOCK)}
    # bead_mass_scale 15 is standard's own value: not a variant
    assert list(vs) == ["standard", "reference_loops", "standard+lift_speed_0.02", "fast",
                        "standard+bead_mass_scale_1", "standard+lift_speed_0",
                        "standard+settle_early_stop_0"]
    assert vs["standard"]["start"] is None and vs["fast"]["start"] == "standard"
    assert vs["reference_loops"]["part"] == "reference"
    assert vs["standard+lift_speed_0"]["part"] == "protocol"
    assert vs["standard+bead_mass_scale_1"]["part"] == "numerics"
    # the reference on the base's grains lifts the base's pours; fast (softened) does not
    assert vs["reference_loops"]["paired"] and not vs["fast"]["paired"]
    assert vs["standard"]["max_rounds"] == 4 and vs["fast"]["max_rounds"] == 6


def test_references_on_fewer_lines_and_seeds_plan_only_those_chains():
    block = json.loads(json.dumps(BLOCK))
    block["protocol_reference"].update(lines=[1], seeds=[1, 2])
    block["reference"].update(lines=[1])
    vs = {v["id"]: v for v in accuracy.variants(block)}
    pr = vs["standard+lift_speed_0.02"]  # the id carries the moved knob only
    assert pr["lines"] == [1] and pr["seeds"] == [1, 2] and pr["numerics"] == {
        "lift_speed": 0.02}
    assert vs["reference_loops"]["lines"] == [1]
    assert vs["standard+lift_speed_0"]["lines"] == [0, 1]
    _, chains = accuracy.step(block, [
        {"variant": "standard", "mu": mu, "B": 0.166, "seed": s, "S_i": S,
         "ratio": 0.95 if S < 1.2 else 0.5, "status": "ok", "run_id": f"r{mu}{s}{S}",
         "round": 0} for mu in (0.1, 0.3) for s in (1, 2, 3, 4) for S in (1.0, 1.25)], 0.9, 0)
    mine = {(c["mu"], c["seed"]) for c in chains if c["variant"] == pr["id"]}
    assert mine == {(0.3, 1), (0.3, 2)}
    ref = {(c["mu"], c["seed"]) for c in chains if c["variant"] == "reference_loops"}
    assert ref == {(0.3, 1), (0.3, 2), (0.3, 3)}


@pytest.mark.parametrize("edit, needle", [
    (lambda b: b["knobs"].update(warp=[1]),
     "accuracy_cost.knobs.warp is not a numerics or protocol key"),
    (lambda b: b["knobs"].update(lift_speed=[50.0]), "lift_speed = 50.0 is out of range"),
    (lambda b: b.update(protocol_reference={"bead_spacing": 1.0}), "protocol_reference moves"),
    (lambda b: b["protocol_reference"].update(lines=[2]), "protocol_reference.lines"),
    (lambda b: b["protocol_reference"].update(lines=[]), "protocol_reference.lines"),
    (lambda b: b["protocol_reference"].update(seeds=[]), "protocol_reference.seeds"),
    (lambda b: b["reference"].update(lines=[0, 5]), "accuracy_cost.reference.lines ="),
    (lambda b: b.update(reference={**b["reference"], "lines": [1]}, full_reference={
        "preset": "reference", "mu": 0.1, "B": 0.166, "seeds": [1]}),
     "is not one of accuracy_cost.reference.lines"),
    (lambda b: b.update(base="exact"), "preset = 'exact' is unknown"),
    (lambda b: b.update(seeds=[1, 1]), "accuracy_cost.seeds"),
    (lambda b: b.update(lines=[{"mu": 0.3, "B": 0.166, "S_i": [1.0]}]), "at least two"),
    (lambda b: b.update(presets=["standard"]), "listed twice"),
    (lambda b: b.update(full_reference={"preset": "reference", "mu": 0.2, "B": 0.166,
                                        "seeds": [1]}), "is not one of accuracy_cost.lines"),
    (lambda b: b.update(full_reference={"preset": "reference", "mu": 0.3, "B": 0.166,
                                        "seeds": [4]}), "not seeds of accuracy_cost.reference"),
])
def test_bad_study_config_names_the_key(edit, needle):
    block = json.loads(json.dumps(BLOCK))
    edit(block)
    with pytest.raises(params.ParameterError, match=needle.replace("(", r"\(")):
        accuracy.variants(block)


def test_round_zero_is_the_base_start_grid_on_shared_pours():
    runs = accuracy.plan_accuracy(CFG, BLOCK)
    assert len(runs) == 2 * 4 * 3 and {r["variant"] for r in runs} == {"standard"}
    assert all(r["path"].startswith("accuracy_cost/standard/") and r["round"] == 0
               for r in runs)
    assert {r["pour"] for r in runs} == {f"pours/mu{m:.3f}_s{s}" for m in (0.1, 0.3)
                                         for s in range(1, 5)}


def fake(tmp_path, run, ratio, core=60.0):
    p = params.validate({k: run[k] for k in params.SWEEP_KEYS})
    H_i = 0.155
    scal = {"H_i": H_i, "H_f": ratio * H_i, "H_f_over_H_i": ratio, "wall_time": core,
            "core_seconds": core, "steps": 1e5 * core / 60, "pour_wall_time": 20.0,
            "N_S": 0.16 / (run["S_i"] * 0.0115)}
    ds = record.build(p, scal, {"time": [0, 1], "H_top": [H_i, ratio * H_i]}, {},
                      {"status": "ok", "lammps_version": "test", "scene": "column",
                       "run_id": run["run_id"]})
    path = tmp_path / run["path"] / "record.nc"
    record.write(ds, path)
    return path


def run_study(tmp_path, core=lambda r: 60.0):
    runs, k, paths = accuracy.plan_accuracy(CFG, BLOCK), 0, {}
    while True:
        res = {}
        for r in runs:
            stand = r["S_i"] < truth(r["variant"], r["mu"], r["seed"])
            res[r["path"]] = {"ratio": 0.95 if stand else 0.5, "status": "ok"}
            if r["path"] not in paths:
                paths[r["path"]] = fake(tmp_path, r, res[r["path"]]["ratio"], core(r))
        state = accuracy.accuracy_round(CFG, BLOCK, runs, res, k, 0.9)
        out = tmp_path / "refine/accuracy_cost" / f"round{k}.json"
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(json.dumps(state))
        if state["done"]:
            return state, paths
        runs, k = state["runs"] + state["next"], k + 1


@pytest.fixture(scope="module")
def scored(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("acc")
    # the reference costs 20x the base per run, the instant lift half
    state, paths = run_study(tmp, lambda r: {"reference_loops": 1200.0,
                                             "standard+lift_speed_0": 30.0}.get(
                                                 r["variant"], 60.0))
    heights, crit = {}, {}
    for v in {r["variant"] for r in state["runs"]}:
        mine = [paths[r["path"]] for r in state["runs"] if r["variant"] == v]
        heights[v] = gather.gather(mine)
        crit[v] = estimates.fit_all(heights[v], 0.9, n_boot=200)
    return state, accuracy_score.score(BLOCK, heights, crit, state, n_boot=200), tmp


def test_every_chain_brackets_its_own_injected_switch(scored):
    state, _, _ = scored
    for c in state["chains"]:
        assert c["kind"] == "bracket", c
        assert c["lo"] < truth(c["variant"], c["mu"], c["seed"]) <= c["hi"]
        assert c["hi"] - c["lo"] <= 0.1 + 1e-9
    # a variant that agrees with the base costs two runs a chain; one shifted by 0.3 d
    # steps out from the base's bracket and bisects back
    n = {}
    for r in state["runs"]:
        n.setdefault((r["variant"], r["mu"], r["seed"]), []).append(r)
    assert all(len(n[("standard+lift_speed_0", m, s)]) == 2 for m in (0.1, 0.3)
               for s in range(1, 5))
    assert all(len(n[("standard+bead_mass_scale_1", m, s)]) > 2 for m in (0.1, 0.3)
               for s in range(1, 5))


def test_paired_differences_recover_the_injected_shifts(scored):
    _, ds, _ = scored
    for v, shift in [("standard+bead_mass_scale_1", 0.3), ("standard+lift_speed_0", 0.0),
                     ("standard", 0.0)]:
        for ln in ds["line"].values:
            y = ds.sel(variant=v, line=ln)
            assert float(y.dS_c_vs_numerics_reference_over_d) == pytest.approx(shift, abs=0.06)
            assert float(y.dS_c_vs_numerics_reference_lo_over_d) <= shift + 0.02
            assert float(y.dS_c_vs_numerics_reference_hi_over_d) >= shift - 0.02
    # the base against the protocol reference (its S_c 0.12 d lower)
    y = ds.sel(variant="standard", line=ds["line"].values[1])
    assert float(y.dS_c_vs_protocol_reference_over_d) == pytest.approx(0.12, abs=0.06)
    # total error of the base = its numerics part (~0) + its protocol part (~+0.12)
    assert float(y.bias_lo_over_d) < 0.12 < float(y.bias_hi_over_d) + 0.02
    # paired H_f differences: zero where the knob changes nothing
    dH = ds["dH_f_over_H_i_vs_numerics_reference"].sel(variant="standard+lift_speed_0")
    assert np.nanmax(np.abs(dH.values)) == 0.0


def test_a_knob_is_also_measured_against_the_base(scored):
    # where no reference ran, a knob's own effect on S_c is its difference from the base
    _, ds, _ = scored
    for ln in ds["line"].values:
        y = ds.sel(line=ln)
        for v, shift in [("standard+bead_mass_scale_1", 0.3), ("standard+lift_speed_0", 0.0),
                         ("standard+lift_speed_0.02", -0.12)]:
            d = y.sel(variant=v)
            assert float(d.dS_c_vs_base_over_d) == pytest.approx(shift, abs=0.06)
            assert float(d.dS_c_vs_base_lo_over_d) <= shift + 0.02
            assert float(d.dS_c_vs_base_hi_over_d) >= shift - 0.02
        assert float(y.sel(variant="standard").dS_c_vs_base_hi_over_d) == 0.0
    table = accuracy_table.table_markdown(ds)
    row = next(r for r in table.splitlines() if r.startswith("| `standard+lift_speed_0.02`"))
    cells = row.split(" | ")  # against its reference (itself), then against the base
    assert cells[6] == "(itself)" and cells[7].startswith(("-0.1", "-0.0")), row


def test_a_reference_differs_from_itself_by_exactly_nothing(scored):
    # its crossings are one unknown per seed, not two drawn apart inside a bracket: the
    # protocol reference's total error is the base's numerics part alone, and vice versa
    _, ds, _ = scored
    for ln in ds["line"].values:
        y = ds.sel(line=ln)
        for ref, part in (("reference_loops", "numerics"),
                          ("standard+lift_speed_0.02", "protocol")):
            own = y.sel(variant=ref)
            for f in ("", "_lo", "_hi"):
                assert float(own[f"dS_c_vs_{part}_reference{f}_over_d"]) == 0.0
        base, pref = y.sel(variant="standard"), y.sel(variant="standard+lift_speed_0.02")
        assert float(pref.bias_lo_over_d) == float(base.dS_c_vs_numerics_reference_lo_over_d)
        assert float(pref.bias_hi_over_d) == float(base.dS_c_vs_numerics_reference_hi_over_d)
        ref = y.sel(variant="reference_loops")
        assert float(ref.bias_hi_over_d) == float(base.dS_c_vs_protocol_reference_hi_over_d)


def test_budget_costs_and_seeds(scored):
    _, ds, _ = scored
    y = ds.sel(line=ds["line"].values[1])
    per = y["core_seconds_per_chain"]
    runs = ds.attrs["base_runs_per_chain"]
    assert float(per.sel(variant="standard")) == pytest.approx(60 * runs + 20, rel=0.01)
    assert float(per.sel(variant="reference_loops")) == pytest.approx(1200 * runs + 20,
                                                                      rel=0.01)
    # a bias beyond the target cannot be beaten by seeds
    n = y["seeds_needed"].sel(variant="standard+bead_mass_scale_1")
    assert np.isinf(float(n.sel(target=0.1)))
    assert accuracy_score.seeds_needed(0.0, 0.2, 0.1) == np.ceil((1.645 * 2) ** 2)
    assert accuracy_score.seeds_needed(0.1, 0.2, 0.1) == np.inf
    table = accuracy_table.table_markdown(ds)
    assert "`reference_loops`" in table and "bias too large" in table


def test_difference_is_a_bound_when_a_crossing_is_censored():
    r = ([0.9, 1.0, 1.1], [1.0, 1.1, 1.2], ["bracket"] * 3)
    x = ([np.nan, 1.3, 1.4], [0.5, 1.4, 1.5], ["all_fall", "bracket", "bracket"])
    d = differences.difference(x, r, paired=True)
    assert d["bound"] == "<" and np.isnan(d["value"])
    # the largest differences per seed: 0.5-0.9, 1.4-1.0, 1.5-1.1 -> mean 0.267
    assert d["bound_value"] >= (0.5 - 0.9 + 0.4 + 0.4) / 3 - 1e-9
    both = ([1.0, np.nan], [np.nan, 0.5], ["all_stand", "all_fall"])
    assert differences.difference(both, r, paired=False)["reason"].startswith(
        "crossings censored both ways")


def test_partial_scores_a_study_under_way(scored, tmp_path):
    """`accuracy partial` scores the records that exist, replaying the rounds over them:
    here the finished synthetic study with the records of its rounds after 2 removed."""
    from elastogranular import cli

    state, _, res = scored
    part = tmp_path / "res"
    shutil.copytree(res, part)
    shutil.rmtree(part / "refine")  # the round states are not needed
    late = [r for r in state["runs"] if r["round"] > 2]
    assert late
    for r in late:
        (part / r["path"] / "record.nc").unlink()
    cfg = json.dumps({"study": BLOCK, "gamma": 0.9, "n_boot": 50, "level": 0.9})
    assert cli.main(["accuracy", "partial", "--results", str(part), "--config-json", cfg,
                     "--out", str(tmp_path / "p.nc")]) == 0
    ds = xr.load_dataset(tmp_path / "p.nc")
    assert ds.attrs["partial"] == 1 and ds.attrs["n_chains_open"] > 0
    assert "open" in set(ds["chain_end"].values.ravel())
    assert "**Partial" in accuracy_table.table_markdown(ds)
    assert ds.attrs["n_runs_collected"] == len(state["runs"]) - len(late)


def test_replay_of_finished_runs_recovers_the_rounds_and_what_is_missing(scored):
    state, _, _ = scored
    res = {r["path"]: {"ratio": 0.95 if r["S_i"] < truth(r["variant"], r["mu"], r["seed"])
                       else 0.5, "status": "ok"} for r in state["runs"]}
    full = accuracy.accuracy_replay(CFG, BLOCK, res, 0.9)
    assert full["done"] and not full["next"]
    assert {r["path"] for r in full["runs"]} == {r["path"] for r in state["runs"]}
    key = lambda c: (c["variant"], c["mu"], c["seed"])  # noqa: E731
    want = {key(c): (c["lo"], c["hi"]) for c in state["chains"]}
    assert {key(c): (c["lo"], c["hi"]) for c in full["chains"]} == want
    # runs made out of round order (a later round's run while an earlier one is missing):
    # every finished run is scored, the missing one is listed as next
    gone = next(r for r in state["runs"] if r["variant"] == "standard" and r["round"] == 1)
    part = accuracy.accuracy_replay(CFG, BLOCK, {p: v for p, v in res.items()
                                              if p != gone["path"]}, 0.9)
    assert not part["done"] and gone["path"] in {r["path"] for r in part["next"]}
    assert len(part["runs"]) >= len(state["runs"]) - 1 - sum(
        1 for r in state["runs"] if (r["mu"], r["seed"]) == (gone["mu"], gone["seed"]))


def test_cpu_spent_counts_every_run_and_each_shared_pour_once(scored):
    state, ds, _ = scored
    cost = {"reference_loops": 1200.0, "standard+lift_speed_0": 30.0}
    runs = sum(cost.get(r["variant"], 60.0) for r in state["runs"])
    # 20 s a pour (fake): one per (line, seed) for the paired variants, and fast's own
    pours = 20.0 * (2 * 4 + 2 * 4)
    assert ds.attrs["cpu_hours_spent"] * 3600 == pytest.approx(runs + pours)
    assert "CPU spent on the runs scored here" in accuracy_table.table_markdown(ds)
