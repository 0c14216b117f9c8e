# Cheap stage: gather records into heights.nc, fit S_c and compare with the theory.


rule gather:
    localrule: True
    input:
        all_records(),
    output:
        f"{RESULTS}/heights.nc",
    params:
        grid=json.dumps(GRID.reset_index(drop=True).to_dict("records")),
        runs_dir=f"{RESULTS}/runs/{PRESET}",
        provenance=json.dumps({"grid": config["grid"], **RUN_BLOCKS}, sort_keys=True),
    log:
        f"{RESULTS}/logs/gather/gather.log",
    benchmark:
        f"{RESULTS}/benchmarks/gather/gather.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    message:
        "gather {params.runs_dir} into heights.nc"
    shell:
        "elastogranular gather --grid-json '{params.grid}' --runs-dir {params.runs_dir} "
        "--config-json '{params.provenance}' --out {output} > {log} 2>&1"


rule fit:
    localrule: True
    input:
        f"{RESULTS}/heights.nc",
    output:
        f"{RESULTS}/critical_spacing.nc",
    params:
        gamma=config["fit"]["gamma"],
        min_points=config["fit"]["min_points"],
        n_boot=config["fit"]["n_boot"],
    log:
        f"{RESULTS}/logs/fit/fit.log",
    benchmark:
        f"{RESULTS}/benchmarks/fit/fit.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    message:
        "fit S_c (Appendix A, gamma = {params.gamma}) and evaluate the theory"
    shell:
        "elastogranular fit --heights {input} --out {output} --gamma {params.gamma} "
        "--min-points {params.min_points} --n-boot {params.n_boot} > {log} 2>&1"
