"""The docs' findings on lift protocols and the fate-decided stop, from what
benchmarks/lift_protocols.py writes (results/benchmarks/lift_protocols*.json). Pure
functions of those dicts (docs_blocks.py says which block of which page each writes)."""

from __future__ import annotations

import numpy as np


def _f(v, fmt: str) -> str:
    return "–" if v is None else format(v, fmt)


def _finite(v):
    return v if v == v else None


def _interval(m, iv) -> str:
    if m is None:
        return "–"
    lo, hi = iv
    return f"{m:+.3f} [{lo:+.3f}, {hi:+.3f}]" if lo == lo else f"{m:+.3f}"


def _on(s: dict) -> str:
    """Which machine a median's runs were made on, where the report names machines."""
    return f" ({s['cpu_machine']})" if s.get("cpu_machine") else ""


def protocol_summary(b: dict) -> str:
    """Each protocol against the reference on the same columns: outcomes that agree, the
    mean paired differences (90 % t-intervals over columns) and the CPU a column."""
    ref = b["reference"]
    out = [f"| protocol | settings | columns | same outcome as {ref}: by height, by escape | "
           "ΔH_f/H_i | Δ kept | CPU-s a column (median, one machine) | CPU ÷ 0.2 m/s lift's |",
           "|" + "---|" * 8]
    for s in b["summary"]:
        if s["protocol"] == ref:
            continue
        n = s["paired_with_reference"]
        sets = ", ".join(f"{k} {v:g}" if not isinstance(v, bool) else k
                         for k, v in s["settings"].items())
        out.append(f"| `{s['protocol']}` | {sets} | {s['columns']} | "
                   f"{s['same_outcome_by_height']}/{n}, {s['same_outcome_by_escape']}/{n} | "
                   f"{_interval(s['mean_dH_f_over_H_i'], s['dH_f_over_H_i_interval'])} | "
                   f"{_interval(s['mean_dkept'], s['dkept_interval'])} | "
                   f"{_f(s['cpu_s_median'], '.0f')}{_on(s)} | "
                   f"{_f(s['cpu_ratio_to_lift0.2'], '.2f')}× |")
    ref_row = next(s for s in b["summary"] if s["protocol"] == ref)
    out.append(f"\n{ref} itself: {ref_row['columns']} columns, median "
               f"{_f(ref_row['cpu_s_median'], '.0f')} CPU-s a column{_on(ref_row)} "
               f"({_f(ref_row['cpu_ratio_to_lift0.2'], '.2f')}× the 0.2 m/s lift's). Outcomes "
               f"by height at γ = {b['gamma']:g} and by escape at keep = {b['keep']:g}; the "
               "intervals are over columns, several of which share a seed's pour, so read "
               "them as descriptive.")
    return "\n".join(out) + "\n"


def s_c_text(e: dict | None, sign: str = "") -> str:
    """An S_c (``sign`` "+": a difference) with its interval, or the bound the data give."""
    if not e:
        return "–"
    fmt = f"{sign}.2f"
    if e["S_c"] == e["S_c"]:  # not NaN
        iv = (f" [{e['lo']:{fmt}}, {e['hi']:{fmt}}]" if e["lo"] == e["lo"]
              else " (no interval)")
        return f"{e['S_c']:{fmt}}{iv}"
    return f"{e['bound']} {e['bound_value']:{fmt}}" if e["bound"] else "no bound"


def s_c_table(benches: list[tuple[str, dict]]) -> str:
    """S_c of each protocol by both criteria, and its difference from the reference paired
    on the pours (protocol_scores.s_c_by_protocol rows): (line's title, benchmark file)
    pairs."""
    out = ["| line | criterion | protocol | S_c / d | S_c − S_c(ref) / d, paired | columns | "
           "CPU ÷ 0.2 m/s lift's |", "|" + "---|" * 7]
    for title, b in benches:
        ratio = {s["protocol"]: s["cpu_ratio_to_lift0.2"] for s in b["summary"]}
        ref = b["reference"]
        for r in b["s_c"]:
            d = r.get("dS_c")
            crit = (f"height, γ = {r['threshold']:g}" if r["criterion"] == "height"
                    else f"escape, keep = {r['threshold']:g}")
            name = f"`{r['protocol']}`" + (" (ref)" if r["protocol"] == ref else "")
            out.append(f"| {title} | {crit} | {name} | {s_c_text(r)} | "
                       f"{'–' if r['protocol'] == ref else s_c_text(d, '+')} | {r['columns']} | "
                       f"{_f(ratio.get(r['protocol']), '.2f')}× |")
    lev = benches[0][1].get("level", 0.9) if benches else 0.9
    out.append(f"\nS_c: the censored normal MLE over each seed's bracket, its "
               f"{100 * lev:g} % profile-likelihood interval t-calibrated "
               "(switch_mle.py), or the one-sided bound the data give where the interval "
               "leaves the sampled spacings. The paired difference reads each seed's "
               "difference bracket on its own pour; where two protocols agree on every "
               "column of a seed that bracket is ± its width, so the point value inside a "
               "flat likelihood means little and the interval is what the runs say. The "
               "single reading's interval is checked for coverage by simulation "
               "(s_c_reading.md), the paired difference's in the table below.")
    return "\n".join(out) + "\n"


