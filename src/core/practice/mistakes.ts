/**
 * The library of mistakes (src/core/practice/mistakeRules.ts: each is the pipeline
 * with one step done wrong) run on an exercise's own scene, so that the answer a student who makes it
 * would give can be recognised and the mistake named ("buggy rules"). A
 * mistake is named only when the student's answer matches what it gives,
 * within the exercise's tolerance, and what it gives differs from the right
 * answer: a random answer is never called a mistake.
 *
 * The steps, as the handout writes them (docs/pipeline.md):
 *   world = M p,  view = V world,  clip = P view,  ndc = clip.xyz / w,
 *   window = M_viewport (ndc, 1),
 * and each mistake changes one of them (docs/architecture.md, "Practice").
 */
import { toRows, transform, type Mat4, type Rows, type Vec3 } from '../math/mat4';
import type { Pipeline, PipelineParams } from '../pipeline/pipeline';
import { STAGE_INFO } from '../pipeline/spaces';
import { type Chain, MATRIX_OF, type Mistake, type MistakeId, RULES, rightChain } from './mistakeRules';

/** What is asked: a space's coordinates (compute), the window pixel, or the window depth. */
export type Asked =
  { kind: 'compute'; space: 'world' | 'view' | 'clip' | 'ndc' | 'screen' } | { kind: 'pixel' } | { kind: 'depth' };

const sameMatrix = (a: Mat4, b: Mat4) =>
  Array.from(a).every((v, i) => Math.abs(v - b[i]!) <= 1e-12 * Math.max(1, Math.abs(b[i]!)));

/**
 * The matrices a student who makes a mistake in one stage's matrix writes for
 * it: every mistake that changes that matrix and no other step, and gives a
 * different matrix from the right one (the repair exercise's wrong cells).
 */
export function stageMistakes(
  pl: Pipeline,
  params: PipelineParams,
  stage: 'modeling' | 'viewing' | 'projection',
): { mistake: Mistake; rows: Rows }[] {
  const right = rightChain(pl);
  const key = MATRIX_OF[stage];
  return RULES.flatMap((rule) => {
    const chain = rule.chain(right, pl, params);
    if (!chain || sameMatrix(chain[key], right[key])) return [];
    const onlyThis = (Object.keys(right) as (keyof Chain)[]).every((k) => k === key || chain[k] === right[k]);
    return onlyThis ? [{ mistake: { id: rule.id, name: rule.name, stage: rule.stage }, rows: toRows(chain[key]) }] : [];
  });
}

/**
 * The matrices a student who makes a mistake in M_projection writes, each
 * with its mistake and what was done to the matrix (the which-matrix
 * exercise's distractors), in a fixed order; only those that differ from the right one.
 */
export function projectionMistakes(
  pl: Pipeline,
  params: PipelineParams,
): { mistake: Mistake; rows: Rows; why: string }[] {
  const order: MistakeId[] = [
    'handout-misprint',
    'full-angle',
    'transposed',
    'other-depth-range',
    'looking-down-plus-z',
    'y-flip',
    'left-right-swapped',
    'aspect-multiplied',
  ];
  const right = rightChain(pl);
  return order.flatMap((id) =>
    RULES.filter((r) => r.id === id && r.matrixWhy).flatMap((rule) => {
      const chain = rule.chain(right, pl, params);
      if (!chain || sameMatrix(chain.clipFromView, right.clipFromView)) return [];
      return [
        {
          mistake: { id: rule.id, name: rule.name, stage: rule.stage },
          rows: toRows(chain.clipFromView),
          why: rule.matrixWhy!(pl, params),
        },
      ];
    }),
  );
}

