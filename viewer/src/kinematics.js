// Forward kinematics of the robot a result describes (`model.frames`, docs/result-format.md):
// the tree the planner evaluates, each frame a modified (Craig) D-H row on its parent,
//   T(parent, f) = RotX(alpha) · TransX(a) · RotZ(theta_offset + coupling · q[joint]) · TransZ(d),
// or, for a URDF robot's chain frame, T(parent, f) = origin · (a turn by coupling · q[joint]
// about `axis`, or a shift along it when `prismatic`); frame 0 the arm base at `model.base`. Plain arrays of doubles, no three.js, so that node's test
// runner checks it against the C++ palm positions. A pose is {R: 9 numbers row-major, p: 3}.

/** The identity pose. */
export function identity() {
  return { R: [1, 0, 0, 0, 1, 0, 0, 0, 1], p: [0, 0, 0] };
}

/** Pose from the result's {position, rotation (3 rows)}. */
export function poseFromJson(pose) {
  const r = pose.rotation;
  return { R: [...r[0], ...r[1], ...r[2]], p: [...pose.position] };
}

/** A·B. */
export function compose(A, B) {
  const a = A.R, b = B.R;
  const R = new Array(9);
  for (let i = 0; i < 3; ++i)
    for (let j = 0; j < 3; ++j)
      R[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
  return { R, p: transformPoint(A, B.p) };
}

/** A⁻¹ of a rigid pose. */
export function inverse(A) {
  const r = A.R;
  const R = [r[0], r[3], r[6], r[1], r[4], r[7], r[2], r[5], r[8]];
  const p = A.p;
  return {
    R,
    p: [
      -(R[0] * p[0] + R[1] * p[1] + R[2] * p[2]),
      -(R[3] * p[0] + R[4] * p[1] + R[5] * p[2]),
      -(R[6] * p[0] + R[7] * p[1] + R[8] * p[2]),
    ],
  };
}

/** X·v + p: a point given in the frame of X, in X's parent. */
export function transformPoint(X, v) {
  const r = X.R, p = X.p;
  return [
    r[0] * v[0] + r[1] * v[1] + r[2] * v[2] + p[0],
    r[3] * v[0] + r[4] * v[1] + r[5] * v[2] + p[1],
    r[6] * v[0] + r[7] * v[1] + r[8] * v[2] + p[2],
  ];
}

/** Column k of the rotation: the frame's x (0), y (1) or z (2) axis in the parent. */
export function axis(X, k) {
  return [X.R[k], X.R[3 + k], X.R[6 + k]];
}

/** The modified D-H transform of one row at joint angle theta (rad). */
export function dhTransform(row, theta) {
  const ca = Math.cos(row.alpha), sa = Math.sin(row.alpha);
  const ct = Math.cos(theta), st = Math.sin(theta);
  return {
    R: [ct, -st, 0, st * ca, ct * ca, -sa, st * sa, ct * sa, ca],
    p: [row.a, -sa * row.d, ca * row.d],
  };
}

/** A chain frame's motion: a turn by `value` about the unit `axis` (Rodrigues), or a shift. */
export function jointMotion(axisVector, prismatic, value) {
  const [x, y, z] = axisVector;
  if (prismatic) return { R: [1, 0, 0, 0, 1, 0, 0, 0, 1], p: [value * x, value * y, value * z] };
  const c = Math.cos(value), s = Math.sin(value), t = 1 - c;
  return {
    R: [t * x * x + c, t * x * y - s * z, t * x * z + s * y,
        t * x * y + s * z, t * y * y + c, t * y * z - s * x,
        t * x * z - s * y, t * y * z + s * x, t * z * z + c],
    p: [0, 0, 0],
  };
}

/** World poses of every frame of `model` at posture q (rad, `dof` values). */
export function forwardKinematics(model, q) {
  const frames = model.frames;
  const X = new Array(frames.length);
  X[0] = poseFromJson(model.base);
  for (let f = 1; f < frames.length; ++f) {
    const fr = frames[f];
    if (fr.origin) {
      X[f] = compose(X[fr.parent], poseFromJson(fr.origin));
      if (fr.joint >= 0) X[f] = compose(X[f], jointMotion(fr.axis, fr.prismatic, fr.coupling * q[fr.joint]));
      continue;
    }
    let theta = fr.theta_offset;
    if (fr.joint >= 0) theta += fr.coupling * q[fr.joint];
    X[f] = compose(X[fr.parent], dhTransform(fr, theta));
  }
  return X;
}

/** World position (m) of the frame whose origin is the key point `name` ("palm", "f2_tip"). */
export function keyPoint(model, X, name) {
  const key = model.key_points.find((k) => k.name === name);
  if (!key) throw new Error(`no key point "${name}" in the model`);
  return X[key.frame].p;
}

/**
 * Velocity (m/s) of the origin of `frame` for joint velocities qd (rad/s): a revolute joint
 * about z_a through o_a moves the point with coupling · qd · z_a × (p − o_a).
 */
export function frameOriginVelocity(model, X, frame, qd) {
  const p = X[frame].p;
  const v = [0, 0, 0];
  for (let a = frame; a >= 0; a = model.frames[a].parent) {
    const fr = model.frames[a];
    if (fr.joint < 0) continue;
    // A D-H joint turns about its frame's z; a chain joint about (or along) its axis.
    const z = fr.origin ? [0, 1, 2].map((k) => X[a].R[3 * k] * fr.axis[0] + X[a].R[3 * k + 1] * fr.axis[1] + X[a].R[3 * k + 2] * fr.axis[2]) : axis(X[a], 2);
    const w = fr.coupling * qd[fr.joint];
    if (fr.prismatic) {
      for (let k = 0; k < 3; ++k) v[k] += w * z[k];
      continue;
    }
    const o = X[a].p;
    const r = [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
    v[0] += w * (z[1] * r[2] - z[2] * r[1]);
    v[1] += w * (z[2] * r[0] - z[0] * r[2]);
    v[2] += w * (z[0] * r[1] - z[1] * r[0]);
  }
  return v;
}

/** Hand (palm point) speed (m/s) at posture q with joint velocities qd. */
export function palmSpeed(model, q, qd) {
  const X = forwardKinematics(model, q);
  const v = frameOriginVelocity(model, X, model.palm_frame, qd);
  return Math.hypot(v[0], v[1], v[2]);
}

/** Centre (m, world) of a collision sphere: (1 − u)·a + u·b, each a point fixed in a frame. */
export function sphereCenter(X, sphere) {
  const a = transformPoint(X[sphere.a.frame], sphere.a.offset);
  const b = transformPoint(X[sphere.b.frame], sphere.b.offset);
  const u = sphere.u;
  return [0, 1, 2].map((k) => (1 - u) * a[k] + u * b[k]);
}

/** End points (m, world) of a capsule's axis: a + start·(b − a) to a + end·(b − a). */
export function capsuleAxis(X, capsule) {
  const a = X[capsule.frame_from].p, b = X[capsule.frame_to].p;
  const at = (s) => [0, 1, 2].map((k) => a[k] + s * (b[k] - a[k]));
  return [at(capsule.start), at(capsule.end)];
}
