#!/usr/bin/env python3
"""Checks that a report's "reproduce" lines regenerate the trial they name (issue #22).

Usage: report_reproduce.py WSAN REPORT_DIR WORK_DIR [--perturb-rc]. For the figures whose line names "trial 0" (fig7.3,
fig7.5), runs the line's commands in WORK_DIR (with WSAN for `wsan`) and compares every mission's R1 with
the trial-0 row of data/<figure>_trials.csv at the point the line names (the first point). A mission the
report left out of the means (NaN: it did not arrive) must not arrive here either. --perturb-rc makes the
line's --rc 2 % larger first (the report once printed r_c = 48.9 for σ = 6, which needs 47.87): the check
must then fail, which the test suite asserts, so it is shown to catch an inexact line.
"""
import csv
import json
import math
import pathlib
import re
import shlex
import subprocess
import sys

wsan, report, work = sys.argv[1], pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
perturb_rc = "--perturb-rc" in sys.argv[4:]
work.mkdir(parents=True, exist_ok=True)
# figure -> the trials column of each navigate command in its line, in order
columns = {"fig7_3": ["R1_distributed", "R1_centralized"], "fig7_5": ["R1_three", "R1_one", "R1_beacon_early"]}
bad = 0
for stem, cols in columns.items():
    line = json.loads((report / "data" / f"{stem}.json").read_text())["reproduce"]
    m = re.match(r"trial 0 at [^:]*: (.*)", line)
    if not m:
        sys.exit(f"{stem}: the reproduce line names no trial: {line}")
    rows = list(csv.DictReader(open(report / "data" / f"{stem}_trials.csv")))
    row = next(r for r in rows if r["point"] == "0" and r["seed"] == rows[0]["seed"])
    navigations = 0
    for cmd in m.group(1).split(" && "):
        if perturb_rc:
            cmd = re.sub(r"--rc (\S+)", lambda g: "--rc %.17g" % (1.02 * float(g.group(1))), cmd)
        argv = shlex.split(cmd)
        assert argv[0] == "wsan", cmd
        r = subprocess.run([wsan, *argv[1:]], cwd=work, capture_output=True, text=True, timeout=600)
        if argv[1] != "navigate":
            if r.returncode != 0:
                print(f"FAIL {stem}: {cmd}: exit {r.returncode}: {r.stderr.strip()}")
                bad += 1
            continue
        out = dict(l.split("=", 1) for l in r.stdout.splitlines() if "=" in l)
        want = float(row[cols[navigations]])
        got = float(out.get("R1", "nan")) if out.get("reached") == "true" or out.get("reached") == "1" else float("nan")
        ok = (math.isnan(want) and (math.isnan(got) or out.get("start_level") == "0")) or (not math.isnan(want) and abs(got - want) <= 1e-5 * abs(want))
        print(f"{'ok  ' if ok else 'FAIL'} {stem} {cols[navigations]}: report {want}, command {got} ({cmd})")
        bad += not ok
        navigations += 1
    if navigations != len(cols):
        print(f"FAIL {stem}: {navigations} navigate commands, expected {len(cols)}")
        bad += 1
sys.exit(1 if bad else 0)
