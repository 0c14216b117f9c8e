# Config validation and thin lookups into the study plan (elastogranular.study): every
# run's folder, sweep values and blocks are planned there, checked before any run starts.
import json
import os
from pathlib import Path

import yaml

from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

import elastogranular.figures as eg_figures
from elastogranular import config as eg_config
from elastogranular import params as eg_params
from elastogranular import shards as eg_shards
from elastogranular import study as eg_study
from elastogranular import study_kinds as eg_kinds

# A study split into shards (shard_sheet): one shard's runs, or the merge of them all.
if isinstance(config.get("merge_shards"), str):  # --config merge_shards=true
    config["merge_shards"] = config["merge_shards"].lower() in ("true", "yes", "1")
if config.get("shard") or config.get("merge_shards"):
    try:
        _over = eg_shards.select(config)
    except (eg_params.ParameterError, OSError) as exc:
        raise WorkflowError(str(exc)) from None
    config.update(eg_config.deep_merge(config, _over))  # a merge's snapshots: null
# A block set to null in a --configfile switches off what config/config.yaml turns on.
for _off in [k for k, v in config.items() if v is None]:
    del config[_off]
for _off in [k for k, v in (config.get("scenes") or {}).items() if v is None]:
    del config["scenes"][_off]  # a side study switched off the same way
# What the kinds (elastogranular/kinds/) add to the workflow: their config blocks' schema
# and their figures' report captions, written where Snakemake reads them from.
GENERATED = Path(".snakemake", "elastogranular").absolute()


def write_generated(name, text):
    """A generated file, replaced whole (and only when its text changes)."""
    path = GENERATED / name
    if not path.exists() or path.read_text() != text:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(f"{path.name}.{os.getpid()}.partial")
        tmp.write_text(text)
        tmp.replace(path)
    return str(path)


_schema = write_generated(
    "config.schema.yaml",
    yaml.safe_dump(
        eg_kinds.workflow_schema(
            yaml.safe_load(
                Path(workflow.source_path("../schemas/config.schema.yaml")).read_text()
            )
        ),
        sort_keys=False,
    ),
)
CAPTIONS = {
    f: write_generated(f"report/{f}.rst", text) for f, text in eg_kinds.CAPTIONS.items()
}
try:
    validate(config, _schema)
except WorkflowError as exc:
    # the validator's message, without the schema it dumps after it (thousands of lines)
    text = str(exc).split("\n\nFailed validating")[0].strip()
    where = [x for x in str(exc).splitlines() if x.startswith("On instance")]
    raise WorkflowError(
        f"{text}\n{where[0] if where else ''}\n"
        "(allowed keys and ranges: elastogranular schema --workflow)"
    ) from None

RESULTS = config["results_dir"]
try:
    PLAN = eg_study.plan(config)  # study -> its runs
    # a study merged from passes -> their heights.nc
    PASSES = eg_study.passes(config, PLAN)
except eg_params.ParameterError as exc:
    raise WorkflowError(str(exc)) from None
for _study in PLAN:
    _pile = eg_kinds.REPOSE_FROM.get(_study)
    if eg_kinds.measured_alpha(config, _study) and _pile not in PLAN:
        raise WorkflowError(
            f"fit.measured_alpha compares {_study} at its pile's measured angle of repose, "
            f"but scenes.{_pile} is switched off: switch it on, or leave {_study} out of "
            "fit.measured_alpha"
        )
# A merge runs nothing: the pile a merged study's fit joins is read as it was committed.
for _study in [s for s in PASSES if eg_kinds.measured_alpha(config, s)]:
    _pile = eg_kinds.REPOSE_FROM[_study]
    _repose = f"{RESULTS}/{eg_kinds.STUDIES[_pile].outputs[0]}"
    if not Path(_repose).exists():
        raise WorkflowError(
            f"merge_shards: {_study}'s fit joins {_repose}, which is not there: run its "
            f"pile first (snakemake --cores 2 {_pile} --configfile <this config>)"
        )
    PLAN.pop(_pile, None)
RUNS = eg_study.runs_table(PLAN)  # run folder (below RESULTS) -> run
STUDIES = list(PLAN)
FIGURES = eg_study.study_figures(config, PLAN)
FIGURE_CODE = Path(eg_figures.__file__).parent


# Studies whose spacings are refined by checkpoint rounds (refine.smk)
REFINED = eg_study.refined_studies(config, STUDIES)


wildcard_constraints:
    path=r"[A-Za-z0-9_.+/-]+",
    study="|".join(STUDIES),
    refined="|".join(REFINED) or "none",
    k=r"\d+",


