#!/usr/bin/env bash
# hw_test.sh WSAN WORKDIR — the hardware stack end to end against its emulators (`wsan hw emulate`):
# the navigation over TCP reaches the destination and ends with STOP, ENABLE 0, CLOSE and no protocol
# violation; over a pseudo-terminal "serial port", SIGINT during the run still stops and closes the robot.
set -uo pipefail
wsan=$(realpath "$1") work=$2
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
lab=$root/hw_adapter/labs/emulated_lab.json
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fails=0
check() { local name=$1; shift; if "$@"; then echo "ok   $name"; else echo "FAIL $name"; fails=$((fails + 1)); fi; }
start_emulator() {  # start_emulator OUT: runs wsan hw emulate --once in the background, waits for its ports
  "$wsan" hw emulate --lab "$lab" --once --seconds 120 >"$1" 2>"$1.err" &
  emu=$!
  for _ in $(seq 100); do grep -q '^listeners=' "$1" 2>/dev/null && return 0; sleep 0.05; done
  echo "emulator did not start: $(cat "$1.err")"; return 1
}

start_emulator emu1.txt
"$wsan" hw navigate --robot "tcp:$(grep ^robot_tcp= emu1.txt | cut -d= -f2)" --listeners "$(grep ^listeners= emu1.txt | cut -d= -f2)" \
  --lab "$lab" --log log >nav1.txt 2>nav1.err
nav=$?
wait $emu; emu_code=$?
val() { grep "^$1=" "$2" | head -1 | cut -d= -f2-; }
check "navigate over TCP reaches the destination" bash -c "[[ $nav == 0 ]] && grep -qx reached=true nav1.txt"
check "the robot is stopped and closed, with no protocol violation" bash -c "[[ $emu_code == 0 ]] && grep -qx 'last_commands=STOP,ENABLE 0,CLOSE' emu1.txt && grep -qx closed=true emu1.txt && grep -qx total_violations=0 emu1.txt && grep -qx motors_enabled_at_end=false emu1.txt"
# The lab is the realistic one (a P3-DX's speeds and ramps, listeners streaming all the time): the mission
# must end within 0.6 m of the target beacon (issue #19's bar; the seed's testbed stops within r_c).
# The start node is the lowest level heard within r_c, so a beacon whose horizontal distance from the start is
# within ranging noise of r_c makes the plan a coin flip (CI once ran the other plan, whose last minimum is
# 0.60 m from the target: 0.716 m measured). The lab must keep every beacon clear of that edge.
check "the lab's start is clear of the r_c edge (>= 5 cm from r_c for every beacon), so the plan is fixed" python3 -c "
import json, math
lab = json.load(open('$lab')); s = lab['start']
m = min(abs(math.hypot(b['x'] - s['x'], b['y'] - s['y']) - lab['rc']) for b in lab['beacons'])
print('  closest beacon to the r_c edge:', round(m, 3), 'm'); assert m >= 0.05, m"
check "the mission started at beacon 6 (level 2, lowest id) and ran its two phases" bash -c "grep -qx start_node=6 nav1.txt && grep -qx phases=2 nav1.txt"
check "the emulated robot ends within 0.6 m of the target beacon" python3 -c "
import json, math
lab = json.load(open('$lab')); t = lab['beacons'][lab['target']]
x = float('$(val final_x_mm emu1.txt)') / 1000; y = float('$(val final_y_mm emu1.txt)') / 1000
d = math.hypot(x - t['x'], y - t['y']); print('  distance to the target beacon', round(d, 3), 'm')
assert 'speed_mm_s' not in lab['emulator'] and 'turn_deg_s' not in lab['emulator'], 'the end-to-end lab must be the realistic default'
assert d <= 0.6, d"
check "logs: trajectory, potentials of every listener, one minimum per phase" python3 -c "
import csv
tr = list(csv.DictReader(open('log/trajectory.csv'))); po = list(csv.DictReader(open('log/potentials.csv'))); mi = list(csv.DictReader(open('log/minima.csv')))
assert len(tr) > 3 and len(po) == len(tr)
assert [k for k in po[0] if k.startswith('listener')] == ['listener0', 'listener1', 'listener2', 'listener3', 'listener4']
assert len(mi) == int('$(val phases nav1.txt)') >= 1
ends = [r for i, r in enumerate(po) if i + 1 == len(po) or po[i + 1]['phase'] != r['phase']]
assert all(r['chosen'] == '0' for r in ends), 'each phase ends with the centre listener least'"
check "the listeners' garbage was counted, not fatal" bash -c "(( \$(grep ^listener_garbage= nav1.txt | cut -d= -f2) > 0 ))"

start_emulator emu2.txt
"$wsan" hw navigate --robot "serial:$(grep ^robot_pty= emu2.txt | cut -d= -f2)" --listeners "$(grep ^listeners= emu2.txt | cut -d= -f2)" \
  --lab "$lab" --log log2 >nav2.txt 2>nav2.err &
