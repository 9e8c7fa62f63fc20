/**
 * The vertex shader a student writes: GLSL ES 3.00 with three.js's names,
 *
 *   uniform mat4 modelMatrix, viewMatrix, projectionMatrix;   (M, V, P)
 *   in vec3 position;                                          (p, object space)
 *   gl_Position = projectionMatrix * viewMatrix * modelMatrix * vec4(position, 1.0);
 *
 * so that gl_Position = P · V · M · (p, 1) is the clip position (docs/pipeline.md).
 * Pure. What the first frame needs: the default source, and whether a
 * shader's output is the matrices' own. The checks and the driver's messages
 * told in a student's words are in messages.ts, the one-click shaders
 * in presets.ts; the GPU runs it (src/render/shaderRun.ts).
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

/** A message about the shader: the line it is on (1-based; null for the whole shader), the driver's words, and ours. */
export interface ShaderMessage {
  line: number | null;
  /** The driver's message, as it gave it (without its `ERROR: 0:5:` prefix). */
  driver: string;
  /** What it means, in a student's words (null: the driver's words are all there is). */
  explanation: string | null;
}

/** A message in words: ours first where we have them, then the driver's own in brackets. */
export const shaderMessageText = (m: ShaderMessage): string =>
  m.explanation ? `${m.explanation} (${m.driver})` : m.driver;
