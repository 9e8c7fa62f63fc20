/**
 * A scene of parts, each placed in its parent's frame: the matrix stack of
 * glPushMatrix / glPopMatrix, three.js's Object3D (matrixWorld =
 * parent.matrixWorld · matrix) and glTF's nodes. Part i has its own steps,
 * M_own,i = S₁ · … · Sₖ (modeling.ts), and its M_object→world is its
 * ancestors' product times its own:
 *
 *   M_i = M_own,root · … · M_own,parent · M_own,i
 *
 * A parent is an earlier part (or none), so the list is its own topological
 * order and has no cycle.
 */
import { identity, multiply, type Mat4 } from './mat4';
import { worldFromObjectSteps, type ModelingStep } from './modeling';
import type { Problem } from './validate';

/** The scenes of parts that teach the stack (core/partPresets.ts builds them), by id and title, in the menu's order. */
export const PART_SCENES = [
  { id: 'robot-arm', title: 'Robot arm (parts)' },
  { id: 'solar-system', title: 'Sun, earth and moon (parts)' },
  { id: 'car', title: 'A car and its wheels (parts)' },
] as const;
export type PartSceneId = (typeof PART_SCENES)[number]['id'];

/** At most this many parts in a scene. */
export const MAX_PARTS = 8;
/** A part's name is at most this many characters. */
export const MAX_PART_NAME = 40;

export interface Part {
  name: string;
  /** The model's id (core/models.ts). */
  model: string;
  /** The index of an earlier part, or null for a root. */
  parent: number | null;
  /** The part's own steps, in its parent's frame. */
  modeling: { steps: readonly ModelingStep[] };
}

/** The parts from the root down to part i: [root, …, parent, i]. The list must be valid (validateParts). */
export function chainOf(parts: readonly Pick<Part, 'parent'>[], i: number): number[] {
  const chain = [i];
  for (let p = parts[i]!.parent; p !== null; p = parts[p]!.parent) chain.unshift(p);
  return chain;
}

/** M_parent→world of part i: the product of its ancestors' own steps, root first (I for a root). */
export function worldFromParentOf(parts: readonly Part[], i: number): Mat4 {
  return chainOf(parts, i)
    .slice(0, -1)
    .reduce((m, j) => multiply(m, worldFromObjectSteps(parts[j]!.modeling.steps)), identity());
}

/** M_object→world of every part, index for index: each its parent's M times its own steps' product. */
export function worldFromEachPart(parts: readonly Part[]): Mat4[] {
  const out: Mat4[] = [];
  parts.forEach((p, i) => {
    const own = worldFromObjectSteps(p.modeling.steps);
    out[i] = p.parent === null ? own : multiply(out[p.parent]!, own);
  });
  return out;
}

/** The parents of part i, read as a path that comes back to where it started (a cycle), or null. */
function cycleFrom(parts: readonly Pick<Part, 'parent'>[], i: number): number[] | null {
  const path = [i];
  for (let p = parts[i]!.parent; typeof p === 'number' && parts[p]; p = parts[p]!.parent) {
    path.push(p);
    if (p === i) return path;
    if (path.length > parts.length) return null;
  }
  return null;
}

/**
 * Every problem with a list of parts (its shape was checked by the schema):
 * how many, each name, each parent (an earlier part: not itself, not a later
 * one, not one that leads back round). The steps are checked by validateSteps.
 */
export function validateParts(parts: readonly Part[], out: Problem[]): void {
  if (parts.length === 0) {
    out.push({ path: 'parts', message: 'A scene needs at least one part.' });
    return;
  }
  if (parts.length > MAX_PARTS) {
    out.push({
      path: 'parts',
      message: `The scene has ${parts.length} parts; at most ${MAX_PARTS} can be shown: remove ${parts.length - MAX_PARTS}.`,
    });
    return;
  }
  parts.forEach((p, i) => {
    const name = p.name.trim();
    if (name === '' || p.name.length > MAX_PART_NAME)
      out.push({
        path: `parts.${i}.name`,
        message: `Part ${i + 1}'s name must be 1 to ${MAX_PART_NAME} characters, not ${p.name.length}.`,
      });
    const parent = p.parent;
    if (parent === null) return;
    const who = `${name || `Part ${i + 1}`}'s parent`;
    const path = `parts.${i}.parent`;
    const cycle = cycleFrom(parts, i);
    if (parent === i)
      out.push({ path, message: `${who} is itself: a part cannot hold itself. Choose an earlier part.` });
    else if (cycle)
      out.push({
        path,
        message: `${who} leads back round to it (${cycle.map((j) => parts[j]!.name || `part ${j + 1}`).join(' → ')}): a part cannot be its own ancestor.`,
      });
    else if (!Number.isInteger(parent) || parent < 0 || parent >= parts.length)
      out.push({ path, message: `${who} must be the number of a part, 0 to ${parts.length - 1}, not ${parent}.` });
    else if (parent > i)
      out.push({
        path,
        message: `${who} (${parts[parent]!.name}) comes later in the list; a parent comes before its children.`,
      });
  });
}
