// The viewer of `ajar replay` (bench/replay.h): reads the episode's data from the page's
// <script type="application/json" id="ajar-replay-data"> and plays it in 3D with three.js.
// Bundled by esbuild into one IIFE at build time (bench/CMakeLists.txt); the HTML carries it inline,
// so the page needs no server and no network.
//
// Frames: W is ajar's world frame, z up (camera.up is set to match); every pose in the data is a
// position [x, y, z] in m and a unit quaternion [x, y, z, w], the order three.js uses. A body's
// shapes are given in the body's frame and placed as children of the body's Object3D, so three.js
// composes X_WB * X_BS; a cylinder is along its frame's z axis in ajar and along y in three.js.
//
// For tests and scripts: window.ajarReplay = {frameCount, frame, playing, ready, setFrame(i),
// play(), pause(), mechanismScreenRect(), readyAt_ms}; ready turns true once the first frame is
// drawn and playback has started (readyAt_ms: then, in ms since the navigation started). Stable element ids: #play, #speed, #scrubber, #time, #opening, #force,
// #reason, #viewport.
import {
  ArrowHelper,
  BoxGeometry,
  Box3,
  BufferGeometry,
  Color,
  CylinderGeometry,
  DirectionalLight,
  EdgesGeometry,
  Float32BufferAttribute,
  GridHelper,
  Group,
  HemisphereLight,
  Line,
  LineBasicMaterial,
  LineSegments,
  MathUtils,
  Mesh,
  MeshStandardMaterial,
  PerspectiveCamera,
  Scene,
  SphereGeometry,
  Vector3,
  WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

const COLOURS = {
  link: 0xe8833a,
  platform: 0x7d8590,
  mechanism: 0x3f78c0,
  furniture: 0xcdbb98,
  closedMechanism: 0xa9b9cc,
  zone: 0xd04040,
  constraint: 0x606060,
  path: 0x1b9e3e,
  grasp: 0xc0208a,
  force: 0xd62728,
  estimate: 0x1f77b4,
  estimateInDeadBand: 0x9aa5b1,
  background: 0xf4f4f2,
};
const SPEEDS = [0.1, 0.25, 0.5, 1, 2, 4];
const ESTIMATE_ARROW_M = 0.25;  // the estimate is a direction: drawn this long
const FORCE_ARROW_AT_LIMIT_M = 0.3;  // the force arrow is this long at the law's force limit
const MIN_ARROW_M = 1e-4;  // shorter arrows are hidden (no direction to draw)

function readData() {
  const element = document.getElementById('ajar-replay-data');
  if (!element) throw new Error('ajar replay: the page has no #ajar-replay-data element');
  const data = JSON.parse(element.textContent);
  if (data.version !== 1) throw new Error(`ajar replay: data version ${data.version}, expected 1`);
  return data;
}

function shapeGeometry(shape) {
  switch (shape.kind) {
    case 'box':
      return new BoxGeometry(shape.size[0], shape.size[1], shape.size[2]);
    case 'cylinder': {
      // three.js's cylinder is along y; ajar's along z: turn it +90 deg about x (y -> z).
      const geometry = new CylinderGeometry(shape.radius, shape.radius, shape.length, 24);
      geometry.rotateX(Math.PI / 2);
      return geometry;
    }
    case 'sphere':
      return new SphereGeometry(shape.radius, 20, 14);
    case 'convex': {
      // A mesh's convex hull: flat vertex list (x, y, z per vertex) and triangle indices.
      const geometry = new BufferGeometry();
      geometry.setAttribute('position', new Float32BufferAttribute(shape.vertices, 3));
      geometry.setIndex(shape.triangles);
      const faceted = geometry.toNonIndexed();  // one normal per face: flat-shaded facets
      faceted.computeVertexNormals();
      return faceted;
    }
    default:
      throw new Error(`ajar replay: unknown shape kind '${shape.kind}'`);
  }
}

// A shape as a mesh with its outline, posed by shape.p and shape.q in its parent's frame.
function shapeObject(shape, colour, { opacity = 1, edges = true } = {}) {
  const geometry = shapeGeometry(shape);
  const material = new MeshStandardMaterial({
    color: colour,
    roughness: 0.8,
    metalness: 0.05,
    transparent: opacity < 1,
    opacity,
    depthWrite: opacity >= 1,
  });
  const mesh = new Mesh(geometry, material);
  const object = new Group();
  object.add(mesh);
  if (edges) {
    const outline = new LineSegments(
      new EdgesGeometry(geometry, 30),
      new LineBasicMaterial({ color: new Color(colour).multiplyScalar(0.55) }),
    );
    object.add(outline);
  }
  object.position.fromArray(shape.p);
  object.quaternion.fromArray(shape.q).normalize();
  return object;
}

function lineFromPoints(flat, colour, opacity) {
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new Float32BufferAttribute(flat, 3));
  const material = new LineBasicMaterial({ color: colour, transparent: opacity < 1, opacity });
  return new Line(geometry, material);
}

