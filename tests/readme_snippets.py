#!/usr/bin/env python3
"""Writes every ```cpp block of Markdown files whose first line is `// file: NAME.cpp` to OUT/NAME.cpp.

Usage: readme_snippets.py FILE.md [FILE.md ...] OUT_DIR. Prints the file names written (CMake reads
them). A block named twice, or a Markdown file with no such block, is an error: each page's examples must
exist and compile.
"""
import pathlib
import re
import sys

out = pathlib.Path(sys.argv[-1])
out.mkdir(parents=True, exist_ok=True)
names = []
for md in sys.argv[1:-1]:
    text = pathlib.Path(md).read_text(encoding="utf-8")
    found = 0
    for block in re.findall(r"^```cpp\n(.*?)^```", text, flags=re.S | re.M):
        m = re.match(r"// file: ([A-Za-z0-9_]+\.cpp)\n", block)
        if not m:
            continue
        if m.group(1) in names:
            sys.exit(f"{md}: the block {m.group(1)} appears twice")
        names.append(m.group(1))
        found += 1
        target = out / m.group(1)
        if not target.exists() or target.read_text(encoding="utf-8") != block:
            target.write_text(block, encoding="utf-8")
    if not found:
        sys.exit(f"{md}: no ```cpp block starts with // file: NAME.cpp")
print(";".join(names), end="")
