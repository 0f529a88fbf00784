#!/usr/bin/env python3
"""Checks that every relative link in the project's Markdown resolves on a clone.

Usage: doc_links.py ROOT. Reads README.md and every *.md under docs/, proofs/, hw_adapter/, examples/,
baselines/, properties/, scripts/ and tests/ (not under a data/ folder: tests/data/doc_links_broken is
the fixture that shows this check fails); for each [text](target) outside code
blocks whose target is not a URL, checks that the file or folder exists relative to the Markdown file
(an #anchor is cut off; a bare #anchor must name a heading of the same file). Prints each broken link as
FILE:LINE: target and exits 1 if there is one.
"""
import pathlib
import re
import sys

root = pathlib.Path(sys.argv[1]).resolve()
files = [root / "README.md"]
for d in ("docs", "proofs", "hw_adapter", "examples", "baselines", "properties", "scripts", "tests"):
    files += sorted(p for p in (root / d).rglob("*.md") if "data" not in p.relative_to(root).parts)
link = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")


def anchors(text):
    out = set()
    for line in text.split("\n"):
        m = re.match(r"#+ (.*)", line)
        if m:
            a = re.sub(r"[^\w\- ]", "", m.group(1).strip().lower()).replace(" ", "-")
            out.add(a)
    return out


bad = checked = 0
for f in files:
    text = f.read_text(encoding="utf-8")
    fence = False
    for no, line in enumerate(text.split("\n"), 1):
        if line.startswith("```"):
            fence = not fence
            continue
        if fence:
            continue
        for target in link.findall(line):
            if re.match(r"[a-z]+:", target):  # http:, https:, mailto:
                continue
            checked += 1
            path, _, anchor = target.partition("#")
            if not path:
                if anchor not in anchors(text):
                    print(f"{f.relative_to(root)}:{no}: #{anchor} names no heading of this file")
                    bad += 1
                continue
            if path.startswith("/") or not (f.parent / path).exists():
                print(f"{f.relative_to(root)}:{no}: {target} does not exist")
                bad += 1
print(f"doc_links: {checked} links in {len(files)} files, {bad} broken")
sys.exit(1 if bad else 0)
