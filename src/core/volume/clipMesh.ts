/**
 * A whole model clipped in clip space, as the GPU would: every triangle
 * taken to clip coordinates and cut by `clipPolygon`, the kept polygons
 * fanned back into triangles, and the new vertices that clipping made.
 * Done on the CPU when the pipeline changes, for the clipping views of
 * models small enough to clip within the frame's budget (CPU_CLIP_LIMIT);
 * larger ones are clipped by the GPU alone.
 *
 * Each vertex gets an outcode (one bit per plane it is outside of), so that
 * a triangle wholly inside (codes a | b | c = 0) is kept as it is and one
 * wholly outside a plane (a & b & c ≠ 0) is dropped, with no polygon made:
 * only the triangles that cross a plane go through `clipPolygon`. That is
 * the same answer, several times faster.
 */
import { MIN_W, clipPlanes, clipPolygon } from './clipping';
import type { Mat4, Vec4 } from '../math/mat4';
import type { Model } from '../models/models';
import type { DepthRange } from '../pipeline/projection';

export interface ClippedMesh {
  /** Kept triangles in NDC (divided after clipping), xyz per corner. */
  ndc: Float32Array;
  /** One RGB colour per corner: the triangle's, or the model's vertex colours blended. */
  colors: Float32Array;
  /** Texture coordinates per corner (u, v), blended like the colours, when the model has them. */
  uvs?: Float32Array;
  /** New vertices made by clipping, clip coordinates xyzw each. */
  made: number[][];
  /** Vertices of the model with w ≤ 0: behind the eye. */
  behindEye: number;
  /** Triangles cut by a plane, and triangles dropped whole. */
  cut: number;
  dropped: number;
}

/**
 * Models up to this many triangles are clipped on the CPU for the views:
 * about 10 ms on the slowest machine we measure on (2 cores, software GL),
 * within a frame's 50 ms budget beside the rest of the frame.
 */
export const CPU_CLIP_LIMIT = 20000;

/** A growable Float32Array. */
class Floats {
  data: Float32Array;
  length = 0;
  constructor(capacity: number) {
    // Stryker disable next-line MethodExpression: the capacity is a first guess; push grows the array to fit.
    this.data = new Float32Array(Math.max(16, capacity));
  }
  push(a: number, b: number, c?: number): void {
    // Stryker disable next-line EqualityOperator: growing one push early keeps the same values.
    if (this.length + 3 > this.data.length) {
      const next = new Float32Array(this.data.length * 2);
      next.set(this.data);
      this.data = next;
    }
    this.data[this.length++] = a;
    this.data[this.length++] = b;
    if (c !== undefined) this.data[this.length++] = c;
  }
  done(): Float32Array {
    return this.data.slice(0, this.length);
  }
}

/** The model's vertices in clip coordinates, x y z w each: clipFromObject · (p, 1). */
export function clipCoordinates(model: Model, clipFromObject: Mat4): Float64Array {
  const v = model.vertices,
    m = clipFromObject;
  const n = v.length / 3;
  const clip = new Float64Array(4 * n);
  // Stryker disable next-line EqualityOperator: a typed array ignores a write past its end.
  for (let i = 0; i < n; i++) {
    const x = v[3 * i]!,
      y = v[3 * i + 1]!,
      z = v[3 * i + 2]!;
    clip[4 * i] = m[0]! * x + m[4]! * y + m[8]! * z + m[12]!;
    clip[4 * i + 1] = m[1]! * x + m[5]! * y + m[9]! * z + m[13]!;
    clip[4 * i + 2] = m[2]! * x + m[6]! * y + m[10]! * z + m[14]!;
    clip[4 * i + 3] = m[3]! * x + m[7]! * y + m[11]! * z + m[15]!;
  }
  return clip;
}

export function clipMesh(model: Model, clipFromObject: Mat4, range: DepthRange): ClippedMesh {
  return clipMeshAt(model, clipCoordinates(model, clipFromObject), range);
}

/**
 * The model clipped, its vertices at the given clip coordinates (x y z w per
 * vertex: P V M p, or what the student's vertex shader wrote to gl_Position).
 */
