# Config validation and thin lookups into the study plan (elastogranular.study): every
# run's folder, sweep values and blocks are planned there, checked before any run starts.
import json
from pathlib import Path

from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

import elastogranular.figures as eg_figures
from elastogranular import params as eg_params
from elastogranular import study as eg_study

validate(config, workflow.source_path("../schemas/config.schema.yaml"))

RESULTS = config["results_dir"]
try:
    PLAN = eg_study.plan(config)  # study -> its runs
except eg_params.ParameterError as exc:
    raise WorkflowError(str(exc)) from None
RUNS = eg_study.runs_table(PLAN)  # run folder (below RESULTS) -> run
STUDIES = list(PLAN)
FIGURES = eg_study.study_figures(config, PLAN)
FIGURE_CODE = Path(eg_figures.__file__).parent


wildcard_constraints:
    path=r"[A-Za-z0-9_.+/-]+",
    study="|".join(STUDIES),


def run_field(key):
    """Look a run's value up by its folder (the wildcard is a key, never parsed)."""
    return lambda wc: RUNS[wc.path][key]


def records(study):
    return [f"{RESULTS}/{r['path']}/record.nc" for r in PLAN[study]]


def listing(study):
    return f"{RESULTS}/records/{study}.txt"


def write_listing(paths, out, log):
    """A study's record paths, one per line (what gather and collect read)."""
    Path(out).write_text("".join(f"{p}\n" for p in paths))
    Path(log).write_text(f"{len(paths)} records\n")


def provenance(study):
    """The study's config (provenance of its dataset), as JSON."""
    block = eg_study.study_blocks(config)[study]
    return json.dumps(
        {
            "study": study,
            "preset": config["preset"],
            "scene": config["scene"],
            "numerics": config["numerics"],
            "block": block,
            "run": config["run"],
        },
        sort_keys=True,
    )


def figure_style(name):
    return {**config["figures"]["common"], **config["figures"].get(name, {})}


def result_files(names):
    return [f"{RESULTS}/{n}" for n in names]


def study_target(name):
    return result_files(eg_study.targets(config, PLAN, name))
