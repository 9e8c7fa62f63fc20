/** Object space: the model in its own frame, with its axes and a ground grid. */
import { PerspectiveCamera } from 'three';
import { identity, type Mat4 } from '../../core/math/mat4';
import type { Trace } from '../../core/pipeline/pipeline';
import { boundsCorners } from '../../core/models/models';
import { Triad, UNIT, gridSegments, type P3 } from '../primitives';
import { palette } from '../theme';
import { SpaceView } from './spaceView';
import type { ViewContext } from './viewContext';

/** The ground grid's size and the axes' length, object units. */
const GRID = 4,
  AXIS = 1.6;

export class ObjectView extends SpaceView {
  private readonly triad = new Triad(['x', 'y', 'z']);

  constructor(element: HTMLElement, onChange: () => void) {
    super('object', element, new PerspectiveCamera(35, 1, 0.1, 100), 'affine', onChange);
    this.content.add(this.triad);
  }
  pointOf(t: Trace): P3 {
    return [t.object[0], t.object[1], t.object[2]];
  }
  protected override drawsOtherParts(): boolean {
    return false;
  }
  protected spaceFromObject(): Mat4 {
    return identity();
  }
  protected updateFurniture(): void {
    const grid = gridSegments(GRID, 4);
    this.lines.segments(grid.lines, palette.gridLine).segments(grid.axes, palette.gridAxis);
    this.triad.set(this.lines, [0, 0, 0], UNIT, AXIS);
  }
  /** The model's bounding box (as cheap for a million triangles as for eight), the axes' tips and the grid. */
  protected extent(ctx: ViewContext): P3[] {
    return [
      ...boundsCorners(ctx.model),
      ...this.triad.tips(),
      [-GRID / 2, 0, -GRID / 2],
      [GRID / 2, 0, GRID / 2],
      [-GRID / 2, 0, GRID / 2],
      [GRID / 2, 0, -GRID / 2],
    ];
  }
}
