// Scene builders of the replay page. Each returns
//   { times, bounds, plotSeries, update(frame) -> { readout, legend, focus, cables } }
// where `times` (s) indexes the slider. Geometry is in F_I (NED, m); bodies are
// posed by their quaternions R_I* given as (w, x, y, z).
import { frameAt } from './frame_at.js';

const TRACK_COLORS = [0x4f9dff, 0xffa040, 0x66dd88, 0xdd66cc];
const ARM_M = 0.22;      // quad arm, centre to rotor, m (drawing only)
const ROTOR_M = 0.09;    // rotor disc radius, m (drawing only)

function vec3(THREE, a, i) { return new THREE.Vector3(a[3 * i], a[3 * i + 1], a[3 * i + 2]); }

function quat(THREE, a, i) {  // (w, x, y, z) -> three's (x, y, z, w)
  return new THREE.Quaternion(a[4 * i + 1], a[4 * i + 2], a[4 * i + 3], a[4 * i]);
}

function tensionColor(THREE, tension_N, max_N) {
  const u = max_N > 0 ? Math.min(Math.max(tension_N / max_N, 0), 1) : 0;
  return new THREE.Color().setHSL(0.66 * (1 - u), 1.0, 0.55);
}

// Payload plate through the anchors (ordered by angle about the CM in F_P's
// x-y plane) plus its x axis.
function makePayload(THREE, anchors, color) {
  const group = new THREE.Group();
  const sorted = anchors.slice().sort((a, b) => Math.atan2(a[1], a[0]) - Math.atan2(b[1], b[0]));
  const shape = new THREE.Shape(sorted.map((a) => new THREE.Vector2(a[0], a[1])));
  const plate = new THREE.Mesh(new THREE.ShapeGeometry(shape),
      new THREE.MeshStandardMaterial({ color, side: THREE.DoubleSide, transparent: true,
                                       opacity: 0.85 }));
  plate.position.z = anchors.reduce((s, a) => s + a[2], 0) / anchors.length;
  group.add(plate);
  const reach = Math.max(0.3, ...anchors.map((a) => Math.hypot(a[0], a[1]))) * 1.3;
  const axis = new THREE.BufferGeometry().setFromPoints(
      [new THREE.Vector3(0, 0, 0), new THREE.Vector3(reach, 0, 0)]);
  group.add(new THREE.Line(axis, new THREE.LineBasicMaterial({ color: 0xff3030 })));
  return group;
}

// X-frame with four rotor discs in the body x-y plane (FRD).
function makeQuad(THREE, color) {
  const group = new THREE.Group();
  const armMaterial = new THREE.MeshStandardMaterial({ color: 0xcccccc });
  const rotorMaterial = new THREE.MeshStandardMaterial({ color, transparent: true, opacity: 0.6,
                                                         side: THREE.DoubleSide });
  for (const angle of [Math.PI / 4, -Math.PI / 4]) {
    const arm = new THREE.Mesh(new THREE.BoxGeometry(2 * ARM_M, 0.02, 0.02), armMaterial);
    arm.rotation.z = angle;
    group.add(arm);
  }
  for (let k = 0; k < 4; ++k) {
    const a = Math.PI / 4 + k * Math.PI / 2;
    const disc = new THREE.Mesh(new THREE.CircleGeometry(ROTOR_M, 24), rotorMaterial);
    disc.position.set(ARM_M * Math.cos(a), ARM_M * Math.sin(a), -0.02);
    group.add(disc);
  }
  return group;
}

function makeLine(THREE, flat, material) {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(flat, 3));
  return new THREE.Line(geometry, material);
}

function maxOf(a) { let m = 0; for (const v of a) if (v > m) m = v; return m; }

