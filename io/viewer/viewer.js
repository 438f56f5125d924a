// The page graspkit writes for a plan or a hand-over (SPEC §12): the scene embedded in the page as JSON (shapes as
// base64 float32 positions and uint32 indices, each once; groups name their shape and pose), drawn with three.js; a list of the grasps with their epsilon where
// clicking one shows it alone (clicking it again shows all); orbit, pan and zoom. Nothing is fetched: the page is
// one file. Once drawn, document.body gets data-graspkit-ready="true".
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

function decode(base64, Type) {
  const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
  return new Type(bytes.buffer);
}

function geometryOf(shape) {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(decode(shape.positions, Float32Array), 3));
  geometry.setIndex(new THREE.BufferAttribute(decode(shape.indices, Uint32Array), 1));
  geometry.computeVertexNormals();
  return geometry;
}

// A group: its shape (shared by the groups of every grasp that show the same link), posed by its matrix if any.
function meshOf(group, geometry) {
  const material = new THREE.MeshStandardMaterial({
    color: new THREE.Color(...group.color), roughness: 0.6, metalness: 0.05, side: THREE.DoubleSide,
    transparent: group.kind === 'env', opacity: group.kind === 'env' ? 0.5 : 1.0,
  });
  const mesh = new THREE.Mesh(geometry, material);
  mesh.name = group.name;
  if (group.matrix) {
    mesh.matrixAutoUpdate = false;
    mesh.matrix.fromArray(group.matrix);
    mesh.updateMatrixWorld(true);
  }
  return mesh;
}

// A contact: a sphere at the point and its linearised friction cone (half-angle atan(mu)) along the inward normal.
function contactOf(contact, mu, size, color) {
  const node = new THREE.Group();
  const dot = new THREE.Mesh(new THREE.SphereGeometry(0.12 * size, 12, 8), new THREE.MeshBasicMaterial({ color }));
  node.add(dot);
  const height = size, radius = Math.max(mu, 0.05) * size;
  const cone = new THREE.Mesh(new THREE.ConeGeometry(radius, height, 16, 1, true),
    new THREE.MeshBasicMaterial({ color, transparent: true, opacity: 0.35, side: THREE.DoubleSide, depthWrite: false }));
  // The cone's apex at the contact, opening outward along the surface normal (the finger pushes along -normal).
  cone.position.set(0, height / 2, 0);
  cone.rotation.x = Math.PI;
  const holder = new THREE.Group();
  holder.add(cone);
  const n = new THREE.Vector3(...contact.normal).normalize();
  holder.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), n);
  node.add(holder);
  node.position.set(...contact.position);
  return node;
}

function formatEpsilon(e) {
  return Number(e).toPrecision(4);
}

function main() {
  const scene = JSON.parse(document.getElementById('graspkit-scene').textContent);
  const canvasHolder = document.getElementById('view');
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setClearColor(0xf4f4f0);
  canvasHolder.appendChild(renderer.domElement);
  const world = new THREE.Scene();
  world.add(new THREE.HemisphereLight(0xffffff, 0x8a8a80, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(1, -1.5, 2);
  world.add(sun);
  // graspkit's world is z-up.
  THREE.Object3D.DEFAULT_UP.set(0, 0, 1);
  const camera = new THREE.PerspectiveCamera(40, 1, 0.001, 100);
  camera.up.set(0, 0, 1);

  const byGrasp = new Map();  // grasp index -> its objects
  const focus = new THREE.Box3();
  let object = null;
  const geometries = scene.shapes.map(geometryOf);
  for (const group of scene.groups) {
    const mesh = meshOf(group, geometries[group.shape]);
    world.add(mesh);
    if (group.kind === 'object') object = mesh;
    if (group.grasp >= 0) {
      if (!byGrasp.has(group.grasp)) byGrasp.set(group.grasp, []);
      byGrasp.get(group.grasp).push(mesh);
    }
    if (group.kind !== 'env') focus.expandByObject(mesh);
  }
  const objectBox = object ? new THREE.Box3().setFromObject(object) : focus.clone();
  const size = objectBox.getSize(new THREE.Vector3()).length() || 1;
  scene.grasps.forEach((g, i) => {
    const color = new THREE.Color(...g.color);
    for (const c of g.contacts) {
      const node = contactOf(c, scene.mu, 0.08 * size, color);
      world.add(node);
      if (!byGrasp.has(i)) byGrasp.set(i, []);
      byGrasp.get(i).push(node);
    }
  });

  const centre = objectBox.getCenter(new THREE.Vector3());
  const reach = Math.max(focus.getSize(new THREE.Vector3()).length(), size);
  camera.position.copy(centre).add(new THREE.Vector3(0.9, -1.3, 0.8).normalize().multiplyScalar(1.6 * reach));
  camera.near = reach / 1000;
  camera.far = reach * 50;
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.copy(centre);
  controls.update();

  // The list: one entry per grasp, clicking shows it alone.
  const list = document.getElementById('grasps');
  let shown = -1;
  const entries = [];
  const show = (k) => {
    shown = k;
    byGrasp.forEach((objects, i) => objects.forEach((o) => { o.visible = k < 0 || i === k; }));
    entries.forEach((e, i) => e.classList.toggle('selected', i === k));
    draw();
  };
  scene.grasps.forEach((g, i) => {
    const entry = document.createElement('li');
    entry.className = 'graspkit-grasp';
    entry.dataset.epsilon = String(g.epsilon);
    entry.dataset.index = String(i);
    const swatch = document.createElement('span');
    swatch.className = 'swatch';
    swatch.style.background = new THREE.Color(...g.color).getStyle();
    entry.appendChild(swatch);
    entry.appendChild(document.createTextNode(`${g.label}: ε = ${formatEpsilon(g.epsilon)}` +
      (g.contacts.length ? `, ${g.contacts.length} contacts` : '')));
    entry.addEventListener('click', () => show(shown === i ? -1 : i));
    list.appendChild(entry);
    entries.push(entry);
  });
  if (!scene.grasps.length) list.appendChild(Object.assign(document.createElement('li'), { textContent: 'no grasp found' }));

  function resize() {
    const w = canvasHolder.clientWidth, h = canvasHolder.clientHeight;
    renderer.setSize(w, h, true);
    camera.aspect = w / Math.max(h, 1);
    camera.updateProjectionMatrix();
  }
  function draw() { renderer.render(world, camera); }
  window.addEventListener('resize', () => { resize(); draw(); });
  controls.addEventListener('change', draw);
  resize();
  draw();
  requestAnimationFrame(() => { draw(); document.body.dataset.graspkitReady = 'true'; });
}

main();
