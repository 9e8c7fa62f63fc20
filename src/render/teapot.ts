/**
 * The Utah teapot (src/render/teapotModel.ts, in a chunk of its own),
 * registered with the core's models when it has come and been built.
 */
import { modelReady, registerModel } from '../core/models/models';
import { whenIdle } from '../state/deferred';

type AddOn = typeof import('./teapotModel');
let addOn: Promise<AddOn> | null = null;
const loadAddOn = () => (addOn ??= import('./teapotModel'));

/** Build the model and register it (once: 15–60 ms with SwiftShader's machine busy). */
function build({ teapotModel }: AddOn): void {
  if (!modelReady('teapot')) registerModel(teapotModel());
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
  return loadAddOn().then(
    (a) =>
      new Promise<void>((done) =>
        whenIdle(() => {
          build(a);
          return done();
        }, 10_000),
      ),
  );
}
