"""snakemake --lint, failing on every lint but one: 'Specify a conda environment or
container for each rule'. Conda is not reachable on the machines this workflow is built
for; its software is pinned by requirements/*.lock instead (see README)."""

import re
import subprocess
import sys

ALLOWED = {"Specify a conda environment or container for each rule."}

proc = subprocess.run([sys.executable, "-m", "snakemake", "--lint"], capture_output=True,
                      text=True)
text = proc.stdout + proc.stderr
found = re.findall(r"^\s+\* (.+?):?$", text, flags=re.M)
titles = [t.rstrip(":") for t in found]
bad = [t for t in titles if t not in ALLOWED]
if proc.returncode not in (0, 1) or "Lints for" not in text and proc.returncode:
    print(text)
    sys.exit(f"snakemake --lint failed to run (exit {proc.returncode})")
for t in sorted(set(bad)):
    print(f"lint: {t}")
if bad:
    print(text)
    sys.exit(f"snakemake --lint: {len(bad)} lints beyond the allowed one")
print(f"snakemake --lint: {len(titles)} lints, all '{next(iter(ALLOWED))}'")
