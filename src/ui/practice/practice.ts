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
import { AnswerSchema, exerciseState, type Checked, type Practice, type PracticeState } from './practiceApi';
import { answerText, createAnswerPlayer } from './showMe';
import { createStagePointer } from './stagePointer';
import { practiceSummary, readProgress, safeStorage, saveProgress, type Progress, type Result } from './progress';
import { withStageMatrix } from '../../core/practice/repair';
import { createShaderExercise } from './shaderExercise';

/** The practice card's elements. */
function practiceLayout(store: Store) {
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

  return {
    title,
    where,
    prompt,
    shaderExercise,
    answerFields,
    check,
    form,
    verdict,
    pointer,
    hint,
    show,
    next,
    leave,
    hints,
    summary,
    copy,
    element,
  };
}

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
  return new PracticeCard(store, display, openPanel, viewOf, storage);
}

/** The set in hand, the exercise posed, the student's progress, and the scene to put back on leaving. */
class PracticeCard implements Practice {
  private readonly ui: ReturnType<typeof practiceLayout>;
  readonly element: HTMLElement;
  private readonly player: ReturnType<typeof createAnswerPlayer>;
  private set: PracticeSet | null = null;
  /** The value of the set the student made in the panel, until it starts (practiceLauncher.ts). */
  private fromPanel: string | null = null;
  private exercises: Exercise[] = [];
  private progress: Progress | null = null;
  /** When the exercise posed was shown or last checked (ms): the time an answer took. */
  private shownAt = 0;
  /** The scene and views from before the set, put back on leaving. */
  private before: { doc: unknown; views: Display['views']; stage: Display['stage'] } | null = null;

  constructor(
    private readonly store: Store,
    private readonly display: Signal<Display>,
    private readonly openPanel: () => void,
    viewOf: (space: Space) => HTMLElement | null,
    private readonly storage: Storage | null,
  ) {
    this.ui = practiceLayout(store);
    this.element = this.ui.element;
    this.player = createAnswerPlayer(store, viewOf);
    const { form, hint, show, next, leave, copy, summary, verdict, answerFields } = this.ui;
    // A click in the screen view while a pixel is asked (src/render/visualizer.ts): its window x, y are the answer.
    document.addEventListener('window-pixel', (e) => {
      const ex = this.current();
      const at = (e as CustomEvent<[number, number]>).detail;
      if (ex?.kind !== 'pixel' || !store.blind.peek()) return;
      answerFields.fill(at);
      this.submit(ex, { numbers: at });
    });
    form.addEventListener('submit', (e) => {
      e.preventDefault();
      const ex = this.current();
      if (!ex) return;
      const a = this.readAnswer(ex);
      if (a) this.submit(ex, a);
    });
    hint.addEventListener('click', () => this.showHint());
    show.addEventListener('click', () => this.reveal());
    next.addEventListener('click', () => this.next());
    leave.addEventListener('click', () => this.leave());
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
    // A practice link (#practice=…) poses its set: the one the page was opened with (once the card is in the
    // page, in a microtask), and one typed or followed later.
    const asked = () => /^#practice=(.*)$/.exec(location.hash)?.[1];
    const follow = () => {
      const v = asked();
      if (v !== undefined) this.start(decodeURIComponent(v));
    };
    queueMicrotask(follow);
    window.addEventListener('hashchange', follow);
  }

  private save(): void {
    if (this.set && this.progress) saveProgress(this.storage, this.set, this.progress);
  }
  private current(): Exercise | null {
    return this.progress && this.progress.index < this.exercises.length ? this.exercises[this.progress.index]! : null;
  }
  private result(): Result {
    const i = this.progress!.index;
    this.progress!.results[i] ??= { correct: false, tries: 0, hints: 0, revealed: false, ms: 0 };
    return this.progress!.results[i]!;
  }

  /** The answer typed or chosen (a set-up's is the scene as it is), or null when the fields say why there is none. */
  private readAnswer(ex: Exercise): Answer | null {
    if (ex.kind === 'setup') return { params: this.store.doc.peek() };
    if (ex.kind === 'shader') return this.ui.shaderExercise.answer();
    const a = this.ui.answerFields.read(ex);
    if (typeof a === 'string') setText(this.ui.verdict, a);
    return typeof a === 'string' ? null : a;
  }

  private showVerdict(v: Verdict): void {
    setText(this.ui.verdict, v.message);
    this.ui.verdict.dataset.correct = String(v.correct);
    this.ui.pointer.point(v.correct ? null : (v.mistake?.stage ?? null));
  }

  /** Where the set is: this exercise's place in it, its level and seed. */
  private showWhere(ex: Exercise): void {
    setText(
      this.ui.where,
      `Exercise ${this.progress!.index + 1} of ${this.exercises.length} · level ${this.set!.level} · seed ${ex.seed}`,
    );
  }

