/**
 * The GPU that runs the student's vertex shader, as the state sees it: the
 * render layer registers one (src/render/shaderRun.ts) before the first
 * document is read, so that a document's shader is compiled before it is
 * accepted, and the store takes its gl_Position from it. Without one (no
 * WebGL 2, the unit tests) a shader is checked as text only, and the matrices
 * make the picture.
 */
import type { ReadonlySignal } from '@preact/signals-core';
import type { Mat4 } from '../core/mat4';
import { explainShaderLog, sourceMessages, type ShaderMessage } from '../core/vertexShader';

/** The page's matrices, as the shader's uniforms of three.js's names. */
export interface ShaderUniforms {
  modelMatrix: Mat4;
  viewMatrix: Mat4;
  projectionMatrix: Mat4;
}

export interface ShaderEngine {
  /** Compile and link the source (kept for the next run): the driver's log, '' when it links. */
  compile(source: string): string;
  /**
   * gl_Position of every vertex (xyz after xyz), x y z w each, from the shader
   * with these uniforms; the same array again while nothing it depends on
   * changed. Null when the GPU cannot run it just now (its context is lost).
   */
  run(source: string, vertices: Float64Array, uniforms: ShaderUniforms): Float32Array | null;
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
 * Empty: it runs.
 */
export function shaderMessages(source: unknown): ShaderMessage[] {
  const before = sourceMessages(source);
  if (before.length || !engine) return before;
  const log = engine.compile(source as string);
  return log ? explainShaderLog(log, source as string) : [];
}
