#!/usr/bin/env bash
# Browser test of `sdg view` (CTest label `browser`): writes the viewers of a
# generated two-sphere sample (Step 4 separates the spheres) and of a
# Poisson-disk cube (Step 7 refuses by four rules), loads them from file:// in
# headless Chromium (Debian's chromium, flags of a closed network) with
# #selftest, which steps through every stage and the filling, clicks, types
# into the find box and lists the refusals, and writes what it saw into the
# page. Checks: every stage draws something different, the faces slider
# changes the picture; picking with depth among what is drawn (the front-most
# point is found, a hidden point is not, a click at the mesh stage on every
# k-th point and face centroid (about 120) never returns a point drawn in a face, the front
# face's centroid returns that face); find (a typed point, edge and face are
# selected and explained, an index out of range is refused); Step 7's
# refusals by rule (the list names every rule that refused in the trace,
# each rule draws and its legend counts exactly the trace's refused
# triangles); the explanations state refusals' deciding numbers; no script
# error or console error. Skips (77) when chromium or
# the viewer page (npm libraries at build time) is missing.
set -u
sdg=$1 sample=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
chromium=$(command -v chromium || true)
if [ -z "$chromium" ]; then echo "SKIP: chromium not installed (tools/setup installs it)"; exit 77; fi
"$sample" even-two-spheres 600 -o "$work/two.xyz" >/dev/null
"$sample" pd-cube 600 -o "$work/cube.xyz" >/dev/null
headless() {  # headless URL OUT [budget ms]
  timeout 90 "$chromium" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --user-data-dir="$work/profile" --enable-logging=stderr --v=0 --virtual-time-budget="${3:-20000}" \
    --dump-dom "$1" >"$2" 2>"$2.err"
}
# The viewer of NAME.xyz, its trace (the same run: sdg is deterministic) and its self-test result.
for name in two cube; do
  if ! "$sdg" view "$work/$name.xyz" -o "$work/$name.html" >"$work/view.out" 2>"$work/view.err"; then
    if grep -q "viewer page .* is missing" "$work/view.err"; then echo "SKIP: $(cat "$work/view.err")"; exit 77; fi
    echo "FAIL: sdg view: $(cat "$work/view.err")"; exit 1
  fi
  cat "$work/view.out"
  if grep -q "http://\|https://" <(grep -o '<script src=[^>]*>\|<link [^>]*href=[^>]*>' "$work/$name.html"); then
    echo "FAIL: the page loads something from the network"; exit 1
  fi
  "$sdg" reconstruct "$work/$name.xyz" -o "$work/$name.off" --trace "$work/$name.jsonl" --quiet >/dev/null ||
    { echo "FAIL: sdg reconstruct $name"; exit 1; }
  headless "file://$work/$name.html#selftest" "$work/$name.dom"
  status=$?
  [ $status -eq 0 ] || { echo "FAIL: chromium exit status $status on $name"; tail -5 "$work/$name.dom.err"; exit 1; }
  if grep -E "CONSOLE.*(Uncaught|Error)|Uncaught " "$work/$name.dom.err"; then echo "FAIL: console errors on $name"; exit 1; fi
