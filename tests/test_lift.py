"""The mold lift: continuous at lift_speed, or staged (steps of lift_stage d, each held
until the grains are still)."""

import json
import math

import numpy as np
import pytest

from elastogranular import (
    identity,
    lammps_input,
    params,
    protocols,
    record,
    runner,
    scene,
    timestep,
)
from elastogranular.effects import HEALTH_EVERY, walls

SMALL = {"R_mold": 0.025, "H_i": 0.06}


def script_of(**kw):
    p = params.validate({**SMALL, "mu": 0.5, "S_i": 1.5, **kw})
    sc = scene.build("column", p)
    return p, lammps_input.build(sc, timestep.choose(sc)["dt"])[1]


def test_a_staged_lift_steps_then_holds_until_the_grains_are_still():
    p, script = script_of(lift_stage=1.0, lift_speed=0.1, t_hold_max=0.3)
    n = math.ceil((p["H_i"] + p["d"]) / p["d"])  # steps of d until the rim clears H_i + d
    assert walls.lift_stages(p) == n == 7
    names = walls.lift_phases(p)
    assert names[0] == "lift0" and names[-1] == f"lift{n - 1}" and len(names) == 2 * n - 1
    phases = walls.lift_phase_list(p, HEALTH_EVERY)
    steps_, holds = phases[0::2], phases[1::2]
    assert all(ph.t_max == pytest.approx(p["d"] / 0.1) and ph.stop is None for ph in steps_)
    assert all(ph.t_max == 0.3 and ph.stop == "still" and ph.check == HEALTH_EVERY
               for ph in holds)
    # the script: each hold freezes the rim where it is and ends once the grains are still
    assert f"variable still equal (time-v_th>=0)*(v_kepg<{p['ke_rest']:.6g})" in script
    assert script.count("variable th equal $(time)") == n - 1  # each hold's own clock
    assert script.count("fix stop all halt 50 v_still > 0.5") == n - 1
    order = [ln.split()[2] for ln in script.splitlines() if ln.startswith('print "PHASE')]
    assert order == ["pour", "relax", *names, "settle", "done"]  # an inline pour first
    hold0 = script.split('print "PHASE hold0')[0].rsplit('print "PHASE lift0', 1)[1]
    assert "variable mz0 equal $(v_mdz)" in hold0 and "variable mdz equal v_mz0" in hold0
    lift1 = script.split('print "PHASE lift1')[0].rsplit('print "PHASE hold0', 1)[1]
    assert "variable mdz equal v_mz0+0.1*(time-v_t0)" in lift1
    assert script.count("region mold cylinder") == 1  # one mold, defined once
    assert "unfix mold" in script.split('print "PHASE settle')[0].rsplit("PHASE lift", 1)[1]
    # a looser hold bound, when given, replaces ke_rest
    looser = script_of(lift_stage=1.0, ke_hold=1e-5, t_hold_min=0.05)[1]
    assert "variable still equal (time-v_th>=0.05)*(v_kepg<1e-05)" in looser


def test_the_quasi_static_protocol_steps_faster_than_grains_fall_and_holds_to_rest():
    qs = protocols.values({"name": "quasi_static"})
    p, script = script_of(**qs)
    steps_ = walls.lift_phase_list(p, HEALTH_EVERY)[0::2]
    # each step is over before the grains it leaves unsupported start to move (sqrt(d/g))
    assert all(ph.t_max < math.sqrt(p["d"] / 9.81) for ph in steps_)
    assert len(steps_) == walls.lift_stages(p) > 1
    # its holds last 0.05 s at least, then end at the study's own rest criterion
    assert f"variable still equal (time-v_th>=0.05)*(v_kepg<{p['ke_rest']:.6g})" in script
    lighter = script_of(**qs, ke_rest=2.8e-8)[1]
    assert "(v_kepg<2.8e-08)" in lighter


def test_a_continuous_lift_is_one_phase_at_lift_speed():
    p, script = script_of()
    assert walls.lift_phases(p) == ("lift",)
    (ph,) = walls.lift_phase_list(p, HEALTH_EVERY)
    assert ph.t_max == pytest.approx((p["H_i"] + p["d"]) / p["lift_speed"]) and ph.stop is None
    assert "v_still" not in script and "PHASE hold" not in script
    assert walls.lift_phases(params.validate({**SMALL, "lift_speed": 0.0})) == ()


