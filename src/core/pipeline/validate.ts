/**
 * Parameter checks with messages a student understands. Each problem names
 * the parameter in the handout's symbols, says what is wrong, and why it
 * matters. The pipeline is computed only from parameters that pass.
 */
import { cross, length, sub, type Rows, type Vec3 } from '../math/mat4';
import { MAX_STEPS, type ModelingStep, type TrsParams } from './modeling';
import type { FrustumBounds, PerspectiveParams } from './projection';
import type { LookAtParams } from './viewing';
import type { ViewportParams } from './viewport';

export interface Problem {
  /** Dotted path of the parameter in the document, e.g. 'projection.perspective.near'. */
  path: string;
  message: string;
}

/** Largest magnitude accepted for a coordinate or distance: keeps every product finite. */
export const MAX_MAGNITUDE = 1e6;
/**
 * Smallest size of a view volume's side (r − l, t − b, f − n) and smallest
 * aspect ratio: the projection matrix divides by them, and 2 / 10⁻⁶ times
 * the largest coordinate stays well inside the GPU's 32-bit numbers (±3.4 · 10³⁸).
 */
export const MIN_EXTENT = 1e-6;
/** Smallest θ_fovy in degrees: cot(θ_fovy / 2) ≈ 1.1 · 10⁵ there, for the same reason. */
export const MIN_FOVY_DEG = 1e-3;
const MIN_EXTENT_TEXT = '0.000001';
/** Why a tiny size or angle is refused: the matrix divides by it. */
const DIVIDES_BY = (what: string) =>
  `The matrix divides by ${what}, and the result would be too large for the GPU’s 32-bit numbers.`;
/** Largest viewport side in pixels (WebGL's common maximum texture size). */
export const MAX_PIXELS = 8192;

function show(v: number): string {
  if (Number.isNaN(v)) return 'NaN (not a number)';
  if (v === Infinity) return 'Infinity';
  if (v === -Infinity) return '−Infinity';
  return String(v).replace('-', '−');
}

/** A finite number within ±MAX_MAGNITUDE, or a problem saying which. */
export function checkNumber(path: string, label: string, v: unknown, out: Problem[]): v is number {
  if (typeof v !== 'number') {
    out.push({ path, message: `${label} must be a number, not ${JSON.stringify(v) ?? String(v)}.` });
    return false;
  }
  if (!Number.isFinite(v)) {
    out.push({ path, message: `${label} must be a finite number, not ${show(v)}.` });
    return false;
  }
  if (Math.abs(v) > MAX_MAGNITUDE) {
    out.push({ path, message: `${label} = ${show(v)} is too large: keep it between −1,000,000 and 1,000,000.` });
    return false;
  }
  return true;
}

function checkVec3(path: string, label: string, v: Vec3, out: Problem[]): boolean {
  let ok = true;
  ['x', 'y', 'z'].forEach((c, i) => {
    ok = checkNumber(`${path}.${i}`, `${label} ${c}`, v[i], out) && ok;
  });
  return ok;
}

export function validateTrs(p: TrsParams, out: Problem[], base = 'modeling'): void {
  checkVec3(`${base}.translation`, 'Translation t', p.translation, out);
  checkVec3(`${base}.rotationDeg`, 'Rotation', p.rotationDeg, out);
  checkVec3(`${base}.scale`, 'Scale', p.scale, out);
}

const STEP_FIELDS: Record<string, readonly string[]> = {
  translate: ['kind', 'by', 'on'],
  rotate: ['kind', 'axis', 'deg', 'on'],
  scale: ['kind', 'by', 'on'],
  matrix: ['kind', 'rows', 'on'],
};
const isList = (x: unknown, n: number, of: (y: unknown) => boolean) =>
  Array.isArray(x) && x.length === n && x.every(of);
const isNum = (x: unknown) => typeof x === 'number';

/**
 * Whether a step has a step's shape: a kind of STEP_FIELDS, its fields and
 * no others, each of its type (numbers may still be NaN: the meaning's check
 * says why that does not work). Says what is wrong where, when it has not.
 */
function stepHasShape(x: unknown, path: string, out: Problem[]): x is ModelingStep {
  const bad = (at: string, message: string) => {
    out.push({ path: at, message: `${at} ${message}` });
    return false;
  };
  if (typeof x !== 'object' || x === null || Array.isArray(x))
    return bad(path, 'must be a step: an object with a kind (translate, rotate, scale or matrix).');
  const o = x as Record<string, unknown>;
  const fields = STEP_FIELDS[String(o.kind)];
  if (!fields || !Object.hasOwn(STEP_FIELDS, String(o.kind)))
    return bad(`${path}.kind`, 'must be translate, rotate, scale or matrix.');
  const extra = Object.keys(o).find((k) => !fields.includes(k));
  if (extra) return bad(`${path}.${extra}`, `is not a field of a ${o.kind} step.`);
  if (o.on !== undefined && typeof o.on !== 'boolean') return bad(`${path}.on`, 'must be true or false.');
  if ((o.kind === 'translate' || o.kind === 'scale') && !isList(o.by, 3, isNum))
    return bad(`${path}.by`, 'must be a list of 3 numbers.');
  if (o.kind === 'rotate') {
    if (!isNum(o.deg)) return bad(`${path}.deg`, 'must be a number (degrees).');
    if (!(o.axis === 'x' || o.axis === 'y' || o.axis === 'z' || isList(o.axis, 3, isNum)))
      return bad(`${path}.axis`, "must be 'x', 'y', 'z' or a list of 3 numbers.");
  }
  if (o.kind === 'matrix' && !isList(o.rows, 4, (r) => isList(r, 4, isNum)))
    return bad(`${path}.rows`, 'must be 4 rows of 4 numbers.');
  return true;
}

