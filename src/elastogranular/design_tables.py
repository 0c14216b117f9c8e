"""The design benchmarks' tables for docs/s_c_reading.md: coverage of the interval, the
staircase design in two stages, and the design replay on the committed lines."""

from __future__ import annotations


def coverage_table(rows: list[dict]) -> str:
    fixed = [r for r in rows if "seeds" in r]
    seq = [r for r in rows if "rule" in r]
    r0 = fixed[0]
    out = [f"Synthetic studies: switch points N({r0['mean_d']:g}, {r0['sd_d']:g}) d, bracketed "
           f"by the {r0['design']} design; {r0['studies']} studies a row for the MLE, "
           f"{r0['bootstrap_studies']} for the bootstrap (`python benchmarks/coverage.py`, "
           "`results/benchmarks/coverage.json`). Target: 87–93 %.", "",
           "| seeds | MLE, t-calibrated: covers | its median half-width (d) | percentile "
           "bootstrap: covers | its median half-width (d) |", "|---|---|---|---|---|"]
    for r in fixed:
        out.append(f"| {r['seeds']} | {100 * r['mle_coverage']:.1f} % | "
                   f"{r['mle_half_width']:.3f} | {100 * r['bootstrap_coverage']:.1f} % | "
                   f"{r['bootstrap_half_width']:.3f} |")
    for r in seq:
        out += ["", f"Optional stopping — {r['rule']}: covers {100 * r['coverage']:.1f} % "
                f"({r['studies']} studies; median {r['seeds_median']:g} seeds, at most "
                f"{r['seeds_max']})."]
    return "\n".join(out) + "\n"


def replay_table(rows: list[dict]) -> str:
    t = rows[0]["target_half_width_d"]
    out = [f"Columns and CPU for a median MLE half-width of at most {t:g} d, per committed "
           "line (`python benchmarks/design_replay.py`, `results/benchmarks/"
           "design_replay.json`). Seeds is the smallest count whose median half-width "
           "meets the target; the designs placed around a pilot are two-stage, as "
           "`refine.design: staircase` runs them (3 pilot seeds on today's default design, "
           "their columns counted). Each seed's columns are noise-free (stand below its "
           "switch point, collapse above), so the packings' spread is the only noise: a "
           "misread column costs a coarse design more than a fine one, and where the step "
           "is coarse against the spread (0.25 d against 0.11 d) the interval covers less.",
           "",
           "| line | switch points N(m, s) (d) | design | columns a seed (pilot included) "
           "| seeds | columns | core-h | covers |", "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        if r.get("seeds"):
            tail = (f"{r['seeds']} | {r['columns']:.0f} | {r['cpu_s'] / 3600:.2f} | "
                    f"{100 * r['coverage']:.0f} % |")
        else:
            tail = "more than 80 | – | – | – |"
        out.append(f"| {r['line']} | {r['switch_mean_d']:.2f}, {r['switch_sd_d']:.2f} | "
                   f"{r['design']} | {r['columns_per_seed']:.1f} | {tail}")
    return "\n".join(out) + "\n"


def staircase_table(rows: list[dict]) -> str:
    """benchmarks/staircase_coverage.py: the staircase run in two stages, per step."""
    r0 = rows[0]
    out = [f"Two-stage synthetic studies, as `refine.design: staircase` runs them: "
           f"{r0['pilot_seeds']} pilot seeds on the default design, the others stepping "
           "from the pilot's censored-MLE S_c by the step (doubling while censored) and "
           f"bisected to it; {r0['studies']} studies a row (`python "
           "benchmarks/staircase_coverage.py`, `results/benchmarks/staircase_coverage.json`). "
           "Target: 87–93 %.", "",
           "| step (d) | switch points N(m, s) (d) | seeds | covers | median half-width (d) "
           "| columns a study |", "|---|---|---|---|---|---|"]
    for r in rows:
        out.append(f"| {r['step_d']:g} | {r['mean_d']:g}, {r['sd_d']:g} | {r['seeds']} | "
                   f"{100 * r['coverage']:.1f} % | {r['half_width']:.3f} | "
                   f"{r['columns']:.1f} |")
    return "\n".join(out) + "\n"
