#!/usr/bin/env bash
# library_only.sh SOURCE WORK: configures wsan with tests, apps and benchmarks off, as a user who only wants
# the headers would, and installs it. That must not look for OMPL (or anything else the baselines need).
set -euo pipefail
src=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
cmake -S "$src" -B "$work/build" -DWSAN_BUILD_TESTS=OFF -DWSAN_BUILD_APPS=OFF -DWSAN_BUILD_BENCH=OFF >"$work/configure.log"
if grep -qi '^ompl_DIR' "$work/build/CMakeCache.txt"; then echo "FAIL: the library-only configure looked for OMPL"; exit 1; fi
cmake --install "$work/build" --prefix "$work/prefix" >"$work/install.log"
test -f "$work/prefix/include/wsan/run/explorer.hpp" && test -f "$work/prefix/lib/cmake/wsan/wsanConfig.cmake"
# Every installed header compiles on its own (a header that leans on what another happened to include
# first breaks the user who includes it alone).
cat > "$work/one.sh" <<'SH'
#!/usr/bin/env bash
# one.sh INCLUDE_DIR HEADER: compiles a translation unit that includes HEADER and nothing else.
# (Like Eigen's directory, nauty's include flags come from its pkg-config file: wsan/run/nauty_labeller.hpp.)
# The explorer's parts (run/explorer_search.hpp, _dpor, _liveness, _random) are included by run/explorer.hpp at its
# end and must refuse, with a message naming it, to be included alone (docs/layout.md).
compile() { printf '#include <%s>\n' "$2" | "${CXX:-c++}" -std=c++20 -I"$1" -I/usr/include/eigen3 $(pkg-config --cflags nauty 2>/dev/null) -fsyntax-only -x c++ - 2>&1; }
if grep -q 'WSAN_RUN_EXPLORER_PARTS' "$1/$2" && [[ $2 != wsan/run/explorer.hpp ]]; then
  out=$(compile "$1" "$2") && { echo "FAIL: $2 (a part of wsan/run/explorer.hpp) compiles alone instead of refusing"; exit 1; }
  grep -q "is a part of wsan/run/explorer.hpp" <<<"$out" || { echo "$out"; echo "FAIL: $2 alone fails without naming wsan/run/explorer.hpp"; exit 1; }
  exit 0
fi
out=$(compile "$1" "$2") || { echo "$out"; echo "FAIL: $2 does not compile alone"; exit 1; }
SH
chmod +x "$work/one.sh"
(cd "$work/prefix/include" && find wsan -name '*.hpp' | sort) > "$work/headers.txt"
xargs -P "$(nproc)" -n 1 "$work/one.sh" "$work/prefix/include" < "$work/headers.txt" || exit 1
n=$(wc -l < "$work/headers.txt")
echo "library-only install: no OMPL looked up, headers and package files installed, $n headers compile alone"