def protocol_columns(b: dict) -> str:
    """Every column: H_f/H_i | kept under each protocol, on the same pour."""
    protos = [s["protocol"] for s in b["summary"]]
    out = ["| μ | S_i [d] | seed | " + " | ".join(f"`{p}`" for p in protos) + " |",
           "|" + "---|" * (3 + len(protos))]
    for r in b["columns"]:
        cells = []
        for p in protos:
            x = r.get(p)
            cells.append("–" if not x or x["status"] != "ok"
                         else f"{x['H_f_over_H_i']:.3f} \\| {x['kept']:.3f}")
        out.append(f"| {r['mu']:g} | {r['S_i']:g} | {r['seed']} | " + " | ".join(cells) + " |")
    return "\n".join(out) + "\n"


def fate_summary(b: dict) -> str:
    """The fate-decided stop against the same protocol without it, on the same columns:
    outcomes that agree and the steps it saves on the columns that collapsed."""
    ref = b["reference"]
    out = [f"| protocol | columns | collapsed without the stop | same outcome as `{ref}`: by "
           "height, by escape | steps saved on the collapsed |", "|" + "---|" * 5]
    for s in b["summary"]:
        if s["protocol"] == ref:
            continue
        n = s["paired_with_reference"]
        saved = s["steps_saved_on_collapsed"]
        out.append(f"| `{s['protocol']}` | {s['columns']} | {s['collapsed_by_reference']} | "
                   f"{s['same_outcome_by_height']}/{n}, {s['same_outcome_by_escape']}/{n} | "
                   f"{_f(saved and 100 * saved, '.0f')} % |")
    return "\n".join(out) + "\n"


def profile_table(b: dict) -> str:
    """benchmarks/column_profile.py: one column's loop time by phase and LAMMPS section
    under each variant, beside the base's."""
    rows = b["rows"]
    base = rows[0]
    phases = list(dict.fromkeys(k for r in rows for k in r["phases"]))
    secs = [s for s in base["sections"] if base["sections"][s] / base["loop_s"] >= 0.005]
    out = ["| variant | CPU-s | loop s (÷ base) | H_f/H_i | " + " | ".join(phases) + " [s] | "
           + " | ".join(secs) + " [% of loop] |", "|" + "---|" * (4 + len(phases) + len(secs))]
    for r in rows:
        out.append(f"| {r['variant']} | {r['cpu_s']:.1f} | {r['loop_s']:.1f} "
                   f"({r['loop_s'] / base['loop_s']:.2f}) | {r['H_f_over_H_i']:.4f} | "
                   + " | ".join(f"{r['phases'].get(p, 0.0):.1f}" for p in phases) + " | "
                   + " | ".join(f"{100 * r['sections'][s] / r['loop_s']:.0f}" for s in secs)
                   + " |")
    return "\n".join(out) + "\n"


def protocol_cost_estimate(default_core_h: float, paper_core_h: float, b: dict,
                           protocols: tuple[str, ...] = ("qs1", "authors"),
                           others: list[tuple[str, dict]] = ()) -> str:
    """What the default study (its heights.nc's CPU) and the paper study (paper_cost.py's
    estimate) would cost under each protocol, at the CPU ratio to the 0.2 m/s lift the
    benchmark measured on its columns: an extrapolation from one line, said as one.
    ``others``: (title, report) of further lines, whose ratios are listed beside it."""
    by = {s["protocol"]: s for s in b["summary"]}
    out = []
    for pr in protocols:
        s = by.get(pr)
        if not s or s.get("cpu_ratio_to_lift0.2") is None:
            continue
        r = s["cpu_ratio_to_lift0.2"]
        n = s.get("cpu_paired_with_lift0.2")
        cols = f" ({n} columns paired with a 0.2 m/s lift on one machine)" if n else ""
        out.append(f"- `{pr}`: {r:.2f}× the 0.2 m/s lift's CPU{cols}: the default study's "
                   f"{default_core_h:.2f} core-hours would be about {r * default_core_h:.1f}, "
                   f"the paper study's estimated {paper_core_h:.0f} about "
                   f"{r * paper_core_h:.0f}.")
    out.append("\nThese scale one line's ratio (μ = 0.3, the default regime) to every line, "
               "pours included; on other regimes the ratio is to be measured.")
    for title, o in others:
        by_o = {s["protocol"]: s for s in o["summary"]}
        got = [f"`{pr}` {by_o[pr]['cpu_ratio_to_lift0.2']:.2f}× "
               f"({by_o[pr].get('cpu_paired_with_lift0.2')} columns paired)"
               for pr in protocols if (by_o.get(pr) or {}).get("cpu_ratio_to_lift0.2")]
        if got:
            out.append(f"Measured on {title}: " + ", ".join(got) + ".")
    return "\n".join(out) + "\n"


