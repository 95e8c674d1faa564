// The ramo sim report page. Reads the JSON embedded in <script id="ramo-report-data">
// (format: docs/report.md, "report data"), draws the header, the 3D replay (three.js) and
// the fig. 7 plots (uPlot). Every array is optional: a missing array or a `null` entry is
// drawn as "nothing" rather than an error.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import uPlot from 'uplot';

// The bare template still holds the data placeholder (@@RAMO_ REPORT_DATA@@ without the
// space). Only its prefix is spelled here, so the bundle never contains the placeholder itself
// (writeReport() replaces its one occurrence, in the data <script>).
const kPlaceholderPrefix = '@@RAMO_';

// ---------------------------------------------------------------- small helpers
const isArr = Array.isArray;
const arr = (x) => (isArr(x) ? x : []);
const num = (x) => (typeof x === 'number' && Number.isFinite(x) ? x : null);
const $ = (id) => document.getElementById(id);

function vec3(p) {
  if (!isArr(p) || p.length < 3) return null;
  const x = num(p[0]), y = num(p[1]), z = num(p[2]);
  return x === null || y === null || z === null ? null : new THREE.Vector3(x, y, z);
}
function sphere4(p) {
  const c = vec3(p);
  const r = isArr(p) ? num(p[3]) : null;
  return c && r !== null && r > 0 ? { c, r } : null;
}
/// pose [x,y,z,qw,qx,qy,qz] -> {p, q} or null
function pose7(p) {
  const pos = vec3(p);
  if (!pos) return null;
  const w = num(p[3]), x = num(p[4]), y = num(p[5]), z = num(p[6]);
  const q = w === null || x === null || y === null || z === null
    ? new THREE.Quaternion() : new THREE.Quaternion(x, y, z, w).normalize();
  return { p: pos, q };
}
function fmt(v, digits = 3) {
  if (v === null || v === undefined) return '–';
  if (typeof v === 'number') return Number.isFinite(v) ? (Number.isInteger(v) ? String(v) : v.toFixed(digits)) : String(v);
  if (typeof v === 'boolean') return v ? 'yes' : 'no';
  if (isArr(v)) return v.length === 0 ? 'none' : v.map((e) => fmt(e, digits)).join(', ');
  if (typeof v === 'object') return JSON.stringify(v);
  return String(v);
}
function el(tag, attrs = {}, text) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}
function showError(msg) {
  const box = $('errors');
  box.hidden = false;
  box.textContent += (box.textContent ? '\n' : '') + msg;
}

// ---------------------------------------------------------------- header
function outcomeOf(data) {
  const m = data.metrics || {};
  if (typeof m.outcome === 'string') return m.outcome;
  if (m.goal_reached === true) return 'goal_reached';
  const states = arr(data.frames && data.frames.state);
  const last = states.length ? String(states[states.length - 1]).toLowerCase() : '';
  if (/stop|fault|halt/.test(last)) return 'safe_stop';
  return m.goal_reached === false ? 'goal_not_reached' : null;
}

