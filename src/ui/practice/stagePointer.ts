/**
 * A named mistake points at its stage: a button beside the verdict ("What
 * stage 3, projection, does") that opens what the stage's card says of it.
 * The cards themselves are hidden while an exercise is posed: their numbers
 * would answer it.
 */
import type { Pipeline } from '../../core/pipeline/pipeline';
import { STAGE_INFO, STAGES, type Stage } from '../../core/pipeline/spaces';
import { h, setFlag, setText } from '../dom';
import { stageExplanation } from '../panel/strip';

export interface StagePointer {
  /** The button and the text it opens. */
  elements: [HTMLElement, HTMLElement];
  /** Point at a stage (null: hide both). */
  point(stage: Stage | null): void;
}

export function createStagePointer(pipeline: () => Pipeline): StagePointer {
  const button = h('button', {
    type: 'button',
    class: 'practice-stage',
    hidden: true,
    'aria-expanded': 'false',
    'aria-controls': 'practice-stage-text',
  });
  const text = h('p', { class: 'practice-stage-text note', id: 'practice-stage-text', hidden: true });
  let stage: Stage | null = null;
  button.addEventListener('click', () => {
    if (!stage) return;
    const info = STAGE_INFO[stage];
    setText(
      text,
      `${STAGES.indexOf(stage) + 1} · ${info.title} (${stage === 'division' ? '÷ w' : info.symbol}): ` +
        `${stageExplanation(stage, pipeline().depth)}`,
    );
    const open = text.hidden;
    setFlag(text, 'hidden', !open);
    button.setAttribute('aria-expanded', String(open));
  });
  return {
    elements: [button, text],
    point(to) {
      stage = to;
      setFlag(button, 'hidden', stage === null);
      setFlag(text, 'hidden', true);
      button.setAttribute('aria-expanded', 'false');
      if (stage)
        setText(button, `What stage ${STAGES.indexOf(stage) + 1}, ${STAGE_INFO[stage].title.toLowerCase()}, does`);
    },
  };
}
