/**
 * A question to a live class, on the teacher's page: the teacher
 * picks a kind of practice exercise and asks; every page in the class poses
 * the same exercise (its practice link, a fresh seed), the teacher's own
 * too, so the projector shows the question. The answers stream in and show
 * where they belong (src/core/practice/classAnswers.ts): the pixels as dots in the
 * screen view, the numbers as histograms, the choices as bars; names only
 * when the teacher shows them; the answer when the teacher reveals it, to
 * every page at once. The teacher may show the class one answer, without
 * its name (shownAnswer.ts), to start a discussion. The answers can be
 * downloaded (CSV). The question
 * and its answers are the class's, on the server: a page that reloads,
 * reconnects or opens anew takes them up again (`resume`, `heardAll`).
 */
import {
  CLASS_KINDS,
  answerId,
  answerInWords,
  answerText,
  answersCsv,
  dotsOf,
  judgeAnswers,
  mistakeBars,
  pictureOf,
  shownAnswers,
  shownDots,
  type AnswerPicture,
  type ClassAnswer,
  type JudgedAnswer,
} from '../../core/practice/classAnswers';
import { exercisesOf, parsePractice } from '../../core/practice/set';
import type { Exercise } from '../../core/practice/exercise';
import type { Level } from '../../core/practice/scene';
import { answerParts, type Answer } from '../../core/practice/check';
import type { Store } from '../../state/store';
import type { Practice } from '../practice/practiceApi';
import { h, setFlag, setText } from '../dom';
import { formatNumber } from '../format';
import { sceneOf, type Shown, type ShownAnswer } from './shownAnswer';

/** What the teacher's page publishes of the question: its practice link (its id too) and whether it is revealed. */
export interface Question {
  id: string;
  revealed: boolean;
}

const KIND_NAMES: Record<(typeof CLASS_KINDS)[number], string> = {
  pixel: 'Where a vertex lands (a pixel)',
  compute: 'A vertex’s coordinates',
  depth: 'A vertex’s depth',
  clipped: 'Kept or clipped',
  matrix: 'Which matrix made the image',
  repair: 'Repair a matrix',
  setup: 'Set up a scene',
  'after-step': 'Where a vertex is after a step',
  order: 'Which order of the steps',
  stack: 'A child part’s vertex in the world',
};

/** A student's answer as the server tells it (server/classroom.mjs): the latest, the first, and how many tries. */
type Heard = {
  question?: unknown;
  from?: unknown;
  nickname?: unknown;
  answer?: unknown;
  first?: unknown;
  tries?: unknown;
  at?: unknown;
};

export interface ClassQuestion {
  element: HTMLElement;
  /** Ask the class the exercise of a practice link (`pixel:42:2`); throws with the reason when it cannot be asked. */
  ask(value: string): Question;
  /** The server passed on a student's answer. */
  heard(m: Heard): void;
  /** The server's every answer to the question (after a reload or a reconnection): they replace what this page had. */
  heardAll(m: { question?: unknown; answers?: unknown }): void;
  /**
   * Take up the question the class has open (this page reloaded, or is another tab of the teacher's), and the answer
   * it is shown; false when it does not read.
   */
  resume(q: Question, shown: Shown | null): boolean;
  answers(): JudgedAnswer[];
  question(): Question | null;
  /** Show the class the latest answer of the student whose answers have this id (answerId); throws when none has. */
  show(id: string): void;
  /** Show no answer. */
  clear(): void;
  /** The answer the class is shown (null: none). */
  shown(): Shown | null;
}

