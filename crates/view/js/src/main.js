// smact bending-actuator viewer: draws the scene that smact-view embeds as
// window.SMACT_SCENE (all geometry is computed in Rust; this only draws).
import {
  AmbientLight,
  AxesHelper,
  Box3,
  Color,
  CylinderGeometry,
  DirectionalLight,
  EdgesGeometry,
  GridHelper,
  InstancedMesh,
  LineBasicMaterial,
  LineSegments,
  Matrix4,
  Mesh,
  MeshLambertMaterial,
  MeshStandardMaterial,
  PerspectiveCamera,
  Quaternion,
  Scene,
  SRGBColorSpace,
  SphereGeometry,
  Vector3,
  WebGLRenderer,
} from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";

function setStatus(status, message) {
  document.body.dataset.smactStatus = status;
  if (message) {
    const box = document.getElementById("error");
    box.textContent = message;
    box.style.display = "block";
  }
}

window.addEventListener("error", (e) => setStatus("error", "Script error: " + e.message));

// Linear interpolation of the colour map stops [[t, r, g, b], ...] (t in [0, 1]).
function colourAt(stops, t) {
  const x = Math.min(1, Math.max(0, t));
  for (let i = 1; i < stops.length; i++) {
    if (x <= stops[i][0]) {
      const [t0, r0, g0, b0] = stops[i - 1];
      const [t1, r1, g1, b1] = stops[i];
      const f = t1 > t0 ? (x - t0) / (t1 - t0) : 0;
      return [r0 + f * (r1 - r0), g0 + f * (g1 - g0), b0 + f * (b1 - b0)];
    }
  }
  const last = stops[stops.length - 1];
  return [last[1], last[2], last[3]];
}

function strainColour(scene, strain) {
  const range = scene.strain_range;
  const t = range > 0 ? 0.5 + 0.5 * (strain / range) : 0.5;
  const [r, g, b] = colourAt(scene.colour_map, t);
  // The map is in sRGB; three.js works in linear RGB.
  return new Color().setRGB(r / 255, g / 255, b / 255, SRGBColorSpace);
}

function buildLegend(scene) {
  const bar = document.getElementById("legend-bar");
  const stops = scene.colour_map
    .slice()
    .reverse()
    .map(([t, r, g, b]) => `rgb(${r},${g},${b}) ${(100 * (1 - t)).toFixed(1)}%`);
  bar.style.background = `linear-gradient(to bottom, ${stops.join(", ")})`;
  const pct = (100 * scene.strain_range).toPrecision(3);
  document.getElementById("legend-max").textContent = `+${pct} % stretched`;
  document.getElementById("legend-mid").textContent = "0 %";
  document.getElementById("legend-min").textContent = `-${pct} % contracts`;
}

const Y = new Vector3(0, 1, 0);
const tmpA = new Vector3();
const tmpB = new Vector3();
const tmpDir = new Vector3();
const tmpQ = new Quaternion();
const tmpS = new Vector3();
const tmpM = new Matrix4();

// Place a unit cylinder (height 1 along Y, radius 1) from a to b with radius r.
function cylinderMatrix(a, b, r) {
  tmpA.fromArray(a);
  tmpB.fromArray(b);
  tmpDir.subVectors(tmpB, tmpA);
  const len = tmpDir.length();
  if (len > 0) tmpQ.setFromUnitVectors(Y, tmpDir.clone().divideScalar(len));
  else tmpQ.identity();
  tmpS.set(r, Math.max(len, 1e-9), r);
  tmpA.add(tmpB).multiplyScalar(0.5);
  return tmpM.compose(tmpA, tmpQ, tmpS);
}

