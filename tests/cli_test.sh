#!/usr/bin/env bash
# cli_test.sh WSAN WORKDIR — the command line as a user meets it: summaries, files, errors, exit codes.
set -uo pipefail
wsan=$(realpath "$1") work=$2
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fails=0
check() {  # check NAME CONDITION...
  local name=$1; shift
  if "$@"; then echo "ok   $name"; else echo "FAIL $name"; fails=$((fails + 1)); fi
}
expect_exit_text() {  # expect_exit_text CODE TEXT CMD... : exit code and a fixed text in stderr
  local code=$1 text=$2; shift 2
  "$@" >out.txt 2>err.txt
  local got=$?
  [[ $got == "$code" ]] && grep -qF -- "$text" err.txt || { echo "  exit=$got stderr: $(head -c 600 err.txt)"; return 1; }
}
expect_exit() {  # expect_exit CODE PATTERN CMD... : exit code and a stderr pattern
  local code=$1 pat=$2; shift 2
  "$@" >out.txt 2>err.txt
  local got=$?
  [[ $got == "$code" ]] && grep -q -- "$pat" err.txt || { echo "  exit=$got stderr: $(cat err.txt)"; return 1; }
}

for c in "" deploy levels; do check "help $c" "$wsan" $c --help >/dev/null; done
check "no command is a usage error (exit 2, not CLI11's 106)" expect_exit 2 "A subcommand is required" "$wsan"

check "deploy uniform" bash -c "'$wsan' deploy --nodes 300 --rc 60 --targets 2 --ugvs 2 --seed 5 --out s.json >deploy.txt"
check "deploy is seeded" bash -c "'$wsan' deploy --nodes 300 --rc 60 --targets 2 --ugvs 2 --seed 5 --out s2.json >/dev/null && cmp -s s.json s2.json"
# Issue #20, memory safety: an impossible coverage grid and deeply nested JSON are refused with a message.
check "holes --step 1e-18 is refused, not converted" expect_exit 1 "exceeds the limit of 50000000 cells" "$wsan" holes --scenario s.json --step 1e-18
python3 -c "print('{\"meta\": ' + '[' * 130000 + ']' * 130000 + '}')" > deep.json
check "a scenario nested 130 000 deep is refused before it is parsed" expect_exit 1 "deep.json: JSON nested deeper than 256 levels" "$wsan" holes --scenario deep.json
# docs/errors.md: every row of its table of rejected inputs is run here, in errs/ with the files it describes.
mkdir -p errs && (
  cd errs || exit 1
  cp ../s.json s.json && cp "$root/hw_adapter/labs/emulated_lab.json" lab.json && cp ../deep.json deep.json
  echo '{"width":10,"height":10,"rc":1,"edges":[[0,1],[1,2],[2,3],[3,4],[4,0]],"nodes":5,"targets":[0]}' >graph.json
  echo '{"nodes": 1000000000, "edges": [[0,1]], "targets": [0]}' >huge.json
  echo '{"width":10,"height":10,"rc":1,"nodes":[{"id":0,"x":1,"y":1},{"id":1,"x":2,"x":2,"y":1}],"targets":[0]}' >dup.json
  echo '{"cycles": 5}' >cycles5.json
  python3 - <<'PY'
import json
s = json.load(open('s.json'))
t = dict(s); t.pop('ugvs', None); json.dump(t, open('nougv.json', 'w'))
sq = [[1, 1], [2, 1], [2, 2], [1, 2]]
for name, obs in [('same', [sq, sq]), ('nested', [[[1, 1], [3, 1], [3, 3], [1, 3]], sq]), ('far', [[[1, 1], [1e155, 1], [1, 2]]])]:
    t = dict(s); t['obstacles'] = obs; json.dump(t, open(name + '.json', 'w'))
t = dict(s); t['targets'] = [2**63]; json.dump(t, open('bigid.json', 'w'))
t = json.loads(json.dumps(s)); t['ugvs'][0]['node'] = 0; json.dump(t, open('ugvnode.json', 'w'))
PY
)
rows=0
while IFS=$'\t' read -r cmd code pat; do
  rows=$((rows + 1))
  # shellcheck disable=SC2086  # the command is split into words as written in the table
  check "docs/errors.md: $cmd" bash -c "cd errs && $(declare -f expect_exit_text); expect_exit_text $code \"\$1\" \"$wsan\" ${cmd#wsan}" _ "$pat"
