/**
 * The Utah teapot as a model (loaded on first use, in a chunk of its own with
 * three.js's TeapotGeometry add-on and the fitting, which the first frame
 * does not need): its vertices centred on the origin and scaled to fit
 * [−1, 1]³, each triangle coloured by the way it faces, as the other models.
 */
import { TeapotGeometry } from 'three/addons/geometries/TeapotGeometry.js';
import { MODEL_TITLES, type Model } from '../core/models/models';
import { modelFromTriangles } from '../core/models/modelFromMesh';

export function teapotModel(): Model {
  const g = new TeapotGeometry(1, 6);
  const position = g.getAttribute('position');
  const index = g.getIndex();
  const m = modelFromTriangles(
    'teapot',
    MODEL_TITLES.teapot,
    Float64Array.from(position.array as ArrayLike<number>),
    Uint32Array.from(index!.array as ArrayLike<number>),
  ).model;
  g.dispose();
  return m;
}
