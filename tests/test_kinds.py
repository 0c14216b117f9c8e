"""Study kinds: one module each (kinds/), registered once; the planner, the rules, the CLI,
the schema and the report loop over the registry."""

import copy
import os
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import jsonschema
import pytest
import yaml
from tiny_study import SNAKEMAKE

from elastogranular import config, figures, params, study_kinds
from elastogranular.kinds import KINDS

ROOT = Path(__file__).resolve().parents[1]
BASE = yaml.safe_load((ROOT / "workflow/schemas/config.schema.yaml").read_text())


def test_every_figure_module_belongs_to_one_kind_and_back():
    owners = [f for k in KINDS.values() for f in k.figures]
    assert len(owners) == len(set(owners))
    assert set(owners) == set(figures.FIGURES)
    for f in owners:
        assert study_kinds.CAPTIONS[f].strip(), f"{f} has no caption"
        assert study_kinds.figure_files(f)


def test_every_kind_names_a_scene_and_a_way_to_its_dataset():
    for name, k in KINDS.items():
        assert k.scene in params.SCENES and k.scene in config.SCENE_KEYS, name
        assert (k.collect in ("gather", "accuracy", "")) == (k.dataset is None), name
        assert (k.dataset is None) == (k.summary is None), name
        assert (k.schema is None) == (k.block == "grid"), name
        for f, fig in k.figures.items():
            assert fig.records == (not fig.inputs), f
    assert list(KINDS)[0] == "main"


def test_the_workflow_schema_is_the_base_with_every_kinds_block():
    full = study_kinds.workflow_schema(BASE)
    assert BASE["properties"]["scenes"]["properties"] == {}  # the base holds no kind's block
    for name, k in KINDS.items():
        where = (full["properties"]["scenes"]["properties"] if k.block == "scenes"
                 else full["properties"])
        if k.schema is not None:
            assert where[name] == k.schema
    assert set(full["properties"]["scenes"]["properties"]) == set(study_kinds.SIDE_BLOCKS)


@pytest.mark.parametrize("name", ["config.yaml", "test.yaml", "paper.yaml"])
def test_the_configs_validate_against_the_generated_schema(name):
    cfg = yaml.safe_load((ROOT / "config/config.yaml").read_text())
    if name != "config.yaml":
        cfg = config.deep_merge(cfg, yaml.safe_load((ROOT / "config" / name).read_text()))
    cfg = {k: v for k, v in cfg.items() if v is not None}
    cfg["scenes"] = {k: v for k, v in cfg["scenes"].items() if v is not None}
    schema = study_kinds.workflow_schema(BASE)
    jsonschema.validate(cfg, schema)
    bad = copy.deepcopy(cfg)
    next(iter(bad["scenes"].values()))["no_such_key"] = 1
    with pytest.raises(jsonschema.ValidationError, match="no_such_key"):
        jsonschema.validate(bad, schema)


TOY_KIND = '''
    """A toy side study: the column at one spacing; its dataset counts the runs."""

    import numpy as np
    import xarray as xr

    from . import Figure, Kind, block_schema, mu_list, numbers, overrides, seeds, spacings


    def dataset(paths, cfg):
        return xr.Dataset({"n": ((), np.int64(len(paths)))})


    KIND = Kind(
        name="toy", scene="column", collect="toy", prefix="toy/", outputs=("toy.nc",),
        figures={"toy_figure": Figure({"data": "toy.nc"}, "The toy's runs, counted.")},
        schema=block_schema("a toy", ["mu", "B", "S_i", "seeds"], {
            "mu": mu_list(), "B": numbers("B [J]"), "S_i": spacings(), "seeds": seeds(),
            **overrides()}),
        dataset=dataset, summary=lambda ds: [f"{int(ds.n)} runs"],
        titles={"toy.nc": "elastogranular toy"},
    )
'''

TOY_FIGURE = '''
    def render(out, style, data):
        raise NotImplementedError
'''


