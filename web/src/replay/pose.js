// The body between two recorded control steps: positions interpolated linearly and orientations by
// slerp, so that playback at any speed is smooth although the recording has one frame per control step.
import { Quaternion } from 'three';

const qa = new Quaternion();
const qb = new Quaternion();

// ODE quaternions are (w, x, y, z); three.js takes (x, y, z, w).
export function setQuaternion(target, wxyz) {
  return target.set(wxyz[1], wxyz[2], wxyz[3], wxyz[0]);
}

// The indices of the two frames around fractional frame index t (of `count` frames), and how far t is
// from the first (0 .. 1).
export function bracket(count, t) {
  const i = Math.max(0, Math.min(Math.floor(t), count - 1));
  const j = Math.min(i + 1, count - 1);
  return { i, j, f: j === i ? 0 : t - i };
}

// Writes the blend of poses (pa, qa) and (pb, qb) at fraction f into an Object3D.
export function blendPose(object, pa, wxyzA, pb, wxyzB, f) {
  object.position.set(pa[0] + (pb[0] - pa[0]) * f, pa[1] + (pb[1] - pa[1]) * f, pa[2] + (pb[2] - pa[2]) * f);
  object.quaternion.slerpQuaternions(setQuaternion(qa, wxyzA), setQuaternion(qb, wxyzB), f);
}
