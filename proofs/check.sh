#!/usr/bin/env bash
# proofs/check.sh [--quick] — re-runs every machine check behind the claims of proofs/ and prints one
# summary row per claim: claim=…, status=…, evidence=…, seconds=…, result=pass|FAIL.
#   --quick   the subset CI runs (ctest label "proofs"): smaller bounded proofs, default property counts.
#   full      bounded proofs to n = 6, 1 000 cases per RapidCheck property, the slow explorer instances
#             (about 5 minutes on 2 cores).
# Needs the built tree (WSAN_BUILD_DIR, default build/), z3 and nauty (scripts/install-deps.sh). Exit code 0
# when every check passed, 1 otherwise; the log of each check goes to $WSAN_PROOFS_LOG (default a temp dir).
set -uo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${WSAN_BUILD_DIR:-$root/build}
unit=$build/tests/wsan_unit_tests props=$build/properties/wsan_properties wsan=$build/bin/wsan
quick=false
[[ "${1:-}" == "--quick" ]] && quick=true
log=${WSAN_PROOFS_LOG:-$(mktemp -d)}
mkdir -p "$log"
for b in "$unit" "$props" "$wsan"; do [[ -x "$b" ]] || { echo "proofs/check.sh: $b is not built (run scripts/build.sh)" >&2; exit 1; }; done
command -v z3 >/dev/null || { echo "proofs/check.sh: z3 is not installed (scripts/install-deps.sh)" >&2; exit 1; }
if $quick; then nmax=5 rc=100; else nmax=6 rc=1000; fi
failed=0

# smt FILE EXPECTED...: z3's answers must be exactly EXPECTED (sat/unsat, in order).
smt() {
  local f=$root/proofs/smt/$1; shift
  local got
  got=$(timeout 120 z3 "$f" 2>&1 | grep -E '^(sat|unsat|unknown)$' | tr '\n' ' ' | sed 's/ $//')
  echo "z3 $f: $got (expected $*)"
  [[ "$got" == "$*" ]]
}
# A filter that matches no test must fail, not pass.
ran() { local out; out=$("$@" 2>&1); local rc=$?; echo "$out"; [[ $rc == 0 ]] && grep -qE 'PASSED  \] [1-9][0-9]* test' <<<"$out"; }
gtest() { ran "$unit" --gtest_brief=1 --gtest_filter="$1" ${2:-}; }
rcheck() { RC_PARAMS="max_success=$rc" ran "$props" --gtest_brief=1 --gtest_filter="$1"; }

# claim NUMBER STATUS EVIDENCE COMMAND...: runs COMMAND (a shell function body), prints the row.
claim() {
  local n=$1 status=$2 evidence=$3; shift 3
  local t0=$(date +%s.%N)
  if ( set -e; eval "$*" ) >"$log/claim$n.log" 2>&1; then r=pass; else r=FAIL; failed=1; fi
  local t1=$(date +%s.%N)
  printf 'claim=%s, status=%s, evidence=%s, seconds=%.1f, result=%s\n' "$n" "$status" "$evidence" "$(echo "$t1 - $t0" | bc)" "$r"
}

claim 1 "proved for n <= $nmax (explorer), tested beyond" "explorer on every connected graph (geng) + RapidCheck + mutants" \
  "'$wsan' prove levels --max-nodes $nmax | grep -qx verdict=holds; rcheck 'Algorithm2*:BroadcastBound*:Mutants*'; gtest 'Algorithm2*:ExplorerZoo*:*Mutant*'"
claim 2 "proved (every m >= 1 by hand; m = 2 by SMT); tested (m in [1, 4])" "z3 certificate + RapidCheck with two minimum locators + mutant" \
  "smt lemma41_m2.smt2 unsat unsat unsat; rcheck 'Lemma41*'"
claim 3 "refuted (counterexample); proved when all sides <= r_c (m = 2)" "z3 (sat model; unsat x 4) + unit tests" \
  "smt amplitudes_m2_refuted.smt2 sat; smt amplitudes_m2_all_sides.smt2 unsat unsat unsat; smt amplitudes_m2_collinear.smt2 unsat; gtest 'PotentialField.Unequal*:PotentialField.*Admissible*'"
claim 4 "proved (exact minimiser); tested (listener-ring controller, step <= rho <= (2/3)cos(pi/k) r_c)" "RapidCheck + unit tests" \
  "rcheck 'MonotoneDescent*'; gtest 'Algorithm3*:*Descent*'"
claim 5 "proved for clusters of <= 6 nodes (timed explorer), refuted with ties and late highest ids" "timed explorer on every labelled graph + RapidCheck + mutants" \
  "gtest 'Algorithm6Explorer.*'; rcheck 'UniqueLeader*'"
slow8=''
$quick || slow8="gtest 'Algorithm8Explorer.*:Algorithm8ExplorerSlow.*' --gtest_also_run_disabled_tests;"
claim 6 "proved for small instances (explorer); tested (random networks)" "explorer (DFS with termination) + event simulator + missions" \
  "gtest 'HopMaps*:Algorithm7*:Algorithm8.*:Algorithm8Explorer.*:AllocationMission*'; $slow8"
claim 7 "proved (SMT, tight); tested (patching on random networks)" "z3 certificate + GUDHI cross-check + ground truth audit" \
  "smt jung_sqrt3.smt2 unsat unsat unsat; smt jung_sqrt3_tight.smt2 unsat; gtest 'Holes*:Coverage*:HolesGudhi*:Patching*'"
echo "logs=$log"
exit $failed
