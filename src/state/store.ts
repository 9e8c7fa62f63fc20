/**
 * The store: the document as a signal, the pipeline derived from it. Every
 * change goes through `setState`, which validates the merged document as a
 * whole: an invalid patch changes nothing and returns the problems.
 *
 * Edits are committed (one undo step each) or previewed: a drag or a slider
 * previews many states and `commit()` makes them one step; `cancel()` goes
 * back to where the preview started.
 */
import type { AnswerDot } from '../core/practice/classAnswers';
import type { Answer } from '../core/practice/check';
import { batch, computed, signal, type ReadonlySignal, type Signal } from '@preact/signals-core';
import { modelById, modelReady, registerModel, vertexCount, vertexOf, type Model } from '../core/models/models';
import { computePipeline, traceWithClip, type Pipeline, type Trace } from '../core/pipeline/pipeline';
import type { Mat4 } from '../core/math/mat4';
import { CPU_CLIP_LIMIT, clipMesh, clipMeshAt, type ClippedMesh } from '../core/volume/clipMesh';
import { shaderEngine } from './shaderEngine';
import { gestureEnded, gestureStep } from './deferred';
import type { Problem } from '../core/pipeline/validate';
import { checkDocument, defaultDocument, normalizeDocument, validateDocument, type DocumentState } from './document';
import { createHistory } from './history';
import { mergePatch } from './merge';
import type { StepReading } from '../core/pipeline/stepReadings';
import { legacyPath, readLegacyModeling } from './modelingPatch';
import { withPartsInStep } from './partsPatch';

export type SetResult = { ok: true } | { ok: false; errors: Problem[] };

export interface SetOptions {
  /** Preview: change the document but make no undo step until `commit()`. */
  preview?: boolean;
}

/**
 * An answer checked in practice, as a slide deck hears it: the set's link, the exercise's place in it and its
 * kind, and the verdict (its message never holds the answer, src/core/practice/check.ts).
 */
export interface CheckedAnswer {
  link: string;
  index: number;
  kind: string;
  correct: boolean;
  message: string;
  /** The id of the mistake the answer matches (src/core/practice/mistakeRules.ts), or null. */
  mistake: string | null;
  /** This exercise's count of Checks. */
  attempt: number;
}
/** An answer checked, with the answer the student gave (the live class sends it to the teacher). */
export interface CheckedWithAnswer extends CheckedAnswer {
  answer: Answer;
}

/**
 * A part of the scene besides the one in hand: its index in `parts`, its
 * model, its pipeline, what the student's shader wrote to gl_Position with
 * the part's modelMatrix (null: the matrices place it), and its clipped mesh.
 */
export interface OtherPart {
  index: number;
  model: Model;
  pipeline: Pipeline;
  shaderClip: Float32Array | null;
  clipped: ClippedMesh | null;
}

/** The other parts of a scene, each placed and clipped (state/otherParts.ts's, once the scenes of parts have come). */
export type PlaceOthers = (
  d: DocumentState,
  pl: Pipeline,
  last: readonly OtherPart[],
  clip: typeof clipModel,
  runShader: ShaderOfPart,
) => readonly OtherPart[];
/** gl_Position of a part's vertices from the student's shader, its modelMatrix the part's M (null: no shader runs). */
export type ShaderOfPart = (model: Model, placed: Pipeline) => Float32Array | null;
let placeOthers: PlaceOthers | null = null;
/** Place the other parts of a scene with `place` from now on (state/partsSupport.ts). */
export function usePlaceOthers(place: PlaceOthers): void {
  placeOthers = place;
}

/** The model clipped in clip space on the CPU (null for models too large), from clip coordinates given or P · V · M. */
function clipModel(m: Model, clipFromObject: Mat4, given: Float32Array | null, range: 'NO' | 'ZO') {
  if (m.triangles.length / 3 > CPU_CLIP_LIMIT) return null;
  return given ? clipMeshAt(m, given, range) : clipMesh(m, clipFromObject, range);
}

/** How the world view shows the modeling steps (Store.steps). */
export interface StepsView {
  selected: number | null;
  shown: boolean;
  reading: StepReading;
  at: number | null;
  /** In a scene of parts: the part in hand also drawn by its own steps alone, as if it had no parent. */
  alone?: boolean;
}

