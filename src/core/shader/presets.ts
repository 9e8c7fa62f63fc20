/** The shaders a student tries with one click: the classic mistakes, one right shader written another way, two effects no matrix makes. */
import { DEFAULT_VERTEX_SHADER, shaderWithBody } from './source';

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
      'The product in the wrong order: the projection acts first, on object coordinates, and the modeling matrix last ' +
      '(matrices do not commute).',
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
      'Each vertex is lifted by 0.2 · sin(4x) in object space before the matrices act: no matrix bends a straight ' +
      'edge, a shader can (the more vertices, the smoother the wave).',
    source: shaderWithBody(
      'vec3 p = position;\np.y += 0.2 * sin(4.0 * p.x);\ngl_Position = projectionMatrix * viewMatrix * modelMatrix * vec4(p, 1.0);',
    ),
    kind: 'effect',
  },
  {
    id: 'fisheye',
    title: 'a fisheye',
    explanation:
      'Each point is pushed out along its own line of sight by its distance from the view axis, in view space: lines ' +
      'bend as in a fisheye lens, which no 4 × 4 matrix can do.',
    source: shaderWithBody(
      'vec4 v = viewMatrix * modelMatrix * vec4(position, 1.0);\nfloat r = length(v.xy) / -v.z;\nv.xy *= 1.0 + 0.6 * ' +
        'r * r;\ngl_Position = projectionMatrix * v;',
    ),
    kind: 'effect',
  },
];
