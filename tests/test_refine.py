"""Spacing refinement and the transition estimate: synthetic H_f(S_i) with a known switch."""

import numpy as np
import pytest

from elastogranular import refine, study

GAMMA = 0.9
START = [0.5, 1.0, 1.5, 2.0, 3.0, 4.0]


def column(S_c):
    """A seed that stands below its own S_c (0.95) and collapses above it (0.5)."""
    return lambda S: 0.95 if S < S_c else 0.5


def chase(curves, tol=0.1, max_rounds=10, start=START, fail_at=None):
    """Run the planner to its end on synthetic columns; return (rows, chains, rounds)."""
    rows = [{"mu": 0.3, "B": 0.166, "seed": s, "S_i": S, "ratio": f(S), "status": "ok",
             "run_id": f"s{s}_S{S}"} for s, f in curves.items() for S in start]
    k = 0
    while True:
        new, chains = refine.step(rows, GAMMA, tol, k, max_rounds)
        if not new:
            return rows, chains, k
        k += 1
        assert k <= max_rounds
        for n in new:
            bad = fail_at is not None and abs(n["S_i"] - fail_at) < 1e-9
            rows.append({**n, "ratio": np.nan if bad else curves[n["seed"]](n["S_i"]),
                         "status": "failed: LAMMPS exited with code 1" if bad else "ok",
                         "run_id": f"s{n['seed']}_S{n['S_i']}"})


def test_bisection_brackets_each_seed_within_tolerance():
    truth = {1: 1.23, 2: 1.71, 3: 2.64}
    rows, chains, rounds = chase({s: column(v) for s, v in truth.items()})
    for c in chains:
        assert c["kind"] == "bracket" and c["end"].startswith("converged")
        assert c["lo"] < truth[c["seed"]] <= c["hi"]
        assert c["hi"] - c["lo"] <= 0.1 + 1e-9
    assert rounds <= 4  # 1 d gap -> 0.0625 d in four halvings
    # Every run is kept: the start grid plus one new spacing per seed and round.
    assert len(rows) == 3 * len(START) + sum(c["n_runs"] - len(START) for c in chains)


def test_max_rounds_ends_a_chain_and_says_so():
    rows, chains, rounds = chase({1: column(1.23)}, max_rounds=1)
    assert rounds == 1
    assert chains[0]["end"].startswith("max_rounds (1) reached")


def test_non_monotone_seed_is_flagged_and_terminates():
    # Falls at 1.0, stands again at 1.5 (packing noise), falls from 2.0 on.
    f = {0.5: 0.95, 1.0: 0.6, 1.5: 0.93, 2.0: 0.5, 3.0: 0.4, 4.0: 0.3}
    rows, chains, rounds = chase({1: lambda S: f.get(S, 0.95 if S < 0.8 else 0.55)})
    c = chains[0]
    assert c["non_monotone"] and c["kind"] == "bracket"
    assert c["lo"] >= 0.5 and c["hi"] <= 1.0  # the lowest switch is the one bracketed
    assert c["end"].startswith("converged") and rounds <= 4


def test_censored_seeds_are_bounds_not_refined():
    rows, chains, rounds = chase({1: column(10.0), 2: column(0.1)})
    ends = {c["seed"]: c for c in chains}
    assert rounds == 0
    assert ends[1]["kind"] == "all_stand" and "S_c > 4 d" in ends[1]["end"]
    assert ends[2]["kind"] == "all_fall" and "S_c < 0.5 d" in ends[2]["end"]


def test_a_failed_run_stops_its_chain_with_its_status():
    rows, chains, _ = chase({1: column(1.23), 2: column(1.23)}, fail_at=1.25)
    for c in chains:
        assert c["end"].startswith("stopped: run s") and "failed: LAMMPS exited" in c["end"]


