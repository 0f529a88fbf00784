#!/usr/bin/env python3
"""Checks that lib/wsan's include graph is acyclic and one-directional (docs/layout.md).

Usage: include_layers.py LIB_DIR [--self-test]. Each folder of lib/wsan has a rank; a header may include
headers of its own folder or of a lower rank only, so no algorithm reaches presentation code and the core
never reaches an algorithm. Cycles are reported even within a folder. --self-test adds a forbidden edge
(core/topology.hpp -> present/plot.hpp) and a cycle, and exits 0 only if both are reported.
"""
import pathlib
import re
import sys

RANK = {"detail": 0, "core": 1, "run": 2, "levels": 3, "navigation": 4, "multi": 5, "holes": 6, "present": 7, "tools": 8}
lib = pathlib.Path(sys.argv[1]).resolve()
self_test = "--self-test" in sys.argv[2:]
edges = {}
for h in sorted(lib.rglob("*.hpp")):
    rel = h.relative_to(lib).as_posix()  # wsan/core/topology.hpp
    edges[rel] = [m for m in re.findall(r'^#include [<"](wsan/[^>"]+)[>"]', h.read_text(encoding="utf-8"), flags=re.M)]
if self_test:
    edges["wsan/core/topology.hpp"] = edges.get("wsan/core/topology.hpp", []) + ["wsan/present/plot.hpp"]
    edges["wsan/core/geometry.hpp"] = edges.get("wsan/core/geometry.hpp", []) + ["wsan/core/world.hpp"]


def folder(rel):
    parts = rel.split("/")
    return parts[1] if len(parts) > 2 else "(top)"


problems = []
for a, bs in edges.items():
    for b in bs:
        if b not in edges:
            problems.append(f"{a} includes {b}, which does not exist")
            continue
        fa, fb = folder(a), folder(b)
        if fa not in RANK:
            problems.append(f"{a}: folder {fa} has no rank in tests/include_layers.py (and docs/layout.md)")
        elif RANK.get(fb, 99) > RANK[fa]:
            problems.append(f"{a} ({fa}) includes {b} ({fb}): a lower layer may not include a higher one")
state = {}


def dfs(v, stack):
    state[v] = 1
    stack.append(v)
    for w in edges.get(v, []):
        if w not in edges:
            continue
        if state.get(w) == 1:
            problems.append("include cycle: " + " -> ".join(stack[stack.index(w):] + [w]))
        elif not state.get(w):
            dfs(w, stack)
    stack.pop()
    state[v] = 2


for v in edges:
    if not state.get(v):
        dfs(v, [])
if self_test:
    caught_layer = any("core/topology.hpp (core) includes wsan/present/plot.hpp" in p for p in problems)
    caught_cycle = any(p.startswith("include cycle") and "geometry" in p for p in problems)
    print(f"include_layers --self-test: forbidden edge {'caught' if caught_layer else 'MISSED'}, cycle {'caught' if caught_cycle else 'MISSED'}")
    sys.exit(0 if caught_layer and caught_cycle else 1)
for p in problems:
    print(p)
print(f"include_layers: {len(edges)} headers, {sum(map(len, edges.values()))} includes, {len(problems)} problems")
sys.exit(1 if problems else 0)
