// The replay page: reads the recording embedded in the page, shows its numbers, and plays the trial in
// a WebGL view with an orbit camera. window.snakebotDebug exposes the state the browser test checks.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { createPlayer } from './player.js';
import { showResult } from './result_table.js';
import { buildScene } from './scene.js';

const recording = JSON.parse(document.getElementById('snakebot-recording').textContent);
showResult(recording);

const container = document.getElementById('view3d');
const renderer = new THREE.WebGLRenderer({ antialias: true });
renderer.setPixelRatio(window.devicePixelRatio);
renderer.shadowMap.enabled = true;
renderer.shadowMap.type = THREE.PCFShadowMap;
container.appendChild(renderer.domElement);

const world = buildScene(recording);
const centre = world.bounds.getCenter(new THREE.Vector3()).setZ(0);
const reach = world.bounds.getSize(new THREE.Vector3()).length() / 2;
const camera = new THREE.PerspectiveCamera(40, 1, reach / 100, reach * 20);
camera.up.set(0, 0, 1);  // the simulator's Z is up
camera.position.set(centre.x - reach * 0.4, centre.y - reach * 0.95, reach * 0.7);
const controls = new OrbitControls(camera, renderer.domElement);
controls.target.copy(centre);
controls.maxPolarAngle = Math.PI * 0.495;  // stay above the ground
controls.update();

const follow = document.getElementById('follow');
const head = world.body[recording.body.head].group;
let renders = 0;

function resize() {
  const width = container.clientWidth, height = container.clientHeight;
  renderer.setSize(width, height, false);
  renderer.domElement.style.width = `${width}px`;
  renderer.domElement.style.height = `${height}px`;
  camera.aspect = width / height;
  camera.updateProjectionMatrix();
}

// Keeps the camera's offset from its target while the target tracks the centre of mass.
function followBody(t) {
  if (!follow.checked) return;
  const com = recording.frames[Math.round(t)].com;
  const shift = new THREE.Vector3(com[0], com[1], 0).sub(controls.target);
  controls.target.add(shift);
  camera.position.add(shift);
}

function draw() {
  controls.update();
  renderer.render(world.scene, camera);
  ++renders;
}

const player = createPlayer(recording, (t) => {
  world.show(t);
  followBody(t);
});

// A frame's timestamp may be earlier than performance.now() taken when the script ran: never step back.
let previous = performance.now();
function loop(now) {
  player.tick(Math.max(0, Math.min(0.1, (now - previous) / 1000)));
  previous = now;
  draw();
  requestAnimationFrame(loop);
}
window.addEventListener('resize', resize);
resize();
requestAnimationFrame(loop);

window.snakebotDebug = {
  frames: recording.frames.length,
  obstacles: world.obstacles.length,
  time: () => player.time(),
  playing: () => player.playing(),
  headPosition: () => head.position.toArray(),
  renders: () => renders,
  pause: () => player.setPlaying(false),
};
