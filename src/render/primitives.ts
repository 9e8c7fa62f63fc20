/**
 * Small drawing pieces shared by the views: line sets whose points are
 * rewritten when the pipeline changes, text labels (CSS2D, crisp at any
 * size), the model's geometry, and the axes triad.
 */
import type { ClippedMesh } from '../core/volume/clipMesh';
import {
  BufferAttribute,
  BufferGeometry,
  Color,
  Group,
  LineBasicMaterial,
  LineSegments,
  Points,
  PointsMaterial,
  Sphere,
  Vector3,
  type ColorRepresentation,
  type Mesh,
} from 'three';
import { CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';
import type { WideLines } from './wideLines';
import { setGeometry } from './buffers';
import { modelBounds, type Model } from '../core/models/models';
import { cornersOf } from './modelCorners';
import { palette } from './theme';
import { PRIORITY } from './labelLayer';

export type P3 = readonly [number, number, number];
/** A three.js vector as a point. */
export const toP3 = (v: { x: number; y: number; z: number }): P3 => [v.x, v.y, v.z];

/** The wide lines' chunk (wideLines.ts), once loaded; the line sets waiting for it; what to do when it comes. */
let wide: typeof import('./wideLines') | null = null;
let wideLoading = false;
const waitingForWide = new Set<LineSet>();
let onWideLoaded = (): void => {};
/** Called once the wide lines have come and the line sets that waited for them are drawn wide (the views draw again). */
export function whenWideLinesLoad(fn: () => void): void {
  onWideLoaded = fn;
}
function loadWide(set: LineSet): void {
  waitingForWide.add(set);
  if (wideLoading) return;
  wideLoading = true;
  void import('./wideLines').then((m) => {
    wide = m;
    waitingForWide.forEach((s) => {
      s.commit();
    });
    waitingForWide.clear();
    onWideLoaded();
  });
}

/**
 * All the line work of one view in one draw call: segments are added with a
 * colour between `begin()` and `commit()`, whenever the pipeline changes.
 * Faint lines are mixed towards the background instead of blended, so that
 * one opaque material serves them all. With a palette line width above 1 px
 * (the projector theme) the same segments are drawn as wide lines (drawn
 * thin until their chunk has loaded).
 */
export class LineSet extends Group {
  private points: number[] = [];
  private colors: number[] = [];
  private readonly thin = new LineSegments(new BufferGeometry(), new LineBasicMaterial({ vertexColors: true }));
  private wide: WideLines | null = null;
  private resolution: [number, number] = [1, 1];
  constructor(private readonly background: Color) {
    super();
    this.thin.frustumCulled = false;
    this.add(this.thin);
  }
  begin(): this {
    this.points = [];
    this.colors = [];
    return this;
  }
  /** Add segments (pairs of points) in one colour; `strength` < 1 fades it towards the background. */
  segments(segments: readonly P3[], color: ColorRepresentation, strength = 1): this {
    const c = new Color(color).lerp(this.background, 1 - strength);
    for (const p of segments) {
      this.points.push(p[0], p[1], p[2]);
      this.colors.push(c.r, c.g, c.b);
    }
    return this;
  }
  /**
   * Put the segments in. The same segments again change nothing: the buffers keep them (setGeometry,
   * setWideSegments), nothing is uploaded and the view's picture stays.
   */
  commit(): void {
    const width = palette.lineWidth;
    if (width > 1 && !wide) loadWide(this);
    const drawWide = width > 1 && wide !== null;
    this.thin.visible = !drawWide;
    if (drawWide) {
      this.commitWide(width);
      return;
    }
    if (this.wide) this.disposeWide();
    setGeometry(this.thin, { position: [this.points, 3], color: [this.colors, 3] });
  }
  private commitWide(width: number): void {
    if (!this.wide) {
      this.wide = wide!.wideLines(width);
      this.wide.material.resolution.set(...this.resolution);
      this.add(this.wide);
    }
    wide!.setWideSegments(this.wide, width, this.points, this.colors);
  }
  private disposeWide(): void {
    this.wide!.geometry.dispose();
    this.wide!.material.dispose();
    this.remove(this.wide!);
    this.wide = null;
  }
  /** The view's size in CSS pixels: wide lines are sized in pixels. */
  setResolution(width: number, height: number): void {
    this.resolution = [width, height];
    this.wide?.material.resolution.set(width, height);
  }
  override dispose(): void {
    this.thin.geometry.dispose();
    this.thin.material.dispose();
    if (this.wide) this.disposeWide();
  }
}

/** The segments of a square grid of `size` with `divisions` cells on the plane y = 0, centred on the origin (as GridHelper). */
export function gridSegments(size: number, divisions: number): { axes: P3[]; lines: P3[] } {
  const h = size / 2,
    step = size / divisions;
  const axes: P3[] = [
    [-h, 0, 0],
    [h, 0, 0],
    [0, 0, -h],
    [0, 0, h],
  ];
  const lines: P3[] = [];
  for (let i = 0; i <= divisions; i++) {
    const k = -h + i * step;
    if (Math.abs(k) < 1e-9) continue;
    lines.push([-h, 0, k], [h, 0, k], [k, 0, -h], [k, 0, h]);
  }
  return { axes, lines };
}

/** Dots of constant screen size (the vertices that clipping makes). */
export class Dots extends Points<BufferGeometry, PointsMaterial> {
  constructor(color: ColorRepresentation, sizePx = 9) {
    super(new BufferGeometry(), new PointsMaterial({ color, size: sizePx, sizeAttenuation: false, depthTest: false }));
    this.frustumCulled = false;
    this.renderOrder = 5;
  }
  /** The same dots again upload nothing, and the view's picture stays (setGeometry). */
  set(points: readonly P3[]): void {
    this.material.size = palette.dotSize;
    setGeometry(this, { position: [points.flatMap((p) => [p[0], p[1], p[2]]), 3] });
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

/**
 * A text label anchored at a 3D point; class names style it (see style.css).
 * Where labels collide, the higher `priority` keeps its place (labelLayer.ts).
 */
export function label(text: string, className: string, priority: number = PRIORITY.point): CSS2DObject {
  const el = document.createElement('div');
  el.className = `label ${className}`;
  el.textContent = text;
  const obj = new CSS2DObject(el);
  obj.center.set(0.5, 0.5);
  obj.userData.priority = priority;
  return obj;
}

export function setLabel(obj: CSS2DObject, text: string, at: P3): void {
  if (obj.element.textContent !== text) obj.element.textContent = text;
  obj.position.set(at[0], at[1], at[2]);
}

/** The colour of a point model's dots. */
const POINT_COLOR = [0.12, 0.3, 0.85] as const;

/**
 * The model's geometry for the model material, with a `faceColor` attribute:
 * non-indexed triangles with each triangle's colour (flat faces); indexed,
 * with the vertices' colours, for models that have them (large meshes); the
 * vertices alone for a point model. Texture coordinates go along as `uv`.
 */
export function modelGeometry(model: Model): BufferGeometry {
  if (model.points || model.vertexColors) {
    const g = new BufferGeometry();
    g.setAttribute('position', new BufferAttribute(new Float32Array(model.vertices), 3));
    const colors = model.vertexColors ?? new Float32Array(model.vertices.length).map((_, k) => POINT_COLOR[k % 3]!);
    g.setAttribute('faceColor', new BufferAttribute(colors, 3));
    if (!model.points) g.setIndex(new BufferAttribute(model.triangles, 1));
    return withBoundingSphere(g, model);
  }
  const c = cornersOf(model);
  const g = new BufferGeometry();
  g.setAttribute('position', new BufferAttribute(c.position, 3));
  g.setAttribute('faceColor', new BufferAttribute(c.faceColor, 3));
  if (c.uv) g.setAttribute('uv', new BufferAttribute(c.uv, 2));
  return withBoundingSphere(g, model);
}

/**
 * Give the model's geometry the clip coordinates the student's vertex shader
 * made (x y z w per vertex, store.shaderClip) as its `clipPosition` attribute,
 * laid out by `lay` (the engine's: src/core/shader/output.ts, drawnClip) as the
 * geometry's own vertices are; null removes it.
 */
export function setShaderClip(
  g: BufferGeometry,
  model: Model,
  clip: Float32Array | null,
  lay: ((clip: Float32Array, model: Model, perCorner: boolean, out: Float32Array) => void) | undefined,
): void {
  if (!clip || !lay) {
    if (g.getAttribute('clipPosition')) g.deleteAttribute('clipPosition');
    return;
  }
  const perCorner = g.getIndex() === null && !model.points;
  const count = perCorner ? model.triangles.length : clip.length / 4;
  // The same attribute written again (its version goes up: the views see that their picture changed).
  const kept = g.getAttribute('clipPosition');
  const attribute =
    kept instanceof BufferAttribute && kept.count === count
      ? kept
      : new BufferAttribute(new Float32Array(4 * count), 4);
  lay(clip, model, perCorner, attribute.array as Float32Array);
  if (attribute === kept) attribute.needsUpdate = true;
  else g.setAttribute('clipPosition', attribute);
}

/**
 * The sphere about the model's bounds (cached in core), given to the geometry:
 * otherwise three.js scans its millions of corners for one on the first draw.
 */
function withBoundingSphere(g: BufferGeometry, model: Model): BufferGeometry {
  const { min, max } = modelBounds(model);
  g.boundingSphere = new Sphere(
    new Vector3((min[0] + max[0]) / 2, (min[1] + max[1]) / 2, (min[2] + max[2]) / 2),
    Math.hypot(max[0] - min[0], max[1] - min[1], max[2] - min[2]) / 2,
  );
  return g;
}

/** The unit axes x, y, z. */
export const UNIT: readonly [P3, P3, P3] = [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
];

/**
 * An axes triad: three arrows from `origin` along the given directions, each
 * labelled. Its lines go into the view's LineSet; it keeps the labels.
 * Directions and origin are in the view's space coordinates.
 */
export class Triad extends Group {
  private readonly labels: CSS2DObject[];
  constructor(names: readonly [string, string, string], className = 'axis', priority: number = PRIORITY.axis) {
    super();
    this.labels = names.map((n, i) => label(n, `${className} axis-${'xyz'[i]}`, priority));
    this.add(...this.labels);
  }
  set(lines: LineSet, origin: P3, dirs: readonly [P3, P3, P3], length: number): void {
    dirs.forEach((d, i) => {
      const tip: P3 = [origin[0] + d[0] * length, origin[1] + d[1] * length, origin[2] + d[2] * length];
      // Shaft plus a two-stroke arrow head in the plane of the axis and its neighbour.
      const e = dirs[(i + 1) % 3]!;
      const back = 0.12 * length,
        side = 0.05 * length;
      const head = (s: number): P3 => [
        tip[0] - d[0] * back + e[0] * side * s,
        tip[1] - d[1] * back + e[1] * side * s,
        tip[2] - d[2] * back + e[2] * side * s,
      ];
      lines.segments([origin, tip, tip, head(1), tip, head(-1)], palette.axes[i]!);
      const at: P3 = [
        origin[0] + d[0] * length * 1.14,
        origin[1] + d[1] * length * 1.14,
        origin[2] + d[2] * length * 1.14,
      ];
      setLabel(this.labels[i]!, this.labels[i]!.element.textContent ?? '', at);
    });
  }
  /** Where the axes' names are (just past their tips) since the last `set`: what a view framing its axes must hold. */
  tips(): P3[] {
    return this.labels.map((l) => [l.position.x, l.position.y, l.position.z] as P3);
  }
}

/** A bounding sphere (centre of the box, half its diagonal) of a set of points. */
export function sphereOf(pts: readonly P3[]): { center: P3; radius: number } {
  const lo = [Infinity, Infinity, Infinity],
    hi = [-Infinity, -Infinity, -Infinity];
  for (const q of pts)
    for (let i = 0; i < 3; i++) {
      lo[i] = Math.min(lo[i]!, q[i]!);
      hi[i] = Math.max(hi[i]!, q[i]!);
    }
  const center: P3 = [(lo[0]! + hi[0]!) / 2, (lo[1]! + hi[1]!) / 2, (lo[2]! + hi[2]!) / 2];
  return { center, radius: Math.hypot(hi[0]! - lo[0]!, hi[1]! - lo[1]!, hi[2]! - lo[2]!) / 2 };
}

/**
 * Show a mesh clipped on the CPU (core/volume/clipMesh.ts), divided into NDC, in `mesh`: its positions, face
 * colours and texture coordinates.
 */
export function setClippedGeometry(mesh: Mesh, c: ClippedMesh): void {
  setGeometry(mesh, { position: [c.ndc, 3], faceColor: [c.colors, 3], uv: c.uvs && [c.uvs, 2] });
}
