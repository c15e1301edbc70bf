// walknet_view's page: a client of the server's Foxglove WebSocket protocol that draws
// each robot's frames (the 3-D points come computed by the server's forward kinematics)
// and the terrain with three.js. window.walknetView is what the tests read back.
import * as THREE from "three";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";

// The colours of scene.hpp (kStanceColour, kSwingColour, kOtherColour).
const COLOURS = { stance: 0x1f78b5, swing: 0xff800d, other: 0x8c8c8c };
const LEGS = ["L1", "L2", "L3", "R1", "R2", "R3"];
const HISTORY_S = 10;       // seconds of gait diagram and speed plots
const MAX_TRAIL = 20000;    // points of a body's trail
// The panel's text and plots are redrawn at most this often: every repaint of the page
// costs as much as the 3-D scene where the browser has no GPU.
const PANEL_PERIOD_MS = 100;

const renderer = new THREE.WebGLRenderer({ antialias: true });
renderer.setPixelRatio(window.devicePixelRatio);
document.getElementById("view").appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0xdfe6ec);
const camera = new THREE.PerspectiveCamera(45, 1, 0.01, 200);
camera.up.set(0, 0, 1);
camera.position.set(-1.2, -1.6, 1.1);
const controls = new OrbitControls(camera, renderer.domElement);
controls.target.set(0, 0, 0.1);
scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 2.0));
const sun = new THREE.DirectionalLight(0xffffff, 1.5);
sun.position.set(2, -3, 5);
scene.add(sun);
const terrainGroup = new THREE.Group();
terrainGroup.name = "terrain";
scene.add(terrainGroup);

function resize() {
  const view = document.getElementById("view");
  renderer.setSize(view.clientWidth, view.clientHeight);
  camera.aspect = view.clientWidth / Math.max(1, view.clientHeight);
  camera.updateProjectionMatrix();
}
window.addEventListener("resize", resize);
resize();
document.getElementById("stance-swatch").style.background = "#" + COLOURS.stance.toString(16).padStart(6, "0");
document.getElementById("swing-swatch").style.background = "#" + COLOURS.swing.toString(16).padStart(6, "0");

const robots = new Map();  // prefix -> robot
let paused = false;
let framesReceived = 0;

function colourOf(state) { return state === "swing" ? COLOURS.swing : state === "stance" ? COLOURS.stance : COLOURS.other; }

function makeRobot(prefix) {
  const group = new THREE.Group();
  group.name = prefix + "robot";
  const body = new THREE.Mesh(new THREE.BoxGeometry(1, 1, 0.04), new THREE.MeshLambertMaterial({ color: 0x4a4a4a }));
  body.name = prefix + "body";
  group.add(body);
  const segmentGeometry = new THREE.CylinderGeometry(0.011, 0.011, 1, 8);
  const footGeometry = new THREE.SphereGeometry(0.018, 10, 8);
  const legs = LEGS.map((leg) => {
    const material = new THREE.MeshLambertMaterial({ color: COLOURS.other });
    const segments = [0, 1, 2].map((i) => {
      const m = new THREE.Mesh(segmentGeometry, material);
      m.name = `${prefix}${leg}_segment${i}`;
      group.add(m);
      return m;
    });
    const foot = new THREE.Mesh(footGeometry, material);
    foot.name = `${prefix}foot_${leg}`;
    group.add(foot);
    return { leg, material, segments, foot };
  });
  const support = new THREE.LineLoop(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: 0x1a9a1a }));
  support.name = prefix + "support";
  group.add(support);
  const trailPositions = new Float32Array(MAX_TRAIL * 3);
  const trailGeometry = new THREE.BufferGeometry();
  trailGeometry.setAttribute("position", new THREE.BufferAttribute(trailPositions, 3));
  trailGeometry.setDrawRange(0, 0);
  const trail = new THREE.Line(trailGeometry, new THREE.LineBasicMaterial({ color: 0xaa2222 }));
  trail.name = prefix + "trail";
  trail.frustumCulled = false;
  group.add(trail);
  scene.add(group);
  const option = document.createElement("option");
  option.value = prefix;
  option.textContent = prefix === "" ? "(no prefix)" : prefix;
  document.getElementById("robot").appendChild(option);
  const info = document.createElement("div");
  document.getElementById("robots").appendChild(info);
  return { prefix, group, body, legs, support, trail, trailCount: 0, history: [], latest: null, drawn: null,
           lastTick: null, info };
}

