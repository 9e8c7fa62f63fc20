/**
 * A live class from the panel: a folded card where a teacher starts a class
 * (its code, its join link, End), and which a student who opened a join
 * link (`#class=<id>`) sees as following the teacher: the scene, the views
 * and the session come from the teacher's page within a moment of each
 * change, unless the student breaks away ("Follow" off), and "Back to the
 * teacher" comes back. What the class follows and its answers are the
 * class's, on the server (followed.ts): the teacher's page that reloads,
 * reconnects or is opened in another tab ("Drive it from this tab") takes
 * them up again before it sends anything (classKept.ts). The join link and
 * its QR code are built from an address students' devices can open
 * (joinAddress.ts); a student may also type the class's code here or on the
 * join page (joinByCode.ts). The teacher may pause every student's page
 * (pauseOverlay.ts) and show the class one answer (shownAnswer.ts). A page
 * not served by `npm run classroom` says that a class needs it. The
 * connection (src/classroom/client.ts, with Yjs) loads only when a class
 * starts or is joined.
 */
import { effect, type Signal } from '@preact/signals-core';
import type { Display } from '../../state/display';
import { getSession } from '../../state/session';
import type { Store } from '../../state/store';
import type { ClassConnection, ClassStatus } from '../../classroom/client';
import { h, setFlag, setText } from '../dom';
import { copyText } from '../clipboard';
import type { Practice } from '../practice/practiceApi';
import { type ClassQuestion, createClassQuestion, type Question } from './classQuestion';
import {
  forgetJoined,
  forgetKept,
  joinedClass,
  keep,
  keepInTab,
  keepJoinedClass,
  type Kept,
  kept,
  keptIn,
  newKey,
} from './classKept';
import { applyFollowed, type Followed, followedText, parseFollowed, questionOf } from './followed';
import { qrCode } from './qrCode';
import { answerEntry, type ClassroomApi } from './classroomApi';
import { NO_SERVER, newClass, serverHere } from './classServer';
import { createJoinAddress, type JoinAddress, joinLink, joinPageOf } from './joinAddress';
import { codeField } from './joinByCode';
import { createPauseOverlay, type PauseOverlay } from './pauseOverlay';
import { createShownAnswer, exerciseOfQuestion, type ShownAnswer, shownOf, type Shown } from './shownAnswer';
import { shownDots } from '../../core/practice/classAnswers';

