// The randcuts viewer: a result's partition function, ranked most consistent
// cuts and segmentations on its mesh, one or two panels side by side. All
// presentation happens here; `randcuts view` only embeds the data.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { LineSegments2 } from 'three/addons/lines/LineSegments2.js';
import { LineSegmentsGeometry } from 'three/addons/lines/LineSegmentsGeometry.js';
import { LineMaterial } from 'three/addons/lines/LineMaterial.js';
import { loadData } from './data.js';
import { Topology, labelColor } from './topology.js';

const SURFACE_GREY = 0xdcdcdc;
const DARKNESS_GAMMA = 0.6;
const FOV = 35;  // degrees, the narrower of the two fields of view
const CUT_COLOR = 0xd2462c;
// Pale tints of the regions a cut cuts off (the largest stays grey).
const REGION_TINTS = [[0.99, 0.86, 0.62], [0.70, 0.83, 0.98], [0.74, 0.93, 0.74], [0.93, 0.78, 0.93], [0.97, 0.95, 0.65]];
const METRICS = [['rand_index', '1−RI'], ['cut_discrepancy', 'CD'], ['hamming', 'HD'], ['gce', 'GCE'], ['lce', 'LCE']];

const $ = (id) => document.getElementById(id);
const fmt = (x, d = 3) => (x === null || x === undefined || Number.isNaN(x) ? '—' : Number(x).toFixed(d));

function fail(message) {
  const e = $('error');
  e.style.display = 'block';
  e.textContent = message;
  console.error(message);
}

const timings = {};
const tStart = performance.now();
let data;
try {
  data = loadData();
  timings.decode = (performance.now() - tStart) / 1000;
} catch (err) {
  fail(String(err.message || err));
  throw err;
}
const mesh = data.mesh;
let tMark = performance.now();
const topology = new Topology(mesh.positions, mesh.indices);
timings.topology = (performance.now() - tMark) / 1000;
tMark = performance.now();

// ---------------------------------------------------------------------------
// Scene: one indexed surface shared by every panel; per-panel line sets and
// coloured copies are made when first shown.
// '#noaa' in the address turns multisampling off (software renderers).
const renderer = new THREE.WebGLRenderer({ antialias: !location.hash.includes('noaa'), preserveDrawingBuffer: false });
renderer.setPixelRatio(window.devicePixelRatio || 1);
renderer.setClearColor(0xffffff, 1);
$('stage').prepend(renderer.domElement);
renderer.domElement.tabIndex = 0;

const scene = new THREE.Scene();
const camera = new THREE.PerspectiveCamera(35, 1, 0.01, 100);  // fov: see setAspect
scene.add(camera);

const baseGeometry = new THREE.BufferGeometry();
baseGeometry.setAttribute('position', new THREE.BufferAttribute(mesh.positions, 3));
baseGeometry.setIndex(new THREE.BufferAttribute(mesh.indices, 1));
baseGeometry.computeVertexNormals();
baseGeometry.computeBoundingSphere();
const normals = baseGeometry.getAttribute('normal').array;
const sphere = baseGeometry.boundingSphere;

// Diffuse shading under a headlight, lit per vertex: the fragment shader only
// writes a colour, which keeps software renderers (SwiftShader in headless
// Chromium) fast on large canvases. Surfaces sit slightly behind the lines
// drawn on them (polygon offset). Both sides are lit alike.
function surfaceMaterial(vertexColors) {
  const base = new THREE.Color(SURFACE_GREY);  // sRGB hex -> linear
  return new THREE.ShaderMaterial({
    uniforms: { baseColor: { value: new THREE.Vector3(base.r, base.g, base.b) } },
    defines: vertexColors ? { USE_LABEL_COLOR: '' } : {},
    vertexShader: `
      uniform vec3 baseColor;
      varying vec3 vShade;
      #ifdef USE_LABEL_COLOR
      attribute vec3 color;
      #endif
      void main() {
        vec4 mv = modelViewMatrix * vec4(position, 1.0);
        vec3 n = normalize(normalMatrix * normal);
        vec3 l = normalize(vec3(0.35, 0.55, 1.0));
        float diffuse = abs(dot(n, l));
        #ifdef USE_LABEL_COLOR
        vec3 c = color;
        #else
        vec3 c = baseColor;
        #endif
        vShade = c * (0.32 + 0.72 * diffuse);
        gl_Position = projectionMatrix * mv;
      }`,
    fragmentShader: `
      varying vec3 vShade;
      void main() {
        gl_FragColor = vec4(vShade, 1.0);
        #include <colorspace_fragment>
      }`,
    polygonOffset: true,
    polygonOffsetFactor: 1,
    polygonOffsetUnits: 1,
    // Closed meshes cull their back faces (half the triangles never reach the
    // rasterizer); open ones show both sides.
    side: topology.closed ? THREE.FrontSide : THREE.DoubleSide,
  });
}
const greyMaterial = surfaceMaterial(false);
const colouredMaterial = surfaceMaterial(true);
const surface = new THREE.Mesh(baseGeometry, greyMaterial);
scene.add(surface);

