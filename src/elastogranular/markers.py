"""Generated tables between a markdown file's markers (``<!-- name:start ... -->`` and
``<!-- name:end -->``): what ``elastogranular splice`` puts into the docs."""

from __future__ import annotations

MARK = "accuracy-cost-table"


def splice(text: str, table: str, mark: str = MARK) -> str:
    """Replace what lies between the start and end markers of ``mark`` in ``text``."""
    start, end = f"<!-- {mark}:start", f"<!-- {mark}:end -->"
    a, b = text.find(start), text.find(end)
    if a < 0 or b < a:
        raise ValueError(f"markers '{start} ... -->' and '{end}' not found in order")
    a = text.index("-->", a) + 3
    return text[:a] + "\n" + table + text[b:]
