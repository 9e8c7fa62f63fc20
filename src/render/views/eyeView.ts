/**
 * View (eye) space: the camera at the origin looking down −z with +y up, its
 * frustum un-projected through M_projection⁻¹, the model at M_world→view ·
 * M_object→world.
 */
import { PerspectiveCamera } from 'three';
import type { Mat4 } from '../../core/math/mat4';
import { trace, type Pipeline, type Trace } from '../../core/pipeline/pipeline';
import { BOX_EDGES, unprojectedCorners } from '../../core/volume/volume';
import { Triad, UNIT, boxSegments, label, setLabel, type P3 } from '../primitives';
import { palette } from '../theme';
import { SpaceView } from './spaceView';
import type { ViewContext } from './viewContext';
import type { Editor } from '../handles/editor';
import { eyePyramid, isPerspective } from './worldView';
import { boundsCorners } from '../../core/models/models';

export class EyeView extends SpaceView {
  private readonly triad = new Triad(['x', 'y', 'z']);
  private readonly lookLabel = label('looks down −z', 'point-label');

  constructor(element: HTMLElement, onChange: () => void, editor: Editor) {
    super('view', element, new PerspectiveCamera(35, 1, 0.1, 500), 'affine', onChange);
    this.withHandles((m) => m.eyeHandles(this.handleHost(editor)));
    this.lookLabel.center.set(-0.05, 1.3);
    this.content.add(this.triad, this.lookLabel);
  }
  pointOf(t: Trace): P3 {
    return [t.view[0], t.view[1], t.view[2]];
  }
  protected spaceFromObject(p: Pipeline): Mat4 {
    return p.viewFromObject;
  }
  protected updateFurniture(ctx: ViewContext): void {
    const p = ctx.pipeline;
    this.triad.set(this.lines, [0, 0, 0], UNIT, 1);
    const corners = unprojectedCorners(p.viewFromClip, p.depth.range);
    this.lines.segments(boxSegments(corners, BOX_EDGES), palette.line);
    if (isPerspective(p)) this.lines.segments(eyePyramid([0, 0, 0], corners), palette.line, 0.45);
    const far = Math.max(...corners.map((c) => -c[2]));
    this.lines.segments(
      [
        [0, 0, 0],
        [0, 0, -far],
      ],
      palette.guide,
      0.7,
    );
    setLabel(this.lookLabel, 'looks down −z', [0, 0, -Math.min(far, 1.6)]);
    this.handles?.update(ctx.params, p, [0, 0, 0]);
  }
  /** The view volume, the eye at the origin with its axes, and the model. */
  protected extent(ctx: ViewContext): P3[] {
    const p = ctx.pipeline;
    // (Every part's bounding box, each placed by its M: affine, so the box holds the part.)
    const model = this.shownParts(ctx).flatMap((o) =>
      boundsCorners(o.model).map((c) => this.pointOf(trace(o.pipeline, c))),
    );
    return [...unprojectedCorners(p.viewFromClip, p.depth.range), [0, 0, 0], ...this.triad.tips(), ...model];
  }
}
