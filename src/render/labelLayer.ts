/**
 * A view's text labels: three.js CSS2DObjects (an HTML element anchored at
 * a 3D point), placed each time the view is drawn so that none overlaps
 * another (src/core/math/labelLayout.ts) and all stay inside the drawing. It
 * replaces CSS2DRenderer, which puts each label on its point whatever is
 * there already.
 *
 * Work for several views goes in three passes, so that the page is laid out
 * at most once however many labels there are: every layer finds its labels'
 * anchors (no reads of the page), then every layer measures the labels whose
 * text changed (reads), then every layer writes its labels' places (writes).
 */
import { Matrix4, Vector3, type Camera, type Object3D } from 'three';
import type { CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';
import { layoutLabels, type LabelItem, type Segment } from '../core/math/labelLayout';

/** How much a label matters when two collide (higher stays); set by `label()` in primitives.ts. */
export const PRIORITY = {
  marker: 100,
  readout: 90,
  axis: 60,
  tick: 55,
  axisName: 50,
  camera: 45,
  plane: 40,
  point: 35,
  origin: 30,
  vertex: 10,
} as const;

interface Entry {
  obj: CSS2DObject;
  x: number;
  y: number;
  /** Size as last measured, and the text and theme it was measured for. */
  size?: { key: string; w: number; h: number };
}

const viewProjection = new Matrix4();
const at = new Vector3();

export class LabelLayer {
  readonly domElement: HTMLDivElement;
  private width = 0;
  private height = 0;
  private entries: Entry[] = [];
  private readonly sizes = new WeakMap<HTMLElement, { key: string; w: number; h: number }>();
  /** Lines that labels keeping clear of lines avoid (setLines), and where they project in this frame (collect). */
  private lines: { object: Object3D; points: readonly (readonly [number, number, number])[] } | null = null;
  private segments: Segment[] = [];

  constructor() {
    this.domElement = document.createElement('div');
  }

  setSize(width: number, height: number): void {
    this.width = width;
    this.height = height;
  }

  /**
   * The lines that labels with `userData.clearOfLines` keep off (a plane's name off the volume's edges): `points` in
   * pairs, each pair a segment, in the space of `object`.
   */
  setLines(object: Object3D, points: readonly (readonly [number, number, number])[]): void {
    this.lines = { object, points };
  }

  /** A point of `object`'s space in CSS px of the drawing, or null behind the observer or beyond its planes. */
  private project(object: Object3D, p: readonly [number, number, number]): [number, number] | null {
    at.set(p[0], p[1], p[2]).applyMatrix4(object.matrixWorld).applyMatrix4(viewProjection);
    return at.z >= -1 && at.z <= 1 ? [((at.x + 1) / 2) * this.width, ((1 - at.y) / 2) * this.height] : null;
  }

  /**
   * Pass 1: the shown labels and where their points project, and the lines (no reads of the page). The scene's
   * matrices are the frame's: it was just drawn.
   */
  collect(scene: Object3D, camera: Camera): void {
    viewProjection.multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse);
    this.segments = [];
    const lines = this.lines;
    if (lines)
      for (let k = 0; k + 1 < lines.points.length; k += 2) {
        const a = this.project(lines.object, lines.points[k]!);
        const b = this.project(lines.object, lines.points[k + 1]!);
        if (a && b) this.segments.push({ x1: a[0], y1: a[1], x2: b[0], y2: b[1] });
      }
    this.entries = [];
    scene.traverseVisible((o) => {
      const obj = o as CSS2DObject;
      if (!(obj as { isCSS2DObject?: boolean }).isCSS2DObject) return;
      const el = obj.element;
      if (el.parentNode !== this.domElement) this.domElement.appendChild(el);
      // Behind the observer or beyond its clipping planes: not shown.
      const xy = this.project(obj, [0, 0, 0]);
      if (xy) this.entries.push({ obj, x: xy[0], y: xy[1] });
    });
    // Labels whose object is hidden (or whose anchor is not in front) stay out of sight.
    const shown = new Set(this.entries.map((e) => e.obj.element));
    for (const el of this.domElement.children) if (!shown.has(el as HTMLElement)) show(el as HTMLElement, null);
  }

  /** Pass 2: the size of each label whose text or theme changed since it was last measured (reads the page). */
  measure(theme: string): void {
    for (const e of this.entries) {
      const el = e.obj.element;
      const key = `${theme}|${el.className}|${el.textContent}`;
      const known = this.sizes.get(el);
      if (known && known.key === key) {
        e.size = known;
        continue;
      }
      e.size = { key, w: el.offsetWidth, h: el.offsetHeight };
      this.sizes.set(el, e.size);
    }
  }

  /** Pass 3: lay the labels out and put each in its place, or out of sight (writes the page). */
  place(): void {
    const items: LabelItem[] = this.entries.map((e) => ({
      x: e.x,
      y: e.y,
      width: e.size?.w ?? 0,
      height: e.size?.h ?? 0,
      cx: e.obj.center.x,
      cy: e.obj.center.y,
      priority: (e.obj.userData.priority as number | undefined) ?? PRIORITY.point,
      fixed: e.obj.userData.fixed === true,
      stay: e.obj.userData.stay === true,
      clearOfLines: e.obj.userData.clearOfLines === true,
    }));
    // (No obstacles: the view's title and controls sit on strips outside the drawing.)
    const bounds = { left: 0, top: 0, right: this.width, bottom: this.height };
    const placed = layoutLabels(items, [], bounds, undefined, this.segments);
    this.entries.forEach((e, i) => {
      const p = placed[i]!;
      show(e.obj.element, p.visible ? `translate(${Math.round(p.left)}px, ${Math.round(p.top)}px)` : null);
    });
  }
}

/** Where each label was last put (null: out of sight): a label that stays is not written again, and the page has nothing to restyle. */
const shownAt = new WeakMap<HTMLElement, string | null>();
function show(el: HTMLElement, transform: string | null): void {
  if (shownAt.has(el) && shownAt.get(el) === transform) return;
  shownAt.set(el, transform);
  el.style.visibility = transform === null ? 'hidden' : '';
  if (transform !== null) el.style.transform = transform;
}

/** The three passes over several layers (see the module's comment). */
export function renderLabelLayers(jobs: readonly { layer: LabelLayer; scene: Object3D; camera: Camera }[]): void {
  if (jobs.length === 0) return;
  for (const j of jobs) j.layer.collect(j.scene, j.camera);
  const theme = document.documentElement.dataset.theme ?? '';
  for (const j of jobs) j.layer.measure(theme);
  for (const j of jobs) j.layer.place();
}
