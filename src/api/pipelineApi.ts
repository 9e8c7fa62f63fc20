/**
 * window.pipeline: the automation API for slide decks and tests. Plain JSON
 * in and out; see docs/api.md.
 */
import { effect } from '@preact/signals-core';
import { toRows, type Rows } from '../core/mat4';
import type { Space } from '../core/spaces';
import type { DocumentState } from '../state/document';
import type { SetResult, Store } from '../state/store';

export interface MatricesJson {
  /** M_object→world */
  model: Rows;
  /** M_world→view */
  view: Rows;
  /** M_projection */
  projection: Rows;
  /** M_viewport */
  viewport: Rows;
}

export interface ProbeJson {
  vertex: number;
  object: number[];
  world: number[];
  view: number[];
  clip: number[];
  /** null when w ≤ 0 (behind the eye) */
  ndc: number[] | null;
  /** window x, y (pixels) and depth; null when w ≤ 0 */
  screen: number[] | null;
}

export type ChangeListener = (state: DocumentState) => void;

export interface PipelineApi {
  readonly version: 1;
  readonly spaces: readonly Space[];
  getState(): DocumentState;
  setState(patch: unknown): SetResult;
  matrices(): MatricesJson;
  /** Undo the last edit; false when there is none. */
  undo(): boolean;
  /** Redo the last undone edit; false when there is none. */
  redo(): boolean;
  probe(): ProbeJson;
  on(event: 'change', fn: ChangeListener): () => void;
}

export function createPipelineApi(store: Store, spaces: readonly Space[]): PipelineApi {
  return {
    version: 1,
    spaces,
    getState: () => structuredClone(store.doc.value),
    setState: (patch) => store.setState(patch),
    undo: () => store.undo(),
    redo: () => store.redo(),
    matrices() {
      const p = store.pipeline.value;
      return { model: toRows(p.worldFromObject), view: toRows(p.viewFromWorld), projection: toRows(p.clipFromView), viewport: toRows(p.screenFromNdc) };
    },
    probe() {
      const t = store.probe.value;
      return {
        vertex: store.doc.value.probe,
        object: [...t.object],
        world: [...t.world],
        view: [...t.view],
        clip: [...t.clip],
        ndc: t.ndc ? [...t.ndc] : null,
        screen: t.screen ? [...t.screen] : null,
      };
    },
    on(event, fn) {
      if (event !== 'change' || typeof fn !== 'function') throw new TypeError("pipeline.on takes 'change' and a function");
      let first = true;
      return effect(() => {
        const state = store.doc.value;
        if (first) {
          first = false;
          return;
        }
        try {
          fn(structuredClone(state));
        } catch (e) {
          console.warn('A pipeline change listener threw:', e);
        }
      });
    },
  };
}