function element(tag, attributes = {}, text = '') {
  const e = document.createElement(tag);
  for (const [key, value] of Object.entries(attributes)) e.setAttribute(key, value);
  if (text) e.textContent = text;
  return e;
}

function buildUi(data) {
  const style = element('style');
  style.textContent = `
    #viewport { position: absolute; inset: 0 0 64px 0; }
    #controls { position: absolute; left: 0; right: 0; bottom: 0; height: 64px; box-sizing: border-box;
      padding: 6px 12px; background: #fff; border-top: 1px solid #ccc; display: flex; flex-direction: column; gap: 4px; }
    #controls .row { display: flex; align-items: center; gap: 10px; }
    #scrubber { flex: 1; }
    #readout { display: flex; gap: 18px; font-variant-numeric: tabular-nums; }
    #title { position: absolute; left: 12px; top: 8px; background: rgba(255,255,255,.85); padding: 4px 8px; border-radius: 4px; }
    #legend { position: absolute; right: 12px; top: 8px; background: rgba(255,255,255,.85); padding: 4px 8px; border-radius: 4px; }
    #legend span { display: inline-block; width: 10px; height: 10px; margin-right: 4px; vertical-align: middle; }
    #reason.failed { color: #b00; font-weight: 600; }
    #reason.succeeded { color: #070; font-weight: 600; }`;
  document.head.appendChild(style);
  const viewport = element('div', { id: 'viewport' });
  const controls = element('div', { id: 'controls' });
  const row = element('div', { class: 'row' });
  const play = element('button', { id: 'play', type: 'button' }, 'Pause');
  const speed = element('select', { id: 'speed', title: 'playback speed' });
  for (const s of SPEEDS) {
    const option = element('option', { value: String(s) }, `${s}x`);
    if (s === 1) option.selected = true;
    speed.appendChild(option);
  }
  const scrubber = element('input', {
    id: 'scrubber', type: 'range', min: '0', max: String(data.frames.count - 1), step: '1', value: '0',
  });
  row.append(play, speed, scrubber);
  const readout = element('div', { id: 'readout' });
  const time = element('span', { id: 'time' });
  const opening = element('span', { id: 'opening' });
  const force = element('span', { id: 'force' });
  const reason = element('span', { id: 'reason' });
  readout.append(time, opening, force, reason);
  controls.append(row, readout);
  const meta = data.meta;
  const title = element('div', { id: 'title' },
    `${meta.mechanism} · ${meta.controller} controller · ${meta.world}`);
  const legend = element('div', { id: 'legend' });
  const key = [
    [COLOURS.force, `handle force (${FORCE_ARROW_AT_LIMIT_M} m = ${meta.force_limit_N} N limit)`],
    [COLOURS.estimate, 'estimate d̂ (grey: dead-band)'],
    [COLOURS.path, 'handle path'],
    [COLOURS.constraint, 'true constraint'],
  ];
  if (data.zone) key.push([COLOURS.zone, 'critical zone'], [COLOURS.platform, 'platform path']);
  key.forEach(([colour, label], i) => {
    if (i > 0) legend.appendChild(element('br'));
    const swatch = element('span');
    swatch.style.background = `#${colour.toString(16).padStart(6, '0')}`;
    legend.append(swatch, document.createTextNode(label));
  });
  document.body.append(viewport, title, legend, controls);
  if (meta.success === true) {
    reason.className = 'succeeded';
    reason.textContent = `SUCCESS (${meta.reason})`;
  } else if (meta.success === false) {
    reason.className = 'failed';
    reason.textContent = `FAILED (${meta.reason})`;
  } else {
    reason.textContent = `outcome not recorded ${meta.reason}`;
  }
  return { viewport, play, speed, scrubber, time, opening, force };
}