function buildTrack(THREE, scene, data, track, color) {
  const n = data.n_quads;
  const payload = makePayload(THREE, data.anchors_P_m, color);
  scene.add(payload);
  const quads = [], cables = [];
  const tautMaterial = () => new THREE.LineBasicMaterial({ color: 0xffffff });
  const slackMaterial = new THREE.LineDashedMaterial({ color: 0x888888, dashSize: 0.05,
                                                       gapSize: 0.05 });
  for (let j = 0; j < n; ++j) {
    const quad = makeQuad(THREE, color);
    scene.add(quad);
    quads.push(quad);
    const line = makeLine(THREE, [0, 0, 0, 0, 0, 0], tautMaterial());
    line.frustumCulled = false;  // its vertices move every frame; the cached bounds would not.
    line.userData.taut = line.material;
    line.userData.slack = slackMaterial;
    scene.add(line);
    cables.push(line);
  }
  const trail = makeLine(THREE, track.payload_position,
                         new THREE.LineBasicMaterial({ color, transparent: true, opacity: 0.7 }));
  scene.add(trail);
  if (track.path && track.path.length >= 6) {
    scene.add(makeLine(THREE, track.path, new THREE.LineBasicMaterial({ color: 0xe8d44d })));
  }
  const maxTension_N = maxOf(track.cable_tension);
  const anchorsP = data.anchors_P_m.map((a) => new THREE.Vector3(a[0], a[1], a[2]));

  function update(i) {
    const x_p = vec3(THREE, track.payload_position, i);
    const R_IP = quat(THREE, track.payload_quaternion, i);
    payload.position.copy(x_p);
    payload.quaternion.copy(R_IP);
    trail.geometry.setDrawRange(0, i + 1);
    const states = [], tensions = [];
    for (let j = 0; j < n; ++j) {
      quads[j].position.copy(vec3(THREE, track.quad_position, i * n + j));
      quads[j].quaternion.copy(quat(THREE, track.quad_quaternion, i * n + j));
      const anchor = anchorsP[j].clone().applyQuaternion(R_IP).add(x_p);
      const tip = anchor.clone().add(vec3(THREE, track.cable_vector, i * n + j));
      const cable = cables[j];
      cable.geometry.setFromPoints([anchor, tip]);
      const taut = track.cable_taut[i * n + j] >= 0.5;
      const tension_N = track.cable_tension[i * n + j];
      cable.material = taut ? cable.userData.taut : cable.userData.slack;
      if (taut) cable.material.color.copy(tensionColor(THREE, tension_N, maxTension_N));
      else cable.computeLineDistances();
      states.push(taut ? 'taut' : 'slack');
      tensions.push(`T${j + 1}=${tension_N.toFixed(2)}N${taut ? '' : ' (slack)'}`);
    }
    return { focus: x_p, cables: states, readout: tensions.join('  ') };
  }
  return { update, maxTension_N, cables };
}

function trackBounds(THREE, tracks) {
  const box = new THREE.Box3();
  for (const tr of tracks) {
    for (const key of ['payload_position', 'quad_position', 'path']) {
      const a = tr[key] || [];
      for (let i = 0; i < a.length; i += 3) box.expandByPoint(new THREE.Vector3(a[i], a[i + 1], a[i + 2]));
    }
  }
  return box;
}

function plotSeriesOf(data) {
  const track = data.tracks[0];
  const n = data.n_quads;
  const top = [];
  for (const [k, tr] of data.tracks.entries()) {
    const color = '#' + TRACK_COLORS[k % TRACK_COLORS.length].toString(16).padStart(6, '0');
    if (tr.path_error_norm) {
      top.push({ label: `|e_p| ${tr.label} (m)`, t: tr.path_error_norm.t,
                 v: tr.path_error_norm.v, color });
    } else {
      top.push({ label: `height -z ${tr.label} (m)`, t: tr.t,
                 v: tr.t.map((_, i) => -tr.payload_position[3 * i + 2]), color });
    }
  }
  const bottom = [];
  for (let j = 0; j < n; ++j) {
    bottom.push({ label: `T${j + 1} ${track.label} (N)`, t: track.t,
                  v: track.t.map((_, i) => track.cable_tension[i * n + j]),
                  color: `hsl(${(360 * j) / n}, 70%, 60%)` });
  }
  return [top, bottom];
}

