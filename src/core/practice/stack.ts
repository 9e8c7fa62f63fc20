/**
 * Practice, the stack: a vertex of a child part, given its own steps and its
 * parents'; where is it in the world? Its M_object→world is the parents'
 * matrices times its own, M_root · … · M_parent · M_own (parts.ts). The
 * library of mistakes names the two ways of getting it wrong
 * (mistakeRules.ts): the parents left out, and the stack multiplied child
 * first. Posed from a seed; judged against the product.
 *
 * Levels: 1, a parent and its child, one step each, whole numbers; 2, two
 * steps each; 3 and 4, a grandparent, a parent and a child, with halves and
 * turns of 30° and 45° from level 3 (the steps' own numbers, steps.ts).
 */
import type { Level, Rng } from './scene';
import { makeSteps } from './steps';
import { usePartsCheck, worldFromEachPart, type Part } from '../parts/parts';
import { checkParts } from '../parts/check';
import { stepsProduct } from '../math/symbolic';
import { normalize, sub, transform } from '../math/mat4';
import { boundsCorners, modelById, type ModelId } from '../models/models';
import type { PipelineParams } from '../pipeline/pipeline';

/** The names of a chain of parts, root first, by its length. */
const NAMES: Record<2 | 3, string[]> = { 2: ['base', 'arm'], 3: ['base', 'arm', 'hand'] };

/** The tree a seed asks about: a chain of parts, root first, the last the one whose vertex is asked; its model `model`. */
export function makeStack(r: Rng, level: Level, model: string): Part[] {
  // (A tree is checked by the scenes of parts' own checks, which a page loads after its first frame: whatever poses a
  // stack, a page, a class or a test, has them.)
  usePartsCheck(checkParts);
  const n: 2 | 3 = level >= 3 ? 3 : 2;
  return NAMES[n].map((name, i) => {
    // The level's steps (steps.ts), in a seeded order: the first one at level 1, the first two above.
    const steps = makeSteps(r, level).slice(0, level === 1 ? 1 : 2);
    return { name, model: i === n - 1 ? model : 'cube', parent: i === 0 ? null : i - 1, modeling: { steps } };
  });
}

/** The question's statement of the tree: each part's frame and its steps, "M_arm = T(1, 0, 0) · Rz(90°)". */
export function stackText(parts: readonly Part[]): string {
  const placed = parts
    .slice(1)
    .map((p) => `${p.name} is placed in ${parts[p.parent!]!.name}’s frame`)
    .join(', ');
  const each = parts
    .map((p) => stepsProduct(p.modeling.steps).plain.replace(/^M_object→world = [^=]+= /, `M_${p.name} = `))
    .join('; ');
  return `${placed[0]!.toUpperCase()}${placed.slice(1)}; ${parts[0]!.name} is in the world. Their own steps: ${each}.`;
}

/** The field of view the stack's scene is seen through (°). */
const STACK_FOVY = 60;

/**
 * The scene's camera for a tree of parts: from where `params` looks, at the
 * centre of the parts' boxes in the world, through a perspective that holds
 * them all (the question is in the world; the views show the tree whole,
 * not one part's piece of it): distance d = 1.15 r / sin(θ/2) for the sphere
 * of radius r about the boxes, near and far 1.1 r either side of it.
 */
export function framedOnStack<P extends PipelineParams>(params: P, parts: readonly Part[]): P {
  const corners = worldFromEachPart(parts).flatMap((m, i) =>
    boundsCorners(modelById(parts[i]!.model as ModelId)).map((c) => transform(m, [c[0], c[1], c[2], 1])),
  );
  const lo = [0, 1, 2].map((k) => Math.min(...corners.map((c) => c[k]!)));
  const hi = [0, 1, 2].map((k) => Math.max(...corners.map((c) => c[k]!)));
  const target: [number, number, number] = [0, 1, 2].map((k) => (lo[k]! + hi[k]!) / 2) as [number, number, number];
  const r = Math.hypot(...[0, 1, 2].map((k) => hi[k]! - lo[k]!)) / 2;
  const d = (1.15 * r) / Math.sin((STACK_FOVY * Math.PI) / 360);
  const toEye = normalize(sub(params.viewing.eye, params.viewing.target));
  const eye = target.map((t, k) => t + d * toEye[k]!) as [number, number, number];
  const pr = params.projection;
  return {
    ...params,
    viewing: { ...params.viewing, eye, target, matrix: null },
    projection: {
      ...pr,
      kind: 'perspective',
      matrix: null,
      infiniteFar: false,
      perspective: { ...pr.perspective, fovyDeg: STACK_FOVY, near: Math.max(0.1, d - 1.1 * r), far: d + 1.1 * r },
    },
  };
}
