/**
 * Small drawing pieces shared by the views: line sets whose points are
 * rewritten when the pipeline changes, text labels (CSS2D, crisp at any
 * size), the model's geometry, and the axes triad.
 */
import { BufferAttribute, BufferGeometry, Float32BufferAttribute, Group, LineBasicMaterial, LineSegments, type ColorRepresentation } from 'three';
import { CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';
import type { Model } from '../core/models';

export type P3 = readonly [number, number, number];

/** Line segments given as pairs of points; `set` rewrites them in place (the count may change). */
export class Lines extends LineSegments<BufferGeometry, LineBasicMaterial> {
  constructor(color: ColorRepresentation, opts: { opacity?: number } = {}) {
    const opacity = opts.opacity ?? 1;
    super(new BufferGeometry(), new LineBasicMaterial({ color, transparent: opacity < 1, opacity, depthWrite: opacity === 1 }));
    this.frustumCulled = false;
  }
  set(points: readonly P3[]): void {
    const pos = this.geometry.getAttribute('position') as BufferAttribute | undefined;
    if (pos && pos.count === points.length) {
      points.forEach((p, i) => pos.setXYZ(i, p[0], p[1], p[2]));
      pos.needsUpdate = true;
    } else {
      this.geometry.setAttribute('position', new Float32BufferAttribute(points.flatMap((p) => [...p]), 3));
    }
    this.geometry.computeBoundingSphere();
  }
  override dispose(): void {
    this.geometry.dispose();
    this.material.dispose();
  }
}

/** Segments along the edges of a box given by 8 corners (bit 0 → x, bit 1 → y, bit 2 → z). */
export function boxSegments(corners: readonly P3[], edges: readonly (readonly [number, number])[]): P3[] {
  return edges.flatMap(([a, b]) => [corners[a]!, corners[b]!]);
}

/** A text label anchored at a 3D point; class names style it (see style.css). */
export function label(text: string, className: string): CSS2DObject {
  const el = document.createElement('div');
  el.className = `label ${className}`;
  el.textContent = text;
  const obj = new CSS2DObject(el);
  obj.center.set(0.5, 0.5);
  return obj;
}

export function setLabel(obj: CSS2DObject, text: string, at: P3): void {
  if (obj.element.textContent !== text) obj.element.textContent = text;
  obj.position.set(at[0], at[1], at[2]);
}

/** Non-indexed triangles with a per-corner `faceColor` attribute, ready for the model material. */
export function modelGeometry(model: Model): BufferGeometry {
  const n = model.triangles.length;
  const pos = new Float32Array(n * 3);
  const col = new Float32Array(n * 3);
  for (let k = 0; k < n; k++) {
    const v = model.triangles[k]!;
    pos.set(model.vertices.subarray(3 * v, 3 * v + 3), 3 * k);
    const t = Math.floor(k / 3);
    col.set(model.triangleColors.subarray(3 * t, 3 * t + 3), 3 * k);
  }
  const g = new BufferGeometry();
  g.setAttribute('position', new BufferAttribute(pos, 3));
  g.setAttribute('faceColor', new BufferAttribute(col, 3));
  return g;
}

/** The unit axes x, y, z. */
export const UNIT: readonly [P3, P3, P3] = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];

export const AXIS_COLORS = ['#d62828', '#1f9d3a', '#1f4fd6'] as const;

/**
 * An axes triad: three arrows from `origin` along the given directions, each
 * labelled. Directions and origin are in the view's space coordinates.
 */
export class Triad extends Group {
  private readonly lines: Lines[];
  private readonly labels: CSS2DObject[];
  constructor(names: readonly [string, string, string], className = 'axis') {
    super();
    this.lines = AXIS_COLORS.map((c) => new Lines(c));
    this.labels = names.map((n, i) => label(n, `${className} axis-${'xyz'[i]}`));
    this.add(...this.lines, ...this.labels);
  }
  set(origin: P3, dirs: readonly [P3, P3, P3], length: number, names?: readonly [string, string, string]): void {
    dirs.forEach((d, i) => {
      const tip: P3 = [origin[0] + d[0] * length, origin[1] + d[1] * length, origin[2] + d[2] * length];
      // Shaft plus a two-stroke arrow head in the plane of the axis and its neighbour.
      const e = dirs[(i + 1) % 3]!;
      const back = 0.12 * length, side = 0.05 * length;
      const head = (s: number): P3 => [tip[0] - d[0] * back + e[0] * side * s, tip[1] - d[1] * back + e[1] * side * s, tip[2] - d[2] * back + e[2] * side * s];
      this.lines[i]!.set([origin, tip, tip, head(1), tip, head(-1)]);
      const at: P3 = [origin[0] + d[0] * length * 1.14, origin[1] + d[1] * length * 1.14, origin[2] + d[2] * length * 1.14];
      setLabel(this.labels[i]!, names?.[i] ?? this.labels[i]!.element.textContent ?? '', at);
    });
  }
  override dispose(): void {
    this.lines.forEach((l) => l.dispose());
  }
}
