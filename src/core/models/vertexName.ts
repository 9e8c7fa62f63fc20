/**
 * How a practice question names a vertex: by its number, and for an OBJ
 * file also by its `v` line (vertex k is line v k + 1). A module of its own:
 * only practice needs it, and models.ts comes with the first frame.
 */
import type { Model } from './models';

export function vertexName(m: Pick<Model, 'objNumbering'>, k: number): string {
  return m.objNumbering ? `vertex ${k} (line v ${k + 1} of the file)` : `vertex ${k}`;
}