export interface Store {
  readonly doc: ReadonlySignal<DocumentState>;
  readonly model: ReadonlySignal<Model>;
  readonly pipeline: ReadonlySignal<Pipeline>;
  /** The probed vertex in all six spaces. */
  readonly probe: ReadonlySignal<Trace>;
  /**
   * What the student's vertex shader wrote to gl_Position for each vertex, x y z w
   * each (null: the default shader, and the matrices draw, P · V · M · p). From
   * clip space on, everything follows it: the probe, clipping, the views.
   */
  readonly shaderClip: ReadonlySignal<Float32Array | null>;
  /** Whether that gl_Position is P · V · M · p all the same (written another way); null for the default shader. */
  readonly shaderSameAsMatrices: ReadonlySignal<boolean | null>;
  /** Session state (never in a link, never undone): the division morph s ∈ [0, 1] of the clip view. */
  readonly morph: Signal<number>;
  /**
   * Session state: the modeling steps as the world view shows them. `selected`
   * is the step the panel has chosen (its handle is the gizmo's), `shown` draws
   * the model after each partial product, `reading` says which ('world': read
   * right to left, S_k first; 'object': left to right, each step in the frame
   * the ones before made), and `at` is the time u ∈ [0, k] of the animation
   * through them (null: none).
   */
  readonly steps: Signal<StepsView>;
  /** Session state: show the wrong order, dividing by w before clipping (the NDC view wraps around). */
  readonly divideFirst: Signal<boolean>;
  /** Session state: the checkerboard floor in the camera's image, and how its varyings are interpolated. */
  readonly checker: Signal<'off' | 'correct' | 'affine'>;
  /** Session state: the z-fighting demonstration in the camera's image. */
  readonly zFight: Signal<boolean>;
  /**
   * Practice: the screen view shows the window without the model, and a click there answers with a pixel (a question
   * about where a vertex lands).
   */
  readonly blind: Signal<boolean>;
  /** A live class's answers to a question about a pixel, as dots in the screen view (src/ui/classroom/classQuestion.ts). */
  readonly answerDots: Signal<readonly AnswerDot[]>;
  /** Practice: the latest answer checked (null: none yet); the API's `practice` event and the live class hear it. */
  readonly checked: Signal<CheckedWithAnswer | null>;
  /** The model clipped in clip space (CPU, small models only; null for large ones). */
  readonly clipped: ReadonlySignal<ClippedMesh | null>;
  /** The scene's parts other than the one in hand, each as the pipeline places it, clipped as `clipped` is. */
  readonly otherParts: ReadonlySignal<readonly OtherPart[]>;
  /** [canUndo, canRedo], for the buttons. */
  readonly undoable: ReadonlySignal<{ undo: boolean; redo: boolean }>;
  setState(patch: unknown, options?: SetOptions): SetResult;
  /** End a preview: what it changed becomes one undo step. */
  commit(): void;
  /** End a preview by going back to where it started. */
  cancel(): void;
  undo(): boolean;
  redo(): boolean;
  /** Back to the default scene (one undo step). */
  reset(): void;
  /**
   * Show a model read from a file (id `file`): one undo step, which also
   * remembers the file shown before, so undo and redo bring back each file
   * with its scene.
   */
  openFile(model: Model): SetResult;
  /**
   * Hear of every change to the document and whether it starts a new step
   * ('push': a commit, undo, redo, reset or the first move of a gesture) or
   * continues one ('replace': the rest of a gesture). The URL follows this.
   */
  onStep(fn: (kind: 'push' | 'replace') => void): () => void;
}

/** The session: neither linked nor undone (docs/architecture.md, "Three kinds of state"). */
function sessionSignals() {
  return {
    morph: signal(0),
    divideFirst: signal(false),
    steps: signal<StepsView>({ selected: null, shown: false, reading: 'world', at: null }),
    checker: signal<'off' | 'correct' | 'affine'>('off'),
    zFight: signal(false),
    blind: signal(false),
    answerDots: signal<readonly AnswerDot[]>([]),
    checked: signal<CheckedWithAnswer | null>(null),
  };
}

/** What setState answers to a patch that is not an object (a new object each time: the caller may keep it). */
const notAPatch = (): SetResult => ({
  ok: false,
  errors: [
    {
      path: '(state)',
      message:
        'setState takes an object of the fields to change, for example { projection: { perspective: { near: 1 } } }.',
    },
  ],
});

/**
 * What the store derives from the document, each computed once per change:
 * the model, the pipeline (the one validation computed, when `checked` was
 * told it), the student's shader's gl_Position, the probe's trace, the
 * clipped model and the other parts.
 */