function buildHeader(data) {
  const exp = data.expected || {};
  const m = data.metrics || {};
  $('title').textContent = 'Scenario ' + (data.scenario || '(unnamed)');
  document.title = 'ramo sim – ' + (data.scenario || 'report');
  $('description').textContent = data.description || '';

  // The simulator's own verdict (metrics.expected_met) is authoritative; the rows below are
  // the page's reading of expected vs metrics.
  const rows = [];
  if (exp.outcome !== undefined) {
    const got = outcomeOf(data);
    rows.push(['outcome', fmt(exp.outcome), fmt(got), got === null ? null : got === exp.outcome]);
  }
  if (exp.min_clearance_m !== undefined) {
    const got = num(m.min_clearance_m);
    // null: nothing came within range during the run, so the bound holds
    rows.push(['min clearance (m) ≥', fmt(exp.min_clearance_m), got === null ? 'nothing in range' : fmt(got, 4),
      got === null ? true : got >= exp.min_clearance_m]);
  }
  if (exp.max_time_s !== undefined) {
    const got = num(m.time_to_goal_s);
    rows.push(['time to goal (s) ≤', fmt(exp.max_time_s), got === null ? '–' : fmt(got),
      got === null ? (exp.outcome === 'goal_reached' ? false : null) : got <= exp.max_time_s]);
  }
  for (const [k, v] of Object.entries(exp)) {
    if (!['outcome', 'min_clearance_m', 'max_time_s'].includes(k)) rows.push([k, fmt(v), fmt(m[k]), null]);
  }

  let met = typeof m.expected_met === 'boolean' ? m.expected_met : null;
  if (met === null && rows.length && rows.every((r) => r[3] !== null)) met = rows.every((r) => r[3]);
  const v = $('verdict');
  v.className = 'verdict ' + (met === true ? 'ok' : met === false ? 'bad' : 'unknown');
  v.id = 'verdict';
  v.textContent = met === true ? '✔ Expected outcome MET' : met === false ? '✘ Expected outcome NOT MET' : 'Expected outcome: unknown';

  const t = $('criteria');
  t.replaceChildren();
  const head = el('tr');
  for (const h of ['criterion', 'expected', 'measured', '']) head.appendChild(el('th', {}, h));
  t.appendChild(head);
  for (const [name, e, g, ok] of rows) {
    const tr = el('tr');
    tr.appendChild(el('td', {}, name));
    tr.appendChild(el('td', { class: 'mono' }, e));
    tr.appendChild(el('td', { class: 'mono' }, g));
    tr.appendChild(el('td', { class: ok === true ? 'ok' : ok === false ? 'bad' : 'na' }, ok === true ? 'met' : ok === false ? 'NOT met' : 'n/a'));
    t.appendChild(tr);
  }

  const mt = $('metrics');
  mt.replaceChildren();
  const d = data.dims || {};
  const all = Object.entries(m);
  if (data.dims) all.push(['dims', `joints ${fmt(d.joints)}, M ${fmt(d.M)}, H ${fmt(d.H)}, tool dof ${fmt(arr(d.tool_dof))}`]);
  for (const [k, val] of all) {
    const tr = el('tr');
    tr.appendChild(el('th', {}, k));
    tr.appendChild(el('td', { class: 'mono' }, fmt(val, 4)));
    mt.appendChild(tr);
  }
}

// ---------------------------------------------------------------- 3D replay
const kColors = {
  arm: 0x3b4650, joint: 0xf28c28, tool_hull: 0x2f7ed8, traj_hull: 0x3cb371, path: 0xd62728,
  nominal: 0x555555, obstacle: 0xe53935, hand: 0xc2185b, cloud: 0x6a7fa0, manifold: 0xd4a017,
  boxes: 0x444444, object: 0xb8860b, link_hull: 0x7a8ca8, link_near: 0xff5722,
};

/// Reuses meshes from frame to frame (only their transforms change).
class MeshPool {
  constructor(parent, geometry, material) {
    this.parent = parent; this.geometry = geometry; this.material = material; this.items = []; this.n = 0;
  }
  begin() { this.n = 0; }
  next() {
    let m = this.items[this.n];
    if (!m) {
      m = new THREE.Mesh(this.geometry, this.material);
      m.renderOrder = this.material.transparent ? 2 : 0;
      this.items.push(m);
      this.parent.add(m);
    }
    m.visible = true;
    this.n += 1;
    return m;
  }
  end() { for (let i = this.n; i < this.items.length; ++i) this.items[i].visible = false; }
}

const kZ = new THREE.Vector3(0, 0, 1);

function placeSegment(mesh, a, b, r) {
  const d = new THREE.Vector3().subVectors(b, a);
  const len = d.length();
  if (len < 1e-9) { mesh.visible = false; return; }
  mesh.position.copy(a).addScaledVector(d, 0.5);
  mesh.quaternion.setFromUnitVectors(kZ, d.multiplyScalar(1 / len));
  mesh.scale.set(r, r, len);
}

function translucent(color, opacity) {
  return new THREE.MeshLambertMaterial({ color, transparent: true, opacity, depthWrite: false });
}

