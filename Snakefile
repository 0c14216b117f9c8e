# elastogranular: columns of grains and elastic loops.
#   snakemake --cores 2                                   default study (config/config.yaml)
#   snakemake --cores 2 --configfile config/paper.yaml    paper-scale study
#   snakemake --cores 2 ring_compression | pile | pedestal | rigid_rings   side studies
#   snakemake --cores 2 accuracy_cost                     what accuracy costs in time
from snakemake.utils import min_version

min_version("9.0")


configfile: "config/config.yaml"


report: "workflow/report/workflow.rst"


include: "workflow/rules/common.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/refine.smk"
include: "workflow/rules/analyse.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/accuracy.smk"
include: "workflow/rules/targets.smk"


rule all:
    default_target: True
    input:
        study_target("main"),