def test_transition_recovers_the_mean_crossing_with_an_interval():
    truth = np.array([1.2, 1.4, 1.3, 1.5, 1.35])
    rows, chains, _ = chase({s + 1: column(v) for s, v in enumerate(truth)}, tol=0.05)
    S = np.array([r["S_i"] for r in rows])
    ratio = np.array([r["ratio"] for r in rows])
    seed = np.array([r["seed"] for r in rows])
    t = refine.transition(S, ratio, seed, GAMMA, n_boot=2000, level=0.9)
    assert t["bound"] == "" and t["n_bracketed"] == 5
    assert t["S_c"] == pytest.approx(truth.mean(), abs=0.05)
    assert t["lo"] < truth.mean() < t["hi"]
    assert t["hi"] - t["lo"] < 0.35  # seed spread ~0.1 d over 5 seeds, plus resolution


def test_transition_interval_covers_a_coarse_bracket():
    # One bracket 1.0-2.0 for both seeds: the crossing is anywhere inside it.
    S = np.array([1.0, 2.0, 1.0, 2.0])
    t = refine.transition(S, np.array([0.95, 0.5, 0.95, 0.5]), np.array([1, 1, 2, 2]),
                          n_boot=4000, level=0.9)
    assert t["S_c"] == pytest.approx(1.5)
    assert 1.0 < t["lo"] < 1.25 and 1.75 < t["hi"] < 2.0


def test_transition_bounds_when_all_collapse_or_all_stand():
    S = np.tile([0.5, 1.0, 2.0], 2)
    seed = np.repeat([1, 2], 3)
    fall = refine.transition(S, np.full(6, 0.3), seed)
    assert fall["bound"] == "<" and fall["bound_value"] == pytest.approx(0.5)
    assert np.isnan(fall["S_c"])
    stand = refine.transition(S, np.full(6, 0.95), seed)
    assert stand["bound"] == ">" and stand["bound_value"] == pytest.approx(2.0)
    both = refine.transition(S, np.r_[np.full(3, 0.3), np.full(3, 0.95)], seed)
    assert both["bound"] == "" and np.isnan(both["S_c"]) and "both sides" in both["reason"]
    # Some seeds bracketed, one censored below: the mean is bounded above.
    mixed = refine.transition(S, np.r_[0.95, 0.5, 0.4, 0.3, 0.3, 0.3], seed, n_boot=200)
    assert mixed["bound"] == "<" and 0.5 <= mixed["bound_value"] <= 1.0


def test_plan_round_makes_checked_runs_on_the_shared_pour():
    from test_study import merged

    cfg = merged(edit=lambda c: c.update(refine={"tolerance": 0.1, "max_rounds": 3}))
    start = study.plan(cfg)["main"]
    new = study.plan_round(cfg, [{"mu": 0.3, "B": 0.166, "seed": 1, "S_i": 1.75}], 1)
    assert new[0]["round"] == 1 and new[0]["path"].endswith("S1.750_s1")
    same_seed = [r for r in start if r["mu"] == 0.3 and r["seed"] == 1]
    assert {r["pour"] for r in same_seed} == {new[0]["pour"]}
    bad = merged(edit=lambda c: c.update(refine={"tolerance": 0.001, "max_rounds": 3}))
    with pytest.raises(study.params.ParameterError, match="refine.tolerance"):
        study.plan(bad)


def test_a_marginal_point_does_not_move_the_switch():
    # Settled to just under gamma at the smallest spacing, yet stands at 1.0 and 1.5 d.
    b = refine.bracket([0.5, 1.0, 1.5, 2.0, 3.0], [0.8999, 0.93, 0.91, 0.48, 0.44])
    assert (b["kind"], b["lo"], b["hi"], b["non_monotone"]) == ("bracket", 1.5, 2.0, True)
    # Barely stands at a large spacing above a clear collapse: the switch stays low.
    b = refine.bracket([1.5, 1.625, 1.75, 2.0, 2.5, 3.0], [0.99, 0.96, 0.80, 0.897, 0.91, 0.76])
    assert (b["kind"], b["lo"], b["hi"]) == ("bracket", 1.625, 1.75)
    # A clean collapse everywhere, and a clean stand everywhere, are censored.
    assert refine.bracket([0.5, 1.0], [0.85, 0.3])["kind"] == "all_fall"
    assert refine.bracket([0.5, 1.0], [0.95, 0.92])["kind"] == "all_stand"
    assert not refine.bracket([0.5, 1.0, 2.0], [0.95, 0.92, 0.5])["non_monotone"]


