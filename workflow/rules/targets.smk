# Targets: one per study (its outputs and figures, eg_kinds.STUDIES), `scenes` for every
# side study, and the default target (Snakefile's all: the main study).

for _study in STUDIES:
    if _study == "main":
        continue

    rule:
        name:
            _study
        input:
            study_target(_study),
        localrule: True
        message:
            f"the {_study} study is complete"


_side = [s for s in STUDIES if s not in ("main", "accuracy_cost")]
if _side:

    rule scenes:
        input:
            [f for s in _side for f in study_target(s)],
        localrule: True
        message:
            "every side study is complete"
