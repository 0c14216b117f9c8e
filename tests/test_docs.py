"""Every result file README.md, results/README.md and docs/ cite exists in git, so each
quoted number can be checked without a rerun."""

import re
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
# files a user's own run writes, named as outputs rather than cited as results
OUTPUTS = {"record.nc": "every run's record", "report.html": "snakemake --report",
           "lift_animation.gif": "the animation target", "critical_spacing_v2.nc":
           "a benchmark's output, named by its user", "traj.dump": "a run's dump",
           "state_point.json": "every run folder's state point"}
TOKEN = re.compile(r"`([\w./-]+\.(?:nc|png|json|gif))`")


def _tracked() -> list[str]:
    # CI and the README's test command run in a clone: git knows what is committed
    out = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True,
                         check=True).stdout
    return out.split()


def _cited(text: str) -> set[str]:
    return {t for t in TOKEN.findall(text) if "*" not in t}


def test_every_cited_result_file_is_in_git():
    files = _tracked()
    docs = [ROOT / "README.md", ROOT / "results" / "README.md",
            *sorted((ROOT / "docs").glob("*.md"))]
    missing = []
    for doc in docs:
        for t in sorted(_cited(doc.read_text())):
            name = t.split("/")[-1]
            if name in OUTPUTS or t.startswith(("DIR/", "OUT/", "runs/")):
                continue
            rel = t.lstrip("./")
            if not any(f == rel or f.endswith("/" + rel) for f in files):
                missing.append(f"{doc.relative_to(ROOT)}: {t}")
    assert not missing, "cited but not in git:\n" + "\n".join(missing)


def test_the_check_sees_a_missing_file():
    assert _cited("see `results/nowhere.nc` and `a.png`") == {"results/nowhere.nc", "a.png"}


def test_every_generated_block_of_the_docs_is_what_its_files_give():
    """docs/ holds, between each block's markers, what docs_blocks.blocks writes from the
    committed files (rewrite them with `elastogranular docs`)."""
    from elastogranular import docs_blocks

    for page, text in docs_blocks.render(ROOT).items():
        assert (ROOT / "docs" / page).read_text() == text, f"docs/{page} is stale"


def test_the_docs_check_sees_a_stale_block(tmp_path):
    import shutil
    import sys

    for d in ("docs", "results", "config"):
        shutil.copytree(ROOT / d, tmp_path / d)
    page = tmp_path / "docs/critical_spacing.md"
    page.write_text(page.read_text().replace("(3 seeds): by escape", "(4 seeds): by escape", 1))
    cmd = [sys.executable, "-m", "elastogranular.cli", "docs", "--root", str(tmp_path)]
    proc = subprocess.run([*cmd, "--check"], capture_output=True, text=True)
    assert proc.returncode == 1 and "critical_spacing.md" in proc.stdout
    subprocess.run(cmd, check=True, capture_output=True)
    assert page.read_text() == (ROOT / "docs/critical_spacing.md").read_text()