def paired_coverage_table(rows: list[dict]) -> str:
    """benchmarks/paired_coverage.py: per design and pour response, how often the paired
    difference's interval holds the true shift, and its median half-width, by seeds."""
    seeds = sorted({r["seeds"] for r in rows})
    r0 = rows[0]
    out = [f"Synthetic comparisons on shared pours (`python benchmarks/paired_coverage.py`, "
           f"`results/benchmarks/paired_coverage.json`): reference switch points "
           f"N({r0['mean_d']:g}, {r0['sd_d']:g}) d, the other protocol's the same plus the "
           f"shift and each pour's own response N(0, sd_shift); {r0['studies']} studies a "
           f"cell, {100 * r0['level']:.0f} % intervals. Each cell: coverage (median "
           "half-width, d); a study read as a bound counts as covering when the truth lies "
           "on its side.\n",
           "| design | sd_shift (d) | shift (d) | " + " | ".join(f"{n} seeds" for n in seeds)
           + " |", "|" + "---|" * (3 + len(seeds))]
    cells = {(r["design_name"], r["sd_shift_d"], r["shift_d"], r["seeds"]): r for r in rows}
    for key in dict.fromkeys((r["design_name"], r["sd_shift_d"], r["shift_d"]) for r in rows):
        out.append(f"| {key[0]} | {key[1]:g} | {key[2]:g} | " + " | ".join(
            f"{100 * c['coverage']:.1f} % ({_f(_finite(c['half_width']), '.3f')})"
            if (c := cells.get((*key, n))) else "–" for n in seeds) + " |")
    apart = [r["coverage"] for r in rows if r["sd_shift_d"] > 0 and r["seeds"] >= 5]
    alike = [r for r in rows if r["sd_shift_d"] == 0 and r["seeds"] >= 5]
    if apart and alike:
        floor = {d: min(r["half_width"] for r in alike if r["design_name"] == d)
                 for d in dict.fromkeys(r["design_name"] for r in alike)}
        lo = min(r["coverage"] for r in alike)
        out.append(f"\nWith 5 seeds or more, pours that respond apart (sd_shift > 0) are "
                   f"covered {100 * min(apart):.1f}–{100 * max(apart):.1f} % of the time; pours "
                   "that respond alike are covered " + ("every time" if lo == 1 else
                                            f"at least {100 * lo:.1f} % of the time")
                   + ", because then the interval is as wide as the brackets, however many "
                   "seeds: its smallest median half-width is " + ", ".join(
                       f"{v:.3f} d on {d}" for d, v in floor.items()) + ". How narrow a "
                   "protocol's paired shift can be read is set by the brackets' width.")
    return "\n".join(out) + "\n"


def study_budget(replay: list[dict], ratios: dict[str, dict[str, float]],
                 budget_core_h: float = 1.5, n_lines: int = 3,
                 design: str = "staircase from the pilot, 0.125 d steps") -> str:
    """What the default study's lines would cost under each protocol with the staircase
    design (benchmarks/design_replay.py's rows for the default study's lines): the core-
    hours for the replayed +-0.1 d, and the half-width an equal share of ``budget_core_h``
    buys, t_{n-1} s / sqrt(n) at the seeds it pays for (the replay's columns a seed, pilot
    included). ``ratios``: {line: {protocol: CPU / 0.2 m/s lift's}}, measured on that line
    (or on the nearest measured one, said)."""
    from scipy import stats

    share = budget_core_h / n_lines
    out = [f"| line | protocol | CPU ÷ 0.2 m/s (measured on) | core-h for ± 0.1 d (seeds) | "
           f"seeds in {share:.2f} core-h | half-width then (d) |", "|" + "---|" * 6]
    for r in replay:
        if not (r["line"].startswith("results mu") and r["design"].startswith(design)):
            continue
        mu = r["line"].split()[2]
        on, rs = ratios.get(mu, (None, {}))
        for pr, ratio in rs.items():
            per_seed = r["columns_per_seed"] * r["cpu_per_column_s"] * ratio / 3600
            n = int(np.floor(share / per_seed + 1e-9))  # a whole number of seeds
            half = (stats.t.ppf(0.95, n - 1) * r["switch_sd_d"] / np.sqrt(n) if n >= 2
                    else np.nan)
            out.append(f"| μ = {mu} | `{pr}` | {ratio:.2f}× (μ = {on}) | "
                       f"{r['cpu_s'] * ratio / 3600:.1f} ({r['seeds']}) | {n} | "
                       f"{_f(_finite(float(half)), '.2f')} |")
    out.append(f"\nCPU a column: the committed default study's records at 0.2 m/s "
               f"({replay[0]['cpu_per_column_s']:.0f} s a column on the loaded machine that "
               "ran it: an idle machine takes less, so read the core-hours as upper "
               "estimates), "
               "times the protocol's ratio measured side by side on the same pours. The "
               f"budget: {budget_core_h:g} core-hours (45 minutes on 2 cores) shared by the "
               f"{n_lines} lines; μ = 0.1, a bound in the default study, is not replayed. The "
               "half-width at a budget is the exact-data t-interval at the seeds it buys "
               "(on the replay's 0.125 d staircases the MLE half-width it reports is within "
               "0.005 d of that at the same seeds); "
               "fewer than 2 seeds give none.")
    return "\n".join(out) + "\n"