/** What the steps give for what is asked, or null where they give nothing (a point behind the eye, a division by 0). */
function answerOf(c: Chain, params: PipelineParams, p: Vec3, asked: Asked): number[] | null {
  const object: [number, number, number, number] = [p[0], p[1], p[2], c.pointW];
  const world = transform(c.worldFromObject, object);
  const view = c.reversed
    ? transform(c.worldFromObject, transform(c.viewFromWorld, object))
    : transform(c.viewFromWorld, world);
  const clip = c.reversed
    ? transform(c.worldFromObject, transform(c.viewFromWorld, transform(c.clipFromView, object)))
    : transform(c.clipFromView, view);
  const space = asked.kind === 'compute' ? asked.space : 'screen';
  if (space === 'world') return world.slice(0, 3);
  if (space === 'view') return view.slice(0, 3);
  if (space === 'clip') return [...clip];
  const by = c.divideBy === 'w' ? clip[3] : c.divideBy === 'z' ? clip[2] : 1;
  // (Divided right, a point behind the eye has no NDC: the mistake gives nothing a student could type.)
  if (c.divideBy === 'w' ? !(by > 0) : by === 0) return null;
  const ndc: [number, number, number] = [clip[0] / by, clip[1] / by, clip[2] / by];
  if (space === 'ndc') return ndc;
  const s = transform(c.screenFromNdc, [ndc[0], ndc[1], ndc[2], 1]);
  const v = params.viewport;
  let [x, y] = [s[0], s[1]];
  if (c.yMirrored) y = 2 * v.y + v.height - y;
  if (c.noOffset) [x, y] = [x - v.x, y - v.y];
  const depth = c.ndcDepth ? ndc[2] : s[2];
  if (asked.kind === 'pixel') return [x, y];
  if (asked.kind === 'depth') return [depth];
  return [x, y, depth];
}

/**
 * The clip coordinates of object-space point `p` under the mistakes a
 * student who judges clipping makes in the volume's own terms: NDC y the
 * other way (top for bottom), the other depth range (near or far), the
 * frustum's size from the handout's misprint or from tan θ, l and r
 * swapped. (Any other slip before clip space could also move the point
 * across a plane, but with seven answers to choose from it would name a
 * mistake for a guess.) Only those whose clip coordinates differ from the right ones.
 */
export function mistakenClips(
  pl: Pipeline,
  params: PipelineParams,
  p: Vec3,
): { mistake: Mistake; clip: [number, number, number, number] }[] {
  const judged: MistakeId[] = ['y-flip', 'other-depth-range', 'handout-misprint', 'full-angle', 'left-right-swapped'];
  return mistakenAnswers(pl, params, p, { kind: 'compute', space: 'clip' }, 1e-12)
    .filter(({ mistake }) => judged.includes(mistake.id))
    .map(({ mistake, answer }) => ({ mistake, clip: answer as [number, number, number, number] }));
}

const close = (a: readonly number[], b: readonly number[], tolerance: number) =>
  a.length === b.length && a.every((v, i) => Math.abs(v - b[i]!) <= tolerance);

/**
 * The answers the mistakes give for what is asked about object-space point
 * `p` in this scene: one per mistake that gives an answer, and a different
 * one from the right answer beyond `tolerance`.
 */
export function mistakenAnswers(
  pl: Pipeline,
  params: PipelineParams,
  p: Vec3,
  asked: Asked,
  tolerance: number,
): { mistake: Mistake; answer: number[] }[] {
  const right = rightChain(pl);
  const expected = answerOf(right, params, p, asked);
  const out: { mistake: Mistake; answer: number[] }[] = [];
  for (const rule of RULES) {
    const chain = rule.chain(right, pl, params);
    const answer = chain && answerOf(chain, params, p, asked);
    if (!answer?.every(Number.isFinite) || (expected && close(answer, expected, tolerance))) continue;
    out.push({ mistake: { id: rule.id, name: rule.name, stage: rule.stage }, answer });
  }
  return out;
}

/** The mistakes whose answer the student's matches, within the tolerance (none: nothing is claimed). */
export function diagnose(
  pl: Pipeline,
  params: PipelineParams,
  p: Vec3,
  asked: Asked,
  tolerance: number,
  got: readonly number[],
): Mistake[] {
  return mistakenAnswers(pl, params, p, asked, tolerance)
    .filter((m) => close(m.answer, got, tolerance))
    .map((m) => m.mistake);
}