// A copy of the surface with one colour per face label: vertices are split
// where labels meet, so the geometry stays indexed. `colorOf(label)` -> sRGB.
function labelledGeometry(labels, colorOf) {
  const nv = topology.numVertices, idx = mesh.indices;
  let maxLabel = 0;
  for (let f = 0; f < labels.length; f++) if (labels[f] > maxLabel) maxLabel = labels[f];
  const L = maxLabel + 1;
  const firstLabel = new Int32Array(nv).fill(-1), firstIndex = new Int32Array(nv);
  const extra = new Map();
  const source = new Int32Array(idx.length), label = new Int32Array(idx.length);
  const index = new Uint32Array(idx.length);
  let n = 0;
  for (let c = 0; c < idx.length; c++) {
    const v = idx[c], l = labels[(c / 3) | 0];
    let k;
    if (firstLabel[v] < 0) {
      firstLabel[v] = l; firstIndex[v] = k = n; source[n] = v; label[n++] = l;
    } else if (firstLabel[v] === l) {
      k = firstIndex[v];
    } else {
      const key = v * L + l;
      k = extra.get(key);
      if (k === undefined) { extra.set(key, k = n); source[n] = v; label[n++] = l; }
    }
    index[c] = k;
  }
  const pos = new Float32Array(3 * n), nor = new Float32Array(3 * n), col = new Float32Array(3 * n);
  const linear = new Map();
  const tmp = new THREE.Color();
  for (let i = 0; i < n; i++) {
    const v = source[i];
    for (let k = 0; k < 3; k++) { pos[3 * i + k] = mesh.positions[3 * v + k]; nor[3 * i + k] = normals[3 * v + k]; }
    let c = linear.get(label[i]);
    if (!c) {
      const [r, g, b] = colorOf(label[i]);
      tmp.setRGB(r, g, b, THREE.SRGBColorSpace);
      linear.set(label[i], c = [tmp.r, tmp.g, tmp.b]);
    }
    col[3 * i] = c[0]; col[3 * i + 1] = c[1]; col[3 * i + 2] = c[2];
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(pos, 3));
  g.setAttribute('normal', new THREE.BufferAttribute(nor, 3));
  g.setAttribute('color', new THREE.BufferAttribute(col, 3));
  g.setIndex(new THREE.BufferAttribute(index, 1));
  g.userData = { vertexLabel: label.subarray(0, n), baseColors: col.slice() };
  return g;
}

// Line segments between vertex pairs [v0, v1, ...] of the mesh.
function segmentPositions(pairs) {
  const out = new Float32Array(pairs.length * 3);
  for (let i = 0; i < pairs.length; i++) {
    const v = pairs[i];
    out[3 * i] = mesh.positions[3 * v]; out[3 * i + 1] = mesh.positions[3 * v + 1]; out[3 * i + 2] = mesh.positions[3 * v + 2];
  }
  return out;
}

const lineMaterials = [];
function thickLines(color, width) {
  const m = new LineMaterial({ color, linewidth: width, worldUnits: false });
  lineMaterials.push(m);
  return m;
}

class PanelView {
  constructor(panel) {
    this.panel = panel;
    this.group = new THREE.Group();
    scene.add(this.group);
    this.cache = {};
  }

