/**
 * An OBJ file's vertices and faces as the file numbers them: vertex k (0-based)
 * is the file's k-th `v` line (OBJ counts from 1), so that a vertex number in
 * an exercise or the probe is the one in the student's file. three.js's
 * OBJLoader gives every corner apart and forgets which `v` it was; only the
 * positions and the faces are read here (no materials, normals or texture
 * coordinates: the views colour faces by their normals).
 */

export type ObjMesh = { positions: Float64Array; triangles: Uint32Array } | { problem: string };

/**
 * `v x y z [w]` lines, and `f a b c …` lines whose corners are `i`, `i/t`,
 * `i//n` or `i/t/n` (a negative i counts back from the last `v` so far);
 * a polygon is cut into a fan of triangles from its first corner.
 */
export function parseObjIndexed(text: string): ObjMesh {
  const positions: number[] = [];
  const triangles: number[] = [];
  let line = 0;
  for (const raw of text.split('\n')) {
    line++;
    const s = raw.trim();
    if (s.startsWith('v ') || s.startsWith('v\t')) {
      const p = s.slice(2).trim().split(/\s+/).slice(0, 3).map(Number);
      if (p.length < 3 || !p.every(Number.isFinite))
        return { problem: `line ${line}: a vertex needs three finite coordinates (“${s.slice(0, 40)}”)` };
      positions.push(p[0]!, p[1]!, p[2]!);
    } else if (s.startsWith('f ') || s.startsWith('f\t')) {
      const n = positions.length / 3;
      const corners: number[] = [];
      for (const token of s.slice(2).trim().split(/\s+/)) {
        const i = Number.parseInt(token.split('/')[0]!, 10);
        const k = i > 0 ? i - 1 : i < 0 ? n + i : NaN;
        if (!(k >= 0 && k < n))
          return {
            problem: `line ${line}: the face names vertex ${token.split('/')[0]}, and the file has ${n} so far`,
          };
        corners.push(k);
      }
      if (corners.length < 3) return { problem: `line ${line}: a face needs three corners or more` };
      for (let j = 1; j + 1 < corners.length; j++) triangles.push(corners[0]!, corners[j]!, corners[j + 1]!);
    }
  }
  return { positions: Float64Array.from(positions), triangles: Uint32Array.from(triangles) };
}
