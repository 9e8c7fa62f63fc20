/**
 * Clip space: the model at its clip coordinates (x, y, z) — w is shown by
 * colour — and the image of the view frustum, the region −w ≤ x, y, z ≤ w
 * (0 ≤ z ≤ w under the [0, 1] depth range), whose near face has w = n and
 * far face w = f. Left-handed spaces are shown with z away from the observer.
 */
import { PerspectiveCamera } from 'three';
import { identity, type Mat4 } from '../../core/math/mat4';
import { trace, type Pipeline, type Trace } from '../../core/pipeline/pipeline';
import { boundsCorners } from '../../core/models/models';
import { BOX_EDGES, clipVolumeCorners, clipWRange } from '../../core/volume/volume';
import { morphToNdc } from '../../core/pipeline/division';
import { Dots, Triad, UNIT, boxSegments, label, setLabel, sphereOf, type P3 } from '../primitives';
import { palette } from '../theme';
import { PRIORITY } from '../labelLayer';
import { MADE_COLOR } from './ndcView';
import { SpaceView } from './spaceView';
import type { ViewContext } from './viewContext';
import { shaderEngine } from '../../state/shaderEngine';

const fmt = (v: number) => String(Number(v.toPrecision(4))).replace('-', '−');

export class ClipView extends SpaceView {
  private readonly triad = new Triad(['x', 'y', 'z']);
  private readonly nearLabel = label('', 'point-label', PRIORITY.plane);
  private readonly farLabel = label('', 'point-label', PRIORITY.plane);
  /** The vertices clipping makes, where the edges cross the planes −w ≤ x, y, z ≤ w. */
  private readonly made = new Dots(MADE_COLOR);

  constructor(element: HTMLElement, onChange: () => void) {
    super('clip', element, new PerspectiveCamera(35, 1, 0.1, 1000), 'clip', onChange);
    this.content.add(this.triad, this.nearLabel, this.farLabel, this.made);
    // The planes' names beside the volume, not across its edges (in the projector theme's wide lines, unreadable).
    this.nearLabel.userData.clearOfLines = this.farLabel.userData.clearOfLines = true;
  }
  /** The division morph s: 0 shows clip coordinates, 1 shows NDC (see morphToNdc). */
  private morph = 0;
  setMorph(s: number): void {
    if (s === this.morph) return;
    this.morph = s;
    if (this.ctx) this.update(this.ctx);
  }
  pointOf(t: Trace): P3 | null {
    return morphToNdc(t.clip, this.morph);
  }
  /** While it morphs, the volume is scaled to keep its size on screen: what changes is its shape. */
  protected override displayScale(ctx: ViewContext): [number, number, number] {
    if (this.morph === 0) return [1, 1, 1];
    const c4 = this.corners(ctx.pipeline);
    const r0 = sphereOf(c4.map(([x, y, z]) => [x, y, z] as P3)).radius;
    const r = sphereOf(c4.map((c) => morphToNdc(c, this.morph) ?? ([c[0], c[1], c[2]] as P3))).radius;
    const k = r > 0 ? r0 / r : 1;
    return [k, k, k];
  }
  protected override yDown(p: Pipeline): boolean {
    return p.depth.ndcYDown; // Vulkan: NDC (and clip) y points down the image
  }
  protected override pickTransform(p: Pipeline) {
    return { m: p.clipFromObject, divide: 'morph' as const, s: this.morph };
  }
  protected spaceFromObject(p: Pipeline): Mat4 {
    return p.clipFromObject;
  }
  protected override spaceFromClip(): Mat4 {
    return identity();
  }
  private corners(p: Pipeline) {
    return clipVolumeCorners(p.clipFromView, p.viewFromClip, p.depth.range);
  }
  protected updateFurniture(ctx: ViewContext): void {
    const p = ctx.pipeline;
    const c4 = this.corners(p);
    // The volume's corners all have w > 0, so every one has a morphed position.
    const c3 = c4.map((c) => morphToNdc(c, this.morph) ?? ([c[0], c[1], c[2]] as P3));
    this.material.uniforms.morph.value = this.morph;
    const edges = boxSegments(c3, BOX_EDGES);
    this.lines.segments(edges, palette.line);
    this.labels.setLines(this.content, edges);
    const [wMin, wMax] = clipWRange(p.clipFromView, p.viewFromClip, p.depth.range);
    this.material.uniforms.wRange.value.set(wMin, wMax);
    const { radius } = sphereOf(c3);
    this.triad.set(this.lines, [0, 0, 0], UNIT, Math.max(0.6, radius * 0.12));
    // Corner 1 is the near face's (+x, −y) corner; the far face's name sits under the middle of its edge from corner 6,
    // (−x, +y), to corner 7, (+x, +y), where no other edge of the volume meets it.
    setLabel(this.nearLabel, `near: w = ${fmt(c4[1]![3])}`, c3[1]!);
    const [a, b] = [c3[6]!, c3[7]!];
    setLabel(this.farLabel, `far: w = ${fmt(c4[7]![3])}`, [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2]);
    this.nearLabel.center.set(-0.1, -0.4);
    this.made.visible = ctx.clipped !== null && !ctx.divideFirst;
    if (ctx.clipped)
      this.made.set(
        ctx.clipped.made.flatMap((m) => {
          const at = morphToNdc(m as unknown as [number, number, number, number], this.morph);
          return at ? [at] : [];
        }),
      );
    this.farLabel.center.set(0.5, -0.3); // under the edge, inside the volume: the far face is at the edge of the view
  }
  /**
   * The clip volume, the origin and the model, at their clip x, y, z (as
   * the morph shows them). The model's box counts where its corners are in
   * front of the eye and not far outside the volume (a model behind the
   * camera or far off to one side would leave the volume tiny).
   */
  protected extent(ctx: ViewContext): P3[] {
    const p = ctx.pipeline;
    const volume = this.corners(p).map((c) => morphToNdc(c, this.morph) ?? ([c[0], c[1], c[2]] as P3));
    const reach = 1.5 * sphereOf(volume).radius;
    // (The student's shader moves the vertices as no matrix does: the box of what it gave, then.)
    const engine = shaderEngine();
    const corners = this.shownParts(ctx).flatMap((o) =>
      o.shaderClip && engine ? engine.box(o.shaderClip) : boundsCorners(o.model).map((c) => trace(o.pipeline, c).clip),
    );
    const model = corners.flatMap((c) => {
      const at = morphToNdc(c, this.morph);
      return at && Math.hypot(...at) <= reach ? [at] : [];
    });
    return [...volume, [0, 0, 0], ...this.triad.tips(), ...model];
  }
}