@pytest.mark.workflow
def test_a_new_side_study_is_one_kind_module_one_figure_module_and_its_block(tmp_path):
    """Three files (kinds/toy.py, figures/toy_figure.py, the config block) make a side study
    the CLI collects, the schema validates, the planner plans and the rules run."""
    tree = tmp_path / "tree"
    for d in ("src", "workflow", "config"):
        shutil.copytree(ROOT / d, tree / d, ignore=shutil.ignore_patterns("__pycache__",
                                                                          "*.egg-info"))
    shutil.copy(ROOT / "Snakefile", tree / "Snakefile")
    pkg = tree / "src/elastogranular"
    (pkg / "kinds/toy.py").write_text(textwrap.dedent(TOY_KIND))
    (pkg / "figures/toy_figure.py").write_text(textwrap.dedent(TOY_FIGURE))
    cfg = yaml.safe_load((tree / "config/test.yaml").read_text())
    cfg["scenes"]["toy"] = {"mu": [0.3], "B": [0.166], "S_i": [1.0], "seeds": [1]}
    (tree / "study.yaml").write_text(yaml.safe_dump(cfg))
    env = {**os.environ, "PYTHONPATH": str(tree / "src"),
           "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ.get('PATH', '')}"}

    def py(code):
        return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                              env=env, cwd=tree, check=True).stdout

    assert "toy" in py("from elastogranular import cli; p = cli.parser(); "
                       "print(next(a for a in p._subparsers._group_actions[0].choices"
                       "['collect']._actions if a.dest == 'study').choices)")
    schema = yaml.safe_load(py("from elastogranular import cli_run; import yaml; "
                               "print(yaml.safe_dump(cli_run.workflow_schema()))"))
    assert "toy" in schema["properties"]["scenes"]["properties"]
    proc = subprocess.run(SNAKEMAKE + ["-s", str(tree / "Snakefile"), "-n", "toy",
                                       "--configfile", "study.yaml"],
                          capture_output=True, text=True, cwd=tree, env=env)
    assert proc.returncode == 0, proc.stderr[-3000:]
    for rule in ("collect_toy", "figure_toy_figure", "simulate"):
        assert rule in proc.stdout, rule
    cfg["scenes"]["toy"]["colour"] = "red"  # the toy's schema refuses what it does not hold
    (tree / "study.yaml").write_text(yaml.safe_dump(cfg))
    proc = subprocess.run(SNAKEMAKE + ["-s", str(tree / "Snakefile"), "-n", "toy",
                                       "--configfile", "study.yaml"],
                          capture_output=True, text=True, cwd=tree, env=env)
    assert proc.returncode != 0 and "colour" in proc.stdout + proc.stderr


def test_measured_alpha_is_every_study_with_a_pile_or_a_list_of_them():
    assert study_kinds.REPOSE_FROM == {"main": "pile", "rigid_rings": "pile",
                                       "beta_he_sweep": "beta_he_pile", "helix": "pile"}
    every = {"fit": {"measured_alpha": True}}
    assert [s for s in KINDS if study_kinds.measured_alpha(every, s)] == [
        "main", "rigid_rings", "beta_he_sweep", "helix"]
    some = {"fit": {"measured_alpha": ["beta_he_sweep"]}}
    assert [s for s in KINDS if study_kinds.measured_alpha(some, s)] == ["beta_he_sweep"]
    assert not any(study_kinds.measured_alpha({"fit": {}}, s) for s in KINDS)
    full = study_kinds.workflow_schema(BASE)
    enum = full["properties"]["fit"]["properties"]["measured_alpha"]["items"]["enum"]
    assert enum == list(study_kinds.REPOSE_FROM)
    with pytest.raises(jsonschema.ValidationError, match="pedestal"):
        jsonschema.validate({"fit": {"measured_alpha": ["pedestal"]}},
                            {"type": "object", "properties": {"fit": full["properties"]["fit"]}})
