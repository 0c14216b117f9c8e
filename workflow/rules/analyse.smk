# Cheap stage: gather records into heights.nc, fit S_c and compare with the theory.


# study -> (results folder, grid rows as JSON, records, runs folder, provenance). The
# rigid-ring columns are gathered at B = infinity: a rigid ring does not bend, so the
# theory gets beta_he = 0.
ANALYSES = {"": (RESULTS, json.dumps(GRID.reset_index(drop=True).to_dict("records")),
                 all_records(), f"{RESULTS}/runs/{PRESET}",
                 json.dumps({"grid": config["grid"], **RUN_BLOCKS}, sort_keys=True))}
if "rigid_rings" in SCENE_GRIDS:
    ANALYSES["rigid_rings"] = (
        f"{RESULTS}/rigid_rings", scene_rows("rigid_rings", B_value=float("inf")),
        scene_records("rigid_rings"), f"{RESULTS}/rigid_rings/runs/{study_preset('rigid_rings')}",
        json.dumps(_scene_blocks("rigid_rings"), sort_keys=True))

for _study, (_dir, _grid, _records, _runs, _prov) in ANALYSES.items():
    _sfx = f"_{_study}" if _study else ""

    rule:
        name:
            f"gather{_sfx}"
        localrule: True
        input:
            _records,
        output:
            f"{_dir}/heights.nc",
        params:
            grid=_grid,
            runs_dir=_runs,
            provenance=_prov,
        log:
            f"{RESULTS}/logs/gather{_sfx}/gather{_sfx}.log",
        benchmark:
            f"{RESULTS}/benchmarks/gather{_sfx}/gather{_sfx}.tsv"
        threads: 1
        resources:
            mem_mb=1000,
            runtime=10,
        message:
            "gather {params.runs_dir} into heights.nc"
        shell:
            "elastogranular gather --grid-json '{params.grid}' --runs-dir {params.runs_dir} "
            "--config-json '{params.provenance}' --out {output} > {log} 2>&1"

    rule:
        name:
            f"fit{_sfx}"
        localrule: True
        input:
            f"{_dir}/heights.nc",
        output:
            f"{_dir}/critical_spacing.nc",
        params:
            gamma=config["fit"]["gamma"],
            min_points=config["fit"]["min_points"],
            n_boot=config["fit"]["n_boot"],
        log:
            f"{RESULTS}/logs/fit{_sfx}/fit{_sfx}.log",
        benchmark:
            f"{RESULTS}/benchmarks/fit{_sfx}/fit{_sfx}.tsv"
        threads: 1
        resources:
            mem_mb=1000,
            runtime=10,
        message:
            "fit S_c of {input} (Appendix A, gamma = {params.gamma}) and evaluate the theory"
        shell:
            "elastogranular fit --heights {input} --out {output} --gamma {params.gamma} "
            "--min-points {params.min_points} --n-boot {params.n_boot} > {log} 2>&1"
