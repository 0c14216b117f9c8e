"""Where benchmark figures are written: results/benchmarks/<name>.json."""

import json
from pathlib import Path


def write(name: str, rows: list[dict]) -> Path:
    out = Path("results/benchmarks") / f"{name}.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(rows, indent=2))
    return out
