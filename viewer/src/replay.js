// centric replay viewer: draws the recorded cell with three.js and plays its trace back.
// Inlined into replay.html by the centric command; three.js is inlined beside it as text and
// loaded from a Blob URL, so the page works from file:// with no network.
//
// Test hooks (read by tests/app/browser/check_replay.sh through --dump-dom): after the first
// frame document.body gets data-rendered="1", data-objects (bodies drawn), data-meshes (shapes
// drawn from stored triangles),
// data-nonbg-pixels (canvas pixels not of the background colour), data-body-pixels (the same
// with only the bodies drawn); data-error on any exception.

const BACKGROUND = 0xe8ecf1;
const COLORS = {
  link: 0xf08c2e, joint: 0x39424e, gripper: 0x4a5461, fixture: 0xb9a68d,
  obstacle: 0xe53935, frame: 0x7b8794, ground: 0xf4f6f8,
};
// Workpieces each get their own colour, so a viewer can follow one through the task.
const WORKPIECE_COLORS = [0x2f6fde, 0x2e9e5b, 0x8e44ad, 0xf2c12e, 0x16a2b8, 0xd6457a, 0x6d7f2a];

function reportError(message) {
  if (!document.body.dataset.error) document.body.dataset.error = String(message).slice(0, 500);
  console.error(message);
}
window.addEventListener('error', (e) => reportError(e.message || e.error));
window.addEventListener('unhandledrejection', (e) => reportError(e.reason && e.reason.stack || e.reason));

// Reverses escape_script_text (apps/centric/replay_html.cpp): takes the backslash back out
// after "<" that the writer put in so no closing script tag could end the element early.
function unescapeScriptText(text) {
  return text.replace(/<(\\*)\\([/!])/g, '<$1$2');
}

async function loadThree() {
  const source = unescapeScriptText(document.getElementById('three-src').textContent);
  const url = URL.createObjectURL(new Blob([source], { type: 'text/javascript' }));
  try {
    return await import(url);
  } finally {
    URL.revokeObjectURL(url);
  }
}

// Index i of the sample at or before time `now` and the fraction toward sample i + 1.
function sampleAt(t, now) {
  const n = t.length;
  if (n < 2 || now <= t[0]) return [0, 0];
  if (now >= t[n - 1]) return [n - 1, 0];
  let lo = 0, hi = n - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (t[mid] <= now) lo = mid; else hi = mid;
  }
  const span = t[hi] - t[lo];
  return [lo, span > 0 ? (now - t[lo]) / span : 0];
}

// The stored poses of body b around sample i: [k, k + 1] where poses[k] holds at sample i and
// poses[k + 1] at sample i + 1 (k twice when the body rests there or has no later pose). With
// `at` a body's poses are kept only where it moved: poses[k] holds from sample at[k] until the
// next entry; without it there is one pose per sample.
function storedAt(b, i) {
  const n = b.poses.length, at = b.at;
  if (!at) return [Math.min(i, n - 1), Math.min(i + 1, n - 1)];
  let lo = 0, hi = at.length;  // the last k with at[k] <= i
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (at[mid] <= i) lo = mid; else hi = mid;
  }
  return [lo, lo + 1 < n && at[lo + 1] === i + 1 ? lo + 1 : lo];
}

