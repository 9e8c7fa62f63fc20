/**
 * The Utah teapot from three.js's TeapotGeometry add-on (loaded on first
 * use, in a chunk of its own), turned into a model: its vertices centred on
 * the origin and scaled to fit [−1, 1]³, each triangle coloured by the way it
 * faces (as the other models), then registered with the core's models.
 */
import { MODEL_TITLES, modelReady, registerModel, type Model } from '../core/models';
import { modelFromTriangles } from '../core/modelFromMesh';

type AddOn = typeof import('three/addons/geometries/TeapotGeometry.js');
let addOn: Promise<AddOn> | null = null;
const loadAddOn = () => (addOn ??= import('three/addons/geometries/TeapotGeometry.js'));

/** Build the model from the add-on and register it (once: 15–60 ms with SwiftShader's machine busy). */
function build({ TeapotGeometry }: AddOn): void {
  if (modelReady('teapot')) return;
  const g = new TeapotGeometry(1, 6);
  const position = g.getAttribute('position');
  const index = g.getIndex();
  const m: Model = modelFromTriangles('teapot', MODEL_TITLES.teapot, Float64Array.from(position.array as ArrayLike<number>), Uint32Array.from(index!.array as ArrayLike<number>)).model;
  g.dispose();
  registerModel(m);
}

/** Make the teapot available (once); resolves when `modelById('teapot')` works. */
export function loadTeapot(): Promise<void> {
  if (modelReady('teapot')) return Promise.resolve();
  return loadAddOn().then(build);
}

/**
 * Have the teapot ready before it is asked for (so that the API can switch
 * to it at once): the add-on's chunk now, the model built when the page is
 * idle, not in the middle of a drag (it was a long task there).
 */
export function preloadTeapot(): Promise<void> {
  const idle = (fn: () => void) => (typeof requestIdleCallback === 'function' ? requestIdleCallback(fn, { timeout: 10_000 }) : setTimeout(fn, 0));
  return loadAddOn().then((a) => new Promise<void>((done) => idle(() => (build(a), done()))));
}
