/**
 * Practice: a set of exercises (src/core/practice/exercise.ts) posed in the panel,
 * opened by a link's `#practice=…` (docs/url.md). The views show each
 * exercise's scene with its vertex probed; the panel's other cards, which
 * would give the answers away, are hidden meanwhile, and so is what in the
 * views would (for a pixel, the NDC view and the model in the screen view,
 * where a click answers; for a depth, both views). An answer (answerFields.ts)
 * is checked against the core and told what is off, a named mistake pointing
 * at its stage (stagePointer.ts); hints give the worked arithmetic one step at
 * a time, "Show me" the answer (showMe.ts; recorded, not punished). Progress
 * is kept in this browser per set (progress.ts); nothing is sent.
 * Leaving puts the scene and the views back as they were.
 */
import type { Signal } from '@preact/signals-core';
import * as v from 'valibot';
import { SPACES, type Space } from '../../core/pipeline/spaces';
import { vertexOf, modelById, modelReady, MODEL_TITLES } from '../../core/models/models';
import { stepProducts, workedSteps } from '../../core/pipeline/worked';
import { encodePractice, exercisesOf, MAX_SEED, parsePractice, type PracticeSet } from '../../core/practice/set';
import { makeExercise, type Exercise } from '../../core/practice/exercise';
import { practicePipeline } from '../../core/practice/scene';
import { checkAnswer, type Answer } from '../../core/practice/check';
import type { Verdict } from '../../core/practice/verdict';
import { LONE_PART_NAME } from '../../state/document';
import type { Display } from '../../state/display';
import type { Store } from '../../state/store';
import { h, setFlag, setText } from '../dom';
import { renderStep } from '../panel/worked';
import { copyText } from '../clipboard';
import { createAnswerFields } from './answerFields';
import { AnswerSchema, exerciseState, type Checked, type Practice } from './practiceApi';
import { answerText, createAnswerPlayer } from './showMe';
import { createStagePointer } from './stagePointer';
import { practiceSummary, readProgress, safeStorage, saveProgress, type Progress, type Result } from './progress';
import { withStageMatrix } from '../../core/practice/repair';
import { createShaderExercise } from './shaderExercise';

/**
 * `viewOf(space)` is the view of a space (its section), where "Show me"
 * plays the answer.
 */
