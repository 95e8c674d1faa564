// Writes a synthetic but schema-valid report_data.json (docs/report.md, "report data") so the
// page can be built and tested without the simulator. Deterministic: a seeded PRNG, no clock.
//
//   node sample_data.mjs OUT.json [--minimal]
//
// The full sample has every array; --minimal leaves out every optional array (cloud,
// manifold, hand, obstacles, trajectory hulls, χ_B, clearance) and puts `null`s in the plots,
// to show the page copes with both.
import fs from 'node:fs';

const args = process.argv.slice(2);
const outPath = args.find((a) => !a.startsWith('--'));
const minimal = args.includes('--minimal');
if (!outPath) { console.error('usage: node sample_data.mjs OUT.json [--minimal]'); process.exit(2); }

// mulberry32: a small seeded PRNG (deterministic across platforms)
let seed = 0x5eed1234 >>> 0;
function rand() {
  seed = (seed + 0x6d2b79f5) >>> 0;
  let t = seed;
  t = Math.imul(t ^ (t >>> 15), t | 1);
  t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
  return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
}
const gauss = () => Math.sqrt(-2 * Math.log(1 - rand())) * Math.cos(2 * Math.PI * rand());

// A 6-joint arm: yaw q0 about z, then pitches q1..q4 in the arm's vertical plane, q5 a tool roll.
const kL = [0.16, 0.42, 0.39, 0.10, 0.12];
function fk(q) {
  const pts = [[0, 0, 0], [0, 0, kL[0]]];
  let a = 0, r = 0, z = kL[0];
  for (let k = 1; k <= 4; ++k) {
    a += q[k];
    r += kL[k] * Math.cos(a);
    z += kL[k] * Math.sin(a);
    pts.push([r * Math.cos(q[0]), r * Math.sin(q[0]), z]);
  }
  pts.push(pts[pts.length - 1].slice()); // tool frame at the flange (q5 is a roll)
  return pts;
}
const lerp = (a, b, s) => a.map((v, k) => v + (b[k] - v) * s);
const q0 = [-0.6, 1.2, -1.9, -0.9, 0.0, 0.0];
const q1 = [0.45, 0.55, -1.25, -0.85, 0.0, 0.6];
const smooth = (x) => (x <= 0 ? 0 : x >= 1 ? 1 : x * x * (3 - 2 * x));
const T = 8.0, t0 = 0.5, t1 = 7.0;
const sOf = (t) => smooth((t - t0) / (t1 - t0));
const sdOf = (t) => { const x = (t - t0) / (t1 - t0); return x <= 0 || x >= 1 ? 0 : 6 * x * (1 - x) / (t1 - t0); };
// the deformation χ of the path (a lift of the elbow while the obstacle crosses)
const chiOf = (t) => 0.35 * Math.exp(-(((t - 3.4) / 0.9) ** 2));
const qAt = (s, chi) => { const q = lerp(q0, q1, s); q[1] += chi * Math.sin(Math.PI * s); q[2] -= 0.6 * chi * Math.sin(Math.PI * s); return q; };
const toolAt = (s, chi) => { const p = fk(qAt(s, chi)); return p[p.length - 1]; };

const goal = toolAt(1, 0);
const obj = { shape: 'sphere', size: [0.04], pose: [goal[0], goal[1], goal[2] - 0.045, 1, 0, 0, 0] };
const bc = [obj.pose[0], obj.pose[1]];
const binH = 0.32, binW = 0.36, wall = 0.01, floorZ = obj.pose[2] - 0.05;
const boxes = [
  { name: 'table', size: [1.2, 1.0, 0.02], pose: [bc[0], bc[1], floorZ - 0.02, 1, 0, 0, 0] },
  { name: 'bin_floor', size: [binW, binW, wall], pose: [bc[0], bc[1], floorZ - wall / 2, 1, 0, 0, 0] },
  { name: 'bin_wall_left', size: [binW, wall, binH], pose: [bc[0], bc[1] + binW / 2, floorZ + binH / 2, 1, 0, 0, 0] },
  { name: 'bin_wall_right', size: [binW, wall, binH], pose: [bc[0], bc[1] - binW / 2, floorZ + binH / 2, 1, 0, 0, 0] },
  { name: 'bin_wall_front', size: [wall, binW, binH], pose: [bc[0] - binW / 2, bc[1], floorZ + binH / 2, 1, 0, 0, 0] },
  { name: 'bin_wall_back', size: [wall, binW, binH], pose: [bc[0] + binW / 2, bc[1], floorZ + binH / 2, 1, 0, 0, 0] },
];