/** How often at most the teacher's page sends what the class follows, in ms. */
const PUBLISH_MS = 100;
/** The card's elements; the join address, the shown answer and the question are its parts, made by the card. */
function classCardLayout(where: JoinAddress, shownBox: ShownAnswer, question: ClassQuestion) {
  const status = h('p', { class: 'class-status', role: 'status' });
  const start = h('button', { type: 'button', class: 'class-start' }, 'Start a class');
  const resume = h('button', { type: 'button', class: 'class-resume', hidden: true }, 'Drive it from this tab');
  const code = h('p', { class: 'class-code', hidden: true });
  /** How a student joins, in one line the back row can read: the QR code, or the join page and the code. */
  const how = h('p', { class: 'class-how', hidden: true });
  const link = h('input', {
    type: 'text',
    readonly: true,
    class: 'class-link',
    'aria-label': 'The join link for students',
    hidden: true,
  });
  const qr = h('div', { class: 'class-qr', hidden: true });
  const count = h('p', { class: 'class-count', role: 'status', hidden: true });
  const copy = h('button', { type: 'button', hidden: true }, 'Copy join link');
  const end = h('button', { type: 'button', hidden: true }, 'End the class');
  const followBox = h('input', { type: 'checkbox', checked: true });
  const follow = h('label', { class: 'check class-follow', hidden: true }, followBox, ' Follow the teacher');
  const lockNote = h('p', { class: 'note class-locked', role: 'status' });
  /** A student who broke away hears when the teacher's scene moves on meanwhile. */
  const awayNote = h('p', { class: 'note class-away', role: 'status' });
  const back = h('button', { type: 'button', hidden: true }, 'Back to the teacher');
  // Pause: every student's page shows "Eyes on the teacher" and takes no input until the class goes on.
  const pauseButton = h('button', { type: 'button', class: 'class-pause', hidden: true }, 'Pause the class');
  const pausedNote = h('p', { class: 'note class-paused-note', role: 'status' });
  // A page in no class, on a classroom server: a student may type the class's code here (or on the join page).
  const joinCode = codeField((id) => (location.hash = `#class=${id}`), 'class-join', 'Or join a class with its code');
  // "Eyes on the front": while the teacher's page has it on, every student follows and none may break away.
  const lockBox = h('input', { type: 'checkbox' });
  const lock = h(
    'label',
    { class: 'check class-lock', hidden: true },
    lockBox,
    ' Eyes on the front (everyone follows)',
  );
  const copied = h('span', { class: 'copy-status', role: 'status' });
  // A student's name for the teacher (optional; the teacher's page alone hears it, and shows it only when asked to).
  const nick = h('input', {
    type: 'text',
    maxlength: 32,
    'aria-label': 'Your name for the teacher (optional)',
    placeholder: 'your name (optional)',
  });
  const nickSet = h('button', { type: 'button' }, 'Set my name');
  const nickSaid = h('span', { class: 'class-said', role: 'status' });
  const nickRow = h('div', { class: 'class-nick', hidden: true }, nick, nickSet, nickSaid);
  // A student hears whether the teacher has the answer sent (the server says so once it has kept it).
  const sent = h('p', { class: 'class-sent', role: 'status' });
  const element = h(
    'details',
    { class: 'class-card' },
    h('summary', {}, 'Live class'),
    h(
      'div',
      { class: 'class-body' },
      status,
      start,
      resume,
      joinCode,
      code,
      how,
      where.element,
      count,
      qr,
      link,
      h('div', { class: 'practice-buttons' }, copy, pauseButton, end, back),
      pausedNote,
      lock,
      follow,
      lockNote,
      awayNote,
      nickRow,
      sent,
      copied,
      shownBox.element,
      question.element,
    ),
  );

  return {
    status,
    start,
    resume,
    code,
    how,
    link,
    qr,
    count,
    copy,
    end,
    followBox,
    follow,
    lockNote,
    awayNote,
    back,
    pauseButton,
    pausedNote,
    joinCode,
    lockBox,
    lock,
    copied,
    nick,
    nickSet,
    nickSaid,
    nickRow,
    sent,
    element,
  };
}

/**
 * `tour` is the guided tour's step (null: closed), which the class follows too; `page` is the app's root (inert while
 * a student's page is paused).
 */
export function createClassCard(
  store: Store,
  display: Signal<Display>,
  openPanel: () => void,
  practice: Practice,
  tour: Signal<number | null>,
  page: HTMLElement,
): { element: HTMLElement; api: ClassroomApi } {
  const card = new ClassCard(store, display, openPanel, practice, tour, page);
  return { element: card.ui.element, api: card.api() };
}

/** The card's state: this page's part in a class (teacher, student or none), its connection, what it heard. */
class ClassCard {
  readonly ui: ReturnType<typeof classCardLayout>;
  private readonly where: JoinAddress;
  private readonly overlay: PauseOverlay;
  private readonly shownBox: ShownAnswer;
  private readonly question: ClassQuestion;
  private paused = false;
  /** Send what the class follows now (the teacher's page, once it publishes). */
  private publishNow = (): void => {};
  private stopPublishing: (() => void) | null = null;
  private conn: ClassConnection | null = null;
  private readonly load = () => import('../../classroom/client');
  private role: 'teacher' | 'student' | null = null;
  private students: number | null = null;
  /** A student's page: what the class follows, as last heard. */
  private latest: Followed | null = null;
  /** The class's state heard before this one (a student away is told when the teacher's scene changes). */
  private prior: Followed | null = null;
  /** The question the teacher asked, as this page poses it (null: none). */
  private posed: Question | null = null;
  private showing = '';
  private classId = '';
  /** Counts the connections asked for: one that a later one replaced before its code loaded is never made (a page joins once). */
  private asks = 0;
  /**
   * The student's own key (22 characters, kept with the class in the tab): the server files this page's answers under
   * it, across reconnections and reloads.
   */
  private key = '';

