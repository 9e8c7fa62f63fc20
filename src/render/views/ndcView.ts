/**
 * NDC: the model after the perspective division (x, y, z) / w, done on the
 * GPU, inside the box [−1, 1]³ ([−1, 1]² × [0, 1] under the [0, 1] depth range).
 */
import { BufferGeometry, Mesh, PerspectiveCamera } from 'three';
import { identity, type Mat4 } from '../../core/math/mat4';
import type { Pipeline, Trace } from '../../core/pipeline/pipeline';
import { BOX_EDGES, ndcCorners } from '../../core/volume/volume';
import { Dots, Triad, UNIT, boxSegments, setClippedGeometry, type P3 } from '../primitives';
import { palette } from '../theme';
import { bindGlFromShown, createModelMaterial } from '../modelMaterial';
import type { ClippedMesh } from '../../core/volume/clipMesh';
import { SpaceView } from './spaceView';
import type { ViewContext } from './viewContext';

/** The colour of the vertices that clipping makes. */
export const MADE_COLOR = '#be185d';

export class NdcView extends SpaceView {
  private readonly triad = new Triad(['x', 'y', 'z']);
  /** What survives clipping, clipped on the CPU in clip space and then divided: the right picture. */
  private readonly clippedMaterial = createModelMaterial('affine');
  private readonly clippedMesh = new Mesh(new BufferGeometry(), this.clippedMaterial);
  /** The clipped mesh the geometry holds (the store keeps it while clipping's inputs stay). */
  private shownClip: ClippedMesh | null = null;
  private readonly made = new Dots(MADE_COLOR);

  constructor(element: HTMLElement, onChange: () => void) {
    super('ndc', element, new PerspectiveCamera(35, 1, 0.05, 100), 'ndc', onChange);
    this.clippedMesh.frustumCulled = false;
    bindGlFromShown(this.clippedMesh, this.clippedMaterial);
    this.scene.add(this.clippedMesh);
    this.content.add(this.triad, this.made);
  }
  pointOf(t: Trace): P3 | null {
    return t.ndc ? [t.ndc[0], t.ndc[1], t.ndc[2]] : null;
  }
  protected override yDown(p: Pipeline): boolean {
    return p.depth.ndcYDown; // Vulkan: NDC (and clip) y points down the image
  }
  protected override pickTransform(p: Pipeline) {
    return { m: p.clipFromObject, divide: 'w' as const };
  }
  protected spaceFromObject(p: Pipeline): Mat4 {
    return p.clipFromObject;
  }
  protected override spaceFromClip(): Mat4 {
    return identity();
  }
  protected override clipsOtherParts(ctx: ViewContext): boolean {
    return !ctx.divideFirst;
  }
  protected updateFurniture(ctx: ViewContext): void {
    const p = ctx.pipeline;
    this.lines.segments(boxSegments(ndcCorners(p.depth.range), BOX_EDGES), palette.line);
    this.triad.set(this.lines, [0, 0, 0], UNIT, 1.35);
    // Right order: the CPU-clipped mesh, with the GPU drawing only the ghost of what was cut away.
    // Wrong order (divide first): every vertex divided, w ≤ 0 included, and nothing clipped.
    // (A point model has no triangles to clip: its points outside the box are ghosted.)
    const c = ctx.divideFirst || ctx.model.points ? null : ctx.clipped;
    const u = this.material.uniforms;
    u.onlyOutside.value = c ? 1 : 0;
    u.keepBehind.value = ctx.divideFirst ? 1 : 0;
    this.clippedMesh.visible = c !== null;
    this.made.visible = c !== null;
    if (c) {
      if (c !== this.shownClip) {
        this.shownClip = c;
        setClippedGeometry(this.clippedMesh, c);
      }
      this.clippedMaterial.uniforms.checker.value = u.checker.value;
      this.clippedMaterial.uniforms.displayFromSpace.value.copy(u.displayFromSpace.value);
      this.clippedMaterial.uniforms.ghostColor.value.copy(u.ghostColor.value);
      this.made.set(c.made.map((m) => [m[0]! / m[3]!, m[1]! / m[3]!, m[2]! / m[3]!] as P3));
    }
  }
  override dispose(): void {
    super.dispose();
    this.clippedMesh.geometry.dispose();
    this.clippedMaterial.dispose();
    this.made.dispose();
  }
  /** The NDC box and the axes' tips. */
  protected extent(ctx: ViewContext): P3[] {
    return [...ndcCorners(ctx.pipeline.depth.range), ...this.triad.tips()];
  }
}
