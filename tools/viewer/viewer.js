// The sdg stage viewer: steps through the point set, SDG(1) .. SDG(6) and the
// triangle filling in insertion order, drawn on a 2-D canvas with the colours
// of `sdg render` (the mesh hides what lies behind it, unless x-ray); a click
// explains the point, edge or face under the cursor, picked with depth among
// what is drawn (texts of `sdg explain`, embedded by `sdg view`); an index
// typed in is found; Step 7's refused edge pairs are shown by rule.
// Matrices: gl-matrix.
(function () {
  'use strict';
  const errors = [];
  window.addEventListener('error', (e) => errors.push(String(e.message)));
  const { mat4, vec3 } = glMatrix;
  const data = JSON.parse(document.getElementById('sdg-data').textContent);
  // The explanations come packed (gzip, base64: explain_gz) and are unpacked
  // once the page is up; a click before that says so and is answered after.
  const packed = data.explain_gz;
  delete data.explain_gz;
  const explainReady = !packed ? Promise.resolve() : (async () => {
    const bytes = Uint8Array.from(atob(packed), (c) => c.charCodeAt(0));
    const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream('gzip'));
    data.explain = JSON.parse(await new Response(stream).text());
  })().catch((e) => errors.push('explanations: ' + e));
  const P = data.points, n = P.length / 3;
  const E = data.edges;            // flat: a, b, step, features, stage mask (bit k-1: in SDG(k))
  const F = data.faces;            // flat: a, b, c in insertion order
  const edgeCount = E.length / 5, faceCount = F.length / 3;
  const stages = data.stages;      // number of SDG stages present
  const meshStage = data.has_mesh ? stages + 1 : -1;
  const colours = data.colours;
  document.getElementById('rules').textContent = 'rules: ' + (data.rules || 'not recorded (no trace)') +
    '; readings: ' + (data.readings || 'not recorded (no trace)');
  const canvas = document.getElementById('scene');
  const ctx = canvas.getContext('2d');
  const state = { stage: Math.min(1, stages), faces: faceCount, az: 35, el: 25, zoom: 1, picked: null, target: null, occlude: true, refused: 'none' };
  const drawn = { points: 0, edges: 0, deleted: 0, faces: 0, borders: 0, refusals: 0, occluders: 0 };

  let lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < n; i++) for (let c = 0; c < 3; c++) {
    lo[c] = Math.min(lo[c], P[3 * i + c]); hi[c] = Math.max(hi[c], P[3 * i + c]);
  }
  if (n === 0) lo = [0, 0, 0], hi = [1, 1, 1];
  const centre = vec3.fromValues((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2);
  const radius = Math.max(1e-300, vec3.distance(vec3.fromValues(lo[0], lo[1], lo[2]), vec3.fromValues(hi[0], hi[1], hi[2])) / 2);

  // Camera as in `sdg render`: rows right, up, towards, about the up axis the
  // page was written with (data.up: 0 x, 1 y, 2 z; chosen from the data).
  const upAxis = data.up === undefined ? 2 : data.up;
  function viewMatrix() {
    const az = state.az * Math.PI / 180, el = state.el * Math.PI / 180;
    const slots = [  // the columns in the frame whose third axis is up
      [-Math.sin(az), -Math.sin(el) * Math.cos(az), Math.cos(el) * Math.cos(az)],
      [Math.cos(az), -Math.sin(el) * Math.sin(az), Math.cos(el) * Math.sin(az)],
      [0, Math.cos(el), Math.sin(el)]];
    const c = (w) => slots[(w - upAxis + 5) % 3];  // world axis w is slot (w - up - 1) mod 3
    const m = mat4.create();
    mat4.set(m, ...c(0), 0, ...c(1), 0, ...c(2), 0, 0, 0, 0, 1);
    return m;
  }
  let screen = new Float64Array(3 * n);
  function project() {
    const m = viewMatrix(), v = vec3.create(), q = vec3.create();
    const s = state.zoom * 0.48 * Math.min(canvas.width, canvas.height) / radius;
    for (let i = 0; i < n; i++) {
      const o = state.target || centre;
      vec3.set(v, P[3 * i] - o[0], P[3 * i + 1] - o[1], P[3 * i + 2] - o[2]);
      vec3.transformMat4(q, v, m);
      screen[3 * i] = canvas.width / 2 + s * q[0];
      screen[3 * i + 1] = canvas.height / 2 - s * q[1];
      screen[3 * i + 2] = q[2] / radius;  // -1 far .. 1 near
    }
  }
  const near = (d) => 0.35 + 0.65 * Math.max(0, Math.min(1, (d + 1) / 2));
  const inStage = (e, k) => k >= 1 && k <= stages && ((E[5 * e + 4] >> (k - 1)) & 1) === 1;
  // Lines and points lie a little nearer than the faces at them (the median
  // EMST edge length, in depth units): they stay on top of their own faces,
  // while the far side of a surface stays hidden behind the near side.
  const bias = (() => {
    const lengths = [];
    for (let e = 0; e < edgeCount; e++) if (inStage(e, 1)) {
      const a = E[5 * e], b = E[5 * e + 1];
      lengths.push(Math.hypot(P[3 * a] - P[3 * b], P[3 * a + 1] - P[3 * b + 1], P[3 * a + 2] - P[3 * b + 2]));
    }
    lengths.sort((x, y) => x - y);
    return lengths.length ? 0.4 * lengths[lengths.length >> 1] / radius : 0;
  })();
  const faceDepth = (f) => (screen[3 * F[3 * f] + 2] + screen[3 * F[3 * f + 1] + 2] + screen[3 * F[3 * f + 2] + 2]) / 3;
  const edgeDepth = (a, b) => (screen[3 * a + 2] + screen[3 * b + 2]) / 2 + bias;
  const occluding = () => state.occlude && faceCount > 0 && state.stage !== meshStage;

  function edgeColour(e, k) {
    const step = E[5 * e + 2], features = E[5 * e + 3];
    if (k === 3 && (features & 1)) return colours.ring;
    if (k === 3 && (features & 2)) return colours.path;
    return colours.steps[step] || '#808080';
  }
  function line(a, b, colour, width, dashed) {
    ctx.globalAlpha = near((screen[3 * a + 2] + screen[3 * b + 2]) / 2);
    ctx.strokeStyle = colour; ctx.lineWidth = width; ctx.setLineDash(dashed ? [4, 3] : []);
    ctx.beginPath(); ctx.moveTo(screen[3 * a], screen[3 * a + 1]); ctx.lineTo(screen[3 * b], screen[3 * b + 1]); ctx.stroke();
  }
  function dot(i, r, colour) {
    ctx.globalAlpha = near(screen[3 * i + 2]); ctx.fillStyle = colour;
    ctx.beginPath(); ctx.arc(screen[3 * i], screen[3 * i + 1], r, 0, 2 * Math.PI); ctx.fill();
  }
  function triangle(f, fill, stroke, width) {
    const a = F[3 * f], b = F[3 * f + 1], c = F[3 * f + 2];
    ctx.beginPath(); ctx.moveTo(screen[3 * a], screen[3 * a + 1]); ctx.lineTo(screen[3 * b], screen[3 * b + 1]);
    ctx.lineTo(screen[3 * c], screen[3 * c + 1]); ctx.closePath();
    ctx.fillStyle = fill; ctx.fill();
    if (stroke) { ctx.strokeStyle = stroke; ctx.lineWidth = width; ctx.setLineDash([]); ctx.stroke(); }
  }

  // The face set of the first `count` faces: edges with their face counts, points in a face.
  function meshEdges(count) {
    const seen = new Map();
    for (let f = 0; f < count; f++) for (let j = 0; j < 3; j++) {
      const a = F[3 * f + j], b = F[3 * f + (j + 1) % 3];
      const key = a < b ? a + ' ' + b : b + ' ' + a;
      seen.set(key, (seen.get(key) || 0) + 1);
    }
    return seen;
  }
  function borderEdges(count) {
    const out = [];
    for (const [key, c] of meshEdges(count)) if (c === 1) out.push(key.split(' ').map(Number));
    return out;
  }
  function pointsInFaces(count) {
    const used = new Uint8Array(n);
    for (let i = 0; i < 3 * count; i++) used[F[i]] = 1;
    return used;
  }

  // Step 7's refused edge pairs (data.refusals: a, b, c, rule index, trace line), coloured by rule.
  const R = data.refusals || [], refusalRules = data.refusal_rules || [];
  const ruleColours = ['#e6194b', '#3cb44b', '#4363d8', '#f58231', '#911eb4', '#42d4f4', '#f032e6', '#9a6324', '#800000', '#808000', '#000075', '#a9a9a9'];
  const ruleColour = (r) => ruleColours[r % ruleColours.length];
  function refusalsShown() {
    const out = [];
    if (state.stage !== meshStage || state.refused === 'none') return out;
    for (let i = 0; i < R.length / 5; i++) if (state.refused === 'all' || refusalRules[R[5 * i + 3]] === state.refused) out.push(i);
    return out;
  }

  function draw() {
    project();
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.globalAlpha = 1; ctx.fillStyle = '#ffffff'; ctx.fillRect(0, 0, canvas.width, canvas.height);
    const k = state.stage;
    drawn.points = drawn.edges = drawn.deleted = drawn.faces = drawn.borders = drawn.refusals = drawn.occluders = 0;
    const items = [];  // [depth, draw]: one painter's order
    if (k === meshStage) {
      const count = Math.min(state.faces, faceCount);
      const m = viewMatrix(), nrm = vec3.create(), u = vec3.create(), w = vec3.create();
      const light = vec3.normalize(vec3.create(), vec3.fromValues(0.35, 0.45, 0.82));
      for (let f = 0; f < count; f++) items.push([faceDepth(f), () => {
        const a = F[3 * f], b = F[3 * f + 1], c = F[3 * f + 2];
        vec3.set(u, P[3 * b] - P[3 * a], P[3 * b + 1] - P[3 * a + 1], P[3 * b + 2] - P[3 * a + 2]);
        vec3.set(w, P[3 * c] - P[3 * a], P[3 * c + 1] - P[3 * a + 1], P[3 * c + 2] - P[3 * a + 2]);
        vec3.cross(nrm, u, w); vec3.transformMat4(nrm, nrm, m); vec3.normalize(nrm, nrm);
        const shade = 0.3 + 0.7 * Math.abs(vec3.dot(nrm, light));
        const latest = f === count - 1 && count < faceCount;
        ctx.globalAlpha = 1;
        triangle(f, latest ? '#ffd400' : `rgb(${120 + 120 * shade | 0},${135 + 115 * shade | 0},${160 + 95 * shade | 0})`, 'rgba(70,80,90,0.5)', 0.4);
        drawn.faces++;
      }]);
      const tiny = 1e-9;
      for (const [a, b] of borderEdges(count)) items.push([edgeDepth(a, b) - bias + tiny, () => { line(a, b, colours.border, 2.2, false); drawn.borders++; }]);
      if (count === faceCount) {  // the defects of the whole mesh (sdg render marks them alike)
        for (const [a, b] of data.folds || []) items.push([edgeDepth(a, b) - bias + tiny, () => line(a, b, colours.fold, 2.2, false)]);
        for (const v of data.bowties || []) items.push([screen[3 * v + 2] + 2 * tiny, () => {
          ctx.globalAlpha = 1; ctx.strokeStyle = colours.bowtie; ctx.lineWidth = 2.2; ctx.setLineDash([]);
          ctx.beginPath(); ctx.arc(screen[3 * v], screen[3 * v + 1], 4.5, 0, 2 * Math.PI); ctx.stroke();
        }]);
      }
      const used = pointsInFaces(count);
      for (let i = 0; i < n; i++) if (!used[i]) items.push([screen[3 * i + 2] + bias, () => { dot(i, 1.4, '#303030'); drawn.points++; }]);
    } else {
      for (let i = 0; i < n; i++) items.push([screen[3 * i + 2] + bias, () => { dot(i, k === 0 ? 1.8 : 1.1, '#303030'); drawn.points++; }]);
      for (let e = 0; e < edgeCount; e++) {
        const a = E[5 * e], b = E[5 * e + 1];
        if (inStage(e, k)) items.push([edgeDepth(a, b), () => { line(a, b, edgeColour(e, k), E[5 * e + 2] === k && k > 1 ? 1.7 : 1.0, false); drawn.edges++; }]);
        else if (k >= 2 && inStage(e, k - 1)) items.push([edgeDepth(a, b), () => { line(a, b, colours.deleted, 1.4, true); drawn.deleted++; }]);
      }
      if (occluding()) for (let f = 0; f < faceCount; f++) items.push([faceDepth(f), () => { ctx.globalAlpha = 1; triangle(f, '#ffffff', '#ffffff', 0.8); drawn.occluders++; }]);
    }
    items.sort((p, q) => p[0] - q[0]);
    for (const [, paint] of items) paint();
    for (const i of refusalsShown()) {  // over everything: outlines in the rule's colour
      const a = R[5 * i], b = R[5 * i + 1], c = R[5 * i + 2];
      ctx.globalAlpha = 0.85; ctx.strokeStyle = ruleColour(R[5 * i + 3]); ctx.lineWidth = 1.6; ctx.setLineDash([]);
      ctx.beginPath(); ctx.moveTo(screen[3 * a], screen[3 * a + 1]); ctx.lineTo(screen[3 * b], screen[3 * b + 1]);
      ctx.lineTo(screen[3 * c], screen[3 * c + 1]); ctx.closePath(); ctx.stroke();
      drawn.refusals++;
    }
    drawPicked();
    ctx.globalAlpha = 1;
    updatePanel();
  }

  function drawPicked() {
    const p = state.picked;
    if (!p) return;
    ctx.globalAlpha = 1; ctx.setLineDash([]);
    if (p.kind === 'point') { ctx.strokeStyle = '#ff00c0'; ctx.lineWidth = 2; ctx.beginPath(); ctx.arc(screen[3 * p.ids[0]], screen[3 * p.ids[0] + 1], 6, 0, 2 * Math.PI); ctx.stroke(); }
    else { ctx.strokeStyle = '#ff00c0'; ctx.lineWidth = 3; ctx.beginPath(); p.ids.forEach((v, i) => (i ? ctx.lineTo : ctx.moveTo).call(ctx, screen[3 * v], screen[3 * v + 1])); if (p.kind !== 'edge') ctx.closePath(); ctx.stroke(); }
  }

  function legendEntries(k) {
    if (k === 0) return [['#303030', 'point']];
    if (k === meshStage) {
      const out = [['#b4c3d7', 'face (shaded)'], [colours.border, 'border edge (one face)'], ['#ffd400', 'the face inserted last'], ['#303030', 'point in no face']];
      const counts = new Map();
      for (const i of refusalsShown()) counts.set(R[5 * i + 3], (counts.get(R[5 * i + 3]) || 0) + 1);
      for (const [r, c] of [...counts].sort((x, y) => x[0] - y[0])) out.push([ruleColour(r), `refused by ${data.refusal_titles[r]} (${c})`]);
      return out;
    }
    const names = { 1: 'SDG(1): EMST edge', 2: 'Step 2: leaf extension', 5: 'Step 5: path connection', 6: 'Step 6: associated edge', 7: 'Step 7: closing edge' };
    const out = [], steps = new Set();
    let ring = false, path = false, deleted = false;
    for (let e = 0; e < edgeCount; e++) {
      if (inStage(e, k)) {
        if (k === 3 && (E[5 * e + 3] & 1)) ring = true; else if (k === 3 && (E[5 * e + 3] & 2)) path = true; else steps.add(E[5 * e + 2]);
      } else if (k >= 2 && inStage(e, k - 1)) deleted = true;
    }
    [...steps].sort().forEach((s) => out.push([colours.steps[s], names[s] || 'Step ' + s]));
    if (ring) out.push([colours.ring, 'ring (Definition 1)']);
    if (path) out.push([colours.path, 'path (Definition 2)']);
    if (deleted) out.push([colours.deleted, 'deleted by Step ' + k, true]);
    if (occluding()) out.push(['#dddddd', 'hidden lines removed (by the mesh)']);
    return out;
  }
  let legendKey = null;
  function updatePanel() {
    const k = state.stage;
    document.getElementById('title').textContent = data.titles[k === meshStage ? 7 : k];
    document.getElementById('caption').textContent = data.captions[k === meshStage ? 7 : k];
    document.getElementById('counts').textContent = k === meshStage
      ? `${drawn.faces} of ${faceCount} faces, ${drawn.borders} border edges`
      : k === 0 ? `${n} points` : `${drawn.edges} edges` + (drawn.deleted ? `, ${drawn.deleted} deleted` : '');
    document.getElementById('fill-row').style.visibility = k === meshStage ? 'visible' : 'hidden';
    const key = `${k} ${state.refused} ${state.occlude}`;
    if (legendKey !== key) {
      legendKey = key;
      const legend = document.getElementById('legend');
      legend.replaceChildren(...legendEntries(k).map(([c, label, dashed]) => {
        const div = document.createElement('div'), sw = document.createElement('span');
        sw.className = 'swatch';
        sw.style.background = dashed ? `repeating-linear-gradient(90deg, ${c} 0 5px, transparent 5px 8px)` : c;
        div.append(sw, label);
        return div;
      }));
    }
  }

  // Picking, with depth, among what the frame drew: points (6 px) and edges
  // (4 px) in front of the nearest face under the cursor (a mesh face, or an
  // occluder), the nearest of them first, a point before an edge at its end;
  // else that face when the mesh is drawn; else a refused triangle under the cursor.
  function inside(x, y, a, b, c) {
    const s = [a, b, c].map((i) => [screen[3 * i], screen[3 * i + 1]]);
    const side = (p, q) => (q[0] - p[0]) * (y - p[1]) - (q[1] - p[1]) * (x - p[0]);
    const d1 = side(s[0], s[1]), d2 = side(s[1], s[2]), d3 = side(s[2], s[0]);
    return (d1 >= 0 && d2 >= 0 && d3 >= 0) || (d1 <= 0 && d2 <= 0 && d3 <= 0);
  }
  function segmentDistance2(x, y, a, b) {
    const ax = screen[3 * a], ay = screen[3 * a + 1], dx = screen[3 * b] - ax, dy = screen[3 * b + 1] - ay;
    const t = Math.max(0, Math.min(1, ((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy || 1)));
    return (ax + t * dx - x) ** 2 + (ay + t * dy - y) ** 2;
  }
  function pickAt(x, y) {
    const k = state.stage, mesh = k === meshStage;
    const count = mesh ? Math.min(state.faces, faceCount) : (occluding() ? faceCount : 0);
    let front = -Infinity, frontFace = -1;
    for (let f = 0; f < count; f++)
      if (inside(x, y, F[3 * f], F[3 * f + 1], F[3 * f + 2]) && faceDepth(f) > front) front = faceDepth(f), frontFace = f;
    let best = null, bestScore = -Infinity;
    const offer = (score, element) => { if (score >= front && score > bestScore) bestScore = score, best = element; };
    const used = mesh ? pointsInFaces(count) : null;
    for (let i = 0; i < n; i++) {
      if (used && used[i]) continue;  // points in a face are not drawn on the mesh
      if ((screen[3 * i] - x) ** 2 + (screen[3 * i + 1] - y) ** 2 < 36) offer(screen[3 * i + 2] + 2 * bias, { kind: 'point', ids: [i] });
    }
    if (mesh) {
      for (const [a, b] of borderEdges(count)) if (segmentDistance2(x, y, a, b) < 16) offer(edgeDepth(a, b), { kind: 'edge', ids: [a, b] });
    } else if (k >= 1) {
      for (let e = 0; e < edgeCount; e++) {
        if (!inStage(e, k) && !(k >= 2 && inStage(e, k - 1))) continue;
        const a = E[5 * e], b = E[5 * e + 1];
        if (segmentDistance2(x, y, a, b) < 16) offer(edgeDepth(a, b), { kind: 'edge', ids: [a, b] });
      }
    }
    if (!best && mesh && frontFace >= 0) best = { kind: 'face', ids: [F[3 * frontFace], F[3 * frontFace + 1], F[3 * frontFace + 2]] };
    if (!best) for (const i of refusalsShown()) if (inside(x, y, R[5 * i], R[5 * i + 1], R[5 * i + 2])) {
      best = { kind: 'refused', ids: [R[5 * i], R[5 * i + 1], R[5 * i + 2]], rule: R[5 * i + 3], line: R[5 * i + 4] };
      break;
    }
    select(best);
    return best;
  }
  function select(best) {
    state.picked = best;
    document.getElementById('explain').textContent = best ? explanation(best) : 'Nothing here.';
    if (best && packed && !data.explain)
      explainReady.then(() => { if (state.picked === best) document.getElementById('explain').textContent = explanation(best); });
    draw();
  }
  function explanation(p) {
    if (p.kind === 'refused') {
      const [a, b, c] = p.ids;
      return `triangle ${a} ${b} ${c}: the edge pair at ${a} refused by ${data.refusal_titles[p.rule]} (trace line ${p.line}).\n` +
        `sdg explain TRACE --face ${[a, b, c].sort((x, y) => x - y).join(' ')} tells every decision on it.`;
    }
    if (packed && !data.explain) return 'unpacking the explanations …';
    const ids = p.kind === 'point' ? p.ids : [...p.ids].sort((a, b) => a - b);
    const key = ids.join(' ');
    const table = data.explain ? data.explain[p.kind] : null;
    if (table && table[key]) return table[key];
    if (p.kind === 'point') {
      const i = ids[0];
      return `point ${i}: (${P[3 * i]}, ${P[3 * i + 1]}, ${P[3 * i + 2]})` + (data.explain ? '' : '\n(no trace embedded: sdg view … --trace T)');
    }
    return `${p.kind} ${key}` + (data.explain ? ': in no stage and no face of this page (sdg explain TRACE --' + p.kind + ' ' + key + ' tells its story)' : '\n(no trace embedded: sdg view … --trace T)');
  }

  // Find an index typed in: "12" a point, "12 40" an edge, "1 2 3" a face; it is
  // selected, explained and brought to the middle of the view.
  function find(text) {
    const ids = (String(text).match(/\d+/g) || []).map(Number);
    if (ids.length < 1 || ids.length > 3 || ids.some((i) => i >= n)) {
      document.getElementById('explain').textContent = ids.some((i) => i >= n) ? `no point ${ids.find((i) => i >= n)} (the points are 0 .. ${n - 1})` : 'Type a point (12), an edge (12 40) or a face (1 2 3).';
      return null;
    }
    const picked = { kind: ['point', 'edge', 'face'][ids.length - 1], ids };
    state.target = [0, 1, 2].map((c) => ids.reduce((acc, i) => acc + P[3 * i + c], 0) / ids.length);
    state.zoom = Math.max(state.zoom, 4);
    select(picked);
    return picked;
  }

  // Controls.
  const stageInput = document.getElementById('stage'), facesInput = document.getElementById('faces');
  stageInput.max = String(data.has_mesh ? meshStage : stages);
  stageInput.value = String(state.stage);
  facesInput.max = String(faceCount); facesInput.value = String(faceCount);
  function setStage(k) { state.stage = Math.max(0, Math.min(Number(stageInput.max), k)); stageInput.value = String(state.stage); draw(); }
  function setFaces(m) { state.faces = Math.max(0, Math.min(faceCount, m)); facesInput.value = String(state.faces); draw(); }
  stageInput.addEventListener('input', () => setStage(Number(stageInput.value)));
  // viewer.html#stage=K (0 the points, 1..6 SDG(K)) or #stage=mesh opens at that stage.
  function stageFromHash() {
    const m = /^#stage=(mesh|\d+)$/.exec(location.hash);
    if (!m) return;
    const k = m[1] === 'mesh' ? meshStage : Number(m[1]);
    if (k >= 0) { state.stage = Math.max(0, Math.min(Number(stageInput.max), k)); stageInput.value = String(state.stage); }
  }
  stageFromHash();
  window.addEventListener('hashchange', () => { stageFromHash(); draw(); });
  facesInput.addEventListener('input', () => setFaces(Number(facesInput.value)));
  let timer = null;
  document.getElementById('play').addEventListener('click', () => {
    if (timer) { clearInterval(timer); timer = null; return; }
    if (state.stage !== meshStage) setStage(meshStage);
    if (state.faces >= faceCount) setFaces(0);
    const stepSize = Math.max(1, Math.ceil(faceCount / 200));
    timer = setInterval(() => { setFaces(state.faces + stepSize); if (state.faces >= faceCount) { clearInterval(timer); timer = null; } }, 40);
  });
  const findInput = document.getElementById('find');
  findInput.addEventListener('keydown', (e) => { if (e.key === 'Enter') find(findInput.value); });
  document.getElementById('reset').addEventListener('click', () => { state.target = null; state.zoom = 1; state.az = 35; state.el = 25; draw(); });
  const xray = document.getElementById('xray');
  xray.addEventListener('change', () => { state.occlude = !xray.checked; draw(); });
  const refusedSelect = document.getElementById('refused');
  refusedSelect.replaceChildren(...[['none', 'none'], ...refusalRules.map((r, i) => [r, data.refusal_titles[i]]), ['all', 'all rules']].map(([value, label]) => {
    const o = document.createElement('option'); o.value = value; o.textContent = label; return o;
  }));
  document.getElementById('refused-row').style.display = refusalRules.length ? '' : 'none';
  function setRefused(rule) { state.refused = rule; refusedSelect.value = rule; draw(); }
  refusedSelect.addEventListener('change', () => setRefused(refusedSelect.value));
  let drag = null;
  canvas.addEventListener('mousedown', (e) => { drag = { x: e.offsetX, y: e.offsetY, az: state.az, el: state.el, moved: false }; });
  canvas.addEventListener('mousemove', (e) => {
    if (!drag) return;
    const dx = e.offsetX - drag.x, dy = e.offsetY - drag.y;
    if (Math.abs(dx) + Math.abs(dy) > 3) drag.moved = true;
    state.az = drag.az - dx * 0.5; state.el = Math.max(-89, Math.min(89, drag.el + dy * 0.5)); draw();
  });
  canvas.addEventListener('mouseup', (e) => { if (drag && !drag.moved) pickAt(e.offsetX, e.offsetY); drag = null; });
  canvas.addEventListener('wheel', (e) => { e.preventDefault(); state.zoom *= e.deltaY < 0 ? 1.1 : 1 / 1.1; draw(); }, { passive: false });

  // For tests and scripts: the state, what the last frame drew, and the controls.
  window.sdgViewer = {
    get stage() { return state.stage; }, get faces() { return state.faces; }, drawn, errors,
    stages, faceCount, meshStage, setStage, setFaces, pickAt, find, setRefused, refusalRules,
    setOcclude: (on) => { state.occlude = on; xray.checked = !on; draw(); },
    depthOf: (i) => screen[3 * i + 2],
    screenOf: (i) => [screen[3 * i], screen[3 * i + 1]],
    checksum() {
      const px = ctx.getImageData(0, 0, canvas.width, canvas.height).data;
      let dark = 0, sum = 0;
      for (let i = 0; i < px.length; i += 4) { const v = px[i] + px[i + 1] + px[i + 2]; sum += v; if (v < 600) dark++; }
      return { dark, mean: sum / (px.length / 4) };
    },
  };
  draw();

  // file:///…/viewer.html#selftest: step through every stage and write what was drawn into the page.
  if (location.hash === '#selftest') explainReady.then(() => {
    const result = { stages: [], errors };
    for (let k = 0; k <= Number(stageInput.max); k++) {
      setStage(k);
      result.stages.push({ stage: k, drawn: { ...drawn }, pixels: window.sdgViewer.checksum() });
    }
    if (data.has_mesh) {
      setFaces(Math.floor(faceCount / 2));
      result.half = { drawn: { ...drawn }, pixels: window.sdgViewer.checksum() };
      setFaces(faceCount);
    }
    const text = () => document.getElementById('explain').textContent;
    setStage(1);
    let nearest = 0;  // the front-most point: not hidden behind the mesh
    for (let i = 1; i < n; i++) if (screen[3 * i + 2] > screen[3 * nearest + 2]) nearest = i;
    const [x, y] = window.sdgViewer.screenOf(nearest);
    const picked = pickAt(x, y);
    result.pick = { expected: nearest, picked, text: text() };
    let farthest = 0;  // the back-most point: hidden, so a click there finds something in front of it
    for (let i = 1; i < n; i++) if (screen[3 * i + 2] < screen[3 * farthest + 2]) farthest = i;
    const [fx, fy] = window.sdgViewer.screenOf(farthest);
    result.pickHidden = { hidden: farthest, picked: pickAt(fx, fy) };
    if (data.has_mesh) {
      // At the mesh a click on a point or a face centroid finds a face or an
      // edge, a point only when it lies in no face (those alone are drawn).
      setStage(meshStage);
      const used = pointsInFaces(faceCount);
      const centroid = (f) => [0, 1].map((c) => (screen[3 * F[3 * f] + c] + screen[3 * F[3 * f + 1] + c] + screen[3 * F[3 * f + 2] + c]) / 3);
      const mesh = { clicks: 0, kinds: {}, pointsInFaces: [] };
      const click = (px, py) => {
        const got = pickAt(px, py);
        const kind = got ? got.kind : 'nothing';
        mesh.clicks++; mesh.kinds[kind] = (mesh.kinds[kind] || 0) + 1;
        if (got && got.kind === 'point' && used[got.ids[0]]) mesh.pointsInFaces.push(got.ids[0]);
      };
      const stride = (count) => Math.max(1, Math.ceil(count / 60));  // about 120 clicks (each draws a frame)
      for (let i = 0; i < n; i += stride(n)) click(...window.sdgViewer.screenOf(i));
      for (let f = 0; f < faceCount; f += stride(faceCount)) click(...centroid(f));
      result.meshClicks = mesh;
      let front = 0;
      for (let f = 1; f < faceCount; f++) if (faceDepth(f) > faceDepth(front)) front = f;
      const [cx, cy] = centroid(front);
      result.pickFace = { face: [F[3 * front], F[3 * front + 1], F[3 * front + 2]], picked: pickAt(cx, cy) };
      // Step 7's refusals by rule: the list's entries, and per rule what is drawn and what the legend says.
      result.refusals = { options: [...refusedSelect.options].map((o) => o.value + '=' + o.textContent), rules: {} };
      for (const r of refusalRules) {
        setRefused(r);
        result.refusals.rules[r] = { drawn: drawn.refusals, legend: document.getElementById('legend').textContent };
      }
      setRefused('all');
      result.refusals.all = drawn.refusals;
      setRefused('none');
    }
    // Find through the text box: a point, an edge and a face of the mesh (if any), an index out of range.
    setStage(1);
    const typed = (value) => {
      findInput.value = value;
      findInput.dispatchEvent(new KeyboardEvent('keydown', { key: 'Enter', bubbles: true }));
      return { typed: value, picked: state.picked, text: text().split('\n')[0] };
    };
    result.find = [typed('3')];
    if (data.has_mesh) {
      setStage(meshStage);
      result.find.push(typed(`${F[0]} ${F[1]}`), typed(`${F[0]} ${F[1]} ${F[2]}`));
    }
    result.find.push(typed(String(n + 5)));
    // The explanations state refusals' deciding numbers against their thresholds (sdg explain's texts).
    const texts = data.explain ? [...Object.values(data.explain.edge), ...Object.values(data.explain.face)] : [];
    result.deciding = texts.filter((t) => /_(angle|dihedral) = [0-9.]+° at [0-9–]+ (<|<=|>) [0-9.]+° \((\w+_angle(min|max))\)/.test(t)).length;
    const pre = document.createElement('pre');
    pre.id = 'selftest-result';
    pre.textContent = JSON.stringify(result);
    document.body.append(pre);
  });
})();
