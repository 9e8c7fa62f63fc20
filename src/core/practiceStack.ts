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
 * turns of 30° and 45° from level 3 (the steps' own numbers, practiceSteps.ts).
 */
import type { Level, Rng } from './practiceScene';
import { makeSteps } from './practiceSteps';
import type { Part } from './parts';
import { stepsProduct } from './symbolic';

/** The names of a chain of parts, root first, by its length. */
const NAMES: Record<2 | 3, string[]> = { 2: ['base', 'arm'], 3: ['base', 'arm', 'hand'] };

/** The tree a seed asks about: a chain of parts, root first, the last the one whose vertex is asked; its model `model`. */
export function makeStack(r: Rng, level: Level, model: string): Part[] {
  const n: 2 | 3 = level >= 3 ? 3 : 2;
  return NAMES[n].map((name, i) => {
    // The level's steps (practiceSteps.ts), in a seeded order: the first one at level 1, the first two above.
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
