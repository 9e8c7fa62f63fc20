/**
 * GPU buffers kept between edits: what an edit changes is written into the
 * buffers a view already has, where it fits, not into new ones. An upload
 * costs a few tenths of a millisecond in an edit's frame, a new buffer more
 * (its allocation, and three.js's vertex array made anew), and an edit
 * changes some of a view's buffers (the positions), not all (their colours).
 */
import { BufferAttribute, BufferGeometry, type InterleavedBuffer } from 'three';

/** A geometry's float attributes: each name's values, with the numbers per vertex. */
type Attributes = Record<string, readonly [values: ArrayLike<number>, itemSize: number] | undefined>;

/**
 * Give `drawn` the vertices of `data`. Where its geometry has these attributes, each at least as long, their
 * buffers are rewritten in place (refill) and the geometry draws that many vertices: a count that goes down and up
 * again (a clipped mesh as θ_fovy moves) makes no new buffers. Otherwise a new geometry holds a copy of them, the
 * old one's GPU buffers freed.
 */
export function setGeometry(drawn: { geometry: BufferGeometry }, data: Attributes): void {
  const given = Object.entries(data).filter((e): e is [string, readonly [ArrayLike<number>, number]] => !!e[1]);
  const g = drawn.geometry;
  const fits =
    Object.keys(g.attributes).length === given.length &&
    given.every(([name, [values, itemSize]]) => {
      const a = g.getAttribute(name);
      return a instanceof BufferAttribute && a.itemSize === itemSize && a.array.length >= values.length;
    });
  if (!fits) {
    g.dispose();
    drawn.geometry = new BufferGeometry();
    for (const [name, [values, itemSize]] of given)
      drawn.geometry.setAttribute(name, new BufferAttribute(Float32Array.from(values), itemSize));
  } else for (const [name, [values]] of given) refill(g.getAttribute(name) as BufferAttribute, values);
  // (A new geometry too: the same vertices set again then leave its draw range, and the view's signature, as they are.)
  const [values, itemSize] = given[0]?.[1] ?? [[], 1];
  drawn.geometry.setDrawRange(0, values.length / itemSize);
}

/** Write `values` into the first part of a float buffer for upload, unless it holds them already (as 32-bit floats). */
export function refill(attribute: BufferAttribute | InterleavedBuffer, values: ArrayLike<number>): void {
  const a = attribute.array as Float32Array;
  let same = true;
  for (let i = 0; i < values.length && same; i++) same = a[i] === Math.fround(values[i]!);
  if (same) return;
  a.set(values);
  attribute.clearUpdateRanges();
  if (values.length < a.length) attribute.addUpdateRange(0, values.length);
  attribute.needsUpdate = true;
}
