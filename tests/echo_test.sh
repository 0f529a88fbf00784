#!/usr/bin/env bash
# echo_test.sh ECHO_EXPLORE WORK: the echo example through wsan::explore_main — proofs, the buggy twin's
# counterexample, replay (also of a tampered file), the HTML view, and clear errors with exit 2.
set -euo pipefail
bin=$(realpath "$1") work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work"
fail() { echo "FAIL: $*"; exit 1; }
expect_rc() { local want=$1; shift; local rc=0; "$@" >out.txt 2>err.txt || rc=$?; [[ $rc == "$want" ]] || { cat out.txt err.txt; fail "$* exited $rc, expected $want"; }; }

# The correct wave holds on several graphs, with and without symmetry; the symmetric search is smaller.
for g in path:4 cycle:5 complete:4 star:5 grid:3x3; do
  expect_rc 0 "$bin" explore --graph "$g" --search dfs
  grep -qx 'verdict=holds' out.txt || fail "$g: not holds"
  grep -qx 'termination=holds' out.txt || fail "$g: termination"
done
expect_rc 0 "$bin" explore --graph complete:4
full=$(sed -n 's/^states=//p' out.txt)
expect_rc 0 "$bin" explore --graph complete:4 --symmetry --check-fingerprints
sym=$(sed -n 's/^states=//p' out.txt)
[[ $full == 1689 && $sym == 299 ]] || fail "K4: $full states, $sym with symmetry (expected 1689 and 299)"
grep -q '^fingerprint_checks=[1-9]' out.txt || fail "no fingerprint checks"

# The buggy twin: violated, a shortest counterexample, saved, replayed, viewed.
expect_rc 1 "$bin" --buggy explore --graph path:3 --out ce.json --trace
grep -qx 'verdict=violated' out.txt || fail "buggy not violated"
grep -qx 'violated=decides only after every echo' out.txt || fail "wrong property"
grep -q '^step 1: deliver' out.txt || fail "no trace"
expect_rc 0 "$bin" --buggy replay ce.json
grep -qx 'matches_saved_state=true' out.txt && grep -qx 'violated_at_end=true' out.txt || fail "replay"
expect_rc 0 "$bin" --buggy view ce.json --out ce.html
grep -q 'wsan-data' ce.html || fail "no viewer data"
# The bug is caught under symmetry and on the grid too.
expect_rc 1 "$bin" --buggy explore --graph grid:3x3 --symmetry
# Under dpor: the global invariant goes through the visibility dependence; the wave holds, the bug is caught.
expect_rc 0 "$bin" explore --graph grid:3x3 --search dfs --reduction dpor
grep -qx 'verdict=holds' out.txt || fail "dpor: correct wave not holds"
expect_rc 1 "$bin" --buggy explore --graph grid:3x3 --search dfs --reduction dpor --out ce_dpor.json
grep -qx 'violated=decides only after every echo' out.txt || fail "dpor: bug not caught"
expect_rc 0 "$bin" --buggy replay ce_dpor.json
grep -qx 'violated_at_end=true' out.txt || fail "dpor counterexample does not replay to a violation"

# A tampered file does not replay; a file of another program, garbage and bad graphs are refused with 2.
python3 - <<'PY'
import json
j = json.load(open("ce.json"))
j["steps"][0]["index"] = 99
json.dump(j, open("bad_index.json", "w"))
j = json.load(open("ce.json"))
j["final_fingerprint"] = "0" * 32
json.dump(j, open("bad_state.json", "w"))
PY
expect_rc 1 "$bin" --buggy replay bad_index.json
grep -q 'replayed=false' out.txt || fail "bad index replayed"
expect_rc 1 "$bin" --buggy replay bad_state.json
grep -qx 'matches_saved_state=false' out.txt || fail "bad state matched"
expect_rc 2 "$bin" replay ce.json
grep -q 'not "echo"' err.txt || fail "program mismatch message: $(cat err.txt)"
printf '{"graph": 5' > garbage.json
expect_rc 2 "$bin" --buggy replay garbage.json
grep -q 'not valid JSON' err.txt || fail "garbage message"
expect_rc 2 "$bin" explore --graph cycle:2
grep -q 'cycle' err.txt || fail "cycle:2 message"
expect_rc 2 "$bin" explore --graph grid:3
expect_rc 2 "$bin" explore --graph edges:3:0-7
expect_rc 2 "$bin" explore --graph path:4 --reduction dpor   # dpor needs --search dfs
expect_rc 2 "$bin" explore --graph path:4 --frobnicate
# --absorb and --bags need the program's declarations, which the echo does not make: refused, with the reason
expect_rc 2 "$bin" explore --graph path:4 --absorb
grep -q 'declares ignored_messages_stay_ignored' err.txt || fail "--absorb refusal does not name the declaration"
expect_rc 2 "$bin" explore --graph path:4 --bags
grep -q 'declares handler_ignores_sender' err.txt || fail "--bags refusal does not name the declaration"
echo "echo example: all checks passed"
