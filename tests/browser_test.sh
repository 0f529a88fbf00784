#!/usr/bin/env bash
# browser_test.sh WSAN WORKDIR — `wsan view` pages in a real browser (headless Chromium): an explorer
# counterexample stepped through with the page's own buttons, the page state checked after each step, a
# screenshot checked for content, a levels run ending at the BFS levels, and the report's index.html.
set -uo pipefail
wsan=$(realpath "$1") work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work" && work=$PWD || exit 1  # absolute: it goes into file:// URLs
browser=$(command -v chromium || command -v chromium-browser || true)
[[ -n $browser ]] || { echo "FAIL no chromium (scripts/install-deps.sh installs it)"; exit 1; }
fails=0
check() { local name=$1; shift; if "$@"; then echo "ok   $name"; else echo "FAIL $name"; fails=$((fails + 1)); fi; }
chrome() { timeout 120 "$browser" --headless --no-sandbox --disable-gpu --disable-dev-shm-usage --user-data-dir="$work/profile" "$@" 2>/dev/null; }
state() {  # state FILE HASH: the page's <pre id="state"> after load
  chrome --dump-dom "file://$work/$1#$2" | python3 -c 'import sys,re,html; m=re.search(r"<pre id=\"state\">(.*?)</pre>", sys.stdin.read(), re.S); print(html.unescape(m.group(1)) if m else "NO STATE")'
}

export -f chrome state
export browser work
echo '{"width":10,"height":10,"rc":1,"edges":[[0,1],[1,2],[2,3],[3,4],[4,0]],"nodes":5,"targets":[0]}' >c5.json
"$wsan" explore levels --scenario c5.json --lossy --max-drops 1 --counterexample cx.json >cx.txt
"$wsan" view --scenario c5.json --counterexample cx.json --out cx.html >view.txt
check "view writes one self-contained page" bash -c "grep -qx frames=11 view.txt && ! grep -Eq '<script src|<link|https?://[^\"]*\\.js' cx.html"
check "opening at a step shows that state" bash -c "s=\$(state cx.html step=9); grep -qx step=9 <<<\"\$s\" && grep -qx 'label=step 9: drop 4->3 level=1' <<<\"\$s\" && grep -qx inflight=1 <<<\"\$s\""
check "the buttons step through the counterexample" bash -c "s=\$(state cx.html 'step=0&clicks=next,next,next,prev'); grep -qx step=2 <<<\"\$s\" && grep -qx 'levels=0,1,unreached,unreached,unreached' <<<\"\$s\""
check "the last step is the violating state the explorer printed" bash -c "s=\$(state cx.html 'clicks=last'); grep -qx step=10 <<<\"\$s\" && grep -qx \"levels=\$(grep ^final_levels= cx.txt | cut -d= -f2)\" <<<\"\$s\" && grep -qx inflight=0 <<<\"\$s\""
check "the slider is bounded by the run" bash -c "s=\$(state cx.html step=99); grep -qx step=10 <<<\"\$s\""
chrome --screenshot="$work/cx.png" --window-size=900,700 "file://$work/cx.html#step=3" >/dev/null
check "the screenshot shows the network" python3 - <<'PY'
import struct, zlib, sys
data = open('cx.png', 'rb').read()
assert data[:8] == b'\x89PNG\r\n\x1a\n'
w, h = struct.unpack('>II', data[16:24])
pos, idat = 8, b''
while pos < len(data):
    n, kind = struct.unpack('>I4s', data[pos:pos + 8]); body = data[pos + 8:pos + 8 + n]; pos += 12 + n
    if kind == b'IDAT': idat += body
    if kind == b'IHDR': bitdepth, colortype = body[8], body[9]
raw = zlib.decompress(idat)
bpp = {2: 3, 6: 4}[colortype]
stride = w * bpp + 1
colours = set()
for y in range(0, h, 7):
    row = raw[y * stride + 1:(y + 1) * stride]
    for x in range(0, w, 7): colours.add(row[x * bpp:x * bpp + 3])
# filters other than "none" scramble bytes, which only adds distinct values; a blank page stays at ~1
sys.exit(0 if w == 900 and h == 700 and len(colours) > 20 else 1)
PY

"$wsan" deploy --nodes 40 --width 300 --height 200 --rc 70 --connected --targets 2 --seed 4 --out s.json >/dev/null
"$wsan" levels --scenario s.json --driver centralized --out bfs.csv >/dev/null
"$wsan" view --scenario s.json --levels-run --seed 3 --out run.html >/dev/null
check "a levels run ends at the BFS levels" bash -c "s=\$(state run.html clicks=last); want=\$(tail -n +2 bfs.csv | cut -d, -f2 | paste -sd,); grep -qx \"levels=\$want\" <<<\"\$s\" && grep -qx inflight=0 <<<\"\$s\""
# frames hold changes; the player rebuilds frame k from a checkpoint every 128 frames: compare its state at
# frames on both sides of checkpoints with the changes applied from the start here
for k in 1 127 128 129 300; do
  check "a levels run at frame $k shows the changes applied from the start" bash -c "s=\$(state run.html step=$k); python3 - run.html $k \"\$s\" <<'PY'
import json, re, sys
page, k, shown = open(sys.argv[1]).read(), int(sys.argv[2]), sys.argv[3]
data = json.loads(re.search(r'<script type=\"application/json\" id=\"wsan-data\">(.*?)</script>', page, re.S).group(1).replace('<\\\\/', '</'))
f = data['frames']; k = min(k, len(f) - 1)
levels, inflight = list(f[0]['levels']), 0
for fr in f[1:k + 1]:
    for v, l in fr.get('set', []): levels[v] = l
    inflight += len(fr.get('add', [])) - len(fr.get('del', []))
want = {'step': str(k), 'inflight': str(inflight), 'levels': ','.join('unreached' if l is None else str(l) for l in levels)}
got = dict(line.split('=', 1) for line in shown.splitlines() if '=' in line)
sys.exit(0 if all(got.get(a) == b for a, b in want.items()) else print(want, got) or 1)
PY"
done
"$wsan" deploy --nodes 60 --width 400 --height 300 --rc 70 --connected --ugvs 1 --seed 1 --out m.json >/dev/null
"$wsan" navigate --scenario m.json --control distributed --trace t.csv --triplets p.csv >/dev/null
"$wsan" view --scenario m.json --trace t.csv --triplets p.csv --out m.html >/dev/null
check "a mission moves the UGV and lights its actuators" bash -c "s=\$(state m.html clicks=last); grep -q '^ugv=[0-9.-]*,[0-9.-]*$' <<<\"\$s\" && grep -q '^active=[0-9]' <<<\"\$s\" && [[ \$(grep ^ugv= <<<\"\$s\") == ugv=\$(tail -1 t.csv | cut -d, -f2,3) ]]"
"$wsan" report --quick --only fig7.11 --out rep >/dev/null 2>&1
check "the report's page renders its figures offline (Fig. 7.10, 7.11 and 7.11 with the survey placement)" bash -c "chrome --dump-dom file://$work/rep/index.html | grep -c '<svg' | grep -qx 3"

echo "failures=$fails"
[[ $fails == 0 ]]