  // Partition function: one LineSegments, darkness = value as alpha (paper's look).
  partitionLines() {
    if (this.cache.pf) return this.cache.pf;
    const pf = this.panel.partition;
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(segmentPositions(pf.edges), 3));
    g.setAttribute('color', new THREE.BufferAttribute(new Float32Array(pf.values.length * 8), 4));
    const lines = new THREE.LineSegments(g, new THREE.LineBasicMaterial({ vertexColors: true, transparent: true, depthWrite: false }));
    this.group.add(lines);
    this.cache.pf = lines;
    this.updatePartition();
    return lines;
  }

  updatePartition() {
    const lines = this.cache.pf;
    if (!lines) return;
    const values = this.panel.partition.values, col = lines.geometry.getAttribute('color');
    const a = col.array;
    // As the paper's figures and reports/rclib/render.py: darkness (P / max P)^0.6.
    const max = Math.max(this.panel.partition.max, 1e-12), hide = state.threshold * max;
    for (let i = 0; i < values.length; i++) {
      const v = values[i];
      const alpha = v < hide ? 0 : Math.min(1, state.gain * Math.pow(v / max, DARKNESS_GAMMA));
      a[8 * i + 3] = alpha; a[8 * i + 7] = alpha;  // rgb stay 0: black
    }
    col.needsUpdate = true;
  }

  cutObjects(rank) {
    const key = 'cut' + rank;
    if (this.cache[key]) return this.cache[key];
    const cut = this.panel.cuts[rank - 1];
    const lg = new LineSegmentsGeometry();
    lg.setPositions(segmentPositions(cut.edges));
    const line = new LineSegments2(lg, thickLines(CUT_COLOR, 3.2));
    // Its hidden part, faint, drawn through the surface.
    const hiddenMaterial = thickLines(CUT_COLOR, 2);
    Object.assign(hiddenMaterial, { depthTest: false, depthWrite: false, transparent: true, opacity: 0.3 });
    const hidden = new LineSegments2(lg, hiddenMaterial);
    hidden.renderOrder = 2;
    const regions = topology.regions(topology.edgeSet(cut.edges));
    const areas = topology.faceAreas(), regionArea = new Float64Array(regions.count);
    for (let f = 0; f < areas.length; f++) regionArea[regions.label[f]] += areas[f];
    const largest = regionArea.indexOf(Math.max(...regionArea));
    const order = [...regionArea.keys()].filter((r) => r !== largest).sort((x, y) => regionArea[y] - regionArea[x]);
    const tint = new Map(order.map((r, i) => [r, REGION_TINTS[i % REGION_TINTS.length]]));
    const grey = [0xdc / 255, 0xdc / 255, 0xdc / 255];
    const tinted = new THREE.Mesh(labelledGeometry(regions.label, (r) => tint.get(r) || grey), colouredMaterial);
    const objects = { line, hidden, tinted, regions: regions.count, regionArea, largest };
    this.group.add(line, hidden, tinted);
    // Keep a few cuts' geometry; drop the rest (200K-face meshes).
    this.cache[key] = objects;
    const cutKeys = Object.keys(this.cache).filter((k) => k.startsWith('cut') && k !== key);
    if (cutKeys.length > 6) this.dropCut(cutKeys[0]);
    return objects;
  }

  dropCut(key) {
    const o = this.cache[key];
    this.group.remove(o.line, o.hidden, o.tinted);
    o.line.geometry.dispose();
    o.hidden.material.dispose();
    lineMaterials.splice(lineMaterials.indexOf(o.hidden.material), 1);
    o.line.material.dispose();
    lineMaterials.splice(lineMaterials.indexOf(o.line.material), 1);
    o.tinted.geometry.dispose();
    delete this.cache[key];
  }

  segmentationObjects() {
    if (this.cache.seg) return this.cache.seg;
    const labels = this.panel.segmentation.labels;
    const coloured = new THREE.Mesh(labelledGeometry(labels, labelColor), colouredMaterial);
    const bg = new THREE.BufferGeometry();
    bg.setAttribute('position', new THREE.BufferAttribute(segmentPositions(topology.boundaries(labels)), 3));
    const boundary = new THREE.LineSegments(bg, new THREE.LineBasicMaterial({ color: 0x222222, transparent: true, opacity: 0.85 }));
    this.group.add(coloured, boundary);
    this.cache.seg = { coloured, boundary };
    return this.cache.seg;
  }

  highlightSegment(label) {
    const seg = this.cache.seg;
    if (!seg) return;
    const g = seg.coloured.geometry, col = g.getAttribute('color');
    const { vertexLabel, baseColors } = g.userData;
    for (let i = 0; i < vertexLabel.length; i++) {
      const dim = label !== null && vertexLabel[i] !== label;
      for (let k = 0; k < 3; k++) {
        const c = baseColors[3 * i + k];
        col.array[3 * i + k] = dim ? 0.25 * c + 0.55 : c;
      }
    }
    col.needsUpdate = true;
  }

  // Which view this panel can show for the chosen mode.
  effectiveMode(mode) {
    const p = this.panel;
    const has = { partition: !!p.partition, cuts: p.cuts.length > 0, segmentation: !!p.segmentation };
    if (has[mode]) return mode;
    return ['segmentation', 'partition', 'cuts'].find((m) => has[m]) || 'surface';
  }

  // Shows this panel's objects for `mode` (others hidden); returns the mode shown.
  show(mode) {
    const m = this.effectiveMode(mode);
    for (const child of this.group.children) child.visible = false;
    surface.visible = true;
    if (m === 'partition') {
      this.partitionLines().visible = true;
    } else if (m === 'cuts') {
      const rank = Math.min(state.cut, this.panel.cuts.length);
      const o = this.cutObjects(rank);
      o.line.visible = o.hidden.visible = o.tinted.visible = true;
      surface.visible = false;
      if (this.panel.partition && state.pfUnderCuts) this.partitionLines().visible = true;
    } else if (m === 'segmentation') {
      const o = this.segmentationObjects();
      o.coloured.visible = o.boundary.visible = true;
      surface.visible = false;
    }
    return m;
  }

  hide() {
    for (const child of this.group.children) child.visible = false;
  }
}

const views = data.panels.map((p) => new PanelView(p));
timings.scene = (performance.now() - tMark) / 1000;

