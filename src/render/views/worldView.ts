/**
 * World space: the model placed by M_object→world, the world axes and ground
 * grid, the camera with its own x, y, z axes (the columns of R) at t = eye,
 * and its view frustum, un-projected from the NDC cube through (P·V)⁻¹.
 */
import { PerspectiveCamera } from 'three';
import type { Mat4 } from '../../core/math/mat4';
import { boundsCorners } from '../../core/models/models';
import { trace, type Pipeline, type Trace } from '../../core/pipeline/pipeline';
import { BOX_EDGES, unprojectedCorners } from '../../core/volume/volume';
import { Triad, UNIT, boxSegments, gridSegments, label, setLabel, type P3 } from '../primitives';
import { palette } from '../theme';
import { PRIORITY } from '../labelLayer';
import { partsDrawing, SpaceView } from './spaceView';
import type { ViewContext } from './viewContext';
import type { Editor } from '../handles/editor';
import type { StepGhosts } from './stepGhosts';
import type { PartFrames } from './partsLayer';

/** Segments from the eye to the four near corners (a perspective camera's pyramid). */
export function eyePyramid(eye: P3, corners: readonly P3[]): P3[] {
  return [0, 1, 2, 3].flatMap((k) => [eye, corners[k]!]);
}

/** Whether M_projection is perspective (w depends on z): its bottom row is not (0 0 0 1). */
export function isPerspective(p: Pipeline): boolean {
  return p.clipFromView[15] === 0;
}

export class WorldView extends SpaceView {
  private readonly triad = new Triad(['x', 'y', 'z']);
  private readonly cameraTriad = new Triad(['x_cam', 'y_cam', 'z_cam'], 'axis camera-axis', PRIORITY.camera);
  private readonly eyeLabel = label('eye', 'point-label');
  private readonly targetLabel = label('target', 'point-label');
  /** The modeling steps' ghosts (stepGhosts.ts): a chunk loaded the first time the panel shows the steps. */
  private ghosts: StepGhosts | null = null;
  private ghostsLoading = false;
  /** In a scene of parts, each part's frame and name (partsLayer.ts, loaded with the parts' drawing). */
  private partFrames: PartFrames | null = null;

  constructor(element: HTMLElement, onChange: () => void, editor: Editor) {
    super('world', element, new PerspectiveCamera(35, 1, 0.1, 500), 'affine', onChange);
    this.withHandles((m) => m.worldHandles(this.handleHost(editor)));
    this.observerDirection.set(1, 0.6, 0.35); // from the camera's right, so its axes and frustum are seen side-on
    this.eyeLabel.center.set(1.25, 0.5); // to the left of the eye, clear of the camera's axes
    this.content.add(this.triad, this.cameraTriad, this.eyeLabel, this.targetLabel);
  }
  /** Follow how the panel shows the modeling steps (store.steps), in this view alone. */
  showSteps(steps: ViewContext['steps']): void {
    if (this.ctx && this.ctx.steps !== steps) this.update({ ...this.ctx, steps });
  }
  pointOf(t: Trace): P3 {
    return [t.world[0], t.world[1], t.world[2]];
  }
  protected spaceFromObject(p: Pipeline): Mat4 {
    return p.worldFromObject;
  }
  protected updateFurniture(ctx: ViewContext): void {
    const p = ctx.pipeline;
    const grid = gridSegments(12, 6);
    this.lines.segments(grid.lines, palette.gridLine).segments(grid.axes, palette.gridAxis);
    this.triad.set(this.lines, [0, 0, 0], UNIT, 2);
    const eye = worldEye(p);
    const { x, y, z } = p.cameraAxes;
    this.cameraTriad.set(this.lines, eye, [x, y, z], 0.9);
    const corners = unprojectedCorners(p.worldFromClip, p.depth.range);
    this.lines.segments(boxSegments(corners, BOX_EDGES), palette.line);
    if (isPerspective(p)) this.lines.segments(eyePyramid(eye, corners), palette.line, 0.45);
    const target = ctx.params.viewing.target;
    this.lines.segments([eye, target], palette.guide, 0.6);
    setLabel(this.eyeLabel, 'eye', eye);
    setLabel(this.targetLabel, 'target', target);
    const wanted = ctx.steps.shown || ctx.steps.at !== null || (ctx.steps.alone === true && ctx.otherParts.length > 0);
    if (wanted && !this.ghosts && !this.ghostsLoading) {
      this.ghostsLoading = true;
      void import('./stepGhosts').then(({ StepGhosts }) => {
        this.ghosts = new StepGhosts(this.content);
        if (this.ctx) this.update(this.ctx);
        this.changed();
      });
    }
    const drawing = partsDrawing();
    if (drawing && ctx.otherParts.length && !this.partFrames) this.partFrames = new drawing.PartFrames(this.content);
    this.partFrames?.draw(this.lines, ctx);
    this.ghosts?.draw(this.lines, ctx);
    this.handles?.update(ctx.params, p, eye, ctx.steps.selected);
  }
  /** The view volume, the eye with its axes, the world's axes and the model. */
  protected extent(ctx: ViewContext): P3[] {
    const p = ctx.pipeline;
    // Each part's bounding box placed by its M (affine: it holds the part), not every vertex: a million-triangle model costs the same.
    const model = this.shownParts(ctx).flatMap((o) =>
      boundsCorners(o.model).map((c) => this.pointOf(trace(o.pipeline, c))),
    );
    // While the steps are shown, the view frames the model, its ghosts and the world's axes: the lesson is there.
    if (ctx.steps.shown) return [...this.triad.tips(), [0, 0, 0], ...model, ...(this.ghosts?.extent(ctx) ?? [])];
    return [
      ...unprojectedCorners(p.worldFromClip, p.depth.range),
      worldEye(p),
      ...this.cameraTriad.tips(),
      ...this.triad.tips(),
      ...model,
    ];
  }
}

/** The eye, t: the translation column of the camera placement [R t]. */
export function worldEye(p: Pipeline): P3 {
  const m = p.worldFromView;
  return [m[12]!, m[13]!, m[14]!];
}
