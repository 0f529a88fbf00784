#!/usr/bin/env python3
"""Runs the README's command-line quick start, line by line, as a newcomer would type it.

Usage: readme_cli.py README.md WSAN WORK_DIR. Takes the first ```sh block after the heading
"## Quick start: the command line", replaces `build/bin/wsan` by WSAN and `scenarios/` by the source
tree's, and runs each line with bash in WORK_DIR (fresh). Every line must exit 0; the files a line names
after --out or --trace must then exist and be non-empty.
"""
import pathlib
import re
import shutil
import subprocess
import sys

readme, wsan, work = pathlib.Path(sys.argv[1]).resolve(), sys.argv[2], pathlib.Path(sys.argv[3])
text = readme.read_text(encoding="utf-8")
m = re.search(r"^## Quick start: the command line\n.*?^```sh\n(.*?)^```", text, flags=re.S | re.M)
if not m:
    sys.exit(f"{readme}: no ```sh block under '## Quick start: the command line'")
shutil.rmtree(work, ignore_errors=True)
work.mkdir(parents=True)
failed = 0
lines = [l.split("  #")[0].strip() for l in m.group(1).splitlines() if l.strip()]
for line in lines:
    cmd = line.replace("build/bin/wsan", wsan).replace(" scenarios/", f" {readme.parent}/scenarios/")
    r = subprocess.run(["bash", "-c", cmd], cwd=work, capture_output=True, text=True, timeout=600)
    outs = re.findall(r"--(?:out|trace) (\S+)", line)
    missing = [o for o in outs if not (work / o).exists() or ((work / o).is_file() and (work / o).stat().st_size == 0)]
    ok = r.returncode == 0 and not missing
    print(f"{'ok  ' if ok else 'FAIL'} {line}" + ("" if ok else f"\n  exit {r.returncode}; missing {missing}\n  {r.stderr.strip()[-800:]}"))
    failed += not ok
print(f"readme_cli: {len(lines) - failed} of {len(lines)} lines passed")
sys.exit(1 if failed or not lines else 0)
