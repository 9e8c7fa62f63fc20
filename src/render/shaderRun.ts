/**
 * The student's vertex shader, run for real: compiled by the browser's WebGL 2
 * in a context of its own, and run over the model's vertices with transform
 * feedback, which captures each vertex's gl_Position itself
 * (transformFeedbackVaryings(['gl_Position'])), so the student's source
 * needs no output of its own. Nothing is drawn (RASTERIZER_DISCARD).
 *
 * Its own context, apart from the views': a shader that makes the GPU reset
 * it, or a context the browser takes back, costs this context only. No
 * shader runs after that until the student says so (`resume`): a shader that
 * made the GPU give up would make it give up again, in a loop. The views draw
 * the matrices' picture meanwhile, and the page is told why (`stopped`).
 *
 * Every new source is run once over a few vertices before it is taken
 * (`problem`): one that takes longer than TRIAL_MS is refused, so that a
 * slow shader from a link or a class never reaches the whole model.
 * Raw WebGL 2, not three.js: one program, one draw.
 */
import { signal } from '@preact/signals-core';
import { identity } from '../core/math/mat4';
import type { ShaderEngine, ShaderUniforms } from '../state/shaderEngine';
import { messagesOf, messagesText } from '../core/shader/messages';
import { clipBox, drawnClip, sameAsMatrices, shownAt } from '../core/shader/output';

/** The fragment shader beside the student's: never run (the rasterizer discards everything). */
const FRAGMENT = '#version 300 es\nprecision mediump float;\nout vec4 color;\nvoid main() { color = vec4(0.0); }\n';
/** How many compiled programs are kept (the editor goes back and forth between a few). */
const KEPT_PROGRAMS = 8;
/** The longest a source's trial run may take (ms), over TRIAL_VERTICES: the default takes well under 1 ms. */
export const TRIAL_MS = 250;
/** The trial's input: the corners of the cube from (−1, −1, −1) to (1, 1, 1). */
const TRIAL_VERTICES = Float64Array.from({ length: 24 }, (_, i) => ((Math.floor(i / 3) >> (i % 3)) & 1 ? 1 : -1));
/** The trial's uniforms: the identity, three times. */
const TRIAL_UNIFORMS: ShaderUniforms = {
  modelMatrix: identity(),
  viewMatrix: identity(),
  projectionMatrix: identity(),
};

interface Compiled {
  program: WebGLProgram | null;
  log: string;
  position: number;
  uniforms: Record<keyof ShaderUniforms, WebGLUniformLocation | null>;
}

interface Gpu {
  gl: WebGL2RenderingContext;
  programs: Map<string, Compiled>;
  /** The model's vertices (`inputOf`), and the trial's own, so that a trial does not send the model again. */
  input: WebGLBuffer;
  trialInput: WebGLBuffer;
  /** The vertices the input buffer holds. */
  inputOf: Float64Array | null;
  output: WebGLBuffer;
  outputBytes: number;
  feedback: WebGLTransformFeedback;
  vao: WebGLVertexArrayObject;
}

/** Compile and link a vertex shader beside FRAGMENT, gl_Position captured by transform feedback; or its log. */
function compileProgram(gl: WebGL2RenderingContext, source: string): Compiled {
  const none: Compiled = {
    program: null,
    log: '',
    position: -1,
    uniforms: { modelMatrix: null, viewMatrix: null, projectionMatrix: null },
  };
  const vs = gl.createShader(gl.VERTEX_SHADER)!;
  gl.shaderSource(vs, source);
  gl.compileShader(vs);
  let result: Compiled;
  if (!gl.getShaderParameter(vs, gl.COMPILE_STATUS)) {
    result = { ...none, log: gl.getShaderInfoLog(vs) || 'ERROR: the shader did not compile.' };
  } else {
    const fs = gl.createShader(gl.FRAGMENT_SHADER)!;
    gl.shaderSource(fs, FRAGMENT);
    gl.compileShader(fs);
    const program = gl.createProgram();
    gl.attachShader(program, vs);
    gl.attachShader(program, fs);
    gl.transformFeedbackVaryings(program, ['gl_Position'], gl.SEPARATE_ATTRIBS);
    gl.linkProgram(program);
    gl.deleteShader(fs);
    if (!gl.getProgramParameter(program, gl.LINK_STATUS)) {
      result = { ...none, log: gl.getProgramInfoLog(program) || 'ERROR: the shader did not link.' };
      gl.deleteProgram(program);
    } else {
      result = {
        program,
        log: '',
        position: gl.getAttribLocation(program, 'position'),
        uniforms: {
          modelMatrix: gl.getUniformLocation(program, 'modelMatrix'),
          viewMatrix: gl.getUniformLocation(program, 'viewMatrix'),
          projectionMatrix: gl.getUniformLocation(program, 'projectionMatrix'),
        },
      };
    }
  }
  gl.deleteShader(vs);
  return result;
}

