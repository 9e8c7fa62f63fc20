/**
 * The independent reference for the browser tests: the pipeline computed
 * from a state with gl-matrix and three.js, never with the app's own core.
 */
import { mat4, vec3, vec4 } from 'gl-matrix';
import { Matrix4, Object3D } from 'three';

const DEG = Math.PI / 180;

/** A modeling step as the document holds it (src/core/pipeline/modeling.ts), read here without the app's code. */
export type StepLike =
  | { kind: 'translate' | 'scale'; by: readonly number[]; on?: boolean }
  | { kind: 'rotate'; axis: 'x' | 'y' | 'z' | readonly number[]; deg: number; on?: boolean }
  | { kind: 'matrix'; rows: readonly (readonly number[])[]; on?: boolean };

export interface StateLike {
  modeling: { steps: readonly StepLike[] };
  viewing: { eye: number[]; target: number[]; up: number[]; matrix?: number[][] | null };
  projection: {
    kind: 'perspective' | 'orthographic' | 'frustum';
    matrix?: number[][] | null;
    perspective: { fovyDeg: number; aspect: number; near: number; far: number };
    orthographic: { left: number; right: number; bottom: number; top: number; near: number; far: number };
    frustum: { left: number; right: number; bottom: number; top: number; near: number; far: number };
  };
  depth: { range: 'NO' | 'ZO'; reversed: boolean };
  viewport: { x: number; y: number; width: number; height: number; near: number; far: number };
}

const f64 = () => new Float64Array(16);

type Sixteen = [
  number,
  number,
  number,
  number,
  number,
  number,
  number,
  number,
  number,
  number,
  number,
  number,
  number,
  number,
  number,
  number,
];
/** A matrix typed in rows, column-major (three.js's Matrix4.set takes rows). */
const typed = (r: number[][]) => new Matrix4().set(...(r.flat() as Sixteen)).elements;

const AXIS = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] } as const;
/**
 * M_object→world by gl-matrix, one call per step in written order, as code
 * calls them: mat4.translate(m, m, t) is m · T(t), and so on; a step that is off is skipped.
 */
export function glMatrixProduct(steps: readonly StepLike[]): Float64Array {
  const m = mat4.identity(f64()) as Float64Array;
  for (const s of steps) {
    if (s.on === false) continue;
    if (s.kind === 'translate') mat4.translate(m, m, s.by as vec3);
    else if (s.kind === 'scale') mat4.scale(m, m, s.by as vec3);
    else if (s.kind === 'rotate') {
      const a = typeof s.axis === 'string' ? AXIS[s.axis] : s.axis;
      mat4.rotate(m, m, s.deg * DEG, vec3.normalize(new Float64Array(3) as unknown as vec3, a as vec3));
    } else if (s.kind === 'matrix') mat4.multiply(m, m, typed(s.rows.map((r) => [...r])));
  }
  return m;
}

/** The four stage matrices, column-major, from gl-matrix and three.js; a stage's typed matrix as it is typed. */
export function referenceMatrices(s: StateLike) {
  const model = Array.from(glMatrixProduct(s.modeling.steps));
  const view = s.viewing.matrix
    ? typed(s.viewing.matrix)
    : mat4.lookAt(f64(), s.viewing.eye, s.viewing.target, s.viewing.up);
  const p = s.projection;
  let proj: Float64Array;
  const zo = s.depth.range === 'ZO';
  if (p.matrix) proj = Float64Array.from(typed(p.matrix));
  else if (p.kind === 'perspective') {
    const q = p.perspective;
    proj = (zo ? mat4.perspectiveZO : mat4.perspectiveNO)(
      f64(),
      q.fovyDeg * DEG,
      q.aspect,
      q.near,
      q.far,
    ) as Float64Array;
  } else if (p.kind === 'orthographic') {
    const b = p.orthographic;
    proj = (zo ? mat4.orthoZO : mat4.orthoNO)(f64(), b.left, b.right, b.bottom, b.top, b.near, b.far) as Float64Array;
  } else {
    const b = p.frustum;
    if (zo) throw new Error('no gl-matrix reference for a ZO frustum');
    proj = mat4.frustum(f64(), b.left, b.right, b.bottom, b.top, b.near, b.far) as Float64Array;
  }
  if (s.depth.reversed && !p.matrix) {
    // Reversed Z by hand: z' = w − z (ZO), z' = −z (NO).
    const flip = mat4.fromValues(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 0, 0, 0, zo ? 1 : 0, 1);
    proj = mat4.multiply(f64(), flip, proj) as Float64Array;
  }
  const v = s.viewport;
  // glViewport + glDepthRange, written out by hand (column-major).
  const [zs, zo0] = zo ? [v.far - v.near, v.near] : [(v.far - v.near) / 2, (v.far + v.near) / 2];
  const viewport = mat4.fromValues(
    v.width / 2,
    0,
    0,
    0,
    0,
    v.height / 2,
    0,
    0,
    0,
    0,
    zs,
    0,
    v.x + v.width / 2,
    v.y + v.height / 2,
    zo0,
    1,
  );
  return {
    model: Array.from(model),
    view: Array.from(view),
    projection: Array.from(proj),
    viewport: Array.from(viewport),
  };
}