/** The question's part of the card: what to ask, and, while a question is open, the answers and what to do with them. */
function questionLayout() {
  const kind = h(
    'select',
    { 'aria-label': 'Kind of question' },
    ...CLASS_KINDS.map((k) => h('option', { value: k }, KIND_NAMES[k])),
  );
  const level = h(
    'select',
    { 'aria-label': 'Level' },
    ...[1, 2, 3, 4].map((l) => h('option', { value: l }, `level ${l}`)),
  );
  const askButton = h('button', { type: 'button' }, 'Ask the class');
  const askSaid = h('p', { class: 'class-said', role: 'status' });
  const status = h('p', { class: 'class-answers-status', role: 'status' });
  const picture = h('div', { class: 'class-answers' });
  // The class's answers by verdict and mistake (no names), and which answers the projector shows: each student's latest, or first.
  const mistakesList = h('ul', { class: 'answer-bars answer-mistakes', 'aria-label': 'The answers by mistake' });
  const which = h(
    'select',
    { 'aria-label': 'Which answers' },
    h('option', { value: 'latest' }, 'latest answers'),
    h('option', { value: 'first' }, 'first answers'),
  );
  const whichLabel = h('label', { class: 'class-which' }, 'Show the ', which);
  const namesBox = h('input', { type: 'checkbox' });
  const namesLabel = h('label', { class: 'check' }, namesBox, ' Show names');
  const names = h('ul', { class: 'class-names', hidden: true });
  // One answer to show the class, chosen without names (in the order they came).
  const pick = h('select', { class: 'class-pick' });
  const showIt = h('button', { type: 'button' }, 'Show it to the class');
  const showRow = h('div', { class: 'class-show', hidden: true }, h('label', {}, 'One answer: ', pick), showIt);
  const reveal = h('button', { type: 'button' }, 'Reveal the answer');
  const csv = h('button', { type: 'button' }, 'Download answers (CSV)');
  const close = h('button', { type: 'button' }, 'Close the question');
  const open = h(
    'div',
    { class: 'class-question-open', hidden: true },
    status,
    whichLabel,
    mistakesList,
    picture,
    namesLabel,
    names,
    showRow,
    h('div', { class: 'practice-buttons' }, reveal, csv, close),
  );
  const element = h(
    'div',
    { class: 'class-question' },
    h('h3', {}, 'Ask the class'),
    h('div', { class: 'class-ask' }, kind, level, askButton),
    askSaid,
    open,
  );

  return {
    element,
    kind,
    level,
    askButton,
    askSaid,
    status,
    picture,
    mistakesList,
    which,
    namesBox,
    names,
    pick,
    showIt,
    showRow,
    reveal,
    csv,
    close,
    open,
  };
}

/** An answer as the server tells it, when it reads (a scene, when it is a document this page can show). */
const readable = (a: unknown): Answer | null =>
  typeof a !== 'object' || a === null ? null : 'params' in a ? sceneOf(a) : (a as Answer);
/** A heard answer, when it reads: whose, their nickname, the answer, when, the first, how many tries. */
const answerOf = (m: Heard): ClassAnswer | null => {
  const [answer, first] = [readable(m.answer), readable(m.first)];
  return typeof m.from === 'string' && answer
    ? {
        from: m.from,
        nickname: typeof m.nickname === 'string' ? m.nickname : '',
        answer,
        at: typeof m.at === 'number' ? m.at : Date.now(),
        ...(first ? { first } : {}),
        ...(typeof m.tries === 'number' ? { tries: m.tries } : {}),
      }
    : null;
};

/**
 * The answers to the open question, as the teacher's page shows them: the
 * bars by mistake, the count, the picture (and its dots in the screen view),
 * the answer shown, the answers to choose one from, and the names when asked.
 */
function renderAnswers(
  ui: ReturnType<typeof questionLayout>,
  store: Store,
  box: ShownAnswer,
  st: { ex: Exercise; q: Question; shown: Shown | null; latest: ReturnType<typeof judgeAnswers> },
): void {
  const all = shownAnswers(st.latest, ui.which.value === 'first' ? 'first' : 'latest');
  const byMistake = mistakeBars(all);
  const most = Math.max(1, ...byMistake.map((b) => b.count));
  ui.mistakesList.replaceChildren(...byMistake.map((b) => bar(b.label, b.count, most, b.right)));
  const right = all.filter((a) => a.correct).length;
  setText(ui.status, `${all.length} answer${all.length === 1 ? '' : 's'}${st.q.revealed ? `, ${right} right` : ''}.`);
  const p = pictureOf(
    st.ex,
    all,
    st.q.revealed,
    answerParts(st.ex).map((x) => x.name),
  );
  store.answerDots.value = [...dotsOf(p), ...(st.shown ? shownDots(st.ex, st.shown.answer) : [])];
  ui.picture.replaceChildren(drawing(p));
  box.set(st.shown, true);
  const chosen = ui.pick.value;
  const { latest } = st;
  ui.pick.replaceChildren(
    ...latest.map((a, i) =>
      h(
        'option',
        { value: answerId(a.from) },
        `${i + 1}. ${answerInWords(st.ex, a.answer, (x) => formatNumber(x, 3))}`,
      ),
    ),
  );
  if (latest.some((a) => answerId(a.from) === chosen)) ui.pick.value = chosen;
  setFlag(ui.showRow, 'hidden', latest.length === 0);
  setFlag(ui.names, 'hidden', !ui.namesBox.checked);
  ui.names.replaceChildren(
    ...all.map((a) =>
      h(
        'li',
        {},
        `${a.nickname || 'someone'}: ` +
          `${answerText(st.ex.kind, a.answer, (x) => formatNumber(x, 3))}${st.q.revealed ? (a.correct ? ' (right)' : ' (wrong)') : ''}`,
      ),
    ),
  );
}

