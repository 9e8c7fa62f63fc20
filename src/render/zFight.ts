/**
 * The z-fighting demonstration in the camera's image: two surfaces a hair
 * apart (δ = 10⁻⁵ of their distance) far down the view volume, the farther
 * one drawn first. Where the depth buffer cannot tell them apart the farther
 * one shows through in stripes; a larger n gives the far depths more
 * precision and the stripes go (see the depth panel's Δz).
 */
import { BufferAttribute, BufferGeometry, Color, DoubleSide, Group, Matrix4, Mesh, ShaderMaterial } from 'three';
import type { Vec3 } from '../core/math/mat4';
import { ZFIGHT_SEPARATION } from '../core/volume/depth';

export const ZFIGHT_FRONT = '#f59e0b';
export const ZFIGHT_BACK = '#7c3aed';

const vertexShader = /* glsl */ `
uniform mat4 glClipFromView;
void main() { gl_Position = glClipFromView * vec4(position, 1.0); }
`;
const fragmentShader = /* glsl */ `
uniform vec3 color;
void main() { gl_FragColor = vec4(color, 1.0); }
`;

function surface(color: string, order: number): Mesh<BufferGeometry, ShaderMaterial> {
  const m = new Mesh(
    new BufferGeometry(),
    new ShaderMaterial({
      vertexShader,
      fragmentShader,
      side: DoubleSide,
      uniforms: { glClipFromView: { value: new Matrix4() }, color: { value: new Color(color).convertLinearToSRGB() } },
    }),
  );
  m.frustumCulled = false;
  m.renderOrder = order;
  return m;
}

export class ZFightDemo extends Group {
  private readonly back = surface(ZFIGHT_BACK, 1);
  private readonly front = surface(ZFIGHT_FRONT, 2);
  constructor() {
    super();
    this.add(this.back, this.front);
    this.visible = false;
  }
  /**
   * Place both surfaces from the view volume's corners in view space (near
   * face 0–3, far face 4–7): a band across the upper image, tilted from 60 %
   * to 95 % of the way to the far face.
   */
  update(corners: readonly Vec3[], glClipFromView: Matrix4): void {
    const lerp = (a: Vec3, b: Vec3, t: number): Vec3 => [
      a[0] + (b[0] - a[0]) * t,
      a[1] + (b[1] - a[1]) * t,
      a[2] + (b[2] - a[2]) * t,
    ];
    // On the near and far faces: 0 (−x, −y), 1 (+x, −y), 2 (−x, +y), 3 (+x, +y).
    const at = (u: number, v: number, depth: number): Vec3 => {
      const near = lerp(lerp(corners[0]!, corners[1]!, u), lerp(corners[2]!, corners[3]!, u), v);
      const far = lerp(lerp(corners[4]!, corners[5]!, u), lerp(corners[6]!, corners[7]!, u), v);
      return lerp(near, far, depth);
    };
    const quad = [
      at(0.15, 0.62, 0.6),
      at(0.85, 0.62, 0.6),
      at(0.85, 0.9, 0.95),
      at(0.15, 0.62, 0.6),
      at(0.85, 0.9, 0.95),
      at(0.15, 0.9, 0.95),
    ];
    // The back surface: each point pushed away from the eye by δ of its distance.
    const pushed = quad.map(
      (p) => [p[0] * (1 + ZFIGHT_SEPARATION), p[1] * (1 + ZFIGHT_SEPARATION), p[2] * (1 + ZFIGHT_SEPARATION)] as Vec3,
    );
    for (const [mesh, pts] of [
      [this.front, quad],
      [this.back, pushed],
    ] as const) {
      mesh.geometry.dispose();
      mesh.geometry = new BufferGeometry();
      mesh.geometry.setAttribute('position', new BufferAttribute(Float32Array.from(pts.flat()), 3));
      mesh.material.uniforms.glClipFromView!.value.copy(glClipFromView);
    }
  }
  override dispose(): void {
    for (const m of [this.back, this.front]) {
      m.geometry.dispose();
      m.material.dispose();
    }
  }
}