class Replay {
  constructor(container, data) {
    this.container = container;
    this.data = data;
    const fr = data.frames || {};
    this.frames = fr;
    this.t = arr(fr.t).map(num);
    this.count = this.t.length;
    this.layers = {};

    this.renderer = new THREE.WebGLRenderer({ antialias: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.setClearColor(0xf4f6f8, 1);
    container.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(45, 1, 0.01, 100);
    this.camera.up.set(0, 0, 1);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.addEventListener('change', () => this.requestRender());

    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8090a0, 2.0));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(2, -3, 4);
    this.scene.add(sun);

    this.unitSphere = new THREE.SphereGeometry(1, 20, 14);
    this.unitCylinder = new THREE.CylinderGeometry(1, 1, 1, 18).rotateX(Math.PI / 2); // axis z
    this.unitBox = new THREE.BoxGeometry(1, 1, 1);

    this.buildStatic();
    this.buildDynamic();
    this.fitCamera();
    this.resize();
    new ResizeObserver(() => this.resize()).observe(container);
    this.frame = -1;
  }

  layer(name, label, color) {
    const g = new THREE.Group();
    g.name = name;
    this.scene.add(g);
    this.layers[name] = { group: g, label, color };
    return g;
  }

  buildStatic() {
    const sc = this.data.scene || {};
    const ground = new THREE.GridHelper(2, 20, 0xb0b8c0, 0xd5dae0);
    ground.rotateX(Math.PI / 2);
    this.scene.add(ground);
    this.scene.add(new THREE.AxesHelper(0.15));

    const boxes = this.layer('boxes', 'scene boxes', kColors.boxes);
    const edges = new THREE.EdgesGeometry(this.unitBox);
    const boxMat = new THREE.LineBasicMaterial({ color: kColors.boxes });
    for (const b of arr(sc.boxes)) {
      const ps = pose7(b && b.pose);
      const size = arr(b && b.size).map(num);
      if (!ps || size.length < 3 || size.some((s) => s === null)) continue;
      const l = new THREE.LineSegments(edges, boxMat);
      l.position.copy(ps.p); l.quaternion.copy(ps.q); l.scale.set(size[0], size[1], size[2]);
      boxes.add(l);
    }

    this.cloudLayer = this.layer('cloud', 'point cloud', kColors.cloud);
    this.addPoints(this.cloudLayer, sc.cloud, kColors.cloud, 0.006);
    this.manifoldLayer = this.layer('manifold', 'goal manifold', kColors.manifold);
    this.addPoints(this.manifoldLayer, sc.manifold, kColors.manifold, 0.01);

    const nom = this.layer('nominal', 'nominal path f_lm', kColors.nominal);
    const pts = arr(this.frames.nominal_path).map(vec3).filter(Boolean);
    if (pts.length >= 2) {
      const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints(pts),
        new THREE.LineDashedMaterial({ color: kColors.nominal, dashSize: 0.02, gapSize: 0.012 }));
      line.computeLineDistances();
      nom.add(line);
    }
  }

  addPoints(group, list, color, size) {
    const pts = arr(list).map(vec3).filter(Boolean);
    if (!pts.length) return;
    const geo = new THREE.BufferGeometry().setFromPoints(pts);
    group.add(new THREE.Points(geo, new THREE.PointsMaterial({ color, size, sizeAttenuation: true })));
  }

  buildDynamic() {
    const arm = this.layer('arm', 'robot', kColors.arm);
    this.armPool = new MeshPool(arm, this.unitCylinder, new THREE.MeshLambertMaterial({ color: kColors.arm }));
    this.jointPool = new MeshPool(arm, this.unitSphere, new THREE.MeshLambertMaterial({ color: kColors.joint }));
    this.toolHullPool = new MeshPool(this.layer('tool_hull', 'tool hull', kColors.tool_hull), this.unitSphere,
      translucent(kColors.tool_hull, 0.35));
    this.trajHullPool = new MeshPool(this.layer('traj_hull', 'trajectory hulls (H)', kColors.traj_hull), this.unitSphere,
      translucent(kColors.traj_hull, 0.12));
    const linkHull = this.layer('link_hull', 'link hull (nearest link orange)', kColors.link_hull);
    this.linkHullPool = new MeshPool(linkHull, this.unitSphere, translucent(kColors.link_hull, 0.15));
    this.linkNearPool = new MeshPool(linkHull, this.unitSphere, translucent(kColors.link_near, 0.45));
    this.pathGroup = this.layer('path', 'deformed path f(s, χ)', kColors.path);
    this.pathMat = new THREE.LineBasicMaterial({ color: kColors.path });
    this.pathLine = null;
    const obs = this.layer('obstacles', 'obstacles', kColors.obstacle);
    const obsMat = translucent(kColors.obstacle, 0.45);
    this.obsSpheres = new MeshPool(obs, this.unitSphere, obsMat);
    this.obsBoxes = new MeshPool(obs, this.unitBox, obsMat);
    this.obsCylinders = new MeshPool(obs, this.unitCylinder, obsMat);
    this.handPool = new MeshPool(this.layer('hand', 'hand', kColors.hand), this.unitSphere,
      new THREE.MeshLambertMaterial({ color: kColors.hand }));
    const objGroup = this.layer('object', 'object', kColors.object);
    this.objectMesh = this.makeShape(this.data.scene && this.data.scene.object,
      new THREE.MeshLambertMaterial({ color: kColors.object, transparent: true, opacity: 0.8 }));
    if (this.objectMesh) objGroup.add(this.objectMesh);
  }

  /// A mesh for {"shape", "size"} centred at its origin (pose applied by the caller).
  makeShape(spec, material) {
    if (!spec || typeof spec !== 'object') return null;
    const s = arr(spec.size).map(num);
    let geo = null;
    if (spec.shape === 'sphere' && s[0] > 0) geo = new THREE.SphereGeometry(s[0], 28, 18);
    else if (spec.shape === 'cylinder' && s[0] > 0 && s[1] > 0) geo = new THREE.CylinderGeometry(s[0], s[0], s[1], 28).rotateX(Math.PI / 2);
    else if (spec.shape === 'box' && s[0] > 0 && s[1] > 0 && s[2] > 0) geo = new THREE.BoxGeometry(s[0], s[1], s[2]);
    if (!geo) return null;
    const m = new THREE.Mesh(geo, material);
    const ps = pose7(spec.pose);
    if (ps) { m.position.copy(ps.p); m.quaternion.copy(ps.q); }
    return m;
  }

  fitCamera() {
    const box = new THREE.Box3();
    const add = (p) => { const v = vec3(p); if (v) box.expandByPoint(v); };
    for (const f of arr(this.frames.links)) for (const p of arr(f)) add(p);
    for (const p of arr(this.frames.nominal_path)) add(p);
    const sc = this.data.scene || {};
    for (const b of arr(sc.boxes)) add(b && b.pose);
    if (sc.object) add(sc.object.pose);
    for (const p of arr(sc.manifold)) add(p);
    if (box.isEmpty()) box.set(new THREE.Vector3(-0.5, -0.5, 0), new THREE.Vector3(0.5, 0.5, 1));
    const c = box.getCenter(new THREE.Vector3());
    const size = Math.max(box.getSize(new THREE.Vector3()).length(), 0.3);
    this.sceneSize = size;
    this.armRadius = Math.min(Math.max(0.012 * size, 0.006), 0.04);
    this.controls.target.copy(c);
    this.camera.position.copy(c).add(new THREE.Vector3(1.1, -1.5, 0.9).multiplyScalar(size * 0.6));
    this.camera.near = size / 200;
    this.camera.far = size * 50;
    this.camera.updateProjectionMatrix();
    this.controls.update();
  }

  resize() {
    const w = Math.max(this.container.clientWidth, 10), h = Math.max(this.container.clientHeight, 10);
    this.renderer.setSize(w, h, true);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.requestRender();
  }

  requestRender() {
    if (this.pending) return;
    this.pending = true;
    requestAnimationFrame(() => { this.pending = false; this.render(); });
  }
  render() { this.renderer.render(this.scene, this.camera); }

  setFrame(i) {
    if (this.count === 0) return;
    i = Math.min(Math.max(Math.round(i), 0), this.count - 1);
    this.frame = i;
    const fr = this.frames;
    const at = (key) => { const a = fr[key]; return isArr(a) ? a[i] : undefined; };

    const links = arr(at('links')).map(vec3);
    const r = this.armRadius;
    this.armPool.begin(); this.jointPool.begin();
    for (let k = 0; k < links.length; ++k) {
      if (!links[k]) continue;
      const j = this.jointPool.next();
      j.position.copy(links[k]); j.scale.setScalar(r * 1.35);
      if (k + 1 < links.length && links[k + 1]) placeSegment(this.armPool.next(), links[k], links[k + 1], r);
    }
    this.armPool.end(); this.jointPool.end();

    for (const [pool, key] of [[this.toolHullPool, 'tool_hull'], [this.trajHullPool, 'traj_hull']]) {
      pool.begin();
      for (const s of arr(at(key)).map(sphere4)) {
        if (!s) continue;
        const m = pool.next();
        m.position.copy(s.c); m.scale.setScalar(s.r);
      }
      pool.end();
    }

    // [x, y, z, r, nearest]: the spheres of the link nearest anything in orange
    this.linkHullPool.begin(); this.linkNearPool.begin();
    for (const e of arr(at('link_hull'))) {
      const s = sphere4(e);
      if (!s) continue;
      const m = (isArr(e) && num(e[4]) === 1 ? this.linkNearPool : this.linkHullPool).next();
      m.position.copy(s.c); m.scale.setScalar(s.r);
    }
    this.linkHullPool.end(); this.linkNearPool.end();

    if (this.pathLine) { this.pathGroup.remove(this.pathLine); this.pathLine.geometry.dispose(); this.pathLine = null; }
    const path = arr(at('path')).map(vec3).filter(Boolean);
    if (path.length >= 2) {
      this.pathLine = new THREE.Line(new THREE.BufferGeometry().setFromPoints(path), this.pathMat);
      this.pathGroup.add(this.pathLine);
    }

    this.obsSpheres.begin(); this.obsBoxes.begin(); this.obsCylinders.begin();
    for (const o of arr(at('obstacles'))) this.placeObstacle(o);
    this.obsSpheres.end(); this.obsBoxes.end(); this.obsCylinders.end();

    this.handPool.begin();
    const hand = vec3(at('hand'));
    if (hand) { const h = this.handPool.next(); h.position.copy(hand); h.scale.setScalar(Math.max(r * 1.6, 0.015)); }
    this.handPool.end();

    if (this.objectMesh) {
      const ps = pose7(at('object_pose'));
      if (ps) { this.objectMesh.position.copy(ps.p); this.objectMesh.quaternion.copy(ps.q); }
    }
    this.requestRender();
  }

  placeObstacle(o) {
    if (!o || typeof o !== 'object') return;
    const ps = pose7(o.pose);
    const s = arr(o.size).map(num);
    if (!ps) return;
    if (o.shape === 'sphere' && s[0] > 0) {
      const m = this.obsSpheres.next(); m.position.copy(ps.p); m.scale.setScalar(s[0]);
    } else if (o.shape === 'box' && s[0] > 0 && s[1] > 0 && s[2] > 0) {
      const m = this.obsBoxes.next(); m.position.copy(ps.p); m.quaternion.copy(ps.q); m.scale.set(s[0], s[1], s[2]);
    } else if ((o.shape === 'cylinder' || o.shape === 'capsule') && s[0] > 0 && s[1] >= 0) {
      // size [r, length], axis z of the pose; a capsule is a cylinder with two end spheres
      const m = this.obsCylinders.next(); m.position.copy(ps.p); m.quaternion.copy(ps.q); m.scale.set(s[0], s[0], Math.max(s[1], 1e-6));
      if (o.shape === 'capsule') {
        const axis = kZ.clone().applyQuaternion(ps.q);
        for (const sign of [-1, 1]) {
          const e = this.obsSpheres.next();
          e.position.copy(ps.p).addScaledVector(axis, sign * s[1] / 2); e.scale.setScalar(s[0]);
        }
      }
    }
  }

  /// Count of pixels that differ from the background, and a hash of the image (test hook).
  pixelStats() {
    this.render();
    const gl = this.renderer.getContext();
    const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    const px = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
    let drawn = 0, hash = 2166136261;
    for (let k = 0; k < px.length; k += 4) {
      if (Math.abs(px[k] - 0xf4) + Math.abs(px[k + 1] - 0xf6) + Math.abs(px[k + 2] - 0xf8) > 6) drawn += 1;
      hash = Math.imul(hash ^ (px[k] ^ (px[k + 1] << 8) ^ (px[k + 2] << 16)), 16777619) >>> 0;
    }
    return { width: w, height: h, drawn, total: w * h, hash };
  }
}

