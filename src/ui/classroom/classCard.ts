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
import { createClassQuestion, type Question } from './classQuestion';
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
import { createJoinAddress, joinLink, joinPageOf } from './joinAddress';
import { codeField } from './joinByCode';
import { createPauseOverlay } from './pauseOverlay';
import { createShownAnswer, exerciseOfQuestion, shownOf, type Shown } from './shownAnswer';
import { shownDots } from '../../core/practice/classAnswers';

/** How often at most the teacher's page sends what the class follows, in ms. */
const PUBLISH_MS = 100;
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
  const status = h('p', { class: 'class-status', role: 'status' });
  const start = h('button', { type: 'button', class: 'class-start' }, 'Start a class');
  const resume = h('button', { type: 'button', class: 'class-resume', hidden: true }, 'Drive it from this tab');
  const code = h('p', { class: 'class-code', hidden: true });
  /** How a student joins, in one line the back row can read: the QR code, or the join page and the code. */
  const how = h('p', { class: 'class-how', hidden: true });
  const where = createJoinAddress(() => void showJoin());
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
  let paused = false;
  const overlay = createPauseOverlay(page);
  const shownBox = createShownAnswer(store, () => question.clear());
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
  let publishNow = (): void => {};
  // While a question is open the QR code and the join link make room for the answers (the class code stays, for latecomers).
  const question = createClassQuestion(
    store,
    practice,
    () => publishNow(),
    () => kept()?.code ?? '',
    shownBox,
    (open) => element.classList.toggle('asking', open),
  );
  setFlag(question.element, 'hidden', true);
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

  let conn: ClassConnection | null = null;
  const load = () => import('../../classroom/client');
  const say = (s: ClassStatus, why?: string) => {
    // A class that has ended (or a server restarted without it): the teacher's page may start another, and a
    // student's page is its own again (no pause, no answer shown).
    if (s === 'refused' && role === 'student') leftClass();
    if (s === 'refused' && kept()) {
      forgetKept();
      stopPublishing?.();
      showTeaching(false);
    }
    sayStatus(s, why);
  };
  const sayStatus = (s: ClassStatus, why?: string) =>
    setText(
      status,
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

  let role: 'teacher' | 'student' | null = null;
  let students: number | null = null;
  /**
   * The teacher's page: connect, show the code and link, take up what the
   * class has (its scene, views, question and answers: this page may have
   * reloaded, or be another tab), then send what the class follows whenever
   * it changes. After a reconnection it asks again for the answers it may
   * have missed.
   */
  async function teach(c: Kept): Promise<void> {
    const { connectClass } = await load();
    role = 'teacher';
    element.open = true;
    setFlag(resume, 'hidden', true);
    let publishing = false;
    // (A change made on this page before it is in step with the class is the teacher's newest: it wins over the class's scene.)
    const unchanged = store.doc.peek();
    // (The count's line is there before the server's count: the QR code beneath it does not jump when it comes.)
    setText(count, 'Counting the students…');
    conn = connectClass(c.id, c.teacherToken, {
      onStatus: say,
      onSynced: (text) => {
        if (!publishing) {
          publishing = true;
          const s = parseFollowed(text);
          if (s) {
            if (store.doc.peek() === unchanged) apply(s);
            if (typeof s.locked === 'boolean') lockBox.checked = s.locked;
            setPaused(s.paused === true, false);
            const q = questionOf(s.question);
            if (q) question.resume(q, shownOf(s.shown));
          }
          startPublishing();
        }
        const open = question.question();
        if (open) conn?.send({ type: 'recall', question: open.id });
      },
      onMessage: (m) => {
        const type = (m as { type?: unknown }).type;
        if (type === 'answer') return question.heard(m as Parameters<typeof question.heard>[0]);
        if (type === 'answers') return question.heardAll(m as Parameters<typeof question.heardAll>[0]);
        const n = type === 'count' ? (m as { students: unknown }).students : null;
        if (typeof n !== 'number') return;
        students = n;
        setText(count, `${n} student${n === 1 ? '' : 's'} connected`);
      },
    });
    // (Grouped in threes for reading from the back of the room; the join page and the field take it with or without the space.)
    code.replaceChildren(
      'Class code ',
      h('span', { class: 'class-code-value' }, `${c.code.slice(0, 3)} ${c.code.slice(3)}`),
    );
    showTeaching(true);
    await where.refresh();
    await showJoin();
  }
  /** The join link, its QR code and the join page's address, from the address students' devices open. */
  async function showJoin(): Promise<void> {
    const c = kept();
    if (!c || role !== 'teacher') return;
    const url = joinLink(where.origin(), location.pathname, c.id);
    if (link.value === url && qr.firstChild) return;
    link.value = url;
    setText(
      how,
      `Students: scan the QR code, or open ${joinPageOf(where.origin(), location.pathname)} and type the code.`,
    );
    const svg = await qrCode(url);
    if (link.value === url) qr.replaceChildren(svg);
  }
  /** The teacher's part of the card, shown or not (Start in its place). */
  function showTeaching(on: boolean): void {
    for (const el of [code, how, where.element, qr, count, link, copy, pauseButton, end, lock, question.element])
      setFlag(el, 'hidden', !on);
    setFlag(start, 'hidden', on);
    setFlag(joinCode, 'hidden', on || role !== null);
    if (!on) setPaused(false, false);
  }
  /** The class paused or going on (`send`: the teacher's own choice, published to every page). */
  function setPaused(on: boolean, send: boolean): void {
    paused = on;
    setText(pauseButton, on ? 'Resume the class' : 'Pause the class');
    setText(
      pausedNote,
      on ? 'The class is paused: every student’s page shows “Eyes on the teacher” and takes no input.' : '',
    );
    if (send) publishNow();
  }
  pauseButton.addEventListener('click', () => setPaused(!paused, true));
  /** The teacher's page sends what the class follows, at most every PUBLISH_MS, whenever it changes. */
  function startPublishing(): void {
    let timer: ReturnType<typeof setTimeout> | null = null;
    const send = () => {
      timer = null;
      conn?.publish(
        followedText(store, display.peek(), {
          locked: lockBox.checked,
          paused,
          question: question.question(),
          shown: question.shown(),
          tour: tour.peek(),
        }),
      );
    };
    publishNow = send;
    lockBox.onchange = send;
    stopPublishing = effect(() => {
      store.doc.value;
      display.value;
      getSession(store);
      tour.value;
      if (timer === null) timer = setTimeout(send, PUBLISH_MS);
    });
  }
  let stopPublishing: (() => void) | null = null;

  /** Start a class; throws with the message shown when it cannot be. */
  async function startClass(): Promise<{ code: string; joinUrl: string }> {
    const fail = (m: string): never => {
      setText(status, m);
      throw new Error(m);
    };
    if (!serverHere()) fail(NO_SERVER);
    if (role)
      fail(
        role === 'teacher'
          ? 'This page already drives a class.'
          : 'This page follows a class: a student’s page cannot start one.',
      );
    const c = await newClass();
    if (typeof c === 'string') return fail(c);
    keep(c);
    await teach(c);
    return { code: c.code, joinUrl: link.value };
  }
  start.addEventListener('click', () => void startClass().catch(() => {}));
  copy.addEventListener(
    'click',
    () => void copyText(link.value, copied, 'Join link copied.', `Copy this link: ${link.value}`),
  );
  resume.addEventListener('click', () => {
    const c = keptIn('browser');
    if (!c || role) return;
    keepInTab(c);
    void teach(c);
  });
  end.addEventListener('click', () => {
    conn?.end();
    conn = null;
    role = null;
    students = null;
    stopPublishing?.();
    forgetKept();
    showTeaching(false);
    setText(status, 'The class has ended.');
  });

  /** A student's page: apply what the class follows, while following. */
  let latest: Followed | null = null;
  /** The class's state heard before this one (a student away is told when the teacher's scene changes). */
  let prior: Followed | null = null;
  const apply = (f: Followed) => applyFollowed(store, display, tour, f);
  /** The question the teacher asked, as this page poses it (null: none); while one is open the page is the student's own. */
  let posed: Question | null = null;
  const takeQuestion = (q: unknown) => {
    const asked = questionOf(q);
    if (asked && asked.id !== posed?.id) practice.start(asked.id);
    if (asked?.revealed && !posed?.revealed) practice.reveal();
    if (!asked && posed) practice.leave();
    posed = asked;
  };
  /** A student's page whose class has ended: no pause, no answer shown, and no rejoining on a reload. */
  const leftClass = () => {
    forgetJoined();
    takeShown(null);
    heldFor(false);
    followBox.disabled = back.disabled = false;
  };
  /** A student's page is held while the class is paused, or while the views show another student's scene. */
  const heldFor = (pausedNow: boolean) => overlay.set(pausedNow ? 'paused' : shownBox.scene() ? 'scene' : null);
  /** A student's page shows the answer the teacher shows, for the question it poses (a pixel as a ring in the screen view too). */
  let showing = '';
  const takeShown = (heard: Shown | null) => {
    const s = heard && posed?.id === heard.question ? heard : null;
    const text = JSON.stringify(s);
    if (text === showing) return;
    showing = text;
    shownBox.set(s, false);
    const ex = s ? exerciseOfQuestion(s.question) : null;
    store.answerDots.value = s && ex ? shownDots(ex, s.answer) : [];
  };
  // Each answer checked on this page goes to the teacher too (the shapes the server takes: a set-up's is the scene; a
  // shader's output is not among them, as a class is not asked that kind, CLASS_KINDS in src/core/practice/classAnswers.ts).
  effect(() => {
    const checked = store.checked.value;
    if (!checked || role !== 'student' || posed?.id !== checked.link || 'clip' in checked.answer) return;
    setText(sent, 'Sending your answer to the teacher…');
    conn?.send({ type: 'answer', question: checked.link, answer: checked.answer });
  });
  let classId = '';
  /** Counts the connections asked for: one that a later one replaced before its code loaded is never made (a page joins once). */
  let asks = 0;
  const connectStudent = (token: string) => {
    conn?.close();
    conn = null;
    const ask = ++asks;
    void load().then(({ connectClass }) => {
      if (ask !== asks) return;
      conn = connectClass(classId, token, {
        onStatus: say,
        onMessage: (m) => {
          const type = (m as { type?: unknown }).type;
          if (type === 'ended') {
            // The teacher ended the class: this page is the student's own again, and says so.
            leftClass();
            conn?.close();
            conn = null;
            return void setText(status, 'The class has ended: this page is yours again.');
          }
          if (type === 'kept') setText(sent, 'The teacher has your answer.');
          if (type === 'lost') setText(sent, 'Your answer did not reach the teacher: check it again.');
        },
        onState: (text) => {
          const s = parseFollowed(text);
          if (!s) return; // (a text that does not read changes nothing)
          latest = s;
          const locked = s.locked === true;
          if (locked) {
            followBox.checked = true;
            setText(awayNote, '');
          }
          followBox.disabled = back.disabled = locked;
          setText(lockNote, locked ? 'The teacher asks for eyes on the front: following.' : '');
          // (A scene shown gives the page's own back first: a question that closes then gives back the scene from before it.)
          const heardShown = shownOf(s.shown);
          if (!heardShown) takeShown(null);
          takeQuestion(s.question);
          takeShown(heardShown);
          heldFor(s.paused === true);
          if (followBox.checked && !posed) apply(s);
          else if (!followBox.checked && JSON.stringify(s.doc) !== JSON.stringify(prior?.doc))
            setText(
              awayNote,
              'The teacher’s scene has changed since you broke away: “Back to the teacher” catches up.',
            );
          prior = s;
        },
      });
    });
  };
  /**
   * The student's own key (22 characters, kept with the class in the tab): the server files this page's answers under
   * it, across reconnections and reloads.
   */
  let key = '';
  const tokenOf = (name: string) => `student/${key}${name ? `:${name}` : ''}`;
  const keepJoined = (name: string) => keepJoinedClass({ id: classId, name, key });
  function join(id: string, name = '', given = ''): void {
    element.open = true;
    openPanel();
    if (!serverHere())
      return void setText(
        status,
        'This is a class link, but a live class needs the classroom server (npm run classroom); this page is on its own.',
      );
    role = 'student';
    classId = id;
    setFlag(joinCode, 'hidden', true);
    key = /^[\w-]{22}$/.test(given) ? given : newKey();
    nick.value = name;
    keepJoined(name);
    setFlag(start, 'hidden', true);
    for (const el of [follow, back, nickRow]) setFlag(el, 'hidden', false);
    connectStudent(tokenOf(name));
  }
  nickSet.addEventListener('click', () => {
    const name = nick.value.trim();
    if (!/^[\p{L}\p{N} ._-]{0,32}$/u.test(name))
      return void setText(
        nickSaid,
        'A name may have letters, digits, spaces, dots, dashes and underscores, 32 at most.',
      );
    keepJoined(name);
    connectStudent(tokenOf(name));
    setText(nickSaid, name ? `The teacher sees you as ${name}.` : 'The teacher sees no name.');
  });
  back.addEventListener('click', () => {
    followBox.checked = true;
    setText(awayNote, '');
    if (latest) apply(latest);
  });
  followBox.addEventListener('change', () => {
    setText(awayNote, '');
    if (followBox.checked && latest) apply(latest);
  });

  // The teacher who reloads keeps the class, and so does a student; a join link joins it, opened or followed.
  const asked = () => /^#class=([\w-]{22})$/.exec(location.hash)?.[1];
  const mine = kept();
  const joined = joinedClass();
  const joining = asked() ?? (mine ? undefined : joined?.id);
  window.addEventListener('hashchange', () => {
    const id = asked();
    // (The card may have been made between the hash's change and its event: then it has joined already.)
    if (id && role !== 'teacher' && !(role === 'student' && id === classId) && id !== kept()?.id) join(id);
  });
  if (joining && joining !== mine?.id)
    join(joining, joining === joined?.id ? joined.name : '', joining === joined?.id ? joined.key : '');
  else if (mine) {
    element.open = true;
    if (serverHere()) void teach(mine);
    else setText(status, NO_SERVER);
  } else if (keptIn('browser') && serverHere()) {
    // Another tab of this browser drives a class (or did, before it closed): this one may drive it too.
    setText(status, `Your class ${keptIn('browser')!.code} may still be on, driven from another tab.`);
    setFlag(resume, 'hidden', false);
    element.open = true;
  } else if (serverHere()) {
    // A classroom server's page is there for a class: the card, open, offers to start one or to join one by its code.
    element.open = true;
    openPanel();
  }
  setFlag(joinCode, 'hidden', role !== null || !serverHere());
  const teacherOnly = (what: string) => {
    if (role !== 'teacher') throw new Error(`only the teacher’s page ${what}: start a class first`);
  };
  const api: ClassroomApi = {
    start: startClass,
    status: () => ({
      role,
      code: role === 'teacher' ? (kept()?.code ?? null) : null,
      following: role === 'student' && followBox.checked,
      connected: role === 'teacher' ? students : null,
      locked: role === 'teacher' ? lockBox.checked : followBox.disabled,
      paused: role === 'teacher' ? paused : overlay.held() === 'paused',
      joinUrl: role === 'teacher' ? link.value || null : null,
    }),
    ask(exercise) {
      teacherOnly('asks the class');
      return question.ask(exercise);
    },
    answers: () => question.answers().map(answerEntry),
    pause() {
      teacherOnly('pauses the class');
      if (!paused) setPaused(true, true);
    },
    resume() {
      teacherOnly('resumes the class');
      if (paused) setPaused(false, true);
    },
    show(id) {
      teacherOnly('shows the class an answer');
      question.show(id);
    },
    clear() {
      teacherOnly('shows the class an answer');
      question.clear();
    },
  };
  return { element, api };
}
