// The sdg stage viewer: steps through the point set, SDG(1) .. SDG(6) and the
// triangle filling in insertion order, drawn on a 2-D canvas with the colours
// of `sdg render`; a click explains the point, edge or face under the cursor
// (texts of `sdg explain`, embedded by `sdg view`). Matrices: gl-matrix.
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
  const state = { stage: Math.min(1, stages), faces: faceCount, az: 35, el: 25, zoom: 1, picked: null };
  const drawn = { points: 0, edges: 0, deleted: 0, faces: 0, borders: 0 };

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
      vec3.set(v, P[3 * i] - centre[0], P[3 * i + 1] - centre[1], P[3 * i + 2] - centre[2]);
      vec3.transformMat4(q, v, m);
      screen[3 * i] = canvas.width / 2 + s * q[0];
      screen[3 * i + 1] = canvas.height / 2 - s * q[1];
      screen[3 * i + 2] = q[2] / radius;  // -1 far .. 1 near
    }
  }
  const near = (d) => 0.35 + 0.65 * Math.max(0, Math.min(1, (d + 1) / 2));
  const inStage = (e, k) => k >= 1 && k <= stages && ((E[5 * e + 4] >> (k - 1)) & 1) === 1;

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
  function byDepth(items, depth) { return items.map((x) => [depth(x), x]).sort((p, q) => p[0] - q[0]).map((p) => p[1]); }

  function borderEdges(count) {
    const seen = new Map();
    for (let f = 0; f < count; f++) for (let j = 0; j < 3; j++) {
      const a = F[3 * f + j], b = F[3 * f + (j + 1) % 3];
      const key = a < b ? a + ' ' + b : b + ' ' + a;
      seen.set(key, (seen.get(key) || 0) + 1);
    }
    const out = [];
    for (const [key, c] of seen) if (c === 1) out.push(key.split(' ').map(Number));
    return out;
  }

  function draw() {
    project();
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.globalAlpha = 1; ctx.fillStyle = '#ffffff'; ctx.fillRect(0, 0, canvas.width, canvas.height);
    const k = state.stage;
    drawn.points = drawn.edges = drawn.deleted = drawn.faces = drawn.borders = 0;
    if (k === meshStage) {
      const count = Math.min(state.faces, faceCount);
      const order = byDepth([...Array(count).keys()], (f) => screen[3 * F[3 * f] + 2] + screen[3 * F[3 * f + 1] + 2] + screen[3 * F[3 * f + 2] + 2]);
      const m = viewMatrix(), nrm = vec3.create(), u = vec3.create(), w = vec3.create();
      const light = vec3.normalize(vec3.create(), vec3.fromValues(0.35, 0.45, 0.82));
      for (const f of order) {
        const a = F[3 * f], b = F[3 * f + 1], c = F[3 * f + 2];
        vec3.set(u, P[3 * b] - P[3 * a], P[3 * b + 1] - P[3 * a + 1], P[3 * b + 2] - P[3 * a + 2]);
        vec3.set(w, P[3 * c] - P[3 * a], P[3 * c + 1] - P[3 * a + 1], P[3 * c + 2] - P[3 * a + 2]);
        vec3.cross(nrm, u, w); vec3.transformMat4(nrm, nrm, m); vec3.normalize(nrm, nrm);
        const shade = 0.3 + 0.7 * Math.abs(vec3.dot(nrm, light));
        const latest = f === count - 1 && count < faceCount;
        ctx.globalAlpha = 1;
        ctx.fillStyle = latest ? '#ffd400' : `rgb(${120 + 120 * shade | 0},${135 + 115 * shade | 0},${160 + 95 * shade | 0})`;
        ctx.strokeStyle = 'rgba(70,80,90,0.5)'; ctx.lineWidth = 0.4; ctx.setLineDash([]);
        ctx.beginPath(); ctx.moveTo(screen[3 * a], screen[3 * a + 1]); ctx.lineTo(screen[3 * b], screen[3 * b + 1]);
        ctx.lineTo(screen[3 * c], screen[3 * c + 1]); ctx.closePath(); ctx.fill(); ctx.stroke();
        drawn.faces++;
      }
      for (const [a, b] of borderEdges(count)) { line(a, b, colours.border, 2.2, false); drawn.borders++; }
      if (count === faceCount) {  // the defects of the whole mesh (sdg render marks them alike)
        for (const [a, b] of data.folds || []) line(a, b, colours.fold, 2.2, false);
        for (const v of data.bowties || []) {
          ctx.globalAlpha = 1; ctx.strokeStyle = colours.bowtie; ctx.lineWidth = 2.2; ctx.setLineDash([]);
          ctx.beginPath(); ctx.arc(screen[3 * v], screen[3 * v + 1], 4.5, 0, 2 * Math.PI); ctx.stroke();
        }
      }
    } else {
      for (let i = 0; i < n; i++) { dot(i, k === 0 ? 1.8 : 1.1, '#303030'); drawn.points++; }
      const list = [];
      for (let e = 0; e < edgeCount; e++) if (inStage(e, k) || (k >= 2 && inStage(e, k - 1) && !inStage(e, k))) list.push(e);
      for (const e of byDepth(list, (e) => screen[3 * E[5 * e] + 2] + screen[3 * E[5 * e + 1] + 2])) {
        if (inStage(e, k)) { line(E[5 * e], E[5 * e + 1], edgeColour(e, k), E[5 * e + 2] === k && k > 1 ? 1.7 : 1.0, false); drawn.edges++; }
        else { line(E[5 * e], E[5 * e + 1], colours.deleted, 1.4, true); drawn.deleted++; }
      }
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
    else { ctx.strokeStyle = '#ff00c0'; ctx.lineWidth = 3; ctx.beginPath(); p.ids.forEach((v, i) => (i ? ctx.lineTo : ctx.moveTo).call(ctx, screen[3 * v], screen[3 * v + 1])); if (p.kind === 'face') ctx.closePath(); ctx.stroke(); }
  }

  function legendEntries(k) {
    if (k === 0) return [['#303030', 'point']];
    if (k === meshStage) return [['#b4c3d7', 'face (shaded)'], [colours.border, 'border edge (one face)'], ['#ffd400', 'the face inserted last']];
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
    return out;
  }
  let legendStage = null;
  function updatePanel() {
    const k = state.stage;
    document.getElementById('title').textContent = data.titles[k === meshStage ? 7 : k];
    document.getElementById('caption').textContent = data.captions[k === meshStage ? 7 : k];
    document.getElementById('counts').textContent = k === meshStage
      ? `${drawn.faces} of ${faceCount} faces, ${drawn.borders} border edges`
      : k === 0 ? `${n} points` : `${drawn.edges} edges` + (drawn.deleted ? `, ${drawn.deleted} deleted` : '');
    document.getElementById('fill-row').style.visibility = k === meshStage ? 'visible' : 'hidden';
    if (legendStage !== k) {
      legendStage = k;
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

  // Picking: the nearest point (6 px), else the nearest drawn edge (4 px), else the nearest face under the cursor.
  function pickAt(x, y) {
    const k = state.stage;
    let best = null, bestD = 36;
    for (let i = 0; i < n; i++) {
      const d = (screen[3 * i] - x) ** 2 + (screen[3 * i + 1] - y) ** 2;
      if (d < bestD) bestD = d, best = { kind: 'point', ids: [i] };
    }
    if (!best && k >= 1 && k !== meshStage) {
      bestD = 16;
      for (let e = 0; e < edgeCount; e++) {
        if (!inStage(e, k) && !(k >= 2 && inStage(e, k - 1))) continue;
        const a = E[5 * e], b = E[5 * e + 1];
        const ax = screen[3 * a], ay = screen[3 * a + 1], dx = screen[3 * b] - ax, dy = screen[3 * b + 1] - ay;
        const t = Math.max(0, Math.min(1, ((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy || 1)));
        const d = (ax + t * dx - x) ** 2 + (ay + t * dy - y) ** 2;
        if (d < bestD) bestD = d, best = { kind: 'edge', ids: [a, b] };
      }
    }
    if (!best && k === meshStage) {
      let depth = -Infinity;
      for (let f = 0; f < Math.min(state.faces, faceCount); f++) {
        const v = [F[3 * f], F[3 * f + 1], F[3 * f + 2]];
        const s = v.map((i) => [screen[3 * i], screen[3 * i + 1]]);
        const side = (p, q) => (q[0] - p[0]) * (y - p[1]) - (q[1] - p[1]) * (x - p[0]);
        const d1 = side(s[0], s[1]), d2 = side(s[1], s[2]), d3 = side(s[2], s[0]);
        if (!((d1 >= 0 && d2 >= 0 && d3 >= 0) || (d1 <= 0 && d2 <= 0 && d3 <= 0))) continue;
        const z = v.reduce((acc, i) => acc + screen[3 * i + 2], 0);
        if (z > depth) depth = z, best = { kind: 'face', ids: v };
      }
    }
    state.picked = best;
    document.getElementById('explain').textContent = best ? explanation(best) : 'Nothing here.';
    if (best && packed && !data.explain)
      explainReady.then(() => { if (state.picked === best) document.getElementById('explain').textContent = explanation(best); });
    draw();
    return best;
  }
  function explanation(p) {
    if (packed && !data.explain) return 'unpacking the explanations …';
    const ids = p.kind === 'point' ? p.ids : [...p.ids].sort((a, b) => a - b);
    const key = ids.join(' ');
    const table = data.explain ? data.explain[p.kind] : null;
    if (table && table[key]) return table[key];
    if (p.kind === 'point') {
      const i = ids[0];
      return `point ${i}: (${P[3 * i]}, ${P[3 * i + 1]}, ${P[3 * i + 2]})` + (data.explain ? '' : '\n(no trace embedded: sdg view … --trace T)');
    }
    return `${p.kind} ${key}` + (data.explain ? ': not in the trace' : '\n(no trace embedded: sdg view … --trace T)');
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
    stages, faceCount, meshStage, setStage, setFaces, pickAt,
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
    setStage(1);
    const [x, y] = window.sdgViewer.screenOf(0);
    const picked = pickAt(x, y);
    result.pick = { picked, text: document.getElementById('explain').textContent };
    const pre = document.createElement('pre');
    pre.id = 'selftest-result';
    pre.textContent = JSON.stringify(result);
    document.body.append(pre);
  });
})();