function main() {
  const data = readData();
  const frames = data.frames;
  const count = frames.count;
  const numBodies = data.bodies.length;
  const ui = buildUi(data);

  const scene = new Scene();
  scene.background = new Color(COLOURS.background);
  scene.add(new HemisphereLight(0xffffff, 0x8a8070, 1.6));
  const sun = new DirectionalLight(0xffffff, 1.6);
  sun.position.set(2, -3, 5);
  scene.add(sun);
  const grid = new GridHelper(6, 30, 0xb8b8b8, 0xdddddd);
  grid.rotateX(Math.PI / 2);  // three.js's grid lies in x-z; ajar's floor is x-y
  scene.add(grid);

  for (const object of data.static) {
    const colour = object.kind === 'mechanism' ? COLOURS.closedMechanism : COLOURS.furniture;
    for (const shape of object.shapes) scene.add(shapeObject(shape, colour, { opacity: 0.55 }));
  }
  const bodies = data.bodies.map((body) => {
    const group = new Group();
    group.name = body.name;
    for (const shape of body.shapes) group.add(shapeObject(shape, COLOURS[body.kind]));
    scene.add(group);
    return group;
  });
  if (data.zone) {
    for (const shape of data.zone.shapes || [data.zone.shape])
      bodies[data.zone.body].add(shapeObject(shape, COLOURS.zone, { opacity: 0.12 }));
  }
  const mechanismBody = bodies[data.bodies.findIndex((b) => b.kind === 'mechanism')];
  // A mobile robot's platform: the path of its origin on the floor, so far.
  const platformIndex = data.bodies.findIndex((b) => b.kind === 'platform');
  let basePath = null;
  if (platformIndex >= 0) {
    const points = new Float32Array(3 * count);
    for (let k = 0; k < count; ++k) {
      const o = 7 * (k * numBodies + platformIndex);
      points.set([frames.X_WB[o], frames.X_WB[o + 1], 0.002], 3 * k);  // just above the grid
    }
    basePath = lineFromPoints(points, COLOURS.platform, 1);
    scene.add(basePath);
  }

  scene.add(lineFromPoints(data.constraint_W, COLOURS.constraint, 0.45));
  const path = lineFromPoints(frames.p_WH, COLOURS.path, 1);
  scene.add(path);
  const grasp = new Mesh(new SphereGeometry(0.02, 16, 12),
    new MeshStandardMaterial({ color: COLOURS.grasp }));
  scene.add(grasp);
  const forceArrow = new ArrowHelper(new Vector3(1, 0, 0), new Vector3(), 0.1, COLOURS.force, 0.04, 0.02);
  const estimateArrow = new ArrowHelper(new Vector3(1, 0, 0), new Vector3(), ESTIMATE_ARROW_M,
    COLOURS.estimate, 0.04, 0.02);
  // The grasp marker and the arrows start inside the hand: drawn over everything, or hidden.
  for (const object of [grasp, forceArrow.line, forceArrow.cone, estimateArrow.line, estimateArrow.cone]) {
    object.material.depthTest = false;
    object.renderOrder = 10;
  }
  scene.add(forceArrow, estimateArrow);

  const renderer = new WebGLRenderer({ antialias: true });
  renderer.setPixelRatio(window.devicePixelRatio);
  ui.viewport.appendChild(renderer.domElement);
  const camera = new PerspectiveCamera(45, 1, 0.02, 100);
  camera.up.set(0, 0, 1);  // W is z up
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.enableDamping = false;

  const radPerDeg = Math.PI / 180;
  const rotates = data.meta.opening_unit === 'rad';
  const formatOpening = (x) => (rotates ? `${(x / radPerDeg).toFixed(1)}°` : `${x.toFixed(3)} m`);
  const v = new Vector3();
  const direction = new Vector3();
  let current = -1;

  // Poses the scene at frame i (clamped) and updates the text; showFrame also draws it.
  function poseFrame(i) {
    const k = Math.max(0, Math.min(count - 1, Math.round(i)));
    const poses = frames.X_WB;
    for (let b = 0; b < numBodies; ++b) {
      const o = 7 * (k * numBodies + b);
      bodies[b].position.set(poses[o], poses[o + 1], poses[o + 2]);
      bodies[b].quaternion.set(poses[o + 3], poses[o + 4], poses[o + 5], poses[o + 6]).normalize();
    }
    const p = v.fromArray(frames.p_WH, 3 * k);
    grasp.position.copy(p);
    path.geometry.setDrawRange(0, k + 1);
    if (basePath) basePath.geometry.setDrawRange(0, k + 1);
    forceArrow.position.copy(p);
    estimateArrow.position.copy(p);
    direction.fromArray(frames.f_WH, 3 * k);
    const forceN = direction.length();
    const forceLength = (forceN / data.meta.force_limit_N) * FORCE_ARROW_AT_LIMIT_M;
    forceArrow.visible = forceLength > MIN_ARROW_M;
    if (forceArrow.visible) {
      forceArrow.setDirection(direction.normalize());
      forceArrow.setLength(forceLength, Math.min(0.04, 0.5 * forceLength), Math.min(0.02, 0.25 * forceLength));
    }
    direction.fromArray(frames.d_hat_W, 3 * k);
    estimateArrow.visible = direction.length() > 0.5;
    if (estimateArrow.visible) estimateArrow.setDirection(direction.normalize());
    estimateArrow.setColor(frames.estimate_valid[k] ? COLOURS.estimate : COLOURS.estimateInDeadBand);
    ui.time.textContent = `t ${frames.t[k].toFixed(3)} / ${data.meta.time_s.toFixed(3)} s`;
    ui.opening.textContent = `opening ${formatOpening(frames.opening[k])} of ${formatOpening(data.meta.target)}`;
    ui.force.textContent = `|f| ${forceN.toFixed(1)} N`;
    ui.scrubber.value = String(k);
    current = k;
  }
  function showFrame(i) {
    poseFrame(i);
    renderer.render(scene, camera);
  }

  function resize() {
    const width = Math.max(1, ui.viewport.clientWidth);
    const height = Math.max(1, ui.viewport.clientHeight);
    renderer.setSize(width, height);
    camera.aspect = width / height;
    camera.updateProjectionMatrix();
  }

  // The first view: the robot, the mechanism's moving body and the handle's path in frame, seen
  // from the robot's side of the mechanism, 30 deg above the horizon (the bodies posed).
  function frameCamera() {
    const box = new Box3();
    for (let b = 0; b < numBodies; ++b) box.expandByObject(bodies[b]);
    for (let j = 0; j < data.constraint_W.length; j += 3) box.expandByPoint(v.fromArray(data.constraint_W, j));
    const centre = box.getCenter(new Vector3());
    const radius = Math.max(0.3, box.getSize(new Vector3()).length() / 2);
    const robotCentre = new Box3().expandByObject(bodies[0]).getCenter(new Vector3());
    const mechanismCentre = new Box3().expandByObject(mechanismBody).getCenter(new Vector3());
    const horizontal = robotCentre.sub(mechanismCentre).setZ(0);
    if (horizontal.lengthSq() < 1e-6) horizontal.set(-1, 0, 0);
    horizontal.normalize().applyAxisAngle(new Vector3(0, 0, 1), 35 * radPerDeg);
    const elevation = 30 * radPerDeg;
    const distance = (radius / Math.sin(MathUtils.degToRad(camera.fov) / 2)) * 1.05;
    const offset = horizontal.multiplyScalar(Math.cos(elevation) * distance);
    offset.z = Math.sin(elevation) * distance;
    camera.position.copy(centre).add(offset);
    controls.target.copy(centre);
    controls.update();
  }

  // Playback: simulated time runs at `speed` times the wall clock; frame k shows time t[k].
  let playing = false;
  let speed = 1;
  let lastWall = 0;
  let playTime = 0;  // simulated s since the first frame
  function frameAtTime(time) {
    const t = frames.t[0] + time;
    let lo = 0;
    let hi = count - 1;
    while (lo < hi) {  // the last frame with t[k] <= t
      const mid = (lo + hi + 1) >> 1;
      if (frames.t[mid] <= t + 1e-9) lo = mid; else hi = mid - 1;
    }
    return lo;
  }
  function setPlaying(on) {
    playing = on;
    ui.play.textContent = on ? 'Pause' : 'Play';
    lastWall = performance.now();
  }
  function tick(now) {
    if (playing) {
      playTime += ((now - lastWall) / 1000) * speed;
      lastWall = now;
      const k = frameAtTime(playTime);
      if (k !== current) showFrame(k);
      if (k >= count - 1) setPlaying(false);
    }
    requestAnimationFrame(tick);
  }
  ui.play.addEventListener('click', () => {
    if (!playing && current >= count - 1) playTime = 0;  // at the end, Play starts again
    else playTime = frames.t[Math.max(current, 0)] - frames.t[0];
    setPlaying(!playing);
  });
  ui.speed.addEventListener('change', () => { speed = Number(ui.speed.value); });
  ui.scrubber.addEventListener('input', () => {
    setPlaying(false);
    showFrame(Number(ui.scrubber.value));
    playTime = frames.t[current] - frames.t[0];
  });
  controls.addEventListener('change', () => renderer.render(scene, camera));
  window.addEventListener('resize', () => { resize(); renderer.render(scene, camera); });

  const api = {
    frameCount: count,
    get frame() { return current; },
    get playing() { return playing; },
    ready: false,
    setFrame(i) {
      setPlaying(false);
      showFrame(i);
      playTime = frames.t[current] - frames.t[0];
    },
    play() { setPlaying(true); },
    pause() { setPlaying(false); },
    // The mechanism's moving body's bounding rectangle on the canvas, in CSS pixels of the page.
    mechanismScreenRect() {
      const box = new Box3().expandByObject(mechanismBody);
      const rect = renderer.domElement.getBoundingClientRect();
      let x0 = Infinity; let y0 = Infinity; let x1 = -Infinity; let y1 = -Infinity;
      for (let c = 0; c < 8; ++c) {
        v.set(c & 1 ? box.max.x : box.min.x, c & 2 ? box.max.y : box.min.y, c & 4 ? box.max.z : box.min.z);
        v.project(camera);
        const x = rect.left + ((v.x + 1) / 2) * rect.width;
        const y = rect.top + ((1 - v.y) / 2) * rect.height;
        x0 = Math.min(x0, x); y0 = Math.min(y0, y); x1 = Math.max(x1, x); y1 = Math.max(y1, y);
      }
      return { x0, y0, x1, y1 };
    },
  };
  window.ajarReplay = api;

  // One draw before playback starts (with a software renderer each draw costs tens of ms, the
  // first one the shaders' compilation too).
  resize();
  poseFrame(0);
  frameCamera();
  renderer.render(scene, camera);
  setPlaying(true);
  requestAnimationFrame(tick);
  api.readyAt_ms = performance.now();  // since the page's navigation started
  api.ready = true;
}

try {
  main();
} catch (error) {
  // Said on the page and on the console (a test fails on a console error).
  document.body.appendChild(element('pre', { id: 'error' }, String(error && error.stack || error)));
  console.error(error);
}
