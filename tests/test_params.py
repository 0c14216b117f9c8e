import json
import re
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from elastogranular import cli_run, config, identity, params, presets, protocols, sources, timestep
from elastogranular.scene import build_column

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.parametrize(
    "bad, key, allowed",
    [
        ({"mu": -0.1}, "mu", "0 <= mu <= 2"),
        ({"S_i": 0.1}, "S_i", "S_i >= h/d"),
        ({"d": 0.05}, "d", "d < R_mold - h"),
        ({"E_g": 0.0}, "E_g", "100000 <= E_g <= 1e+12 [Pa]"),
        ({"seed": 1.5}, "seed", "seed"),
        ({"frobnicate": 1}, "frobnicate", "allowed"),
        ({"S_i": 0.0}, "S_i", "0 < S_i"),
        ({"mu": float("nan")}, "mu", "not finite"),
    ],
)
def test_bad_parameters_name_key_and_range(bad, key, allowed):
    with pytest.raises(params.ParameterError) as exc:
        params.validate(bad)
    msg = str(exc.value)
    assert key in msg and allowed in msg


def test_validate_fills_defaults_and_keeps_values():
    p = params.validate({"mu": 0.3, "seed": 4})
    assert p["mu"] == 0.3 and p["seed"] == 4 and p["d"] == 0.0115
    assert set(p) == set(params.ALL)


def test_run_id_rounds_and_distinguishes():
    assert params.run_id(0.1 + 0.2, 0.166, 1.2, 3) == "mu0.300_B1.660e-01_S1.200_s3"
    assert params.run_id(0.3, 0.166, 1.2, 3) != params.run_id(0.3, 0.166, 1.25, 3)


def test_run_folders_match_workflow_wildcard():

    from elastogranular import accuracy, study

    smk = (ROOT / "workflow/rules/common.smk").read_text()
    pattern = re.search(r'path=r"([^"]+)"', smk).group(1)
    cfg = yaml.safe_load((ROOT / "config/config.yaml").read_text())
    runs = study.runs_table(study.plan(cfg))
    assert len(runs) > 150
    # every accuracy variant's folder too (its runs after round 0 come from checkpoints)
    folders = [f"accuracy_cost/{v['id']}/mu0.300_B1.660e-01_S1.000_s1"
               for v in accuracy.variants(cfg["accuracy_cost"])]
    for path in [*runs, *folders]:
        assert re.fullmatch(pattern, path), path


def test_workflow_schema_matches_parameter_table():
    schema = yaml.safe_load((ROOT / "workflow/schemas/config.schema.yaml").read_text())
    gen = json.loads(subprocess.run([sys.executable, "-m", "elastogranular.cli", "schema"],
                                    capture_output=True, text=True, check=True).stdout)
    assert schema["properties"]["scene"]["properties"] == gen["scene"]
    assert schema["properties"]["protocol"]["properties"] == gen["protocol"]
    assert schema["properties"]["numerics"]["properties"] == gen["numerics"]


def test_presets_only_touch_numerics_and_validate():
    for name in presets.PRESETS:
        p = config.resolve({"preset": name}, {"mu": 0.3, "B": 0.1, "S_i": 1.0, "seed": 1})
        assert set(presets.PRESETS[name]) <= set(params.NUMERICS)
        assert p["ke_rest"] == presets.numerics(name)["ke_rest"]
        assert p["lift_speed"] == 0.2  # the protocol's, whatever the preset
    with pytest.raises(params.ParameterError, match="preset"):
        presets.numerics("turbo")


def test_the_protocol_is_its_own_block_and_part_of_the_identity():
    sweep = {"mu": 0.3, "B": 0.1, "S_i": 1.0, "seed": 1}
    staged = config.resolve({"protocol": {"name": "staged", "t_hold_max": 0.2}}, sweep)
    assert staged["lift_stage"] == protocols.PROTOCOLS["staged"]["lift_stage"] > 0
    assert staged["t_hold_max"] == 0.2 and staged["lift_speed"] == 0.2
    assert config.resolve({"protocol": {"name": "instant"}}, sweep)["lift_speed"] == 0.0
    assert set(params.PROTOCOL).isdisjoint(params.NUMERICS)
    assert set(params.PROTOCOL).isdisjoint(params.PHYSICS)
    base = config.resolve({}, sweep)
    assert identity.run_id("column", staged) != identity.run_id("column", base)
    # a protocol key anywhere else is refused, naming where it belongs
    for blocks, where in (({"numerics": {"lift_speed": 0.1}}, "protocol: block"),
                          ({"scene": {"lift_stage": 1.0}}, "lift_stage to protocol:"),
                          ({"scene": {"ke_rest": 1e-7}}, "ke_rest to numerics:"),
                          ({"protocol": {"name": "slow"}}, "protocol.name = 'slow'"),
                          ({"protocol": {"ke_rest": 1e-7}}, "unknown protocol key")):
        with pytest.raises(params.ParameterError, match=re.escape(where)):
            config.resolve(blocks, sweep)


def test_explicit_dt_above_stable_bound_is_refused():
    p = params.validate({"dt": 1e-3})
    with pytest.raises(timestep.TimestepError, match="exceeds the stable bound"):
        timestep.choose(build_column(p))
    ok = timestep.choose(build_column(params.validate({"dt": 1e-3, "dt_override": True})))
    assert ok["override"] and ok["dt"] == 1e-3


def test_cli_rejects_bad_parameter_before_lammps(tmp_path):
    out = tmp_path / "run"
    proc = subprocess.run([sys.executable, "-m", "elastogranular.cli", "run", "--mu", "-1",
                           "--B", "0.1", "--S-i", "1", "--seed", "1", "--out", str(out)],
                          capture_output=True, text=True)
    assert proc.returncode == 2
    assert "mu" in proc.stderr and "0 <= mu <= 2" in proc.stderr
    assert not out.exists()  # nothing was built, LAMMPS never started


def test_readme_parameter_table_is_current():
    readme = (ROOT / "docs" / "parameters.md").read_text()
    block = readme.split("<!-- parameter-table:start")[1].split("<!-- parameter-table:end")[0]
    assert cli_run.parameter_table() in block


def test_every_physical_default_says_where_it_comes_from():
    assert set(sources.SOURCE) == set(params.PHYSICS)
    assert all(len(s) > 10 for s in sources.SOURCE.values())
    # what the paper gives is attributed to it; what it does not give is a stated choice
    for k in ("d", "E_g", "nu_g", "e_g", "k_r_ratio", "H_i", "R_mold"):
        assert sources.SOURCE[k].startswith("paper")
    for k in ("rho_g", "E_l", "h", "rho_l", "mu_mold"):
        assert sources.SOURCE[k].startswith("choice")