  /** Pose the current exercise: its scene in the views, its vertex probed, the views that would answer it hidden. */
  private pose(): void {
    this.player.stop();
    const ex = this.current();
    setFlag(this.ui.form, 'hidden', ex === null);
    for (const b of [this.ui.hint, this.ui.show, this.ui.next]) setFlag(b, 'hidden', ex === null);
    this.ui.hints.replaceChildren();
    setText(this.ui.verdict, '');
    this.ui.pointer.point(null);
    delete this.ui.verdict.dataset.correct;
    if (!ex) {
      this.finish();
      return;
    }
    setFlag(this.ui.summary, 'hidden', true);
    setFlag(this.ui.copy, 'hidden', true);
    this.showWhere(ex);
    setText(this.ui.prompt, ex.prompt);
    this.ui.answerFields.pose(ex);
    const r = this.progress!.results[this.progress!.index];
    setFlag(this.ui.next, 'disabled', !(r && (r.correct || r.revealed)));
    const { params, model } = ex.scene;
    this.store.setState({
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
    this.ui.shaderExercise.showCard(ex.kind === 'shader');
    // A set-up's panel shows the stage whose parameters it is done with (the projection's planes and θ, or the model's translation).
    const stage = ex.setup
      ? ex.setup.goal.kind === 'pixel'
        ? 'modeling'
        : 'projection'
      : (this.before?.stage ?? null);
    this.display.value = { ...this.display.peek(), views: this.shownViews(hide), stage };
    this.store.blind.value = ex.kind === 'pixel';
    // The world view's ghosts of the steps would show a partial product: off until "Show me".
    this.store.steps.value = { selected: null, shown: false, reading: 'world', at: null };
    this.shownAt = Date.now();
    (this.ui.answerFields.first() ?? (ex.kind === 'setup' || ex.kind === 'shader' ? this.ui.check : null))?.focus();
  }

  private finish(): void {
    setText(this.ui.where, `Done: ${this.exercises.length} exercise${this.exercises.length > 1 ? 's' : ''}`);
    setText(this.ui.prompt, 'Your summary (nothing was sent anywhere; copy it to hand it in):');
    this.ui.summary.textContent = practiceSummary(this.set!, this.exercises, this.progress!);
    setFlag(this.ui.summary, 'hidden', false);
    setFlag(this.ui.copy, 'hidden', false);
    document.documentElement.classList.remove('practicing-setup');
    this.ui.shaderExercise.showCard(false);
    this.showAll();
  }
  /**
   * The views an exercise shows, less those that would answer it: on the page all six; in a slide (embed) those
   * the slide asked for, unless every one of them would answer it.
   */
  private shownViews(hide: readonly Space[]): Space[] {
    const asked = this.display.peek().embed && this.before ? this.before.views.filter((s) => !hide.includes(s)) : [];
    return asked.length ? asked : SPACES.filter((s) => !hide.includes(s));
  }
  /** Every view back, the screen view with its model. */
  private showAll(): void {
    this.display.value = { ...this.display.peek(), views: this.shownViews([]) };
    this.store.blind.value = false;
  }
  /** Check an answer, record the try and say what is off. */
  private submit(ex: Exercise, a: Answer): Checked {
    const verdictOf = checkAnswer(ex, a);
    const r = this.result();
    r.tries++;
    if (verdictOf.correct && !r.revealed) r.correct = true;
    r.ms += Date.now() - this.shownAt;
    this.shownAt = Date.now();
    const added =
      !verdictOf.correct &&
      verdictOf.mistake !== null &&
      this.progress!.adaptive === true &&
      !r.added &&
      this.practiseAgain(ex);
    if (added) {
      r.added = true;
      this.showWhere(ex);
    }
    const told = added
      ? { ...verdictOf, message: `${verdictOf.message} One more exercise on this step is added to your set.` }
      : verdictOf;
    this.showVerdict(told);
    // (Heard by the API's practice event and by the live class, which sends the answer to the teacher.)
    this.store.checked.value = {
      link: encodePractice(this.set!),
      answer: a,
      index: this.progress!.index,
      kind: ex.kind,
      correct: told.correct,
      message: told.message,
      mistake: told.mistake?.id ?? null,
      attempt: r.tries,
    };
    if (verdictOf.correct) {
      setFlag(this.ui.next, 'disabled', false);
      this.showAll();
    }
    this.save();
    return { ...told, attempt: r.tries };
  }
  /**
   * One more exercise of the same kind (for coordinates, of the same space) on a new scene, at the set's end; false
   * when none is found among the next seeds. The seeds follow from the exercise's own, so a reload finds the same.
   */
  private practiseAgain(ex: Exercise): boolean {
    for (let k = 1; k <= 64; k++) {
      const seed = (ex.seed + k * 2654435761) % (MAX_SEED + 1);
      const again = makeExercise(ex.kind, seed, ex.level, this.set!.model);
      if (again.space !== ex.space) continue;
      this.exercises.push(again);
      this.progress!.results.push(null);
      this.progress!.extra ??= [];
      this.progress!.extra.push({ kind: ex.kind, seed });
      return true;
    }
    return false;
  }
  reveal(): void {
    const ex = this.current();
    if (!ex) return;
    this.result().revealed = true;
    setFlag(this.ui.next, 'disabled', false);
    this.showAll();
    if (ex.repair) {
      this.ui.answerFields.writeRepair(ex.repair.right);
      this.store.setState({ [ex.repair.stage]: { matrix: ex.repair.right } });
    }
    if (ex.setup) this.store.setState(ex.setup.solution);
    if (ex.shaderFix) this.store.setState({ shader: null });
    setText(this.ui.verdict, answerText(ex) + this.player.play(ex));
    this.save();
  }
  /** A link that cannot be used says why where the exercise would be (unless a set is posed); the page and its scene stay as they were. */
  private refuse(title: string, problem: string, more = ''): string {
    if (!this.set) {
      setFlag(this.ui.element, 'hidden', false);
      for (const el of [this.ui.form, this.ui.hint, this.ui.show, this.ui.next, this.ui.summary, this.ui.copy])
        setFlag(el, 'hidden', true);
      setText(this.ui.where, title);
      setText(this.ui.prompt, `${problem}.${more}`);
      this.openPanel();
    }
    return problem;
  }

  next(): boolean {
    if (!this.progress || !this.current() || this.ui.next.disabled) return false;
    this.progress.index++;
    this.save();
    this.pose();
    return true;
  }
  /** The next step of the worked arithmetic (for a step question, the steps asked about, one by one). */
  private showHint(): void {
    const ex = this.current();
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
    const shown = this.ui.hints.children.length;
    if (shown >= steps.length) return void setText(this.ui.verdict, 'Every step is shown.');
    this.ui.hints.append(renderStep(steps[shown]!, shown + 1));
    this.result().hints = Math.max(this.result().hints, shown + 1);
    this.save();
  }
  madeInPanel(value: string): void {
    this.fromPanel = value;
  }
  start(value: string): string | null {
    const parsed = parsePractice(value);
    if ('problem' in parsed)
      return this.refuse(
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
      return this.refuse('This practice set cannot start yet', problem);
    }
    if (!this.before)
      this.before = { doc: this.store.doc.peek(), views: this.display.peek().views, stage: this.display.peek().stage };
    this.set = parsed.set;
    this.exercises = exercisesOf(this.set);
    this.progress = readProgress(this.storage, this.set, this.exercises.length);
    if (this.fromPanel === value) this.progress.adaptive = true;
    this.fromPanel = null;
    for (const e of this.progress.extra ?? [])
      this.exercises.push(makeExercise(e.kind, e.seed, this.set.level, this.set.model));
    if (this.progress.before === undefined) this.progress.before = this.before.doc;
    else this.before.doc = this.progress.before;
    this.save();
    document.documentElement.classList.add('practicing');
    setFlag(this.ui.element, 'hidden', false);
    this.openPanel();
    this.pose();
    return null;
  }
  leave(): void {
    this.player.undo();
    setFlag(this.ui.element, 'hidden', true);
    if (!this.set) return;
    this.store.blind.value = false;
    if (this.progress) delete this.progress.before;
    this.save();
    this.set = null;
    document.documentElement.classList.remove('practicing', 'practicing-setup');
    this.ui.shaderExercise.showCard(false);
    setFlag(this.ui.element, 'hidden', true);
    if (this.before) {
      // (a kept scene that no longer reads is refused by setState, and the exercise's scene stays)
      this.store.setState(this.before.doc);
      this.display.value = { ...this.display.peek(), views: this.before.views, stage: this.before.stage };
      this.before = null;
    }
    if (location.hash.startsWith('#practice='))
      history.replaceState(null, '', `${location.pathname}${location.search}`);
  }
  active(): boolean {
    return this.set !== null;
  }
  state(): PracticeState {
    const ex = this.current();
    return {
      active: this.set !== null,
      link: this.set ? encodePractice(this.set) : null,
      index: this.progress?.index ?? 0,
      count: this.exercises.length,
      exercise: this.set && ex ? exerciseState(ex) : null,
      done: this.set !== null && ex === null,
    };
  }
  answer(raw: unknown): Checked {
    const ex = this.current();
    const refused = (message: string): Checked => ({
      correct: false,
      message,
      mistake: null,
      mistakes: [],
      attempt: this.progress ? this.result().tries : 0,
    });
    if (!this.set || !ex)
      return refused(
        this.set ? 'The set is done: there is no question to answer.' : 'No practice set is open: start one first.',
      );
    const a = v.safeParse(AnswerSchema, raw);
    if (!a.success) return refused(a.issues[0]!.message);
    // (A set-up's answer is the scene as it is: the page reads it.)
    return this.submit(
      ex,
      'scene' in a.output
        ? { params: this.store.doc.peek() }
        : 'shader' in a.output
          ? this.ui.shaderExercise.answer()
          : (a.output as Answer),
    );
  }
  summary(): string | null {
    return this.set && this.progress ? practiceSummary(this.set, this.exercises, this.progress) : null;
  }
}
