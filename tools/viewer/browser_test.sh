#!/usr/bin/env bash
# Browser test of `sdg view` (CTest label `browser`): writes the viewer of a
# generated two-sphere sample (Step 4 separates the spheres), loads it from
# file:// in headless Chromium (Debian's chromium, flags of a closed network)
# with #selftest, which steps through every stage and the filling and writes
# what each frame drew into the page; checks that every stage draws something
# different, the faces slider changes the picture, a click is explained, and
# that no script error or console error occurred. Skips (77) when chromium or
# the viewer page (npm libraries at build time) is missing.
set -u
sdg=$1 sample=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
chromium=$(command -v chromium || true)
if [ -z "$chromium" ]; then echo "SKIP: chromium not installed (tools/setup installs it)"; exit 77; fi
"$sample" even-two-spheres 600 -o "$work/two.xyz" >/dev/null
if ! "$sdg" view "$work/two.xyz" -o "$work/viewer.html" >"$work/view.out" 2>"$work/view.err"; then
  if grep -q "viewer page .* is missing" "$work/view.err"; then echo "SKIP: $(cat "$work/view.err")"; exit 77; fi
  echo "FAIL: sdg view: $(cat "$work/view.err")"; exit 1
fi
cat "$work/view.out"
if grep -q "http://\|https://" <(grep -o '<script src=[^>]*>\|<link [^>]*href=[^>]*>' "$work/viewer.html"); then
  echo "FAIL: the page loads something from the network"; exit 1
fi
timeout 60 "$chromium" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
  --disable-background-networking --disable-component-update --disable-sync \
  --user-data-dir="$work/profile" --enable-logging=stderr --v=0 --virtual-time-budget=20000 \
  --dump-dom "file://$work/viewer.html#selftest" >"$work/dom.html" 2>"$work/chromium.err"
status=$?
[ $status -eq 0 ] || { echo "FAIL: chromium exit status $status"; tail -5 "$work/chromium.err"; exit 1; }
if grep -E "CONSOLE.*(Uncaught|Error)|Uncaught " "$work/chromium.err"; then echo "FAIL: console errors"; exit 1; fi
node - "$work/dom.html" <<'JS'
const fs = require('fs');
const dom = fs.readFileSync(process.argv[2], 'utf8');
const m = dom.match(/<pre id="selftest-result">([^<]*)<\/pre>/);
if (!m) { console.log('FAIL: no self-test result in the page (the script did not run to its end)'); process.exit(1); }
const unescape = (s) => s.replace(/&quot;/g, '"').replace(/&lt;/g, '<').replace(/&gt;/g, '>').replace(/&amp;/g, '&');
const r = JSON.parse(unescape(m[1]));
let failures = 0;
const fail = (msg) => { console.log('FAIL: ' + msg); failures++; };
if (r.errors.length) fail('script errors: ' + r.errors.join('; '));
for (const s of r.stages) console.log(`stage ${s.stage}: drawn ${JSON.stringify(s.drawn)}, dark pixels ${s.pixels.dark}`);
if (r.stages.length !== 8) fail(`expected points, SDG(1..6) and the mesh: ${r.stages.length} stages`);
const keys = r.stages.map((s) => JSON.stringify(s.drawn) + ' ' + s.pixels.dark);
if (new Set(keys).size !== keys.length) fail('two stages drew the same');
if (!(r.stages[1].drawn.edges > 0)) fail('SDG(1) drew no edges');
if (!(r.stages[4].drawn.deleted > 0)) fail('SDG(4) drew no deleted edge (Step 4 separates the spheres)');
const mesh = r.stages[7];
if (!(mesh.drawn.faces > 0) || !(r.half.drawn.faces > 0 && r.half.drawn.faces < mesh.drawn.faces)) fail('faces slider: ' + JSON.stringify(r.half));
if (r.half.pixels.dark === mesh.pixels.dark && r.half.pixels.mean === mesh.pixels.mean) fail('half the faces look like all of them');
if (!r.pick.picked || r.pick.picked.kind !== 'point' || !/^point 0: EMST degree/.test(r.pick.text)) fail('click on point 0: ' + JSON.stringify(r.pick));
else console.log('click on point 0: ' + r.pick.text.split('\n')[0]);
process.exit(failures ? 1 : 0);
JS
status=$?
[ $status -eq 0 ] || exit $status
# viewer.html#stage=mesh opens at the mesh; #stage=2 at SDG(2).
for hash in "stage=mesh:faces, " "stage=2:SDG(2)"; do
  timeout 60 "$chromium" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --user-data-dir="$work/profile" --virtual-time-budget=5000 \
    --dump-dom "file://$work/viewer.html#${hash%%:*}" >"$work/dom2.html" 2>/dev/null
  if ! grep -q "${hash#*:}" <(grep -o '<h1 id="title">[^<]*</h1>\|<div id="counts">[^<]*</div>' "$work/dom2.html"); then
    echo "FAIL: #${hash%%:*} did not open at that stage: $(grep -o '<h1 id="title">[^<]*</h1>\|<div id="counts">[^<]*</div>' "$work/dom2.html")"
    exit 1
  fi
  echo "ok: #${hash%%:*} opens at that stage"
done