function buildLegend(replay) {
  const lg = $('legend');
  lg.replaceChildren();
  const fr = replay.frames;
  const some = (key) => arr(fr[key]).some((x) => (isArr(x) ? x.length > 0 : !!x));
  const dynamic = { arm: 'links', tool_hull: 'tool_hull', traj_hull: 'traj_hull', link_hull: 'link_hull', path: 'path',
    obstacles: 'obstacles', hand: 'hand' };
  for (const [name, l] of Object.entries(replay.layers)) {
    if (!(name in dynamic ? some(dynamic[name]) : l.group.children.length)) continue;
    const lab = el('label');
    const cb = el('input', { type: 'checkbox', 'data-layer': name });
    cb.checked = true;
    cb.addEventListener('change', () => { l.group.visible = cb.checked; replay.requestRender(); });
    const sw = el('span', { class: 'sw' });
    sw.style.background = '#' + l.color.toString(16).padStart(6, '0');
    lab.append(cb, sw, document.createTextNode(l.label));
    lg.appendChild(lab);
  }
}

// ---------------------------------------------------------------- plots
const kPalette = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#17becf', '#8c564b', '#e377c2', '#7f7f7f', '#bcbd22'];

function series(a, P) {
  const out = new Array(P);
  const src = arr(a);
  for (let k = 0; k < P; ++k) out[k] = k < src.length ? num(src[k]) : null;
  return out;
}
const hasData = (s) => s.some((v) => v !== null);

