/**
 * What a scene of more than one part needs beyond a scene of one, a chunk of
 * its own (state/partModels.ts loads it): the tree's checks, the link's
 * `parts`, the other parts' placing, the parts' models and the presets. A scene of one part, the scene
 * of every link without `parts`, loads none of it.
 */
import { PART_MODEL_MAKERS } from '../core/parts/presets';
import { modelReady, PART_MODELS, registerModel } from '../core/models/models';
import { usePartsCheck } from '../core/parts/parts';
import { checkParts } from '../core/parts/check';
import { readParts, writeParts } from './partsLink';
import { usePartsLink } from './url';
import { placeOtherParts } from './otherParts';
import { usePlaceOthers } from './store';

export { PART_PRESETS } from '../core/parts/presets';

/** Make all of it available (once): the store takes scenes of parts, the link reads and writes them, `modelById('wheel')` works. */
export function installPartsSupport(): void {
  if (!PART_MODELS.every(modelReady)) for (const make of PART_MODEL_MAKERS) registerModel(make());
  usePartsCheck(checkParts);
  usePartsLink({ read: readParts, write: writeParts });
  usePlaceOthers(placeOtherParts);
}