/**
 * One run of a compiled program over `vertices`, the rasterizer off: each
 * vertex's gl_Position captured by transform feedback and read back, x y z w
 * per vertex; null when the context was lost meanwhile.
 */
function feedbackRun(
  g: Gpu,
  c: Compiled,
  vertices: Float64Array,
  uniforms: ShaderUniforms,
  trial: boolean,
): Float32Array | null {
  const gl = g.gl;
  const n = vertices.length / 3;
  gl.useProgram(c.program);
  gl.bindVertexArray(g.vao);
  if (!trial && g.inputOf !== vertices) {
    gl.bindBuffer(gl.ARRAY_BUFFER, g.input);
    gl.bufferData(gl.ARRAY_BUFFER, new Float32Array(vertices), gl.STATIC_DRAW);
    g.inputOf = vertices;
  }
  // (Each program may put position at another location: it is pointed at again for each run.)
  for (let k = 0; k < 16; k++) gl.disableVertexAttribArray(k);
  if (c.position >= 0) {
    gl.bindBuffer(gl.ARRAY_BUFFER, trial ? g.trialInput : g.input);
    gl.enableVertexAttribArray(c.position);
    gl.vertexAttribPointer(c.position, 3, gl.FLOAT, false, 0, 0);
  }
  for (const name of ['modelMatrix', 'viewMatrix', 'projectionMatrix'] as const)
    if (c.uniforms[name]) gl.uniformMatrix4fv(c.uniforms[name], false, Float32Array.from(uniforms[name]));
  const bytes = 16 * n;
  if (g.outputBytes !== bytes) {
    gl.bindBuffer(gl.TRANSFORM_FEEDBACK_BUFFER, g.output);
    gl.bufferData(gl.TRANSFORM_FEEDBACK_BUFFER, bytes, gl.STREAM_READ);
    gl.bindBuffer(gl.TRANSFORM_FEEDBACK_BUFFER, null);
    g.outputBytes = bytes;
  }
  gl.enable(gl.RASTERIZER_DISCARD);
  gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, g.feedback);
  gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, g.output);
  gl.beginTransformFeedback(gl.POINTS);
  gl.drawArrays(gl.POINTS, 0, n);
  gl.endTransformFeedback();
  gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, null);
  gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, null);
  gl.disable(gl.RASTERIZER_DISCARD);
  const result = new Float32Array(4 * n);
  gl.bindBuffer(gl.COPY_READ_BUFFER, g.output);
  gl.getBufferSubData(gl.COPY_READ_BUFFER, 0, result);
  gl.bindBuffer(gl.COPY_READ_BUFFER, null);
  gl.bindVertexArray(null);
  return gl.isContextLost() ? null : result;
}

