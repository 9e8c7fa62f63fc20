/**
 * The checks of a scene of parts: a chunk that comes with the scenes of parts
 * (state/partsSupport.ts installs it with core/parts/parts.ts's `usePartsCheck`),
 * so that a scene of one part loads none of it.
 */
import { MAX_PART_NAME, MAX_PARTS, type Part } from './parts';
import { validateSteps, type Problem } from '../pipeline/validate';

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
 * one, not one that leads back round), the part in hand, and each other
 * part's steps (the part in hand's are the pipeline's `modeling`, checked with it).
 */
export function checkParts(parts: readonly Part[], part: number, out: Problem[]): void {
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
        message:
          `${who} leads back round to it (${cycle.map((j) => parts[j]!.name || `part ${j + 1}`).join(' → ')}): ` +
          `a part cannot be its own ancestor.`,
      });
    else if (!Number.isInteger(parent) || parent < 0 || parent >= parts.length)
      out.push({ path, message: `${who} must be the number of a part, 0 to ${parts.length - 1}, not ${parent}.` });
    else if (parent > i)
      out.push({
        path,
        message: `${who} (${parts[parent]!.name}) comes later in the list; a parent comes before its children.`,
      });
  });
  if (!Number.isInteger(part) || part < 0 || part >= parts.length)
    out.push({ path: 'part', message: `part must be the number of a part, 0 to ${parts.length - 1}, not ${part}.` });
  parts.forEach((q, i) => {
    if (i === part || out.length) return;
    const own: Problem[] = [];
    validateSteps(q.modeling.steps, own, `parts.${i}.modeling.steps`);
    out.push(...own.map((e) => ({ ...e, message: `${q.name}: ${e.message}` })));
  });
}
