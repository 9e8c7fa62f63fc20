/**
 * The parts of a scene besides the one in hand, each as the pipeline places
 * it (pipelineOfPart) and clipped as the model is: the store's `otherParts`,
 * part of the scenes of parts' chunk (state/partsSupport.ts).
 */
import { modelById } from '../core/models/models';
import { pipelineOfPart } from '../core/pipeline/pipeline';
import type { PlaceOthers } from './store';

/**
 * Each other part, run through the student's shader when there is one (its
 * modelMatrix the part's M). One the matrices place is clipped again only
 * when its model or its P · V · M changed since `last`.
 */
export const placeOtherParts: PlaceOthers = (d, pl, last, clip, runShader) =>
  d.parts.flatMap((q, index) => {
    if (index === d.part) return [];
    const model = modelById(q.model),
      placed = pipelineOfPart(pl, index),
      shaderClip = runShader(model, placed);
    const before = last.find((o) => o.index === index);
    const same =
      before &&
      !shaderClip &&
      !before.shaderClip &&
      before.model === model &&
      before.pipeline.depth.range === d.depth.range &&
      before.pipeline.clipFromObject.every((x, i) => x === placed.clipFromObject[i]);
    return [
      {
        index,
        model,
        pipeline: placed,
        shaderClip,
        clipped: same ? before.clipped : clip(model, placed.clipFromObject, shaderClip, d.depth.range),
      },
    ];
  });