done
node - "$work" <<'JS'
const fs = require('fs');
const work = process.argv[2];
let failures = 0;
const fail = (msg) => { console.log('FAIL: ' + msg); failures++; };
const unescape = (s) => s.replace(/&quot;/g, '"').replace(/&lt;/g, '<').replace(/&gt;/g, '>').replace(/&amp;/g, '&');
function selftest(name) {
  const dom = fs.readFileSync(`${work}/${name}.dom`, 'utf8');
  const m = dom.match(/<pre id="selftest-result">([^<]*)<\/pre>/);
  if (!m) { fail(`${name}: no self-test result in the page (the script did not run to its end)`); return null; }
  const r = JSON.parse(unescape(m[1]));
  if (r.errors.length) fail(`${name}: script errors: ` + r.errors.join('; '));
  return r;
}
// Step 7's refused triangles in the trace, each once per refusing rule (what the page lists).
function traceRefusals(name) {
  const seen = new Set(), counts = {};
  for (const line of fs.readFileSync(`${work}/${name}.jsonl`, 'utf8').split('\n')) {
    if (!line) continue;
    const e = JSON.parse(line);
    if (e.step !== 7 || e.verdict === 'accepted' || (e.candidate || []).length !== 3 || e.rule === 'face_exists') continue;
    const key = [...e.candidate].sort((a, b) => a - b).join(' ') + ' ' + e.rule;
    if (seen.has(key)) continue;
    seen.add(key);
    counts[e.rule] = (counts[e.rule] || 0) + 1;
  }
  return counts;
}
function checkPicking(name, r) {
  if (!r.pick.picked || r.pick.picked.kind !== 'point' || r.pick.picked.ids[0] !== r.pick.expected ||
      !r.pick.text.startsWith(`point ${r.pick.expected}: EMST degree`))
    fail(`${name}: click on the front-most point ${r.pick.expected}: ` + JSON.stringify(r.pick).slice(0, 300));
  else console.log(`${name}: click on the front-most point: ` + r.pick.text.split('\n')[0]);
  const hidden = r.pickHidden;
  if (hidden.picked && hidden.picked.kind === 'point' && hidden.picked.ids[0] === hidden.hidden)
    fail(`${name}: a click on the hidden point ${hidden.hidden} (behind the mesh) returned it`);
  else console.log(`${name}: a click on the back-most point ${hidden.hidden} returns ${JSON.stringify(hidden.picked)} in front of it`);
  const mc = r.meshClicks;
  if (!mc || mc.clicks === 0) fail(`${name}: no clicks at the mesh stage`);
  else if (mc.pointsInFaces.length) fail(`${name}: at the mesh a click returned points drawn in a face (not drawn): ${mc.pointsInFaces.slice(0, 10)}`);
  else if (!(mc.kinds.face > 0)) fail(`${name}: no click at the mesh returned a face: ${JSON.stringify(mc)}`);
  else console.log(`${name}: ${mc.clicks} clicks at the mesh (every k-th point and face centroid): ${JSON.stringify(mc.kinds)}, none a point in a face`);
  const pf = r.pickFace;
  const same = (a, b) => a && b && [...a].sort((x, y) => x - y).join(' ') === [...b].sort((x, y) => x - y).join(' ');
  if (!pf.picked || pf.picked.kind !== 'face' || !same(pf.picked.ids, pf.face))
    fail(`${name}: the front face's centroid: ` + JSON.stringify(pf));
}
function checkFind(name, r) {
  const [point, ...rest] = r.find;
  const out = rest.pop();
  if (!point.picked || point.picked.kind !== 'point' || point.picked.ids[0] !== 3 || !point.text.startsWith('point 3: EMST degree'))
    fail(`${name}: find "3": ` + JSON.stringify(point));
  for (const t of rest) {
    const ids = t.typed.split(' ').map(Number), kind = ids.length === 2 ? 'edge' : 'face';
    const sorted = [...ids].sort((a, b) => a - b);
    if (!t.picked || t.picked.kind !== kind || t.picked.ids.join(' ') !== ids.join(' ') ||
        !sorted.every((i) => new RegExp(`\\b${i}\\b`).test(t.text)) || / in no stage and no face/.test(t.text))
      fail(`${name}: find "${t.typed}" (a ${kind} of the mesh): ` + JSON.stringify(t));
  }
  if (JSON.stringify(out.picked) !== JSON.stringify(r.find[r.find.length - 2].picked)) fail(`${name}: find "${out.typed}" changed the selection`);
  if (!/^no point \d+ \(the points are 0 \.\. \d+\)/.test(out.text)) fail(`${name}: find "${out.typed}" out of range: ${out.text}`);
  if (!failures) console.log(`${name}: find: ` + r.find.map((t) => `"${t.typed}" -> ${t.text.slice(0, 60)}`).join(' | '));
}
function checkRefusals(name, r) {
  const expected = traceRefusals(name), rules = Object.keys(expected);
  const listed = r.refusals.options.map((o) => o.split('=')[0]);
  const wantList = ['none', ...rules.sort(), 'all'];
  if ([...listed].sort().join(' ') !== [...wantList].sort().join(' '))
    fail(`${name}: the refusal list ${JSON.stringify(listed)}, the trace refuses by ${JSON.stringify(rules)}`);
  let total = 0;
  for (const rule of rules) {
    const got = r.refusals.rules[rule];
    total += expected[rule];
    if (!got || got.drawn !== expected[rule] || !got.legend.includes(`refused by ${rule.replace(/^rule0?/, 'Rule ')} (`) || !got.legend.includes(` (${expected[rule]})`))
      fail(`${name}: ${rule}: the trace refuses ${expected[rule]} triangles, the page: ` + JSON.stringify(got));
    else console.log(`${name}: ${rule}: ${got.drawn} refused triangles drawn, legend "${got.legend.slice(got.legend.indexOf('refused by'))}"`);
  }
  if (r.refusals.all !== total) fail(`${name}: all rules drew ${r.refusals.all} refused triangles, the trace has ${total}`);
  return rules;
}
const two = selftest('two'), cube = selftest('cube');
if (two) {
  for (const s of two.stages) console.log(`stage ${s.stage}: drawn ${JSON.stringify(s.drawn)}, dark pixels ${s.pixels.dark}`);
  if (two.stages.length !== 8) fail(`expected points, SDG(1..6) and the mesh: ${two.stages.length} stages`);
  const keys = two.stages.map((s) => JSON.stringify(s.drawn) + ' ' + s.pixels.dark);
  if (new Set(keys).size !== keys.length) fail('two stages drew the same');
  if (!(two.stages[1].drawn.edges > 0)) fail('SDG(1) drew no edges');
  if (!(two.stages[4].drawn.deleted > 0)) fail('SDG(4) drew no deleted edge (Step 4 separates the spheres)');
  if (!(two.stages[7].drawn.points === 0)) fail('the mesh stage drew points although every point is in a face');
  const mesh = two.stages[7];
  if (!(mesh.drawn.faces > 0) || !(two.half.drawn.faces > 0 && two.half.drawn.faces < mesh.drawn.faces)) fail('faces slider: ' + JSON.stringify(two.half));
  if (two.half.pixels.dark === mesh.pixels.dark && two.half.pixels.mean === mesh.pixels.mean) fail('half the faces look like all of them');
  checkPicking('two', two); checkFind('two', two); checkRefusals('two', two);
}
if (cube) {
  checkPicking('cube', cube); checkFind('cube', cube);
  const rules = checkRefusals('cube', cube);
  if (!(cube.deciding > 0)) fail('cube: no explanation states a deciding number (e.g. fold_dihedral = X° at I–J < 60° (facepair_anglemin))');
  else console.log(`cube: ${cube.deciding} explanations state a deciding number against its threshold`);
  if (rules.length < 3) fail(`cube: the trace refuses by ${rules.length} rules only (the test wants several): ${rules}`);
}
process.exit(failures ? 1 : 0);
JS
status=$?
[ $status -eq 0 ] || exit $status
# viewer.html#stage=mesh opens at the mesh; #stage=2 at SDG(2).
for hash in "stage=mesh:faces, " "stage=2:SDG(2)"; do
  headless "file://$work/two.html#${hash%%:*}" "$work/dom2.html" 5000
  if ! grep -q "${hash#*:}" <(grep -o '<h1 id="title">[^<]*</h1>\|<div id="counts">[^<]*</div>' "$work/dom2.html"); then
    echo "FAIL: #${hash%%:*} did not open at that stage: $(grep -o '<h1 id="title">[^<]*</h1>\|<div id="counts">[^<]*</div>' "$work/dom2.html")"
    exit 1
  fi
  echo "ok: #${hash%%:*} opens at that stage"
done
