/**
 * "Show me": the answer of an exercise in words, and played in the views.
 * The view where it is read is lit (`answer-here`), with the exercise's
 * vertex probed there, and when the answer lies past the division (NDC, the
 * window, a pixel, a depth) the clip view plays the division first, the
 * vertex moving to its NDC place.
 */
import { matrixLetter, type Exercise } from '../../core/practice/exercise';
import type { Space } from '../../core/pipeline/spaces';
import type { Store } from '../../state/store';
import { translateStepIndex } from '../../core/pipeline/stepReadings';
import { afterText } from '../../core/practice/steps';
import { formatNumber } from '../format';
import { playDivision } from '../views/controls';

/** The answer, as "Show me" says it; for a repair and a set-up, what it did to the scene. */
export function answerText(ex: Exercise): string {
  if (ex.repair) {
    const [i, j] = ex.repair.cell;
    return (
      `The answer: row ${i + 1}, column ${j + 1} should be ${formatNumber(ex.repair.right[i]![j]!, 3)} (it was ` +
      `${formatNumber(ex.repair.wrong[i]![j]!, 3)}); the grid and the views now have it.`
    );
  }
  if (ex.setup) return `One way: ${setupWay(ex)}; the scene now has it.`;
  if (ex.shaderFix)
    return (
      `The answer: line ${ex.shaderFix.line} is gl_Position = projectionMatrix * viewMatrix * modelMatrix * ` +
      `vec4(position, 1.0); the shader now has it.`
    );
  if (ex.expected !== undefined) return `The answer: ${ex.expected.map((v) => formatNumber(v, 4)).join(', ')}.`;
  if (ex.kind === 'clipped')
    return ex.planes!.length === 0
      ? 'The answer: kept (inside every plane).'
      : `The answer: cut by ${ex.planes!.join(' and ')}.`;
  if (ex.kind === 'order')
    return `The answer: order ${matrixLetter(ex.answerIndex!)}, ${ex.options![ex.answerIndex!]!.label}.`;
  return `The answer: matrix ${matrixLetter(ex.answerIndex!)}.`;
}

/** What "Show me" did for a set-up, in the parameters' words. */
function setupWay(ex: Exercise): string {
  const { goal, solution } = ex.setup!;
  if (goal.kind === 'near' || goal.kind === 'far')
    return `${goal.kind === 'near' ? 'n' : 'f'} = ${formatNumber(solution.projection[solution.projection.kind][goal.kind], 3)}`;
  if (goal.kind === 'pixel') {
    const t = solution.modeling.steps[translateStepIndex(solution.modeling.steps)];
    const by = t?.kind === 'translate' ? t.by : [0, 0, 0];
    return `the model's translation (${by.map((v) => formatNumber(v, 3)).join(', ')})`;
  }
  return `θ_fovy = ${formatNumber(solution.projection.perspective.fovyDeg, 1)}°`;
}

export interface AnswerPlayer {
  /** Light the view of the answer (and play the division when it lies past it); returns the sentence that says where to look. */
  play(ex: Exercise): string;
  /** The light off and the division stopped where it is. */
  stop(): void;
  /** Stop, and put the clip view back as it was (a played division undone). */
  undo(): void;
}

/** `viewOf(space)` is the view of a space (its section). */
export function createAnswerPlayer(store: Store, viewOf: (space: Space) => HTMLElement | null): AnswerPlayer {
  let shownIn: HTMLElement | null = null;
  let stopDivision: (() => void) | null = null;
  let divisionPlayed = false;
  /** Whether "Show me" turned the steps' ghosts on (undone with the rest). */
  let stepsShown = false;
  const stop = () => {
    stopDivision?.();
    stopDivision = null;
    shownIn?.classList.remove('answer-here');
    shownIn = null;
  };
  return {
    stop,
    undo() {
      stop();
      if (stepsShown) store.steps.value = { selected: null, shown: false, reading: 'world', at: null };
      stepsShown = false;
      if (divisionPlayed) store.morph.value = 0;
      divisionPlayed = false;
    },
    play(ex) {
      stop();
      if (ex.afterStep) {
        // The world view draws the model after each step, and strong, after the steps asked about.
        const { steps, from } = ex.afterStep;
        store.steps.value = { selected: null, shown: true, reading: 'world', at: steps.length - from };
        stepsShown = true;
        shownIn = viewOf('world');
        shownIn?.classList.add('answer-here');
        return ` See the lit world view: the model after ${afterText(ex.afterStep)} is drawn strong (“now”), faint after each step.`;
      }
      const near = ex.setup && (ex.setup.goal.kind === 'near' || ex.setup.goal.kind === 'far');
      const space: Space =
        ex.kind === 'compute' ? ex.space! : ex.kind === 'clipped' ? 'clip' : near ? 'view' : 'screen';
      const divided =
        ex.kind === 'pixel' ||
        ex.kind === 'depth' ||
        (ex.kind === 'compute' && (space === 'ndc' || space === 'screen'));
      shownIn = viewOf(space);
      shownIn?.classList.add('answer-here');
      if (divided && ex.trace.clip[3] > 0) {
        store.morph.value = 0;
        divisionPlayed = true;
        stopDivision = playDivision(store, () => (stopDivision = null));
      }
      const name = { world: 'world', view: 'view (eye)', clip: 'clip', ndc: 'NDC', screen: 'screen' }[space];
      return ` See the lit ${name} view: vertex ${ex.vertex} is the probe${divided ? ', and the clip view plays the division by w' : ''}.`;
    },
  };
}
