/**
 * Screen (window) space: the image the camera sees, w_s × h_s pixels placed
 * at (s_x, s_y) in a window whose origin is at the lower left, with the axes
 * labelled in pixels. The image is rendered for real on the GPU into a
 * w_s × h_s target, through glClipFromClip · P · V · M, so that WebGL's own
 * clipping and depth test act as the chosen depth convention means.
 */
import {
  Camera,
  DoubleSide,
  Matrix4,
  MOUSE,
  Mesh,
  ShaderMaterial,
  NearestFilter,
  OrthographicCamera,
  PlaneGeometry,
  Scene,
  TOUCH,
  WebGLRenderTarget,
  type WebGLRenderer,
  Color,
  Vector3,
} from 'three';
import { multiply, type Mat4 } from '../../core/math/mat4';
import type { Pipeline, Trace } from '../../core/pipeline/pipeline';
import { glClipFromClip } from '../../core/pipeline/projection';
import { label, setLabel, type P3 } from '../primitives';
import { IMAGE_BACKGROUND, palette } from '../theme';
import { PRIORITY } from '../labelLayer';
import type { CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';
import { SpaceView, Y_DOWN } from './spaceView';
import type { ViewContext } from './viewContext';
import { drawSignature, sameSignature } from '../signature';
import { viewsAfterFirstFrame } from '../firstFrame';
import type { ImageDemos } from '../imageDemos';
import type { AnswerDot } from '../../core/practice/classAnswers';

/** The class's answer dots (answerDots.ts): loaded when a class first shows some. */
let answerDotsLoading: Promise<typeof import('../answerDots')> | null = null;

/** Longest side of the image target; larger viewports are sampled down. */
const MAX_TARGET = 2048;

/** A tick spacing of 1, 2 or 5 × 10^k giving about `count` ticks over `span`. */
export function niceStep(span: number, count = 5): number {
  const raw = span / count;
  const k = 10 ** Math.floor(Math.log10(raw));
  return [1, 2, 5, 10].map((m) => m * k).find((s) => s >= raw) ?? 10 * k;
}

export class ScreenView extends SpaceView {
  private readonly imageScene = new Scene();
  /**
   * The camera's image does not depend on the observer (its model gives gl_Position itself): it is drawn, and its
   * signature taken, with a camera of its own that never moves. With the observer's, framed again on a resize after
   * `prepare` had drawn the image, the next frame drew the image and the view a second time.
   */
  private readonly imageCamera = new Camera();
  private readonly target = new WebGLRenderTarget(1, 1, { magFilter: NearestFilter, minFilter: NearestFilter });
  /** The image quad shows the target's texels as they are (the model's colours are already display values). */
  private readonly image = new Mesh(
    new PlaneGeometry(1, 1),
    new ShaderMaterial({
      uniforms: { map: { value: this.target.texture }, flipV: { value: 0 } },
      // Turned half about x for a y-down window, the quad shows its back.
      side: DoubleSide,
      vertexShader:
        'varying vec2 vUv; void main() { vUv = uv; gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0); }',
      // The GPU's image has its first row at the bottom; a window counted from the top shows the quad turned, so its
      // rows are read the other way.
      fragmentShader:
        'uniform sampler2D map; uniform float flipV; varying vec2 vUv; void main() { gl_FragColor = texture2D(map, ' +
        'vec2(vUv.x, flipV > 0.5 ? 1.0 - vUv.y : vUv.y)); }',
    }),
  );
  private ticks: CSS2DObject[] = [];
  private ticksKey = '';
  private tickSegments: P3[] = [];
  private readonly origin = label('(0, 0)', 'tick origin', PRIORITY.origin);
  private readonly xName = label('x (px)', 'axis axis-x', PRIORITY.axisName);
  private readonly yName = label('y (px)', 'axis axis-y', PRIORITY.axisName);
  /** The checkerboard floor and the z-fighting surfaces in the camera's image, once loaded; what they last showed. */
  private demos: ImageDemos | null = null;
  private answers: import('../answerDots').AnswerDots | null = null;
  private answersWanted: readonly AnswerDot[] = [];
  private demosFor: ViewContext | null = null;
  private window: [number, number] = [1, 1];
  /** The window's y counts down from the top (its labels go above the x axis). */
  private yIsDown = false;

  constructor(element: HTMLElement, onChange: () => void) {
    super('screen', element, new OrthographicCamera(-1, 1, 1, -1, 0.1, 1000), 'image', onChange);
    this.scene.remove(this.mesh, this.dots, this.partsHolder);
    this.imageScene.add(this.mesh, this.dots, this.partsHolder);
    // (The checkerboard floor and the z-fighting surfaces, off by default, come right after the first frame.)
    void viewsAfterFirstFrame().then(({ ImageDemos }) => {
      if (this.disposed) return;
      this.demos = new ImageDemos();
      this.imageScene.add(this.demos);
      if (!this.demosFor) return;
      this.showDemos(this.demosFor);
      onChange();
    });
    this.content.add(this.image, this.origin, this.xName, this.yName);
    this.controls.configure((c) => {
      c.enableRotate = false;
      c.screenSpacePanning = true;
      c.mouseButtons = { LEFT: MOUSE.PAN, MIDDLE: MOUSE.DOLLY, RIGHT: MOUSE.PAN };
      c.touches = { ONE: TOUCH.PAN, TWO: TOUCH.DOLLY_PAN };
    });
  }
  pointOf(t: Trace): P3 | null {
    return t.screen ? [t.screen[0], t.screen[1], 0] : null;
  }
  protected override hidesModel(ctx: ViewContext): boolean {
    return ctx.blind;
  }
  /**
   * The window pixel (x, y, in the API's window coordinates) under a point of
   * the drawing (CSS px from its top left): through the observer's camera
   * back onto the window's plane, then out of the view's display frame.
   */
  windowPixelAt(x: number, y: number): [number, number] {
    const r = this.surface.getBoundingClientRect();
    this.camera.updateMatrixWorld(true);
    this.content.updateMatrixWorld(true);
    const p = new Vector3((2 * x) / r.width - 1, 1 - (2 * y) / r.height, 0).unproject(this.camera);
    p.applyMatrix4(new Matrix4().copy(this.content.matrixWorld).invert());
    return [p.x, p.y];
  }
  protected override mirrored(): boolean {
    return false; // seen straight down the depth axis: x right, y up (or down, below)
  }
  /** An upper-left window origin (Direct3D, Vulkan, Metal, WebGPU): y counts down from the top. */
  protected override yDown(p: Pipeline): boolean {
    return p.depth.windowYDown;
  }
  /** A half turn about the window's middle row: (x, y) ↦ (x, H − y), so the window stays where it is, upright. */
  protected override yDownFrame(p: Pipeline): Matrix4 {
    return new Matrix4().makeTranslation(0, viewportRect(p.screenFromNdc).H, 0).multiply(Y_DOWN);
  }
  /** Window x, y of the point (pointOf's z is 0): M_viewport after the division, its depth row dropped. */
  protected override pickTransform(p: Pipeline) {
    return { m: p.clipFromObject, divide: 'w' as const, after: multiply(FLATTEN_Z, p.screenFromNdc) };
  }
  protected spaceFromObject(p: Pipeline): Mat4 {
    return multiply(glClipFromClip(p.depth), p.clipFromObject);
  }
  protected override spaceFromClip(p: Pipeline): Mat4 {
    return glClipFromClip(p.depth);
  }
  protected updateFurniture(ctx: ViewContext): void {
    const { x0, x1, y0, y1, W, H } = viewportRect(ctx.pipeline.screenFromNdc);
    this.window = [W, H];
    const down = ctx.pipeline.depth.windowYDown;
    this.yIsDown = down;
    this.image.material.uniforms.flipV!.value = down ? 1 : 0;
    this.lines.segments(rect(0, 0, W, H), palette.line).segments(rect(x0, y0, x1, y1), palette.viewport);
    this.image.position.set((x0 + x1) / 2, (y0 + y1) / 2, -0.01);
    this.image.scale.set(Math.abs(x1 - x0), Math.abs(y1 - y0), 1);
    const w = Math.abs(x1 - x0),
      h = Math.abs(y1 - y0);
    const k = Math.min(1, MAX_TARGET / Math.max(w, h));
    this.target.setSize(Math.max(1, Math.round(w * k)), Math.max(1, Math.round(h * k)));
    this.imageScene.visible = !ctx.blind; // (a practice question: the window alone)
    this.material.uniforms.affine.value = ctx.checker === 'affine' ? 1 : 0; // the plane model's texture too
    this.showDemos(ctx);
    this.updateTicks(W, H);
    this.frameWindow();
  }
  /** A live class's answers as dots on the window (store.answerDots; none: nothing is loaded or drawn). */
  showAnswers(dots: readonly AnswerDot[]): void {
    this.answersWanted = dots;
    if (this.answers) return void this.answers.set(dots);
    if (dots.length === 0) return;
    answerDotsLoading ??= import('../answerDots');
    void answerDotsLoading.then(({ AnswerDots }) => {
      if (this.disposed || this.answers) return;
      this.answers = new AnswerDots();
      this.content.add(this.answers);
      this.answers.set(this.answersWanted);
      this.changed();
    });
  }
  private showDemos(ctx: ViewContext): void {
    this.demosFor = ctx;
    this.demos?.update(ctx.pipeline, ctx.checker, ctx.zFight);
  }
  private updateTicks(W: number, H: number): void {
    // The axes depend on the window's size and which way y points only: most edits leave their labels as they are.
    const key = `${W} ${H} ${this.yIsDown}`;
    if (key !== this.ticksKey) this.makeTicks(W, H);
    this.ticksKey = key;
    this.lines.segments(this.tickSegments, palette.line);
  }
  /** The axes' tick marks and labels, and the axis names, for a window of W × H pixels. */
  private makeTicks(W: number, H: number): void {
    this.ticks.forEach((t) => {
      this.content.remove(t);
    });
    const step = niceStep(Math.max(W, H));
    const segs: P3[] = [
      [0, 0, 0],
      [W * 1.08, 0, 0],
      [0, 0, 0],
      [0, H * 1.12, 0],
    ];
    this.tickSegments = segs;
    this.ticks = [];
    const tick = 0.015 * Math.max(W, H);
    for (let x = step; x <= W + 1e-9; x += step) {
      segs.push([x, 0, 0], [x, -tick, 0]);
      const l = label(String(Number(x.toPrecision(6))), 'tick', PRIORITY.tick);
      l.userData.stay = true;
      // Below the x axis, or above it when the window counts y down from the top (then the x axis runs along the top).
      l.center.set(0.5, this.yIsDown ? 1.3 : -0.3);
      setLabel(l, l.element.textContent ?? '', [x, -tick, 0]);
      this.ticks.push(l);
    }
    for (let y = step; y <= H + 1e-9; y += step) {
      segs.push([0, y, 0], [-tick, y, 0]);
      const l = label(String(Number(y.toPrecision(6))), 'tick', PRIORITY.tick);
      l.userData.stay = true;
      l.center.set(1.15, 0.5);
      setLabel(l, l.element.textContent ?? '', [-tick, y, 0]);
      this.ticks.push(l);
    }
    this.content.add(...this.ticks);
    this.origin.center.set(1.05, this.yIsDown ? 1.2 : -0.2);
    setLabel(this.origin, '(0, 0)', [0, 0, 0]);
    // Just above the axis's end (below it when the window counts y down), clear of the last tick's number on the other side.
    this.xName.center.set(0, this.yIsDown ? 0.1 : 0.9);
    setLabel(this.xName, 'x (px)', [W * 1.1, 0, 0]);
    this.yName.center.set(0.5, this.yIsDown ? -0.1 : 1.1);
    setLabel(this.yName, 'y (px)', [0, H * 1.13, 0]);
  }
  /** What the image was last rendered from (see drawSignature): the same, and the target keeps it. */
  private imageSignature: number[] = [];
  override prepare(renderer: WebGLRenderer): void {
    this.imageScene.updateMatrixWorld();
    const signature = drawSignature(this.imageScene, this.imageCamera, [
      this.target.width,
      this.target.height,
      IMAGE_BACKGROUND.getHex(),
    ]);
    if (sameSignature(this.imageSignature, signature)) return;
    this.imageSignature = signature;
    const prevClear = renderer.getClearColor(new Color());
    const prevAlpha = renderer.getClearAlpha();
    renderer.setRenderTarget(this.target);
    renderer.setClearColor(IMAGE_BACKGROUND, 1);
    renderer.clear();
    renderer.render(this.imageScene, this.imageCamera);
    renderer.setRenderTarget(null);
    renderer.setClearColor(prevClear, prevAlpha);
  }
  /** The camera's image too, drawn into its target. */
  override drawsInto() {
    return [{ scene: this.imageScene, target: this.target, camera: this.imageCamera }, ...super.drawsInto()];
  }
  /** The image's target came back empty with the context: render it again. */
  override forgetDrawn(): void {
    this.imageSignature = [];
  }
  /** The view's own scene, and the image in its target. */
  override signature(): number[] {
    return [...super.signature(), ...this.imageSignature];
  }
  /** The window (framed by `frameWindow`, with room for the ticks). */
  protected extent(): P3[] {
    const [W, H] = this.window;
    return [
      [0, 0, 0],
      [W, H, 0],
    ];
  }
  protected override fit(): void {
    this.camera.zoom = 1;
    this.frameWindow();
    this.controls.saveState();
  }
  private viewSize: [number, number] = [300, 200];
  protected override setViewSize(width: number, height: number): void {
    this.viewSize = [width, height];
    this.frameWindow();
  }
  /**
   * An orthographic observer that shows the window and its axes (which run
   * on to 1.1 W and 1.13 H), centred, as large as they fit with room, in CSS
   * pixels (larger with the theme's text), for the tick labels (left, and
   * below, or above with y down) and the axis names.
   */
  private frameWindow(): void {
    const cam = this.camera as OrthographicCamera;
    const [W, H] = this.window;
    const [vw, vh] = this.viewSize;
    const k = palette.textScale;
    const margin = {
      left: 56 * k,
      right: 64 * k,
      bottom: (this.yIsDown ? 24 : 30) * k,
      top: (this.yIsDown ? 30 : 24) * k,
    };
    // What is drawn, in window units, as displayed (a y-down window is turned about its middle row: its y axis runs on below it).
    const x0 = 0,
      x1 = 1.1 * W,
      y0 = this.yIsDown ? -0.13 * H : 0,
      y1 = this.yIsDown ? H : 1.13 * H;
    const units = Math.max(
      (x1 - x0) / Math.max(40, vw - margin.left - margin.right),
      (y1 - y0) / Math.max(40, vh - margin.top - margin.bottom),
    );
    // The middle of the drawing plus its margins, at the middle of the view.
    const cx = (x0 - margin.left * units + x1 + margin.right * units) / 2;
    const cy = (y0 - margin.bottom * units + y1 + margin.top * units) / 2;
    cam.left = -(vw * units) / 2;
    cam.right = (vw * units) / 2;
    cam.top = (vh * units) / 2;
    cam.bottom = -(vh * units) / 2;
    cam.updateProjectionMatrix();
    if (!this.userMoved) {
      this.camera.position.set(cx, cy, 100);
      this.controls.target.set(cx, cy, 0);
      this.controls.update();
    }
  }
  override dispose(): void {
    super.dispose();
    this.target.dispose();
    this.image.geometry.dispose();
    this.demos?.dispose();
    this.image.material.dispose();
  }
}

/** diag(1, 1, 0, 1): the screen view draws points at depth 0. */
const FLATTEN_Z: Mat4 = new Float64Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1]);

/** The viewport rectangle from M_viewport itself (NDC x, y = ±1 mapped to window pixels), and the window that holds it. */
function viewportRect(S: Mat4) {
  const x0 = S[12]! - S[0]!,
    x1 = S[12]! + S[0]!,
    y0 = S[13]! - S[5]!,
    y1 = S[13]! + S[5]!;
  return { x0, x1, y0, y1, W: Math.max(x0, x1), H: Math.max(y0, y1) };
}

function rect(x0: number, y0: number, x1: number, y1: number): P3[] {
  return [
    [x0, y0, 0],
    [x1, y0, 0],
    [x1, y0, 0],
    [x1, y1, 0],
    [x1, y1, 0],
    [x0, y1, 0],
    [x0, y1, 0],
    [x0, y0, 0],
  ];
}
