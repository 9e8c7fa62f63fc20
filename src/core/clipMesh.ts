/**
 * A whole model clipped in clip space, as the GPU would: every triangle
 * taken to clip coordinates and cut by `clipPolygon`, the kept polygons
 * fanned back into triangles, and the new vertices that clipping made.
 * Done on the CPU when the pipeline changes, for the clipping views of
 * small models; large models are clipped by the GPU alone.
 */
import { clipPolygon } from './clipping';
import { transform, type Mat4 } from './mat4';
import type { Model } from './models';
import type { DepthRange } from './projection';

export interface ClippedMesh {
  /** Kept triangles in NDC (divided after clipping), xyz per corner. */
  ndc: Float32Array;
  /** One RGB colour per corner, the colour of the triangle it came from. */
  colors: Float32Array;
  /** New vertices made by clipping, clip coordinates xyzw each. */
  made: number[][];
  /** Vertices of the model with w ≤ 0: behind the eye. */
  behindEye: number;
  /** Triangles cut by a plane, and triangles dropped whole. */
  cut: number;
  dropped: number;
}

/** Models up to this many triangles are clipped on the CPU for the views. */
export const CPU_CLIP_LIMIT = 20000;

export function clipMesh(model: Model, clipFromObject: Mat4, range: DepthRange): ClippedMesh {
  const v = model.vertices;
  const n = v.length / 3;
  const clip: [number, number, number, number][] = [];
  let behindEye = 0;
  for (let i = 0; i < n; i++) {
    const c = transform(clipFromObject, [v[3 * i]!, v[3 * i + 1]!, v[3 * i + 2]!, 1]);
    if (!(c[3] > 0)) behindEye++;
    clip.push(c);
  }
  const ndc: number[] = [], colors: number[] = [], made: number[][] = [];
  let cut = 0, dropped = 0;
  const tris = model.triangles;
  for (let t = 0; t < tris.length / 3; t++) {
    const poly = clipPolygon([clip[tris[3 * t]!]!, clip[tris[3 * t + 1]!]!, clip[tris[3 * t + 2]!]!], range);
    if (poly.length === 0) {
      dropped++;
      continue;
    }
    const isCut = poly.some((p) => p.source === null);
    if (isCut) cut++;
    for (const p of poly) if (p.source === null) made.push([...p.clip]);
    const col = model.triangleColors.subarray(3 * t, 3 * t + 3);
    const div = poly.map((p) => [p.clip[0] / p.clip[3], p.clip[1] / p.clip[3], p.clip[2] / p.clip[3]]);
    for (let k = 1; k + 1 < div.length; k++) {
      for (const q of [div[0]!, div[k]!, div[k + 1]!]) {
        ndc.push(q[0]!, q[1]!, q[2]!);
        colors.push(col[0]!, col[1]!, col[2]!);
      }
    }
  }
  return { ndc: Float32Array.from(ndc), colors: Float32Array.from(colors), made, behindEye, cut, dropped };
}
