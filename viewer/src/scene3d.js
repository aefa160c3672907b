// The 3D scene: the robot from the result's link shapes posed by kinematics.js, the objects with
// their true shapes (a held one follows the palm), the palm path, target frames, the planner's
// collision spheres and the bounce posture as a ghost arm. World frame of the result: z up.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import {
  capsuleAxis,
  compose,
  forwardKinematics,
  identity,
  poseFromJson,
  sphereCenter,
  transformPoint,
} from './kinematics.js';
import { objectMotions, motionAt } from './trajectory.js';

const Y = new THREE.Vector3(0, 1, 0);

function toMatrix(X) {
  const R = X.R, p = X.p;
  return new THREE.Matrix4().set(R[0], R[1], R[2], p[0], R[3], R[4], R[5], p[1], R[6], R[7], R[8], p[2], 0, 0, 0, 1);
}

function place(object, X) {
  toMatrix(X).decompose(object.position, object.quaternion, object.scale);
}

function material(color, ghost = false) {
  return ghost
    ? new THREE.MeshStandardMaterial({ color, transparent: true, opacity: 0.28, depthWrite: false, roughness: 0.8 })
    : new THREE.MeshStandardMaterial({ color, roughness: 0.65, metalness: 0.05 });
}

// A capsule as a unit cylinder stretched between its axis ends, with a sphere on each end.
class CapsuleMesh {
  constructor(radius, mat, parent) {
    this.cylinder = new THREE.Mesh(new THREE.CylinderGeometry(radius, radius, 1, 24, 1, true), mat);
    this.caps = [0, 1].map(() => new THREE.Mesh(new THREE.SphereGeometry(radius, 20, 14), mat));
    for (const m of [this.cylinder, ...this.caps]) parent.add(m);
  }

  set(a, b) {
    const pa = new THREE.Vector3(...a), pb = new THREE.Vector3(...b);
    const d = pb.clone().sub(pa);
    const length = d.length();
    this.cylinder.visible = length > 1e-9;
    if (this.cylinder.visible) {
      this.cylinder.position.copy(pa).add(pb).multiplyScalar(0.5);
      this.cylinder.quaternion.setFromUnitVectors(Y, d.divideScalar(length));
      this.cylinder.scale.set(1, length, 1);
    }
    this.caps[0].position.copy(pa);
    this.caps[1].position.copy(pb);
  }
}

/** The arm and hand (and, unless a ghost, the torso) of the model, posed by setPosture(q). */
class RobotRig {
  constructor(model, { ghost = false } = {}) {
    this.model = model;
    this.group = new THREE.Group();
    const arm = material(ghost ? 0xe07b39 : 0x8fa3bf, ghost);
    const finger = material(ghost ? 0xe07b39 : 0x56657a, ghost);
    this.capsules = model.shapes.capsules.map((c) => ({
      shape: c,
      mesh: new CapsuleMesh(c.radius, /^f\d_/.test(c.name) ? finger : arm, this.group),
    }));
    const pb = model.shapes.palm_box;
    this.palm = new THREE.Mesh(new THREE.BoxGeometry(...pb.size), material(ghost ? 0xe07b39 : 0x6d7f99, ghost));
    this.palm.visible = Math.min(...pb.size) > 0;
    this.group.add(this.palm);
    // A robot without capsules (from a URDF) is drawn as its collision spheres.
    this.links = model.shapes.capsules.length > 0 ? [] : model.collision_spheres.map((s) => {
      const mesh = new THREE.Mesh(new THREE.SphereGeometry(s.radius, 20, 12), arm);
      this.group.add(mesh);
      return { sphere: s, mesh };
    });
    if (!ghost) {
      for (const b of model.shapes.body) {
        const mesh = new THREE.Mesh(new THREE.BoxGeometry(...b.size), material(0xb9b3a7));
        place(mesh, poseFromJson(b.pose));
        this.group.add(mesh);
      }
    }
  }

  /** Poses every link at q (rad); returns the frames' world poses. */
  setPosture(q) {
    const X = forwardKinematics(this.model, q);
    for (const { shape, mesh } of this.capsules) {
      const [a, b] = capsuleAxis(X, shape);
      mesh.set(a, b);
    }
    const pb = this.model.shapes.palm_box;
    place(this.palm, compose(X[pb.frame], { R: identity().R, p: pb.center }));
    for (const { sphere, mesh } of this.links) mesh.position.set(...sphereCenter(X, sphere));
    return X;
  }
}

