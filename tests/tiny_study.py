"""The tiny real study the workflow tests read: made once, reused where it exists.

    python tests/tiny_study.py DIR     (runs it into DIR, as the tests' fixture does)

CI runs it once in the study environment and points the tests at it with
EG_TINY_STUDY=DIR; the fixture then copies DIR (mtimes and Snakemake's metadata kept, so
the copy is as complete as the original) instead of running it again. Without the
variable the fixture runs it. No pytest here: the study environment has none.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
SNAKEMAKE = [sys.executable, "-m", "snakemake"]
DONE = ".tiny_study_complete"  # written last: a half-made study is never reused


def smk(workdir: Path, *args, check=True):
    cmd = SNAKEMAKE + ["-s", str(ROOT / "Snakefile"), *args]
    # the rules call elastogranular: the one installed beside this Python, venv active or not
    env = {**os.environ, "PATH": f"{Path(sys.executable).parent}{os.pathsep}"
                                 f"{os.environ.get('PATH', '')}"}
    proc = subprocess.run(cmd, capture_output=True, text=True, cwd=workdir, env=env)
    if check and proc.returncode != 0:
        raise AssertionError(f"snakemake failed:\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}")
    return proc


def make_workdir(tmp: Path, edit=None) -> Path:
    shutil.copytree(ROOT / "config", tmp / "config")
    cfg = yaml.safe_load((tmp / "config/test.yaml").read_text())
    if edit:
        edit(cfg)
    (tmp / "study.yaml").write_text(yaml.safe_dump(cfg))
    return tmp


def run(wd: Path) -> Path:
    wd.mkdir(parents=True, exist_ok=True)
    make_workdir(wd)
    smk(wd, "--cores", "2", "--configfile", "study.yaml")
    (wd / DONE).write_text("complete\n")
    return wd


def reuse_or_run(tmp: Path) -> Path:
    """A copy of EG_TINY_STUDY's complete study, or the study run into ``tmp``."""
    made = os.environ.get("EG_TINY_STUDY")
    if made and (Path(made) / DONE).exists():
        wd = tmp / "study"
        shutil.copytree(made, wd, symlinks=True)
        return wd
    if made:
        raise RuntimeError(f"EG_TINY_STUDY={made} holds no complete tiny study ({DONE} "
                           "missing): run python tests/tiny_study.py DIR first")
    return run(tmp / "study")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    print(f"tiny study complete in {run(Path(sys.argv[1]).resolve())}")