// ---------------------------------------------------------------------------
// State and controls.
const firstPanel = data.panels[0];
const state = {
  mode: firstPanel.partition ? 'partition' : firstPanel.cuts.length ? 'cuts' : 'segmentation',
  cut: 1,
  compare: false,
  main: 0,
  // Ours against a human segmentation when there is one, else the second result.
  other: Math.max(data.panels.findIndex((p, i) => i > 0 && p.kind === 'human'), data.panels.length > 1 ? 1 : 0),
  gain: 1,
  threshold: 0.02,
  pfUnderCuts: true,
  highlight: null,
  up: 'y',
};

const controls = new OrbitControls(camera, renderer.domElement);
controls.enableDamping = false;
controls.screenSpacePanning = true;
controls.addEventListener('change', () => requestRender());

// The horizontal direction (perpendicular to `up`) along which the mesh is
// thinnest: looking along it shows the widest silhouette (a side view).
function thinnestHorizontal(upv) {
  const a = new THREE.Vector3(1, 0, 0);
  if (Math.abs(a.dot(upv)) > 0.9) a.set(0, 0, 1);
  a.sub(upv.clone().multiplyScalar(a.dot(upv))).normalize();
  const b = new THREE.Vector3().crossVectors(upv, a);
  const p = mesh.positions, c = sphere.center;
  let saa = 0, sbb = 0, sab = 0;
  const step = Math.max(1, Math.floor(p.length / 3 / 20000));
  for (let i = 0; i < p.length; i += 3 * step) {
    const x = p[i] - c.x, y = p[i + 1] - c.y, z = p[i + 2] - c.z;
    const u = x * a.x + y * a.y + z * a.z, w = x * b.x + y * b.y + z * b.z;
    saa += u * u; sbb += w * w; sab += u * w;
  }
  // Eigenvector of [[saa, sab], [sab, sbb]] with the smaller eigenvalue.
  const angle = 0.5 * Math.atan2(2 * sab, saa - sbb) + Math.PI / 2;
  return a.multiplyScalar(Math.cos(angle)).add(b.multiplyScalar(Math.sin(angle))).normalize();
}

// Principal axes of the vertices, largest spread first (Jacobi rotations on
// the 3x3 covariance).
function principalAxes() {
  const p = mesh.positions, c = sphere.center;
  const a = [[0, 0, 0], [0, 0, 0], [0, 0, 0]];
  const step = Math.max(1, Math.floor(p.length / 3 / 50000));
  for (let i = 0; i < p.length; i += 3 * step) {
    const d = [p[i] - c.x, p[i + 1] - c.y, p[i + 2] - c.z];
    for (let r = 0; r < 3; r++) for (let q = 0; q < 3; q++) a[r][q] += d[r] * d[q];
  }
  const v = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
  for (let sweep = 0; sweep < 30; sweep++) {
    for (const [r, q] of [[0, 1], [0, 2], [1, 2]]) {
      if (Math.abs(a[r][q]) < 1e-30) continue;
      const theta = 0.5 * Math.atan2(2 * a[r][q], a[q][q] - a[r][r]);
      const cs = Math.cos(theta), sn = Math.sin(theta);
      for (let k = 0; k < 3; k++) {  // A <- A J
        const x = a[k][r], y = a[k][q];
        a[k][r] = cs * x - sn * y; a[k][q] = sn * x + cs * y;
      }
      for (let k = 0; k < 3; k++) {  // A <- J^T A
        const x = a[r][k], y = a[q][k];
        a[r][k] = cs * x - sn * y; a[q][k] = sn * x + cs * y;
      }
      for (let k = 0; k < 3; k++) {  // V <- V J
        const x = v[k][r], y = v[k][q];
        v[k][r] = cs * x - sn * y; v[k][q] = sn * x + cs * y;
      }
    }
  }
  return [0, 1, 2].sort((i, j) => a[j][j] - a[i][i]).map((i) => new THREE.Vector3(v[0][i], v[1][i], v[2][i]).normalize());
}

function resetCamera() {
  const dist = sphere.radius / Math.sin(THREE.MathUtils.degToRad(FOV / 2)) * 1.05;
  let upv, dir;
  if (state.up === 'auto') {
    // As the report figures (reports/rclib/render.py): the largest spread
    // across the screen, the second upwards, looking along the smallest.
    const [, second, third] = principalAxes();
    upv = second;
    const k = [upv.x, upv.y, upv.z].map(Math.abs).indexOf(Math.max(...[upv.x, upv.y, upv.z].map(Math.abs)));
    if ([upv.x, upv.y, upv.z][k] < 0) upv.negate();  // keep the world axis it is closest to pointing up
    dir = third.clone();
  } else {
    upv = new THREE.Vector3(...{ x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] }[state.up]);
    dir = thinnestHorizontal(upv);
  }
  camera.up.copy(upv);
  // Turned 20° about the up axis and raised 15°.
  dir.applyAxisAngle(upv, THREE.MathUtils.degToRad(20));
  const side = new THREE.Vector3().crossVectors(dir, upv).normalize();
  dir.applyAxisAngle(side, THREE.MathUtils.degToRad(-15)).normalize();
  camera.near = dist / 100;
  camera.far = dist * 10;
  camera.position.copy(sphere.center).addScaledVector(dir, dist);
  controls.target.copy(sphere.center);
  camera.updateProjectionMatrix();
  controls.update();
  requestRender();
}

