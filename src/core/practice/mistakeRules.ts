/**
 * The mistakes a student makes on the way from a vertex to its pixel, each
 * as a rule: the pipeline's steps (`Chain`) with one of them done wrong, or
 * null where the mistake cannot be made in a scene. Running them on an
 * exercise and naming the one an answer matches is src/core/practice/mistakes.ts.
 */
import { fromRows, identity, multiply, toRows, type Mat4, type Row4, type Rows } from '../math/mat4';
import { chainOf } from '../parts/tree';
import type { Pipeline, PipelineParams } from '../pipeline/pipeline';
import { STAGE_INFO, type Stage } from '../pipeline/spaces';
import { isOn, worldFromObjectSteps } from '../pipeline/modeling';

export const MISTAKE_IDS = [
  'transposed',
  'reversed-order',
  'no-translation',
  'handout-misprint',
  'full-angle',
  'no-division',
  'divided-by-z',
  'y-down',
  'no-viewport-offset',
  'ndc-depth',
  'camera-matrix',
  'other-depth-range',
  'y-flip',
  'looking-down-plus-z',
  'left-right-swapped',
  'aspect-multiplied',
  'no-projection',
  'object-as-view',
  'steps-left-to-right',
  'parent-left-out',
  'stack-reversed',
] as const;
export type MistakeId = (typeof MISTAKE_IDS)[number];

/** A mistake as a student is told it: what it is called (short, for the class's bars) and where it happens. */
export interface Mistake {
  id: MistakeId;
  /** A few words: "division by w missing". */
  name: string;
  /** The stage where it happens (the card to look at). */
  stage: Stage;
}

/** The steps a student runs: the stage matrices, the point's w, the order of the product, the division, the window's reading. */
export interface Chain {
  worldFromObject: Mat4;
  viewFromWorld: Mat4;
  clipFromView: Mat4;
  screenFromNdc: Mat4;
  pointW: 0 | 1;
  /** M·V·P·p (and M·V·p for view space) instead of P·V·M·p. */
  reversed: boolean;
  divideBy: 'w' | 'z' | 'nothing';
  /** The window's y mirrored about the viewport's centre; s_x and s_y left out; z_ndc given as the depth. */
  yMirrored: boolean;
  noOffset: boolean;
  ndcDepth: boolean;
}

/** Each stage's matrix among the steps. */
export const MATRIX_OF = {
  modeling: 'worldFromObject',
  viewing: 'viewFromWorld',
  projection: 'clipFromView',
  viewport: 'screenFromNdc',
} as const;

const transpose = (m: Mat4): Mat4 => {
  const r = toRows(m);
  return fromRows(r.map((_, i) => r.map((row) => row[i]!)));
};
/** The matrix with its rows changed: `f(rows)` returns the new rows. */
const withRows = (m: Mat4, f: (r: Rows) => void): Mat4 => {
  const r = toRows(m);
  f(r);
  return fromRows(r);
};

/** One mistake's steps: `chain(right)` gives them, or null where the mistake cannot be made in this scene. */
export interface Rule extends Mistake {
  chain(c: Chain, pl: Pipeline, params: PipelineParams): Chain | null;
  /** A mistake made in M_projection: what was done to the matrix, as the which-matrix exercise says it. */
  matrixWhy?: (pl: Pipeline, params: PipelineParams) => string;
}

/** The handout's sign of a perspective scene (typed matrices and frusta have no θ_fovy nor a). */
const isPerspective = (params: PipelineParams) =>
  params.projection.kind === 'perspective' && params.projection.matrix === null;

