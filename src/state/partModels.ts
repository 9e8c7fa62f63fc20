/**
 * The scenes of parts' own code (state/partsSupport.ts, a chunk of its own),
 * and whether a link needs it before it can be read.
 */
import { PART_MODELS, type ModelId } from '../core/models/models';

let loading: Promise<typeof import('./partsSupport')> | null = null;

/** Load and install the scenes of parts' code (once); resolves when the store takes a scene of parts and `modelById('wheel')` works. */
export function loadPartsSupport(): Promise<typeof import('./partsSupport')> {
  loading ??= import('./partsSupport').then((m) => {
    m.installPartsSupport();
    return m;
  });
  // (A failed load is tried again the next time it is asked for.)
  loading.catch(() => {
    loading = null;
  });
  return loading;
}

/** Whether a link's query is of a scene of parts (`parts`, `part`) or names one of the parts' models. */
export function asksPartsSupport(query: string | null): boolean {
  if (query === null) return false;
  const q = new URLSearchParams(query);
  return q.has('parts') || q.has('part') || PART_MODELS.includes(q.get('model') as ModelId);
}
