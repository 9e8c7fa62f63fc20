/**
 * The vertex shader a student writes: GLSL ES 3.00 with three.js's names,
 *
 *   uniform mat4 modelMatrix, viewMatrix, projectionMatrix;   (M, V, P)
 *   in vec3 position;                                          (p, object space)
 *   gl_Position = projectionMatrix * viewMatrix * modelMatrix * vec4(position, 1.0);
 *
 * so that gl_Position = P · V · M · (p, 1) is the clip position (PIPELINE.md).
 * Pure: the source, the classic mistakes as sources of their own, the checks
 * made before the driver sees a source, and the driver's messages told in a
 * student's words, on the student's own line. The GPU runs it (src/render).
 */

/** The most a source may have, in bytes of UTF-8 (a link carries it). */
export const MAX_SHADER_BYTES = 16 * 1024;

/** A whole vertex shader whose main() is `body` (its lines indented by two spaces). */
export function shaderWithBody(body: string): string {
  return `#version 300 es
uniform mat4 modelMatrix, viewMatrix, projectionMatrix;
in vec3 position;

void main() {
${body
  .split('\n')
  .map((l) => `  ${l}`)
  .join('\n')}
}
`;
}

/** The shader the page runs unless the student writes another: P · V · M · (p, 1). */
export const DEFAULT_VERTEX_SHADER = shaderWithBody(
  'gl_Position = projectionMatrix * viewMatrix * modelMatrix * vec4(position, 1.0);',
);

/**
 * A shader to try with one click: what it does, and what its picture is:
 * `right` (P · V · M · (p, 1), written some way), `mistake` (a classic bug
 * of a first WebGL program), `effect` (something no matrix can do, on purpose).
 */
export interface ShaderPreset {
  id: string;
  title: string;
  /** One line: what the shader does differently, and what it does to the picture. */
  explanation: string;
  source: string;
  kind: 'right' | 'mistake' | 'effect';
}

export const SHADER_PRESETS: readonly ShaderPreset[] = [
  {
    id: 'default',
    title: 'P · V · M · p',
    explanation: 'The product right to left: the model matrix acts first, the projection last.',
    source: DEFAULT_VERTEX_SHADER,
    kind: 'right',
  },
  {
    id: 'regrouped',
    title: '(P · V) · (M · p)',
    explanation:
      'Looks different, and is right: a matrix product may be grouped any way (it is associative), as long as the order stays.',
    source: shaderWithBody('gl_Position = (projectionMatrix * viewMatrix) * (modelMatrix * vec4(position, 1.0));'),
    kind: 'right',
  },
  {
    id: 'wrong-order',
    title: 'M · V · P · p',
    explanation:
      'The product in the wrong order: the projection acts first, on object coordinates, and the modeling matrix last (matrices do not commute).',
    source: shaderWithBody('gl_Position = modelMatrix * viewMatrix * projectionMatrix * vec4(position, 1.0);'),
    kind: 'mistake',
  },
  {
    id: 'w-zero',
    title: 'vec4(position, 0.0)',
    explanation:
      'w = 0 makes the position a direction: the translations of M and V drop out, and the division by w has nothing to divide by.',
    source: shaderWithBody('gl_Position = projectionMatrix * viewMatrix * modelMatrix * vec4(position, 0.0);'),
    kind: 'mistake',
  },
  {
    id: 'transposed-projection',
    title: 'transpose(projectionMatrix)',
    explanation:
      'M_projection as if uploaded transposed: its −1 moves from the bottom row into the last column, so w is no longer −z_view.',
    source: shaderWithBody(
      'gl_Position = transpose(projectionMatrix) * viewMatrix * modelMatrix * vec4(position, 1.0);',
    ),
    kind: 'mistake',
  },
  {
    id: 'no-projection',
    title: 'V · M · p, no projection',
    explanation:
      'The projection left out: view coordinates are taken as clip coordinates, w stays 1, and nothing shrinks with distance.',
    source: shaderWithBody('gl_Position = viewMatrix * modelMatrix * vec4(position, 1.0);'),
    kind: 'mistake',
  },
  {
    id: 'projection-only',
    title: 'P · p only',
    explanation:
      'Only the projection: the model is projected where it stands in object space, as if the camera sat at the origin looking down −z.',
    source: shaderWithBody('gl_Position = projectionMatrix * vec4(position, 1.0);'),
    kind: 'mistake',
  },
  {
    id: 'wave',
    title: 'a wave',
    explanation:
      'Each vertex is lifted by 0.2 · sin(4x) in object space before the matrices act: no matrix bends a straight edge, a shader can (the more vertices, the smoother the wave).',
    source: shaderWithBody(
      'vec3 p = position;\np.y += 0.2 * sin(4.0 * p.x);\ngl_Position = projectionMatrix * viewMatrix * modelMatrix * vec4(p, 1.0);',
    ),
    kind: 'effect',
  },
  {
    id: 'fisheye',
    title: 'a fisheye',
    explanation:
      'Each point is pushed out along its own line of sight by its distance from the view axis, in view space: lines bend as in a fisheye lens, which no 4 × 4 matrix can do.',
    source: shaderWithBody(
      'vec4 v = viewMatrix * modelMatrix * vec4(position, 1.0);\nfloat r = length(v.xy) / -v.z;\nv.xy *= 1.0 + 0.6 * r * r;\ngl_Position = projectionMatrix * v;',
    ),
    kind: 'effect',
  },
];