export function createPractice(
  store: Store,
  display: Signal<Display>,
  openPanel: () => void,
  viewOf: (space: Space) => HTMLElement | null,
  storage: Storage | null = safeStorage(),
): Practice {
  const title = h('h2', { id: 'practice-title' }, 'Practice');
  const where = h('p', { class: 'practice-where' });
  const prompt = h('p', { class: 'practice-prompt', id: 'practice-prompt' });
  const shaderExercise = createShaderExercise(store);
  const answerFields = createAnswerFields(
    (stage, rows) => {
      const r = store.setState({ [stage]: { matrix: rows } });
      return r.ok ? null : r.errors[0]!.message;
    },
    (ex) => shaderExercise.picture(ex),
  );
  const fields = answerFields.element;
  const check = h('button', { type: 'submit', class: 'practice-check' }, 'Check');
  const form = h(
    'form',
    { class: 'practice-answer', novalidate: true, 'aria-describedby': 'practice-prompt' },
    fields,
    check,
  );
  const verdict = h('p', { class: 'practice-verdict', role: 'status' });
  const pointer = createStagePointer(() => store.pipeline.peek());
  const hint = h('button', { type: 'button' }, 'Hint');
  const show = h('button', { type: 'button' }, 'Show me');
  const next = h('button', { type: 'button', class: 'practice-next' }, 'Next');
  const leave = h('button', { type: 'button' }, 'Leave practice');
  const hints = h('ol', { class: 'worked-steps practice-hints' });
  const summary = h('pre', { class: 'practice-summary', hidden: true });
  const copy = h('button', { type: 'button', hidden: true }, 'Copy summary');
  const element = h(
    'section',
    { class: 'practice card', 'aria-labelledby': 'practice-title', hidden: true },
    title,
    where,
    prompt,
    form,
    verdict,
    ...pointer.elements,
    h('div', { class: 'practice-buttons' }, hint, show, next, leave),
    hints,
    summary,
    copy,
  );

  let set: PracticeSet | null = null;
  /** The value of the set the student made in the panel, until it starts (practiceLauncher.ts). */
  let fromPanel: string | null = null;
  let exercises: Exercise[] = [];
  let progress: Progress | null = null;
  let shownAt = 0;
  let before: { doc: unknown; views: Display['views']; stage: Display['stage'] } | null = null;
  const save = () => {
    if (set && progress) saveProgress(storage, set, progress);
  };
  const current = () => (progress && progress.index < exercises.length ? exercises[progress.index]! : null);
  const result = (): Result => {
    const i = progress!.index;
    progress!.results[i] ??= { correct: false, tries: 0, hints: 0, revealed: false, ms: 0 };
    return progress!.results[i]!;
  };

  /** The answer typed or chosen (a set-up's is the scene as it is), or null when the fields say why there is none. */
  function readAnswer(ex: Exercise): Answer | null {
    if (ex.kind === 'setup') return { params: store.doc.peek() };
    if (ex.kind === 'shader') return shaderExercise.answer();
    const a = answerFields.read(ex);
    if (typeof a === 'string') setText(verdict, a);
    return typeof a === 'string' ? null : a;
  }

  function showVerdict(v: Verdict): void {
    setText(verdict, v.message);
    verdict.dataset.correct = String(v.correct);
    pointer.point(v.correct ? null : (v.mistake?.stage ?? null));
  }

  /** Where the set is: this exercise's place in it, its level and seed. */
  const showWhere = (ex: Exercise) =>
    setText(where, `Exercise ${progress!.index + 1} of ${exercises.length} · level ${set!.level} · seed ${ex.seed}`);

  /** Pose the current exercise: its scene in the views, its vertex probed, the views that would answer it hidden. */
  function pose(): void {
    player.stop();
    const ex = current();
    setFlag(form, 'hidden', ex === null);
    for (const b of [hint, show, next]) setFlag(b, 'hidden', ex === null);
    hints.replaceChildren();
    setText(verdict, '');
    pointer.point(null);
    delete verdict.dataset.correct;
    if (!ex) {
      finish();
      return;
    }
    setFlag(summary, 'hidden', true);
    setFlag(copy, 'hidden', true);
    showWhere(ex);
    setText(prompt, ex.prompt);
    answerFields.pose(ex);
    const r = progress!.results[progress!.index];
    setFlag(next, 'disabled', !(r && (r.correct || r.revealed)));
    const { params, model } = ex.scene;
    store.setState({
      ...params,
      model,
      // (An exercise is its own scene: one part, unless its kind poses a tree; the parts the page had go.)
      parts: params.parts ?? [{ name: LONE_PART_NAME, model, parent: null, modeling: params.modeling }],
      part: params.part ?? 0,
      projection: {
        ...params.projection,
        aspectLinked: params.projection.perspective.aspect === params.viewport.width / params.viewport.height,
      },
      probe: ex.vertex,
      // A shader exercise poses its wrong shader; every other is the matrices' own picture.
      shader: ex.shaderFix?.source ?? null,
    });
    // What would give the answer away is hidden until it is answered: for a pixel, the NDC view and the model in
    // the screen view (whose window a click answers in); for a depth, both views. A matrix question is about the
    // picture: the views it needs alone (the world and the screen), so that the picture is large beside the panel.
    const hide: Space[] =
      ex.kind === 'pixel'
        ? ['ndc']
        : ex.kind === 'depth'
          ? ['ndc', 'screen']
          : ex.kind === 'matrix' || ex.kind === 'repair'
            ? ['object', 'view', 'clip', 'ndc']
            : [];
    // A set-up is done with the parameters (the stages' cards) and the views' handles.
    document.documentElement.classList.toggle('practicing-setup', ex.kind === 'setup');
    shaderExercise.showCard(ex.kind === 'shader');
    // A set-up's panel shows the stage whose parameters it is done with (the projection's planes and θ, or the model's translation).
    const stage = ex.setup ? (ex.setup.goal.kind === 'pixel' ? 'modeling' : 'projection') : (before?.stage ?? null);
    display.value = { ...display.peek(), views: shownViews(hide), stage };
    store.blind.value = ex.kind === 'pixel';
    // The world view's ghosts of the steps would show a partial product: off until "Show me".
    store.steps.value = { selected: null, shown: false, reading: 'world', at: null };
    shownAt = Date.now();
    (answerFields.first() ?? (ex.kind === 'setup' || ex.kind === 'shader' ? check : null))?.focus();
  }

  function finish(): void {
    setText(where, `Done: ${exercises.length} exercise${exercises.length > 1 ? 's' : ''}`);
    setText(prompt, 'Your summary (nothing was sent anywhere; copy it to hand it in):');
    summary.textContent = practiceSummary(set!, exercises, progress!);
    setFlag(summary, 'hidden', false);
    setFlag(copy, 'hidden', false);
    document.documentElement.classList.remove('practicing-setup');
    shaderExercise.showCard(false);
    showAll();
  }
  /**
   * The views an exercise shows, less those that would answer it: on the page all six; in a slide (embed) those
   * the slide asked for, unless every one of them would answer it.
   */
  function shownViews(hide: readonly Space[]): Space[] {
    const asked = display.peek().embed && before ? before.views.filter((s) => !hide.includes(s)) : [];
    return asked.length ? asked : SPACES.filter((s) => !hide.includes(s));
  }
  /** Every view back, the screen view with its model. */
  function showAll(): void {
    display.value = { ...display.peek(), views: shownViews([]) };
    store.blind.value = false;
  }
  // A click in the screen view while a pixel is asked (src/render/visualizer.ts): its window x, y are the answer.
  document.addEventListener('window-pixel', (e) => {
    const ex = current();
    const at = (e as CustomEvent<[number, number]>).detail;
    if (ex?.kind !== 'pixel' || !store.blind.peek()) return;
    answerFields.fill(at);
    submit(ex, { numbers: at });
  });

  /** Check an answer, record the try and say what is off. */
  function submit(ex: Exercise, a: Answer): Checked {
    const verdictOf = checkAnswer(ex, a);
    const r = result();
    r.tries++;
    if (verdictOf.correct && !r.revealed) r.correct = true;
    r.ms += Date.now() - shownAt;
    shownAt = Date.now();
    const added =
      !verdictOf.correct && verdictOf.mistake !== null && progress!.adaptive === true && !r.added && practiseAgain(ex);
    if (added) {
      r.added = true;
      showWhere(ex);
    }
    const told = added
      ? { ...verdictOf, message: `${verdictOf.message} One more exercise on this step is added to your set.` }
      : verdictOf;
    showVerdict(told);
    // (Heard by the API's practice event and by the live class, which sends the answer to the teacher.)
    store.checked.value = {
      link: encodePractice(set!),
      answer: a,
      index: progress!.index,
      kind: ex.kind,
      correct: told.correct,
      message: told.message,
      mistake: told.mistake?.id ?? null,
      attempt: r.tries,
    };
    if (verdictOf.correct) {
      setFlag(next, 'disabled', false);
      showAll();
    }
    save();
    return { ...told, attempt: r.tries };
  }
  /**
   * One more exercise of the same kind (for coordinates, of the same space) on a new scene, at the set's end; false
   * when none is found among the next seeds. The seeds follow from the exercise's own, so a reload finds the same.
   */
  function practiseAgain(ex: Exercise): boolean {
    for (let k = 1; k <= 64; k++) {
      const seed = (ex.seed + k * 2654435761) % (MAX_SEED + 1);
      const again = makeExercise(ex.kind, seed, ex.level, set!.model);
      if (again.space !== ex.space) continue;
      exercises.push(again);
      progress!.results.push(null);
      progress!.extra ??= [];
      progress!.extra.push({ kind: ex.kind, seed });
      return true;
    }
    return false;
  }
  form.addEventListener('submit', (e) => {
    e.preventDefault();
    const ex = current();
    if (!ex) return;
    const a = readAnswer(ex);
    if (a) submit(ex, a);
  });
  hint.addEventListener('click', () => {
    const ex = current();
    if (!ex) return;
    // (A repair's arithmetic is the right matrix's: the steps show what the wrong cell should give.)
    const scene = ex.repair
      ? { model: ex.scene.model, params: withStageMatrix(ex.scene.params, ex.repair.stage, ex.repair.right) }
      : ex.scene;
    const p = vertexOf(modelById(ex.scene.model), ex.vertex);
    // Where after a step: the steps asked about, one by one (the last first); any other kind: the whole chain.
    const steps = ex.afterStep
      ? stepProducts(ex.afterStep.steps, ex.afterStep.from, p)
      : workedSteps(
          practicePipeline(scene),
          p,
          null,
          scene.params.modeling.steps,
          // (The stack: the vertex up through its parents' frames, one by one, in the modeling step.)
          scene.params.parts ? { parts: scene.params.parts, part: scene.params.part ?? 0 } : null,
        );
    const shown = hints.children.length;
    if (shown >= steps.length) return void setText(verdict, 'Every step is shown.');
    hints.append(renderStep(steps[shown]!, shown + 1));
    result().hints = Math.max(result().hints, shown + 1);
    save();
  });
  const player = createAnswerPlayer(store, viewOf);
  function reveal(): void {
    const ex = current();
    if (!ex) return;
    result().revealed = true;
    setFlag(next, 'disabled', false);
    showAll();
    if (ex.repair) {
      answerFields.writeRepair(ex.repair.right);
      store.setState({ [ex.repair.stage]: { matrix: ex.repair.right } });
    }
    if (ex.setup) store.setState(ex.setup.solution);
    if (ex.shaderFix) store.setState({ shader: null });
    setText(verdict, answerText(ex) + player.play(ex));
    save();
  }
  show.addEventListener('click', reveal);
  const goOn = (): boolean => {
    if (!progress || !current() || next.disabled) return false;
    progress.index++;
    save();
    pose();
    return true;
  };
  next.addEventListener('click', goOn);
  leave.addEventListener('click', () => api.leave());
  copy.addEventListener(
    'click',
    () =>
      void copyText(
        summary.textContent ?? '',
        verdict,
        'The summary is copied.',
        'Copying was refused: select the summary and copy it by hand.',
      ),
  );

  /** A link that cannot be used says why where the exercise would be (unless a set is posed); the page and its scene stay as they were. */
  function refuse(title: string, problem: string, more = ''): string {
    if (!set) {
      setFlag(element, 'hidden', false);
      for (const el of [form, hint, show, next, summary, copy]) setFlag(el, 'hidden', true);
      setText(where, title);
      setText(prompt, `${problem}.${more}`);
      openPanel();
    }
    return problem;
  }

  const api: Practice = {
    element,
    madeInPanel(value) {
      fromPanel = value;
    },
    start(value) {
      const parsed = parsePractice(value);
      if ('problem' in parsed)
        return refuse(
          'This practice link cannot be used',
          parsed.problem,
          ' See docs/url.md for the form of a practice link.',
        );
      // A set on a model not here yet (the student's file before it is read, the teapot while it loads) says so and waits.
      const on = parsed.set.model;
      if (on && !modelReady(on)) {
        const problem =
          on === 'file'
            ? 'practice: this set is on your own model file; open the file first (Open… in the bar), then this link again'
            : `practice: ${MODEL_TITLES[on]} is still loading; open the link again in a moment`;
        return refuse('This practice set cannot start yet', problem);
      }
      if (!before) before = { doc: store.doc.peek(), views: display.peek().views, stage: display.peek().stage };
      set = parsed.set;
      exercises = exercisesOf(set);
      progress = readProgress(storage, set, exercises.length);
      if (fromPanel === value) progress.adaptive = true;
      fromPanel = null;
      for (const e of progress.extra ?? []) exercises.push(makeExercise(e.kind, e.seed, set.level, set.model));
      if (progress.before === undefined) progress.before = before.doc;
      else before.doc = progress.before;
      save();
      document.documentElement.classList.add('practicing');
      setFlag(element, 'hidden', false);
      openPanel();
      pose();
      return null;
    },
    leave() {
      player.undo();
      setFlag(element, 'hidden', true);
      if (!set) return;
      store.blind.value = false;
      if (progress) delete progress.before;
      save();
      set = null;
      document.documentElement.classList.remove('practicing', 'practicing-setup');
      shaderExercise.showCard(false);
      setFlag(element, 'hidden', true);
      if (before) {
        // (a kept scene that no longer reads is refused by setState, and the exercise's scene stays)
        store.setState(before.doc);
        display.value = { ...display.peek(), views: before.views, stage: before.stage };
        before = null;
      }
      if (location.hash.startsWith('#practice='))
        history.replaceState(null, '', `${location.pathname}${location.search}`);
    },
    active: () => set !== null,
    state() {
      const ex = current();
      return {
        active: set !== null,
        link: set ? encodePractice(set) : null,
        index: progress?.index ?? 0,
        count: exercises.length,
        exercise: set && ex ? exerciseState(ex) : null,
        done: set !== null && ex === null,
      };
    },
    answer(raw) {
      const ex = current();
      const refused = (message: string): Checked => ({
        correct: false,
        message,
        mistake: null,
        mistakes: [],
        attempt: progress ? result().tries : 0,
      });
      if (!set || !ex)
        return refused(
          set ? 'The set is done: there is no question to answer.' : 'No practice set is open: start one first.',
        );
      const a = v.safeParse(AnswerSchema, raw);
      if (!a.success) return refused(a.issues[0]!.message);
      // (A set-up's answer is the scene as it is: the page reads it.)
      return submit(
        ex,
        'scene' in a.output
          ? { params: store.doc.peek() }
          : 'shader' in a.output
            ? shaderExercise.answer()
            : (a.output as Answer),
      );
    },
    next: goOn,
    summary: () => (set && progress ? practiceSummary(set, exercises, progress) : null),
    reveal,
  };
  // A practice link (#practice=…) poses its set: the one the page was opened with (once the card is in the
  // page, in a microtask), and one typed or followed later.
  const asked = () => /^#practice=(.*)$/.exec(location.hash)?.[1];
  const follow = () => {
    const v = asked();
    if (v !== undefined) api.start(decodeURIComponent(v));
  };
  queueMicrotask(follow);
  window.addEventListener('hashchange', follow);
  return api;
}