const up = new THREE.Vector3(0, 1, 0);
function placeSegment(mesh, a, b) {
  const pa = new THREE.Vector3(...a), pb = new THREE.Vector3(...b);
  const d = pb.clone().sub(pa);
  const length = d.length();
  mesh.position.copy(pa).add(pb).multiplyScalar(0.5);
  mesh.scale.set(1, Math.max(length, 1e-6), 1);
  if (length > 1e-9) mesh.quaternion.setFromUnitVectors(up, d.divideScalar(length));
}

function draw(robot, frame) {
  const b = frame.body;
  robot.body.position.set(...b.position);
  robot.body.rotation.set(b.roll_pitch_yaw[0], b.roll_pitch_yaw[1], b.roll_pitch_yaw[2], "ZYX");
  robot.body.scale.set(b.length, b.width, 1);
  frame.legs.forEach((l, i) => {
    const leg = robot.legs[i];
    const visible = l.points.length === 4;
    leg.foot.visible = visible;
    leg.segments.forEach((s) => (s.visible = visible));
    if (!visible) return;
    leg.material.color.setHex(colourOf(l.state));
    for (let k = 0; k < 3; ++k) placeSegment(leg.segments[k], l.points[k], l.points[k + 1]);
    leg.foot.position.set(...l.points[3]);
  });
  const pts = frame.support.flat();
  robot.support.geometry.setAttribute("position", new THREE.Float32BufferAttribute(pts, 3));
  robot.support.visible = frame.support.length >= 3;
  if (robot.trailCount < MAX_TRAIL) {
    robot.trail.geometry.attributes.position.array.set(b.position, robot.trailCount * 3);
    robot.trailCount += 1;
    robot.trail.geometry.attributes.position.needsUpdate = true;
    robot.trail.geometry.setDrawRange(0, robot.trailCount);
  }
  robot.drawn = frame;
}

function receiveFrame(frame) {
  framesReceived += 1;
  let robot = robots.get(frame.prefix);
  if (!robot) { robot = makeRobot(frame.prefix); robots.set(frame.prefix, robot); }
  // A log played again from its start: a new run, a new trail.
  if (robot.lastTick !== null && frame.tick < robot.lastTick) {
    robot.history = [];
    robot.trailCount = 0;
  }
  robot.lastTick = frame.tick;
  robot.history.push({ t: frame.time, swung: frame.legs.map((l) => l.swung), speed: frame.body.forward_speed,
                       yaw: frame.body.yaw_rate, ref: frame.reference });
  while (robot.history.length && robot.history[0].t < frame.time - HISTORY_S) robot.history.shift();
  robot.latest = frame;
  if (!paused) draw(robot, frame);
}

function buildTerrain(t) {
  terrainGroup.clear();
  // Higher ground lighter, lower darker, so that a step shows from above too.
  const materials = new Map();
  const material = (top) => {
    if (!materials.has(top)) {
      const lightness = 0.62 + Math.max(-0.3, Math.min(0.3, top * 2));
      materials.set(top, new THREE.MeshLambertMaterial({ color: new THREE.Color().setHSL(0.12, 0.12, lightness) }));
    }
    return materials.get(top);
  };
  for (const [x0, x1, y0, y1, top] of t.boxes) {
    const m = new THREE.Mesh(new THREE.BoxGeometry(x1 - x0, y1 - y0, top - t.bottom), material(top));
    m.position.set((x0 + x1) / 2, (y0 + y1) / 2, (top + t.bottom) / 2);
    terrainGroup.add(m);
  }
  const soft = new THREE.MeshLambertMaterial({ color: 0x73502a, transparent: true, opacity: 0.6 });
  for (const [x0, x1, y0, y1, top] of t.compliant) {
    const m = new THREE.Mesh(new THREE.PlaneGeometry(x1 - x0, y1 - y0), soft);
    m.position.set((x0 + x1) / 2, (y0 + y1) / 2, top + 0.002);
    m.name = "compliant";
    terrainGroup.add(m);
  }
  const grid = new THREE.GridHelper(10, 20, 0x888888, 0xaaaaaa);
  grid.rotation.x = Math.PI / 2;
  grid.position.set(3, 0, 0.001 + Math.max(0, ...t.boxes.filter((b) => b[0] <= 0 && b[1] >= 0 && b[2] <= 0 && b[3] >= 0).map((b) => b[4])));
  terrainGroup.add(grid);
}

