"""What S_c's accuracy costs: paired variants of the numerics and the protocol on the same
pours, refined like the main study (accuracy.py plans, scores and tabulates them)."""

from . import PRESET, Figure, Kind, block_schema, integer, number


def plan(cfg: dict, name: str, block: dict) -> list[dict]:
    from .. import accuracy  # it plans with study.planned_run

    return accuracy.plan_accuracy(cfg, block)


CAPTION_ACCURACY_COST = """\
What S_c's accuracy costs. One panel per (mu, B) line
({{ snakemake.config["accuracy_cost"]["lines"] | length }} lines, paper geometry, seeds
{{ snakemake.config["accuracy_cost"]["seeds"] | join(", ") }}). Each colour is one variant
of the numerics (the `{{ snakemake.config["accuracy_cost"]["base"] }}` base, the references,
presets and knobs moved alone): its S_c error at 90 % against the core-hours of an S_c
from n seeds. Dashed: the bias (upper end of the total S_c error against the paper's
numerics and protocol; seeds do not shrink it); dotted: the sampling error
1.645 sd/sqrt(n); solid: their sum. Grey lines: the targets
0.05, 0.1 and 0.2 d.
Variants whose bias is only bounded, or not yet measured, are left out.
"""

_SEEDS = {"type": "array", "minItems": 1, "items": {"type": "integer", "minimum": 0}}
_INDICES = {"type": "array", "minItems": 1, "items": {"type": "integer", "minimum": 0}}

SCHEMA = block_schema(
    "what S_c's accuracy costs: every variant's S_c on (mu, B) lines, paired on shared "
    "pours, against a numerics and a protocol reference",
    ["lines", "seeds", "refine", "base", "reference", "protocol_reference"],
    {"lines": {"type": "array", "minItems": 1,
               "description": "the (mu, B) lines and the base's start grid S_i [d]",
               "items": {"type": "object", "additionalProperties": False,
                         "required": ["mu", "B", "S_i"],
                         "properties": {"mu": number("sliding friction [1]", 0, 2),
                                        "B": number("bending coefficient [J]"),
                                        "S_i": {"type": "array", "minItems": 2,
                                                "items": number(None, exclusive=True),
                                                "description": "start grid [d]"}}}},
     "seeds": {**_SEEDS, "description": "packing seeds of every variant [1]"},
     "refine": {"type": "object", "additionalProperties": False,
                "required": ["tolerance", "max_rounds"],
                "properties": {
                    "tolerance": number("bracket width at which a chain ends [d]", 0.01, 10),
                    "max_rounds": integer("rounds per chain after its first runs"),
                    "max_rounds_started": integer("rounds of a chain started from another "
                                                  "variant's bracket")}},
     "min_S_i": number("a chain stepping down stops at this spacing [d]", hi=None,
                       exclusive=True),
     "base": {**PRESET, "description": "the preset under test"},
     "reference": {
         "type": "object", "additionalProperties": False, "required": ["preset"],
         "properties": {
             "preset": PRESET,
             "numerics": {"type": "object",
                          "description": "numerics keys moved (keys of numerics:; "
                          "protocol keys too, e.g. the base's lift)"},
             "seeds": _SEEDS,
             "name": {"type": "string", "pattern": "^[A-Za-z0-9_.+-]+$",
                      "description": "its variant id (default: preset+moved keys)"},
             "lines": {**_INDICES, "description": "the lines it runs on (indices into lines; "
                       "default: all)"}},
         "description": "the numerics reference (part a)"},
     "protocol_reference": {"type": "object", "description": "the base with these protocol "
                            "keys moved: the protocol reference (part b); optional lines "
                            "(indices into lines) and seeds restrict where it runs"},
     "presets": {"type": "array", "items": PRESET, "description": "other presets (part a)"},
     "knobs": {"type": ["object", "null"],
               "description": "numerics or protocol key -> values; each value is one "
               "variant ([] = none; "
               "configs merge key by key)",
               "additionalProperties": {"type": "array", "minItems": 0,
                                        "items": {"type": ["number", "boolean"]}}},
     "full_reference": {
         "type": ["object", "null"], "additionalProperties": False,
         "required": ["preset", "mu", "B", "seeds"],
         "description": "paper numerics and protocol at the numerics reference's brackets "
         "(null = none)",
         "properties": {"preset": PRESET, "mu": number(None, 0, 2), "B": number(None),
                        "seeds": _SEEDS, "max_rounds": integer(None)}},
     "scene": {"type": "object", "description": "physical overrides for this study only [SI]"},
     "timeout_s": number("wall-time limit per run [s]", hi=None, exclusive=True)})


KIND = Kind(
    name="accuracy_cost", scene="column", collect="accuracy", prefix="accuracy_cost/",
    block="top", order=90, outputs=("accuracy_cost.nc", "accuracy_cost_table.md"),
    figures={"accuracy_cost": Figure({"data": "accuracy_cost.nc"}, CAPTION_ACCURACY_COST)},
    schema=SCHEMA, plan=plan,
    titles={"accuracy_cost.nc": "elastogranular what S_c's accuracy costs: paired variants"},
)
