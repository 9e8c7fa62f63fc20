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
  /** RGB in [0, 1] per triangle. */
  readonly triangleColors: Float32Array;
  /** Show each vertex's number next to it in the views. */
  readonly numbered: boolean;
}

export const MODEL_IDS = ['letter-f', 'cube'] as const;
export type ModelId = (typeof MODEL_IDS)[number];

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

type Box = readonly [number, number, number, number, number, number]; // x0, y0, z0, x1, y1, z1

/** Builds a model from axis-aligned boxes; shared corners become one vertex. */
function boxesModel(id: ModelId, title: string, boxes: readonly Box[], numbered: boolean): Model {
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
  return { id, title, vertices: Float64Array.from(verts), triangles: Uint32Array.from(tris), triangleColors: Float32Array.from(cols), numbered };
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

export function modelById(id: ModelId): Model {
  return id === 'cube' ? numberedCube() : letterF();
}

/** Vertex i as a 3-tuple. */
export function vertexOf(m: Model, i: number): [number, number, number] {
  return [m.vertices[3 * i]!, m.vertices[3 * i + 1]!, m.vertices[3 * i + 2]!];
}

export function vertexCount(m: Model): number {
  return m.vertices.length / 3;
}