@pytest.mark.parametrize("bad, named", [
    ({"lift_speed": 0.0}, "lift_speed > 0"),
    ({"ke_rest": 0.0}, "ke_rest > 0"),
])
def test_a_staged_lift_needs_a_lift_and_a_rest_criterion(bad, named):
    with pytest.raises(params.ParameterError, match="lift_stage") as err:
        params.validate({**SMALL, "lift_stage": 0.5, **bad})
    assert named in str(err.value)
    with pytest.raises(params.ParameterError, match="t_hold_max"):
        params.validate({**SMALL, "lift_stage": 0.5, "t_hold_max": 0.0})


def test_a_staged_lift_is_another_run():
    base = params.validate({**SMALL, "mu": 0.5, "S_i": 1.5})
    staged = params.validate({**SMALL, "mu": 0.5, "S_i": 1.5, "lift_stage": 0.5})
    assert identity.run_id("column", base) != identity.run_id("column", staged)
    # the pour does not depend on the lift: both lift the same packing
    assert identity.pour_id(base) == identity.pour_id(staged)


def _rim(ds):
    t, z = ds["time"].values, ds["z_mold"].values
    return t, z


@pytest.mark.lammps
@pytest.mark.smoke
def test_the_rim_rises_in_steps_and_clears_the_column(tmp_path):
    v, stage = 0.2, 1.0
    kw = {**SMALL, "mu": 0.5, "S_i": 4.0, "seed": 1, "lift_speed": v, "lift_stage": stage,
          "output_every": 0.002}
    ds = record.read(runner.run_column(kw, tmp_path / "staged", progress=lambda s: None))
    assert ds.attrs["status"] == "ok"
    p = record.params_of(ds)
    t, z = _rim(ds)
    dz, dt = np.diff(z), np.diff(t)
    assert (dz >= -1e-12).all()  # the rim never comes down
    assert (dz <= v * dt + 1e-7).all()  # nor jumps: it moves at lift_speed (8-digit output)
    n = walls.lift_stages(p)
    cleared = n * stage * p["d"]  # the rim's last height: n steps, each rounded up one dt
    assert cleared >= p["H_i"] + p["d"]
    assert z[-1] == pytest.approx(cleared, abs=n * v * float(ds["dt"]) + 1e-9)
    # the collapsing column made the mold wait: the rim stood still while grains moved
    lifting = (t > t[np.argmax(z > 0)]) & (z < z[-1] - 1e-9)
    still = lifting[1:] & (dz == 0)
    assert still.sum() * 0.002 > 0.02
    # and the lift took longer than the steps alone (lift_stage d / lift_speed each)
    starts = json.loads(ds.attrs["phase_start_times"])
    assert "hold0" in starts and "lift1" in starts
    # each step's phase lasts its lift_stage d / lift_speed, to a step (the starts are the
    # times the phases began, not the last output sample before them)
    step = stage * p["d"] / v
    assert starts["hold0"] - starts["lift0"] == pytest.approx(step, abs=1.5 * float(ds["dt"]))
    assert starts["hold1"] - starts["lift1"] == pytest.approx(step, abs=1.5 * float(ds["dt"]))


def test_the_fate_stop_watches_the_lift_and_the_settle_and_ends_at_the_final_dump():
    p, script = script_of(lift_stage=2.0, fate_stop=True, fate_height=0.7, fate_kept=0.6)
    assert ("variable fate equal (v_mdz>v_Htop+0.0115)*(v_Htop<0.7*v_H0)*(v_nfp<0.6*v_N0)"
            in script)
    # taken as the lift starts, after the relax
    relax_end = script.index('print "PHASE lift0')
    assert script.index("variable H0 equal $(v_Htop)") < relax_end
    assert script.index('print "PHASE relax') < script.index("variable H0 equal $(v_Htop)")
    n_phases = len(walls.lift_phases(p))
    assert script.count('"jump SELF fatedone"') == n_phases  # after each lift phase
    assert script.index("label fatedone") < script.index("write_dump all custom final.dump")
    assert script.index('print "PHASE settle') < script.index("label fatedone")
    assert script.count("fix fate all halt 50 v_fate > 0.5") == 1
    assert "unfix fate" not in script  # held to the end
    # the mold removed at once: no rim to wait for
    _, instant = script_of(lift_speed=0.0, fate_stop=True)
    assert "variable fate equal (v_Htop<0.75*v_H0)*(v_nfp<0.75*v_N0)" in instant
    assert "jump SELF" not in instant and "label fatedone" in instant
    # off by default, and never in the scenes whose end state is their result
    assert "v_fate" not in script_of()[1]
    for kind in ("pedestal", "compression"):
        q = params.validate({**SMALL, "mu": 0.5, "S_i": 1.5, "fate_stop": True,
                             "bond_stiffness_scale": 1.0}, kind)
        sc = scene.build(kind, q)
        assert "v_fate" not in lammps_input.build(sc, timestep.choose(sc)["dt"])[1]


