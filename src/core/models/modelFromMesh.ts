/**
 * A model from any triangle mesh (the teapot, a user's file): positions
 * centred on the middle of their bounds and scaled uniformly so that the
 * largest side of the bounds is 2 (the model fits [−1, 1]³, as the built-in
 * ones), each triangle coloured by its face normal (+x red, +y green, +z
 * blue, lighter for −). Pure; the loaders that read files are elsewhere.
 */
import { colorOfNormal, type Model, type ModelId } from './models';

export interface FittedModel {
  model: Model;
  /** The uniform factor applied (1 / half the largest side). */
  scale: number;
  /** The centre of the original bounds, which was moved to the origin. */
  center: [number, number, number];
  /** The original bounds, min and max. */
  bounds: { min: [number, number, number]; max: [number, number, number] };
}

export function modelFromTriangles(
  id: ModelId,
  title: string,
  positions: Float64Array,
  triangles: Uint32Array,
): FittedModel {
  const n = positions.length / 3;
  const min: [number, number, number] = [Infinity, Infinity, Infinity];
  const max: [number, number, number] = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < n; i++)
    for (let k = 0; k < 3; k++) {
      const v = positions[3 * i + k]!;
      if (v < min[k]!) min[k] = v;
      if (v > max[k]!) max[k] = v;
    }
  const center: [number, number, number] = [0, 1, 2].map((k) => (min[k]! + max[k]!) / 2) as [number, number, number];
  const side = Math.max(max[0] - min[0], max[1] - min[1], max[2] - min[2]);
  const scale = side > 0 ? 2 / side : 1;
  const vertices = new Float64Array(positions.length);
  for (let i = 0; i < n; i++)
    for (let k = 0; k < 3; k++) vertices[3 * i + k] = (positions[3 * i + k]! - center[k]!) * scale;
  const nt = triangles.length / 3;
  const triangleColors = new Float32Array(3 * nt);
  for (let t = 0; t < nt; t++) {
    const [a, b, c] = [0, 1, 2].map((j) => 3 * triangles[3 * t + j]!) as [number, number, number];
    const e1 = [vertices[b]! - vertices[a]!, vertices[b + 1]! - vertices[a + 1]!, vertices[b + 2]! - vertices[a + 2]!];
    const e2 = [vertices[c]! - vertices[a]!, vertices[c + 1]! - vertices[a + 1]!, vertices[c + 2]! - vertices[a + 2]!];
    const nx = e1[1]! * e2[2]! - e1[2]! * e2[1]!,
      ny = e1[2]! * e2[0]! - e1[0]! * e2[2]!,
      nz = e1[0]! * e2[1]! - e1[1]! * e2[0]!;
    triangleColors.set(colorOfNormal(nx, ny, nz), 3 * t);
  }
  return {
    model: { id, title, vertices, triangles, triangleColors, numbered: false },
    scale,
    center,
    bounds: { min, max },
  };
}

/**
 * The same triangles over one vertex per distinct position. STL lists every
 * triangle's corners on their own, and three.js's OBJ loader does too, so a
 * tetrahedron arrives with 12 vertices; merged, it has 4, as its glTF has.
 * Only positions equal to the last bit are merged (0 and −0 are equal):
 * found through a hash table over the coordinates' bits, one pass.
 */
export function mergeEqualPositions(
  positions: Float64Array,
  triangles: Uint32Array,
): { positions: Float64Array; triangles: Uint32Array } {
  const n = positions.length / 3;
  let size = 1;
  while (size < 2 * n) size <<= 1;
  const slots = new Int32Array(size).fill(-1);
  const word = new Float64Array(1),
    half = new Uint32Array(word.buffer);
  /** FNV-1a over the two 32-bit halves of a coordinate. */
  const mix = (h: number, c: number) => {
    word[0] = c;
    return Math.imul(Math.imul(h ^ half[0]!, 0x01000193) ^ half[1]!, 0x01000193);
  };
  const merged = new Float64Array(positions.length),
    newIndex = new Uint32Array(n);
  let m = 0;
  for (let i = 0; i < n; i++) {
    // (+ 0 makes −0 into 0, so that the two hash alike.)
    const x = positions[3 * i]! + 0,
      y = positions[3 * i + 1]! + 0,
      z = positions[3 * i + 2]! + 0;
    let h = mix(mix(mix(0x811c9dc5, x), y), z);
    h ^= h >>> 15;
    let slot = Math.imul(h, 0x2c1b3c6d) & (size - 1);
    for (;;) {
      const j = slots[slot]!;
      if (j < 0) {
        slots[slot] = m;
        merged[3 * m] = x;
        merged[3 * m + 1] = y;
        merged[3 * m + 2] = z;
        newIndex[i] = m++;
        break;
      }
      if (merged[3 * j] === x && merged[3 * j + 1] === y && merged[3 * j + 2] === z) {
        newIndex[i] = j;
        break;
      }
      slot = (slot + 1) & (size - 1);
    }
  }
  const remapped = new Uint32Array(triangles.length);
  for (let k = 0; k < triangles.length; k++) remapped[k] = newIndex[triangles[k]!]!;
  return { positions: merged.slice(0, 3 * m), triangles: remapped };
}