function main() {
  const data = window.SMACT_SCENE;
  if (!data) throw new Error("no scene data");
  document.getElementById("title").textContent = data.title;
  buildLegend(data);

  const canvas = document.getElementById("view");
  let renderer;
  try {
    renderer = new WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  } catch (e) {
    setStatus("error", "WebGL is not available in this browser: " + e.message);
    return;
  }
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setClearColor(0xf4f5f7, 1);

  const scene = new Scene();
  scene.add(new AmbientLight(0xffffff, 1.2));
  const sun = new DirectionalLight(0xffffff, 1.4);
  sun.position.set(60, 100, 80);
  scene.add(sun);
  const fill = new DirectionalLight(0xffffff, 0.6);
  fill.position.set(-80, 40, -60);
  scene.add(fill);

  const size = data.size_mm;
  const grid = new GridHelper(2 * size, 20, 0xb0b4ba, 0xd6d9dd);
  scene.add(grid);
  scene.add(new AxesHelper(0.35 * size));

  // Disks: thin cylinders, placed per frame.
  const diskMat = new MeshStandardMaterial({
    color: 0x9aa5b1,
    transparent: true,
    opacity: 0.3,
    depthWrite: false, // fibers behind a disk stay visible
    roughness: 0.6,
    metalness: 0.1,
  });
  const rimMat = new LineBasicMaterial({ color: 0x7b8794 });
  const disks = data.disks.map((d) => {
    const g = new CylinderGeometry(d.diameter_mm / 2, d.diameter_mm / 2, data.disk_thickness_mm, 48);
    const m = new Mesh(g, diskMat);
    m.add(new LineSegments(new EdgesGeometry(g, 30), rimMat)); // the rims
    scene.add(m);
    return m;
  });

  // Notches: small spheres, instanced.
  const notchCount = data.frames[0].notches.length;
  const notchMesh = new InstancedMesh(
    new SphereGeometry(1, 12, 8),
    new MeshLambertMaterial({ color: 0x52606d }),
    notchCount,
  );
  scene.add(notchMesh);

  // Backbone and fiber segments: instanced unit cylinders.
  const unitCyl = new CylinderGeometry(1, 1, 1, 10, 1);
  const backbonePieces = data.frames[0].backbone.length - 1;
  const backbone = new InstancedMesh(
    unitCyl,
    new MeshStandardMaterial({ color: 0x2f3640, roughness: 0.8 }),
    backbonePieces,
  );
  scene.add(backbone);
  const segCount = data.frames[0].fibers.reduce((n, f) => n + f.points.length - 1, 0);
  const fibers = new InstancedMesh(unitCyl, new MeshLambertMaterial(), segCount);
  scene.add(fibers);

  function showFrame(k) {
    const fr = data.frames[k];
    fr.disks.forEach((p, i) => {
      disks[i].position.fromArray(p.position);
      disks[i].quaternion.fromArray(p.quaternion);
    });
    fr.notches.forEach((p, i) => {
      tmpM.compose(tmpA.fromArray(p), tmpQ.identity(), tmpS.setScalar(data.notch_radius_mm));
      notchMesh.setMatrixAt(i, tmpM);
    });
    notchMesh.instanceMatrix.needsUpdate = true;
    for (let i = 0; i < backbonePieces; i++) {
      backbone.setMatrixAt(i, cylinderMatrix(fr.backbone[i], fr.backbone[i + 1], data.backbone_radius_mm));
    }
    backbone.instanceMatrix.needsUpdate = true;
    let s = 0;
    for (const f of fr.fibers) {
      for (let j = 0; j + 1 < f.points.length; j++, s++) {
        fibers.setMatrixAt(s, cylinderMatrix(f.points[j], f.points[j + 1], data.fiber_radius_mm));
        fibers.setColorAt(s, strainColour(data, f.strains[j]));
      }
    }
    fibers.instanceMatrix.needsUpdate = true;
    if (fibers.instanceColor) fibers.instanceColor.needsUpdate = true;
    document.getElementById("pose").textContent =
      `psi = ${data.psi_deg.toFixed(1)} deg, theta = ${fr.theta_deg.toFixed(2)} deg (${data.angle_kind})`;
    document.getElementById("frame").value = String(k);
  }

  // Camera: fit the bounding box of all frames.
  const box = new Box3();
  for (const fr of data.frames) for (const p of fr.notches) box.expandByPoint(tmpA.fromArray(p));
  const centre = box.getCenter(new Vector3());
  const radius = Math.max(box.getSize(new Vector3()).length() / 2, 1);
  const camera = new PerspectiveCamera(35, 1, 0.01 * radius, 100 * radius);
  const dir = new Vector3(1.0, 0.55, 1.3).normalize();
  camera.position.copy(centre).addScaledVector(dir, radius / Math.sin((35 * Math.PI) / 360) * 1.1);
  const controls = new OrbitControls(camera, canvas);
  controls.target.copy(centre);
  controls.update();

  function resize() {
    const w = canvas.clientWidth;
    const h = canvas.clientHeight;
    renderer.setSize(w, h, false);
    camera.aspect = w / Math.max(h, 1);
    camera.updateProjectionMatrix();
  }
  window.addEventListener("resize", resize);
  resize();

  const last = data.frames.length - 1;
  const slider = document.getElementById("frame");
  slider.max = String(last);
  showFrame(last);
  // "#frame=K" opens at animation frame K (0 = straight); "#play" starts the animation.
  const asked = /frame=(\d+)/.exec(window.location.hash);
  if (asked) showFrame(Math.min(last, Number(asked[1])));

  let playing = false;
  let start = 0;
  const playButton = document.getElementById("play");
  playButton.addEventListener("click", () => {
    playing = !playing;
    playButton.textContent = playing ? "Pause" : "Play bend";
    start = performance.now() - (Number(slider.value) / Math.max(last, 1)) * 2000;
    if (Number(slider.value) >= last) start = performance.now();
  });
  if (/play/.test(window.location.hash)) playButton.click();
  slider.addEventListener("input", () => {
    playing = false;
    playButton.textContent = "Play bend";
    showFrame(Number(slider.value));
  });

  let drawn = false;
  function tick(now) {
    if (playing) {
      const k = Math.min(last, Math.round(((now - start) / 2000) * last));
      showFrame(k);
      if (k >= last) {
        playing = false;
        playButton.textContent = "Play bend";
      }
    }
    controls.update();
    renderer.render(scene, camera);
    if (!drawn) {
      drawn = true;
      if (document.body.dataset.smactStatus !== "error") setStatus("drawn");
    }
    requestAnimationFrame(tick);
  }
  requestAnimationFrame(tick);
}

try {
  main();
} catch (e) {
  setStatus("error", "Viewer failed: " + (e && e.message ? e.message : e));
}