function plotDefs(data) {
  const pl = data.plots || {};
  const P = arr(pl.t).length;
  const S = (a) => series(a, P);
  const vecs = (a) => arr(a).map((x) => S(x));
  const M = Math.max(arr(pl.chi_lm).length, arr(pl.chi_N).length, arr(pl.chi_B).length);
  const axisNames = ['x', 'y', 'z'];
  const defs = [];
  defs.push({ title: 'ṡ and s', y: [{ label: 'ṡ (1/s)', scale: 'y' }, { label: 's', scale: 's', side: 1 }],
    series: [{ label: 'ṡ', data: S(pl.sd), stroke: kPalette[0], scale: 'y' }, { label: 's', data: S(pl.s), stroke: kPalette[1], scale: 's' }] });
  const tool = vecs(pl.tool), flm = vecs(pl.f_lm);
  for (let a = 0; a < 3; ++a) {
    defs.push({ title: `tool ${axisNames[a]} vs f_lm(s) ${axisNames[a]}`, y: [{ label: 'm' }],
      series: [{ label: `tool ${axisNames[a]}`, data: tool[a] || S(null), stroke: kPalette[a] },
        { label: `f_lm ${axisNames[a]}`, data: flm[a] || S(null), stroke: '#555', dash: [6, 4] }] });
  }
  defs.push({ title: 'orientation error', y: [{ label: 'rad' }],
    series: [{ label: 'orientation error', data: S(pl.orientation_error), stroke: kPalette[3] }] });
  const chiN = vecs(pl.chi_N), chiB = vecs(pl.chi_B), chiLm = vecs(pl.chi_lm);
  const nb = [];
  for (let j = 0; j < M; ++j) {
    if (chiN[j]) nb.push({ label: `χ_N[${j}]`, data: chiN[j], stroke: kPalette[j % 10] });
    if (chiB[j]) nb.push({ label: `χ_B[${j}]`, data: chiB[j], stroke: kPalette[j % 10], dash: [6, 4] });
  }
  defs.push({ title: 'χ_N (solid) and χ_B (dashed)', y: [{ label: '' }], series: nb });
  defs.push({ title: 'χ_lm', y: [{ label: '' }], series: chiLm.map((d, j) => ({ label: `χ_lm[${j}]`, data: d, stroke: kPalette[j % 10] })) });
  const clr = [{ label: 'clearance', data: S(pl.clearance), stroke: kPalette[2] }];
  const minC = data.expected ? num(data.expected.min_clearance_m) : null;
  if (minC !== null) clr.push({ label: 'expected minimum', data: new Array(P).fill(minC), stroke: kPalette[1], dash: [3, 3], ref: true });
  defs.push({ title: 'clearance (smallest hull distance)', y: [{ label: 'm' }], series: clr });
  defs.push({ title: 'QP iterations', y: [{ label: 'iterations' }],
    series: [{ label: 'iterations', data: S(pl.qp_iterations), stroke: kPalette[4], points: true }] });
  return { P, t: series(pl.t, P), defs };
}