pid=$!
for _ in $(seq 100); do grep -q 'connected to' nav2.err 2>/dev/null && break; sleep 0.05; done
sleep 6  # a few steps (each is a turn, a 15 cm move at a P3-DX's pace, and fresh readings)
kill -INT $pid
wait $pid; nav2=$?
wait $emu
check "over a pseudo-terminal: connected, then SIGINT exits 130" bash -c "grep -q 'connected to wsan-emulator' nav2.err && [[ $nav2 == 130 ]] && grep -qx reason=interrupted nav2.txt"
check "after SIGINT the robot received STOP, ENABLE 0, CLOSE" bash -c "grep -qx 'last_commands=STOP,ENABLE 0,CLOSE' emu2.txt && grep -qx closed=true emu2.txt && grep -qx total_violations=0 emu2.txt"
# An interrupted run loses nothing: the summary and the logs hold every step measured before SIGINT.
check "after SIGINT the summary and the logs keep the steps measured" python3 -c "
import csv
kv = dict(l.strip().split('=', 1) for l in open('nav2.txt') if '=' in l)
tr = list(csv.DictReader(open('log2/trajectory.csv')))
assert int(kv['logged_steps']) >= 2 and len(tr) == int(kv['logged_steps']), (kv.get('logged_steps'), len(tr))
assert int(kv['listener_lines']) > 0 and kv['plan'] != '0' and kv['handshake'] == 'done', kv"
# What can be refused is refused before anything connects (the robot endpoint below does not exist).
five=serial:/dev/null,serial:/dev/null,serial:/dev/null,serial:/dev/null,serial:/dev/null
touch a_file
check "--log naming a regular file is refused before the robot moves" bash -c "'$wsan' hw navigate --robot tcp:127.0.0.1:1 --listeners $five --lab '$lab' --log a_file 2>e3.txt; [[ \$? == 2 ]] && grep -q 'exists and is not a directory' e3.txt"
check "--step 40, --step inf and --step -1 are refused before the robot moves" bash -c "for s in 40 inf -1; do '$wsan' hw navigate --robot tcp:127.0.0.1:1 --listeners $five --lab '$lab' --step \$s 2>e4.txt; [[ \$? == 2 ]] && grep -q -- '--step' e4.txt || exit 1; done"
# A robot port that accepts the connection and never answers: the handshake fails, and the summary says
# so instead of claiming a shutdown it never sent.
python3 -c "
import socket, time
s = socket.socket(); s.bind(('127.0.0.1', 0)); s.listen(1)
open('silent_port', 'w').write(str(s.getsockname()[1])); c, _ = s.accept(); time.sleep(30)" &
silent=$!
for _ in $(seq 100); do [[ -s silent_port ]] && break; sleep 0.05; done
start_emulator emu3.txt
"$wsan" hw navigate --robot "tcp:127.0.0.1:$(cat silent_port)" --listeners "$(grep ^listeners= emu3.txt | cut -d= -f2)" --lab "$lab" >o5.txt 2>e5.txt
nav5=$?
kill $emu $silent 2>/dev/null; wait $emu $silent 2>/dev/null
check "a run that never completed the handshake does not claim a shutdown" bash -c "[[ $nav5 == 1 ]] && grep -qx 'handshake=not completed' o5.txt && grep -q '^shutdown=none' o5.txt && grep -q 'no ARCOS sync' e5.txt"
check "a wrong number of listener ports is a usage error" bash -c "'$wsan' hw navigate --robot tcp:127.0.0.1:1 --listeners serial:/dev/null --lab '$lab' 2>e.txt; [[ \$? == 2 ]] && grep -q '1 ports given, the lab has 5' e.txt"
check "an unreachable robot is named" bash -c "'$wsan' hw navigate --robot tcp:127.0.0.1:1 --listeners serial:/dev/null,serial:/dev/null,serial:/dev/null,serial:/dev/null,serial:/dev/null --lab '$lab' 2>e2.txt; [[ \$? == 1 ]] && grep -q 'tcp:127.0.0.1:1: connect' e2.txt"

# Denial of service: a client that connects and says nothing is dropped after the handshake timeout, a
# flood of garbage is counted with bounded memory, and --seconds ends the run even while a client holds on.
"$wsan" hw emulate --lab "$lab" --seconds 4 >emu4.txt 2>emu4.err &
emu=$!
for _ in $(seq 100); do grep -q '^robot_tcp=' emu4.txt 2>/dev/null && break; sleep 0.05; done
port4=$(grep ^robot_tcp= emu4.txt | cut -d: -f2)
python3 -c "
import socket, time
g = socket.create_connection(('127.0.0.1', $port4))
g.sendall(bytes([0xfa, 0xfb, 6, 11, 0x3b, 0xc8, 0, 0xd3, 0x3b]) * 200000 + b'garbage' * 100000)  # 2.5 MB: pre-OPEN VEL packets, then garbage
g.close()
s = socket.create_connection(('127.0.0.1', $port4)); time.sleep(8)" 2>/dev/null &
holder=$!
start4=$(date +%s)
wait $emu; emu4=$?
took4=$(( $(date +%s) - start4 ))
kill $holder 2>/dev/null; wait $holder 2>/dev/null
echo "  emulator with --seconds 4: exit $emu4 after $took4 s"
check "a flood is counted in bounded output, a silent client cannot hold the emulator past --seconds" bash -c "
  (( $took4 <= 7 )) && [[ $emu4 == 4 ]] && (( \$(grep -c '^violation=' emu4.txt) <= 40 )) && grep -q '^violation=... and [0-9]* more' emu4.txt && grep -q '^ended_by=' emu4.txt"

echo "failures=$fails"
[[ $fails == 0 ]]