export function createShaderEngine(): ShaderEngine {
  const generation = signal(0);
  const stopped = signal<string | null>(null);
  /** How long each source's trial run took (ms), or null when it did not run (it did not compile, or no GPU). */
  const trials = new Map<string, number | null>();
  let gpu: Gpu | null = null;
  let unavailable = false;
  /** The last run: the same inputs give the same array back. */
  let last: { source: string; vertices: Float64Array; uniforms: number[]; result: Float32Array } | null = null;

  function start(): Gpu | null {
    if (unavailable || typeof document === 'undefined') return null;
    const canvas = document.createElement('canvas');
    canvas.width = canvas.height = 1;
    const gl = canvas.getContext('webgl2', { antialias: false, depth: false, stencil: false, alpha: false });
    if (!gl) {
      unavailable = true;
      return null;
    }
    canvas.addEventListener('webglcontextlost', (e) => {
      e.preventDefault();
      if (gpu?.gl !== gl) return;
      gpu = null;
      last = null;
      trials.clear();
      stopped.value =
        'The GPU stopped the context your shader ran in (it reset, or the browser took it back). The views show the ' +
        'matrices’ picture until you run the shader again.';
      generation.value++;
    });
    const vao = gl.createVertexArray();
    const feedback = gl.createTransformFeedback();
    const input = gl.createBuffer();
    const output = gl.createBuffer();
    const trialInput = gl.createBuffer();
    gl.bindBuffer(gl.ARRAY_BUFFER, trialInput);
    gl.bufferData(gl.ARRAY_BUFFER, new Float32Array(TRIAL_VERTICES), gl.STATIC_DRAW);
    return { gl, programs: new Map(), input, trialInput, inputOf: null, output, outputBytes: 0, feedback, vao };
  }

  const ready = (): Gpu | null => (gpu ??= start());

  function compiled(g: Gpu, source: string): Compiled {
    const kept = g.programs.get(source);
    if (kept) {
      g.programs.delete(source); // (most recent last)
      g.programs.set(source, kept);
      return kept;
    }
    const result = compileProgram(g.gl, source);
    g.programs.set(source, result);
    while (g.programs.size > KEPT_PROGRAMS) {
      const [oldest, c] = g.programs.entries().next().value!;
      if (c.program) g.gl.deleteProgram(c.program);
      g.programs.delete(oldest);
    }
    return result;
  }

  function run(source: string, vertices: Float64Array, uniforms: ShaderUniforms): Float32Array | null {
    if (stopped.peek() !== null) return null;
    const flat = [...uniforms.modelMatrix, ...uniforms.viewMatrix, ...uniforms.projectionMatrix];
    if (last && last.source === source && last.vertices === vertices && last.uniforms.every((x, i) => x === flat[i]))
      return last.result;
    const g = ready();
    if (!g) return null;
    const c = compiled(g, source);
    if (!c.program) return null;
    const trial = vertices === TRIAL_VERTICES;
    const result = feedbackRun(g, c, vertices, uniforms, trial);
    if (result === null) return null;
    if (!trial) last = { source, vertices, uniforms: flat, result };
    return result;
  }

  const messages = (source: unknown) =>
    messagesOf(source, (s) => {
      const g = ready();
      return g ? compiled(g, s).log : '';
    });
  /** Why a source that compiles may not be taken: its trial run over a few vertices took too long (null: it may). */
  function slow(source: string): string | null {
    if (!trials.has(source)) {
      // (The run reads gl_Position back: the time is the GPU's work, not only its queueing. A run over the bound is
      // timed once more, and the quicker counts: a GPU busy with the views' frame must not make a quick shader slow.)
      let ms: number | null = null;
      for (let k = 0; k < 2 && (ms === null || ms > TRIAL_MS); k++) {
        const t0 = performance.now();
        if (run(source, TRIAL_VERTICES, TRIAL_UNIFORMS) === null) break;
        ms = Math.min(ms ?? Infinity, performance.now() - t0);
      }
      trials.set(source, ms);
    }
    const ms = trials.get(source);
    return ms != null && ms > TRIAL_MS
      ? `This shader took ${Math.round(ms)} ms over ${TRIAL_VERTICES.length / 3} vertices (at most ${TRIAL_MS}): over ` +
          `the whole model it would stall the page, so it is not run.`
      : null;
  }
  return {
    messages,
    problem: (source) => messagesText(messages(source)) ?? (typeof source === 'string' ? slow(source) : null),
    lay: drawnClip,
    box: clipBox,
    shown: shownAt,
    run,
    agrees: (clip, model, clipFromObject) => sameAsMatrices(clip, model, clipFromObject),
    generation,
    stopped,
    resume() {
      if (stopped.peek() === null) return;
      stopped.value = null;
      generation.value++;
    },
  };
}