function objectGeometry(shape) {
  if (shape.type === 'box') return new THREE.BoxGeometry(...shape.size);
  if (shape.type === 'sphere') return new THREE.SphereGeometry(shape.radius, 32, 20);
  // A cylinder's axis is its local z (docs/scene-file.md); three's is y.
  return new THREE.CylinderGeometry(shape.radius, shape.radius, shape.height, 48).rotateX(Math.PI / 2);
}

const OBJECT_COLORS = [0xe3a33b, 0x5f9e6e, 0x6c8ebf, 0xc46d6d, 0x9a7fc0, 0x4fa5a5];

export class SceneView {
  constructor(container, result, timeline) {
    this.result = result;
    this.timeline = timeline;
    this.container = container;
    const model = result.model;

    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.renderer.setClearColor(0xf3f4f6);
    container.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(38, 1, 0.02, 60);
    this.camera.up.set(0, 0, 1);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.dirty = true;
    this.controls.addEventListener('change', () => (this.dirty = true));
    this.resetCamera();

    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8d8a80, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.8);
    sun.position.set(-2, 1.5, 4);
    this.scene.add(sun);
    const grid = new THREE.GridHelper(4, 40, 0xb5b8bd, 0xd6d8dc);
    grid.rotation.x = Math.PI / 2;  // onto the floor, z = 0
    this.scene.add(grid);

    this.robot = new RobotRig(model);
    this.scene.add(this.robot.group);
    this.ghost = new RobotRig(model, { ghost: true });
    this.ghost.group.visible = false;
    this.scene.add(this.ghost.group);

    this.objects = new Map();
    result.scene.objects.forEach((o, i) => {
      const color = o.support ? 0xa47a4f : OBJECT_COLORS[i % OBJECT_COLORS.length];
      const mesh = new THREE.Mesh(objectGeometry(o.shape), material(color));
      place(mesh, poseFromJson(o.pose));
      this.scene.add(mesh);
      this.objects.set(o.name, mesh);
    });
    this.motions = objectMotions(result, timeline);

    this.targets = new THREE.Group();
    for (const t of result.scene.targets) {
      const axes = new THREE.AxesHelper(0.08);
      place(axes, poseFromJson(t.pose));
      this.targets.add(axes);
    }
    this.scene.add(this.targets);

    this.spheres = new THREE.Group();
    this.spheres.visible = false;
    const sphereMat = new THREE.MeshStandardMaterial({ color: 0x3fa34d, transparent: true, opacity: 0.22, depthWrite: false });
    this.sphereMeshes = model.collision_spheres.map((s) => {
      const m = new THREE.Mesh(new THREE.SphereGeometry(s.radius, 16, 10), sphereMat);
      this.spheres.add(m);
      return m;
    });
    this.scene.add(this.spheres);

