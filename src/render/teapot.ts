/**
 * The Utah teapot from three.js's TeapotGeometry add-on (loaded on first
 * use, in a chunk of its own), turned into a model: its vertices centred on
 * the origin and scaled to fit [−1, 1]³, each triangle coloured by the way it
 * faces (as the other models), then registered with the core's models.
 */
import { MODEL_TITLES, modelReady, registerModel, type Model } from '../core/models';
import { modelFromTriangles } from '../core/modelFromMesh';

let loading: Promise<void> | null = null;

/** Make the teapot available (once); resolves when `modelById('teapot')` works. */
export function loadTeapot(): Promise<void> {
  if (modelReady('teapot')) return Promise.resolve();
  loading ??= import('three/addons/geometries/TeapotGeometry.js').then(({ TeapotGeometry }) => {
    const g = new TeapotGeometry(1, 6);
    const position = g.getAttribute('position');
    const index = g.getIndex();
    const m: Model = modelFromTriangles('teapot', MODEL_TITLES.teapot, Float64Array.from(position.array as ArrayLike<number>), Uint32Array.from(index!.array as ArrayLike<number>)).model;
    g.dispose();
    registerModel(m);
  });
  return loading;
}