function main(THREE, rec) {
  const view = document.getElementById('view');
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(window.innerWidth, window.innerHeight);
  renderer.shadowMap.enabled = true;
  renderer.shadowMap.type = THREE.PCFSoftShadowMap;
  view.appendChild(renderer.domElement);

  const scene = new THREE.Scene();
  scene.background = new THREE.Color(BACKGROUND);
  const bodiesRoot = new THREE.Group();  // everything that moves or stands in the cell
  const staging = new THREE.Group();     // ground, grid, world axes
  scene.add(bodiesRoot, staging);

  const times = rec.t || [];
  const bodies = rec.bodies || [];
  const tmpA = new THREE.Vector3(), tmpB = new THREE.Vector3();
  const qA = new THREE.Quaternion(), qB = new THREE.Quaternion();

  // Pose of body b at sample (i, f) into obj's position and quaternion; poses are
  // [x, y, z, qw, qx, qy, qz] while three.js takes (x, y, z, w).
  function poseInto(b, i, f, obj) {
    const poses = b.poses || [];
    if (poses.length === 0) return;
    const [i0, i1] = storedAt(b, i);
    // A body that comes and goes (an obstacle of the scene's timeline) is drawn while it is there.
    if (b.present && b.present.length > i) obj.visible = b.present[i] === 1;
    const p = poses[i0], r = poses[i1];
    tmpA.set(p[0], p[1], p[2]);
    qA.set(p[4], p[5], p[6], p[3]).normalize();
    if (f > 0 && i1 !== i0) {
      tmpA.lerp(tmpB.set(r[0], r[1], r[2]), f);
      qA.slerp(qB.set(r[4], r[5], r[6], r[3]).normalize(), f);
    }
    obj.position.copy(tmpA);
    obj.quaternion.copy(qA);
  }

  // Scene extent from every recorded position, to size the camera, ground and axes.
  const extent = new THREE.Box3();
  for (const b of bodies) for (const p of b.poses || []) extent.expandByPoint(tmpA.set(p[0], p[1], p[2]));
  if (extent.isEmpty()) extent.set(new THREE.Vector3(-0.5, -0.5, 0), new THREE.Vector3(0.5, 0.5, 0.5));
  extent.expandByScalar(0.15);
  extent.min.z = Math.min(extent.min.z, 0);
  const size = extent.getSize(new THREE.Vector3());
  let span = Math.max(size.x, size.y, size.z, 0.5);
  const axisLength = Math.min(0.15, Math.max(0.04, span * 0.04));

  // --- bodies -----------------------------------------------------------------------------
  function material(color, opacity = 1) {
    return new THREE.MeshStandardMaterial({
      color, roughness: 0.55, metalness: 0.1,
      transparent: opacity < 1, opacity, depthWrite: opacity >= 1,
    });
  }
  // Triangle meshes are stored once per file (rec.meshes) and drawn scaled per shape.
  const meshGeometries = (rec.meshes || []).map((m) => {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(m.vertices, 3));
    g.setIndex(m.triangles);
    g.computeVertexNormals();
    return g;
  });
  function geometryOf(shape) {
    const s = shape.size;
    if (shape.type === 'sphere') return new THREE.SphereGeometry(s[0], 24, 16);
    // three.js cylinders and capsules run along y; centric's (like URDF's) along z.
    if (shape.type === 'cylinder') return new THREE.CylinderGeometry(s[0], s[1], s[2], 28).rotateX(Math.PI / 2);
    if (shape.type === 'capsule') return new THREE.CapsuleGeometry(s[0], s[2], 8, 24).rotateX(Math.PI / 2);
    if (shape.type === 'mesh' && meshGeometries[shape.mesh]) return meshGeometries[shape.mesh].clone().scale(s[0], s[1], s[2]);
    return new THREE.BoxGeometry(s[0], s[1], s[2]);
  }
  function styleOf(b, workpieceIndex) {
    switch (b.kind) {
      case 'workpiece': return { color: WORKPIECE_COLORS[workpieceIndex % WORKPIECE_COLORS.length], fallback: [0.05, 0.05, 0.05] };
      case 'gripper': return { color: COLORS.gripper, fallback: [0.05, 0.05, 0.06] };
      case 'fixture': return { color: COLORS.fixture, fallback: [0.1, 0.1, 0.01] };
      case 'obstacle': return { color: COLORS.obstacle, opacity: 0.38, edges: true, fallback: [0.1, 0.1, 0.1] };
      case 'link': return { color: COLORS.link, opacity: (b.shapes || []).length ? 1 : 0.45 };
      default: return { color: COLORS.frame };
    }
  }

  const axesHelpers = [];
  const labelled = [];  // [object, text, height of the label above its origin]
  const drawn = [];     // { body, group }
  let workpieces = 0;
  let meshShapes = 0;   // shapes drawn from stored triangles (the test hook data-meshes)
  for (const b of bodies) {
    const group = new THREE.Group();
    group.name = b.name;
    const style = styleOf(b, b.kind === 'workpiece' ? workpieces++ : 0);
    let shapes = b.shapes || [];
    if (shapes.length === 0 && style.fallback) {
      shapes = [{ type: 'box', size: style.fallback, pose: [0, 0, 0, 1, 0, 0, 0] }];
    }
    for (const shape of shapes) {
      if (shape.type === 'mesh' && meshGeometries[shape.mesh]) ++meshShapes;
      const mesh = new THREE.Mesh(geometryOf(shape), material(style.color, style.opacity));
      const p = shape.pose;
      mesh.position.set(p[0], p[1], p[2]);
      mesh.quaternion.set(p[4], p[5], p[6], p[3]).normalize();
      mesh.castShadow = (style.opacity || 1) >= 1;
      mesh.receiveShadow = true;
      group.add(mesh);
      if (style.edges) {
        // Only the sharp edges (25 deg), so a sphere gets an outline rather than a mesh.
        const lines = new THREE.LineSegments(new THREE.EdgesGeometry(mesh.geometry, 25),
          new THREE.LineBasicMaterial({ color: 0xb71c1c }));
        lines.position.copy(mesh.position);
        lines.quaternion.copy(mesh.quaternion);
        group.add(lines);
      }
    }
    if (b.kind === 'frame' || b.kind === 'link') {
      // A bare frame: a small dot, so it is still seen without its axes.
      const dot = new THREE.Mesh(new THREE.SphereGeometry(axisLength * 0.12, 12, 8), material(COLORS.frame));
      group.add(dot);
    }
    const axes = new THREE.AxesHelper(axisLength);
    axes.material.depthTest = false;  // axes inside a solid box stay visible
    axes.renderOrder = 2;
    group.add(axes);
    axesHelpers.push(axes);
    poseInto(b, 0, 0, group);
    bodiesRoot.add(group);
    drawn.push({ body: b, group });
    if (b.kind !== 'link' && b.kind !== 'frame') {
      // The label floats just above the body's top, wherever its origin is.
      group.remove(axes);
      const top = shapes.length ? new THREE.Box3().setFromObject(group).max.z - group.position.z : 0;
      group.add(axes);
      labelled.push([group, b.name, top + 0.03]);
    }
  }

  // --- robots: arm segments between consecutive chain origins, joint spheres, a pedestal ---
  const armMaterial = material(COLORS.link);
  const jointMaterial = material(COLORS.joint);
  const unitCylinder = new THREE.CylinderGeometry(1, 1, 1, 24);  // scaled per segment
  const unitSphere = new THREE.SphereGeometry(1, 20, 14);
  const arms = [];
  for (const robot of rec.robots || []) {
    const links = (robot.chain || []).filter((k) => k >= 0 && k < drawn.length);
    const chain = links.map((k) => drawn[k].group);
    if (chain.length === 0) continue;
    // A robot whose links have shapes is drawn as those solids; segments only stand in for none.
    if (links.some((k) => (drawn[k].body.shapes || []).length > 0)) {
      labelled.push([chain[0], robot.name || robot.model || 'robot', 0.1]);
      continue;
    }
    const radius = Math.max(0.02, span * 0.012);
    const segments = [];
    for (let k = 0; k + 1 < chain.length; ++k) {
      const m = new THREE.Mesh(unitCylinder, armMaterial);
      m.castShadow = true;
      bodiesRoot.add(m);
      segments.push(m);
    }
    const joints = chain.map(() => {
      const m = new THREE.Mesh(unitSphere, jointMaterial);
      m.scale.setScalar(radius * 1.35);
      m.castShadow = true;
      bodiesRoot.add(m);
      return m;
    });
    const pedestal = new THREE.Mesh(new THREE.CylinderGeometry(radius * 3, radius * 3.4, radius * 1.5, 32).rotateX(Math.PI / 2),
      jointMaterial);
    pedestal.castShadow = pedestal.receiveShadow = true;
    bodiesRoot.add(pedestal);
    arms.push({ chain, segments, joints, pedestal, radius });
    labelled.push([chain[0], robot.name || robot.model || 'robot', radius * 4]);
  }
  const up = new THREE.Vector3(0, 1, 0);
  function updateArms() {
    for (const arm of arms) {
      arm.chain.forEach((g, k) => arm.joints[k].position.copy(g.position));
      arm.pedestal.position.copy(arm.chain[0].position);
      arm.pedestal.position.z -= arm.radius * 0.75;
      arm.segments.forEach((m, k) => {
        const a = arm.chain[k].position, b = arm.chain[k + 1].position;
        const length = a.distanceTo(b);
        m.visible = length > 1e-6;
        if (!m.visible) return;
        m.position.copy(a).add(b).multiplyScalar(0.5);
        m.quaternion.setFromUnitVectors(up, tmpA.copy(b).sub(a).divideScalar(length));
        m.scale.set(arm.radius, length, arm.radius);
      });
    }
  }

  // --- ground, grid, lights -----------------------------------------------------------------
  updateArms();  // the arm segments are unit-sized until placed
  // The view frames the bodies' shapes too (a tall obstacle, a wide table), not just origins.
  extent.union(new THREE.Box3().setFromObject(bodiesRoot));
  extent.getSize(size);
  span = Math.max(size.x, size.y, size.z, 0.5);
  const center = extent.getCenter(new THREE.Vector3());
  // A floor well past the cell; fog fades it into the background, so it has no visible edge.
  const groundSize = Math.ceil(span * 12);
  scene.fog = new THREE.Fog(BACKGROUND, span * 3, span * 7);
  const ground = new THREE.Mesh(new THREE.PlaneGeometry(groundSize, groundSize),
    // Pushed back in depth so the grid lines on it win even with a 16-bit depth buffer.
    new THREE.MeshStandardMaterial({ color: COLORS.ground, roughness: 0.95,
      polygonOffset: true, polygonOffsetFactor: 2, polygonOffsetUnits: 2 }));
  ground.position.set(center.x, center.y, -0.001);
  ground.receiveShadow = true;
  // The grid only around the cell: lines that cross behind the camera get lost by some
  // rasterisers (SwiftShader among them), the floor's triangles do not.
  const gridSize = Math.ceil(span * 2.5);
  const fine = new THREE.GridHelper(gridSize, gridSize * 10, 0xdfe4ea, 0xdfe4ea);
  const coarse = new THREE.GridHelper(gridSize, gridSize, 0xb4bcc6, 0xb4bcc6);
  for (const grid of [fine, coarse]) {
    grid.rotation.x = Math.PI / 2;  // GridHelper lies in x-z; the world is z-up
    grid.position.set(Math.round(center.x), Math.round(center.y), 0);
  }
  const worldAxes = new THREE.AxesHelper(axisLength * 2.5);
  axesHelpers.push(worldAxes);
  staging.add(ground, fine, coarse, worldAxes);

  scene.add(new THREE.HemisphereLight(0xffffff, 0x8d96a0, 1.9));
  const sun = new THREE.DirectionalLight(0xffffff, 2.2);
  sun.position.copy(center).add(new THREE.Vector3(span * 0.6, -span * 0.9, span * 2.0));
  sun.target.position.copy(center);
  sun.castShadow = true;
  sun.shadow.mapSize.set(2048, 2048);
  const reach = span * 1.2;
  Object.assign(sun.shadow.camera, { left: -reach, right: reach, top: reach, bottom: -reach, near: 0.01, far: span * 6 });
  sun.shadow.bias = -0.0005;
  scene.add(sun, sun.target);

  // --- camera and a small orbit / pan / zoom control of our own ---------------------------
  const camera = new THREE.PerspectiveCamera(40, window.innerWidth / window.innerHeight, span * 0.01, span * 30);
  camera.up.set(0, 0, 1);
  const orbit = { target: new THREE.Vector3(), distance: 1, azimuth: 0, elevation: 0 };
  function resetView() {
    orbit.target.copy(center);
    // Far enough that the cell's bounding sphere (a little less: it is loose) fits the view.
    const radius = extent.getSize(tmpA).length() / 2;
    const halfFov = Math.min(camera.fov, 2 * Math.atan(Math.tan(camera.fov * Math.PI / 360) * camera.aspect) * 180 / Math.PI) / 2;
    orbit.distance = 0.9 * radius / Math.sin(halfFov * Math.PI / 180);
    orbit.azimuth = -1.85;   // from -y and a little behind the base (-x): arm left, its work right
    orbit.elevation = 0.5;
    applyOrbit();
  }
  function applyOrbit() {
    orbit.elevation = Math.min(1.55, Math.max(-0.2, orbit.elevation));
    const c = Math.cos(orbit.elevation);
    camera.position.set(c * Math.cos(orbit.azimuth), c * Math.sin(orbit.azimuth), Math.sin(orbit.elevation))
      .multiplyScalar(orbit.distance).add(orbit.target);
    camera.lookAt(orbit.target);
    requestRender();
  }
  let drag = null;
  const canvas = renderer.domElement;
  canvas.addEventListener('contextmenu', (e) => e.preventDefault());
  canvas.addEventListener('pointerdown', (e) => {
    drag = { x: e.clientX, y: e.clientY, pan: e.button === 2 || e.shiftKey };
    canvas.setPointerCapture(e.pointerId);
  });
  canvas.addEventListener('pointerup', () => { drag = null; });
  canvas.addEventListener('pointermove', (e) => {
    if (!drag) return;
    const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
    drag.x = e.clientX; drag.y = e.clientY;
    if (drag.pan) {
      // Move the target in the view plane, by as much as the pointer moved at its depth.
      const perPixel = 2 * orbit.distance * Math.tan(camera.fov * Math.PI / 360) / canvas.clientHeight;
      const right = tmpA.setFromMatrixColumn(camera.matrix, 0).multiplyScalar(-dx * perPixel);
      const upward = tmpB.setFromMatrixColumn(camera.matrix, 1).multiplyScalar(dy * perPixel);
      orbit.target.add(right).add(upward);
    } else {
      orbit.azimuth -= dx * 0.008;
      orbit.elevation += dy * 0.008;
    }
    applyOrbit();
  });
  canvas.addEventListener('wheel', (e) => {
    e.preventDefault();
    orbit.distance = Math.min(span * 20, Math.max(0.05, orbit.distance * Math.exp(e.deltaY * 0.001)));
    applyOrbit();
  }, { passive: false });
  canvas.addEventListener('dblclick', resetView);

  // --- labels -----------------------------------------------------------------------------
  const labelLayer = document.getElementById('labels');
  const labels = labelled.map(([object, text, height]) => {
    const el = document.createElement('div');
    el.className = 'label';
    el.textContent = text;
    labelLayer.appendChild(el);
    return { object, el, height };
  });
  function updateLabels() {
    if (labelLayer.hidden) return;
    const w = canvas.clientWidth, h = canvas.clientHeight;
    const placed = [];  // screen boxes of labels already put down, to stack the next below them
    for (const l of labels) {
      tmpA.copy(l.object.position);
      tmpA.z += l.height;
      tmpA.project(camera);
      const visible = l.object.visible && tmpA.z < 1 && Math.abs(tmpA.x) < 1.1 && Math.abs(tmpA.y) < 1.1;
      l.el.style.display = visible ? '' : 'none';
      if (!visible) continue;
      const x = (tmpA.x + 1) * w / 2, lw = l.el.offsetWidth + 4, lh = l.el.offsetHeight + 2;
      let y = (1 - tmpA.y) * h / 2;
      for (let tries = 0; tries < 6; ++tries) {
        const hit = placed.find((b) => Math.abs(b.x - x) < (b.w + lw) / 2 && Math.abs(b.y - y) < (b.h + lh) / 2);
        if (!hit) break;
        y = hit.y + (hit.h + lh) / 2;
      }
      placed.push({ x, y, w: lw, h: lh });
      l.el.style.left = `${x}px`;
      l.el.style.top = `${y}px`;
    }
  }

  // --- legend -----------------------------------------------------------------------------
  const legend = document.getElementById('legend');
  const kinds = new Set(bodies.map((b) => b.kind));
  const entries = [];
  if ((rec.robots || []).length) entries.push(['robot arm', COLORS.link]);
  if (kinds.has('gripper')) entries.push(['gripper', COLORS.gripper]);
  if (kinds.has('workpiece')) entries.push(['workpieces', WORKPIECE_COLORS[0]]);
  if (kinds.has('fixture')) entries.push(['fixture', COLORS.fixture]);
  if (kinds.has('obstacle')) entries.push(['obstacle', COLORS.obstacle]);
  for (const [text, color] of entries) {
    const row = document.createElement('div');
    const swatch = document.createElement('i');
    swatch.style.background = `#${color.toString(16).padStart(6, '0')}`;
    row.append(swatch, text);
    legend.appendChild(row);
  }
  legend.hidden = entries.length === 0;

  // --- playback ---------------------------------------------------------------------------
  const t0 = times.length ? times[0] : 0, t1 = times.length ? times[times.length - 1] : 0;
  const ui = {
    play: document.getElementById('play'), time: document.getElementById('time'),
    scrub: document.getElementById('scrub'), speed: document.getElementById('speed'),
    frames: document.getElementById('frames'), labels: document.getElementById('labels-toggle'),
    caption: document.getElementById('caption'),
  };
  document.getElementById('scene-name').textContent = rec.scene ? `centric replay: ${rec.scene}` : 'centric replay';
  document.title = rec.scene ? `${rec.scene} - centric replay` : 'centric replay';
  const commands = rec.commands || [], commandAt = rec.command_at || [];
  let now = t0, playing = times.length > 1, lastTick = null, renderQueued = false;
  // replay.html#t=1.5 opens paused 1.5 s into the run, #at=0.6 at 60 % of it (for screenshots
  // and links to a moment).
  const seconds = /(?:^#|&)t=([0-9.eE+-]+)/.exec(location.hash);
  const fraction = /(?:^#|&)at=([0-9.eE+-]+)/.exec(location.hash);
  const start = seconds ? Number(seconds[1]) : fraction ? Number(fraction[1]) * (t1 - t0) : NaN;
  if (Number.isFinite(start)) {
    now = Math.min(t1, Math.max(t0, t0 + start));
    playing = false;
  }

  function showTime() {
    const [i, f] = sampleAt(times, now);
    for (const { body, group } of drawn) if (!body.fixed) poseInto(body, i, f, group);
    updateArms();
    const k = commandAt[Math.min(i + (f > 0.5 ? 1 : 0), commandAt.length - 1)];
    ui.caption.textContent = k >= 0 && k < commands.length
      ? `${k + 1}/${commands.length}  ${commands[k]}` : (commands.length ? 'idle' : '\u00a0');
    ui.time.textContent = `${(now - t0).toFixed(2)} / ${(t1 - t0).toFixed(2)} s`;
    ui.scrub.value = t1 > t0 ? Math.round((now - t0) / (t1 - t0) * 1000) : 0;
    ui.play.textContent = playing ? 'Pause' : (now >= t1 && t1 > t0 ? 'Replay' : 'Play');
  }
  function render() {
    renderQueued = false;
    renderer.render(scene, camera);
    updateLabels();
  }
  function requestRender() {
    if (!renderQueued) { renderQueued = true; requestAnimationFrame(frame); }
  }
  function frame(stamp) {
    renderQueued = false;
    if (playing) {
      if (lastTick !== null) now += (stamp - lastTick) / 1000 * Number(ui.speed.value);
      lastTick = stamp;
      if (now >= t1) { now = t1; playing = false; lastTick = null; }
      showTime();
      renderQueued = true;
      requestAnimationFrame(frame);
    }
    renderer.render(scene, camera);
    updateLabels();
  }
  function setPlaying(on) {
    if (on && now >= t1) now = t0;
    playing = on && times.length > 1;
    lastTick = null;
    showTime();
    requestRender();
  }
  ui.play.addEventListener('click', () => setPlaying(!playing));
  ui.scrub.addEventListener('input', () => {
    now = t0 + (t1 - t0) * Number(ui.scrub.value) / 1000;
    playing = false;
    showTime();
    requestRender();
  });
  ui.frames.addEventListener('change', () => {
    for (const a of axesHelpers) a.visible = ui.frames.checked;
    requestRender();
  });
  ui.labels.addEventListener('change', () => {
    labelLayer.hidden = !ui.labels.checked;
    updateLabels();
  });
  window.addEventListener('keydown', (e) => {
    if (e.target instanceof HTMLInputElement || e.target instanceof HTMLSelectElement) return;
    if (e.code === 'Space') { e.preventDefault(); setPlaying(!playing); }
  });
  // The control bar covers the bottom of the window: centre the view in what is left above it.
  function fitToWindow() {
    const w = window.innerWidth, h = window.innerHeight, bar = 80;
    renderer.setSize(w, h);
    camera.aspect = w / h;
    camera.setViewOffset(w, h + bar, 0, bar, w, h);
    camera.updateProjectionMatrix();
    requestRender();
  }
  window.addEventListener('resize', fitToWindow);

  // --- first frame and the test hooks -----------------------------------------------------
  fitToWindow();
  resetView();
  showTime();
  const gl = renderer.getContext();
  // The canvas holds sRGB bytes, as the hex constant does (THREE.Color keeps linear values).
  const bgBytes = [(BACKGROUND >> 16) & 255, (BACKGROUND >> 8) & 255, BACKGROUND & 255];
  function countNonBackground() {
    const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    const pixels = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
    let count = 0;
    for (let p = 0; p < pixels.length; p += 4) {
      if (Math.abs(pixels[p] - bgBytes[0]) > 6 || Math.abs(pixels[p + 1] - bgBytes[1]) > 6 ||
          Math.abs(pixels[p + 2] - bgBytes[2]) > 6) ++count;
    }
    return count;
  }
  staging.visible = false;  // first the bodies alone: proves they, not just the floor, are drawn
  renderer.render(scene, camera);
  const bodyPixels = countNonBackground();
  staging.visible = true;
  render();
  Object.assign(document.body.dataset, {
    objects: String(drawn.length),
    meshes: String(meshShapes),
    bodyPixels: String(bodyPixels),
    nonbgPixels: String(countNonBackground()),
    rendered: '1',
  });
  if (playing) requestRender();
}

try {
  const recording = JSON.parse(document.getElementById('recording').textContent);
  main(await loadThree(), recording);
} catch (e) {
  reportError(e && e.stack || e);
}