class Plots {
  constructor(container, data, onSeek) {
    this.container = container;
    this.plots = [];
    this.markerT = null;
    const { P, t, defs } = plotDefs(data);
    this.P = P;
    // uPlot needs an ascending, non-null x: keep the samples whose t is a number.
    const keep = [];
    for (let k = 0; k < P; ++k) if (t[k] !== null && (keep.length === 0 || t[k] >= t[keep[keep.length - 1]])) keep.push(k);
    const x = keep.map((k) => t[k]);
    const self = this;
    const marker = {
      hooks: {
        draw: [(u) => {
          if (self.markerT === null) return;
          const px = u.valToPos(self.markerT, 'x', true);
          if (!(px >= u.bbox.left && px <= u.bbox.left + u.bbox.width)) return;
          const ctx = u.ctx;
          ctx.save();
          ctx.setLineDash([]);
          ctx.strokeStyle = '#e53935';
          ctx.lineWidth = 1.5 * (window.devicePixelRatio || 1);
          ctx.beginPath(); ctx.moveTo(px, u.bbox.top); ctx.lineTo(px, u.bbox.top + u.bbox.height); ctx.stroke();
          ctx.restore();
        }],
      },
    };
    for (const d of defs) {
      const box = el('div', { class: 'plot' });
      container.appendChild(box);
      const ser = d.series.map((s) => ({ ...s, data: keep.map((k) => s.data[k]) })).filter((s) => hasData(s.data));
      if (x.length < 2 || !ser.some((s) => !s.ref)) {
        box.appendChild(el('h3', {}, d.title));
        box.appendChild(el('div', { class: 'empty' }, 'no data'));
        continue;
      }
      const scales = { x: { time: false } };
      const axes = [{ label: 't (s)' }];
      for (const a of d.y) {
        const sc = a.scale || 'y';
        scales[sc] = { auto: true };
        axes.push({ scale: sc, label: a.label, side: a.side === 1 ? 1 : 3, grid: { show: a.side !== 1 } });
      }
      const opts = {
        title: d.title,
        width: this.widthOf(box),
        height: 230,
        plugins: [marker],
        scales,
        axes,
        cursor: { sync: { key: 'ramo' } },
        series: [{ label: 't (s)', value: (u, v) => (v === null ? '–' : v.toFixed(3)) }].concat(ser.map((s) => ({
          label: s.label, stroke: s.stroke, width: 1.5, scale: s.scale || 'y', dash: s.dash, spanGaps: false,
          points: { show: !!s.points, size: 3 },
          value: (u, v) => (v === null || v === undefined ? '–' : Math.abs(v) >= 100 ? v.toFixed(0) : v.toPrecision(4)),
        }))),
      };
      const u = new uPlot(opts, [x].concat(ser.map((s) => s.data)), box);
      u.over.addEventListener('click', () => {
        const left = u.cursor.left;
        if (left === null || left === undefined || left < 0) return;
        onSeek(u.posToVal(left, 'x'));
      });
      this.plots.push({ u, box });
    }
    new ResizeObserver(() => this.resize()).observe(container);
  }
  widthOf(box) { return Math.max(box.clientWidth - 10, 300); }
  resize() {
    for (const p of this.plots) {
      const w = this.widthOf(p.box);
      if (Math.abs(w - p.u.width) > 2) p.u.setSize({ width: w, height: 230 });
    }
  }
  setTime(t) {
    this.markerT = t;
    for (const p of this.plots) p.u.redraw(false, false);
  }
}

