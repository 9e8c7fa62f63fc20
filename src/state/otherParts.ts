/**
 * The parts of a scene besides the one in hand, each as the pipeline places
 * it (pipelineOfPart) and clipped as the model is: the store's `otherParts`,
 * part of the scenes of parts' chunk (state/partsSupport.ts).
 */
import { modelById } from '../core/models';
import { pipelineOfPart } from '../core/pipeline';
import type { PlaceOthers } from './store';

/** Each other part; one is clipped again only when its model or its P · V · M changed since `last`. */
export const placeOtherParts: PlaceOthers = (d, pl, last, clip) =>
  d.parts.flatMap((q, index) => {
    if (index === d.part) return [];
    const model = modelById(q.model),
      placed = pipelineOfPart(pl, index);
    const before = last.find((o) => o.index === index);
    const same =
      before &&
      before.model === model &&
      before.pipeline.depth.range === d.depth.range &&
      before.pipeline.clipFromObject.every((x, i) => x === placed.clipFromObject[i]);
    return [
      {
        index,
        model,
        pipeline: placed,
        clipped: same ? before.clipped : clip(model, placed.clipFromObject, null, d.depth.range),
      },
    ];
  });