done < <(python3 -c "
import re, sys
for line in open(sys.argv[1]):
    m = re.match(r'^\| \x60(wsan[^\x60]*)\x60 \| (\d+) \| \x60([^\x60]*)\x60 \|', line)
    if m: print('\t'.join(m.groups()))
" "$root/docs/errors.md")
check "docs/errors.md has its table of rejected inputs (43 rows)" test "$rows" -ge 43
# memory estimates follow ulimit -v (and the cgroup, WSAN_MEMORY_LIMIT_MIB): a clear refusal, not std::bad_alloc
[[ -n ${ASAN_OPTIONS:-} ]] ||  # AddressSanitizer reserves terabytes of address space: no ulimit -v under it
check "deploy under ulimit -v is refused by estimate, naming the limit" bash -c "ulimit -v 400000; '$wsan' deploy --nodes 3000000 --out big.json >/dev/null 2>u.err; [[ \$? == 2 ]] && grep -q -- '--nodes 3e+06 needs about 1.14e+03 MiB, more than the 391 MiB this process may use' u.err && test ! -e big.json"
check "WSAN_MEMORY_LIMIT_MIB lowers the limit" bash -c "WSAN_MEMORY_LIMIT_MIB=10 '$wsan' deploy --nodes 100000 --out m.json >/dev/null 2>m.err; [[ \$? == 2 ]] && grep -q 'more than the 10 MiB' m.err"
check "a subnormal delay is a number (stod called it none)" bash -c "'$wsan' levels --scenario s.json --driver async --delay fixed:1e-320 | grep -qx matches_centralized=true"
# issue #20, item 6: a --levels-run page holds changes, not a snapshot per frame (2 000 nodes: 549 MB before)
"$wsan" deploy --nodes 2000 --width 1000 --height 1000 --rc 40 --targets 1 --seed 2 --out v2000.json >/dev/null
check "view --levels-run of 2 000 nodes is a page of a few MB" bash -c "'$wsan' view --scenario v2000.json --levels-run --out v2000.html >v.txt && [[ \$(stat -c %s v2000.html) -lt 20000000 ]] && grep -q '^frames=' v.txt"
# SIGINT stops explore with its statistics and exit 130 (it printed nothing before)
check "explore on SIGINT prints its statistics, bound=interrupted, exit 130" bash -c "'$wsan' explore levels --scenario v2000.json --max-states 1000000000 --max-memory-mib 100000 >xi.txt 2>&1 & pid=\$!; sleep 2; kill -INT \$pid; wait \$pid; [[ \$? == 130 ]] && grep -qx bound=interrupted xi.txt && grep -q '^states=[1-9]' xi.txt"
check "deploy triangular" bash -c "'$wsan' deploy --layout triangular --width 800 --height 600 --rc 35 --spacing 35 --out tri.json | grep -q ^components=1"
check "deploy grid" bash -c "'$wsan' deploy --layout grid --nodes 100 --rc 100 --out grid.json >/dev/null"

"$wsan" levels --scenario s.json --out levels.csv >rounds.txt
check "levels summary keys" bash -c "for k in nodes edges targets max_level unreached messages messages_per_node driver seed; do grep -q \"^\$k=\" rounds.txt || exit 1; done"
check "levels rounds matches centralized" grep -q "^matches_centralized=true" rounds.txt
check "levels csv has a header and one row per node" bash -c "head -1 levels.csv | grep -qx 'id,level' && [[ \$(wc -l < levels.csv) == 301 ]]"
"$wsan" levels --scenario s.json --driver async --seed 9 --delay exponential:1 >async.txt
check "levels async matches centralized" grep -q "^matches_centralized=true" async.txt
check "levels async is seeded" bash -c "[[ -s async.txt ]] && '$wsan' levels --scenario s.json --driver async --seed 9 --delay exponential:1 | cmp -s - async.txt"
check "levels centralized" bash -c "'$wsan' levels --scenario s.json --driver centralized | grep -q '^messages=0'"
check "triangular lattice levels" bash -c "'$wsan' levels --scenario tri.json | grep -q '^unreached=0'"
check "rounds: one broadcast per node on a connected network (Claim 4)" bash -c "'$wsan' levels --scenario tri.json | grep -qx 'messages_per_node=1'"
check "deploy --connected is connected and records its attempts" bash -c "'$wsan' deploy --nodes 400 --rc 50 --connected --seed 3 --out conn.json | grep -qx components=1 && grep -q '\"attempts\"' conn.json"
check "deploy --connected reports a hopeless density" expect_exit 1 "no connected uniform deployment" "$wsan" deploy --nodes 50 --rc 5 --connected --out never.json
check "deploy grown layout" bash -c "'$wsan' deploy --layout grown --nodes 200 --rc 40 --out grown.json | grep -qx components=1"

# The explorer: proofs, counterexamples, replay.
echo '{"width":10,"height":10,"rc":1,"edges":[[0,1],[1,2],[2,3],[3,4],[4,0]],"nodes":5,"targets":[0],"ugvs":[{"id":"u1","node":2}]}' >c5.json
check "explore proves Algorithm 2 on a 5-cycle (pinned state count)" bash -c "'$wsan' explore levels --scenario c5.json >x.txt && grep -qx verdict=holds x.txt && grep -qx states=913 x.txt"
check "explore fifo and dfs" bash -c "'$wsan' explore levels --scenario c5.json --semantics fifo --search dfs >xf.txt && grep -qx states=433 xf.txt && grep -qx termination=holds xf.txt && grep -q '^max_messages=' xf.txt"
check "explore --lossy finds a counterexample (exit 4) and saves it" bash -c "'$wsan' explore levels --scenario c5.json --lossy --counterexample cx.json >xl.txt; [[ \$? == 4 ]] && grep -qx verdict=violated xl.txt && grep -q '^step 1: drop' xl.txt && test -s cx.json"
check "replay reaches the saved violating state, also through the event simulator" bash -c "'$wsan' replay cx.json >r.txt && grep -qx matches_saved_state=true r.txt && grep -qx levels==bfs=violated r.txt && grep -qx matches_event_simulator=true r.txt"
sed 's/"to": 4/"to": 2/' cx.json >cx_bad.json
sed '0,/"from": [0-9]*/s//"from": 4294967297/' cx.json >cx_wide.json
check "replay: a node id beyond 32 bits is refused, not cut, and the file is named" expect_exit 1 "cx_wide.json: steps\[[0-9]*\].from: 4294967297 is beyond 32-bit node ids" "$wsan" replay cx_wide.json
check "replay of a step that is not enabled is a clear error" expect_exit 1 "is not enabled" "$wsan" replay cx_bad.json
check "explore bound is honest (exit 3)" bash -c "'$wsan' explore levels --scenario c5.json --max-states 50 >xb.txt; [[ \$? == 3 ]] && grep -qx verdict=bound xb.txt && grep -qx bound=max_states=50 xb.txt"
check "explore timed mode" bash -c "'$wsan' explore levels --scenario c5.json --timed --delta 2 >xt.txt && grep -qx verdict=holds xt.txt && grep -qx delta=2 xt.txt"
check "prove: every connected graph up to 4 nodes, every target set up to symmetry" bash -c "'$wsan' prove levels --max-nodes 4 --out prove.csv >p.txt && grep -qx verdict=holds p.txt && grep -qx cases=55 p.txt && [[ \$(wc -l < prove.csv) == 58 ]] && head -1 prove.csv | grep -q '^# wsan prove settings: ' && sed -n 3p prove.csv | grep -q ',case\$'"
check "prove row for n=4 k=1 (pinned worst case 7 of the seed's 10)" grep -q "^row n=4 k=1 graphs=6 cases=11 holds=11 .* worst_broadcasts=7 seed_bound=10" p.txt
echo '{"width":10,"height":10,"rc":1,"edges":[[0,1],[1,2],[2,3],[3,0]],"nodes":4,"targets":[0],"ugvs":[{"id":"u1","node":2}]}' >c4.json
check "promela model" bash -c "'$wsan' promela levels --scenario c4.json --out c4.pml >/dev/null && grep -q 'proctype node_3' c4.pml && grep -q 'assert(lv\[0\] == 0' c4.pml"
if command -v spin >/dev/null && command -v gcc >/dev/null; then
  check "SPIN agrees with the explorer on a 4-cycle (193 states + 4 for init)" bash -c "mkdir -p spin && cd spin && spin -a ../c4.pml >/dev/null && gcc -O2 -DSAFETY -o pan pan.c && ./pan >pan.out 2>&1 && grep -q 'errors: 0' pan.out && grep -q '^ *197 states, stored' pan.out"
  # fifo: the receive variable must not be part of SPIN's state (it was: 1 395 states instead of 961 + 4).
  echo '{"width":10,"height":10,"rc":1,"edges":[[0,1],[1,2],[2,3],[3,4],[4,5],[5,0]],"nodes":6,"targets":[0],"ugvs":[{"id":"u1","node":5}]}' >c6.json
  check "SPIN agrees with the explorer on a 6-cycle under fifo (961 states + 4)" bash -c "'$wsan' explore levels --scenario c6.json --semantics fifo | grep -qx states=961 && '$wsan' promela levels --scenario c6.json --semantics fifo --out c6.pml >/dev/null && mkdir -p spin6 && cd spin6 && spin -a ../c6.pml >/dev/null && gcc -O2 -DSAFETY -DNOREDUCE -o pan pan.c && ./pan >pan.out 2>&1 && grep -q 'errors: 0' pan.out && grep -q '^ *965 states, stored' pan.out"
fi
check "explore rejects an unknown program" expect_exit 2 "unknown program" "$wsan" explore leaders --scenario c5.json

# Navigation (Algorithm 3).
check "navigate reaches a target and writes its files" bash -c "'$wsan' navigate --scenario '$root/scenarios/demo_uniform_400.json' --trace tr.csv --triplets tp.csv >n.txt && grep -qx reached=true n.txt && for k in reason distance R1 R2 phases steps messages start_level seed; do grep -q \"^\$k=\" n.txt || exit 1; done && head -1 tp.csv | grep -q '^phase,A,B,C' && [[ \$(wc -l < tr.csv) -gt 2 ]]"
check "navigate is seeded under noise" bash -c "'$wsan' navigate --scenario '$root/scenarios/demo_uniform_400.json' --noise 0.5 --seed 4 >n1.txt; grep -qx reached=true n1.txt && '$wsan' navigate --scenario '$root/scenarios/demo_uniform_400.json' --noise 0.5 --seed 4 | cmp -s - n1.txt"
check "navigate one-actuator variant" bash -c "'$wsan' navigate --scenario '$root/scenarios/demo_uniform_400.json' --actuators 1 >n3.txt && grep -qx actuators=1 n3.txt && grep -qx reached=true n3.txt"
check "navigate distributed (Algorithm 5) reaches, counts messages, and is seeded" bash -c "'$wsan' navigate --scenario '$root/scenarios/demo_uniform_400.json' --control distributed --loss 0.1 --seed 3 --triplets dt.csv >d1.txt && grep -qx reached=true d1.txt && grep -q '^messages=[1-9]' d1.txt && grep -qx driver=async d1.txt && '$wsan' navigate --scenario '$root/scenarios/demo_uniform_400.json' --control distributed --loss 0.1 --seed 3 --triplets dt.csv | cmp -s - d1.txt && [[ \$(wc -l < dt.csv) -gt 2 ]]"
check "navigate distributed under rounds and async agree without loss" bash -c "'$wsan' navigate --scenario '$root/scenarios/demo_uniform_400.json' --control distributed --driver rounds | grep -E '^(distance|messages|phases)=' >r.txt && '$wsan' navigate --scenario '$root/scenarios/demo_uniform_400.json' --control distributed | grep -E '^(distance|messages|phases)=' | cmp -s - r.txt"
check "navigate distributed with every actuator failing exits 4 with a reason" bash -c "'$wsan' navigate --scenario '$root/scenarios/demo_uniform_400.json' --control distributed --dead-fraction 1 >d2.txt; [[ \$? == 4 ]] && grep -qx reached=false d2.txt && grep -qx reason=no_lower_level_node d2.txt"
check "navigate refuses failure options for centralized control" expect_exit 2 "need --control distributed" "$wsan" navigate --scenario "$root/scenarios/demo_uniform_400.json" --dead-fraction 0.1
check "navigate refuses loss under rounds" expect_exit 2 "needs --driver async" "$wsan" navigate --scenario "$root/scenarios/demo_uniform_400.json" --control distributed --driver rounds --loss 0.1
check "navigate clamps unequal amplitudes, refuses them on request" bash -c "'$wsan' navigate --scenario '$root/scenarios/demo_uniform_400.json' --amplitudes 0.5 1 1 | grep -qx reached=true && '$wsan' navigate --scenario '$root/scenarios/demo_uniform_400.json' --amplitudes 1 1 1 --amplitude-policy refuse | grep -qx reached=true"
check "navigate refuses a non-positive amplitude" expect_exit 2 "amplitude" "$wsan" navigate --scenario "$root/scenarios/demo_uniform_400.json" --amplitudes 0 1 1
check "navigate --drop-node runs" bash -c "'$wsan' navigate --scenario '$root/scenarios/demo_uniform_400.json' --drop-node --control distributed | grep -qx reached=true"
check "elect: one agreed leader per cluster, hop maps match BFS, seeded" bash -c "'$wsan' elect --scenario '$root/scenarios/demo_uniform_400.json' --all --hop-count --seed 2 >e1.txt && grep -qx agreed=true e1.txt && grep -qx maps_match_bfs=true e1.txt && grep -q '^messages=[1-9]' e1.txt && grep -qx clusters=1 e1.txt && '$wsan' elect --scenario '$root/scenarios/demo_uniform_400.json' --all --hop-count --seed 2 | cmp -s - e1.txt"
check "elect under rounds elects the highest id" bash -c "'$wsan' elect --scenario '$root/scenarios/demo_uniform_400.json' --all --driver rounds >e2.txt && grep -qx leaders=399 e2.txt"
check "elect with a hop time shorter than the delays can fail (exit 4)" bash -c "'$wsan' elect --scenario '$root/scenarios/demo_uniform_400.json' --all --hop-time 0.2 --delay uniform:0.5,3 --skew 20 >e3.txt; [[ \$? == 4 ]] && grep -qx agreed=false e3.txt"
check "elect refuses a bad skew" expect_exit 2 "skew" "$wsan" elect --scenario "$root/scenarios/demo_uniform_400.json" --all --skew -1
check "tour: every method visits every target; exact is cheapest" bash -c "'$wsan' deploy --nodes 200 --width 800 --height 600 --rc 80 --connected --targets 8 --ugvs 1 --seed 3 --out tt.json >/dev/null && for m in wsan-nn nn exact; do '$wsan' tour --scenario tt.json --method \$m >t_\$m.txt && grep -qx complete=true t_\$m.txt || exit 1; done && awk -F= '/^cost=/{print \$2}' t_exact.txt t_nn.txt | awk 'NR==1{e=\$1} NR==2{exit !(e <= \$1)}'"
check "tour as printed forgets destinations (exit 4)" bash -c "'$wsan' tour --scenario tt.json --method wsan-nn-literal >tl.txt; [[ \$? == 4 ]] && grep -qx complete=false tl.txt"
check "tour refuses a negative weight" expect_exit 2 "must be >= 0" "$wsan" tour --scenario tt.json --P -1

check "allocate: every method serves every task; exact is cheapest, ga no cheaper" bash -c "'$wsan' deploy --nodes 200 --width 800 --height 600 --rc 80 --connected --targets 6 --ugvs 2 --ugvs-together --seed 4 --out al.json >/dev/null && for m in greedy simple ga exact; do '$wsan' allocate --scenario al.json --method \$m --generations 300 >a_\$m.txt && grep -qx complete=true a_\$m.txt || exit 1; done && awk -F= '/^total_distance=/{print \$2}' a_exact.txt a_ga.txt a_greedy.txt a_simple.txt | awk 'NR==1{e=\$1} NR>1 && \$1 < e - 1e-9 {exit 1}'"
check "allocate summary keys and a trace" bash -c "'$wsan' allocate --scenario al.json --trace al_trace.json >a_keys.txt && for k in method ugvs tasks complete total_distance makespan assignment messages rounds retargets; do grep -q \"^\$k=\" a_keys.txt || exit 1; done && python3 -c 'import json,sys; j=json.load(open(\"al_trace.json\")); sys.exit(0 if len(j[\"ugvs\"])==2 and j[\"rounds\"] else 1)'"
check "allocate async and controller travel complete" bash -c "'$wsan' allocate --scenario al.json --driver async --seed 3 | grep -qx complete=true && '$wsan' allocate --scenario al.json --travel controller | grep -qx complete=true"
check "allocate refuses a bad population" expect_exit 2 "population" "$wsan" allocate --scenario al.json --method ga --population 1
check "allocate needs UGVs (bad input: exit 1, the file named)" expect_exit 1 "grid.json: ugvs: allocate needs at least one UGV" "$wsan" allocate --scenario grid.json

check "deploy --holes carves holes; holes finds them, misses none" bash -c "'$wsan' deploy --nodes 500 --width 450 --height 340 --rc 45 --connected --holes 2 --hole-radius 50 --seed 3 --out ho.json >/dev/null && '$wsan' holes --scenario ho.json --out ho_holes.json >ho.txt && grep -qx missed=0 ho.txt && for k in holes boundary_nodes uncovered_area ground_truth_components false_alarms; do grep -q \"^\$k=\" ho.txt || exit 1; done && python3 -c 'import json,sys; j=json.load(open(\"ho_holes.json\")); sys.exit(0 if j[\"holes\"]==len(j[\"cycles\"])>0 else 1)'"
check "patch closes every hole and writes a loadable scenario" bash -c "'$wsan' patch --scenario ho.json --ugvs 2 --out ho_patched.json >pa.txt && grep -qx complete=true pa.txt && grep -qx holes_after=0 pa.txt && grep -qx ground_truth_after=0 pa.txt && '$wsan' holes --scenario ho_patched.json | grep -qx holes=0"
check "patch --placement survey covers every hole with fewer nodes than Algorithm 10" bash -c "'$wsan' patch --scenario ho.json --ugvs 2 --placement survey --audit --out ho_survey.json >ps.txt && grep -qx complete=true ps.txt && grep -qx ground_truth_after=0 ps.txt && grep -qx uncovered_area_after=0 ps.txt && grep -qx new_holes=0 ps.txt && s=\$(sed -n 's/^added=//p' ps.txt) && a=\$(sed -n 's/^added=//p' pa.txt) && (( s > 0 && s < a ))"
check "patch --detector decentralized re-detects in windows and patches every hole" bash -c "'$wsan' patch --scenario ho.json --ugvs 2 --detector decentralized --out ho_dec.json >pd.txt && grep -qx complete=true pd.txt && grep -qx holes_after=0 pd.txt && grep -qx ground_truth_after=0 pd.txt && grep -q '^detection_messages_per_node=' pd.txt && w=\$(sed -n 's/^window_runs=//p' pd.txt) && (( w > 0 ))"
check "patch refuses an unknown placement" expect_exit 2 "placement" "$wsan" patch --scenario ho.json --placement nearest --out x.json
check "holes refuses r_s < r_c/sqrt(3) unless allowed" bash -c "'$wsan' deploy --nodes 100 --rc 60 --rs 20 --seed 1 --out small_rs.json >/dev/null; '$wsan' holes --scenario small_rs.json >/dev/null 2>e.txt; [[ \$? == 1 ]] && grep -q 'small_rs.json: rs = .*rc/sqrt(3)' e.txt && '$wsan' holes --scenario small_rs.json --allow-small-rs >/dev/null 2>&1"
check "deploy refuses holes that do not fit" expect_exit 2 "do not fit" "$wsan" deploy --nodes 100 --width 100 --height 100 --rc 30 --holes 3 --out nofit.json
check "explore --lossy --max-drops bounds the losses" bash -c "'$wsan' explore levels --scenario c5.json --lossy --max-drops 0 >x0.txt && grep -qx verdict=holds x0.txt && grep -qx states=913 x0.txt && grep -qx max_drops=0 x0.txt; '$wsan' explore levels --scenario c5.json --lossy --max-drops 1 >x1.txt; [[ \$? == 4 ]] && grep -qx verdict=violated x1.txt"
check "explore --reduction dpor proves the grid (pinned distinct states) with exact counts" bash -c "'$wsan' explore levels --scenario '$root/scenarios/grid3x3.json' --reduction dpor >xd.txt && grep -qx verdict=holds xd.txt && grep -qx search=dfs xd.txt && grep -qx distinct_states=5673 xd.txt && grep -qx max_messages=18 xd.txt && grep -qx termination=holds xd.txt"
# Issue #21: absorbed dead copies, bags, symmetry by canonical labelling; shards and their merge.
check "explore --absorb --symmetry proves the 24-edge RGG in 8 622 states with exact counts" bash -c "'$wsan' deploy --nodes 10 --width 100 --height 100 --rc 40 --connected --targets 1 --ugvs 1 --seed 3 --out rgg24.json >/dev/null && '$wsan' explore levels --scenario rgg24.json --search dfs --absorb --symmetry >xa.txt && grep -qx verdict=holds xa.txt && grep -qx states=8622 xa.txt && grep -qx max_messages=25 xa.txt && grep -qx min_messages=10 xa.txt && grep -qx absorb=true xa.txt"
check "explore --absorb --bags --symmetry: 3 543 states" bash -c "'$wsan' explore levels --scenario rgg24.json --search dfs --absorb --bags --symmetry >xab.txt && grep -qx states=3543 xab.txt && grep -qx max_messages=25 xab.txt"
check "explore --threads 2 gives one thread's states, transitions and verdict (parallel BFS)" bash -c "'$wsan' explore levels --scenario '$root/scenarios/grid3x3.json' --absorb >xt1.txt && '$wsan' explore levels --scenario '$root/scenarios/grid3x3.json' --absorb --threads 2 >xt2.txt && grep -qx verdict=holds xt2.txt && for k in states transitions quiescent_states max_depth verdict; do [[ \$(grep ^\$k= xt1.txt) == \$(grep ^\$k= xt2.txt) ]] || exit 1; done"
check "explore --search dfs --threads 2 gives one thread's states, depth, termination and exact message counts" bash -c "'$wsan' explore levels --scenario '$root/scenarios/grid3x3.json' --absorb --search dfs >xd1.txt && '$wsan' explore levels --scenario '$root/scenarios/grid3x3.json' --absorb --search dfs --threads 2 >xd2.txt && grep -qx verdict=holds xd2.txt && grep -qx termination=holds xd2.txt && for k in states transitions quiescent_states max_depth verdict termination max_messages min_messages; do [[ \$(grep ^\$k= xd1.txt) == \$(grep ^\$k= xd2.txt) ]] || exit 1; done"
check "explore --threads with random sampling is refused (exit 2), naming why" expect_exit 2 "bfs or dfs" "$wsan" explore levels --scenario c5.json --search random --threads 2
check "explore --search pct samples (verdict bound, bound=sampled, exit 3), reproducibly from --seed" bash -c "'$wsan' explore levels --scenario '$root/scenarios/grid3x3.json' --search pct --runs 50 --depth 2 --seed 9 >xp1.txt; [[ \$? == 3 ]] && grep -qx bound=sampled xp1.txt && grep -qx runs=50 xp1.txt && grep -q '^pct_probability_bound_per_run=' xp1.txt && '$wsan' explore levels --scenario '$root/scenarios/grid3x3.json' --search pct --runs 50 --depth 2 --seed 9 >xp2.txt; cmp <(grep -v ^seconds= xp1.txt | grep -v ^states_per_second=) <(grep -v ^seconds= xp2.txt | grep -v ^states_per_second=)"
check "explore --search random with --reduction dpor is refused (exit 2)" expect_exit 2 "samples runs" "$wsan" explore levels --scenario c5.json --search random --reduction dpor
check "explore --absorb with --reduction dpor is refused (exit 2), naming why" expect_exit 2 "hides a race dpor needs" "$wsan" explore levels --scenario c5.json --absorb --reduction dpor
check "explore --absorb with --lossy is refused (exit 2)" expect_exit 2 "cannot be combined with --lossy" "$wsan" explore levels --scenario c5.json --absorb --lossy
check "explore --bags with fifo is refused (exit 2)" expect_exit 2 "--bags needs --semantics unordered" "$wsan" explore levels --scenario c5.json --bags --semantics fifo
check "absorbed counterexamples replay: --absorb keeps the lossless verdict on the 5-cycle" bash -c "'$wsan' explore levels --scenario c5.json --absorb >xa5.txt && grep -qx verdict=holds xa5.txt"
check "prove --shard I/3 then merge equals the unsharded table" bash -c "'$wsan' prove levels --max-nodes 5 --absorb --out u.csv >u.txt && for i in 0 1 2; do '$wsan' prove levels --max-nodes 5 --absorb --shard \$i/3 --out sh\$i.csv >/dev/null || exit 1; done && '$wsan' prove merge sh0.csv sh1.csv sh2.csv --out mg.csv >mg.txt && cmp <(grep ^row u.txt | sed 's/ seconds=[^ ]*//') <(grep ^row mg.txt | sed 's/ seconds=[^ ]*//') && cmp <(tail -n +4 u.csv | cut -d, -f1-11,13) <(tail -n +4 mg.csv | cut -d, -f1-11,13) && grep -qx total_cases=388 mg.txt"
check "prove merge refuses a missing shard" expect_exit 1 "1 of 3 shards missing (shard 2)" "$wsan" prove merge sh0.csv sh1.csv
check "prove merge refuses a shard given twice" expect_exit 1 "are both shard 1/3" "$wsan" prove merge sh0.csv sh1.csv sh1.csv
check "prove merge refuses shards made with other settings" bash -c "'$wsan' prove levels --max-nodes 5 --shard 2/3 --out other2.csv >/dev/null && '$wsan' prove merge sh0.csv sh1.csv other2.csv >/dev/null 2>mo.err; [[ \$? == 1 ]] && grep -q 'other2.csv was made with other settings' mo.err"
check "prove merge refuses an interrupted shard (a missing case)" bash -c "head -n 20 sh2.csv >cut2.csv && '$wsan' prove merge sh0.csv sh1.csv cut2.csv >/dev/null 2>mc.err; [[ \$? == 1 ]] && grep -q 'cases present (case' mc.err"
check "prove merge refuses a row moved to another shard" bash -c "(head -n 3 sh1.csv; tail -n +4 sh1.csv; tail -n 1 sh0.csv) >moved1.csv && '$wsan' prove merge sh0.csv moved1.csv sh2.csv >/dev/null 2>mv.err; [[ \$? == 1 ]] && grep -q 'does not belong to shard 1/3' mv.err"
check "prove --shard 3/3 is a usage error (exit 2)" expect_exit 2 "--shard: expected I/N" "$wsan" prove levels --max-nodes 3 --shard 3/3
if command -v parallel >/dev/null; then
  check "GNU parallel recipe of docs/cluster.md: 4 shards on every core, merged, equal the unsharded table" bash -c "parallel -j \$(nproc) '$wsan' prove levels --max-nodes 5 --absorb --shard {}/4 --out gp{}.csv ::: 0 1 2 3 >/dev/null && '$wsan' prove merge gp0.csv gp1.csv gp2.csv gp3.csv >gp.txt && cmp <(grep ^row u.txt | sed 's/ seconds=[^ ]*//') <(grep ^row gp.txt | sed 's/ seconds=[^ ]*//')"
else
  echo "skip GNU parallel recipe: parallel is not installed (scripts/install-deps.sh installs it)"
fi
check "explore --reduction sleep visits every state of the 5-cycle with fewer transitions" bash -c "'$wsan' explore levels --scenario c5.json --reduction sleep >xs.txt && grep -qx verdict=holds xs.txt && grep -qx distinct_states=913 xs.txt && [[ \$(sed -n 's/^transitions=//p' xs.txt) -lt \$(sed -n 's/^transitions=//p' x.txt) ]]"
check "explore --reduction dpor refuses bfs" expect_exit 2 "depth-first" "$wsan" explore levels --scenario c5.json --reduction dpor --search bfs
check "explore --reduction dpor refuses fifo" expect_exit 2 "unordered" "$wsan" explore levels --scenario c5.json --reduction dpor --semantics fifo
check "explore --reduction dpor refuses loss" expect_exit 2 "no --lossy" "$wsan" explore levels --scenario c5.json --reduction dpor --lossy
check "explore refuses --max-drops without --lossy" expect_exit 2 "needs --lossy" "$wsan" explore levels --scenario "$root/scenarios/grid3x3.json" --max-drops 1
check "navigate refuses a bad dead fraction" expect_exit 2 "dead-fraction" "$wsan" navigate --scenario "$root/scenarios/demo_uniform_400.json" --control distributed --dead-fraction 2
check "navigate refuses a negative step" expect_exit 2 "--step: must be >= 0, got -1" "$wsan" navigate --scenario "$root/scenarios/demo_uniform_400.json" --step -1
check "navigate refuses an exponent below 1" expect_exit 2 "--exponent: must be >= 1, got 0.5" "$wsan" navigate --scenario "$root/scenarios/demo_uniform_400.json" --exponent 0.5
check "navigate refuses fewer than 3 ring listeners" expect_exit 2 "at least 3 ring listeners" "$wsan" navigate --scenario "$root/scenarios/demo_uniform_400.json" --listeners 2
check "navigate needs positions" expect_exit 1 "c5.json: navigate needs node positions" "$wsan" navigate --scenario c5.json

# Bad input: a clear error naming the problem, a non-zero exit, and no half-written output.
echo '{"width":10,"height":10,"rc":3,"ra":4,"nodes":[{"id":0,"x":1,"y":1}],"targets":[0]}' >bad_ra.json
check "ra < 2rc rejected" expect_exit 1 "ra: .*Assumption 4" "$wsan" levels --scenario bad_ra.json --out never.csv
check "no output file on error" test ! -e never.csv
echo '{"width":10,"height":10,"rc":3,"nodes":[{"id":0,"x":1,"y":1}],"targets":[0],"tragets":[0]}' >typo.json
check "unknown key warns" expect_exit 0 "unknown key \"tragets\"" "$wsan" levels --scenario typo.json
check "unknown key fails with --strict" expect_exit 1 "unknown key \"tragets\"" "$wsan" levels --scenario typo.json --strict
printf '{"nodes":[{"id":0,' >trunc.json
check "truncated JSON" expect_exit 1 "not valid JSON" "$wsan" levels --scenario trunc.json
head -c 3000 /dev/urandom >garbage.json
check "garbage file" expect_exit 1 "not valid JSON" "$wsan" levels --scenario garbage.json
check "missing file" expect_exit 1 "cannot open" "$wsan" levels --scenario nope.json
echo '{"nodes":2,"edges":[[0,1]]}' >notarget.json
check "levels needs a target" expect_exit 1 "at least one target" "$wsan" levels --scenario notarget.json
check "bad delay" expect_exit 2 "delay" "$wsan" levels --scenario s.json --driver async --delay uniform:3,1
check "bad loss" expect_exit 2 "loss" "$wsan" levels --scenario s.json --driver async --loss 1.5
check "bad driver" expect_exit 2 "driver" "$wsan" levels --scenario s.json --driver quantum
check "bad layout" expect_exit 2 "layout" "$wsan" deploy --layout hex --out x.json
check "too many targets" expect_exit 2 "exceeds" "$wsan" deploy --nodes 5 --targets 6 --out x.json
check "deploy ra < 2rc" expect_exit 2 "Assumption 4" "$wsan" deploy --rc 10 --ra 15 --out x.json
# Drawings: wsan render with a mission, holes and a patched scenario; bad side files are named.
"$wsan" deploy --nodes 60 --width 400 --height 300 --rc 70 --connected --ugvs 1 --seed 1 --out rm.json >/dev/null
"$wsan" navigate --scenario rm.json --control distributed --trace rm_t.csv --triplets rm_p.csv >/dev/null
check "render draws a mission" bash -c "'$wsan' render --scenario rm.json --trace rm_t.csv --triplets rm_p.csv --out rm.svg >rm.txt && grep -qx nodes=60 rm.txt && python3 -c \"
import xml.dom.minidom as m
d = m.parse('rm.svg')
g = {e.getAttribute('class'): e for e in d.getElementsByTagName('g')}
assert {'edges', 'nodes', 'targets', 'triplets', 'trajectory', 'minima', 'holes', 'patch', 'obstacles'} <= set(g), sorted(g)
assert len(g['nodes'].getElementsByTagName('circle')) == 60
assert len(g['trajectory'].getElementsByTagName('polyline')) == 1
assert all(c.hasAttribute('data-level') for c in g['nodes'].getElementsByTagName('circle'))
\""
"$wsan" deploy --nodes 300 --width 450 --height 340 --rc 45 --connected --holes 2 --hole-radius 45 --seed 2 --out rh.json >/dev/null
"$wsan" holes --scenario rh.json --out rh_holes.json >/dev/null
"$wsan" patch --scenario rh.json --ugvs 2 --out rh_patched.json >rh_patch.txt
check "render draws holes, coverage and patch nodes" bash -c "'$wsan' render --scenario rh.json --holes rh_holes.json --coverage --out rh.svg >/dev/null && '$wsan' render --scenario rh_patched.json --coverage --out rhp.svg >/dev/null && python3 -c \"
import xml.dom.minidom as m
g = {e.getAttribute('class'): e for e in m.parse('rh.svg').getElementsByTagName('g')}
assert len(g['holes'].getElementsByTagName('polygon')) >= 2 and len(g['coverage'].getElementsByTagName('circle')) > 250
p = {e.getAttribute('class'): e for e in m.parse('rhp.svg').getElementsByTagName('g')}
added = int([l for l in open('rh_patch.txt') if l.startswith('added=')][0].split('=')[1])
assert added > 0 and len(p['patch'].getElementsByTagName('rect')) == added, added
\""
printf 'step,x,y\n0,1,2\n1,abc,3\n' >bad_trace.csv
check "render names a malformed trace line" expect_exit 1 "bad_trace.csv:3: x: expected a finite number" "$wsan" render --scenario rm.json --trace bad_trace.csv --out never.svg
printf 'phase,A,B,C,level_A,level_B,level_C,stop_x,stop_y\n1,none,999,none,,1,,1,1\n' >bad_trip.csv
check "render names a triplet node that does not exist" expect_exit 1 "bad_trip.csv:2: B: node 999 is not in the scenario" "$wsan" render --scenario rm.json --triplets bad_trip.csv --out never.svg
check "view needs exactly one source" expect_exit 2 "exactly one of" "$wsan" view --scenario rm.json --out never.html
check "no drawing written on error" test ! -e never.svg -a ! -e never.html

# Faults on the command line: crashes during level assignment, loss in the election.
check "levels --crashes reports stale levels against the survivors" bash -c "'$wsan' levels --scenario '$root/scenarios/demo_uniform_400.json' --driver async --crashes 30 >lc.txt && grep -qx crashed=30 lc.txt && grep -q '^stale=' lc.txt && grep -q '^matches_survivors=' lc.txt"
check "levels --crashes needs the async driver" expect_exit 2 "needs --driver async" "$wsan" levels --scenario "$root/scenarios/demo_uniform_400.json" --crashes 3
check "elect --loss needs the async driver" expect_exit 2 "needs --driver async" "$wsan" elect --scenario "$root/scenarios/demo_uniform_400.json" --all --driver rounds --loss 0.1

check "prove: SIGINT keeps the completed sizes, --resume gives the same table" bash -c "'$wsan' prove levels --max-nodes 6 --out pi.csv >pi.txt 2>pi.err & pid=\$!; for i in \$(seq 1200); do test -s pi.csv.n5.part && break; sleep 0.05; done; kill -INT \$pid; wait \$pid; [[ \$? == 130 ]] || exit 1; test -s pi.csv.n5.part && test ! -e pi.csv && '$wsan' prove levels --max-nodes 6 --out pi.csv --resume >pr.txt 2>/dev/null && grep -q '^resumed_sizes=[1-6]$' pr.txt && '$wsan' prove levels --max-nodes 6 --out pd.csv >pd.txt && cmp <(grep ^row pr.txt | sed 's/ seconds=[^ ]*//') <(grep ^row pd.txt | sed 's/ seconds=[^ ]*//') && test ! -e pi.csv.n5.part && [[ \$(wc -l <pi.csv) == \$(wc -l <pd.csv) ]]"
check "prove --resume refuses checkpoints made with other settings (issue #20, item 10)" bash -c "'$wsan' prove levels --max-nodes 6 --out pm.csv >/dev/null 2>&1 & pid=\$!; for i in \$(seq 1200); do test -s pm.csv.n3.part && break; sleep 0.05; done; kill -INT \$pid; wait \$pid; test -s pm.csv.n3.part && head -1 pm.csv.n3.part | grep -qx '# wsan prove settings: semantics=unordered reduction=noop max_states_per_case=2000000 symmetry=true absorb=false bags=false k=all min_nodes=1 max_nodes=6 shard=0/1' && '$wsan' prove levels --max-nodes 6 --out pm.csv --max-states-per-case 1 --resume >/dev/null 2>pm.err; [[ \$? == 2 ]] && grep -q 'pm.csv.n1.part was made with other settings' pm.err && test ! -e pm.csv"

# Fig. 7.3's ablation: with Algorithm 3's chain of base nodes and its end, the distributed protocol makes the
# centralized plan's choices, so both give the same path on every network; Algorithm 5 as built does not.
check "navigate: distributed --base previous-c --end minimum equals centralized; the default differs somewhere" bash -c "diffs=0; for s in 1 2 3 4 5 6; do '$wsan' deploy --rc 61.80387232371033 --connected --ugvs 1 --seed \$s --out abl\$s.json >/dev/null || exit 1; c=\$('$wsan' navigate --scenario abl\$s.json | grep -E '^(R1|phases|distance)='); a=\$('$wsan' navigate --scenario abl\$s.json --control distributed --base previous-c --end minimum | grep -E '^(R1|phases|distance)='); d=\$('$wsan' navigate --scenario abl\$s.json --control distributed | grep -E '^(R1|phases|distance)='); [[ \$c == \$a ]] || { echo \"seed \$s: \$c vs \$a\"; exit 1; }; [[ \$c == \$d ]] || diffs=\$((diffs + 1)); done; (( diffs > 0 ))"
check "navigate: --base and --end need --control distributed" expect_exit 2 "need --control distributed" "$wsan" navigate --scenario abl1.json --base previous-c

# The comparison report: every figure, self-contained HTML, valid SVG, data with metadata, --only, --resume, SIGINT.
check "report --quick writes every figure" bash -c "'$wsan' report --quick --out rq >rq.txt 2>rq.err && grep -qx figures=14 rq.txt && grep -qx failed_trials=0 rq.txt && test -s rq/index.html && test -s rq/report.md && test -s rq/metadata.json && for f in fig7_1 fig7_2 fig7_3 fig7_4 fig7_5 fig7_6 fig7_7 fig7_8 fig7_9 fig7_11 noise obstacles faults proofs; do test -s rq/data/\$f.csv && test -s rq/data/\$f.json && grep -q \"id=\\\"\$f\\\"\" rq/index.html || { echo missing \$f; exit 1; }; done && grep -q '^verdict.fig7.8=' rq.txt"
check "report: SVGs are valid XML with their layers, HTML has no external resources" python3 -c "
import glob, json, re, sys, xml.dom.minidom as m
svgs = glob.glob('rq/*.svg')
assert len(svgs) >= 13, svgs
for f in svgs: m.parse(f)
d = open('rq/fig7_11.svg').read()
assert 'class=\"holes\"' in d and 'class=\"patch\"' in d and '<rect data-id=' in d, 'patch layer'
assert 'class=\"trajectory\"' in open('rq/fig7_1.svg').read()
h = open('rq/index.html').read()
assert h.count('<svg') == len(svgs), (h.count('<svg'), len(svgs))
assert not re.search(r'<script|<link|src=\"http|href=\"http', h), 'external resource'
meta = json.load(open('rq/metadata.json'))
assert meta['seed'] == 1 and meta['quick'] is True and meta['git_revision'] and len(meta['figures']) == 14
"
check "report: every relative link of index.html resolves inside the report (the proofs' claim pages are copied)" python3 -c "
import os, re
h = open('rq/index.html').read()
links = re.findall(r'href=\"([^\"#]+)', h)
assert any(l.startswith('proofs/claims/') for l in links), 'no claim page linked'
missing = [l for l in links if not os.path.exists(os.path.join('rq', l))]
assert not missing, missing
"
check "report --resume reuses every figure" bash -c "'$wsan' report --quick --resume --out rq >rr.txt 2>/dev/null && grep -qx resumed=14 rr.txt && cmp <(grep ^verdict rq.txt) <(grep ^verdict rr.txt)"
check "report: the reproduce lines of fig7.3, 7.4, 7.5 and 7.6 regenerate their trial" python3 "$root/tests/report_reproduce.py" "$wsan" rq rrepro
check "report: the reproduce check fails on a line whose --rc is 2 % off" bash -c "! python3 '$root/tests/report_reproduce.py' '$wsan' rq rrepro_round --perturb-rc >/dev/null"
check "report --only reruns one figure and keeps the other thirteen in the documents" bash -c "cp -r rq rk && '$wsan' report --quick --only fig7.6 --out rk >rk.txt 2>/dev/null && grep -qx figures=14 rk.txt && grep -qx kept=13 rk.txt && test \$(grep -c '<h2' rk/index.html) -eq \$(grep -c '<h2' rq/index.html) && cmp <(grep ^verdict rq.txt | sort) <(grep ^verdict rk.txt | sort) && python3 -c 'import json; assert len(json.load(open(\"rk/metadata.json\"))[\"figures\"]) == 14'"
check "report --only runs one figure" bash -c "'$wsan' report --quick --only fig7.8 --out ro >ro.txt 2>/dev/null && grep -qx figures=1 ro.txt && test -s ro/data/fig7_8.csv && test ! -e ro/data/fig7_2.csv"
check "report: OMPL's figures are reproducible (the same seed, the same RRT* lengths; --threads 2 and 1)" bash -c "'$wsan' report --quick --only obstacles --out ro1 >/dev/null 2>&1 && '$wsan' report --quick --only obstacles --threads 1 --out ro2 >/dev/null 2>&1 && cmp ro1/data/obstacles_trials.csv ro2/data/obstacles_trials.csv"
check "report --only refuses an unknown figure" expect_exit 2 "unknown figure" "$wsan" report --only fig9.9 --out rbad
check "report: another seed gives other networks, the same seed the same table" bash -c "'$wsan' report --quick --only fig7.5 --seed 7 --out rs1 >/dev/null 2>&1 && '$wsan' report --quick --only fig7.5 --seed 7 --threads 1 --out rs2 >/dev/null 2>&1 && cmp rs1/data/fig7_5.csv rs2/data/fig7_5.csv && ! cmp -s rs1/data/fig7_5.csv rq/data/fig7_5.csv"
# Report shards (docs/cluster.md): GNU parallel runs three, merge writes the report from their trials; the
# data are those of the unsharded run, file for file; every way a set of shards can be wrong is refused.
if command -v parallel >/dev/null; then
  check "report --shard I/3 by GNU parallel, merged: every data file equals the unsharded report's" bash -c "parallel -j \$(nproc) '$wsan' report --quick --threads 1 --shard {}/3 --out rsh ::: 0 1 2 >/dev/null 2>&1 && '$wsan' report merge rsh/shard-0.json rsh/shard-1.json rsh/shard-2.json --out rmg >rmg.txt 2>/dev/null && grep -qx figures=14 rmg.txt && grep -qx merged_shards=3 rmg.txt && cmp <(grep ^verdict rq.txt) <(grep ^verdict rmg.txt) && for f in rq/data/*.csv; do cmp \$f rmg/data/\$(basename \$f) || exit 1; done && grep -q 'as 3 shards' rmg/report.md && test ! -e rsh/.shard-0-scratch"
fi
check "report --shard writes its trials, not a report" bash -c "'$wsan' report --quick --only fig7.5 --shard 1/2 --out rsh2 >rsh2.txt 2>/dev/null && grep -qx shard=1/2 rsh2.txt && test -s rsh2/shard-1.json && test ! -e rsh2/index.html && test ! -e rsh2/data"
"$wsan" report --quick --only fig7.5 --shard 0/2 --out rsh2 >/dev/null 2>&1
check "report merge of both halves of --only fig7.5 equals the unsharded figure" bash -c "'$wsan' report merge rsh2/shard-0.json rsh2/shard-1.json --out rmg2 >/dev/null 2>&1 && cmp rmg2/data/fig7_5_trials.csv rq/data/fig7_5_trials.csv && cmp rmg2/data/fig7_5.csv rq/data/fig7_5.csv"
check "report merge refuses a missing shard" expect_exit 1 "1 of 2 shards missing (shard 0)" "$wsan" report merge rsh2/shard-1.json --out rbad
check "report merge refuses one shard twice" expect_exit 1 "are both shard 1/2" "$wsan" report merge rsh2/shard-1.json rsh2/shard-1.json --out rbad
"$wsan" report --quick --only fig7.5 --seed 9 --shard 0/2 --out rsh9 >/dev/null 2>&1
check "report merge refuses shards made with other settings" expect_exit 1 "made with other settings" "$wsan" report merge rsh9/shard-0.json rsh2/shard-1.json --out rbad
"$wsan" report --quick --only fig7.5 --shard 0/3 --out rsh3 >/dev/null 2>&1
check "report merge refuses shards of another count" expect_exit 1 "is shard 0/3" "$wsan" report merge rsh2/shard-1.json rsh3/shard-0.json --out rbad
python3 -c "
import json; j = json.load(open('rsh2/shard-0.json')); b = next(iter(j['batches'].values())); b['trials'].pop(); json.dump(j, open('rdrop.json', 'w'))"
check "report merge refuses a shard that lost a trial" expect_exit 1 "is missing" "$wsan" report merge rdrop.json rsh2/shard-1.json --out rbad
python3 -c "
import json; j = json.load(open('rsh2/shard-0.json')); b = next(iter(j['batches'].values())); b['trials'][0][0] += 1; json.dump(j, open('rmove.json', 'w'))"
check "report merge refuses a trial in the wrong shard" expect_exit 1 "does not belong to shard 0/2" "$wsan" report merge rmove.json rsh2/shard-1.json --out rbad
printf 'garbage' >rgarbage.json
check "report merge refuses a file that is not a shard" expect_exit 1 "rgarbage.json: not a wsan report shard" "$wsan" report merge rgarbage.json --out rbad
check "report --shard 2/2 is a usage error" expect_exit 2 "expected I/N with 0 <= I < N" "$wsan" report --quick --shard 2/2 --out rbad
check "report --shard with --resume is refused" expect_exit 2 "a shard is rerun whole" "$wsan" report --quick --shard 0/2 --resume --out rbad
check "no half-written report from a refused merge" test ! -e rbad/index.html
check "report: SIGINT leaves only complete files, --resume continues" bash -c "'$wsan' report --trials 300 --out ri >/dev/null 2>ri.err & pid=\$!; sleep 2; kill -INT \$pid; wait \$pid; code=\$?; [[ \$code == 130 ]] || { echo exit \$code; exit 1; }; grep -q 'rerun with --resume' ri.err && ! find ri -name '*.tmp.*' | grep -q . && test ! -e ri/index.html && for j in ri/data/*.json; do python3 -c 'import json,sys,os; j=json.load(open(sys.argv[1])); sys.exit(0 if all(os.path.getsize(\"ri/\"+s) > 0 for s in j[\"svgs\"]) else 1)' \$j || exit 1; done && '$wsan' report --trials 300 --resume --only fig7.1 --out ri >rir.txt 2>/dev/null && grep -qx resumed=1 rir.txt"
check "no stray files" bash -c "! ls | grep -q '\.tmp\.'"

echo "failures=$fails"
[[ $fails == 0 ]]
