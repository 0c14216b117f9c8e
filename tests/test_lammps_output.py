"""The one reader of LAMMPS output: known files in, known arrays out."""

import numpy as np
import pytest

from elastogranular import lammps_output as lo


def test_series_by_title_skips_a_line_cut_short(tmp_path):
    f = tmp_path / "timeseries.txt"
    f.write_text("# time H_top ke_per_grain\n0 0.1 1e-3\n0.01 0.099 5e-4\n0.02 0.09")
    s = lo.read_series(f)
    assert sorted(s) == ["H_top", "ke_per_grain", "time"]
    assert s["time"].tolist() == [0, 0.01] and s["ke_per_grain"].tolist() == [1e-3, 5e-4]
    assert lo.read_series(tmp_path / "none.txt")["time"].size == 0


def dump_frame(step, rows):
    head = ["ITEM: TIMESTEP", str(step), "ITEM: NUMBER OF ATOMS", str(len(rows)),
            "ITEM: BOX BOUNDS mm mm mm", "-1 1", "-1 1", "0 1",
            "ITEM: ATOMS id type mol x y z radius"]
    return head + [" ".join(str(v) for v in r) for r in rows]


def test_dumps_frames_and_particles(tmp_path):
    f = tmp_path / "traj.dump"
    a = [(1, 1, 0, 0.0, 0.0, 0.1, 0.005), (2, 2, 3, 0.1, 0.0, 0.2, 0.001)]
    f.write_text("\n".join(dump_frame(0, a) + dump_frame(100, a[:1])) + "\n")
    frames = list(lo.read_dumps(f))
    assert [s for s, _ in frames] == [0, 100]
    assert len(frames[1][1]["x"]) == 1
    p = lo.particles(frames[0][1])
    assert p["xyz"].shape == (2, 3) and p["xyz"][1].tolist() == [0.1, 0.0, 0.2]
    assert p["type"].tolist() == [1, 2] and p["mol"].tolist() == [0, 3]
    assert lo.read_dump(f)["radius"].tolist() == [0.005, 0.001]


def test_loop_centres_drop_a_block_cut_short(tmp_path):
    f = tmp_path / "loops.txt"
    f.write_text("# Time-averaged data\n# TimeStep Number-of-rows\n# Row c_lcom[3]\n"
                 "10 2\n1 0.01\n2 0.03\n20 2\n1 0.009\n2 0.028\n30 2\n1 0.008\n")
    t, z = lo.read_loop_com(f)
    assert t.tolist() == [10, 20] and z.tolist() == [[0.01, 0.03], [0.009, 0.028]]


def test_ring_loads(tmp_path):
    (tmp_path / "loads.txt").write_text("0 0.1 0.079 1e-9\n1 0.2 0.078 2e-9\n")
    (tmp_path / "d0.txt").write_text("0.08\n")
    r = lo.read_loads(tmp_path / "loads.txt", tmp_path / "d0.txt")
    assert r["F"].tolist() == [0.1, 0.2] and r["D0"] == 0.08 and r["level"].tolist() == [0, 1]


def test_log_steps_date_and_thermo_time():
    log = ("LAMMPS (22 Jul 2025 - Update 4)\nLoop time of 1.5 on 1 procs for 1000 steps with 9 "
           "atoms\n12 0.5 900 1.2\nLoop time of 2 on 1 procs for 250 steps with 9 atoms\n")
    assert lo.log_steps(log) == 1250 and lo.log_date(log) == "22 Jul 2025 - Update 4"
    assert lo.thermo_time("12 0.5 900 1.2") == 0.5
    assert lo.thermo_time("Step Time Atoms CPU") is None


def test_log_profile_gives_each_run_its_phase_and_sections():
    table = ("Section |  min time  |  avg time  |  max time  |%varavg| %total\n"
             "---------------------------------------------------------------\n"
             "Pair    | 0.4        | 0.5        | 0.6        |   0.0 | 50.00\n"
             "Modify  | 0.3        | 0.3        | 0.3        |   0.0 | 30.00\n"
             "Other   |            | 0.2        |            |       | 20.00\n")
    log = ("PHASE relax 0.05\nLoop time of 1 on 2 procs for 100 steps with 9 atoms\n" + table
           + "PHASE lift0 0.01\nLoop time of 2.5 on 2 procs for 40 steps with 9 atoms\n"
           + table.replace("0.5 ", "2.0 "))
    relax, lift = lo.log_profile(log)
    assert (relax["phase"], relax["steps"], relax["loop_s"]) == ("relax", 100, 1.0)
    assert relax["Pair"] == 0.5 and relax["Modify"] == 0.3 and relax["Other"] == 0.2
    assert relax["Bond"] == 0.0  # a section the log leaves out costs nothing
    assert lift["phase"] == "lift0" and lift["Pair"] == 2.0 and lift["steps"] == 40


@pytest.mark.parametrize("err, needle", [
    ("ERROR: Fix halt condition for fix-id health_strain met on step 1200 with value 0.31",
     "health check health_strain (loop bond strain above 0.2) breached at step 1200 "
     "(t = 0.0012 s), value 0.31"),
    ("ERROR on proc 0: Out of range atoms - cannot compute PPPM", "numerical blow-up"),
    ("ERROR: Unknown command", "ERROR: Unknown command"),
])
def test_explain_names_the_breached_check(err, needle):
    assert needle in lo.explain(err, 1e-6)
    assert lo.is_error(err)


def test_explain_knows_every_health_check_the_effects_define():
    from elastogranular import effects, lammps_input, params, scene, timestep

    p = params.validate({"mu": 0.3, "B": 0.166, "S_i": 2.0, "seed": 1, "H_i": 0.05,
                         "R_mold": 0.025})
    sc = scene.build("column", p)
    blocks, _ = lammps_input.scenes.effects_and_phases(sc, timestep.choose(sc)["dt"])
    ids = {fid for b in blocks for fid, _, _ in b.health} | {"health_nan"}
    assert ids == set(lo.HEALTH)
    assert effects.HEALTH_EVERY > 0


def test_trajectory_frames_pad_the_trimmed_ones(tmp_path):
    f = tmp_path / "traj.dump"
    a = [(1, 1, 0, 0.0, 0.0, 0.1, 0.005), (2, 2, 3, 0.1, 0.0, 0.2, 0.001)]
    f.write_text("\n".join(dump_frame(0, a) + dump_frame(100, a[1:])) + "\n")
    t, tr = lo.read_trajectory(f, 1e-4)
    assert t.tolist() == [0.0, 0.01]
    dims, pos = tr["position"]
    assert dims == ("frame", "slot", "xyz") and pos.shape == (2, 2, 3)
    assert pos[1, 0].tolist() == [0.1, 0.0, 0.2] and np.isnan(pos[1, 1]).all()
    assert tr["type"][1][1].tolist() == [2, 0]