function viewports() {
  const w = renderer.domElement.clientWidth, h = renderer.domElement.clientHeight;
  if (!state.compare || data.panels.length < 2) return [{ x: 0, y: 0, w, h, panel: state.main }];
  const half = Math.floor(w / 2);
  return [{ x: 0, y: 0, w: half, h, panel: state.main }, { x: half, y: 0, w: w - half, h, panel: state.other }];
}

// Narrow viewports (side by side) widen the vertical field of view so that
// the horizontal one stays FOV: the mesh fits either way.
function setAspect(vp) {
  const aspect = vp.w / Math.max(vp.h, 1);
  camera.aspect = aspect;
  camera.fov = aspect >= 1 ? FOV : THREE.MathUtils.radToDeg(2 * Math.atan(Math.tan(THREE.MathUtils.degToRad(FOV / 2)) / aspect));
  camera.updateProjectionMatrix();
}

const shownModes = [];
function render() {
  const size = renderer.getSize(new THREE.Vector2());
  const canvas = renderer.domElement;
  if (size.x !== canvas.clientWidth || size.y !== canvas.clientHeight) renderer.setSize(canvas.clientWidth, canvas.clientHeight, false);
  renderer.setScissorTest(true);
  shownModes.length = 0;
  for (const vp of viewports()) {
    renderer.setViewport(vp.x, vp.y, vp.w, vp.h);
    renderer.setScissor(vp.x, vp.y, vp.w, vp.h);
    setAspect(vp);
    views.forEach((v, i) => { if (i !== vp.panel) v.hide(); });
    shownModes.push(views[vp.panel].show(state.mode));
    for (const m of lineMaterials) m.resolution.set(vp.w, vp.h);  // after show(): it may make new lines
    renderer.render(scene, camera);
  }
  renderer.setScissorTest(false);
  frames++;
}

let frames = 0;
let pending = false;
function requestRender() {
  if (pending) return;
  pending = true;
  requestAnimationFrame(() => { pending = false; render(); updateOverlays(); });
}

new ResizeObserver(() => requestRender()).observe($('stage'));

// ---------------------------------------------------------------------------
// Side panel.
function metricsLine(m) {
  if (!m) return '';
  return METRICS.map(([k, name]) => `${name} ${fmt(m.values[k])}`).join(' · ');
}

function cutLine(p, rank) {
  const c = p.cuts[rank - 1];
  if (!c) return '';
  return `cut ${c.rank}/${p.cuts.length}: consistency ${fmt(c.consistency)}, multiplicity ${c.multiplicity}, length ${fmt(c.length, 3)}`;
}

function overlayHtml(vp, shown) {
  const p = data.panels[vp.panel];
  let s = `<b>${escapeHtml(p.name)}</b>`;
  if (shown !== state.mode) s += ` <span class="sub">(no ${state.mode === 'partition' ? 'partition function' : state.mode}; showing ${shown})</span>`;
  if (shown === 'cuts') s += '<br>' + cutLine(p, Math.min(state.cut, p.cuts.length));
  if (shown === 'segmentation') s += `<br>${p.segmentation.segments} segments`;
  if (shown === 'partition') s += `<br>partition function, ${p.partition.nonzero_edges.toLocaleString()} edges with P > 0`;
  if (p.metrics) s += `<br><span class="sub">vs ${escapeHtml(p.metrics.against)}:</span><br>${metricsLine(p.metrics)}`;
  if (p.metrics_vs_first && vp.panel !== state.main) s += `<br><span class="sub">${escapeHtml(p.metrics_vs_first.against)}:</span><br>${metricsLine(p.metrics_vs_first)}`;
  return s;
}

function updateOverlays() {
  const vps = viewports();
  const left = $('overlay-left'), right = $('overlay-right');
  left.innerHTML = overlayHtml(vps[0], shownModes[0] || state.mode);
  if (vps.length > 1) {
    right.style.display = '';
    right.innerHTML = overlayHtml(vps[1], shownModes[1] || state.mode);
  } else {
    right.style.display = 'none';
  }
}

function escapeHtml(s) {
  return String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' }[c]));
}

function mainPanel() { return data.panels[state.main]; }

