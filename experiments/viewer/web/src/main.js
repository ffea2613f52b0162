// Replay page of `slung view`: reads the JSON that `slung view` embeds in
// <script id="slung-data">, builds the three.js scene, the controls and the
// time plot. Coordinates are F_I (NED, m) throughout: the camera's up is -z.
// Test hooks on <body>: data-rendered="1" after the first frame is drawn,
// data-frame (frame shown), data-cables (first track: "taut"/"slack" per cable).
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { buildRunScene, buildCampaignScene } from './scene.js';
import { TimePlot } from './plot.js';
import { frameAt } from './frame_at.js';

const STYLE = `
body { margin: 0; font: 13px sans-serif; background: #1e1f24; color: #ddd; }
#scene { width: 100vw; height: 62vh; display: block; }
#controls { display: flex; gap: 10px; align-items: center; padding: 4px 10px; flex-wrap: wrap; }
#controls input[type=range] { flex: 1; min-width: 200px; }
#readout { font-family: monospace; white-space: pre; }
#plot { width: 100vw; height: 24vh; display: block; }
#legend { position: absolute; top: 6px; left: 10px; font-family: monospace; white-space: pre;
          pointer-events: none; text-shadow: 0 0 3px #000; }
`;

function element(tag, attrs = {}, parent = document.body) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'text') e.textContent = v; else e.setAttribute(k, v);
  }
  parent.appendChild(e);
  return e;
}

function buildControls(frameCount) {
  const bar = element('div', { id: 'controls' });
  const play = element('button', { id: 'play', text: 'play' }, bar);
  const slider = element('input', { id: 'slider', type: 'range', min: 0, max: frameCount - 1,
                                    step: 1, value: 0 }, bar);
  const time = element('span', { id: 'time', text: 't = 0 s' }, bar);
  element('label', { for: 'speed', text: 'speed' }, bar);
  const speed = element('select', { id: 'speed' }, bar);
  for (const s of [0.25, 0.5, 1, 2, 4, 8]) {
    const o = element('option', { value: s, text: `${s}x` }, speed);
    if (s === 1) o.selected = true;
  }
  const followLabel = element('label', { text: ' follow payload' }, bar);
  const follow = document.createElement('input');
  follow.type = 'checkbox';
  follow.id = 'follow';
  follow.checked = true;
  followLabel.prepend(follow);
  const all = element('button', { id: 'all', text: 'whole scene' }, bar);
  const readout = element('span', { id: 'readout' }, bar);
  return { play, slider, time, speed, follow, all, readout };
}

function main() {
  const data = JSON.parse(document.getElementById('slung-data').textContent);
  document.title = data.title;
  element('style', { text: STYLE }, document.head);
  const container = element('div', { id: 'scene' });
  const legend = element('div', { id: 'legend' });

  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio);
  container.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x1e1f24);
  scene.add(new THREE.AmbientLight(0xffffff, 0.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.2);
  sun.position.set(-5, -3, -10);
  scene.add(sun);
  const camera = new THREE.PerspectiveCamera(50, 1, 0.05, 5000);
  camera.up.set(0, 0, -1);
  const controls = new OrbitControls(camera, renderer.domElement);

  const view = data.kind === 'campaign' ? buildCampaignScene(THREE, scene, data)
                                        : buildRunScene(THREE, scene, data);
  const times = view.times;
  const ui = buildControls(times.length);
  const plot = new TimePlot(element('canvas', { id: 'plot' }), view.plotSeries);

  const box = view.bounds;
  const centre = box.getCenter(new THREE.Vector3());
  const size = Math.max(box.getSize(new THREE.Vector3()).length(), 5);
  const lookFrom = new THREE.Vector3(-0.8, -0.7, -0.5).normalize();
  // Whole scene, or the vehicle at `focus` from a few cable lengths away.
  function frameCamera(focus, distance, from = lookFrom) {
    controls.target.copy(focus);
    camera.position.copy(focus).addScaledVector(from.clone().normalize(), distance);
    controls.update();
  }
  ui.all.addEventListener('click', () => {
    ui.follow.checked = false;
    frameCamera(centre, size);
  });
  scene.add(new THREE.AxesHelper(1));
  const grid = new THREE.GridHelper(2 * size, 20, 0x555555, 0x333333);
  grid.rotation.x = Math.PI / 2;  // GridHelper lies in x-z; NED's ground plane is x-y.
  grid.position.set(centre.x, centre.y, 0);
  scene.add(grid);

  let frame = -1;
  let playing = false;
  let simTime = times[0];
  let lastFollow = null;
  function resize() {
    const w = container.clientWidth, h = container.clientHeight;
    renderer.setSize(w, h, false);
    renderer.domElement.style.width = '100%';
    renderer.domElement.style.height = '100%';
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    plot.resize();
  }
  function show(index) {
    frame = index;
    const state = view.update(index);
    ui.slider.value = index;
    ui.time.textContent = `t = ${times[index].toFixed(2)} s`;
    ui.readout.textContent = state.readout;
    legend.textContent = state.legend;
    document.body.dataset.frame = String(index);
    if (state.cables) document.body.dataset.cables = state.cables.join(',');
    if (ui.follow.checked && state.focus) {
      if (lastFollow) {
        const delta = state.focus.clone().sub(lastFollow);
        camera.position.add(delta);
        controls.target.add(delta);
      }
      lastFollow = state.focus.clone();
    } else {
      lastFollow = null;
    }
    plot.draw(times[index]);
  }
  ui.slider.addEventListener('input', () => {
    simTime = times[Number(ui.slider.value)];
    show(Number(ui.slider.value));
  });
  ui.play.addEventListener('click', () => {
    playing = !playing;
    if (playing && frame === times.length - 1) simTime = times[0];
    ui.play.textContent = playing ? 'pause' : 'play';
  });
  window.addEventListener('resize', resize);
  resize();
  show(0);
  if (view.vehicleSize) frameCamera(view.update(0).focus, view.vehicleSize);
  else frameCamera(centre, size);

  let wall = performance.now();
  let drawn = false;
  function tick(now) {
    const dt = Math.min((now - wall) / 1000, 0.1);
    wall = now;
    if (playing) {
      simTime += dt * Number(ui.speed.value);
      if (simTime >= times[times.length - 1]) {
        simTime = times[times.length - 1];
        playing = false;
        ui.play.textContent = 'play';
      }
      const next = frameAt(times, simTime);
      if (next !== frame) show(next);
    }
    controls.update();
    renderer.render(scene, camera);
    if (!drawn) {
      drawn = true;
      document.body.dataset.rendered = '1';
    }
    requestAnimationFrame(tick);
  }
  requestAnimationFrame(tick);
  window.slungViewer = { show, frameCount: times.length, data,
                         setCablesVisible: (v) => view.setCablesVisible && view.setCablesVisible(v),
                         // Camera `distance` (m) from the payload shown, along `from` (F_I).
                         lookAtPayload: (distance, from) => frameCamera(
                             view.update(frame).focus, distance, new THREE.Vector3(...from)) };
}

main();
