/**
 * window.pipeline: the automation API for slide decks and tests. Plain JSON
 * in and out; see docs/api.md.
 */
import type { PracticeApi } from '../ui/practice/practiceApi';
import type { ClassroomApi } from '../ui/classroom/classroomApi';
import { effect, type Signal } from '@preact/signals-core';
import { toRows, type Rows } from '../core/math/mat4';
import { modelById, vertexCount, vertexOf } from '../core/models/models';
import { pipelineOfPart, traceWithClip } from '../core/pipeline/pipeline';
import type { Space } from '../core/pipeline/spaces';
import type { DocumentState } from '../state/document';
import type { CheckedAnswer, SetResult, Store } from '../state/store';
import type { Display } from '../state/display';
import { patchDisplay } from '../state/displayPatch';
import { getSession, setSession, type Session } from '../state/session';
import type { Snapshot } from '../ui/bar/exportPng';
import { DEFAULT_VERTEX_SHADER, shaderMessageText } from '../core/shader/source';
import { shaderEngine, shaderMessages } from '../state/shaderEngine';

/** What `shader.set` answers: each error on its line of the source (null: the whole source), in words. */
export type ShaderSetResult = { ok: true } | { ok: false; errors: { line: number | null; message: string }[] };

/** The vertex shader the page runs (src/core/shader/source.ts, docs/api.md). */
export interface ShaderApi {
  /** Compile and run this source; on an error nothing changes and each error is given with its line. */
  set(source: unknown): Promise<ShaderSetResult>;
  /** The source that runs (the default's text when it is the default). */
  get(): string;
  /** Back to the default shader, P · V · M · (p, 1) (one undo step, none when it is already). */
  reset(): { ok: true };
}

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
  /** The part the vertex is of (its index in `getState().parts`). */
  part: number;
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
/**
 * What `on` can listen to: the document ('change'), the display ('view'), the session ('session'), each answer
 * checked in practice ('practice').
 */
export const API_EVENTS = ['change', 'view', 'session', 'practice'] as const;
export type ApiEvent = (typeof API_EVENTS)[number];

export interface PipelineApi {
  readonly version: 1;
  readonly spaces: readonly Space[];
  getState(): DocumentState;
  setState(patch: unknown): SetResult;
  /** The four stage matrices of the part in hand, or of `part`: `model` is that part's whole M_object→world. Null for no such part. */
  matrices(): MatricesJson;
  matrices(of: { part?: number }): MatricesJson | null;
  /** Undo the last edit; false when there is none. */
  undo(): boolean;
  /** Redo the last undone edit; false when there is none. */
  redo(): boolean;
  /** The probed vertex in all six spaces, or the trace of `vertex` of `part` (null for no such part or vertex). */
  probe(): ProbeJson;
  probe(of: { part?: number; vertex?: number }): ProbeJson | null;
  /** What is shown: embed mode, the views and their layout, the panels, the theme. */
  getView(): Display;
  /** Change what is shown (views, layout, panels, theme); nothing changes if any of it is invalid. */
  setView(patch: unknown): SetResult;
  /** The session: the division morph, the clipping order, the floor, the z-fighting demo. */
  getSession(): Session;
  setSession(patch: unknown): SetResult;
  /** A PNG (data URL) of one view, or of all the views shown. */
  png(space?: Space): Promise<string>;
  on(event: 'change', fn: ChangeListener): () => void;
  on(event: 'view', fn: (view: Display) => void): () => void;
  on(event: 'session', fn: (session: Session) => void): () => void;
  /** Each answer checked in practice (by the student or by `practice.answer`). */
  on(event: 'practice', fn: (checked: CheckedAnswer) => void): () => void;
  on(event: ApiEvent, fn: (value: never) => void): () => void;
  /** The vertex shader the page runs. */
  readonly shader: ShaderApi;
  /** Practice sets (src/ui/practice/practiceApi.ts); there once the teaching panels have come, right after the first frame. */
  practice?: PracticeApi;
  /** A live class (src/ui/classroom/classCard.ts, docs/classroom.md); there once the teaching panels have come. */
  classroom?: ClassroomApi;
}

