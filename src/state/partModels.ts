/**
 * The models of the scenes of parts (core/partPresets.ts, a chunk of its
 * own), registered with the core's models when they have come.
 */
import { modelReady, PART_MODELS, registerModel, type ModelId } from '../core/models';

/** Make the parts' models available (once); resolves when `modelById('wheel')` and the others work. */
export function loadPartModels(): Promise<typeof import('../core/partPresets')> {
  return import('../core/partPresets').then((m) => {
    if (!PART_MODELS.every(modelReady)) for (const make of m.PART_MODEL_MAKERS) registerModel(make());
    return m;
  });
}

/** Whether a link's query names one of the parts' models (in `model` or in `parts`). */
export function asksPartModels(query: string | null): boolean {
  if (query === null) return false;
  const q = new URLSearchParams(query);
  const named = (id: ModelId) => q.get('model') === id || (q.get('parts') ?? '').includes(`~${id}~`);
  return PART_MODELS.some(named);
}

/** Whether a document names a part's model that has not loaded yet. */
export function asksUnloadedPartModels(doc: unknown): boolean {
  const parts = (doc as { parts?: unknown } | null)?.parts;
  return (
    Array.isArray(parts) &&
    parts.some((p) => {
      const m = (p as { model?: unknown } | null)?.model as ModelId;
      return PART_MODELS.includes(m) && !modelReady(m);
    })
  );
}
