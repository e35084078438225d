// The 3D world of a recording in three.js, in the simulator's own coordinates (Z up, units of the
// config): ground with a grid of body diameters, the spheres of the body, the start pose as a ghost, the
// centre-of-mass trail and the obstacles of the recording's `world` section.
import * as THREE from 'three';
import { blendPose, bracket, setQuaternion } from './pose.js';

const HEAD_COLOR = 0xc8553d;
const CONTACT_COLOR = 0x2f6f9f;
const AIR_COLOR = 0x9cc3e0;
const COM_EVERY = 10;  // steps between centre-of-mass marks, as in seed Fig. 3

// Horizontal extent of everything the replay shows, for the ground, the camera and the shadows.
function extent(recording) {
  const box = new THREE.Box3();
  const r = recording.body.radius;
  for (const frame of recording.frames)
    for (const p of frame.position) box.expandByPoint(new THREE.Vector3(p[0], p[1], p[2]));
  for (const o of recording.world.obstacles)
    box.expandByPoint(new THREE.Vector3(...o.position).addScalar(Math.max(...o.size)))
       .expandByPoint(new THREE.Vector3(...o.position).addScalar(-Math.max(...o.size)));
  box.expandByScalar(6 * r);
  return box;
}

function addGround(scene, bounds, diameter) {
  const size = new THREE.Vector3();
  bounds.getSize(size);
  const centre = new THREE.Vector3();
  bounds.getCenter(centre);
  const side = Math.ceil(Math.max(size.x, size.y) / diameter) * diameter;
  // The ground reaches three times as far as the trial, towards the horizon; the grid of body diameters
  // covers the trial.
  const ground = new THREE.Mesh(new THREE.PlaneGeometry(3 * side, 3 * side),
                                new THREE.MeshStandardMaterial({ color: 0xf3f1ea, roughness: 1 }));
  ground.position.set(centre.x, centre.y, 0);
  ground.receiveShadow = true;
  scene.add(ground);
  // GridHelper lies in the XZ plane; the ground here is XY.
  const grid = new THREE.GridHelper(side, Math.round(side / diameter), 0xcfc9b8, 0xcfc9b8);
  grid.rotation.x = Math.PI / 2;
  grid.position.set(centre.x, centre.y, 0.001);
  scene.add(grid);
}

function addLights(scene, bounds) {
  scene.add(new THREE.HemisphereLight(0xffffff, 0x8d8a80, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.8);
  const centre = new THREE.Vector3();
  bounds.getCenter(centre);
  const reach = bounds.getSize(new THREE.Vector3()).length() / 2;
  sun.position.set(centre.x - reach * 0.4, centre.y - reach * 0.6, reach * 1.5);
  sun.target.position.set(centre.x, centre.y, 0);
  sun.castShadow = true;
  sun.shadow.mapSize.set(1024, 1024);
  Object.assign(sun.shadow.camera, { left: -reach, right: reach, top: reach, bottom: -reach, far: reach * 4 });
  scene.add(sun, sun.target);
}

// One sphere with a band around its local Y axis (the body's long axis at rest), so that rolling and
// twisting of a segment are visible.
function makeSegment(radius, color) {
  const group = new THREE.Group();
  const material = new THREE.MeshStandardMaterial({ color, roughness: 0.55 });
  const sphere = new THREE.Mesh(new THREE.SphereGeometry(radius, 32, 16), material);
  sphere.castShadow = true;
  const band = new THREE.Mesh(new THREE.TorusGeometry(radius * 0.985, radius * 0.06, 8, 40),
                              new THREE.MeshStandardMaterial({ color: 0x30343c, roughness: 0.8 }));
  band.rotation.x = Math.PI / 2;
  group.add(sphere, band);
  return { group, material };
}

function makeBox(size, material) {
  const mesh = new THREE.Mesh(new THREE.BoxGeometry(size[0], size[1], size[2]), material);
  mesh.castShadow = true;
  mesh.receiveShadow = true;
  return mesh;
}

function addComTrail(scene, recording) {
  const r = recording.body.radius;
  const marks = [];
  const material = new THREE.MeshBasicMaterial({ color: 0x222222 });
  const disc = new THREE.CircleGeometry(r * 0.3, 20);
  recording.frames.forEach((frame, index) => {
    if (frame.step % COM_EVERY !== 0) return;
    const mark = new THREE.Mesh(disc, material);
    mark.position.set(frame.com[0], frame.com[1], 0.003);
    scene.add(mark);
    marks.push({ mark, index });
  });
  const points = recording.frames.map((f) => new THREE.Vector3(f.com[0], f.com[1], 0.002));
  const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints(points),
                              new THREE.LineBasicMaterial({ color: 0x444444 }));
  scene.add(line);
  return (t) => {
    for (const { mark, index } of marks) mark.visible = index <= t;
    line.geometry.setDrawRange(0, Math.floor(t) + 1);
  };
}

export function buildScene(recording) {
  const { radius, segments, head } = recording.body;
  const diameter = 2 * radius;
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xe9ecf0);
  const bounds = extent(recording);
  addGround(scene, bounds, diameter);
  addLights(scene, bounds);

  const body = [];
  for (let i = 0; i < segments; ++i) {
    const segment = makeSegment(radius, i === head ? HEAD_COLOR : AIR_COLOR);
    scene.add(segment.group);
    body.push(segment);
  }

  // The start pose, faint, as in the figures.
  const ghostMaterial = new THREE.MeshBasicMaterial({ color: 0x7d8796, transparent: true, opacity: 0.22,
                                                      depthWrite: false });
  const ghostGeometry = new THREE.SphereGeometry(radius, 20, 10);
  for (const p of recording.frames[0].position) {
    const ghost = new THREE.Mesh(ghostGeometry, ghostMaterial);
    ghost.position.set(p[0], p[1], p[2]);
    scene.add(ghost);
  }

  // Static boxes stay where they are; dynamic ones (in order) take their pose from each frame.
  const fixedMaterial = new THREE.MeshStandardMaterial({ color: 0xa08c6e, roughness: 0.9 });
  const movingMaterial = new THREE.MeshStandardMaterial({ color: 0xc49a5a, roughness: 0.8 });
  const obstacles = [];
  const moving = [];
  for (const o of recording.world.obstacles) {
    const mesh = makeBox(o.size, o.dynamic ? movingMaterial : fixedMaterial);
    mesh.position.set(...o.position);
    setQuaternion(mesh.quaternion, o.orientation);
    scene.add(mesh);
    obstacles.push(mesh);
    if (o.dynamic) moving.push(mesh);
  }

  const showTrail = addComTrail(scene, recording);
  const frames = recording.frames;

  // Puts everything at fractional frame index t.
  function show(t) {
    const { i: ia, j: ib, f } = bracket(frames.length, t);
    const a = frames[ia], b = frames[ib];
    for (let i = 0; i < segments; ++i) {
      blendPose(body[i].group, a.position[i], a.orientation[i], b.position[i], b.orientation[i], f);
      if (i !== head) body[i].material.color.setHex((f < 0.5 ? a : b).contact[i] ? CONTACT_COLOR : AIR_COLOR);
    }
    moving.forEach((mesh, k) => {
      const pa = a.obstacles[k], pb = b.obstacles[k];
      blendPose(mesh, pa.position, pa.orientation, pb.position, pb.orientation, f);
    });
    showTrail(t);
  }

  return { scene, bounds, show, body, obstacles };
}