// ---------------------------------------------------------------- wiring
function start(data) {
  if (!data || typeof data !== 'object') throw new Error('report data is not a JSON object');
  $('loader').hidden = true;
  $('main').hidden = false;
  buildHeader(data);

  const replay = new Replay($('viewer'), data);
  buildLegend(replay);
  const times = replay.t;
  const states = arr(replay.frames.state);
  const slider = $('slider');
  slider.max = String(Math.max(replay.count - 1, 0));
  slider.disabled = replay.count === 0;

  let plots = null;
  const seekTime = (t) => {
    // the last frame at or before t
    let i = 0;
    for (let k = 0; k < times.length; ++k) if (times[k] !== null && times[k] <= t) i = k;
    show(i);
  };
  const show = (i) => {
    if (replay.count === 0) { $('time-label').textContent = 'no frames'; return; }
    replay.setFrame(i);
    const f = replay.frame;
    slider.value = String(f);
    const t = times[f];
    $('time-label').textContent = `t = ${t === null ? '–' : t.toFixed(3)} s  (frame ${f + 1}/${replay.count})`;
    const st = states[f];
    $('state-label').textContent = st === null || st === undefined ? '–' : String(st);
    if (plots) plots.setTime(t);
  };
  plots = new Plots($('plots'), data, seekTime);
  slider.addEventListener('input', () => { stop(); show(Number(slider.value)); });

  // play: advance the replay time at the chosen speed, frame = last one at or before it
  let playing = false, playT = 0, last = 0;
  const btn = $('play');
  const stop = () => { playing = false; btn.innerHTML = '&#9654; Play'; };
  const tick = (now) => {
    if (!playing) return;
    const dt = (now - last) / 1000;
    last = now;
    playT += dt * Number($('speed').value);
    seekTime(playT);
    if (replay.frame >= replay.count - 1) { stop(); return; }
    requestAnimationFrame(tick);
  };
  btn.addEventListener('click', () => {
    if (playing) { stop(); return; }
    if (replay.count < 2) return;
    if (replay.frame >= replay.count - 1) show(0);
    playT = times[replay.frame] ?? 0;
    playing = true;
    btn.innerHTML = '&#10074;&#10074; Pause';
    last = performance.now();
    requestAnimationFrame(tick);
  });

  show(0);
  window.ramoReport = {
    ready: true,
    frameCount: replay.count,
    plotCount: plots.plots.length,
    frame: () => replay.frame,
    setFrame: show,
    pixelStats: () => replay.pixelStats(),
  };
}

function main() {
  window.addEventListener('error', (e) => showError('error: ' + e.message));
  const text = $('ramo-report-data').textContent.trim();
  if (text.startsWith(kPlaceholderPrefix) || text === '') {
    $('loader').hidden = false;
    window.ramoReport = { ready: true, empty: true };
    $('file-input').addEventListener('change', async (ev) => {
      const f = ev.target.files && ev.target.files[0];
      if (!f) return;
      try { start(JSON.parse(await f.text())); } catch (e) { showError(String(e)); }
    });
    return;
  }
  let data;
  try { data = JSON.parse(text); } catch (e) { showError('the embedded report data is not valid JSON: ' + e.message); return; }
  start(data);
}

main();