// the point cloud: the bin's inner faces and the object, with 2 mm noise
const cloud = [];
const noisy = (p) => p.map((v) => v + 0.002 * gauss());
for (let k = 0; k < 3000; ++k) {
  const u = rand() - 0.5, v = rand();
  const face = Math.floor(rand() * 5);
  const h = binW / 2 - wall / 2;
  if (face === 0) cloud.push(noisy([bc[0] + u * binW, bc[1] + (rand() - 0.5) * binW, floorZ]));
  else if (face === 1) cloud.push(noisy([bc[0] + u * binW, bc[1] + h, floorZ + v * binH]));
  else if (face === 2) cloud.push(noisy([bc[0] + u * binW, bc[1] - h, floorZ + v * binH]));
  else if (face === 3) cloud.push(noisy([bc[0] - h, bc[1] + u * binW, floorZ + v * binH]));
  else cloud.push(noisy([bc[0] + h, bc[1] + u * binW, floorZ + v * binH]));
}
const onSphere = (c, r, upper) => {
  const z = upper ? rand() : 2 * rand() - 1, ph = 2 * Math.PI * rand(), rr = Math.sqrt(1 - z * z);
  return [c[0] + r * rr * Math.cos(ph), c[1] + r * rr * Math.sin(ph), c[2] + r * z];
};
for (let k = 0; k < 800; ++k) cloud.push(noisy(onSphere(obj.pose, 0.04, false)));
const manifold = [];
for (let k = 0; k < 600; ++k) manifold.push(onSphere(obj.pose, 0.045, true));

// 3D frames at 30 Hz
const F = Math.round(T * 30) + 1;
const frames = { t: [], links: [], tool_hull: [], traj_hull: [], link_hull: [], path: [], nominal_path: [], obstacles: [], hand: [], object_pose: [], state: [] };
for (let k = 0; k < 30; ++k) frames.nominal_path.push(toolAt(k / 29, 0));
const obstacleAt = (t) => [0.5, 0.25 * (t - 3.4), 0.37];
const handAt = (t) => (t < 4.0 ? null : [0.15, 0.6 - 0.06 * (t - 4), 0.55 - 0.02 * (t - 4)]);
const stateAt = (t) => (t < t0 ? 'Init' : t < t1 ? 'Approach' : t < T - 0.3 ? 'Grasp' : 'Done');
const hullOf = (links) => {
  const a = links[links.length - 3], b = links[links.length - 1];
  return [0, 0.5, 1].map((w) => [...lerp(a, b, w), 0.035]);
};
for (let i = 0; i < F; ++i) {
  const t = i / 30, s = sOf(t), chi = chiOf(t);
  const links = fk(qAt(s, chi));
  frames.t.push(t);
  frames.links.push(links);
  frames.tool_hull.push(hullOf(links));
  // three spheres along every arm segment; the segment nearest the obstacle's path flagged
  const lh = [];
  for (let k = 1; k + 2 < links.length; ++k) {
    for (const w of [0.25, 0.5, 0.75]) lh.push([...lerp(links[k], links[k + 1], w), 0.05, k === 2 + (i % 2) ? 1 : 0]);
  }
  frames.link_hull.push(lh);
  const th = [];
  for (let h = 1; h <= 5; ++h) th.push(...hullOf(fk(qAt(Math.min(s + 0.06 * h, 1), chi))).slice(1));
  frames.traj_hull.push(th);
  const path = [];
  for (let k = 0; k < 30; ++k) path.push(toolAt(k / 29, chi));
  frames.path.push(path);
  frames.obstacles.push([
    { shape: 'sphere', size: [0.06], pose: [...obstacleAt(t), 1, 0, 0, 0] },
    { shape: 'capsule', size: [0.025, 0.2], pose: [bc[0] - 0.45, bc[1] + 0.4, 0.3 + 0.02 * Math.sin(t), Math.cos(0.4), Math.sin(0.4), 0, 0] },
  ]);
  frames.hand.push(handAt(t));
  frames.object_pose.push([obj.pose[0] + 0.001 * gauss(), obj.pose[1] + 0.001 * gauss(), obj.pose[2], 1, 0, 0, 0]);
  frames.state.push(stateAt(t));
}

