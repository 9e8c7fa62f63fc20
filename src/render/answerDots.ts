/**
 * A live class's answers to "where does the vertex land?" as round dots in
 * the screen view's window coordinates, one draw call: the pixels the
 * students gave (one colour until the answer is revealed, then right or
 * wrong), the right pixel as a ring, and the one answer the teacher shows
 * the class as a wider ring of its own. Its own chunk: only a class needs it.
 */
import { BufferAttribute, BufferGeometry, Color, Points, ShaderMaterial } from 'three';
import type { AnswerDot } from '../core/practice/classAnswers';
import { palette, pixelRatio } from './theme';

/** The colours of the marks (given, right, wrong), the ring's is the views' line colour; sizes in CSS px. */
const COLORS = { given: '#2563eb', right: '#15803d', wrong: '#c2410c', shown: '#9333ea' } as const;
const SIZE = 11,
  RING = 22,
  SHOWN = 30;

export class AnswerDots extends Points<BufferGeometry, ShaderMaterial> {
  constructor() {
    super(
      new BufferGeometry(),
      new ShaderMaterial({
        uniforms: { scale: { value: pixelRatio() } },
        vertexShader:
          'attribute vec3 color; attribute float size; uniform float scale; varying vec3 vColor; varying float vRing; ' +
          'void main() { vColor = color; vRing = size > 15.0 ? 1.0 : 0.0; gl_PointSize = size * scale; gl_Position ' +
          '= projectionMatrix * modelViewMatrix * vec4(position, 1.0); }',
        // A disc, or (the right pixel) a ring: what lies outside is not drawn.
        fragmentShader:
          'varying vec3 vColor; varying float vRing; void main() { float r = length(gl_PointCoord - 0.5) * 2.0; if (r ' +
          '> 1.0 || (vRing > 0.5 && r < 0.7)) discard; gl_FragColor = vec4(vColor, 1.0); }',
        depthTest: false,
        depthWrite: false,
      }),
    );
    this.renderOrder = 20;
    this.frustumCulled = false;
  }

  /** Show these dots (window x, y), the rings last, on top: the right pixel's, then the answer shown. */
  set(dots: readonly AnswerDot[]): void {
    const order = (d: AnswerDot) => (d.mark === 'shown' ? 2 : d.mark === 'answer' ? 1 : 0);
    const sorted = [...dots].sort((a, b) => order(a) - order(b));
    const position = new Float32Array(sorted.length * 3),
      color = new Float32Array(sorted.length * 3),
      size = new Float32Array(sorted.length);
    const c = new Color();
    sorted.forEach((d, i) => {
      position.set([d.at[0], d.at[1], 0.02], 3 * i);
      c.set(d.mark === 'answer' ? palette.line : COLORS[d.mark]).convertLinearToSRGB(); // (the raw sRGB value the shader writes)
      color.set([c.r, c.g, c.b], 3 * i);
      size[i] = d.mark === 'shown' ? SHOWN : d.mark === 'answer' ? RING : SIZE;
    });
    this.geometry.dispose();
    this.geometry = new BufferGeometry();
    this.geometry.setAttribute('position', new BufferAttribute(position, 3));
    this.geometry.setAttribute('color', new BufferAttribute(color, 3));
    this.geometry.setAttribute('size', new BufferAttribute(size, 1));
    this.visible = sorted.length > 0;
  }

  override dispose(): void {
    this.geometry.dispose();
    this.material.dispose();
  }
}
