/**
 * One viewport: a scene, an observer camera with orbit controls, a label
 * layer, and the model drawn in one space of the pipeline. Subclasses say
 * where things are in their space; this class draws them, picks vertices and
 * places the probe. Nothing here computes a pipeline matrix: all come from
 * the core through `ViewContext` (viewContext.ts).
 */
import type { PickTransform } from './picking';
import { fitPerspective } from './fitObserver';
import {
  BufferGeometry,
  Group,
  Matrix4,
  Mesh,
  type OrthographicCamera,
  Points,
  PerspectiveCamera,
  Scene,
  Vector3,
} from 'three';
import { Observer } from './observer';
import type { HandleHost, ViewHandles } from '../handles/viewHandles';
import type { Editor } from '../handles/editor';
import type { CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';
import type { Mat4 } from '../../core/math/mat4';
import { viewsAfterFirstFrame } from '../firstFrame';
import type { Model } from '../../core/models/models';
import type { Pipeline, Trace } from '../../core/pipeline/pipeline';
import type { Space } from '../../core/pipeline/spaces';
import { bindGlFromShown, createModelMaterial, type ModelMaterial, type ModelMode } from '../modelMaterial';
import { LineSet, label, setLabel, sphereOf, toP3, type P3 } from '../primitives';
import { LabelLayer, PRIORITY } from '../labelLayer';
import { drawSignature } from '../signature';
import type { PartsLayer } from './partsLayer';
import type { ViewContext } from './viewContext';
import { BACKGROUND, palette, pixelRatio } from '../theme';

/** Three.js matrix from a core matrix (both column-major). */
export function toThree(m: Mat4, out = new Matrix4()): Matrix4 {
  out.fromArray(m);
  return out;
}

/** diag(1, 1, −1, 1): how a left-handed space is shown, so that its z axis points away from the observer. */
export const MIRROR_Z = new Matrix4().makeScale(1, 1, -1);
/**
 * diag(1, −1, −1, 1), a half turn about x: how a space whose y points down the image is shown (Vulkan's NDC, an
 * upper-left window origin).
 */
export const Y_DOWN = new Matrix4().makeScale(1, -1, -1);

/** Picking a vertex (picking.ts), loaded right after the first frame (the panels wait for it). */
let picking: typeof import('./picking') | null = null;
export const pickingLoaded = () => viewsAfterFirstFrame().then((m) => (picking = m.picking));

/** The drawing of the other parts (partsLayer.ts): a chunk the visualizer loads the first time a scene has more than one part. */
let partsModule: typeof import('./partsLayer') | null = null;
let partsLoading: Promise<typeof import('./partsLayer')> | null = null;
/** The parts' drawing code once it has come (null before: a scene of one part never loads it). */
export const partsDrawing = (): typeof import('./partsLayer') | null => partsModule;
/** Load the parts' drawing code (once). */
export const loadPartsDrawing = (): Promise<typeof import('./partsLayer')> =>
  (partsLoading ??= import('./partsLayer').then((m) => (partsModule = m)));

export abstract class SpaceView {
  readonly scene = new Scene();
  /** Everything drawn in the space's own coordinates; its matrix is the display transform. */
  readonly content = new Group();
  readonly labels = new LabelLayer();
  /** The observer's orbit, pan and zoom (OrbitControls, loaded after the first frame). */
  readonly controls: Observer;
  /** Where the view draws: the element's drawing area (`.view-surface`), between its title strip and its controls. */
  readonly surface: HTMLElement;
  /** All of the view's line work (axes, grids, volumes), one draw call, rewritten in `updateFurniture`. */
  protected readonly lines = new LineSet(BACKGROUND);
  protected readonly material: ModelMaterial;
  protected readonly mesh: Mesh;
  /** The model as dots, for a point model (same material: the same transforms). */
  protected readonly dots: Points;
  /** The scene's other parts, drawn as the model is, once their chunk has come (in `partsHolder`). */
  private parts: PartsLayer | null = null;
  protected readonly partsHolder = new Group();
  private readonly probeMarker: CSS2DObject;
  private vertexLabels: CSS2DObject[] = [];
  /** Radius of the extent the observer was last fitted to (0: never). */
  private fittedRadius = 0;
  /** The model it was fitted for: another model is framed afresh. */
  private fittedModel: Model | null = null;
  /** Whether the user has turned, panned or zoomed the observer since it was last framed: then a resize keeps their view. */
  protected userMoved = false;
  private lastSize = [0, 0];
  protected ctx: ViewContext | null = null;

  constructor(
    readonly space: Space,
    readonly element: HTMLElement,
    readonly camera: PerspectiveCamera | OrthographicCamera,
    private readonly mode: ModelMode,
    private readonly onChange: () => void,
  ) {
    this.content.matrixAutoUpdate = false;
    this.scene.add(this.content);
    this.content.add(this.lines);
    this.material = createModelMaterial(mode);
    this.mesh = new Mesh(new BufferGeometry(), this.material);
    this.mesh.frustumCulled = false;
    this.dots = new Points(new BufferGeometry(), this.material);
    this.dots.frustumCulled = false;
    this.dots.visible = false;
    bindGlFromShown(this.mesh, this.material);
    bindGlFromShown(this.dots, this.material);
    this.scene.add(this.mesh, this.dots, this.partsHolder);
    this.probeMarker = label('', 'probe-marker', PRIORITY.marker);
    this.probeMarker.userData.fixed = true;
    this.probeMarker.element.setAttribute('aria-hidden', 'true');
    this.content.add(this.probeMarker);

    this.surface = element.querySelector<HTMLElement>('.view-surface') ?? element;
    this.labels.domElement.className = 'view-labels';
    this.surface.appendChild(this.labels.domElement);

    this.controls = new Observer(camera, this.surface, new Vector3());
    this.controls.configure((c) => {
      c.addEventListener('change', () => {
        this.labelsDirty = true;
        onChange();
      });
      c.addEventListener('start', () => (this.userMoved = true));
    });
    this.surface.addEventListener('dblclick', () => {
      this.resetObserver();
      this.labelsDirty = true;
      onChange();
    });
    element.addEventListener('keydown', (e) => this.onKey(e, onChange));
  }

  /** The observer by keyboard, while the view itself has focus (Observer.byKey). */
  private onKey(e: KeyboardEvent, onChange: () => void): void {
    if (e.target !== this.element || e.altKey || e.ctrlKey || e.metaKey) return;
    const moved = this.controls.byKey(e.key, e.shiftKey);
    if (!moved) return;
    e.preventDefault();
    if (moved === 'home') this.resetObserver();
    this.userMoved = moved === 'moved';
    this.labelsDirty = true;
    onChange();
  }

  /** The point's coordinates in this view's space, or null where it has none (behind the eye). */
  abstract pointOf(t: Trace): P3 | null;
  /** Draw the space's own furniture (axes, grids, volumes) for the pipeline. */
  protected abstract updateFurniture(ctx: ViewContext): void;
  /** The model's transform from object coordinates to this space (for the GPU). */
  protected abstract spaceFromObject(p: Pipeline): Mat4;
  /**
   * From clip coordinates to this space, for the views from clip space on,
   * which show what the student's vertex shader wrote to gl_Position; null for
   * the spaces before it (object, world, view: the matrices alone say where a point is).
   */
  protected spaceFromClip(_p: Pipeline): Mat4 | null {
    return null;
  }
  /** Whether the display flips z: true for left-handed spaces. */
  protected mirrored(p: Pipeline): boolean {
    return p.handedness[this.space] === 'left';
  }
  /** Whether the space's y points down the image (conventions.ts): then it is shown turned half about x, y down. */
  protected yDown(_p: Pipeline): boolean {
    return false;
  }
  /** The turn that shows a y-down space upright: `Y_DOWN` (the screen view turns about its window's middle instead). */
  protected yDownFrame(_p: Pipeline): Matrix4 {
    return Y_DOWN;
  }
  /** A uniform scale of the display (the clip view keeps its volume's size while it morphs into NDC). */
  protected displayScale(_ctx: ViewContext): [number, number, number] {
    return [1, 1, 1];
  }
  /** Draw the scene's other parts (there are some only once their drawing code has come: the visualizer waits for it). */
  private drawOtherParts(ctx: ViewContext): void {
    const others = this.drawsOtherParts() ? ctx.otherParts : [];
    if (others.length && !this.parts) {
      this.parts = new partsModule!.PartsLayer(this.mode);
      this.partsHolder.add(this.parts);
    }
    this.parts?.update(others, this.material, (q) => this.spaceFromObject(q), this.clipsOtherParts(ctx));
  }
  /** Each part the view draws, the part in hand first: its model, its pipeline, and gl_Position from the student's shader. */
  protected shownParts(ctx: ViewContext): { model: Model; pipeline: Pipeline; shaderClip: Float32Array | null }[] {
    return [ctx, ...(this.drawsOtherParts() ? ctx.otherParts : [])];
  }
  /** Whether the view draws the scene's other parts (the object view shows the part in hand alone, in its own frame). */
  protected drawsOtherParts(): boolean {
    return true;
  }
  /** Whether the other parts are drawn clipped on the CPU over their ghosts, as the NDC view draws the model. */
  protected clipsOtherParts(_ctx: ViewContext): boolean {
    return false;
  }
  /** The points the observer frames (the space's coordinates): all of them in sight, with a margin. */
  protected abstract extent(ctx: ViewContext): P3[];

  update(ctx: ViewContext): void {
    this.ctx = ctx;
    this.labelsDirty = true;
    const p = ctx.pipeline;
    const display = (this.yDown(p) ? this.yDownFrame(p).clone() : new Matrix4())
      .multiply(this.mirrored(p) ? MIRROR_Z : new Matrix4())
      .multiply(new Matrix4().makeScale(...this.displayScale(ctx)));
    this.content.matrix.copy(display);
    this.content.matrixWorldNeedsUpdate = true;
    const points = ctx.model.points === true;
    // Both hold the model, the one not drawn too: three.js makes its program from an object's geometry as well as its
    // material, and compiles hidden objects with the rest (linkPrograms), so an empty geometry there was one more program.
    for (const drawn of [this.mesh, this.dots]) if (drawn.geometry !== ctx.geometry) drawn.geometry = ctx.geometry;
    this.mesh.visible = !points;
    this.dots.visible = points;
    const u = this.material.uniforms;
    u.checker.value = ctx.model.uvs ? 1 : 0;
    u.pointSize.value = palette.dotSize * pixelRatio();
    toThree(this.spaceFromObject(p), u.spaceFromObject.value);
    const fromClip = ctx.shaderClip ? this.spaceFromClip(p) : null;
    u.clipGiven.value = fromClip ? 1 : 0;
    if (fromClip) toThree(fromClip, u.spaceFromClip.value);
    u.displayFromSpace.value.copy(display);
    u.zMin.value = p.depth.range === 'NO' ? -1 : 0;
    // The background as the raw (sRGB) value our shaders write.
    u.ghostColor.value.copy(BACKGROUND).convertLinearToSRGB();
    this.lines.begin();
    this.updateFurniture(ctx);
    this.lines.commit();
    this.drawOtherParts(ctx);
    this.placeProbe(ctx);
    this.placeVertexLabels(ctx);
    // Frame the content at first, for another model, and when it changes scale a lot (say, perspective → orthographic).
    const radius = sphereOf(this.shownPoints(ctx).map(toP3)).radius;
    const ratio = radius / (this.fittedRadius || radius * 1e9);
    if (ratio > 2.5 || ratio < 1 / 2.5 || ctx.model !== this.fittedModel) this.refit();
  }

  /** The extent's points as shown (through the display transform), in the scene's coordinates. */
  private shownPoints(ctx: ViewContext): Vector3[] {
    const m = this.content.matrix;
    return this.extent(ctx).map((p) => new Vector3(p[0], p[1], p[2]).applyMatrix4(m));
  }

  /** Frame what the view shows afresh: at first, on reset (double-click, Home), for a new model, after a resize the user has not undone. */
  protected refit(): void {
    const ctx = this.ctx;
    if (!ctx) return;
    const pts = this.shownPoints(ctx);
    // The same points in a drawing of the same size: back to the saved framing exactly (OrbitControls' own reset).
    const key = `${this.lastSize.join('×')} ${pts.map((p) => p.toArray().join(',')).join(' ')}`;
    this.userMoved = false;
    if (key === this.fitKey) this.controls.reset();
    else this.fit(pts);
    this.fitKey = key;
    this.fittedRadius = sphereOf(pts.map(toP3)).radius;
    this.fittedModel = ctx.model;
  }
  /** What the observer was last framed for (see refit). */
  private fitKey = '';

  /** Whether this view hides the model, its probe and its numbers (the screen view, for a practice question). */
  protected hidesModel(_ctx: ViewContext): boolean {
    return false;
  }

  private placeProbe(ctx: ViewContext): void {
    const at = this.pointOf(ctx.probe);
    this.probeMarker.visible = at !== null && !this.hidesModel(ctx);
    if (at) this.probeMarker.position.set(at[0], at[1], at[2]);
  }

  private placeVertexLabels(ctx: ViewContext): void {
    const n = ctx.vertexTraces.length;
    while (this.vertexLabels.length > n) this.content.remove(this.vertexLabels.pop()!);
    while (this.vertexLabels.length < n) {
      const l = label('', 'vertex-number');
      l.element.setAttribute('aria-hidden', 'true');
      l.center.set(-0.3, 1.2);
      this.vertexLabels.push(l);
      this.content.add(l);
    }
    ctx.vertexTraces.forEach((t, i) => {
      const at = this.pointOf(t);
      const l = this.vertexLabels[i]!;
      l.visible = at !== null && !this.hidesModel(ctx);
      if (at) setLabel(l, String(i), at);
    });
  }

  /** Back to a view that frames everything (double-click, Home). */
  protected resetObserver(): void {
    this.refit();
  }

  /** Where the observer first looks from, seen from the centre of the extent. */
  protected observerDirection = new Vector3(0.55, 0.45, 1);

  /**
   * Point the observer at the points from `observerDirection`, as close as
   * it can be with every point inside its picture and a margin of
   * `FIT_MARGIN` of the picture's half size on each side, the points'
   * picture centred (`fitPerspective`).
   */
  protected fit(points: readonly Vector3[]): void {
    const cam = this.camera;
    if (!(cam instanceof PerspectiveCamera) || points.length === 0) return;
    const f = fitPerspective(points, this.observerDirection, cam.up, cam.fov, cam.aspect);
    cam.position.copy(f.position);
    cam.near = f.distance / 100;
    cam.far = f.distance * 20;
    cam.updateProjectionMatrix();
    this.controls.target.copy(f.target);
    this.controls.update();
    this.controls.saveState();
  }

  /** Keep the observer's aspect and the label layer in step with the drawing's size; frame again unless the user moved the observer. */
  resize(width: number, height: number): void {
    if (this.lastSize[0] === width && this.lastSize[1] === height) return;
    this.lastSize = [width, height];
    this.labelsDirty = true;
    this.labels.setSize(width, height);
    this.lines.setResolution(width, height);
    this.setViewSize(width, height);
    if (!this.userMoved) this.refit();
  }

  /** Fit the observer's projection to the element's size in CSS pixels. */
  protected setViewSize(width: number, height: number): void {
    if (this.camera instanceof PerspectiveCamera) {
      this.camera.aspect = width / Math.max(1, height);
      this.camera.updateProjectionMatrix();
    }
  }

  /** How this view shows a model point, for picking (see PickTransform). */
  protected pickTransform(p: Pipeline): PickTransform {
    return { m: this.spaceFromObject(p), divide: 'none' };
  }

  /**
   * The vertex nearest to a point of the element (CSS pixels), within `radius`
   * pixels, and its part, or null. Large models search a hierarchy of boxes
   * (pickIndex.ts); the others, and large ones until their hierarchy is built,
   * project every vertex in one loop over the typed array. In a scene of
   * parts, each part the view draws is searched, and the nearest hit wins.
   */
  pick(x: number, y: number, radius: number): { part: number; vertex: number } | null {
    const ctx = this.ctx;
    if (!ctx || !picking) return null;
    const { width, height } = this.surface.getBoundingClientRect();
    this.content.updateMatrixWorld(true);
    this.camera.updateMatrixWorld(true);
    const { pickVertex, screenProjector } = picking;
    return pickVertex(
      {
        ctx,
        others: this.drawsOtherParts() ? ctx.otherParts : [],
        projectorOf: (t) => screenProjector(t, this.observerFromSpace(new Matrix4()), width, height),
        pickTransform: (p) => this.pickTransform(p),
        showsClip: this.spaceFromClip(ctx.pipeline) !== null,
        pointOf: (t) => this.pointOf(t),
      },
      x,
      y,
      radius,
    );
  }

  /** The labels follow the observer and the content; redraw them only when either changed. */
  private labelsDirty = true;
  /** Something drawn in this view changed outside `update` (a handle, a readout): redraw it and its labels. */
  protected readonly changed = (): void => {
    this.labelsDirty = true;
    this.onChange();
  };
  /** The view's labels to lay out in this frame (none when nothing they follow changed): see renderLabelLayers. */
  labelJob(): { layer: LabelLayer; scene: Scene; camera: PerspectiveCamera | OrthographicCamera } | null {
    if (!this.labelsDirty) return null;
    this.labelsDirty = false;
    return { layer: this.labels, scene: this.scene, camera: this.camera };
  }

  /** The view's handles, once they have come (world and view space: see withHandles). */
  protected handles: ViewHandles | null = null;
  /** Make the view's handles when they come (after the first frame), and show them for the scene as it is then. */
  protected withHandles(make: (m: typeof import('../handles/viewHandles')) => ViewHandles): void {
    void viewsAfterFirstFrame().then((m) => {
      if (this.disposed) return;
      this.handles = make(m.viewHandles);
      if (this.ctx) this.update(this.ctx);
      this.changed();
    });
  }
  /** What the handles need of the view. */
  protected handleHost(editor: Editor): HandleHost {
    return {
      element: this.element,
      surface: this.surface,
      camera: this.camera,
      orbit: this.controls,
      content: this.content,
      changed: this.changed,
      editor,
    };
  }
  protected disposed = false;

  /** Draw before the views (the screen view renders the camera's image here). */
  prepare(_renderer: import('three').WebGLRenderer): void {}

  /** The scenes the view draws, each with the target it is drawn into (null: the canvas) and its camera, for `linkPrograms`. */
  drawsInto(): {
    scene: import('three').Scene;
    target: import('three').WebGLRenderTarget | null;
    camera: import('three').Camera;
  }[] {
    return [{ scene: this.scene, target: null, camera: this.camera }];
  }

  /** The GPU lost what the view kept (a restored context): the next frame makes it all again. */
  forgetDrawn(): void {}

  /**
   * Once the view is drawn: its drawing area carries the observer's map from the space's coordinates to the
   * observer's clip coordinates, P_observer · V_observer · display (16 numbers, column-major), as
   * `data-observer-from-space`. A tool that lays something over the drawing (or a test that checks where the
   * model is) reads it there; it changes only when the view is drawn again.
   */
  drawn(): void {
    this.surface.dataset.observerFromSpace = this.observerFromSpace(this.drawnMap).elements.join(' ');
  }
  private readonly drawnMap = new Matrix4();

  /** The observer's map from the space's coordinates to its clip coordinates: P_observer · V_observer · display, into `out`. */
  private observerFromSpace(out: Matrix4): Matrix4 {
    return out
      .multiplyMatrices(this.camera.projectionMatrix, this.camera.matrixWorldInverse)
      .multiply(this.content.matrixWorld);
  }

  /** What the view draws (see drawSignature): when it has not changed, the view keeps its pixels. */
  signature(): number[] {
    return drawSignature(this.scene, this.camera);
  }

  dispose(): void {
    this.disposed = true;
    this.handles?.dispose();
    this.controls.dispose();
    this.material.dispose();
    this.parts?.dispose();
    this.lines.dispose();
    this.labels.domElement.remove();
  }
}