// plots: 600 samples
const P = 600, M = 4;
const plots = { t: [], s: [], sd: [], tool: [[], [], []], f_lm: [[], [], []], orientation_error: [], chi_lm: [], chi_N: [], chi_B: [], clearance: [], qp_iterations: [] };
for (let j = 0; j < M; ++j) { plots.chi_lm.push([]); plots.chi_N.push([]); plots.chi_B.push([]); }
let minClear = Infinity;
for (let k = 0; k < P; ++k) {
  const t = (T * k) / (P - 1), s = sOf(t), chi = chiOf(t);
  plots.t.push(t); plots.s.push(s); plots.sd.push(sdOf(t));
  const tp = toolAt(s, chi), fl = toolAt(s, 0);
  for (let a = 0; a < 3; ++a) { plots.tool[a].push(tp[a]); plots.f_lm[a].push(fl[a]); }
  plots.orientation_error.push(k === 0 ? null : 0.7 * (1 - s) + 0.003 * Math.abs(gauss()));
  for (let j = 0; j < M; ++j) {
    plots.chi_lm[j].push(0.2 * Math.sin(0.5 * t + j) * (1 - s));
    plots.chi_N[j].push(j === 0 ? chi : 0.05 * j * chi);
    plots.chi_B[j].push(j === 0 ? -chi * 0.4 : 0.02 * j * Math.cos(t));
  }
  const o = obstacleAt(t);
  let d = Infinity;
  for (const h of hullOf(fk(qAt(s, chi)))) d = Math.min(d, Math.hypot(h[0] - o[0], h[1] - o[1], h[2] - o[2]) - h[3] - 0.06);
  plots.clearance.push(d < 0.4 ? d : null);
  if (d < 0.4) minClear = Math.min(minClear, d);
  plots.qp_iterations.push(3 + Math.round(6 * chi / 0.35 + 2 * rand()));
}

const data = {
  version: 1,
  scenario: minimal ? 'sample_minimal' : 'sample_bin',
  description: minimal
    ? 'Synthetic sample without the optional arrays (cloud, manifold, hand, obstacles, trajectory hulls, χ_B, clearance).'
    : 'Synthetic sample data of the report page: a 6-joint arm approaching a sphere in a bin while a spherical obstacle crosses the path and a hand comes close. Not a simulation.',
  expected: { outcome: 'goal_reached', min_clearance_m: 0.02, max_time_s: 12.0 },
  metrics: {
    goal_reached: true, time_to_goal_s: t1, final_position_error_m: 0.0012, final_orientation_error_rad: 0.004,
    min_clearance_m: minimal ? null : minClear, max_joint_velocity_ratio: 0.62, qp_fallbacks: 0, cycles: 8000,
    max_step_us: 412.5, faults: [], expected_met: true,
  },
  dims: { joints: 6, M, H: 5, tool_dof: ['theta_z'] },
  scene: { object: obj, boxes, cloud, manifold },
  frames,
  plots,
};
if (minimal) {
  delete data.scene.cloud; delete data.scene.manifold;
  delete data.frames.hand; delete data.frames.obstacles; delete data.frames.traj_hull; delete data.frames.link_hull;
  delete data.plots.chi_B; delete data.plots.clearance;
  data.plots.sd[10] = null; data.plots.tool[2][20] = null;
  data.frames.links[5] = [];
}
const round = (k, v) => (typeof v === 'number' ? (Number.isInteger(v) ? v : Number(v.toFixed(5))) : v);
fs.writeFileSync(outPath, JSON.stringify(data, round));
console.log(`sample report data: ${outPath} (${F} frames, ${P} plot samples${minimal ? ', minimal' : ''})`);
