# Cheap stage: each study's records (read from its record list) into one dataset. The
# main and rigid-ring studies are gathered into heights.nc and fitted (rules gather, fit,
# gather_rigid_rings, fit_rigid_rings); the other side studies are collected.

for _study in STUDIES:
    _kind = eg_kinds.STUDIES[_study].collect
    if _kind != "gather" and _kind not in eg_kinds.COLLECTORS:
        continue  # the accuracy study has rules of its own
    _sfx = "" if _study == "main" else f"_{_study}"
    _out = result_files(eg_kinds.STUDIES[_study].outputs)
    if _kind == "gather" and _study in PASSES:

        rule:
            name:
                f"gather{_sfx}"
            input:
                PASSES[_study],
            output:
                _out[0],
            log:
                f"{RESULTS}/logs/gather{_sfx}/gather{_sfx}.log",
            benchmark:
                f"{RESULTS}/benchmarks/gather{_sfx}/gather{_sfx}.tsv"
            localrule: True
            threads: 1
            resources:
                mem_mb=1000,
                runtime=10,
            message:
                f"merge the {_study} study's passes into {{output}}"
            shell:
                "elastogranular merge --heights {input} --out {output} > {log} 2>&1"

    elif _kind == "gather":

        rule:
            name:
                f"gather{_sfx}"
            input:
                records=listing(_study),
                refine=refine_input(_study),
            output:
                _out[0],
            log:
                f"{RESULTS}/logs/gather{_sfx}/gather{_sfx}.log",
            benchmark:
                f"{RESULTS}/benchmarks/gather{_sfx}/gather{_sfx}.tsv"
            localrule: True
            threads: 1
            resources:
                mem_mb=1000,
                runtime=10,
            params:
                provenance=provenance(_study),
                refine=lambda wc, input: (
                    f"--refine {input.refine}" if input.refine else ""
                ),
            message:
                f"gather the {_study} study's records into {{output}}"
            shell:
                "elastogranular gather --records {input.records} {params.refine} "
                "--config-json '{params.provenance}' --out {output} > {log} 2>&1"

    if _kind == "gather":

        rule:
            name:
                f"fit{_sfx}"
            input:
                heights=_out[0],
                repose=repose_input(_study),
            output:
                _out[1],
            log:
                f"{RESULTS}/logs/fit{_sfx}/fit{_sfx}.log",
            benchmark:
                f"{RESULTS}/benchmarks/fit{_sfx}/fit{_sfx}.tsv"
            localrule: True
            threads: 1
            resources:
                mem_mb=1000,
                runtime=10,
            params:
                gamma=config["fit"]["gamma"],
                min_points=config["fit"]["min_points"],
                n_boot=config["fit"]["n_boot"],
                level=config["fit"].get("level", 0.9),
                reading=reading_args(),
                repose=lambda wc, input: (
                    f"--repose {input.repose}" if input.repose else ""
                ),
            message:
                "read S_c of {input.heights} (each line's gamma, escape, censored MLE; "
                "Appendix A) and the theory"
            shell:
                "elastogranular fit --heights {input.heights} --out {output} "
                "--gamma {params.gamma} --min-points {params.min_points} "
                "--n-boot {params.n_boot} --level {params.level} {params.reading} "
                "{params.repose} > {log} 2>&1"

    else:

        rule:
            name:
                f"collect{_sfx}"
            input:
                listing(_study),
            output:
                _out[0],
            log:
                f"{RESULTS}/logs/collect{_sfx}/collect{_sfx}.log",
            benchmark:
                f"{RESULTS}/benchmarks/collect{_sfx}/collect{_sfx}.tsv"
            localrule: True
            threads: 1
            resources:
                mem_mb=1000,
                runtime=10,
            params:
                kind=_kind,
                provenance=provenance(_study),
            message:
                f"collect the {_study} study's records into {{output}}"
            shell:
                "elastogranular collect {params.kind} --records {input} "
                "--config-json '{params.provenance}' --out {output} > {log} 2>&1"


# The main study's S_c table (markdown; `elastogranular splice --mark critical-spacing-table`
# puts it into docs/critical_spacing.md).
rule critical_spacing_table:
    input:
        critical=f"{RESULTS}/critical_spacing.nc",
        heights=f"{RESULTS}/heights.nc",
    output:
        f"{RESULTS}/critical_spacing_table.md",
    log:
        f"{RESULTS}/logs/critical_spacing_table/critical_spacing_table.log",
    benchmark:
        f"{RESULTS}/benchmarks/critical_spacing_table/critical_spacing_table.tsv"
    localrule: True
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    message:
        "tabulate both S_c estimates of {input.critical}"
    shell:
        "elastogranular table --critical {input.critical} --heights {input.heights} "
        "--out {output} > {log} 2>&1"


# S_c over (mu, B, rho_g): the main study beside the beta_he sweep (markdown).
if "beta_he_sweep" in STUDIES:

    rule s_c_map_table:
        input:
            critical=result_files(
                ["critical_spacing.nc", "beta_he_sweep/critical_spacing.nc"]
            ),
            heights=result_files(["heights.nc", "beta_he_sweep/heights.nc"]),
        output:
            f"{RESULTS}/s_c_map_table.md",
        log:
            f"{RESULTS}/logs/s_c_map_table/s_c_map_table.log",
        benchmark:
            f"{RESULTS}/benchmarks/s_c_map_table/s_c_map_table.tsv"
        localrule: True
        threads: 1
        resources:
            mem_mb=500,
            runtime=5,
        message:
            "tabulate S_c over (mu, B, rho_g) beside the theory"
        shell:
            "elastogranular table --map --critical {input.critical} "
            "--heights {input.heights} --out {output} > {log} 2>&1"


# The compression study's per-run table beside S_i / S_c (markdown; spliced into docs/compression.md
# by `elastogranular splice --mark compression-table`).
if "compression" in STUDIES:

    rule compression_table:
        input:
            data=f"{RESULTS}/compression.nc",
            critical=f"{RESULTS}/critical_spacing.nc",
        output:
            f"{RESULTS}/compression_table.md",
        log:
            f"{RESULTS}/logs/compression_table/compression_table.log",
        benchmark:
            f"{RESULTS}/benchmarks/compression_table/compression_table.tsv"
        localrule: True
        threads: 1
        resources:
            mem_mb=500,
            runtime=5,
        message:
            "tabulate the compressed columns of {input.data}"
        shell:
            "elastogranular compression-table --data {input.data} "
            "--critical {input.critical} --out {output} > {log} 2>&1"
