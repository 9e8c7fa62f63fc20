/**
 * The GPU that runs the student's vertex shader, as the state sees it: the
 * render layer registers one (src/render/shaderRun.ts, a chunk of its own),
 * right after the first frame, or before the first document is read when
 * that document has a shader, so that every shader is checked and compiled
 * before it is accepted; the store takes its gl_Position from it. Where WebGL 2
 * is missing, the engine checks a shader as text only and the matrices draw.
 */
import type { ReadonlySignal } from '@preact/signals-core';
import type { Mat4 } from '../core/mat4';
import type { ShaderMessage } from '../core/vertexShader';

/** The page's matrices, as the shader's uniforms of three.js's names. */
export interface ShaderUniforms {
  modelMatrix: Mat4;
  viewMatrix: Mat4;
  projectionMatrix: Mat4;
}

export interface ShaderEngine {
  /** Everything wrong with the source, each on its line, in words (src/core/shaderMessages.ts); empty: it runs. */
  messages(source: unknown): ShaderMessage[];
  /**
   * gl_Position of every vertex (xyz after xyz), x y z w each, from the shader
   * with these uniforms; the same array again while nothing it depends on
   * changed. Null when the GPU cannot run it just now (its context is lost).
   */
  run(source: string, vertices: Float64Array, uniforms: ShaderUniforms): Float32Array | null;
  /** Whether gl_Position (from `run`) is clipFromObject · (p, 1) at every vertex, within the GPU's precision (src/core/shaderOutput.ts). */
  agrees(clip: Float32Array, vertices: Float64Array, clipFromObject: Mat4): boolean;
  /** Goes up when the engine starts again (a lost context made anew): what was run must be run again. */
  readonly generation: ReadonlySignal<number>;
  /** Why the engine last started again, in words (null: it never had to). */
  readonly restarted: ReadonlySignal<string | null>;
}

let engine: ShaderEngine | null = null;

/** The render layer gives the page its engine (once, at the start). */
export function setShaderEngine(e: ShaderEngine | null): void {
  engine = e;
}

export const shaderEngine = (): ShaderEngine | null => engine;

/**
 * Everything wrong with a shader, each message on its line with what it means:
 * the checks made before the driver, then the driver's compile and link log.
 * Empty: it runs. Before the engine has come, no shader is taken.
 */
export function shaderMessages(source: unknown): ShaderMessage[] {
  return engine
    ? engine.messages(source)
    : [{ line: null, driver: 'The shader’s compiler is still loading; try again in a moment.', explanation: null }];
}