/** What a student is told of a mistake: what it looks like was done, and what is right, at which stage. Never a number of the answer. */
export function mistakeMessage(m: Mistake, asked: Asked): string {
  const at = `${STAGE_INFO[m.stage].title}, stage ${['modeling', 'viewing', 'projection', 'division', 'viewport'].indexOf(m.stage) + 1}`;
  switch (m.id) {
    case 'transposed':
      return (
        `It looks as if ${STAGE_INFO[m.stage].symbol} was used transposed: its columns read as rows (its memory ` +
        `order). In M p, each row of M is multiplied with p (${at}).`
      );
    case 'reversed-order':
      return (
        `It looks as if the matrices were multiplied in the reverse order, M·V·P·p. They act right to left, ` +
        `P·V·M·p: M first (stages 1 to 3).`
      );
    case 'no-translation':
      return `The translation is lost: the point was taken with w = 0, as a direction. A point is (x, y, z, 1) (${at}).`;
    case 'handout-misprint':
      return (
        `This is what the handout’s printed M_projection gives: its misprint (a at (2, 2) where d belongs, or ` +
        `2n/(r − l) at (1, 1) where 2/(r − l) belongs) is in the errata (${at}).`
      );
    case 'full-angle':
      return `It looks as if d = 1/tan θ_fovy was used: d = 1/tan(θ_fovy/2), since half the opening lies above the view axis (${at}).`;
    case 'camera-matrix':
      return `It looks as if the camera’s placement [R t; 0 1] (view → world) was used: world → view is its inverse, [Rᵀ −Rᵀt; 0 1] (${at}).`;
    case 'other-depth-range':
      return `The depth follows the other depth range: this scene’s z_ndc runs over the range its API sets (${at}).`;
    case 'y-flip':
      return `NDC y runs the other way: the picture would be upside down. Check whether this API flips y in M_projection (${at}).`;
    case 'no-division':
      return asked.kind === 'compute' && asked.space === 'ndc'
        ? `These are clip coordinates: the division by w is still to come (${at}).`
        : `The viewport was applied to clip coordinates: divide by w first, then map NDC to the window (stages 4 and 5).`;
    case 'divided-by-z':
      return `It looks as if you divided by z: the perspective division is by w (${at}).`;
    case 'y-down':
      return `The window y is counted from the wrong edge: check where this API puts the window’s origin (${at}).`;
    case 'no-viewport-offset':
      return `s_x and s_y are left out: the viewport starts at its own corner (s_x, s_y), not at the window’s (${at}).`;
    case 'ndc-depth':
      return `This is z_ndc: the window depth maps it into [n_s, f_s] (${at}).`;
    case 'looking-down-plus-z':
      return `It looks as if the eye looked down +z: in view space it looks down −z, so what is in front of it has z < 0 (${at}).`;
    case 'left-right-swapped':
      return `l and r seem swapped: the picture comes out mirrored left to right (${at}).`;
    case 'aspect-multiplied':
      return `The aspect a seems multiplied where it divides: (1, 1) is d/a (${at}).`;
    case 'no-projection':
      return (
        `It looks as if M_projection was left out: view coordinates are not clip coordinates. Without it w stays ` +
        `1, so nothing shrinks with distance (${at}).`
      );
    case 'steps-left-to-right':
      return (
        `It looks as if the steps of M_object→world were applied to the point in the order they are written, S₁ ` +
        `first. The last step acts first: read M = S₁ · … · Sₖ right to left, or left to right as each step moving ` +
        `the object’s own axes (${at}).`
      );
    case 'parent-left-out':
      return (
        `It looks as if only the part’s own steps were applied. A part sits in its parent’s frame: its ` +
        `M_object→world is its parents’ matrices times its own, M_root · … · M_parent · M_own (${at}).`
      );
    case 'stack-reversed':
      return (
        `It looks as if the part’s matrix and its parents’ were multiplied the wrong way round, the part’s own ` +
        `first. The parent’s matrix stands to the left, M = M_parent · M_own: the part’s own steps act on the point ` +
        `first, then its parent’s (${at}).`
      );
    case 'object-as-view':
      return (
        `It looks as if only M_projection was applied, to the point as it is in object space: M_object→world and ` +
        `M_world→view act first (stages 1 and 2).`
      );
  }
}
