#!/usr/bin/env python3
"""Generates docs/cli-reference.md from the binary's own --help, so the reference cannot drift.

Usage: cli_reference.py WSAN OUT.md          writes the reference
       cli_reference.py WSAN OUT.md --check  exits 1 (printing a diff) when OUT.md differs from what
                                             the binary prints now; the test suite runs this.
Every command and subcommand is found by reading the "Subcommands:" section of its parent's help; the
program is run as "wsan" (argv[0]), so the text does not depend on where it was built.
"""
import difflib
import pathlib
import re
import subprocess
import sys

wsan, out = sys.argv[1], pathlib.Path(sys.argv[2])
check = "--check" in sys.argv[3:]


def help_of(path):
    r = subprocess.run(["bash", "-c", 'exec -a wsan "$0" "$@"', wsan, *path, "--help"], capture_output=True, text=True, timeout=60)
    if r.returncode != 0:
        sys.exit(f"cli_reference: wsan {' '.join(path)} --help exited {r.returncode}: {r.stderr.strip()}")
    return r.stdout.rstrip("\n")


def subcommands(text):
    m = re.search(r"^Subcommands:\n((?:  \S.*\n?)+)", text + "\n", flags=re.M)
    return [line.split()[0] for line in m.group(1).splitlines()] if m else []


parts = ["# Command-line reference", "",
         "Generated from `wsan … --help` by `tests/cli_reference.py build/bin/wsan docs/cli-reference.md`; the test",
         "suite fails when this page and the binary differ (`ctest -R cli_reference`). The guide is",
         "[cli.md](cli.md).", ""]
toc, body = [], []


def visit(path):
    text = help_of(path)
    name = " ".join(["wsan", *path])
    anchor = re.sub(r"[^\w\- ]", "", name.lower()).replace(" ", "-")
    toc.append(f"{'  ' * max(0, len(path) - 1)}- [`{name}`](#{anchor})")
    body.extend([f"## {name}", "", "```text", text, "```", ""])
    for s in subcommands(text):
        visit([*path, s])


visit([])
text = "\n".join(parts + toc + [""] + body).rstrip("\n") + "\n"
if check:
    old = out.read_text(encoding="utf-8") if out.exists() else ""
    if old != text:
        sys.stdout.writelines(difflib.unified_diff(old.splitlines(True), text.splitlines(True), str(out), "wsan --help now"))
        sys.exit(f"cli_reference: {out} is out of date; regenerate it with tests/cli_reference.py {wsan} {out}")
    print(f"cli_reference: {out} matches the binary ({len(toc)} commands)")
else:
    tmp = out.with_suffix(".md.tmp")
    tmp.write_text(text, encoding="utf-8")
    tmp.replace(out)
    print(f"cli_reference: wrote {out} ({len(toc)} commands)")