export function buildRunScene(THREE, scene, data) {
  const built = data.tracks.map((tr, k) =>
      buildTrack(THREE, scene, data, tr, TRACK_COLORS[k % TRACK_COLORS.length]));
  const times = data.tracks[0].t;
  const legendLines = data.tracks.map((tr, k) => `${k ? 'overlay' : 'shown  '}: ${tr.label}` +
      `  (max tension ${built[k].maxTension_N.toFixed(1)} N)`);
  legendLines.unshift(`${data.title}  [status: ${data.status}]`);
  legendLines.push('cables: blue (0 N) .. red (max), grey dashed = slack; yellow = path');
  // Camera distance for the vehicle: 2.5 times its farthest quad from the payload at t0.
  const tr0 = data.tracks[0];
  let reach = 1;
  for (let j = 0; j < data.n_quads; ++j) {
    reach = Math.max(reach, vec3(THREE, tr0.quad_position, j).distanceTo(vec3(THREE, tr0.payload_position, 0)));
  }
  return {
    times,
    vehicleSize: 2.5 * reach,
    setCablesVisible(visible) {
      for (const b of built) for (const c of b.cables) c.visible = visible;
    },
    bounds: trackBounds(THREE, data.tracks),
    plotSeries: plotSeriesOf(data),
    update(i) {
      let first = null;
      const readouts = [];
      data.tracks.forEach((tr, k) => {
        const index = k === 0 ? i : frameAt(tr.t, times[i]);
        const state = built[k].update(index);
        if (k === 0) first = state;
        readouts.push(`${tr.label}: ${state.readout}`);
      });
      return { focus: first.focus, cables: first.cables, readout: readouts.join('   '),
               legend: legendLines.join('\n') };
    },
  };
}

// Viridis-like map of u in [0, 1].
function mapColor(THREE, u) {
  const stops = [[0.267, 0.005, 0.329], [0.229, 0.322, 0.546], [0.128, 0.567, 0.551],
                 [0.369, 0.789, 0.383], [0.993, 0.906, 0.144]];
  if (!Number.isFinite(u)) return new THREE.Color(0.5, 0.5, 0.5);
  const x = Math.min(Math.max(u, 0), 1) * (stops.length - 1);
  const k = Math.min(Math.floor(x), stops.length - 2), f = x - k;
  const c = stops[k].map((s, m) => s + f * (stops[k + 1][m] - s));
  return new THREE.Color(c[0], c[1], c[2]);
}

export function buildCampaignScene(THREE, scene, data) {
  const [lo, hi] = data.value_range;
  const markers = [];
  let longest = data.runs[0];
  for (const run of data.runs) {
    if (run.t.length > longest.t.length) longest = run;
    const u = hi > lo ? (run.value - lo) / (hi - lo) : 0.5;
    const color = mapColor(THREE, run.value === null ? NaN : u);
    scene.add(makeLine(THREE, run.payload_position, new THREE.LineBasicMaterial({ color })));
    const marker = new THREE.Mesh(new THREE.SphereGeometry(0.08, 12, 8),
                                  new THREE.MeshStandardMaterial({ color }));
    scene.add(marker);
    markers.push(marker);
    run.cssColor = '#' + color.getHexString();
  }
  const times = longest.t;
  const legend = [`${data.title}: ${data.runs.length} runs`,
                  `colour: ${data.color_by} from ${lo} (purple) to ${hi} (yellow); grey = missing`];
  const top = data.runs.map((run) => ({
    label: `run ${run.name}`, t: run.t, color: run.cssColor,
    v: run.t.map((_, i) => -run.payload_position[3 * i + 2]) }));
  return {
    times,
    bounds: trackBounds(THREE, data.runs),
    plotSeries: [top],
    update(i) {
      data.runs.forEach((run, k) => {
        markers[k].position.copy(vec3(THREE, run.payload_position, frameAt(run.t, times[i])));
      });
      return { focus: null, cables: null, readout: `payload height -z (m) in the plot`,
               legend: legend.join('\n') };
    },
  };
}
