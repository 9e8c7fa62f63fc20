/**
 * The shader exercise on the page (src/core/practice/shaderFix.ts): the shader
 * posed goes into the vertex-shader card, which the panel shows beside the
 * exercise; the target picture follows what the student's shader gives as
 * they type; Check sends that output, gl_Position per vertex.
 */
import { effect } from '@preact/signals-core';
import { clipCoordinates } from '../../core/volume/clipMesh';
import { pictureOf, pictureOfClip, pictureUnder } from '../../core/models/picture';
import type { Exercise } from '../../core/practice/exercise';
import type { Answer } from '../../core/practice/check';
import type { Store } from '../../state/store';
import { targetPicture } from './targetPicture';

export interface ShaderExercise {
  /** The target picture of the exercise posed, following the shader (the previous one's stops). */
  picture(ex: Exercise): HTMLElement;
  /** What the shader gives now: the answer Check sends. */
  answer(): Answer;
  /** Show the shader's card open beside the exercise (true), or let the panel be as it was (false). */
  showCard(on: boolean): void;
}

export function createShaderExercise(store: Store): ShaderExercise {
  let stop: (() => void) | null = null;
  const card = () => document.querySelector<HTMLDetailsElement>('details.shader-card');
  return {
    picture(ex) {
      stop?.();
      const { params, model } = ex.scene;
      const figure = targetPicture(
        params,
        model,
        pictureOf(params, model),
        null,
        `The target picture (solid) and the picture your vertex shader makes now (dashed), in the ` +
          `${params.viewport.width} × ${params.viewport.height} px window`,
        'Target: solid. Your shader now: dashed. Each shader that compiles is tried at once; Check answers.',
      );
      stop = effect(() => {
        const clip = store.shaderClip.value;
        const pl = store.pipeline.value;
        figure.draw(clip ? pictureOfClip(pl, model, clip) : pictureUnder(pl, model));
      });
      return figure.element;
    },
    answer() {
      const clip = store.shaderClip.peek();
      return { clip: clip ?? clipCoordinates(store.model.peek(), store.pipeline.peek().clipFromObject) };
    },
    showCard(on) {
      document.documentElement.classList.toggle('practicing-shader', on);
      const c = card();
      if (on && c && !c.open) c.open = true; // (its editor loads with its opening)
      if (!on) {
        stop?.();
        stop = null;
      }
    },
  };
}