/** A step's name in a message: "Step 2 (rotate)". */
const stepName = (i: number, s: ModelingStep) => `Step ${i + 1} (${s.kind})`;

/**
 * The steps of M_object→world: at most MAX_STEPS, every number finite and of
 * ordinary size, every typed axis with a direction, every typed matrix affine.
 * An empty list is valid: M is the identity.
 */
export function validateSteps(steps: readonly ModelingStep[], out: Problem[], base = 'modeling.steps'): void {
  if (steps.length > MAX_STEPS) {
    out.push({
      path: base,
      message: `M_object→world has ${steps.length} steps; at most ${MAX_STEPS} can be shown and read: remove ${steps.length - MAX_STEPS}.`,
    });
    return;
  }
  steps.forEach((s, i) => {
    const path = `${base}.${i}`;
    if (!stepHasShape(s, path, out)) return;
    const name = stepName(i, s);
    switch (s.kind) {
      case 'translate':
        checkVec3(`${path}.by`, `${name} t`, s.by, out);
        return;
      case 'scale':
        checkVec3(`${path}.by`, `${name} s`, s.by, out);
        return;
      case 'rotate': {
        checkNumber(`${path}.deg`, `${name} θ`, s.deg, out);
        if (typeof s.axis === 'string' || !checkVec3(`${path}.axis`, `${name} axis`, s.axis, out)) return;
        if (Math.hypot(s.axis[0], s.axis[1], s.axis[2]) < 1e-9)
          out.push({
            path: `${path}.axis`,
            message: `${name}: the axis (0, 0, 0) has no direction, so there is nothing to turn about. Give it a length.`,
          });
        return;
      }
      case 'matrix':
        validateAffineRows(
          s.rows,
          `${name}'s matrix`,
          'a modeling step moves points; it does not project them',
          out,
          `${path}.rows`,
        );
    }
  });
}

/** Every entry of a typed matrix is a finite number of ordinary size. */
export function validateRows(rows: Rows, name: string, out: Problem[], base: string): boolean {
  let ok = true;
  rows.forEach((row, i) => {
    row.forEach((v, j) => {
      ok = checkNumber(`${base}.${i}.${j}`, `${name} row ${i + 1}, column ${j + 1}`, v, out) && ok;
    });
  });
  return ok;
}

/** A typed modeling or viewing matrix must be finite and affine (last row 0 0 0 1). */
export function validateAffineRows(rows: Rows, name: string, why: string, out: Problem[], base: string): void {
  if (!validateRows(rows, name, out, base)) return;
  const last = rows[3];
  if (last[0] !== 0 || last[1] !== 0 || last[2] !== 0 || last[3] !== 1) {
    out.push({ path: `${base}.3`, message: `${name} must be affine: its last row must be 0 0 0 1 (${why}).` });
  }
}

export function validateLookAt(p: LookAtParams, out: Problem[], base = 'viewing'): void {
  const ok = [
    checkVec3(`${base}.eye`, 'Eye', p.eye, out),
    checkVec3(`${base}.target`, 'Target', p.target, out),
    checkVec3(`${base}.up`, 'Up', p.up, out),
  ].every(Boolean);
  if (!ok) return;
  const dir = sub(p.target, p.eye);
  const dist = length(dir);
  if (dist < 1e-9) {
    out.push({
      path: `${base}.target`,
      message: 'Eye and target must differ: with eye = target there is no view direction.',
    });
    return;
  }
  const upLen = length(p.up);
  if (upLen < 1e-9) {
    out.push({
      path: `${base}.up`,
      message: 'Up must not be the zero vector: it says which way is up for the camera.',
    });
    return;
  }
  const sinAngle = length(cross(dir, p.up)) / (dist * upLen);
  if (sinAngle < 1e-6) {
    out.push({
      path: `${base}.up`,
      message:
        'Up must not be parallel to the view direction (target − eye): the camera’s x axis, up × z, would be ' +
        'undefined. Tilt up or move the eye.',
    });
  }
}

