/**
 * The store: the document as a signal, the pipeline derived from it. Every
 * change goes through `setState`, which validates the merged document as a
 * whole: an invalid patch changes nothing and returns the problems.
 */
import { computed, signal, type ReadonlySignal } from '@preact/signals-core';
import { modelById, vertexCount, vertexOf, type Model } from '../core/models';
import { computePipeline, trace, type Pipeline, type Trace } from '../core/pipeline';
import type { Problem } from '../core/validate';
import { defaultDocument, validateDocument, type DocumentState } from './document';
import { mergePatch } from './merge';

export type SetResult = { ok: true } | { ok: false; errors: Problem[] };

export interface Store {
  readonly doc: ReadonlySignal<DocumentState>;
  readonly model: ReadonlySignal<Model>;
  readonly pipeline: ReadonlySignal<Pipeline>;
  /** The probed vertex in all six spaces. */
  readonly probe: ReadonlySignal<Trace>;
  setState(patch: unknown): SetResult;
}

export function createStore(initial: DocumentState = defaultDocument()): Store {
  const problems = validateDocument(initial);
  if (problems.length) throw new Error(`invalid initial state: ${problems.map((p) => p.message).join(' ')}`);
  const doc = signal<DocumentState>(initial);
  const model = computed(() => modelById(doc.value.model));
  const pipeline = computed(() => {
    const r = computePipeline(doc.value);
    if (!r.ok) throw new Error('unreachable: the document was validated'); // documents are validated before they are set
    return r.pipeline;
  });
  const probe = computed(() => trace(pipeline.value, vertexOf(model.value, doc.value.probe)));

  function setState(patch: unknown): SetResult {
    try {
      if (typeof patch !== 'object' || patch === null || Array.isArray(patch)) {
        return { ok: false, errors: [{ path: '(state)', message: 'setState takes an object of the fields to change, for example { projection: { perspective: { near: 1 } } }.' }] };
      }
      const merged = mergePatch(doc.peek(), patch);
      const next = merged.value;
      // Switching models without naming a probe: keep the vertex number if the new model has it, else take vertex 0.
      if (next.model !== doc.peek().model && !('probe' in patch) && next.probe >= vertexCount(modelById(next.model))) next.probe = 0;
      const errors = [...merged.problems, ...validateDocument(next)];
      if (errors.length) return { ok: false, errors };
      doc.value = next;
      return { ok: true };
    } catch (e) {
      return { ok: false, errors: [{ path: '(state)', message: `This change could not be applied: ${e instanceof Error ? e.message : String(e)}` }] };
    }
  }

  return { doc, model, pipeline, probe, setState };
}