// The Foxglove WebSocket protocol, client side: subscribe to the view's own channels.
const channels = new Map();  // subscription id -> schema name
let nextSubscription = 1;
let connected = false;
function connect() {
  const ws = new WebSocket(`ws://${location.host}/`, ["foxglove.websocket.v1"]);
  ws.binaryType = "arraybuffer";
  ws.onopen = () => { connected = true; };
  ws.onclose = () => {
    connected = false;
    channels.clear();
    setTimeout(connect, 1000);
  };
  ws.onmessage = (event) => {
    if (typeof event.data === "string") {
      const msg = JSON.parse(event.data);
      if (msg.op !== "advertise") return;
      const subscriptions = [];
      for (const c of msg.channels) {
        if (c.schemaName !== "walknet.view_frame" && c.schemaName !== "walknet.terrain") continue;
        const id = nextSubscription++;
        channels.set(id, c.schemaName);
        subscriptions.push({ id, channelId: c.id });
      }
      if (subscriptions.length) ws.send(JSON.stringify({ op: "subscribe", subscriptions }));
      return;
    }
    const view = new DataView(event.data);
    if (view.getUint8(0) !== 1) return;
    const schema = channels.get(view.getUint32(1, true));
    const payload = JSON.parse(new TextDecoder().decode(new Uint8Array(event.data, 13)));
    if (schema === "walknet.view_frame") receiveFrame(payload);
    else if (schema === "walknet.terrain") buildTerrain(payload);
  };
}
connect();

function setPaused(p) {
  paused = p;
  document.getElementById("pause").textContent = paused ? "resume" : "pause";
  if (!paused) for (const r of robots.values()) if (r.latest) draw(r, r.latest);
}
document.getElementById("pause").onclick = () => setPaused(!paused);
window.addEventListener("keydown", (e) => { if (e.key === " " || e.key === "p") setPaused(!paused); });

function selected() { return robots.get(document.getElementById("robot").value) ?? robots.values().next().value; }

function plot(canvas, history, measured, reference, label) {
  const g = canvas.getContext("2d");
  g.clearRect(0, 0, canvas.width, canvas.height);
  if (history.length < 2) return;
  const t1 = history[history.length - 1].t, t0 = t1 - HISTORY_S;
  const values = history.flatMap((h) => [measured(h), reference(h)]).filter((v) => v !== null);
  const lo = Math.min(0, ...values), hi = Math.max(1e-3, ...values);
  const x = (t) => ((t - t0) / HISTORY_S) * canvas.width;
  const y = (v) => canvas.height - 14 - ((v - lo) / (hi - lo)) * (canvas.height - 20);
  for (const [get, colour] of [[reference, "#999"], [measured, "#c22"]]) {
    g.strokeStyle = colour;
    g.beginPath();
    history.forEach((h, i) => { const v = get(h) ?? 0; i ? g.lineTo(x(h.t), y(v)) : g.moveTo(x(h.t), y(v)); });
    g.stroke();
  }
  g.fillStyle = "#333";
  g.fillText(`${label}: measured (red) against reference (grey), ${lo.toFixed(2)}…${hi.toFixed(2)}`, 4, canvas.height - 3);
}