export function validatePerspective(p: PerspectiveParams, out: Problem[], base = 'projection.perspective'): void {
  const okFovy = checkNumber(`${base}.fovyDeg`, 'θ_fovy', p.fovyDeg, out);
  if (okFovy && !(p.fovyDeg > 0 && p.fovyDeg < 180)) {
    out.push({
      path: `${base}.fovyDeg`,
      message:
        `θ_fovy must lie strictly between 0° and 180° (it is ${show(p.fovyDeg)}°): it is the full vertical ` +
        `opening angle between the frustum’s top and bottom planes.`,
    });
  } else if (okFovy && p.fovyDeg < MIN_FOVY_DEG) {
    out.push({
      path: `${base}.fovyDeg`,
      message: `θ_fovy = ${show(p.fovyDeg)}° is too small: keep it at least ${MIN_FOVY_DEG}°. ${DIVIDES_BY('tan(θ_fovy / 2)')}`,
    });
  }
  if (checkNumber(`${base}.aspect`, 'a', p.aspect, out)) {
    if (!(p.aspect > 0))
      out.push({
        path: `${base}.aspect`,
        message: `The aspect ratio a = width / height must be greater than 0 (it is ${show(p.aspect)}).`,
      });
    else if (p.aspect < MIN_EXTENT)
      out.push({
        path: `${base}.aspect`,
        message: `The aspect ratio a = ${show(p.aspect)} is too small: keep it at least ${MIN_EXTENT_TEXT}. ${DIVIDES_BY('a')}`,
      });
  }
  validateDepthPlanes(p.near, p.far, true, out, base);
}

/** n and f: n < f always; n > 0 for a perspective projection. */
function validateDepthPlanes(n: number, f: number, perspective: boolean, out: Problem[], base: string): void {
  const okN = checkNumber(`${base}.near`, 'n', n, out);
  const okF = checkNumber(`${base}.far`, 'f', f, out);
  if (okN && perspective && !(n > 0)) {
    out.push({
      path: `${base}.near`,
      message:
        `n must be greater than 0 (it is ${show(n)}): it is the distance from the eye to the near plane, and a ` +
        `perspective projection divides by the distance, so the near plane cannot be at or behind the eye.`,
    });
    return;
  }
  if (okN && okF && !(n < f)) {
    out.push({
      path: `${base}.far`,
      message: `n must be less than f (n = ${show(n)}, f = ${show(f)}): the near plane must lie in front of the far plane.`,
    });
  } else if (okN && okF) checkExtent('n', 'f', n, f, `${base}.far`, out);
}

/** Two planes of the view volume (l and r, say) at least MIN_EXTENT apart; equal ones are reported by the caller. */
function checkExtent(lo: string, hi: string, a: number, b: number, path: string, out: Problem[]): void {
  const size = Math.abs(b - a);
  if (size > 0 && size < MIN_EXTENT) {
    out.push({
      path,
      message:
        `${hi} − ${lo} = ${show(Number((b - a).toPrecision(3)))} is too small: keep ${lo} and ${hi} at least ` +
        `${MIN_EXTENT_TEXT} apart. ${DIVIDES_BY(`${hi} − ${lo}`)}`,
    });
  }
}

export function validateBounds(b: FrustumBounds, perspective: boolean, out: Problem[], base: string): void {
  const okL = checkNumber(`${base}.left`, 'l', b.left, out);
  const okR = checkNumber(`${base}.right`, 'r', b.right, out);
  const okB = checkNumber(`${base}.bottom`, 'b', b.bottom, out);
  const okT = checkNumber(`${base}.top`, 't', b.top, out);
  if (okL && okR && b.left === b.right) {
    out.push({
      path: `${base}.right`,
      message: `l and r must differ (both are ${show(b.left)}): the view volume would have no width.`,
    });
  } else if (okL && okR) checkExtent('l', 'r', b.left, b.right, `${base}.right`, out);
  if (okB && okT && b.bottom === b.top) {
    out.push({
      path: `${base}.top`,
      message: `b and t must differ (both are ${show(b.top)}): the view volume would have no height.`,
    });
  } else if (okB && okT) checkExtent('b', 't', b.bottom, b.top, `${base}.top`, out);
  validateDepthPlanes(b.near, b.far, perspective, out, base);
}

export function validateViewport(v: ViewportParams, out: Problem[], base = 'viewport'): void {
  checkNumber(`${base}.x`, 's_x', v.x, out);
  checkNumber(`${base}.y`, 's_y', v.y, out);
  for (const [key, label] of [
    ['width', 'w_s'],
    ['height', 'h_s'],
  ] as const) {
    const value = v[key];
    if (!checkNumber(`${base}.${key}`, label, value, out)) continue;
    if (!(value > 0))
      out.push({ path: `${base}.${key}`, message: `${label} must be greater than 0 pixels (it is ${show(value)}).` });
    else if (value > MAX_PIXELS)
      out.push({
        path: `${base}.${key}`,
        message: `${label} must be at most ${MAX_PIXELS} pixels (it is ${show(value)}).`,
      });
  }
  for (const [key, label] of [
    ['near', 'n_s'],
    ['far', 'f_s'],
  ] as const) {
    const value = v[key];
    if (checkNumber(`${base}.${key}`, label, value, out) && !(value >= 0 && value <= 1)) {
      out.push({
        path: `${base}.${key}`,
        message: `${label} must lie between 0 and 1 (it is ${show(value)}): the depth buffer holds values in [0, 1].`,
      });
    }
  }
}