export const RULES: readonly Rule[] = [
  ...(['modeling', 'viewing', 'projection', 'viewport'] as const).map(
    (stage): Rule => ({
      id: 'transposed',
      name: `${STAGE_INFO[stage].symbol} transposed`,
      stage,
      chain: (c) => ({ ...c, [MATRIX_OF[stage]]: transpose(c[MATRIX_OF[stage]]) }),
      ...(stage === 'projection'
        ? { matrixWhy: () => 'the matrix written column for row (its memory order read as rows)' }
        : {}),
    }),
  ),
  {
    id: 'reversed-order',
    name: 'the product in reverse order',
    stage: 'projection',
    chain: (c) => ({ ...c, reversed: true }),
  },
  { id: 'no-translation', name: 'the point taken with w = 0', stage: 'modeling', chain: (c) => ({ ...c, pointW: 0 }) },
  {
    id: 'handout-misprint',
    name: 'the handout’s misprinted matrix',
    stage: 'projection',
    // Erratum 1: a at (2, 2) where d belongs (d = (2, 2) of the right matrix, up to its sign); erratum 2: 2n/(r − l) at
    // (1, 1), n times 2/(r − l).
    chain: (c, _pl, params) => {
      const q = params.projection;
      if (q.matrix !== null) return null;
      if (q.kind === 'perspective') {
        const d = 1 / Math.tan((q.perspective.fovyDeg * Math.PI) / 360);
        return {
          ...c,
          clipFromView: withRows(c.clipFromView, (r) => (r[1]![1] = (r[1]![1]! * q.perspective.aspect) / d)),
        };
      }
      if (q.kind === 'orthographic')
        return { ...c, clipFromView: withRows(c.clipFromView, (r) => (r[0]![0] = r[0]![0]! * q.orthographic.near)) };
      return null;
    },
    matrixWhy: (_pl, params) =>
      params.projection.kind === 'perspective'
        ? 'the handout’s erratum 1: the aspect a where d belongs, in row 2'
        : 'the handout’s erratum 2: a box has no n in its scale, 2/(r − l)',
  },
  {
    id: 'full-angle',
    name: 'tan θ_fovy for tan(θ_fovy/2)',
    stage: 'projection',
    chain: (c, _pl, params) => {
      if (!isPerspective(params)) return null;
      const half = (params.projection.perspective.fovyDeg * Math.PI) / 360;
      const k = Math.tan(half) / Math.tan(2 * half);
      return {
        ...c,
        clipFromView: withRows(c.clipFromView, (r) => {
          r[0]![0] = r[0]![0]! * k;
          r[1]![1] = r[1]![1]! * k;
        }),
      };
    },
    matrixWhy: () => 'the handout’s erratum 5: d = 1/tan θ instead of 1/tan(θ/2), so the view is twice as wide',
  },
  {
    id: 'camera-matrix',
    name: 'the camera’s placement for world → view',
    stage: 'viewing',
    chain: (c, pl) => ({ ...c, viewFromWorld: pl.worldFromView }),
  },
  {
    id: 'other-depth-range',
    name: 'the other depth range',
    stage: 'projection',
    // Row 3 of the matrix for the other z_ndc range: z' = 2z − w ([0, 1] read as [−1, 1]) or (z + w)/2.
    chain: (c, pl) => ({
      ...c,
      clipFromView: withRows(
        c.clipFromView,
        (r) =>
          (r[2] = r[2]!.map((z, j) => (pl.depth.range === 'ZO' ? 2 * z - r[3]![j]! : (z + r[3]![j]!) / 2)) as Row4),
      ),
    }),
    matrixWhy: (pl) =>
      pl.depth.range === 'ZO'
        ? 'OpenGL’s z_ndc ∈ [−1, 1] where this API wants [0, 1]'
        : 'z_ndc ∈ [0, 1] where OpenGL wants [−1, 1]',
  },
  {
    id: 'looking-down-plus-z',
    name: 'the eye looking down +z',
    stage: 'projection',
    // The wrong handedness: every z_view negated, column 3 of the matrix.
    chain: (c) => ({
      ...c,
      clipFromView: withRows(c.clipFromView, (r) =>
        r.forEach((row) => {
          row[2] = -row[2]!;
        }),
      ),
    }),
    matrixWhy: () => 'the wrong handedness: the eye looks down +z, so what is in front of it is behind',
  },
  {
    id: 'y-flip',
    name: 'NDC y the other way',
    stage: 'projection',
    chain: (c) => ({ ...c, clipFromView: withRows(c.clipFromView, (r) => (r[1] = r[1]!.map((v) => -v) as Row4)) }),
    matrixWhy: (pl) =>
      pl.depth.ndcYDown
        ? 'Vulkan’s y flip left out: the picture comes out upside down'
        : 'a y flip where this API has none: the picture comes out upside down',
  },
  {
    id: 'left-right-swapped',
    name: 'l and r swapped',
    stage: 'projection',
    // r − l changes sign and r + l does not: every entry of row 1 changes sign, x_clip mirrored.
    chain: (c, _pl, params) =>
      params.projection.kind === 'perspective' || params.projection.matrix !== null
        ? null
        : { ...c, clipFromView: withRows(c.clipFromView, (r) => (r[0] = r[0]!.map((v) => -v) as Row4)) },
    matrixWhy: () => 'l and r the other way round: the picture mirrored left to right',
  },
  {
    id: 'aspect-multiplied',
    name: 'd·a at (1, 1)',
    stage: 'projection',
    chain: (c, _pl, params) => {
      const a = params.projection.perspective.aspect;
      return isPerspective(params) && a !== 1
        ? { ...c, clipFromView: withRows(c.clipFromView, (r) => (r[0]![0] = r[0]![0]! * a * a)) }
        : null;
    },
    matrixWhy: () => 'the aspect a multiplied where it divides (d/a), so the picture is squeezed sideways',
  },
  {
    id: 'no-projection',
    name: 'the projection left out',
    stage: 'projection',
    chain: (c) => ({ ...c, clipFromView: identity() }),
  },
  {
    id: 'object-as-view',
    name: 'only the projection, on the object’s coordinates',
    stage: 'viewing',
    chain: (c) => ({ ...c, worldFromObject: identity(), viewFromWorld: identity() }),
  },
  {
    id: 'steps-left-to-right',
    name: 'the steps applied in written order',
    stage: 'modeling',
    // M's steps applied to the point left to right, S₁ first: the product Sₖ · … · S₁. No mistake where the order changes nothing.
    chain: (c, _pl, params) => {
      const on = params.modeling.steps.filter(isOn);
      if (on.length < 2) return null;
      const wrong = worldFromObjectSteps([...on].reverse());
      const same = wrong.every((v, i) => Math.abs(v - c.worldFromObject[i]!) <= 1e-9 * (1 + Math.abs(v)));
      return same ? null : { ...c, worldFromObject: wrong };
    },
  },
  {
    id: 'parent-left-out',
    name: 'the parents’ matrices left out',
    stage: 'modeling',
    // A part's own steps taken for its whole M_object→world: M_own p, as if the part had no parent.
    chain: (c, pl, params) =>
      params.parts && params.parts[params.part ?? 0]?.parent != null
        ? { ...c, worldFromObject: pl.parentFromObject }
        : null,
  },
  {
    id: 'stack-reversed',
    name: 'parent and child multiplied in the wrong order',
    stage: 'modeling',
    // The stack multiplied child first: M_own · M_parent · … · M_root, where M_root · … · M_parent · M_own is right.
    chain: (c, _pl, params) => {
      const parts = params.parts,
        part = params.part ?? 0;
      if (!parts || parts[part]?.parent == null) return null;
      const own = (i: number) => worldFromObjectSteps(i === part ? params.modeling.steps : parts[i]!.modeling.steps);
      const wrong = chainOf(parts, part)
        .reverse()
        .reduce((m, i) => multiply(m, own(i)), identity());
      const same = wrong.every((v, i) => Math.abs(v - c.worldFromObject[i]!) <= 1e-9 * (1 + Math.abs(v)));
      return same ? null : { ...c, worldFromObject: wrong };
    },
  },
  {
    id: 'no-division',
    name: 'division by w missing',
    stage: 'division',
    chain: (c) => ({ ...c, divideBy: 'nothing' }),
  },
  { id: 'divided-by-z', name: 'divided by z, not w', stage: 'division', chain: (c) => ({ ...c, divideBy: 'z' }) },
  { id: 'y-down', name: 'window y from the wrong edge', stage: 'viewport', chain: (c) => ({ ...c, yMirrored: true }) },
  {
    id: 'no-viewport-offset',
    name: 's_x and s_y left out',
    stage: 'viewport',
    chain: (c, _pl, params) => (params.viewport.x === 0 && params.viewport.y === 0 ? null : { ...c, noOffset: true }),
  },
  { id: 'ndc-depth', name: 'z_ndc as the window depth', stage: 'viewport', chain: (c) => ({ ...c, ndcDepth: true }) },
];

/** The steps done right. */
export const rightChain = (pl: Pipeline): Chain => ({
  worldFromObject: pl.worldFromObject,
  viewFromWorld: pl.viewFromWorld,
  clipFromView: pl.clipFromView,
  screenFromNdc: pl.screenFromNdc,
  pointW: 1,
  reversed: false,
  divideBy: 'w',
  yMirrored: false,
  noOffset: false,
  ndcDepth: false,
});