    this.trace = new THREE.Group();
    this.scene.add(this.trace);
    this.X = null;
    this.resize();
  }

  resetCamera() {
    // In front of the robot (it faces −x) and to its right (+y), looking at the workspace.
    this.setCamera([-1.3, 1.9, 2.1], [-0.4, 0.42, 1.05]);
  }

  /** Camera at `position` looking at `target` (m, world). */
  setCamera(position, target) {
    this.camera.position.set(...position);
    this.controls.target.set(...target);
    this.controls.update();
  }

  resize() {
    const w = Math.max(1, this.container.clientWidth), h = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(w, h, true);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.dirty = true;
  }

  /** The palm path over [t0, t1] (s) as a thin tube: faint in full, strong up to the cursor. */
  setTraceRange(t0, t1) {
    for (const c of [...this.trace.children]) {
      this.trace.remove(c);
      c.geometry.dispose();
    }
    const n = Math.max(2, Math.ceil((t1 - t0) / 0.02));
    const model = this.result.model;
    // Samples where the palm moved (a zero-length piece would give the tube NaN normals).
    const pts = [], times = [];
    for (let i = 0; i <= n; ++i) {
      const t = t0 + ((t1 - t0) * i) / n;
      const p = new THREE.Vector3(...forwardKinematics(model, this.timeline.at(t).q)[model.palm_frame].p);
      if (pts.length && p.distanceTo(pts[pts.length - 1]) < 1e-5) continue;
      pts.push(p);
      times.push(t);
    }
    this.traceTimes = null;
    this.traceDone = null;
    if (pts.length < 2) return;
    // A polyline as the tube's path: segment i of the tube joins samples i and i + 1.
    const path = new THREE.CurvePath();
    for (let i = 0; i + 1 < pts.length; ++i) path.add(new THREE.LineCurve3(pts[i], pts[i + 1]));
    const geometry = new THREE.TubeGeometry(path, pts.length - 1, 0.004, 6, false);
    const tube = (color, opacity) => new THREE.Mesh(geometry.clone(), new THREE.MeshBasicMaterial({
      color, transparent: opacity < 1, opacity, depthWrite: opacity >= 1 }));
    geometry.dispose();
    // The tube's segments are equal in arc length: the cursor's segment follows the arc length.
    const arc = [0];
    for (let i = 1; i < pts.length; ++i) arc.push(arc[i - 1] + pts[i].distanceTo(pts[i - 1]));
    this.traceTimes = times;
    this.traceArc = arc.map((a) => a / arc[arc.length - 1]);
    this.traceSegments = pts.length - 1;
    this.traceAll = tube(0x2563eb, 0.25);
    this.traceDone = tube(0x1d4ed8, 1);
    this.trace.add(this.traceAll, this.traceDone);
  }

  /** Poses everything at task time t (s) for the given joint state. */
  update(t, q, bounce) {
    const X = this.robot.setPosture(q);
    this.X = X;
    const palm = X[this.result.model.palm_frame];
    for (const [name, list] of this.motions) place(this.objects.get(name), motionAt(list, t, palm));
    if (this.spheres.visible)
      this.result.model.collision_spheres.forEach((s, i) => this.sphereMeshes[i].position.set(...sphereCenter(X, s)));
    this.ghost.group.visible = this.showGhost && !!bounce;
    if (this.ghost.group.visible) this.ghost.setPosture(bounce);
    if (this.traceDone && this.traceTimes) {
      let k = 0;
      while (k + 1 < this.traceTimes.length && this.traceTimes[k + 1] <= t) ++k;
      const segments = Math.round(this.traceArc[k] * this.traceSegments);
      this.traceDone.geometry.setDrawRange(0, segments * 6 * 6);  // × 6 sides × 2 triangles × 3
    }
  }

  /** The objects held at time t (names). */
  heldAt(t) {
    const out = [];
    for (const [name, list] of this.motions) {
      let m = list[0];
      for (const entry of list) if (t >= entry.from) m = entry;
      if (m.X_PO) out.push(name);
    }
    return out;
  }

  render() {
    this.dirty = false;
    this.renderer.render(this.scene, this.camera);
  }

  /** Page-pixel box around the arm and hand as drawn now (for tests and screenshots). */
  armScreenBox() {
    const rect = this.renderer.domElement.getBoundingClientRect();
    let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    const add = (p, r) => {
      for (const dx of [-r, r]) for (const dy of [-r, r]) for (const dz of [-r, r]) {
        const v = new THREE.Vector3(p[0] + dx, p[1] + dy, p[2] + dz).project(this.camera);
        const sx = rect.left + ((v.x + 1) / 2) * rect.width, sy = rect.top + ((1 - v.y) / 2) * rect.height;
        x0 = Math.min(x0, sx); y0 = Math.min(y0, sy); x1 = Math.max(x1, sx); y1 = Math.max(y1, sy);
      }
    };
    for (const c of this.result.model.shapes.capsules) {
      const [a, b] = capsuleAxis(this.X, c);
      add(a, c.radius);
      add(b, c.radius);
    }
    const pb = this.result.model.shapes.palm_box;
    add(transformPoint(this.X[pb.frame], pb.center), Math.max(...pb.size) / 2);
    if (this.result.model.shapes.capsules.length === 0)
      for (const s of this.result.model.collision_spheres) add(sphereCenter(this.X, s), s.radius);
    const clamp = (v, lo, hi) => Math.min(hi, Math.max(lo, v));
    x0 = clamp(x0, rect.left, rect.right); x1 = clamp(x1, rect.left, rect.right);
    y0 = clamp(y0, rect.top, rect.bottom); y1 = clamp(y1, rect.top, rect.bottom);
    return { x: x0, y: y0, width: Math.max(0, x1 - x0), height: Math.max(0, y1 - y0) };
  }

  dispose() {
    this.controls.dispose();
    this.renderer.dispose();
    this.renderer.domElement.remove();
  }
}