function refreshSide() {
  const p = mainPanel();
  for (const m of ['partition', 'cuts', 'segmentation']) {
    const b = $('mode-' + m);
    b.classList.toggle('on', state.mode === m);
    b.disabled = !data.panels.some((q) => (m === 'partition' ? q.partition : m === 'cuts' ? q.cuts.length : q.segmentation));
  }
  $('compare-toggle').classList.toggle('on', state.compare);
  $('compare-toggle').disabled = data.panels.length < 2;
  $('compare-panel').disabled = data.panels.length < 2;
  $('section-partition').style.display = p.partition ? '' : 'none';
  $('section-cuts').style.display = p.cuts.length ? '' : 'none';
  $('section-segmentation').style.display = p.segmentation ? '' : 'none';
  if (p.partition) {
    $('pf-info').textContent = `${p.partition.nonzero_edges.toLocaleString()} of ${p.partition.interior_edges.toLocaleString()} edges with P > 0; max ${fmt(p.partition.max)}`;
    $('pf-threshold-value').textContent = fmt(state.threshold, 3);
  }
  if (p.cuts.length) {
    const slider = $('cut-slider');
    slider.max = String(p.cuts.length);
    state.cut = Math.min(Math.max(state.cut, 1), p.cuts.length);
    slider.value = String(state.cut);
    const c = p.cuts[state.cut - 1];
    $('cut-info').innerHTML = `<b>rank ${c.rank}</b> of ${p.cuts.length}<br>consistency <b>${fmt(c.consistency)}</b><br>` +
      `multiplicity ${c.multiplicity} (samples that drew exactly this cut)<br>length ${fmt(c.length, 4)} · ${c.segments} segments · ${c.edges.length / 2} edges` +
      (c.first_sample !== undefined ? `<br><span class="sub">first drawn by sample ${c.first_sample}</span>` : '');
    for (const tr of $('cut-table').tBodies[0].rows) tr.classList.toggle('sel', Number(tr.dataset.rank) === state.cut);
  }
}

function fillTables() {
  const p = mainPanel();
  const tbody = $('cut-table').tBodies[0];
  tbody.innerHTML = '';
  p.cuts.forEach((c, i) => {
    const tr = tbody.insertRow();
    tr.dataset.rank = String(i + 1);
    tr.innerHTML = `<td>${c.rank}</td><td>${fmt(c.consistency)}</td><td>${c.multiplicity}</td><td>${fmt(c.length, 3)}</td><td>${c.segments}</td>`;
    tr.addEventListener('click', () => setCut(i + 1));
  });
  const segBody = $('seg-table').tBodies[0];
  segBody.innerHTML = '';
  if (p.segmentation) {
    const labels = p.segmentation.labels, areas = topology.faceAreas();
    const faces = new Map(), area = new Map();
    let total = 0;
    for (let f = 0; f < labels.length; f++) {
      faces.set(labels[f], (faces.get(labels[f]) || 0) + 1);
      area.set(labels[f], (area.get(labels[f]) || 0) + areas[f]);
      total += areas[f];
    }
    const order = [...faces.keys()].sort((a, b) => area.get(b) - area.get(a));
    $('seg-info').textContent = `${order.length} segments · ${p.segmentation.source.split('/').pop()}`;
    for (const l of order) {
      const tr = segBody.insertRow();
      const [r, g, b] = labelColor(l).map((x) => Math.round(255 * x));
      tr.innerHTML = `<td><span class="swatch" style="background:rgb(${r},${g},${b})"></span> ${l}</td><td>${faces.get(l).toLocaleString()}</td><td>${(100 * area.get(l) / total).toFixed(1)}%</td>`;
      tr.dataset.label = String(l);
      tr.addEventListener('click', () => {
        state.highlight = state.highlight === l ? null : l;
        for (const row of segBody.rows) row.classList.toggle('sel', Number(row.dataset.label) === state.highlight);
        views[state.main].segmentationObjects();
        views[state.main].highlightSegment(state.highlight);
        if (state.mode !== 'segmentation') setMode('segmentation');
        requestRender();
      });
    }
  }
  // Metrics of every panel that has them.
  const rows = data.panels.filter((q) => q.metrics || q.metrics_vs_first);
  $('section-metrics').style.display = rows.length ? '' : 'none';
  if (rows.length) {
    let html = '<table><thead><tr><th>panel</th>' + METRICS.map(([, n]) => `<th>${n}</th>`).join('') + '</tr></thead><tbody>';
    for (const q of rows) {
      const m = q.metrics || q.metrics_vs_first;
      html += `<tr title="${escapeHtml(m.against)}"><td>${escapeHtml(q.name)}</td>` + METRICS.map(([k]) => `<td>${fmt(m.values[k])}</td>`).join('') + '</tr>';
    }
    html += '</tbody></table><div class="hint">' + [...new Set(rows.map((q) => (q.metrics || q.metrics_vs_first).against))].map(escapeHtml).join('<br>') + '. Lower is better.</div>';
    $('metrics').innerHTML = html;
  }
}