  constructor(
    private readonly store: Store,
    private readonly display: Signal<Display>,
    private readonly openPanel: () => void,
    private readonly practice: Practice,
    private readonly tour: Signal<number | null>,
    page: HTMLElement,
  ) {
    this.where = createJoinAddress(() => void this.showJoin());
    this.overlay = createPauseOverlay(page);
    this.shownBox = createShownAnswer(store, () => this.question.clear());
    // While a question is open the QR code and the join link make room for the answers (the class code stays, for latecomers).
    this.question = createClassQuestion(
      store,
      practice,
      () => this.publishNow(),
      () => kept()?.code ?? '',
      this.shownBox,
      (open) => this.ui.element.classList.toggle('asking', open),
    );
    setFlag(this.question.element, 'hidden', true);
    this.ui = classCardLayout(this.where, this.shownBox, this.question);
    this.ui.pauseButton.addEventListener('click', () => this.setPaused(!this.paused, true));

    this.ui.start.addEventListener('click', () => void this.startClass().catch(() => {}));
    this.ui.copy.addEventListener(
      'click',
      () =>
        void copyText(this.ui.link.value, this.ui.copied, 'Join link copied.', `Copy this link: ${this.ui.link.value}`),
    );
    this.ui.resume.addEventListener('click', () => {
      const c = keptIn('browser');
      if (!c || this.role) return;
      keepInTab(c);
      void this.teach(c);
    });
    this.ui.end.addEventListener('click', () => this.endClass());
    this.ui.nickSet.addEventListener('click', () => this.setNickname());
    this.ui.back.addEventListener('click', () => {
      this.ui.followBox.checked = true;
      setText(this.ui.awayNote, '');
      if (this.latest) this.apply(this.latest);
    });
    this.ui.followBox.addEventListener('change', () => {
      setText(this.ui.awayNote, '');
      if (this.ui.followBox.checked && this.latest) this.apply(this.latest);
    });

    // Each answer checked on this page goes to the teacher too (the shapes the server takes: a set-up's is the scene; a
    // shader's output is not among them, as a class is not asked that kind, CLASS_KINDS in src/core/practice/classAnswers.ts).
    effect(() => {
      const checked = this.store.checked.value;
      if (!checked || this.role !== 'student' || this.posed?.id !== checked.link || 'clip' in checked.answer) return;
      setText(this.ui.sent, 'Sending your answer to the teacher…');
      this.conn?.send({ type: 'answer', question: checked.link, answer: checked.answer });
    });
    this.open();
  }

