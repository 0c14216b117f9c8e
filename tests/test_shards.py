"""The paper study's shard sheet: parsed and checked, each shard's config, and the sheet
against the committed shards it describes."""

import json
from pathlib import Path

import pytest
import xarray as xr

from elastogranular import params, shards

ROOT = Path(__file__).resolve().parents[1]
SHEET = (ROOT / "config/paper_shards.tsv").read_text()
HEAD = "\t".join(shards.COLUMNS)


def _sheet(*rows: str) -> str:
    return "# a comment\n" + HEAD + "\n" + "\n".join(rows) + "\n"


def test_a_row_becomes_the_overlay_its_shard_runs_with():
    rows = shards.read(_sheet(
        "a\tmain\t0.15 0.45\t\t4 5 6\t[{mu: [0.45], seeds: [7]}]\t{mu: 0.45, seed: 4}"
        "\t5200\t5761\tmerged\tseeds",
        "b\tbeta_he_sweep\t0.55\t0.0838\t13 14\t\t\t\t\tplanned\tmore seeds"))
    a = shards.overlay(rows[0], "results/paper/passes")
    assert a == {"results_dir": "results/paper/passes/a",
                 "grid": {"mu": [0.15, 0.45], "seeds": [4, 5, 6],
                          "more_seeds": [{"mu": [0.45], "seeds": [7]}]},
                 "scenes": {"pedestal": {"mu": [0.45]}}, "snapshots": {"mu": 0.45, "seed": 4}}
    b = shards.overlay(rows[1], "results/paper/passes")
    assert b["scenes"] == {"beta_he_sweep": {"mu": [0.55], "B": [0.0838], "seeds": [13, 14],
                                             "more_seeds": []}}
    assert shards.passes(rows, "r") == {"main": ["r/a"]}  # a planned shard is not merged
    assert rows[1]["planned_cpu_s"] is None and rows[0]["measured_cpu_s"] == 5761


@pytest.mark.parametrize("row, says", [
    ("a\tmain\t0.3\t\t\t\t\t\t\tdone\tx", "status = 'done'"),
    ("a\tpile\t0.3\t\t\t\t\t\t\tmerged\tx", "study = 'pile'"),
    ("a\tmain\t0.3\t0.1\t\t\t\t\t\tmerged\tx", "B lines are given for beta_he_sweep"),
    ("a\tbeta_he_sweep\t0.3\t\t\t\t\t\t\tmerged\tx", "B lines are given for beta_he_sweep"),
    ("a\tmain\tx\t\t\t\t\t\t\tmerged\tx", "could not convert"),
    ("a\tmain\t0.3\t\t\t[{mu: [0.3]}]\t\t\t\tmerged\tx", "more_seeds"),
    ("a\tmain\t0.3\t\t\t\t{mu: 0.9}\t\t\tmerged\tx", "snapshot"),
    ("a\tmain\t\t\t\t\t\t\t\tmerged\tx", "at least one mu"),
])
def test_a_bad_row_is_named_with_what_is_allowed(row, says):
    with pytest.raises(params.ParameterError, match="line 2") as exc:
        shards.read(_sheet(row))
    assert says in str(exc.value)


def test_the_sheet_is_refused_with_other_columns_or_a_shard_twice():
    with pytest.raises(params.ParameterError, match="columns"):
        shards.read("shard\tstudy\nx\tmain\n")
    row = "a\tmain\t0.3\t\t\t\t\t\t\tmerged\tx"
    with pytest.raises(params.ParameterError, match="named twice: a"):
        shards.read(_sheet(row, row))


def test_select_asks_for_one_shard_or_the_merge():
    base = {"results_dir": "results/paper", "shard_sheet": str(ROOT / "config/paper_shards.tsv")}
    one = shards.select({**base, "shard": "line_mu0.25"})
    assert one["results_dir"] == "results/paper/passes/line_mu0.25"
    merge = shards.select({**base, "merge_shards": True})
    assert merge["snapshots"] is None and "results/paper/passes/line_mu0.25" in \
        merge["passes"]["main"]
    with pytest.raises(params.ParameterError, match="not in the sheet"):
        shards.select({**base, "shard": "nope"})
    with pytest.raises(params.ParameterError, match="give one"):
        shards.select({**base, "shard": "line_mu0.25", "merge_shards": True})


def test_the_sheet_describes_the_committed_shards():
    """Every merged shard's committed heights.nc (in the sheet's folder) ran the sheet's
    study, lines and seeds, and cost what the sheet says; a planned shard has not run."""
    rows = shards.read(SHEET)
    assert len(rows) >= 50 and {r["study"] for r in rows} == set(shards.STUDIES)
    for r in rows:
        path = ROOT / shards.heights_file(f"results/paper/passes/{r['shard']}",
                                          r["study"])
        if r["status"] == "planned":
            assert not path.exists() and r["measured_cpu_s"] is None, r["shard"]
            continue
        h = xr.open_dataset(path)
        ran = json.loads(h.attrs["config"])
        want = shards.overlay(r, "results/paper/passes")
        assert ran["study"] == r["study"], r["shard"]
        block = ran["block"]["grid"] if r["study"] == "main" else ran["block"]
        mine = want["grid"] if r["study"] == "main" else want["scenes"][r["study"]]
        for k, v in mine.items():  # (the record leaves an empty more_seeds out)
            assert block.get(k, []) == v, (r["shard"], k)
        assert sorted(h["mu"].values.tolist()) == sorted(r["mu"])
        assert shards.measured_cpu_s(h) == pytest.approx(r["measured_cpu_s"], abs=1), r["shard"]
