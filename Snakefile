# elastogranular: columns of grains and elastic loops.
#   snakemake --cores 2                                   default study (config/config.yaml)
#   snakemake --cores 2 --configfile config/paper.yaml    paper-scale study
from snakemake.utils import min_version

min_version("9.0")


configfile: "config/config.yaml"


include: "workflow/rules/common.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/analyse.smk"
include: "workflow/rules/figures.smk"


rule all:
    input:
        final_outputs(),
    default_target: True
