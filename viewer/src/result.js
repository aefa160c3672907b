// Reading a result document (docs/result-format.md) for the viewer: JSON text → checked object.
// Every problem becomes a ResultError whose message says where (line:column for JSON syntax, the
// key path for content) and what was expected, for the page to show instead of a blank canvas.

export const SCHEMA = 'hump.result/1';

export class ResultError extends Error {
  constructor(message) {
    super(message);
    this.name = 'ResultError';
  }
}

/** 1-based line and column of character `offset` of `text`. */
export function lineColumn(text, offset) {
  let line = 1, column = 1;
  for (let i = 0; i < offset && i < text.length; ++i) {
    if (text[i] === '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return { line, column };
}

/** Parses and checks a result; throws ResultError naming `source` and the place. */
export function parseResult(text, source = 'result') {
  if (typeof text !== 'string') throw new ResultError(`${source}: no result data was loaded`);
  let doc;
  try {
    doc = JSON.parse(text);
  } catch (e) {
    // V8 says "... at position N" (newer ones add "(line L column C)"); the end of the input
    // has no position.
    const m = /position (\d+)/.exec(e.message);
    const at = lineColumn(text, m ? Number(m[1]) : text.length);
    const what = e.message.replace(/\s*in JSON at position \d+.*$/, '').replace(/^JSON\.parse: /, '');
    throw new ResultError(`${source}:${at.line}:${at.column}: not valid JSON (${what})`);
  }
  checkResult(doc, source);
  return doc;
}

function fail(source, path, found, expected) {
  throw new ResultError(`${source}: ${path}: found ${found}, expected ${expected}`);
}

function describe(v) {
  if (v === undefined) return 'nothing';
  if (v === null) return 'null';
  if (Array.isArray(v)) return `an array of ${v.length}`;
  if (typeof v === 'string') return JSON.stringify(v.length > 40 ? v.slice(0, 40) + '…' : v);
  if (typeof v === 'object') return 'an object';
  return `${typeof v} ${v}`;
}

// Small checkers that name the key path of what they look at.
function checker(source) {
  const number = (v, path) => {
    if (typeof v !== 'number' || !Number.isFinite(v)) fail(source, path, describe(v), 'a number');
    return v;
  };
  const int = (v, path) => {
    if (!Number.isInteger(v)) fail(source, path, describe(v), 'an integer');
    return v;
  };
  const object = (v, path) => {
    if (v === null || typeof v !== 'object' || Array.isArray(v))
      fail(source, path, describe(v), 'an object');
    return v;
  };
  const array = (v, path, size) => {
    if (!Array.isArray(v)) fail(source, path, describe(v), 'an array');
    if (size !== undefined && v.length !== size)
      fail(source, path, describe(v), `an array of ${size}`);
    return v;
  };
  const numbers = (v, path, size) => {
    array(v, path, size).forEach((x, i) => number(x, `${path}[${i}]`));
    return v;
  };
  const string = (v, path) => {
    if (typeof v !== 'string') fail(source, path, describe(v), 'a string');
    return v;
  };
  const pose = (v, path) => {
    object(v, path);
    numbers(v.position, `${path}.position`, 3);
    array(v.rotation, `${path}.rotation`, 3).forEach((r, i) => numbers(r, `${path}.rotation[${i}]`, 3));
  };
  const frameIndex = (v, path, count) => {
    int(v, path);
    if (v < 0 || v >= count) fail(source, path, describe(v), `a frame index in [0, ${count - 1}]`);
  };
  const failHere = (path, found, expected) => fail(source, path, found, expected);
  return { number, int, object, array, numbers, string, pose, frameIndex, fail: failHere };
}

function checkModel(model, dof, c) {
  c.object(model, 'model');
  c.pose(model.base, 'model.base');
  const frames = c.array(model.frames, 'model.frames');
  if (frames.length < 2) c.fail('model.frames', describe(frames), 'the kinematic tree');
  frames.forEach((f, i) => {
    const p = `model.frames[${i}]`;
    c.object(f, p);
    if (f.origin !== undefined) {  // a URDF robot's chain frame: origin, axis, prismatic
      c.pose(f.origin, `${p}.origin`);
      c.numbers(f.axis, `${p}.axis`, 3);
      if (typeof f.prismatic !== 'boolean') c.fail(`${p}.prismatic`, describe(f.prismatic), 'true or false');
      c.number(f.coupling, `${p}.coupling`);
    } else {
      for (const k of ['alpha', 'a', 'd', 'theta_offset', 'coupling']) c.number(f[k], `${p}.${k}`);
    }
    c.int(f.parent, `${p}.parent`);
    if (i > 0 && (f.parent < 0 || f.parent >= i))
      c.fail(`${p}.parent`, describe(f.parent), `a frame before ${i}`);
    c.int(f.joint, `${p}.joint`);
    if (f.joint >= dof) c.fail(`${p}.joint`, describe(f.joint), `a joint index below dof = ${dof}`);
  });
  const n = frames.length;
  c.frameIndex(model.palm_frame, 'model.palm_frame', n);
  c.array(model.key_points, 'model.key_points').forEach((k, i) => {
    c.object(k, `model.key_points[${i}]`);
    c.string(k.name, `model.key_points[${i}].name`);
    c.frameIndex(k.frame, `model.key_points[${i}].frame`, n);
  });
  const shapes = c.object(model.shapes, 'model.shapes');
  c.array(shapes.capsules, 'model.shapes.capsules').forEach((k, i) => {
    const p = `model.shapes.capsules[${i}]`;
    c.frameIndex(k.frame_from, `${p}.frame_from`, n);
    c.frameIndex(k.frame_to, `${p}.frame_to`, n);
    for (const key of ['start', 'end', 'radius']) c.number(k[key], `${p}.${key}`);
  });
  c.object(shapes.palm_box, 'model.shapes.palm_box');
  c.frameIndex(shapes.palm_box.frame, 'model.shapes.palm_box.frame', n);
  c.numbers(shapes.palm_box.center, 'model.shapes.palm_box.center', 3);
  c.numbers(shapes.palm_box.size, 'model.shapes.palm_box.size', 3);
  c.array(shapes.body, 'model.shapes.body').forEach((b, i) => {
    c.pose(b.pose, `model.shapes.body[${i}].pose`);
    c.numbers(b.size, `model.shapes.body[${i}].size`, 3);
  });
  c.array(model.collision_spheres, 'model.collision_spheres').forEach((s, i) => {
    const p = `model.collision_spheres[${i}]`;
    c.frameIndex(s.a?.frame, `${p}.a.frame`, n);
    c.numbers(s.a?.offset, `${p}.a.offset`, 3);
    c.frameIndex(s.b?.frame, `${p}.b.frame`, n);
    c.numbers(s.b?.offset, `${p}.b.offset`, 3);
    c.number(s.u, `${p}.u`);
    c.number(s.radius, `${p}.radius`);
  });
}

function checkScene(scene, c) {
  c.object(scene, 'scene');
  c.array(scene.objects, 'scene.objects').forEach((o, i) => {
    const p = `scene.objects[${i}]`;
    c.string(o.name, `${p}.name`);
    c.pose(o.pose, `${p}.pose`);
    const s = c.object(o.shape, `${p}.shape`);
    if (s.type === 'box') c.numbers(s.size, `${p}.shape.size`, 3);
    else if (s.type === 'cylinder') {
      c.number(s.radius, `${p}.shape.radius`);
      c.number(s.height, `${p}.shape.height`);
    } else if (s.type === 'sphere') c.number(s.radius, `${p}.shape.radius`);
    else c.fail(`${p}.shape.type`, describe(s.type), '"box", "cylinder" or "sphere"');
  });
  c.array(scene.targets, 'scene.targets').forEach((t, i) => c.pose(t.pose, `scene.targets[${i}].pose`));
}

function checkPhase(ph, p, dof, c) {
  c.object(ph, p);
  c.string(ph.name, `${p}.name`);
  if (!['direct', 'composite', 'back_and_forth', 'approach', 'retreat', 'via'].includes(ph.kind))
    c.fail(`${p}.kind`, describe(ph.kind), 'a phase kind (direct, composite, …)');
  c.number(ph.start_time, `${p}.start_time`);
  if (!(c.number(ph.duration, `${p}.duration`) > 0))
    c.fail(`${p}.duration`, describe(ph.duration), 'a positive duration');
  for (const s of ['start_state', 'target_state'])
    for (const k of ['q', 'qd', 'qdd']) c.numbers(ph[s]?.[k], `${p}.${s}.${k}`, dof);
  if (ph.kind === 'composite' || ph.kind === 'back_and_forth') {
    c.object(ph.bounce, `${p}.bounce`);
    c.numbers(ph.bounce.q, `${p}.bounce.q`, dof);
    c.number(ph.bounce.t_b, `${p}.bounce.t_b`);
  }
  if (ph.kind === 'via') {
    c.object(ph.via, `${p}.via`);
    const k = c.numbers(ph.via.t, `${p}.via.t`).length;
    c.array(ph.via.pieces, `${p}.via.pieces`, k + 1).forEach((piece, s) =>
      c.array(piece, `${p}.via.pieces[${s}]`, dof).forEach((cs, j) =>
        c.numbers(cs, `${p}.via.pieces[${s}][${j}]`, 6)));
  }
  const s = c.object(ph.samples, `${p}.samples`);
  const count = c.numbers(s.t, `${p}.samples.t`).length;
  c.array(s.q, `${p}.samples.q`, count).forEach((q, i) => c.numbers(q, `${p}.samples.q[${i}]`, dof));
  c.array(s.qd, `${p}.samples.qd`, count).forEach((q, i) => c.numbers(q, `${p}.samples.qd[${i}]`, dof));
  c.array(ph.palm, `${p}.palm`, count).forEach((x, i) => c.numbers(x, `${p}.palm[${i}]`, 3));
}

/** Checks everything the viewer reads; throws ResultError at the first problem. */
export function checkResult(doc, source = 'result') {
  const c = checker(source);
  c.object(doc, 'the document');
  if (doc.schema !== SCHEMA) c.fail('schema', describe(doc.schema), `"${SCHEMA}"`);
  const dof = c.int(doc.dof, 'dof');
  c.numbers(doc.start_posture, 'start_posture', dof);
  if (doc.model === undefined)
    c.fail('model', 'nothing', 'the robot model (results written before the viewer lack it: run hump plan again)');
  checkModel(doc.model, dof, c);
  checkScene(doc.scene, c);
  c.array(doc.movements, 'movements').forEach((m, i) => {
    const p = `movements[${i}]`;
    c.object(m, p);
    c.string(m.name, `${p}.name`);
    c.array(m.phases, `${p}.phases`).forEach((ph, k) => checkPhase(ph, `${p}.phases[${k}]`, dof, c));
  });
  return doc;
}

/** Planner samples of the result (every phase's, boundary instants counted in both phases). */
export function sampleCount(doc, movement = null) {
  let n = 0;
  doc.movements.forEach((m, i) => {
    if (movement === null || movement === i) for (const ph of m.phases) n += ph.samples.t.length;
  });
  return n;
}