function derivedFrom(doc: ReadonlySignal<DocumentState>, modelRevision: ReadonlySignal<number>) {
  const model = computed(() => {
    modelRevision.value;
    return modelById(doc.value.model);
  });
  // The pipeline that validation computed for the document being set (one computation per edit, not two).
  let checked: { doc: DocumentState; pipeline: Pipeline } | null = null;
  const pipeline = computed(() => {
    const d = doc.value;
    if (checked?.doc === d) return checked.pipeline;
    const r = computePipeline(d);
    if (!r.ok) throw new Error('unreachable: the document was validated'); // documents are validated before they are set
    return r.pipeline;
  });
  /** gl_Position of the model's vertices placed by p, from the document's shader (null: none, or none runs now). */
  const runShader: ShaderOfPart = (m, p) => {
    const source = doc.value.shader,
      engine = shaderEngine();
    if (source === null || !engine) return null;
    engine.generation.value; // (the engine stopped, or runs again: run again)
    return engine.run(source, m.vertices, {
      modelMatrix: p.worldFromObject,
      viewMatrix: p.viewFromWorld,
      projectionMatrix: p.clipFromView,
    });
  };
  const shaderClip = computed(() => runShader(model.value, pipeline.value));
  const shaderSameAsMatrices = computed(() => {
    const clip = shaderClip.value,
      engine = shaderEngine();
    return clip && engine ? engine.agrees(clip, model.value, pipeline.value.clipFromObject) : null;
  });
  const probe = computed(() => {
    const i = doc.value.probe,
      given = shaderClip.value;
    return traceWithClip(pipeline.value, vertexOf(model.value, i), given ? given.subarray(4 * i, 4 * i + 4) : null);
  });
  // Clipped again only when what it depends on changed (an edit of the viewport, say, keeps it).
  let lastClip: {
    model: Model;
    clipFromObject: readonly number[];
    given: Float32Array | null;
    range: string;
    result: ClippedMesh | null;
  } | null = null;
  const clipped = computed(() => {
    const m = model.value,
      clipFromObject = pipeline.value.clipFromObject,
      given = shaderClip.value,
      range = doc.value.depth.range;
    if (
      lastClip &&
      lastClip.model === m &&
      lastClip.range === range &&
      lastClip.given === given &&
      (given !== null || lastClip.clipFromObject.every((x, i) => x === clipFromObject[i]))
    )
      return lastClip.result;
    const result = clipModel(m, clipFromObject, given, range);
    lastClip = { model: m, clipFromObject: Array.from(clipFromObject), given, range, result };
    return result;
  });
  // The other parts, placed and clipped by the scenes of parts' code (a scene of more than one part is not taken before
  // it has come).
  let lastOthers: readonly OtherPart[] = [];
  const otherParts = computed(() => {
    const d = doc.value,
      pl = pipeline.value;
    modelRevision.value;
    lastOthers = d.parts.length > 1 && placeOthers ? placeOthers(d, pl, lastOthers, clipModel, runShader) : [];
    return lastOthers;
  });
  return {
    model,
    pipeline,
    shaderClip,
    shaderSameAsMatrices,
    probe,
    clipped,
    otherParts,
    /** The pipeline validation computed for `d`, which is about to be set. */
    checked(d: DocumentState, pl: Pipeline): void {
      checked = { doc: d, pipeline: pl };
    },
  };
}

/**
 * The document a patch makes of `current`: merged into the keys it has, the
 * old modeling fields read as steps, the parts kept in step, the probe kept
 * where the new model has it, normalized and checked whole. Its errors carry
 * the paths the patch used.
 */
function nextDocument(
  current: DocumentState,
  patch: Record<string, unknown>,
): { ok: true; doc: DocumentState; pipeline: Pipeline | null } | { ok: false; errors: Problem[] } {
  const merged = mergePatch(current, readLegacyModeling(current, patch));
  let next = withPartsInStep(merged.value, patch, current);
  // Switching models without naming a probe: keep the vertex number if the new model has it, else take vertex 0.
  if (
    next.model !== current.model &&
    !('probe' in patch) &&
    modelReady(next.model) &&
    next.probe >= vertexCount(modelById(next.model))
  )
    next = { ...next, probe: 0 };
  next = normalizeDocument(next, patch);
  const check = checkDocument(next);
  const errors = [...merged.problems, ...check.problems].map((e) => ({
    ...e,
    path: legacyPath(patch, e.path),
  }));
  if (errors.length) return { ok: false, errors };
  return { ok: true, doc: next, pipeline: check.pipeline ?? null };
}

