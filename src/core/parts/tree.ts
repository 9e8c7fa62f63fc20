/**
 * A scene's tree of parts (parts.ts): a part's chain of ancestors, and the
 * edits the parts card makes. Each edit keeps the list valid: a parent comes
 * before its children.
 */
import type { Part } from './parts';
import { identity, multiply, type Mat4 } from '../math/mat4';
import { worldFromObjectSteps } from '../pipeline/modeling';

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

/** The parts in the tree's order, depth first (each part, then its children), with their depth (0 for a root). */
export function treeOrder(parts: readonly Pick<Part, 'parent'>[]): { index: number; depth: number }[] {
  const out: { index: number; depth: number }[] = [];
  const visit = (parent: number | null, depth: number) =>
    parts.forEach((p, i) => {
      if (p.parent !== parent) return;
      out.push({ index: i, depth });
      visit(i, depth + 1);
    });
  visit(null, 0);
  return out;
}

/** Part i and every part under it (its children, theirs, …), in list order. */
export function subtreeOf(parts: readonly Pick<Part, 'parent'>[], i: number): number[] {
  const inside = new Set([i]);
  // (Children come after their parents: one pass in list order finds them all.)
  parts.forEach((p, j) => {
    if (p.parent !== null && inside.has(p.parent)) inside.add(j);
  });
  return [...inside].sort((a, b) => a - b);
}

/**
 * The parts without part i and everything under it, the parents renumbered;
 * and where the part in hand `part` goes (its own index, moved, or i's
 * parent when it was removed, or 0).
 */
export function withoutSubtree(parts: readonly Part[], i: number, part: number): { parts: Part[]; part: number } {
  const gone = new Set(subtreeOf(parts, i));
  const newIndex = new Map<number, number>();
  const kept: Part[] = [];
  parts.forEach((p, j) => {
    if (gone.has(j)) return;
    newIndex.set(j, kept.length);
    kept.push({ ...p, parent: p.parent === null ? null : newIndex.get(p.parent)! });
  });
  const parent = parts[i]!.parent;
  const inHand = gone.has(part) ? (parent === null ? 0 : newIndex.get(parent)!) : newIndex.get(part)!;
  return { parts: kept, part: inHand };
}

/** A name for a new part that no part has: "part 2", "part 3", … */
export function freshName(parts: readonly Pick<Part, 'name'>[]): string {
  for (let k = parts.length + 1; ; k++) if (!parts.some((p) => p.name === `part ${k}`)) return `part ${k}`;
}

/**
 * A point of part i through the stack, one frame at a time: p in the part's
 * own frame, M_own,i · p in its parent's, and so on up to the world, where it
 * is M_object→world · p. Each entry names the frame the point is in then.
 */
export function throughStack(
  parts: readonly Part[],
  i: number,
  p: readonly [number, number, number],
): { frame: string; point: [number, number, number] }[] {
  let q: [number, number, number] = [p[0], p[1], p[2]];
  const out = [{ frame: parts[i]!.name, point: q }];
  for (let j: number | null = i; j !== null; j = parts[j]!.parent) {
    const m = worldFromObjectSteps(parts[j]!.modeling.steps);
    q = [
      m[0]! * q[0] + m[4]! * q[1] + m[8]! * q[2] + m[12]!,
      m[1]! * q[0] + m[5]! * q[1] + m[9]! * q[2] + m[13]!,
      m[2]! * q[0] + m[6]! * q[1] + m[10]! * q[2] + m[14]!,
    ];
    const up = parts[j]!.parent;
    out.push({ frame: up === null ? 'world' : parts[up]!.name, point: q });
  }
  return out;
}