  private say(s: ClassStatus, why?: string): void {
    // A class that has ended (or a server restarted without it): the teacher's page may start another, and a
    // student's page is its own again (no pause, no answer shown).
    if (s === 'refused' && this.role === 'student') this.leftClass();
    if (s === 'refused' && kept()) {
      forgetKept();
      this.stopPublishing?.();
      this.showTeaching(false);
    }
    this.sayStatus(s, why);
  }
  private sayStatus(s: ClassStatus, why?: string): void {
    setText(
      this.ui.status,
      s === 'refused'
        ? `The class refused this page${why ? ` (${why})` : ''}: it may have ended.`
        : s === 'connected'
          ? kept()
            ? 'Your class is on: students who open the link follow this page.'
            : 'In the class.'
          : s === 'connecting'
            ? 'Connecting to the class…'
            : 'The connection to the class is lost; trying again…',
    );
  }
  /**
   * The teacher's page: connect, show the code and link, take up what the
   * class has (its scene, views, question and answers: this page may have
   * reloaded, or be another tab), then send what the class follows whenever
   * it changes. After a reconnection it asks again for the answers it may
   * have missed.
   */
  private async teach(c: Kept): Promise<void> {
    const { connectClass } = await this.load();
    this.role = 'teacher';
    this.ui.element.open = true;
    setFlag(this.ui.resume, 'hidden', true);
    let publishing = false;
    // (A change made on this page before it is in step with the class is the teacher's newest: it wins over the class's scene.)
    const unchanged = this.store.doc.peek();
    // (The count's line is there before the server's count: the QR code beneath it does not jump when it comes.)
    setText(this.ui.count, 'Counting the students…');
    this.conn = connectClass(c.id, c.teacherToken, {
      onStatus: (st, why) => this.say(st, why),
      onSynced: (text) => {
        if (!publishing) {
          publishing = true;
          const s = parseFollowed(text);
          if (s) {
            if (this.store.doc.peek() === unchanged) this.apply(s);
            if (typeof s.locked === 'boolean') this.ui.lockBox.checked = s.locked;
            this.setPaused(s.paused === true, false);
            const q = questionOf(s.question);
            if (q) this.question.resume(q, shownOf(s.shown));
          }
          this.startPublishing();
        }
        const open = this.question.question();
        if (open) this.conn?.send({ type: 'recall', question: open.id });
      },
      onMessage: (m) => {
        const type = (m as { type?: unknown }).type;
        if (type === 'answer') return this.question.heard(m as Parameters<typeof this.question.heard>[0]);
        if (type === 'answers') return this.question.heardAll(m as Parameters<typeof this.question.heardAll>[0]);
        const n = type === 'count' ? (m as { students: unknown }).students : null;
        if (typeof n !== 'number') return;
        this.students = n;
        setText(this.ui.count, `${n} student${n === 1 ? '' : 's'} connected`);
      },
    });
    // (Grouped in threes for reading from the back of the room; the join page and the field take it with or without the space.)
    this.ui.code.replaceChildren(
      'Class code ',
      h('span', { class: 'class-code-value' }, `${c.code.slice(0, 3)} ${c.code.slice(3)}`),
    );
    this.showTeaching(true);
    await this.where.refresh();
    await this.showJoin();
  }
  /** The join link, its QR code and the join page's address, from the address students' devices open. */
  private async showJoin(): Promise<void> {
    const c = kept();
    if (!c || this.role !== 'teacher') return;
    const url = joinLink(this.where.origin(), location.pathname, c.id);
    if (this.ui.link.value === url && this.ui.qr.firstChild) return;
    this.ui.link.value = url;
    setText(
      this.ui.how,
      `Students: scan the QR code, or open ${joinPageOf(this.where.origin(), location.pathname)} and type the code.`,
    );
    const svg = await qrCode(url);
    if (this.ui.link.value === url) this.ui.qr.replaceChildren(svg);
  }
  /** The teacher's part of the card, shown or not (Start in its place). */
  private showTeaching(on: boolean): void {
    for (const el of [
      this.ui.code,
      this.ui.how,
      this.where.element,
      this.ui.qr,
      this.ui.count,
      this.ui.link,
      this.ui.copy,
      this.ui.pauseButton,
      this.ui.end,
      this.ui.lock,
      this.question.element,
    ])
      setFlag(el, 'hidden', !on);
    setFlag(this.ui.start, 'hidden', on);
    setFlag(this.ui.joinCode, 'hidden', on || this.role !== null);
    if (!on) this.setPaused(false, false);
  }
  /** The class paused or going on (`send`: the teacher's own choice, published to every page). */
  private setPaused(on: boolean, send: boolean): void {
    this.paused = on;
    setText(this.ui.pauseButton, on ? 'Resume the class' : 'Pause the class');
    setText(
      this.ui.pausedNote,
      on ? 'The class is paused: every student’s page shows “Eyes on the teacher” and takes no input.' : '',
    );
    if (send) this.publishNow();
  }
  /** The teacher's page sends what the class follows, at most every PUBLISH_MS, whenever it changes. */
  private startPublishing(): void {
    let timer: ReturnType<typeof setTimeout> | null = null;
    const send = () => {
      timer = null;
      this.conn?.publish(
        followedText(this.store, this.display.peek(), {
          locked: this.ui.lockBox.checked,
          paused: this.paused,
          question: this.question.question(),
          shown: this.question.shown(),
          tour: this.tour.peek(),
        }),
      );
    };
    this.publishNow = send;
    this.ui.lockBox.onchange = send;
    this.stopPublishing = effect(() => {
      this.store.doc.value;
      this.display.value;
      getSession(this.store);
      this.tour.value;
      if (timer === null) timer = setTimeout(send, PUBLISH_MS);
    });
  }
  /** Start a class; throws with the message shown when it cannot be. */
  async startClass(): Promise<{ code: string; joinUrl: string }> {
    const fail = (m: string): never => {
      setText(this.ui.status, m);
      throw new Error(m);
    };
    if (!serverHere()) fail(NO_SERVER);
    if (this.role)
      fail(
        this.role === 'teacher'
          ? 'This page already drives a class.'
          : 'This page follows a class: a student’s page cannot start one.',
      );
    const c = await newClass();
    if (typeof c === 'string') return fail(c);
    keep(c);
    await this.teach(c);
    return { code: c.code, joinUrl: this.ui.link.value };
  }
  /** End the class: its record and answers go, and this page is in no class. */
  private endClass(): void {
    this.conn?.end();
    this.conn = null;
    this.role = null;
    this.students = null;
    this.stopPublishing?.();
    forgetKept();
    this.showTeaching(false);
    setText(this.ui.status, 'The class has ended.');
  }
  /** A student's page: apply what the class follows, while following. */
  private apply(f: Followed): void {
    applyFollowed(this.store, this.display, this.tour, f);
  }
  /** The question the teacher asked, posed on this page (a student's); while one is open the page is the student's own. */
  private takeQuestion(q: unknown): void {
    const asked = questionOf(q);
    if (asked && asked.id !== this.posed?.id) this.practice.start(asked.id);
    if (asked?.revealed && !this.posed?.revealed) this.practice.reveal();
    if (!asked && this.posed) this.practice.leave();
    this.posed = asked;
  }
  /** A student's page whose class has ended: no pause, no answer shown, and no rejoining on a reload. */
  private leftClass(): void {
    forgetJoined();
    this.takeShown(null);
    this.heldFor(false);
    this.ui.followBox.disabled = this.ui.back.disabled = false;
  }
  /** A student's page is held while the class is paused, or while the views show another student's scene. */
  private heldFor(pausedNow: boolean): void {
    this.overlay.set(pausedNow ? 'paused' : this.shownBox.scene() ? 'scene' : null);
  }
  /** A student's page shows the answer the teacher shows, for the question it poses (a pixel as a ring in the screen view too). */
  private takeShown(heard: Shown | null): void {
    const s = heard && this.posed?.id === heard.question ? heard : null;
    const text = JSON.stringify(s);
    if (text === this.showing) return;
    this.showing = text;
    this.shownBox.set(s, false);
    const ex = s ? exerciseOfQuestion(s.question) : null;
    this.store.answerDots.value = s && ex ? shownDots(ex, s.answer) : [];
  }
  /** A student's connection, made anew (a new name); one asked for before the last is never made. */
  private connectStudent(token: string): void {
    this.conn?.close();
    this.conn = null;
    const ask = ++this.asks;
    void this.load().then(({ connectClass }) => {
      if (ask !== this.asks) return;
      this.conn = connectClass(this.classId, token, {
        onStatus: (st, why) => this.say(st, why),
        onMessage: (m) => {
          const type = (m as { type?: unknown }).type;
          if (type === 'ended') {
            // The teacher ended the class: this page is the student's own again, and says so.
            this.leftClass();
            this.conn?.close();
            this.conn = null;
            return void setText(this.ui.status, 'The class has ended: this page is yours again.');
          }
          if (type === 'kept') setText(this.ui.sent, 'The teacher has your answer.');
          if (type === 'lost') setText(this.ui.sent, 'Your answer did not reach the teacher: check it again.');
        },
        onState: (text) => {
          const s = parseFollowed(text);
          if (!s) return; // (a text that does not read changes nothing)
          this.latest = s;
          const locked = s.locked === true;
          if (locked) {
            this.ui.followBox.checked = true;
            setText(this.ui.awayNote, '');
          }
          this.ui.followBox.disabled = this.ui.back.disabled = locked;
          setText(this.ui.lockNote, locked ? 'The teacher asks for eyes on the front: following.' : '');
          // (A scene shown gives the page's own back first: a question that closes then gives back the scene from before it.)
          const heardShown = shownOf(s.shown);
          if (!heardShown) this.takeShown(null);
          this.takeQuestion(s.question);
          this.takeShown(heardShown);
          this.heldFor(s.paused === true);
          if (this.ui.followBox.checked && !this.posed) this.apply(s);
          else if (!this.ui.followBox.checked && JSON.stringify(s.doc) !== JSON.stringify(this.prior?.doc))
            setText(
              this.ui.awayNote,
              'The teacher’s scene has changed since you broke away: “Back to the teacher” catches up.',
            );
          this.prior = s;
        },
      });
    });
  }
  private tokenOf(name: string): string {
    return `student/${this.key}${name ? `:${name}` : ''}`;
  }
  private keepJoined(name: string): void {
    keepJoinedClass({ id: this.classId, name, key: this.key });
  }
  private join(id: string, name = '', given = ''): void {
    this.ui.element.open = true;
    this.openPanel();
    if (!serverHere())
      return void setText(
        this.ui.status,
        'This is a class link, but a live class needs the classroom server (npm run classroom); this page is on its own.',
      );
    this.role = 'student';
    this.classId = id;
    setFlag(this.ui.joinCode, 'hidden', true);
    this.key = /^[\w-]{22}$/.test(given) ? given : newKey();
    this.ui.nick.value = name;
    this.keepJoined(name);
    setFlag(this.ui.start, 'hidden', true);
    for (const el of [this.ui.follow, this.ui.back, this.ui.nickRow]) setFlag(el, 'hidden', false);
    this.connectStudent(this.tokenOf(name));
  }
  /** The student's name for the teacher, checked, kept, and sent with a new connection. */
  private setNickname(): void {
    const name = this.ui.nick.value.trim();
    if (!/^[\p{L}\p{N} ._-]{0,32}$/u.test(name))
      return void setText(
        this.ui.nickSaid,
        'A name may have letters, digits, spaces, dots, dashes and underscores, 32 at most.',
      );
    this.keepJoined(name);
    this.connectStudent(this.tokenOf(name));
    setText(this.ui.nickSaid, name ? `The teacher sees you as ${name}.` : 'The teacher sees no name.');
  }
  /** The teacher who reloads keeps the class, and so does a student; a join link joins it, opened or followed. */
  private open(): void {
    const asked = () => /^#class=([\w-]{22})$/.exec(location.hash)?.[1];
    const mine = kept();
    const joined = joinedClass();
    const joining = asked() ?? (mine ? undefined : joined?.id);
    window.addEventListener('hashchange', () => {
      const id = asked();
      // (The card may have been made between the hash's change and its event: then it has joined already.)
      if (id && this.role !== 'teacher' && !(this.role === 'student' && id === this.classId) && id !== kept()?.id)
        this.join(id);
    });
    if (joining && joining !== mine?.id)
      this.join(joining, joining === joined?.id ? joined.name : '', joining === joined?.id ? joined.key : '');
    else if (mine) {
      this.ui.element.open = true;
      if (serverHere()) void this.teach(mine);
      else setText(this.ui.status, NO_SERVER);
    } else if (keptIn('browser') && serverHere()) {
      // Another tab of this browser drives a class (or did, before it closed): this one may drive it too.
      setText(this.ui.status, `Your class ${keptIn('browser')!.code} may still be on, driven from another tab.`);
      setFlag(this.ui.resume, 'hidden', false);
      this.ui.element.open = true;
    } else if (serverHere()) {
      // A classroom server's page is there for a class: the card, open, offers to start one or to join one by its code.
      this.ui.element.open = true;
      this.openPanel();
    }
    setFlag(this.ui.joinCode, 'hidden', this.role !== null || !serverHere());
  }
  /** `pipeline.classroom` (docs/api.md). */
  api(): ClassroomApi {
    const teacherOnly = (what: string) => {
      if (this.role !== 'teacher') throw new Error(`only the teacher’s page ${what}: start a class first`);
    };
    return {
      start: () => this.startClass(),
      status: () => ({
        role: this.role,
        code: this.role === 'teacher' ? (kept()?.code ?? null) : null,
        following: this.role === 'student' && this.ui.followBox.checked,
        connected: this.role === 'teacher' ? this.students : null,
        locked: this.role === 'teacher' ? this.ui.lockBox.checked : this.ui.followBox.disabled,
        paused: this.role === 'teacher' ? this.paused : this.overlay.held() === 'paused',
        joinUrl: this.role === 'teacher' ? this.ui.link.value || null : null,
      }),
      ask: (exercise) => {
        teacherOnly('asks the class');
        return this.question.ask(exercise);
      },
      answers: () => this.question.answers().map(answerEntry),
      pause: () => {
        teacherOnly('pauses the class');
        if (!this.paused) this.setPaused(true, true);
      },
      resume: () => {
        teacherOnly('resumes the class');
        if (this.paused) this.setPaused(false, true);
      },
      show: (id) => {
        teacherOnly('shows the class an answer');
        this.question.show(id);
      },
      clear: () => {
        teacherOnly('shows the class an answer');
        this.question.clear();
      },
    };
  }
}