export function createStore(initial: DocumentState = defaultDocument()): Store {
  const problems = validateDocument(initial);
  if (problems.length) throw new Error(`invalid initial state: ${problems.map((p) => p.message).join(' ')}`);
  const doc = signal<DocumentState>(initial);
  // A new model under the same id (another file read, or an undo back to one): `showFile` bumps this.
  const modelRevision = signal(0);
  const derived = derivedFrom(doc, modelRevision);
  const { model, pipeline, clipped, otherParts, probe, shaderClip, shaderSameAsMatrices } = derived;
  /** An undo step: the document, and the file model it showed (the `file` id names whichever was read last). */
  interface Step {
    doc: DocumentState;
    file: Model | null;
  }
  const history = createHistory<Step>();
  let file: Model | null = modelReady('file') ? modelById('file') : null;
  /** Make `m` the model of the `file` id (null: a step before any file was read; nothing to bring back). */
  const showFile = (m: Model | null) => {
    if (m === file || m === null) return;
    registerModel(m);
    file = m;
    modelRevision.value++;
  };
  const undoable = signal({ undo: false, redo: false });
  const refresh = () => (undoable.value = { undo: history.canUndo || previewBase !== null, redo: history.canRedo });
  /** The document before the preview in progress, or null when none is. */
  let previewBase: DocumentState | null = null;

  function commit(): void {
    gestureEnded();
    if (previewBase !== null && previewBase !== doc.peek()) history.push({ doc: previewBase, file });
    previewBase = null;
    refresh();
  }

  const stepListeners = new Set<(kind: 'push' | 'replace') => void>();
  const step = (kind: 'push' | 'replace') =>
    stepListeners.forEach((fn) => {
      fn(kind);
    });

  function apply(next: DocumentState, preview: boolean, fileBefore = file): void {
    const continuing = previewBase !== null;
    if (preview) {
      if (previewBase === null) previewBase = doc.peek();
      gestureStep();
    } else {
      gestureEnded();
      const before = previewBase ?? doc.peek();
      previewBase = null;
      history.push({ doc: before, file: fileBefore });
    }
    doc.value = next;
    refresh();
    step(continuing ? 'replace' : 'push');
  }

  /** Undo or redo: end any preview, move through the history, and tell the URL it is a new step. */
  function travel(to: (current: Step) => Step | null): boolean {
    commit();
    const next = to({ doc: doc.peek(), file });
    if (next)
      batch(() => {
        showFile(next.file);
        doc.value = next.doc;
      });
    refresh();
    if (next) step('push');
    return next !== null;
  }

  /** setState, and for openFile the file shown before (its step then is a step even when the document reads the same). */
  function set(patch: unknown, options: SetOptions, fileBefore?: Model | null): SetResult {
    try {
      if (typeof patch !== 'object' || patch === null || Array.isArray(patch)) return notAPatch();
      const current = doc.peek();
      const r = nextDocument(current, patch as Record<string, unknown>);
      if (!r.ok) return r;
      const next = r.doc;
      if (r.pipeline) derived.checked(next, r.pipeline);
      // A change to the same values is no change (and no undo step).
      if (JSON.stringify(next) !== JSON.stringify(current) || fileBefore !== undefined)
        apply(next, options.preview === true, fileBefore);
      else if (!options.preview) commit();
      return { ok: true };
    } catch (e) {
      return {
        ok: false,
        errors: [
          {
            path: '(state)',
            message: `This change could not be applied: ${e instanceof Error ? e.message : String(e)}`,
          },
        ],
      };
    }
  }

  return {
    doc,
    ...sessionSignals(),
    clipped,
    otherParts,
    model,
    pipeline,
    probe,
    shaderClip,
    shaderSameAsMatrices,
    undoable,
    setState: (patch, options = {}) => set(patch, options),
    commit,
    cancel() {
      const was = previewBase;
      if (was !== null) doc.value = was;
      previewBase = null;
      refresh();
      if (was !== null) step('replace');
    },
    undo: () => travel((current) => history.undo(current)),
    redo: () => travel((current) => history.redo(current)),
    onStep(fn) {
      stepListeners.add(fn);
      return () => stepListeners.delete(fn);
    },
    openFile(m) {
      const before = file;
      let r: SetResult = { ok: true };
      batch(() => {
        showFile(m);
        r = set({ model: 'file', probe: 0 }, {}, before);
        if (!r.ok && before) showFile(before);
        else if (!r.ok) file = null; // (the id keeps the model, but no step shows it)
      });
      return r;
    },
    reset() {
      const d = defaultDocument();
      if (JSON.stringify(d) !== JSON.stringify(doc.peek())) apply(d, false);
    },
  };
}
