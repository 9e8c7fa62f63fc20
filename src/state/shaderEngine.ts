/**
 * The GPU that runs the student's vertex shader, as the state sees it: the
 * render layer registers one (src/render/shaderRun.ts, a chunk of its own),
 * right after the first frame, or before the first document is read when
 * that document has a shader, so that every shader is checked and compiled
 * before it is accepted; the store takes its gl_Position from it. Where WebGL 2
 * is missing, the engine checks a shader as text only and the matrices draw.
 */
import type { ReadonlySignal } from '@preact/signals-core';
import type { Mat4 } from '../core/math/mat4';
import type { Model } from '../core/models/models';
import type { Pipeline, Trace } from '../core/pipeline/pipeline';
import type { ShaderMessage } from '../core/shader/source';

/** The page's matrices, as the shader's uniforms of three.js's names. */
export interface ShaderUniforms {
  modelMatrix: Mat4;
  viewMatrix: Mat4;
  projectionMatrix: Mat4;
}

/**
 * The engine: it checks, compiles and runs a shader, and it carries what the
 * page does with a shader's output (held against the matrices, laid out for
 * drawing, framed, picked): only a running shader has output, so that code
 * comes with the engine's chunk, not with the first frame.
 */
export interface ShaderEngine {
  /** Everything wrong with the source, each on its line, in words (src/core/shader/messages.ts); empty: it runs. */
  messages(source: unknown): ShaderMessage[];
  /**
   * gl_Position of every vertex (xyz after xyz), x y z w each, from the shader
   * with these uniforms; the same array again while nothing it depends on
   * changed. Null when the GPU cannot run it just now (its context is lost).
   */
  run(source: string, vertices: Float64Array, uniforms: ShaderUniforms): Float32Array | null;
  /**
   * Whether gl_Position (from `run`) is clipFromObject · (p, 1) at every vertex, within the GPU's precision
   * (src/core/shader/output.ts).
   */
  agrees(clip: Float32Array, model: Model, clipFromObject: Mat4): boolean;
  /** gl_Position laid out as the drawn geometry's vertices are, no NaN (src/core/shader/output.ts, drawnClip). */
  lay(clip: Float32Array, model: Model, perCorner: boolean, out: Float32Array): void;
  /** Where a view shows each vertex, from gl_Position, for picking (src/core/shader/output.ts, shownAt). */
  shown(
    clip: Float32Array,
    pipeline: Pipeline,
    model: Model,
    pointOf: (t: Trace) => readonly [number, number, number] | null,
  ): Float64Array;
  /** The corners of the box about gl_Position's x, y, z, for framing the clip view (src/core/shader/output.ts, clipBox). */
  box(clip: Float32Array): [number, number, number, number][];
  /** Why a shader cannot run, in one text (a link's notice, a problem of the document); null: it runs. */
  problem(source: unknown): string | null;
  /** Goes up when what the engine runs changes (it stopped, or runs again): what was run must be run again. */
  readonly generation: ReadonlySignal<number>;
  /** Why the engine runs no shader now (its context was lost), in words; null while it runs them. */
  readonly stopped: ReadonlySignal<string | null>;
  /** Run shaders again, in a new context: the student's choice, never the page's own. */
  resume(): void;
}

let engine: ShaderEngine | null = null;

/** The render layer gives the page its engine (once, at the start). */
export function setShaderEngine(e: ShaderEngine | null): void {
  engine = e;
}

export const shaderEngine = (): ShaderEngine | null => engine;

/** Before the engine has come, no shader is taken: this is why. */
const STILL_LOADING = 'The shader’s compiler is still loading; try again in a moment.';

/** Why a document's shader cannot be taken, in one text (null: it runs). */
export const shaderProblem = (source: unknown): string | null => (engine ? engine.problem(source) : STILL_LOADING);

/**
 * Everything wrong with a shader, each message on its line with what it means:
 * the checks made before the driver, then the driver's compile and link log.
 * Empty: it runs.
 */
export function shaderMessages(source: unknown): ShaderMessage[] {
  return engine ? engine.messages(source) : [{ line: null, driver: STILL_LOADING, explanation: null }];
}