/** Why a source cannot be run, before the driver sees it (null: it may be compiled). */
export function shaderSourceProblem(source: unknown): string | null {
  if (typeof source !== 'string') return 'The shader must be text.';
  const bytes = new TextEncoder().encode(source).length;
  if (bytes > MAX_SHADER_BYTES) return `The shader is ${bytes} bytes; it may have ${MAX_SHADER_BYTES} at most (16 kB).`;
  // (Control characters other than tab and line breaks are never GLSL; a link could carry them.)
  for (const ch of source) {
    const code = ch.charCodeAt(0);
    if ((code < 32 && ch !== '\t' && ch !== '\n' && ch !== '\r') || code === 127)
      return `The shader holds a control character (code ${code}), which GLSL does not allow.`;
  }
  return null;
}

/**
 * What stops a source before the driver sees it, each on its line: its size
 * or text (shaderSourceProblem), and loops. A loop is refused because one
 * that runs too long stalls the GPU, and with it every view of the page; a
 * vertex shader for gl_Position needs none, and without loops the work per
 * vertex is bounded by the source's length.
 */
export function sourceMessages(source: unknown): ShaderMessage[] {
  const problem = shaderSourceProblem(source);
  if (problem !== null) return [{ line: null, driver: problem, explanation: null }];
  const text = withoutComments(source as string);
  const out: ShaderMessage[] = [];
  for (const m of text.matchAll(/\b(for|while|do)\b/g)) {
    const line = text.slice(0, m.index).split('\n').length;
    out.push({
      line,
      driver: `'${m[1]}' : loops are not run on this page`,
      explanation:
        'A loop that runs too long would stall the GPU, and every view with it, so this page runs shaders without loops; gl_Position needs none.',
    });
  }
  return out;
}

/** A message about the shader: the line it is on (1-based; null for the whole shader), the driver's words, and ours. */
export interface ShaderMessage {
  line: number | null;
  /** The driver's message, as it gave it (without its `ERROR: 0:5:` prefix). */
  driver: string;
  /** What it means, in a student's words (null: the driver's words are all there is). */
  explanation: string | null;
}

/** The source without its comments, each comment's line breaks kept (so that lines keep their numbers). */
function withoutComments(source: string): string {
  return source.replace(/\/\*[\s\S]*?\*\/|\/\/[^\n]*/g, (c) => c.replace(/[^\n]/g, ' '));
}

/** Whether the source assigns to gl_Position anywhere (comments left out). */
export const writesGlPosition = (source: string): boolean =>
  /\bgl_Position\s*(?:\.\s*[xyzw]+\s*)?(?:[-+*/]?=)(?!=)/.test(withoutComments(source));

/**
 * The driver's compile or link log, message by message, each with what it
 * means where that is known. The drivers the page meets (ANGLE's translator
 * behind Chromium, Firefox and WebKit) write `ERROR: 0:<line>: '<token>' : <message>`.
 * A shader that never writes gl_Position compiles; its link fails (the page
 * captures gl_Position), and that is told on the line of main().
 */