def test_staircase_pilot_then_stairs_from_its_estimate():
    """Three pilot seeds bisect from the start grid; the five others start at the pilot's
    S_c (rounded to the 0.25 d step) only once the pilot has ended, and each climbs to a
    0.25 d bracket around its own switch in a few runs."""
    switches = {1: 1.41, 2: 1.52, 3: 1.33, 4: 1.45, 5: 1.9, 6: 1.2, 7: 1.6, 8: 1.38}
    curves = {s: column(x) for s, x in switches.items()}
    st = {"line_seeds": {(0.3, 0.166): sorted(switches)}, "pilot_seeds": 3, "step": 0.25,
          "max_steps": 8, "floor": 0.25}
    rows = [{"mu": 0.3, "B": 0.166, "seed": s, "S_i": S, "ratio": curves[s](S),
             "status": "ok", "run_id": f"s{s}_S{S}"} for s in (1, 2, 3) for S in START]
    k, first_stair_round = 0, None
    while True:
        new, chains = refine.step(rows, GAMMA, 0.1, k, 10, st)
        stair_new = [n for n in new if n["seed"] > 3]
        if stair_new and first_stair_round is None:
            first_stair_round = k
            pilot = [c for c in chains if c["seed"] <= 3]
            assert all(c["end"] for c in pilot)  # the pilot ended first
            est = refine.pilot_estimate(pilot)
            assert {n["S_i"] for n in stair_new} == {round(round(est / 0.25) * 0.25, 3)}
        if not new:
            break
        k += 1
        assert k < 20
        rows += [{**n, "ratio": curves[n["seed"]](n["S_i"]), "status": "ok",
                  "run_id": f"s{n['seed']}_S{n['S_i']}"} for n in new]
    ends = {c["seed"]: c for c in chains}
    assert sorted(ends) == sorted(switches)
    for s, x in switches.items():
        c = ends[s]
        assert c["kind"] == "bracket" and c["lo"] < x <= c["hi"], (s, c)
        assert c["hi"] - c["lo"] <= (0.1 if s <= 3 else 0.25) + 1e-9
    stair_runs = [sum(r["seed"] == s for r in rows) for s in range(4, 9)]
    # two to five runs a seed (the step doubles while censored), against 6 + 3 bisected
    assert max(stair_runs) <= 5 and sum(stair_runs) <= 15


def test_staircase_plans_only_the_pilot_in_the_start_grid_then_the_stairs():
    from test_study import merged

    stairs = {"tolerance": 0.1, "max_rounds": 4, "design": "staircase", "pilot_seeds": 2}
    cfg = merged(edit=lambda c: c.update(refine=stairs))
    full = study.plan_study(merged(), "main")
    runs = study.plan_study(cfg, "main")
    assert {r["seed"] for r in runs} == {1, 2} and {r["seed"] for r in full} == {1, 2, 3}
    assert len(runs) == len(full) * 2 // 3
    # every pilot chain ends at once (its runs all collapse): seed 3 starts at the bound
    results = {r["path"]: {"ratio": 0.3, "status": "ok"} for r in runs}
    state = study.refine_round(cfg, runs, results, 0)
    third = [n for n in state["next"] if n["seed"] == 3]
    assert {(n["mu"], n["S_i"]) for n in third} == {(mu, 0.5) for mu in (0.1, 0.3, 0.55)}
    assert all(n["pour"] and n["round"] == 1 for n in third)
    with pytest.raises(study.params.ParameterError, match="refine.pilot_seeds"):
        study.refine_settings({"refine": {"tolerance": 0.1, "max_rounds": 4,
                                          "pilot_seeds": 0}})
