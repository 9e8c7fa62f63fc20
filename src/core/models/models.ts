/**
 * The built-in models as plain data: unique vertices (what the probe selects),
 * triangles as index triples, and one colour per triangle that says which
 * way its face points in object space.
 */
export interface Model {
  readonly id: ModelId;
  readonly title: string;
  /** Unique vertex positions, xyz after xyz. */
  readonly vertices: Float64Array;
  /** Triangles, counter-clockwise seen from outside (front faces), three vertex indices each. */
  readonly triangles: Uint32Array;
  /** RGB in [0, 1] per triangle (flat faces). */
  readonly triangleColors: Float32Array;
  /** RGB in [0, 1] per vertex instead (smooth, and shared: large meshes), when present. */
  readonly vertexColors?: Float32Array;
  /** Texture coordinates per vertex (u, v): the checkerboard plane shows a checker texture through them. */
  readonly uvs?: Float32Array;
  /** Show each vertex's number next to it in the views. */
  readonly numbered: boolean;
  /** Vertex k is the file's k-th `v` line (an OBJ, numbered from 1 in the file): the probe shows both numbers. */
  readonly objNumbering?: boolean;
  /** Points only (no triangles): drawn as dots. */
  readonly points?: boolean;
}

/**
 * The built-in models, in the menu's order. `teapot` is made by the render layer (three.js's TeapotGeometry), and
 * the parts of the scenes of parts (`limb`, `wheel`, `car-body`) by core/parts/presets.ts; each is registered when loaded.
 */
export const BUILT_IN_MODELS = [
  'letter-f',
  'cube',
  'sphere',
  'plane',
  'points',
  'teapot',
  'mesh-1m',
  'limb',
  'wheel',
  'car-body',
] as const;
/** The models that come with the scenes of parts (core/parts/presets.ts, loaded when a scene asks for one). */
export const PART_MODELS: readonly ModelId[] = ['limb', 'wheel', 'car-body'];
/** Every model id: the built-ins, and `file`, the model last read from a file (registered by the page; never in a link). */
export const MODEL_IDS = [...BUILT_IN_MODELS, 'file'] as const;
export type ModelId = (typeof MODEL_IDS)[number];
export const MODEL_TITLES: Readonly<Record<ModelId, string>> = {
  'letter-f': 'Block letter F',
  cube: 'Cube with numbered vertices',
  sphere: 'Sphere',
  plane: 'Checkerboard plane (textured)',
  points: 'Grid of points',
  teapot: 'Utah teapot',
  'mesh-1m': 'Large mesh (1 million triangles)',
  limb: 'Limb (a box on its joint)',
  wheel: 'Wheel',
  'car-body': 'Car body',
  file: 'Your model (from a file)',
};

/**
 * Face colours by the outward normal in object space: +x red, +y green, +z
 * blue, and lighter tints of the same for −x, −y, −z.
 */
export const FACE_COLORS: Readonly<Record<string, readonly [number, number, number]>> = {
  '+x': [0.85, 0.2, 0.2],
  '-x': [0.98, 0.65, 0.6],
  '+y': [0.2, 0.65, 0.25],
  '-y': [0.65, 0.9, 0.6],
  '+z': [0.2, 0.35, 0.9],
  '-z': [0.62, 0.72, 1.0],
};

export type Box = readonly [number, number, number, number, number, number]; // x0, y0, z0, x1, y1, z1

/** Builds a model from axis-aligned boxes; shared corners become one vertex. */
export function boxesModel(id: ModelId, title: string, boxes: readonly Box[], numbered: boolean): Model {
  const verts: number[] = [];
  const index = new Map<string, number>();
  const vertex = (x: number, y: number, z: number): number => {
    const key = `${x},${y},${z}`;
    let i = index.get(key);
    if (i === undefined) {
      i = verts.length / 3;
      verts.push(x, y, z);
      index.set(key, i);
    }
    return i;
  };
  const tris: number[] = [];
  const cols: number[] = [];
  for (const [x0, y0, z0, x1, y1, z1] of boxes) {
    // Corner k: bit 0 → x1, bit 1 → y1, bit 2 → z1.
    const c = [0, 1, 2, 3, 4, 5, 6, 7].map((k) => vertex(k & 1 ? x1 : x0, k & 2 ? y1 : y0, k & 4 ? z1 : z0));
    const quad = (a: number, b: number, cc: number, d: number, face: string) => {
      // a → b → cc → d counter-clockwise seen from outside.
      const col = FACE_COLORS[face]!;
      tris.push(c[a]!, c[b]!, c[cc]!, c[a]!, c[cc]!, c[d]!);
      cols.push(...col, ...col);
    };
    quad(1, 3, 7, 5, '+x');
    quad(0, 4, 6, 2, '-x');
    quad(2, 6, 7, 3, '+y');
    quad(0, 1, 5, 4, '-y');
    quad(4, 5, 7, 6, '+z');
    quad(0, 2, 3, 1, '-z');
  }
  return {
    id,
    title,
    vertices: Float64Array.from(verts),
    triangles: Uint32Array.from(tris),
    triangleColors: Float32Array.from(cols),
    numbered,
  };
}

