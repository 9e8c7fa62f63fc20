/**
 * View (eye) space: the camera at the origin looking down −z with +y up, its
 * frustum un-projected through M_projection⁻¹, the model at M_world→view ·
 * M_object→world, and the world's ground grid as the camera sees it.
 */
import { GridHelper, PerspectiveCamera } from 'three';
import type { Mat4 } from '../../core/mat4';
import type { Pipeline, Trace } from '../../core/pipeline';
import { BOX_EDGES, unprojectedCorners } from '../../core/volume';
import { Lines, Triad, UNIT, boxSegments, label, setLabel, type P3 } from '../primitives';
import { SpaceView, toThree, type ViewContext } from './spaceView';
import { eyePyramid, framePoints, sphereOf } from './worldView';

export class EyeView extends SpaceView {
  private readonly triad = new Triad(['x', 'y', 'z']);
  private readonly frustum = new Lines('#3b3f4a');
  private readonly pyramid = new Lines('#3b3f4a', { opacity: 0.45 });
  private readonly lookLine = new Lines('#8a8f9c', { opacity: 0.7 });
  private readonly lookLabel = label('looks down −z', 'point-label');
  private readonly worldGrid = new GridHelper(20, 20, '#b9bfcc', '#e6e9ef');

  constructor(element: HTMLElement, onChange: () => void) {
    super('view', element, new PerspectiveCamera(35, 1, 0.1, 500), 'affine', onChange);
    this.worldGrid.matrixAutoUpdate = false;
    this.content.add(this.worldGrid, this.triad, this.frustum, this.pyramid, this.lookLine, this.lookLabel);
  }
  pointOf(t: Trace): P3 {
    return [t.view[0], t.view[1], t.view[2]];
  }
  protected spaceFromObject(p: Pipeline): Mat4 {
    return p.viewFromObject;
  }
  protected updateFurniture(ctx: ViewContext): void {
    const p = ctx.pipeline;
    this.triad.set([0, 0, 0], UNIT, 1);
    const corners = unprojectedCorners(p.viewFromClip, p.depth.range);
    this.frustum.set(boxSegments(corners, BOX_EDGES));
    this.pyramid.visible = p.clipFromView[15] === 0;
    if (this.pyramid.visible) this.pyramid.set(eyePyramid([0, 0, 0], corners));
    const far = Math.max(...corners.map((c) => -c[2]));
    this.lookLine.set([[0, 0, 0], [0, 0, -far]]);
    setLabel(this.lookLabel, 'looks down −z', [0, 0, -Math.min(far, 1.6)]);
    this.lookLabel.center.set(-0.05, 1.3);
    toThree(p.viewFromWorld, this.worldGrid.matrix);
    this.worldGrid.matrixWorldNeedsUpdate = true;
  }
  protected extent(ctx: ViewContext) {
    const p = ctx.pipeline;
    return sphereOf([...framePoints(unprojectedCorners(p.viewFromClip, p.depth.range)), [0, 0, 0]]);
  }
}