def run_of(path):
    """The planned run (or pour) in folder ``path`` (the wildcard is a key, never parsed).
    Refinement runs are planned by the refine checkpoints: they are read from its states.
    """
    if path not in RUNS:
        for study in REFINED:
            for f in sorted(Path(RESULTS, "refine", study).glob("round*.json")):
                for r in json.loads(f.read_text())["next"]:
                    RUNS.setdefault(r["path"], r)
                    if r.get("pour"):
                        RUNS.setdefault(r["pour"], eg_study.pour_run(r))
    return RUNS[path]


def refine_config(study):
    """What a study's refine checkpoint plans from, as JSON (of fit: only gamma, which
    says what stands; the bootstrap settings are the fit's alone)."""
    keys = ("grid", "preset", "scene", "protocol", "numerics", "run", "refine")
    if study == "accuracy_cost":
        keys = ("scene", "protocol", "run", "accuracy_cost")
    cfg = {k: config[k] for k in keys if k in config}
    if study in eg_kinds.REFINED_SIDE:
        cfg["scenes"] = {study: config["scenes"][study]}
    return json.dumps({**cfg, "fit": {"gamma": config["fit"]["gamma"]}}, sort_keys=True)


def refine_state(study, k):
    """Round k's state file of a refined study (after its checkpoint has run)."""
    return checkpoints.refine.get(refined=study, k=k).output[0]


def round_records(study, k):
    """The records refinement round k reads: the start grid's, then every round's runs."""
    if k == 0:
        return [f"{RESULTS}/{r['path']}/record.nc" for r in PLAN[study]]
    st = json.loads(Path(refine_state(study, k - 1)).read_text())
    return [f"{RESULTS}/{r['path']}/record.nc" for r in st["runs"] + st["next"]]


def final_refine_state(study):
    """The last round's state: the checkpoints are followed until every chain ended."""
    k = 0
    while True:
        path = refine_state(study, k)
        if json.loads(Path(path).read_text())["done"]:
            return path
        k += 1


def run_field(key):
    """Look a run's value up by its folder."""
    return lambda wc: run_of(wc.path)[key]


def pour_record(path):
    """The shared pour's record a run starts from ([] if it pours inline, or is a pour)."""
    pour = run_of(path).get("pour")
    return f"{RESULTS}/{pour}/record.nc" if pour else []


def records(study):
    """A study's records (a refined study: every round's, after the last round)."""
    if study in REFINED:
        runs = json.loads(Path(final_refine_state(study)).read_text())["runs"]
    else:
        runs = PLAN[study]
    return [f"{RESULTS}/{r['path']}/record.nc" for r in runs]


def refine_input(study):
    """A refined study's last state (rounds and chain ends), for gather or collect."""
    if study in REFINED:
        return lambda wc: final_refine_state(study)
    return []


def listing(study):
    return f"{RESULTS}/records/{study}.txt"


def write_listing(paths, out, log):
    """A study's record paths, one per line (what gather and collect read)."""
    Path(out).write_text("".join(f"{p}\n" for p in paths))
    Path(log).write_text(f"{len(paths)} records\n")


def provenance(study):
    """The study's config (provenance of its dataset), as JSON."""
    block = eg_kinds.study_blocks(config)[study]
    return json.dumps(
        {
            "study": study,
            "preset": config["preset"],
            "scene": config["scene"],
            "protocol": config.get("protocol", {}),
            "numerics": config["numerics"],
            "block": block,
            "run": config["run"],
            "refine": config.get("refine", False) if study == "main" else False,
            # gamma: which compressed columns stood before the plate came
            **(
                {"fit": config["fit"]}
                if eg_kinds.STUDIES[study].fit_in_provenance
                else {}
            ),
        },
        sort_keys=True,
    )


def figure_style(name):
    return {**config["figures"]["common"], **config["figures"].get(name, {})}


def write_state_point(point, folder):
    """A run folder's state_point.json (eg_study.state_point), written whole or not at all."""
    path = Path(folder, eg_study.STATE_POINT)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f"{path.name}.partial")
    tmp.write_text(json.dumps(point, sort_keys=True, indent=1) + "\n")
    tmp.replace(path)


def result_files(names):
    return [f"{RESULTS}/{n}" for n in names]


def study_target(name):
    return result_files(eg_study.targets(config, PLAN, name))


def repose_input(study):
    """The repose.nc of a study's pile for a fit that compares at the measured alpha, or none."""
    if eg_kinds.measured_alpha(config, study):
        return result_files(eg_kinds.STUDIES[eg_kinds.REPOSE_FROM[study]].outputs)[0]
    return []


def reading_args():
    """The fit's reading options (criteria, the line's gamma) as CLI flags."""
    f = config["fit"]
    return (
        f"--gamma-rule {f.get('gamma_rule', 'plateau')} "
        f"--gamma-quantile {f.get('gamma_quantile', 0.1)} "
        f"--plateau-fraction {f.get('plateau_fraction', 0.6)} "
        f"--keep {f.get('keep', 0.9)}"
    )
