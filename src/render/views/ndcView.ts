/**
 * NDC: the model after the perspective division (x, y, z) / w, done on the
 * GPU, inside the box [−1, 1]³ ([−1, 1]² × [0, 1] under the [0, 1] depth range).
 */
import { PerspectiveCamera } from 'three';
import type { Mat4 } from '../../core/mat4';
import type { Pipeline, Trace } from '../../core/pipeline';
import { BOX_EDGES, ndcCorners } from '../../core/volume';
import { LINE_COLOR, Triad, UNIT, boxSegments, type P3 } from '../primitives';
import { SpaceView } from './spaceView';

export class NdcView extends SpaceView {
  private readonly triad = new Triad(['x', 'y', 'z']);

  constructor(element: HTMLElement, onChange: () => void) {
    super('ndc', element, new PerspectiveCamera(35, 1, 0.05, 100), 'ndc', onChange);
    this.content.add(this.triad);
  }
  pointOf(t: Trace): P3 | null {
    return t.ndc ? [t.ndc[0], t.ndc[1], t.ndc[2]] : null;
  }
  protected spaceFromObject(p: Pipeline): Mat4 {
    return p.clipFromObject;
  }
  protected updateFurniture({ pipeline: p }: { pipeline: Pipeline }): void {
    this.lines.segments(boxSegments(ndcCorners(p.depth.range), BOX_EDGES), LINE_COLOR);
    this.triad.set(this.lines, [0, 0, 0], UNIT, 1.35);
  }
  protected extent() {
    return { center: [0, 0, 0] as P3, radius: 1.9 };
  }
}