@pytest.mark.lammps
def test_a_column_stops_at_its_fate_with_its_outcome_and_a_standing_one_runs_on(tmp_path):
    def run(name, **kw):
        vals = {**SMALL, "mu": 0.5, "seed": 1, **kw}
        return record.read(runner.run_column(vals, tmp_path / name, progress=lambda s: None))

    full, fated = run("full", S_i=4.0), run("fated", S_i=4.0, fate_stop=True)
    assert full.attrs["status"] == fated.attrs["status"] == "ok"
    assert float(full["fate_stopped"]) == 0 and float(fated["fate_stopped"]) == 1
    assert float(fated["steps"]) < float(full["steps"])
    kept = float(fated["n_remaining"]) / float(fated["n_grains"])
    assert float(fated["H_f_over_H_i"]) < 0.75 and kept < 0.75  # stopped past both bounds
    # an upper bound of where it comes to rest, and collapsed either way
    assert float(fated["H_f_over_H_i"]) >= float(full["H_f_over_H_i"]) - 1e-9
    assert float(full["H_f_over_H_i"]) < 0.75
    # a column that stands never meets its fate: the checks change nothing
    a, b = run("stand", S_i=0.75), run("stand_fate", S_i=0.75, fate_stop=True)
    assert float(b["fate_stopped"]) == 0 and float(a["steps"]) == float(b["steps"])
    assert float(a["H_f"]) == float(b["H_f"])


def test_the_authors_protocol_damps_from_the_release_and_removes_a_frictional_mold_at_once():
    from elastogranular import protocols, sources
    from elastogranular.effects import drag

    p, script = script_of(**protocols.values({"name": "authors"}))
    sc = scene.build("column", p)
    assert walls.lift_phases(p) == ()  # removed at once: no lift phase
    order = [ln.split()[2] for ln in script.splitlines() if ln.startswith('print "PHASE')]
    assert order == ["pour", "relax", "settle", "done"]
    assert 'print "PHASE relax 0.25 ' in script  # the input's 0.25 s string settle
    # drag as rates: 0.2 g on a grain, 0.025 g M_ring on a bead of M_ring / 158
    assert p["damp_grains"] == pytest.approx(0.2 * 9.8)
    assert p["damp_loops"] == pytest.approx(0.025 * 9.8 * sources.AUTHORS_RING_BEADS)
    gg = float(script.split("fix draggrains grains viscous ")[1].split()[0])
    gl = float(script.split("fix dragloops beads viscous ")[1].split()[0])
    assert gg == pytest.approx(1.96 * sc.grain_mass, rel=1e-8)
    # on the loop's true mass per bead (linear density times the bead spacing), whatever
    # the bead-inertia knob: heavier numerical beads get the same drag per length
    m_true = p["rho_l"] * math.pi * p["h"] ** 2 / 4 * sc.loops.r0
    assert sc.loops.r0 == pytest.approx(p["bead_spacing"] * p["h"], rel=0.01)
    assert gl == pytest.approx(38.71 * m_true, rel=1e-8)
    heavy = scene.build("column", {**p, "bead_mass_scale": 4.0})
    assert heavy.loops.bead_mass == pytest.approx(4 * m_true)
    assert sc.loops.bead_mass != pytest.approx(heavy.loops.bead_mass)
    assert drag.drag(heavy, ("relax",)).spans[1].commands == \
        drag.drag(sc, ("relax",)).spans[1].commands
    # held from the loops' release on: not during the pour, never unfixed
    pour, after = script.split('print "PHASE pour')[1].split("\nrun ", 1)
    assert "fix drag" not in pour and "fix draggrains" in after.split('print "PHASE relax')[0]
    assert "unfix draggrains" not in script
    # the mold has the grains' sliding and rolling friction; the pour wall keeps mu_mold
    mold = next(ln for ln in script.splitlines() if ln.startswith("fix moldstatic"))
    wall = next(ln for ln in script.splitlines() if ln.startswith("fix pourwall"))
    assert " 0.5 rolling sds " in mold and "rolling" not in wall
    # the default mold is frictionless and undamped
    plain = script_of()[1]
    assert "fix drag" not in plain
    assert "rolling" not in next(ln for ln in plain.splitlines() if "fix moldstatic" in ln)