/**
 * The default model: a block letter F with a foot pointing along +z. No
 * mirror maps it onto itself — flip x and the arms point left, flip y and
 * they hang low, flip z and the foot points back — so its orientation is
 * never in doubt. Its bounding box is centred on the origin.
 */
export function letterF(): Model {
  return boxesModel(
    'letter-f',
    'Block letter F',
    [
      [-0.6, -1, -0.5, -0.2, 1, -0.1], // stem
      [-0.2, 0.6, -0.5, 0.6, 1, -0.1], // top arm
      [-0.2, -0.1, -0.5, 0.3, 0.3, -0.1], // middle arm
      [-0.6, -1, -0.1, -0.2, -0.6, 0.5], // foot, towards +z
    ],
    false,
  );
}

/** The cube [−1, 1]³ with numbered vertices: vertex k has x = ±1 by bit 0, y by bit 1, z by bit 2. */
export function numberedCube(): Model {
  return boxesModel('cube', 'Cube with numbered vertices', [[-1, -1, -1, 1, 1, 1]], true);
}

/** FACE_COLORS of the axis a normal points along most. */
export function colorOfNormal(x: number, y: number, z: number): readonly [number, number, number] {
  const ax = Math.abs(x),
    ay = Math.abs(y),
    az = Math.abs(z);
  const key = ax >= ay && ax >= az ? (x >= 0 ? '+x' : '-x') : ay >= az ? (y >= 0 ? '+y' : '-y') : z >= 0 ? '+z' : '-z';
  return FACE_COLORS[key]!;
}

/**
 * A UV sphere of radius 1: `rings` bands from the north pole (+y) to the
 * south, `segments` around; vertex (r, s) at polar angle πr/rings and
 * azimuth 2πs/segments (the seam's vertices are shared). Triangles
 * counter-clockwise seen from outside; colours from `color(x, y, z)` per
 * triangle, or per vertex for `smooth`.
 */
export function uvSphere(id: ModelId, title: string, rings: number, segments: number, smooth: boolean): Model {
  const nv = 2 + (rings - 1) * segments;
  const vertices = new Float64Array(3 * nv);
  vertices.set([0, 1, 0], 0);
  for (let r = 1; r < rings; r++) {
    const th = (Math.PI * r) / rings;
    for (let k = 0; k < segments; k++) {
      const ph = (2 * Math.PI * k) / segments;
      const i = 3 * (1 + (r - 1) * segments + k);
      vertices[i] = Math.sin(th) * Math.sin(ph);
      vertices[i + 1] = Math.cos(th);
      vertices[i + 2] = Math.sin(th) * Math.cos(ph);
    }
  }
  vertices.set([0, -1, 0], 3 * (nv - 1));
  const at = (r: number, k: number) => (r === 0 ? 0 : r === rings ? nv - 1 : 1 + (r - 1) * segments + (k % segments));
  const nt = 2 * segments * (rings - 1);
  const triangles = new Uint32Array(3 * nt);
  let t = 0;
  const put = (a: number, b: number, c: number) => {
    triangles[t++] = a;
    triangles[t++] = b;
    triangles[t++] = c;
  };
  for (let r = 0; r < rings; r++) {
    for (let k = 0; k < segments; k++) {
      const a = at(r, k),
        b = at(r + 1, k),
        c = at(r + 1, k + 1),
        d = at(r, k + 1);
      // Seen from outside, going down (b) then around (+φ, c) is counter-clockwise.
      if (r > 0) put(a, b, d);
      if (r < rings - 1) put(d, b, c);
    }
  }
  const triangleColors = new Float32Array(3 * nt);
  if (!smooth) {
    for (let i = 0; i < nt; i++) {
      const [p, q, w] = [0, 1, 2].map((j) => 3 * triangles[3 * i + j]!);
      triangleColors.set(
        colorOfNormal(
          vertices[p!]! + vertices[q!]! + vertices[w!]!,
          vertices[p! + 1]! + vertices[q! + 1]! + vertices[w! + 1]!,
          vertices[p! + 2]! + vertices[q! + 2]! + vertices[w! + 2]!,
        ),
        3 * i,
      );
    }
  }
  let vertexColors: Float32Array | undefined;
  if (smooth) {
    vertexColors = new Float32Array(3 * nv);
    for (let i = 0; i < 3 * nv; i++) vertexColors[i] = 0.5 + 0.45 * vertices[i]!;
  }
  return { id, title, vertices, triangles, triangleColors, vertexColors, numbered: false };
}

/** A sphere of radius 1, 16 rings by 24 segments, its faces coloured by the way they point. */
export const sphere = (): Model => uvSphere('sphere', MODEL_TITLES.sphere, 16, 24, false);