/** `snapshot` is the render layer's picture taker, once the views run (null without WebGL). */
export function createPipelineApi(
  store: Store,
  spaces: readonly Space[],
  display: Signal<Display>,
  snapshot: () => Snapshot | null = () => null,
  /** Resolves once the shader's engine has come (src/render/shaderRun.ts). */
  shaderReady: () => Promise<void> = () => Promise.resolve(),
): PipelineApi {
  const read: Record<ApiEvent, () => unknown> = {
    change: () => store.doc.value,
    view: () => display.value,
    session: () => getSession(store),
    // (The answer given stays on the page: the event says what the verdict is.)
    practice: () => {
      const c = store.checked.value;
      if (!c) return null;
      const { answer: _given, ...verdict } = c;
      return verdict;
    },
  };
  /** The pipeline as it places a part (the part in hand by default), or null for no such part. */
  const partPipeline = (part = store.doc.value.part) =>
    Number.isInteger(part) && part >= 0 && part < store.doc.value.parts.length
      ? pipelineOfPart(store.pipeline.value, part)
      : null;
  return {
    version: 1,
    spaces,
    getState: () => structuredClone(store.doc.value),
    setState: (patch) => store.setState(patch),
    undo: () => store.undo(),
    redo: () => store.redo(),
    matrices: ((of?: { part?: number }) => {
      const p = partPipeline(of?.part);
      if (!p) return null;
      return {
        model: toRows(p.worldFromObject),
        view: toRows(p.viewFromWorld),
        projection: toRows(p.clipFromView),
        viewport: toRows(p.screenFromNdc),
      };
    }) as PipelineApi['matrices'],
    probe: ((of?: { part?: number; vertex?: number }) => {
      const d = store.doc.value;
      const part = of?.part ?? d.part,
        vertex = of?.vertex ?? d.probe;
      const p = partPipeline(part);
      if (!p || !Number.isInteger(vertex) || vertex < 0) return null;
      const model = modelById(d.parts[part]!.model);
      if (vertex >= vertexCount(model)) return null;
      // (With the student's shader, the clip row is what it wrote to gl_Position, for the part in hand as for any other.)
      const clip =
        part === d.part
          ? store.shaderClip.value
          : (store.otherParts.value.find((o) => o.index === part)?.shaderClip ?? null);
      const t = traceWithClip(p, vertexOf(model, vertex), clip ? clip.subarray(4 * vertex, 4 * vertex + 4) : null);
      return {
        part,
        vertex,
        object: [...t.object],
        world: [...t.world],
        view: [...t.view],
        clip: [...t.clip],
        ndc: t.ndc ? [...t.ndc] : null,
        screen: t.screen ? [...t.screen] : null,
      };
    }) as PipelineApi['probe'],
    getView: () => structuredClone(display.value),
    setView(patch) {
      const r = patchDisplay(display.peek(), patch);
      if (!r.ok)
        return {
          ok: false,
          errors: r.errors.map((e) => ({
            path: e.path || '(view)',
            message: `${e.path || 'The display setting'} ${e.message}`,
          })),
        };
      if (JSON.stringify(r.display) !== JSON.stringify(display.peek())) display.value = r.display;
      return { ok: true };
    },
    shader: {
      async set(source) {
        if (typeof source !== 'string')
          return { ok: false, errors: [{ line: null, message: 'shader.set takes the shader’s source, as text.' }] };
        await shaderReady();
        const messages = shaderMessages(source);
        if (messages.length)
          return {
            ok: false,
            errors: messages.map((m) => ({ line: m.line, message: shaderMessageText(m) })),
          };
        const r = store.setState({ shader: source });
        // (Setting a shader is asking for it to run: after a lost context, this runs shaders again.)
        if (r.ok) shaderEngine()?.resume();
        return r.ok ? { ok: true } : { ok: false, errors: r.errors.map((e) => ({ line: null, message: e.message })) };
      },
      get: () => store.doc.value.shader ?? DEFAULT_VERTEX_SHADER,
      reset() {
        store.setState({ shader: null });
        return { ok: true };
      },
    },
    getSession: () => getSession(store),
    setSession: (patch) => setSession(store, patch),
    async png(space) {
      if (space !== undefined && !spaces.includes(space))
        throw new TypeError(`png takes one of ${spaces.join(', ')}, or nothing for all the views shown`);
      const snap = snapshot();
      if (!snap) throw new Error('The 3D views are not running (no WebGL), so there is no picture to take.');
      return snap(space ? [space] : []).toDataURL('image/png');
    },
    on(event: ApiEvent, fn: (value: never) => void) {
      if (!(API_EVENTS as readonly string[]).includes(event) || typeof fn !== 'function')
        throw new TypeError(`pipeline.on takes one of ${API_EVENTS.join(', ')} and a function`);
      let first = true;
      return effect(() => {
        const state = read[event]() as never;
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