// Swing phases as black bars, one trace per leg (the style of Cruse et al. 1998, Fig. 1).
function gaitDiagram(canvas, history) {
  const g = canvas.getContext("2d");
  g.clearRect(0, 0, canvas.width, canvas.height);
  if (!history.length) return;
  const t1 = history[history.length - 1].t, t0 = t1 - HISTORY_S, row = (canvas.height - 6) / 6;
  g.fillStyle = "#000";
  for (let i = 1; i < history.length; ++i) {
    const xa = ((history[i - 1].t - t0) / HISTORY_S) * canvas.width, xb = ((history[i].t - t0) / HISTORY_S) * canvas.width;
    history[i].swung.forEach((s, leg) => { if (s) g.fillRect(xa, 3 + leg * row + 2, Math.max(1, xb - xa), row - 4); });
  }
  g.fillStyle = "#555";
  LEGS.forEach((l, leg) => g.fillText(l, 2, 3 + leg * row + row - 3));
}

let rendered = 0, fps = 0, fpsCount = 0, fpsStart = performance.now(), panelDrawn = 0;
function render(now) {
  requestAnimationFrame(render);
  const r = selected();
  if (r && r.drawn && document.getElementById("follow").checked) {
    const p = new THREE.Vector3(...r.drawn.body.position);
    camera.position.add(p.clone().sub(controls.target));
    controls.target.copy(p);
  }
  controls.update();
  renderer.render(scene, camera);
  rendered += 1;
  fpsCount += 1;
  if (now - fpsStart >= 1000) { fps = (fpsCount * 1000) / (now - fpsStart); fpsCount = 0; fpsStart = now; }
  if (now - panelDrawn < PANEL_PERIOD_MS) return;
  panelDrawn = now;
  document.getElementById("status").textContent = `${connected ? "connected" : "disconnected; retrying…"}, ${fps.toFixed(0)} frames/s`;
  for (const robot of robots.values()) {
    const f = robot.drawn;
    if (!f) continue;
    const m = f.body.stability_margin, ref = f.reference;
    robot.info.textContent = `${f.prefix || "(no prefix)"} t ${f.time.toFixed(2)} s  tick ${f.tick}` +
      `${f.body.fallen ? "  FALLEN" : ""}\n  speed ${f.body.forward_speed.toFixed(3)} m/s (v_ref ${ref ? ref.v_ref.toFixed(3) : "–"})` +
      `\n  yaw rate ${f.body.yaw_rate.toFixed(3)} rad/s (ref ${ref ? ref.yaw_rate_ref.toFixed(3) : "–"})` +
      `\n  stability margin ${m === null ? "– (fewer than 3 feet down)" : (m * 100).toFixed(1) + " cm"}`;
  }
  if (r) {
    gaitDiagram(document.getElementById("gait"), r.history);
    plot(document.getElementById("speed"), r.history, (h) => h.speed, (h) => (h.ref ? h.ref.v_ref : null), "speed m/s");
    plot(document.getElementById("yaw"), r.history, (h) => h.yaw, (h) => (h.ref ? h.ref.yaw_rate_ref : null), "yaw rate rad/s");
  }
}
requestAnimationFrame(render);

// For the tests (tests/viewer/page_test.js) and the curious: what the page has drawn.
window.walknetView = {
  colours: COLOURS,
  pause: () => setPaused(true),
  resume: () => setPaused(false),
  rendered: () => rendered,
  framesReceived: () => framesReceived,
  prefixes: () => [...robots.keys()],
  drawnFrame: (prefix) => robots.get(prefix)?.drawn ?? null,
  // World position of a named object of the scene graph, e.g. "HEX1_foot_L1".
  worldPosition: (name) => { const o = scene.getObjectByName(name); return o ? o.getWorldPosition(new THREE.Vector3()).toArray() : null; },
  colourOf: (name) => { const o = scene.getObjectByName(name); return o ? o.material.color.getHex() : null; },
  terrainBoxes: () => terrainGroup.children.filter((c) => c.type === "Mesh").length,
  cameraTarget: () => controls.target.toArray(),
  // Points drawn of a line of the scene graph (the support polygon, the trail).
  pointsDrawn: (name) => {
    const o = scene.getObjectByName(name);
    const p = o?.geometry.getAttribute("position");
    return p ? Math.min(p.count, o.geometry.drawRange.count) : 0;
  },
  // Dark pixels of the gait diagram: its swing bars.
  gaitInk: () => {
    const c = document.getElementById("gait");
    const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i + 3] > 200 && d[i] < 40 && d[i + 1] < 40 && d[i + 2] < 40) n += 1;
    return n;
  },
};