export function clipMeshAt(model: Model, clip: ArrayLike<number>, range: DepthRange): ClippedMesh {
  const n = model.vertices.length / 3;
  // The planes as rows of coefficients a (inside where a · c − offset ≥ 0), for the loop below.
  const planes = clipPlanes(range);
  const A = Float64Array.from(planes.flatMap((p) => p.a));
  const offset = Float64Array.from(planes.map((p) => (p.id === 'w>0' ? MIN_W : 0)));
  const code = new Uint8Array(n);
  let behindEye = 0;
  for (let i = 0; i < n; i++) {
    const cx = clip[4 * i]!,
      cy = clip[4 * i + 1]!,
      cz = clip[4 * i + 2]!,
      cw = clip[4 * i + 3]!;
    if (!(cw > 0)) behindEye++;
    let bits = 0;
    for (let k = 0; k < offset.length; k++) {
      // Stryker disable next-line ArithmeticOperator: −y for +y only swaps the bottom and top bits (only they have a y
      // term, ±1), and the quick paths ask whether any bit is set, or one bit in all three corners: the same answers.
      if (!(A[4 * k]! * cx + A[4 * k + 1]! * cy + A[4 * k + 2]! * cz + A[4 * k + 3]! * cw - offset[k]! >= 0))
        bits |= 1 << k;
    }
    code[i] = bits;
  }
  const tris = model.triangles;
  const triangles = tris.length / 3;
  // Stryker disable next-line ArithmeticOperator: first guesses of the sizes (Floats grows).
  const ndc = new Floats(9 * triangles),
    // Stryker disable next-line ArithmeticOperator: as above.
    colors = new Floats(9 * triangles);
  // Stryker disable next-line ArithmeticOperator: as above.
  const uvs = model.uvs ? new Floats(6 * triangles) : null;
  const made: number[][] = [];
  let cut = 0,
    dropped = 0;
  const at = (i: number): Vec4 => [clip[4 * i]!, clip[4 * i + 1]!, clip[4 * i + 2]!, clip[4 * i + 3]!];
  /** One corner: its clip position divided, and its attributes blended from the triangle's vertices a, b, c. */
  const corner = (
    t: number,
    q: ArrayLike<number>,
    a: number,
    b: number,
    c: number,
    wa: number,
    wb: number,
    wc: number,
  ) => {
    ndc.push(q[0]! / q[3]!, q[1]! / q[3]!, q[2]! / q[3]!);
    const vc = model.vertexColors;
    if (vc)
      colors.push(
        wa * vc[3 * a]! + wb * vc[3 * b]! + wc * vc[3 * c]!,
        wa * vc[3 * a + 1]! + wb * vc[3 * b + 1]! + wc * vc[3 * c + 1]!,
        wa * vc[3 * a + 2]! + wb * vc[3 * b + 2]! + wc * vc[3 * c + 2]!,
      );
    else colors.push(model.triangleColors[3 * t]!, model.triangleColors[3 * t + 1]!, model.triangleColors[3 * t + 2]!);
    const uv = model.uvs;
    // Stryker disable next-line LogicalOperator: uvs is made exactly when the model has uv, so both are set or neither.
    if (uvs && uv)
      uvs.push(
        wa * uv[2 * a]! + wb * uv[2 * b]! + wc * uv[2 * c]!,
        wa * uv[2 * a + 1]! + wb * uv[2 * b + 1]! + wc * uv[2 * c + 1]!,
      );
  };
  for (let t = 0; t < triangles; t++) {
    const a = tris[3 * t]!,
      b = tris[3 * t + 1]!,
      c = tris[3 * t + 2]!;
    // The two quick paths give what clipPolygon gives, only sooner: a triangle outside one plane comes out of it empty,
    // and one inside them all comes out whole, with the weights of its own corners.
    // Stryker disable next-line ConditionalExpression,BlockStatement: the quick path (see above).
    if ((code[a]! & code[b]! & code[c]!) !== 0) {
      dropped++;
      continue;
    }
    // Stryker disable next-line ConditionalExpression,BlockStatement: the quick path (see above).
    if ((code[a]! | code[b]! | code[c]!) === 0) {
      corner(t, at(a), a, b, c, 1, 0, 0);
      corner(t, at(b), a, b, c, 0, 1, 0);
      corner(t, at(c), a, b, c, 0, 0, 1);
      continue;
    }
    const poly = clipPolygon([at(a), at(b), at(c)], range);
    if (poly.length === 0) {
      dropped++;
      continue;
    }
    // A triangle here has a corner outside a plane, which the polygon loses: kept at all, it has a corner made where
    // an edge crosses that plane. So every polygon that comes this far and is not empty is cut.
    // Stryker disable next-line ConditionalExpression: as above.
    if (poly.some((p) => p.source === null)) cut++;
    for (const p of poly) if (p.source === null) made.push([...p.clip]);
    for (let k = 1; k + 1 < poly.length; k++) {
      for (const p of [poly[0]!, poly[k]!, poly[k + 1]!])
        corner(t, p.clip, a, b, c, p.weights[0]!, p.weights[1]!, p.weights[2]!);
    }
  }
  return { ndc: ndc.done(), colors: colors.done(), ...(uvs ? { uvs: uvs.done() } : {}), made, behindEye, cut, dropped };
}