function fillStatic() {
  document.title = `${data.title} — randcuts viewer`;
  $('title').textContent = data.title;
  // A large mesh is drawn as a decimation; the results were computed on the full mesh.
  $('meshinfo').textContent = mesh.display
    ? `${mesh.display.input_faces.toLocaleString()} faces, shown as a ${mesh.faces.toLocaleString()}-face decimation ` +
      `(partition function, cuts and segments carried over) · ${mesh.name}`
    : `${mesh.faces.toLocaleString()} faces · ${mesh.vertices.toLocaleString()} vertices · ${mesh.name}`;
  for (const id of ['main-panel', 'compare-panel']) {
    const sel = $(id);
    sel.innerHTML = data.panels.map((p, i) => `<option value="${i}">${escapeHtml(p.name)}</option>`).join('');
  }
  $('main-panel').value = String(state.main);
  $('compare-panel').value = String(state.other);
  const prov = data.provenance || {};
  const meta = mainPanel().meta || {};
  const first = Object.values(meta)[0] || {};
  const method = first.method ? `${first.method.name} ${Object.entries(first.method.options || {}).map(([k, v]) => `${k}=${v}`).join(' ')}` : '';
  const sampling = first.sampling ? Object.entries(first.sampling).map(([k, v]) => `${k} ${v}`).join(', ') : '';
  const kv = [['method', method], ['sampling', sampling], ['results', mainPanel().source],
    ['computed by', first.version ? `randcuts ${first.version} (${first.git_revision})` : ''],
    ['page by', `${prov.tool || 'randcuts'} ${prov.version || ''} (${prov.git_revision || ''}), ${prov.started_utc || ''}`],
    ['mesh SHA-256', mesh.sha256]].filter(([, v]) => v);
  $('provenance').innerHTML = '<table class="kv">' + kv.map(([k, v]) => `<tr><td>${k}</td><td>${escapeHtml(v)}</td></tr>`).join('') + '</table>' +
    `<details><summary>all metadata</summary><pre>${escapeHtml(JSON.stringify({ view: prov, results: meta }, null, 1))}</pre></details>`;
}

function setMode(mode) {
  state.mode = mode;
  refreshSide();
  requestRender();
}

function setCut(rank) {
  const n = mainPanel().cuts.length;
  if (!n) return;
  state.cut = Math.min(Math.max(rank, 1), n);
  if (state.mode !== 'cuts') state.mode = 'cuts';
  refreshSide();
  requestRender();
}

function setCompare(on) {
  state.compare = on && data.panels.length > 1;
  refreshSide();
  requestRender();
}

for (const m of ['partition', 'cuts', 'segmentation']) $('mode-' + m).addEventListener('click', () => setMode(m));
$('compare-toggle').addEventListener('click', () => setCompare(!state.compare));
$('compare-panel').addEventListener('change', (e) => { state.other = Number(e.target.value); setCompare(true); });
$('main-panel').addEventListener('change', (e) => {
  state.main = Number(e.target.value);
  state.highlight = null;
  fillTables();
  fillStatic();
  refreshSide();
  requestRender();
});
$('cut-slider').addEventListener('input', (e) => setCut(Number(e.target.value)));
$('cut-prev').addEventListener('click', () => setCut(state.cut - 1));
$('cut-next').addEventListener('click', () => setCut(state.cut + 1));
$('pf-gain').addEventListener('input', (e) => { state.gain = Number(e.target.value); views.forEach((v) => v.updatePartition()); requestRender(); });
$('pf-threshold').addEventListener('input', (e) => {
  state.threshold = Number(e.target.value);
  views.forEach((v) => v.updatePartition());
  refreshSide();
  requestRender();
});
$('save-png').addEventListener('click', () => savePng());
$('reset-camera').addEventListener('click', () => resetCamera());
$('up-axis').addEventListener('change', (e) => { state.up = e.target.value; resetCamera(); });

window.addEventListener('keydown', (e) => {
  const t = e.target;
  const sliderKeys = ['ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown', 'Home', 'End', 'PageUp', 'PageDown'];
  if (t instanceof HTMLInputElement && t.type === 'range' && sliderKeys.includes(e.key)) return;  // the slider steps itself
  if (t instanceof HTMLSelectElement || e.ctrlKey || e.metaKey || e.altKey) return;
  const key = e.key;
  if (key === 'ArrowRight' || key === 'ArrowDown' || key === 'PageDown') setCut(state.cut + 1);
  else if (key === 'ArrowLeft' || key === 'ArrowUp' || key === 'PageUp') setCut(state.cut - 1);
  else if (key === 'Home') setCut(1);
  else if (key === 'End') setCut(mainPanel().cuts.length);
  else if (key === 'p' || key === 'P') setMode('partition');
  else if (key === 'c' || key === 'C') setMode('cuts');
  else if (key === 's' || key === 'S') setMode('segmentation');
  else if (key === 'v' || key === 'V') setCompare(!state.compare);
  else if (key === 'e' || key === 'E') savePng();
  else if (key === 'r' || key === 'R') resetCamera();
  else return;
  e.preventDefault();
});

