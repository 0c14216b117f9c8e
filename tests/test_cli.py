"""The command line as a new user meets it: bad values get a clear error naming the flag
or key, not a traceback; the theory prints valid JSON; --version; help shows defaults."""

import json

import pytest

from elastogranular import __version__, cli


def _err(capsys, argv) -> tuple[int, str]:
    try:
        rc = cli.main(argv)
    except SystemExit as exc:  # argparse's own errors
        rc = exc.code
    return rc, capsys.readouterr().err


@pytest.mark.parametrize("argv, says", [
    (["theory", "--mu", "-1", "--B", "0.1"], "mu = -1.0 is out of range"),
    (["theory", "--mu", "0.3", "--B", "0.166", "--rho", "0"], "rho_g = 0.0 is out of range"),
    (["theory", "--mu", "0.3", "--B", "0.166", "--H", "0"], "H_i = 0.0 is out of range"),
    (["theory", "--mu", "0.3", "--B", "0"], "0 < B"),
    (["fit", "--heights", "x", "--out", "y", "--n-boot", "0"], "--n-boot: 0 is outside"),
    (["fit", "--heights", "x", "--out", "y", "--gamma", "1.5"], "--gamma: 1.5 is outside"),
    (["run", "--out", "o", "--ranks", "-3"], "--ranks: -3 is outside"),
    (["run", "--out", "o", "--timeout", "-5"], "--timeout: -5 is outside"),
    (["run", "--out", "o", "--config", "/no/such.yaml"], "no such file: /no/such.yaml"),
    (["run", "--out", "o", "--config-json", "{bad"], "not valid JSON"),
    (["fit", "--heights", "/no/such.nc", "--out", "y"], "no such file"),
    (["run", "--out", "o", "--state-point", "/no/state_point.json"], "no such file"),
    (["run", "--out", "o", "--state-point", "sp.json", "--mu", "0.3"],
     "--state-point holds the whole run: drop --mu"),
])
def test_bad_input_gets_a_clear_error(capsys, argv, says):
    rc, err = _err(capsys, argv)
    assert rc == 2 and says in err and "Traceback" not in err


def test_theory_prints_valid_json_and_takes_the_defaults_only_when_not_given(capsys):
    assert cli.main(["theory", "--mu", "0.3", "--B", "0.166"]) == 0
    base = json.loads(capsys.readouterr().out)
    assert cli.main(["theory", "--mu", "0.3", "--B", "0.166", "--rho", "70"]) == 0
    light = json.loads(capsys.readouterr().out)
    assert light["beta_he"] == pytest.approx(base["beta_he"] * 70 / 2500)


def test_version_and_help_defaults(capsys):
    with pytest.raises(SystemExit):
        cli.main(["--version"])
    assert __version__ in capsys.readouterr().out
    with pytest.raises(SystemExit):
        cli.main(["fit", "--help"])
    assert "(default: 400)" in capsys.readouterr().out


def test_a_state_point_without_its_keys_is_refused_before_any_run(capsys, tmp_path):
    sp = tmp_path / "state_point.json"
    sp.write_text(json.dumps({"scene": "column", "params": {}}))
    rc, err = _err(capsys, ["run", "--out", str(tmp_path / "o"), "--state-point", str(sp)])
    assert rc == 2 and "no preset, run_id" in err and not (tmp_path / "o").exists()
