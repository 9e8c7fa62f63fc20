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
import { layoutLabels, type LabelItem } from '../core/math/labelLayout';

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

  constructor() {
    this.domElement = document.createElement('div');
  }

  setSize(width: number, height: number): void {
    this.width = width;
    this.height = height;
  }

  /**
   * Pass 1: the shown labels and where their points project (no reads of the page). The scene's matrices are the
   * frame's: it was just drawn.
   */
  collect(scene: Object3D, camera: Camera): void {
    viewProjection.multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse);
    this.entries = [];
    scene.traverseVisible((o) => {
      const obj = o as CSS2DObject;
      if (!(obj as { isCSS2DObject?: boolean }).isCSS2DObject) return;
      const el = obj.element;
      if (el.parentNode !== this.domElement) this.domElement.appendChild(el);
      at.setFromMatrixPosition(obj.matrixWorld).applyMatrix4(viewProjection);
      // Behind the observer or beyond its clipping planes: not shown.
      if (!(at.z >= -1 && at.z <= 1)) return;
      this.entries.push({ obj, x: ((at.x + 1) / 2) * this.width, y: ((1 - at.y) / 2) * this.height });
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
    }));
    // (No obstacles: the view's title and controls sit on strips outside the drawing.)
    const placed = layoutLabels(items, [], { left: 0, top: 0, right: this.width, bottom: this.height });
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