// ---------------------------------------------------------------------------
// Picture export: the rendered view with a caption line, as PNG.
function captionText() {
  return viewports().map((vp, i) => {
    const p = data.panels[vp.panel];
    const shown = shownModes[i] || state.mode;
    let s = `${p.name}: ${shown}`;
    if (shown === 'cuts') s += ' — ' + cutLine(p, Math.min(state.cut, p.cuts.length));
    if (shown === 'segmentation') s += ` (${p.segmentation.segments} segments)`;
    return s;
  }).join('   |   ');
}

function snapshotCanvas() {
  render();
  const gl = renderer.domElement;
  const ratio = renderer.getPixelRatio();
  const band = Math.round(22 * ratio);
  const out = document.createElement('canvas');
  out.width = gl.width;
  out.height = gl.height + band;
  const ctx = out.getContext('2d');
  ctx.fillStyle = '#fff';
  ctx.fillRect(0, 0, out.width, out.height);
  ctx.drawImage(gl, 0, 0);  // same task as render(): the drawing buffer is still valid
  ctx.fillStyle = '#333';
  ctx.font = `${Math.round(12 * ratio)}px sans-serif`;
  ctx.fillText(`${data.title} — ${captionText()}`, 6 * ratio, gl.height + band - 7 * ratio);
  return out;
}

function savePng() {
  const url = snapshotCanvas().toDataURL('image/png');
  const a = document.createElement('a');
  const what = state.mode === 'cuts' ? `cut${state.cut}` : state.mode;
  a.href = url;
  a.download = `${data.title.replace(/[^A-Za-z0-9._-]+/g, '_')}-${what}${state.compare ? '-compare' : ''}.png`;
  document.body.appendChild(a);
  a.click();
  a.remove();
}

// ---------------------------------------------------------------------------
// Hooks for the browser test and the frame-rate measurement.
function project(pairs, vp) {
  const canvas = renderer.domElement;
  const h = canvas.clientHeight;
  setAspect(vp);
  camera.updateMatrixWorld();
  const v = new THREE.Vector3(), out = [];
  for (let i = 0; i < pairs.length; i += 2) {
    const seg = [];
    for (const idx of [pairs[i], pairs[i + 1]]) {
      v.set(mesh.positions[3 * idx], mesh.positions[3 * idx + 1], mesh.positions[3 * idx + 2]).project(camera);
      seg.push(vp.x + (v.x + 1) / 2 * vp.w, h - (vp.y + (v.y + 1) / 2 * vp.h));
    }
    out.push(seg);
  }
  return out;
}

window.randcutsViewer = {
  ready: false,
  loadSeconds: 0,
  state: () => ({ ...state, shown: [...shownModes], panels: data.panels.length, cuts: mainPanel().cuts.length, frames }),
  // Screen segments [x0, y0, x1, y1] (CSS px in the canvas) of the current cut in viewport `side`.
  projectCut(side = 0) {
    const vp = viewports()[side];
    const p = data.panels[vp.panel];
    const rank = Math.min(state.cut, p.cuts.length);
    return rank ? project(p.cuts[rank - 1].edges, vp) : [];
  },
  // Frames per second while orbiting: a requestAnimationFrame loop turning
  // the camera about the target, rendering every frame.
  measureFps(seconds = 3) {
    return new Promise((resolve) => {
      const start = performance.now();
      let n = 0;
      const step = () => {
        const now = performance.now();
        if (now - start >= seconds * 1000) {
          resolve({ fps: n / ((now - start) / 1000), frames: n, seconds: (now - start) / 1000 });
          return;
        }
        const offset = camera.position.clone().sub(controls.target);
        offset.applyAxisAngle(camera.up, 0.02);
        camera.position.copy(controls.target).add(offset);
        camera.lookAt(controls.target);
        render();
        n++;
        requestAnimationFrame(step);
      };
      requestAnimationFrame(step);
    });
  },
  resetCamera,
  // Milliseconds of one render until the GPU finished (gl.finish).
  renderMilliseconds() {
    const t = performance.now();
    render();
    renderer.getContext().finish();
    return performance.now() - t;
  },
};

tMark = performance.now();
fillStatic();
fillTables();
refreshSide();
timings.side = (performance.now() - tMark) / 1000;
tMark = performance.now();
resetCamera();
render();
updateOverlays();
timings.first_render = (performance.now() - tMark) / 1000;
window.randcutsViewer.timings = timings;
window.randcutsViewer.loadSeconds = (performance.now() - tStart) / 1000;
window.randcutsViewer.ready = true;
$('status').textContent = `ready in ${window.randcutsViewer.loadSeconds.toFixed(2)} s`;