export function explainShaderLog(log: string, source: string): ShaderMessage[] {
  const out: ShaderMessage[] = [];
  for (const raw of log.split('\n')) {
    const text = raw.trim();
    if (!text) continue;
    const m = /^(?:ERROR|WARNING):\s*(-?\d+):(-?\d+):\s*(.*)$/.exec(text);
    const line = m && Number(m[2]) > 0 ? Number(m[2]) : null;
    const driver = m ? m[3]! : text;
    out.push({ line, driver, explanation: null });
  }
  // Each line told once, by the most telling rule any of its messages matches.
  const byLine = new Map<number | null, ShaderMessage[]>();
  for (const msg of out) byLine.set(msg.line, [...(byLine.get(msg.line) ?? []), msg]);
  for (const [line, msgs] of byLine) {
    for (const rule of RULES) {
      const hit = msgs.find((msg) => rule.test.test(msg.driver));
      if (!hit) continue;
      hit.explanation = rule.say(/^'([^']*)'/.exec(hit.driver)?.[1] ?? '', line);
      break;
    }
  }
  // A link message has no line: one about gl_Position is put on the line of main().
  for (const msg of out) if (msg.line === null && /gl_Position/.test(msg.driver)) msg.line = mainLine(source);
  return out;
}

/** The line of `void main`, for a message about the whole of main(). */
const mainLine = (source: string): number | null => {
  const i = withoutComments(source).search(/\bvoid\s+main\s*\(/);
  return i < 0 ? null : source.slice(0, i).split('\n').length;
};

/**
 * What a driver's message means, most telling first: where one line has
 * several messages (a vec3 given to gl_Position is a "dimension mismatch"
 * and a "cannot convert"), the line is told by the first rule any of them matches.
 */
const RULES: readonly { test: RegExp; say(quoted: string, line: number | null): string }[] = [
  {
    test: /undeclared identifier/,
    say: (q) =>
      `“${q}” is not declared: check its spelling. The shader has modelMatrix, viewMatrix, projectionMatrix and position; a name of your own needs a declaration first, such as vec4 ${q || 'p'} = …;`,
  },
  {
    test: /3-component vector of float' to 'out highp 4-component vector of float'/,
    say: () =>
      'gl_Position is a vec4 (x, y, z, w), and this is a vec3: give it its w, vec4(position, 1.0) for a point.',
  },
  {
    test: /wrong operand types.*3-component/,
    say: () => 'A mat4 multiplies a vec4, not a vec3: make the point four long first, vec4(position, 1.0).',
  },
  {
    test: /wrong operand types.*'(?:const )?int'/,
    say: () => 'GLSL does not mix whole numbers and floats: write 2.0, not 2.',
  },
  {
    test: /Transform feedback varying gl_Position does not exist/,
    say: () =>
      'gl_Position is never written: main() must set it (gl_Position = …;), or the GPU has no position for the vertex.',
  },
  {
    test: /Missing main/,
    say: () => 'There is no main(): a vertex shader runs its void main() { … } for each vertex.',
  },
  {
    test: /'(?:attribute|varying)' : Illegal use of reserved word/,
    say: (q) => `GLSL ES 3.00 has no ${q}: an input of the vertex is “in”, an output to the fragment shader “out”.`,
  },
  {
    test: /no matching overloaded function found/,
    say: (q) =>
      `${q}() does not take these arguments here (or does not exist in GLSL ES 3.00): check its name and its arguments' types.`,
  },
  {
    test: /dimension mismatch|cannot convert from/,
    say: () => 'The two sides have different types: a mat4 times a vec4 is a vec4, and gl_Position takes a vec4.',
  },
  {
    test: /syntax error/,
    say: (_q, line) =>
      line && line > 1
        ? `GLSL could not read this line: often a ; missing at the end of the line before (line ${line - 1}), or a bracket left open.`
        : 'GLSL could not read this line: a ; or a bracket may be missing.',
  },
];

/**
 * Whether the shader's gl_Position is P · V · M · (p, 1) at every vertex
 * (xyz after xyz in `vertices`, x y z w per vertex in `clip`), within
 * `tolerance` relative to the largest clip coordinate: a shader written
 * another way that does the same (the regrouped product) is the matrices'
 * picture; any other is the shader's own.
 */
export function sameAsMatrices(
  clip: ArrayLike<number>,
  vertices: ArrayLike<number>,
  clipFromObject: ArrayLike<number>,
  tolerance = 1e-5,
): boolean {
  const m = clipFromObject;
  const n = vertices.length / 3;
  let scale = 0,
    worst = 0;
  for (let i = 0; i < n; i++) {
    const x = vertices[3 * i]!,
      y = vertices[3 * i + 1]!,
      z = vertices[3 * i + 2]!;
    for (let r = 0; r < 4; r++) {
      const want = m[r]! * x + m[4 + r]! * y + m[8 + r]! * z + m[12 + r]!;
      const got = clip[4 * i + r]!;
      if (!Number.isFinite(got)) return false;
      scale = Math.max(scale, Math.abs(want));
      worst = Math.max(worst, Math.abs(got - want));
    }
  }
  return worst <= tolerance * Math.max(scale, 1e-30);
}
