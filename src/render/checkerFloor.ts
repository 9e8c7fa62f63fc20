/**
 * A checkerboard floor in the camera's image (the screen view), to see
 * perspective-correct interpolation: the GPU interpolates every varying as
 * a/w and 1/w and divides, so the checks shrink with distance as they
 * should. The affine version interpolates in screen space instead — passing
 * uv·w and w lets the division cancel the correction — and the checks bend
 * along each triangle's diagonal.
 */
import { BufferAttribute, BufferGeometry, DoubleSide, Matrix4, Mesh, ShaderMaterial } from 'three';

export type CheckerMode = 'off' | 'correct' | 'affine';

const vertexShader = /* glsl */ `
uniform mat4 glClipFromWorld;
uniform float affine;
attribute vec2 checkerUv;
varying vec3 vUvw;
void main() {
  gl_Position = glClipFromWorld * vec4(position, 1.0);
  // Affine: hand the GPU uv·w and w; its perspective-correct interpolation of both, divided, is screen-linear.
  float w = affine > 0.5 ? gl_Position.w : 1.0;
  vUvw = vec3(checkerUv * w, w);
}
`;
const fragmentShader = /* glsl */ `
varying vec3 vUvw;
void main() {
  vec2 uv = vUvw.xy / vUvw.z;
  float c = mod(floor(uv.x) + floor(uv.y), 2.0);
  gl_FragColor = vec4(mix(vec3(0.16, 0.18, 0.22), vec3(0.93, 0.94, 0.96), c), 1.0);
}
`;

/** A square floor at height y, two triangles, 8 checks a side. */
export function createCheckerFloor(size = 16, y = -1.25, checks = 8): Mesh<BufferGeometry, ShaderMaterial> {
  const h = size / 2;
  const g = new BufferGeometry();
  g.setAttribute(
    'position',
    new BufferAttribute(new Float32Array([-h, y, -h, h, y, -h, h, y, h, -h, y, -h, h, y, h, -h, y, h]), 3),
  );
  g.setAttribute(
    'checkerUv',
    new BufferAttribute(new Float32Array([0, 0, checks, 0, checks, checks, 0, 0, checks, checks, 0, checks]), 2),
  );
  const m = new Mesh(
    g,
    new ShaderMaterial({
      vertexShader,
      fragmentShader,
      side: DoubleSide,
      uniforms: { glClipFromWorld: { value: new Matrix4() }, affine: { value: 0 } },
    }),
  );
  m.frustumCulled = false;
  m.visible = false;
  return m;
}
