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
# RapidCheck's seed: fixed under --quick (CI's verdict must not depend on a draw), fresh otherwise; both
# printed in the status, and WSAN_RC_SEED sets it.
if $quick; then nmax=5 rc=100 rcseed=${WSAN_RC_SEED:-20261224}; else nmax=6 rc=1000 rcseed=${WSAN_RC_SEED:-$(od -An -N4 -tu4 /dev/urandom | tr -d ' ')}; fi
failed=0

# Each check prints "STATUS: ..." lines that say what it established, computed from what it measured;
# a claim's status is the join of its lines, so no status is a fixed label.
# smt FILE EXPECTED...: z3's answers must be exactly EXPECTED (sat/unsat, in order).
smt() {
  local f=$root/proofs/smt/$1; shift
  local got
  got=$(timeout 120 z3 "$f" 2>&1 | grep -E '^(sat|unsat|unknown)$' | tr '\n' ' ' | sed 's/ $//')
  echo "z3 $f: $got (expected $*)"
  [[ "$got" == "$*" ]] || return 1
  echo "STATUS: SMT $(basename "$f" .smt2): z3 answers $got"
}
# A filter that matches no test must fail, not pass.
ran() { local out; out=$("$@" 2>&1); local rc=$?; echo "$out"; [[ $rc == 0 ]] && grep -qE 'PASSED  \] [1-9][0-9]* test' <<<"$out"; }
passed_count() { grep -oE 'PASSED  \] [0-9]+' | grep -oE '[0-9]+$' | tail -1; }
gtest() {
  local out; out=$(ran "$unit" --gtest_brief=1 --gtest_filter="$1" ${2:-}) || { echo "$out"; return 1; }
  echo "$out"
  echo "STATUS: $(passed_count <<<"$out") tests pass ($1)"
}
rcheck() {
  local out; out=$(RC_PARAMS="max_success=$rc seed=$rcseed" ran "$props" --gtest_brief=1 --gtest_filter="$1") || { echo "$out"; return 1; }
  echo "$out"
  echo "STATUS: tested by RapidCheck, $rc random cases for each of $(passed_count <<<"$out") properties ($1, RC_PARAMS=\"seed=$rcseed\")"
}
# prove N: Algorithm 2 on every connected graph with up to N nodes; the status says how many cases hold.
prove() {
  local out; out=$("$wsan" prove levels --max-nodes "$1"); echo "$out"
  local cases violated bounded
  cases=$(sed -n 's/^cases=//p' <<<"$out"); violated=$(sed -n 's/^violated=//p' <<<"$out"); bounded=$(sed -n 's/^bounded=//p' <<<"$out")
  if [[ $violated != 0 ]]; then echo "STATUS: refuted: $violated of $cases cases violated (n <= $1)"; return 1; fi
  if [[ $bounded != 0 ]]; then echo "STATUS: proved for $((cases - bounded)) of $cases cases with n <= $1 ($bounded unfinished)"; return 1; fi
  echo "STATUS: proved by the explorer on every connected graph with n <= $1 and every target set up to symmetry ($cases cases, every interleaving)"
}
# election_scope: Lemma 4.2's checked scope, from the explorer sweep lines of the Algorithm 6 tests.
election_scope() {
  local out; out=$(ran "$unit" --gtest_filter='Algorithm6Explorer.*') || { echo "$out"; return 1; }
  echo "$out"
  awk '/\[ explorer \] n=[0-9]+ (\(tick-order\)|delta=[0-9]+ hop_time=[0-9.]+):/ && / 0 violated/ {
         n=$4; sub("n=","",n); d="1"; h="2";
         for (i=4;i<=NF;i++) { if ($i ~ /^delta=/) { d=$i; sub("delta=","",d) } if ($i ~ /^hop_time=/) { h=$i; sub("hop_time=","",h); sub(":","",h) } }
         key="Δ=" d " hop_time=" h; if (!(key in max) || n+0 > max[key]) max[key]=n+0 }
       END { s=""; for (k in max) s = s (s=="" ? "" : ", ") k " up to n=" max[k];
             print "STATUS: one leader in every run on every labelled graph (every id order) for " s "; d_max = diameter, no detection skew, exact timers (the skew law is checked for n <= 4 only)" }' <<<"$out"
  grep -q 'hop_time=1: .* [1-9][0-9]* violated\|hop_time=delta.* [1-9][0-9]* of' <<<"$out" && echo "STATUS: refuted when a hop can take as long as T_p + T_t (ties elect two leaders)"
  return 0
}

# claim NUMBER EVIDENCE COMMAND...: runs COMMAND (a shell function body), prints the row with the status
# its checks established.
claim() {
  local n=$1 evidence=$2; shift 2
  local t0=$(date +%s.%N)
  if ( set -e; eval "$*" ) >"$log/claim$n.log" 2>&1; then r=pass; else r=FAIL; failed=1; fi
  local t1=$(date +%s.%N)
  local status
  status=$(sed -n 's/^STATUS: //p' "$log/claim$n.log" | paste -sd'|' | sed 's/|/; /g')
  [[ -n $status ]] || status="nothing established"
  [[ $r == pass ]] || status="NOT ESTABLISHED (a check failed; see $log/claim$n.log): $status"
  printf 'claim=%s, status=%s, evidence=%s, seconds=%.1f, result=%s\n' "$n" "$status" "$evidence" "$(echo "$t1 - $t0" | bc)" "$r"
}

claim 1 "explorer on every connected graph (geng) + RapidCheck + mutants" \
  "prove $nmax; rcheck 'Algorithm2*:BroadcastBound*:Mutants*'; gtest 'Algorithm2*:ExplorerZoo*:*Mutant*'"
claim 2 "z3 certificate (m = 2; every m >= 1 by hand in proofs/lemma_4_1.md, not machine-checked) + RapidCheck with two minimum locators + mutant" \
  "smt lemma41_m2.smt2 unsat unsat unsat; rcheck 'Lemma41*'"
claim 3 "z3 (a sat model refutes the claim; unsat when all sides <= r_c) + unit tests" \
  "smt amplitudes_m2_refuted.smt2 sat; echo 'STATUS: refuted (z3 gives a counterexample)'; smt amplitudes_m2_all_sides.smt2 unsat unsat unsat; smt amplitudes_m2_collinear.smt2 unsat; gtest 'PotentialField.Unequal*:PotentialField.*Admissible*'"
claim 4 "RapidCheck + unit tests (exact minimiser; listener-ring controller, step <= rho <= (2/3)cos(pi/k) r_c)" \
  "rcheck 'MonotoneDescent*'; gtest 'Algorithm3*:*Descent*'"
claim 5 "timed explorer on every labelled graph + RapidCheck + mutants" \
  "election_scope; rcheck 'UniqueLeader*'"
slow8=''
$quick || slow8="gtest 'Algorithm8Explorer.*:Algorithm8ExplorerSlow.*' --gtest_also_run_disabled_tests;"
claim 6 "explorer (DFS with termination) + event simulator + missions" \
  "gtest 'HopMaps*:Algorithm7*:Algorithm8.*:Algorithm8Explorer.*:AllocationMission*'; $slow8"
claim 7 "z3 certificate + GUDHI cross-check + ground truth audit" \
  "smt jung_sqrt3.smt2 unsat unsat unsat; smt jung_sqrt3_tight.smt2 unsat; gtest 'Holes*:Coverage*:HolesGudhi*:Patching*'"
echo "logs=$log"
exit $failed