/** Column-major to rows. */
export function rows(m: ArrayLike<number>): number[][] {
  return [0, 1, 2, 3].map((i) => [0, 1, 2, 3].map((j) => m[4 * j + i] as number));
}

/** Clip coordinates divided by w and put through the state's viewport (gl-matrix): the window x, y and depth. */
export function referenceWindowOf(s: StateLike, clip: readonly number[]): number[] {
  const w = clip[3]!;
  const ndc = new Float64Array([clip[0]! / w, clip[1]! / w, clip[2]! / w, 1]);
  return Array.from(
    vec4.transformMat4(new Float64Array(4), ndc as vec4, referenceMatrices(s).viewport) as Float64Array,
  ).slice(0, 3);
}

/** The trace of an object-space point, with gl-matrix. */
export function referenceTrace(s: StateLike, p: number[]) {
  const M = referenceMatrices(s);
  const apply = (m: number[], v: ArrayLike<number>) =>
    Array.from(vec4.transformMat4(new Float64Array(4), v as vec4, m) as Float64Array);
  const object = [p[0]!, p[1]!, p[2]!, 1];
  const world = apply(M.model, new Float64Array(object));
  const view = apply(M.view, new Float64Array(world));
  const clip = apply(M.projection, new Float64Array(view));
  const w = clip[3]!;
  if (!(w > 0)) return { object, world, view, clip, ndc: null, screen: null };
  const ndc = [clip[0]! / w, clip[1]! / w, clip[2]! / w];
  const screen = apply(M.viewport, new Float64Array([...ndc, 1])).slice(0, 3);
  return { object, world, view, clip, ndc, screen };
}

/**
 * The numbers a compute exercise asks for, by the reference: the space its prompt names ("its world coordinates",
 * "its view (eye) coordinates", …), read from the vertex's trace. x, y, z for world and view; x, y, z, w for clip.
 */
export function askedIn(prompt: string, t: ReturnType<typeof referenceTrace>): number[] {
  const space = /its (world|view \(eye\)|clip|NDC|window) coordinates/.exec(prompt)?.[1];
  if (!space) throw new Error(`no space in the prompt “${prompt}”`);
  const at = {
    world: t.world.slice(0, 3),
    'view (eye)': t.view.slice(0, 3),
    clip: t.clip,
    NDC: t.ndc,
    window: t.screen,
  }[space];
  if (!at) throw new Error(`vertex behind the eye: no ${space} coordinates`);
  return at;
}

/** A model file's vertex k as the page fits a file, by hand: centred on the file's bounds, its longest side 2. */
export function fittedByHand(positions: number[][], k: number): number[] {
  const lo = [0, 1, 2].map((a) => Math.min(...positions.map((p) => p[a]!)));
  const hi = [0, 1, 2].map((a) => Math.max(...positions.map((p) => p[a]!)));
  const scale = 2 / Math.max(...hi.map((h, a) => h - lo[a]!));
  return positions[k]!.map((v, a) => (v - (lo[a]! + hi[a]!) / 2) * scale);
}

/** t, the three angles and s of a modeling stage that is the five steps T · Rx · Ry · Rz · S (undefined where it is not). */
type V3 = [number, number, number];
export function trsOf(modeling: { steps: readonly StepLike[] }) {
  const s = modeling.steps as readonly { by?: number[]; deg?: number }[];
  return {
    translation: s[0]?.by as V3,
    rotationDeg: [s[1]?.deg, s[2]?.deg, s[3]?.deg] as V3,
    scale: s[4]?.by as V3,
  };
}

/** A point p through gl-matrix's product of the steps given: (S₁ · … · Sₖ) p, its x, y, z. */
export function pointThroughSteps(steps: readonly StepLike[], p: readonly number[]): number[] {
  return Array.from(
    vec4.transformMat4(
      new Float64Array(4) as unknown as vec4,
      [p[0]!, p[1]!, p[2]!, 1],
      glMatrixProduct(steps) as unknown as mat4,
    ),
  ).slice(0, 3);
}

/** A part as the document holds it (src/core/parts/parts.ts), read here without the app's code. */
export interface PartLike {
  name: string;
  model: string;
  parent: number | null;
  modeling: { steps: readonly StepLike[] };
}

/**
 * Each part's M_object→world from three.js's scene graph: one Object3D per
 * part, its `matrix` the gl-matrix product of its own steps, added to its
 * parent's; `updateMatrixWorld` gives matrixWorld = parent.matrixWorld · matrix.
 */
export function threeWorldOfParts(parts: readonly PartLike[]): number[][] {
  const root = new Object3D();
  const nodes = parts.map((p) => {
    const o = new Object3D();
    o.matrixAutoUpdate = false;
    o.matrix.fromArray(Array.from(glMatrixProduct(p.modeling.steps)));
    return o;
  });
  for (const [i, p] of parts.entries()) (p.parent === null ? root : nodes[p.parent]!).add(nodes[i]!);
  root.updateMatrixWorld(true);
  return nodes.map((o) => o.matrixWorld.toArray());
}
