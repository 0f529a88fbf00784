#!/usr/bin/env python3
"""Checks that a report's "reproduce" lines regenerate the trial they name (issue #22).

Usage: report_reproduce.py WSAN REPORT_DIR WORK_DIR [--perturb-rc]. For the figures whose line names a
trial 0 (fig7.3, fig7.4, fig7.5, fig7.6), runs the line's commands in WORK_DIR (with WSAN for `wsan`) and
compares what each mission prints with that trial's row of data/<figure>_trials.csv (R1 or R2; for
fig7.6 whether it failed). A mission the report left out of the means (NaN: it did not arrive) must not
arrive here either. --perturb-rc makes the line's --rc 2 % larger first (the report once printed
r_c = 48.9 for σ = 6, which needs 47.87): the check must then fail, which the test suite asserts, so it is
shown to catch an inexact line.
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


def first_seed_row(rows, pick):
    seed = min(int(r["seed"]) for r in rows if r.get("seed"))
    return next(r for r in rows if r.get("seed") == str(seed) and pick(r))


# figure -> (which trial row the line names, the column each navigate command is compared with, what is compared)
figures = {
    "fig7_3": (lambda r: r["point"] == "0", ["R1_distributed", "R1_centralized"], "R1"),
    "fig7_5": (lambda r: r["point"] == "0", ["R1_three", "R1_one", "R1_beacon_early"], "R1"),
    "fig7_4": (lambda r: r.get("listeners") == "16", ["R2"], "R2"),
    "fig7_6": (lambda r: r.get("sigma") and float(r["sigma"]) == min(float(x["sigma"]) for x in rows if x.get("sigma")) and
               float(r["dead_fraction"]) == max(float(x["dead_fraction"]) for x in rows if x.get("dead_fraction")), ["failed_three", "failed_one"], "failed"),
}
bad = 0
for stem, (pick, cols, what) in figures.items():
    line = json.loads((report / "data" / f"{stem}.json").read_text())["reproduce"]
    m = re.match(r"trial 0 at [^:]*: (.*)", line)
    if not m:
        sys.exit(f"{stem}: the reproduce line names no trial: {line}")
    rows = list(csv.DictReader(open(report / "data" / f"{stem}_trials.csv")))
    row = first_seed_row(rows, pick)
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
        arrived = out.get("reached") in ("true", "1")
        want = float(row[cols[navigations]])
        if what == "failed":
            got = 0.0 if arrived else 1.0
            ok = got == want
        else:
            got = float(out.get(what, "nan")) if arrived and out.get("start_level") != "0" else float("nan")
            ok = (math.isnan(want) and math.isnan(got)) or (not math.isnan(want) and abs(got - want) <= 1e-5 * abs(want))
        print(f"{'ok  ' if ok else 'FAIL'} {stem} {cols[navigations]}: report {want}, command {got} ({cmd})")
        bad += not ok
        navigations += 1
    if navigations != len(cols):
        print(f"FAIL {stem}: {navigations} navigate commands, expected {len(cols)}")
        bad += 1
sys.exit(1 if bad else 0)
