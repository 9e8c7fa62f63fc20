/** What the student's vertex shader gave, held against what the matrices give. */

/**
 * Whether the shader's gl_Position is P · V · M · (p, 1) at every vertex
 * (xyz after xyz in `vertices`, x y z w per vertex in `clip`), within
 * `tolerance` relative to the largest clip coordinate: a shader written
 * another way that does the same (the regrouped product) is the matrices'
 * picture; any other is the shader's own.
 */
export function sameAsMatrices(
  clip: ArrayLike<number>,
  vertices: ArrayLike<number>,
  clipFromObject: ArrayLike<number>,
  tolerance = 1e-5,
): boolean {
  const m = clipFromObject;
  const n = vertices.length / 3;
  let scale = 0,
    worst = 0;
  for (let i = 0; i < n; i++) {
    const x = vertices[3 * i]!,
      y = vertices[3 * i + 1]!,
      z = vertices[3 * i + 2]!;
    for (let r = 0; r < 4; r++) {
      const want = m[r]! * x + m[4 + r]! * y + m[8 + r]! * z + m[12 + r]!;
      const got = clip[4 * i + r]!;
      if (!Number.isFinite(got)) return false;
      scale = Math.max(scale, Math.abs(want));
      worst = Math.max(worst, Math.abs(got - want));
    }
  }
  return worst <= tolerance * Math.max(scale, 1e-30);
}