/**
 * One million triangles (1,000,122 on 500,063 vertices: a UV sphere of 590
 * rings by 849 segments), coloured smoothly by position: for the performance of large models.
 */
export const largeMesh = (): Model => uvSphere('mesh-1m', MODEL_TITLES['mesh-1m'], 590, 849, true);

/**
 * A square of side 4 on the plane y = −1 (a floor under the origin), facing
 * up, with texture coordinates (0, 0) to (1, 1) for the checker texture:
 * 2 × 2 quads, so its 9 vertices can be probed.
 */
export function checkerPlane(): Model {
  const n = 2;
  const vertices = new Float64Array(3 * (n + 1) * (n + 1));
  const uvs = new Float32Array(2 * (n + 1) * (n + 1));
  for (let i = 0; i <= n; i++)
    for (let j = 0; j <= n; j++) {
      const k = i * (n + 1) + j;
      vertices.set([-2 + (4 * j) / n, -1, 2 - (4 * i) / n], 3 * k);
      uvs.set([j / n, i / n], 2 * k);
    }
  const tris: number[] = [];
  for (let i = 0; i < n; i++)
    for (let j = 0; j < n; j++) {
      const a = i * (n + 1) + j,
        b = a + 1,
        c = a + n + 1,
        d = c + 1;
      // Seen from above (+y): a (front left), b (front right), d (back right), c (back left) is counter-clockwise.
      tris.push(a, b, d, a, d, c);
    }
  const triangleColors = new Float32Array(tris.length).fill(1);
  return {
    id: 'plane',
    title: MODEL_TITLES.plane,
    vertices,
    triangles: Uint32Array.from(tris),
    triangleColors,
    uvs,
    numbered: false,
  };
}

/** A 5 × 5 × 5 grid of points in [−1, 1]³, numbered in x, then y, then z. */
export function pointGrid(): Model {
  const vertices = new Float64Array(3 * 125);
  let k = 0;
  for (let z = 0; z < 5; z++)
    for (let y = 0; y < 5; y++) for (let x = 0; x < 5; x++) vertices.set([-1 + x / 2, -1 + y / 2, -1 + z / 2], 3 * k++);
  return {
    id: 'points',
    title: MODEL_TITLES.points,
    vertices,
    triangles: new Uint32Array(0),
    triangleColors: new Float32Array(0),
    numbered: false,
    points: true,
  };
}

const MAKERS: Partial<Record<ModelId, () => Model>> = {
  'letter-f': letterF,
  cube: numberedCube,
  sphere,
  plane: checkerPlane,
  points: pointGrid,
  'mesh-1m': largeMesh,
};
const made = new Map<ModelId, Model>();

/** Add a model made elsewhere (the teapot, by the render layer). */
export function registerModel(m: Model): void {
  made.set(m.id, m);
}

/** Whether a model can be had now (the teapot only once it has loaded). */
export const modelReady = (id: ModelId): boolean => made.has(id) || MAKERS[id] !== undefined;

/** The model of an id, made once and kept (the same object every time: the views rebuild their geometry only when it changes). */
export function modelById(id: ModelId): Model {
  let m = made.get(id);
  if (!m) {
    const make = MAKERS[id];
    if (!make) throw new Error(`the ${MODEL_TITLES[id]} has not loaded yet`);
    m = make();
    made.set(id, m);
  }
  return m;
}

const boundsOf = new WeakMap<Model, { min: [number, number, number]; max: [number, number, number] }>();

/** The model's bounding box in object space (computed once per model). */
export function modelBounds(m: Model): { min: [number, number, number]; max: [number, number, number] } {
  let b = boundsOf.get(m);
  if (!b) {
    const min: [number, number, number] = [Infinity, Infinity, Infinity],
      max: [number, number, number] = [-Infinity, -Infinity, -Infinity];
    const v = m.vertices;
    for (let i = 0; i < v.length; i += 3)
      for (let k = 0; k < 3; k++) {
        if (v[i + k]! < min[k]!) min[k] = v[i + k]!;
        if (v[i + k]! > max[k]!) max[k] = v[i + k]!;
      }
    b = { min, max };
    boundsOf.set(m, b);
  }
  return b;
}

/** The 8 corners of the model's bounding box (bit 0 → x, bit 1 → y, bit 2 → z). */
export function boundsCorners(m: Model): [number, number, number][] {
  const { min, max } = modelBounds(m);
  return [0, 1, 2, 3, 4, 5, 6, 7].map((k) => [
    k & 1 ? max[0] : min[0],
    k & 2 ? max[1] : min[1],
    k & 4 ? max[2] : min[2],
  ]);
}

/** Vertex i as a 3-tuple. */
export function vertexOf(m: Model, i: number): [number, number, number] {
  return [m.vertices[3 * i]!, m.vertices[3 * i + 1]!, m.vertices[3 * i + 2]!];
}

export function vertexCount(m: Model): number {
  return m.vertices.length / 3;
}
