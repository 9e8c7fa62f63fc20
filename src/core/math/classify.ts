/**
 * What a matrix is, in the words a student meets: rigid, similarity, affine
 * (non-uniform scale), affine with shear, singular, projective; and whether
 * it is a reflection (det < 0: handedness flips, front faces become back faces).
 */
import { determinant, isAffine, toRows, type Mat4 } from './mat4';

export type MatrixKind = 'rigid' | 'similarity' | 'scaling' | 'shear' | 'singular' | 'projective';

export interface Classification {
  kind: MatrixKind;
  /** det < 0 */
  reflection: boolean;
  /** Determinant of the whole 4 × 4 matrix. */
  det: number;
  /** For affine matrices: whether the 3 × 3 part R is orthonormal (RᵀR = I). */
  orthonormal: boolean;
  /** One sentence for the UI. */
  summary: string;
}

const TOL = 1e-6;

/**
 * Classify by the 3 × 3 part A of an affine matrix: AᵀA = I rigid (rotation,
 * maybe a reflection); AᵀA = c² I a similarity (uniform scale); AᵀA diagonal
 * a scaling along the axes; otherwise a shear. det A = 0 is singular. A
 * bottom row other than (0 0 0 1) is projective.
 */
export function classify(m: Mat4): Classification {
  const r = toRows(m);
  const det = determinant(m);
  if (!isAffine(m)) {
    return {
      kind: 'projective',
      reflection: det < 0,
      det,
      orthonormal: false,
      summary: `Projective: its last row is not (0 0 0 1), so w changes and points must be divided by it. det = ${fmt(det)}.`,
    };
  }
  const a = (i: number, j: number) => r[i]![j]!;
  const g = (i: number, j: number) => a(0, i) * a(0, j) + a(1, i) * a(1, j) + a(2, i) * a(2, j); // (AᵀA)_ij
  const scale = Math.max(g(0, 0), g(1, 1), g(2, 2), 1e-300);
  const offDiagonal = Math.max(Math.abs(g(0, 1)), Math.abs(g(0, 2)), Math.abs(g(1, 2))) / scale;
  const d3 = det; // for an affine matrix det M = det A
  const reflection = d3 < 0;
  const refl = reflection ? ' It is a reflection (det < 0): handedness flips and front faces become back faces.' : '';
  const orthonormal = offDiagonal < TOL && [0, 1, 2].every((i) => Math.abs(g(i, i) - 1) < TOL);
  if (Math.abs(d3) < 1e-12 * Math.max(1, scale ** 1.5)) {
    return {
      kind: 'singular',
      reflection: false,
      det: d3,
      orthonormal: false,
      summary:
        'Singular (det = 0): it flattens space, so the model is squashed onto a plane, a line or a point; it has no inverse.',
    };
  }
  if (orthonormal)
    return {
      kind: 'rigid',
      reflection,
      det: d3,
      orthonormal,
      summary: `Rigid: a rotation and a translation, lengths and angles kept.${refl}`,
    };
  if (offDiagonal < TOL && Math.abs(g(0, 0) - g(1, 1)) < TOL * scale && Math.abs(g(0, 0) - g(2, 2)) < TOL * scale) {
    return {
      kind: 'similarity',
      reflection,
      det: d3,
      orthonormal,
      summary: `Similarity: rotation, translation and a uniform scale by ${fmt(Math.sqrt(g(0, 0)))}; angles kept.${refl}`,
    };
  }
  if (offDiagonal < TOL)
    return {
      kind: 'scaling',
      reflection,
      det: d3,
      orthonormal,
      summary: `Affine with a non-uniform scale: lengths change differently along the axes, right angles between the axes stay.${refl}`,
    };
  return {
    kind: 'shear',
    reflection,
    det: d3,
    orthonormal,
    summary: `Affine with shear: the axes are no longer at right angles; parallel lines stay parallel.${refl}`,
  };
}

function fmt(v: number): string {
  return String(Number(v.toPrecision(4))).replace('-', '−');
}
