/**
 * One student's answer, shown by the teacher to the whole class to start a
 * discussion: on the projector (the teacher's page) and on every student's
 * page, never with the name. It is the class's, published with what the
 * class follows (`shown: { question, answer }`), so a reload keeps it, until
 * the teacher clears it. A pixel is also a ring in the screen view
 * (`shownDots`, src/core/practice/classAnswers.ts). A set-up's answer is the
 * student's scene: the page's views show it (a preview, no undo step), and
 * the page's own scene comes back when it is cleared.
 */
import * as v from 'valibot';
import { answerInWords } from '../../core/practice/classAnswers';
import type { Exercise } from '../../core/practice/exercise';
import type { Answer } from '../../core/practice/check';
import { exercisesOf, parsePractice } from '../../core/practice/set';
import { h, setFlag, setText } from '../dom';
import { formatNumber } from '../format';
import { AnswerSchema } from '../practice/practiceApi';
import { validateDocument } from '../../state/document';
import type { Store } from '../../state/store';

/** The answer the class is shown, for the question asked (its practice link's value). */
export interface Shown {
  question: string;
  answer: Answer;
}

/** A student's scene, when it is a document this page can show (its shape and meaning checked as a link's). */
export const sceneOf = (a: unknown): Answer | null =>
  typeof a === 'object' && a !== null && 'params' in a && validateDocument(a.params).length === 0
    ? (a as Answer)
    : null;

/** What a page heard as the answer shown, when it reads as one (nothing a page hears is trusted). */
export function shownOf(x: unknown): Shown | null {
  if (typeof x !== 'object' || x === null) return null;
  const { question, answer } = x as { question?: unknown; answer?: unknown };
  if (typeof question !== 'string') return null;
  const scene = sceneOf(answer);
  if (scene) return { question, answer: scene };
  const a = v.safeParse(AnswerSchema, answer);
  if (!a.success || 'scene' in a.output || 'shader' in a.output) return null;
  return { question, answer: a.output as Answer };
}

/** The last question's exercise: a teacher's page shows the answer again at each answer heard, for one question. */
let made: { id: string; ex: Exercise | null } | null = null;
/** The exercise a question's id poses (every page poses the same one), or null; made once per question. */
export function exerciseOfQuestion(id: string): Exercise | null {
  if (made?.id !== id) {
    const parsed = parsePractice(id);
    made = { id, ex: 'set' in parsed ? (exercisesOf(parsed.set)[0] ?? null) : null };
  }
  return made.ex;
}

export interface ShownAnswer {
  element: HTMLElement;
  /** Show this answer (null: none); `canClear`: the teacher's page, with the button that takes it away. */
  set(shown: Shown | null, canClear: boolean): void;
  /** Whether the views show a student's scene now. */
  scene(): boolean;
}

/** The box that shows it; `clear` is what its button does (on the teacher's page); `store` shows a scene. */
export function createShownAnswer(store: Store, clear: () => void): ShownAnswer {
  /** The page's own scene while a student's is shown (null: none is). */
  let own: Store['doc']['value'] | null = null;
  let sceneShown = '';
  const showScene = (a: Answer | null) => {
    const params = a && 'params' in a ? a.params : null;
    const text = params ? JSON.stringify(params) : '';
    if (text === sceneShown) return;
    sceneShown = text;
    if (params) {
      own ??= store.doc.peek();
      store.setState(params, { preview: true });
    } else if (own) {
      store.cancel();
      // (An edit made meanwhile ended the preview: the own scene is put back as a step of its own.)
      if (store.doc.peek() !== own) store.setState(own);
      own = null;
    }
  };
  const what = h('p', { class: 'class-shown-answer' });
  const matrix = h('table', { class: 'class-shown-matrix', hidden: true });
  const button = h('button', { type: 'button', hidden: true }, 'Stop showing it');
  button.addEventListener('click', clear);
  const box = h(
    'section',
    { class: 'class-shown', 'aria-labelledby': 'class-shown-title', hidden: true },
    h('h3', { id: 'class-shown-title' }, 'One answer from the class'),
    what,
    matrix,
    h('p', { class: 'note' }, 'Shown by the teacher, without the name: is it right? What was done to get it?'),
    button,
  );
  // (Beside the box, not in it: a live region shown at the moment its text changes is not read.)
  const live = h('p', { class: 'visually-hidden', role: 'status' });
  const element = h('div', {}, box, live);
  return {
    element,
    set(shown, canClear) {
      setFlag(box, 'hidden', !shown);
      setFlag(button, 'hidden', !canClear);
      const ex = shown ? exerciseOfQuestion(shown.question) : null;
      showScene(ex ? (shown?.answer ?? null) : null);
      if (!shown || !ex) return void setText(live, '');
      const a = shown.answer;
      const rows = 'matrix' in a ? a.matrix : null;
      setFlag(matrix, 'hidden', !rows);
      matrix.replaceChildren(...(rows ?? []).map((r) => h('tr', {}, ...r.map((x) => h('td', {}, formatNumber(x, 3))))));
      const words = rows ? 'A matrix:' : answerInWords(ex, a, (x) => formatNumber(x, 3));
      setText(what, words);
      setText(live, `The teacher shows one answer from the class: ${words}`);
    },
    scene: () => sceneShown !== '',
  };
}