/** `asking(open)` hears when a question opens or closes (the card then makes room for the answers); `box` shows the answer shown. */
export function createClassQuestion(
  store: Store,
  practice: Practice,
  publish: () => void,
  code: () => string,
  box: ShownAnswer,
  asking: (open: boolean) => void = () => {},
): ClassQuestion {
  const ui = questionLayout();
  const { kind, level, askButton, askSaid, open, reveal, csv, close, namesBox, which, pick, showIt } = ui;
  let q: Question | null = null;
  let ex: Exercise | null = null;
  let shown: Shown | null = null;
  const given = new Map<string, ClassAnswer>();
  const judged = () => (ex ? judgeAnswers(ex, [...given.values()]) : []);

  function show(): void {
    if (ex && q) renderAnswers(ui, store, box, { ex, q, shown, latest: judged() });
  }

  /** Pose the question of a practice link on this page; throws with the reason when it cannot be asked. */
  function pose(value: string, revealed: boolean): Question {
    const parsed = parsePractice(value);
    if ('problem' in parsed) throw new Error(parsed.problem);
    const s = parsed.set;
    if (s.count !== 1 || !(CLASS_KINDS as readonly string[]).includes(s.kinds[0]!))
      throw new Error(`a class is asked one exercise of a kind of ${CLASS_KINDS.join(', ')}`);
    // (A student's scene shown gives this page's own back before the new exercise poses its scene.)
    if (shown) {
      shown = null;
      box.set(null, true);
    }
    const problem = practice.start(value);
    if (problem) throw new Error(problem);
    ex = exercisesOf(s)[0]!; // (the exercise every page poses: the practice's own)
    q = { id: value, revealed };
    given.clear();
    setFlag(open, 'hidden', false);
    setFlag(reveal, 'disabled', revealed);
    if (revealed) practice.reveal();
    asking(true);
    show();
    return q;
  }
  function ask(value: string): Question {
    pose(value, false);
    publish();
    return q!;
  }
  askButton.addEventListener('click', () => {
    const seed = crypto.getRandomValues(new Uint32Array(1))[0]!;
    try {
      ask(`${kind.value}:${seed}:${Number(level.value) as Level}`);
      setText(askSaid, '');
    } catch (e) {
      setText(askSaid, `The question could not be asked: ${e instanceof Error ? e.message : String(e)}`);
    }
  });
  reveal.addEventListener('click', () => {
    if (!q) return;
    q = { ...q, revealed: true };
    setFlag(reveal, 'disabled', true);
    practice.reveal();
    show();
    publish();
  });
  namesBox.addEventListener('change', show);
  which.addEventListener('change', show);
  function showAnswer(id: string): void {
    const a = q ? [...given.values()].find((x) => answerId(x.from) === id) : undefined;
    if (!q || !a) throw new Error(q ? `no answer to the question has the id ${id}` : 'no question is open');
    shown = { question: q.id, answer: a.answer };
    show();
    publish();
  }
  function clearShown(): void {
    if (!shown) return;
    shown = null;
    box.set(null, true);
    show();
    publish();
  }
  showIt.addEventListener('click', () => pick.value && showAnswer(pick.value));
  close.addEventListener('click', () => {
    q = ex = shown = null;
    box.set(null, true);
    given.clear();
    store.answerDots.value = [];
    setFlag(open, 'hidden', true);
    asking(false);
    practice.leave();
    publish();
  });
  csv.addEventListener('click', () => {
    if (!q) return;
    const [file, name] = [
      new Blob([answersCsv(q.id, judged())], { type: 'text/csv' }),
      `class-${code()}-${q.id.replace(/:/g, '-')}.csv`,
    ];
    // (The saving code loads when a file is saved, as for the PNG: imported so, it stays out of the first frame's chunk.)
    void import('../download').then((m) => m.downloadBlob(file, name));
  });

  return {
    element: ui.element,
    ask,
    heard(m) {
      // (The server checked the answer's shape; one for another question, or after this one closed, is not this one's.)
      const a = answerOf(m);
      if (!q || m.question !== q.id || !a) return;
      const first = given.size === 0;
      given.set(a.from, a);
      show();
      // The first answer brings the answers into sight in the panel.
      if (first) open.scrollIntoView({ block: 'nearest' });
    },
    heardAll(m) {
      if (!q || m.question !== q.id || !Array.isArray(m.answers)) return;
      given.clear();
      for (const x of m.answers as Heard[]) {
        const a = answerOf(x);
        if (a) given.set(a.from, a);
      }
      show();
    },
    resume(asked, heardShown) {
      if (q?.id !== asked.id)
        try {
          pose(asked.id, asked.revealed);
        } catch {
          return false;
        }
      else if (asked.revealed && !q.revealed) reveal.click();
      shown = heardShown?.question === asked.id ? heardShown : null;
      show();
      return true;
    },
    answers: judged,
    question: () => q,
    show: showAnswer,
    clear: clearShown,
    shown: () => shown,
  };
}

