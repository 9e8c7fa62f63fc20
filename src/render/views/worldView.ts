/**
 * World space: the model placed by M_object→world, the world axes and ground
 * grid, the camera with its own x, y, z axes (the columns of R) at t = eye,
 * and its view frustum, un-projected from the NDC cube through (P·V)⁻¹.
 */
import { GridHelper, PerspectiveCamera } from 'three';
import type { Mat4 } from '../../core/mat4';
import { trace, type Pipeline, type Trace } from '../../core/pipeline';
import { vertexOf } from '../../core/models';
import { BOX_EDGES, unprojectedCorners } from '../../core/volume';
import { Lines, Triad, UNIT, boxSegments, label, setLabel, type P3 } from '../primitives';
import { SpaceView, type ViewContext } from './spaceView';

/** Segments from the eye to the four near corners (a perspective camera's pyramid). */
export function eyePyramid(eye: P3, corners: readonly P3[]): P3[] {
  return [0, 1, 2, 3].flatMap((k) => [eye, corners[k]!]);
}

export class WorldView extends SpaceView {
  private readonly triad = new Triad(['x', 'y', 'z']);
  private readonly cameraTriad = new Triad(['x_cam', 'y_cam', 'z_cam'], 'axis camera-axis');
  private readonly grid = new GridHelper(20, 20, '#9aa3b5', '#dde1e8');
  private readonly frustum = new Lines('#3b3f4a');
  private readonly pyramid = new Lines('#3b3f4a', { opacity: 0.45 });
  private readonly eyeLabel = label('eye', 'point-label');
  private readonly targetLabel = label('target', 'point-label');
  private readonly targetLine = new Lines('#8a8f9c', { opacity: 0.6 });

  constructor(element: HTMLElement, onChange: () => void) {
    super('world', element, new PerspectiveCamera(35, 1, 0.1, 500), 'affine', onChange);
    this.observerDirection.set(1, 0.6, 0.35); // from the camera's right, so its axes and frustum are seen side-on
    this.content.add(this.triad, this.grid, this.cameraTriad, this.frustum, this.pyramid, this.eyeLabel, this.targetLabel, this.targetLine);
  }
  pointOf(t: Trace): P3 {
    return [t.world[0], t.world[1], t.world[2]];
  }
  protected spaceFromObject(p: Pipeline): Mat4 {
    return p.worldFromObject;
  }
  protected updateFurniture(ctx: ViewContext): void {
    const p = ctx.pipeline;
    this.triad.set([0, 0, 0], UNIT, 2);
    const eye = worldEye(p);
    const { x, y, z } = p.cameraAxes;
    this.cameraTriad.set(eye, [x, y, z], 0.9);
    const corners = unprojectedCorners(p.worldFromClip, p.depth.range);
    this.frustum.set(boxSegments(corners, BOX_EDGES));
    this.pyramid.visible = p.clipFromView[15] === 0; // perspective: w depends on z
    if (this.pyramid.visible) this.pyramid.set(eyePyramid(eye, corners));
    setLabel(this.eyeLabel, 'eye', eye);
    this.eyeLabel.center.set(0.5, -0.6);
    const target = ctx.target;
    setLabel(this.targetLabel, 'target', target);
    this.targetLine.set([eye, target]);
  }
  protected extent(ctx: ViewContext) {
    const p = ctx.pipeline;
    const model = [...Array(ctx.model.vertices.length / 3).keys()].map((i) => this.pointOf(trace(p, vertexOf(ctx.model, i))));
    return sphereOf([...framePoints(unprojectedCorners(p.worldFromClip, p.depth.range)), worldEye(p), [0, 0, 0], ...model]);
  }
}

/** The eye, t: the translation column of the camera placement [R t]. */
export function worldEye(p: Pipeline): P3 {
  const m = p.worldFromView;
  return [m[12]!, m[13]!, m[14]!];
}

/**
 * The part of a view volume an observer frames at first: the near face and
 * the volume cut 55 % of the way to the far face (a long frustum would leave
 * the model tiny; the wheel zooms out to the far plane).
 */
export function framePoints(corners: readonly P3[], t = 0.55): P3[] {
  const near = corners.slice(0, 4);
  const cut = near.map((a, k) => {
    const b = corners[k + 4]!;
    return [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t] as P3;
  });
  return [...near, ...cut];
}

/** A bounding sphere (centre of the box, half its diagonal) of a set of points. */
export function sphereOf(pts: readonly P3[]): { center: P3; radius: number } {
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (const q of pts) for (let i = 0; i < 3; i++) { lo[i] = Math.min(lo[i]!, q[i]!); hi[i] = Math.max(hi[i]!, q[i]!); }
  const center: P3 = [(lo[0]! + hi[0]!) / 2, (lo[1]! + hi[1]!) / 2, (lo[2]! + hi[2]!) / 2];
  return { center, radius: Math.hypot(hi[0]! - lo[0]!, hi[1]! - lo[1]!, hi[2]! - lo[2]!) / 2 };
}