/** A bar of a count among others (`most` the largest): its label, its length, its count; coloured right or wrong once that is said. */
function bar(label: string, count: number, most: number, right: boolean | null): HTMLElement {
  const length = h('span', { class: 'answer-bar' });
  // (Set through the style object: the page's Content-Security-Policy refuses a style attribute.)
  length.style.inlineSize = `${most ? (100 * count) / most : 0}%`;
  return h(
    'li',
    { class: right === null ? '' : right ? 'right' : 'wrong' },
    h('span', { class: 'answer-label' }, label),
    length,
    h('span', { class: 'answer-count' }, String(count)),
  );
}

/** The picture of the answers as the page's own elements: bars, or a histogram per number (dots go to the screen view). */
function drawing(p: AnswerPicture): HTMLElement {
  if (p.kind === 'dots')
    return h(
      'p',
      { class: 'note' },
      `The answers are the ${p.dots.length === 1 ? 'dot' : 'dots'} in the screen ` +
        `view${p.right ? '; the ring is the right pixel, green dots are right' : ''}.`,
    );
  if (p.kind === 'bars') {
    const most = Math.max(1, ...p.bars.map((b) => b.count));
    return h(
      'ul',
      { class: 'answer-bars', 'aria-label': 'How many gave each answer' },
      ...p.bars.map((b) => bar(b.label, b.count, most, b.right)),
    );
  }
  return h(
    'div',
    {},
    ...p.parts.map((part) => {
      const most = Math.max(1, ...part.bins.map((b) => b.count));
      const within = (b: { from: number; to: number }) =>
        part.right !== null &&
        Number.isFinite(b.from) &&
        Number.isFinite(b.to) &&
        part.right >= b.from &&
        part.right <= b.to;
      return h(
        'figure',
        { class: 'answer-histogram' },
        h('figcaption', {}, `${part.name}${part.right !== null ? ` (right: ${formatNumber(part.right, 4)})` : ''}`),
        h(
          'ul',
          { class: 'answer-bars' },
          ...part.bins.map((b) =>
            bar(
              b.from === -Infinity
                ? `below ${formatNumber(b.to, 3)}`
                : b.to === Infinity
                  ? `above ${formatNumber(b.from, 3)}`
                  : `${formatNumber(b.from, 3)} … ${formatNumber(b.to, 3)}`,
              b.count,
              most,
              part.right === null ? null : within(b),
            ),
          ),
        ),
      );
    }),
  );
}
