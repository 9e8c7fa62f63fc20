// @ts-check
/**
 * The live classroom's server side (issue 17), on Hocuspocus (Yjs): one
 * class is one document, `class/<id>`, that only the teacher's page may
 * change (the scene, views and session the students follow); students'
 * connections are read-only. A student sends answers as stateless messages,
 * each validated (schema, at most MAX_MESSAGE bytes, RATE per second per
 * connection) and passed to the teacher's connections alone; a student never
 * sees another's. Nothing is written to disk: a class lives in memory until
 * the teacher ends it or it has been idle IDLE_MS.
 *
 * - `POST /classroom/new` makes a class: `{ id, code, teacherToken }`. The id
 *   (128 random bits) is what a join link holds; the code (6 letters) is for
 *   typing in a room, `GET /classroom/code/<code>` gives its id; the teacher's
 *   token (256 bits) is the secret that drives the class.
 * - A connection's token: the teacher's token, or `student` / `student:<nickname>`.
 */
import { randomBytes, timingSafeEqual } from 'node:crypto';
import * as v from 'valibot';
import * as decoding from 'lib0/decoding';
import { sharedClasses } from './sharedClasses.mjs';

export const MAX_MESSAGE = 64 * 1024;
export const IDLE_MS = 4 * 60 * 60 * 1000;
/** Messages a student's connection may send per second (a burst of twice as many). */
export const RATE = 5;
const CODE_LETTERS = 'ABCDEFGHJKLMNPQRSTUVWXYZ23456789';

const Nickname = v.pipe(v.string(), v.maxLength(32), v.regex(/^[\p{L}\p{N} ._-]*$/u));
/** What a student may send: an answer to the question posed. */
export const StudentMessage = v.strictObject({
  type: v.literal('answer'),
  question: v.pipe(v.string(), v.regex(/^[\w:.,-]{1,64}$/)),
  answer: v.union([
    v.strictObject({ numbers: v.pipe(v.array(v.pipe(v.number(), v.finite())), v.maxLength(8)) }),
    v.strictObject({ kept: v.literal(true) }),
    v.strictObject({ plane: v.picklist(['left', 'right', 'bottom', 'top', 'near', 'far', 'behind the eye']) }),
    v.strictObject({ option: v.pipe(v.number(), v.integer(), v.minValue(0), v.maxValue(15)) }),
    v.strictObject({ matrix: v.pipe(v.array(v.pipe(v.array(v.pipe(v.number(), v.finite())), v.length(4))), v.length(4)) }),
  ]),
});
/** What the teacher may send besides the document: end the class. */
const TeacherMessage = v.strictObject({ type: v.literal('end') });

const base64url = (bytes) => randomBytes(bytes).toString('base64url');
const same = (a, b) => {
  const x = Buffer.from(String(a)), y = Buffer.from(String(b));
  return x.length === y.length && timingSafeEqual(x, y);
};

/**
 * The classroom: its classes, the Hocuspocus hooks that guard them, and the
 * HTTP routes that make and find them. `log` hears what is dropped and why.
 * With `redis` ({ host, port }), the classes are shared with the other
 * processes on that Redis (sharedClasses.mjs); without, they live in this
 * process alone.
 */
export function createClassroom({ now = () => Date.now(), log = (m) => console.warn(m), redis = null } = {}) {
  /** @type {Map<string, { id: string, code: string, token: string, lastActive: number, teachers: Set<any>, students: Set<any>, answers: Map<string, Map<string, { nickname: string, answer: unknown, at: number }>> }>} */
  const classes = new Map();
  const byCode = new Map();

  const processId = base64url(9);
  /** What every process hears through Redis: an answer for the teachers, a new count, a class's end. */
  const heard = async (e) => {
    const c = classes.get(e?.id);
    if (!c) return;
    if (e.type === 'teachers' && e.from !== processId && typeof e.payload === 'string') for (const t of c.teachers) t.sendStateless(e.payload);
    if (e.type === 'count') tellCount(c, await shared.total(c.id));
    if (e.type === 'ended') forget(c);
  };
  const shared = redis ? sharedClasses({ ...redis, idleMs: IDLE_MS, processId, onEvent: (e) => void heard(e).catch((err) => log(`classroom: ${err.message}`)) }) : null;

  /** A class's record in this process (its connections here), made from the shared one when another process made the class. */
  const local = ({ id, code, token }) => {
    const c = { id, code, token, lastActive: now(), teachers: new Set(), students: new Set(), answers: new Map() };
    classes.set(id, c);
    byCode.set(code, id);
    return c;
  };
  function create() {
    let code;
    do code = Array.from(randomBytes(6), (b) => CODE_LETTERS[b % CODE_LETTERS.length]).join('');
    while (byCode.has(code));
    return local({ id: base64url(16), code, token: base64url(32) });
  }
  /** The class with this id: this process's, or (shared) the one another process made; null when there is none. */
  async function lookup(id) {
    const c = classes.get(id);
    if (c || !shared) return c ?? null;
    const found = await shared.find(id);
    return found ? (classes.get(id) ?? local(found)) : null;
  }
  /** The class is gone: its teachers here hear it has ended. */
  function forget(c) {
    if (classes.get(c.id) !== c) return;
    for (const t of c.teachers) t.sendStateless(JSON.stringify({ type: 'ended' }));
    classes.delete(c.id);
    byCode.delete(c.code);
  }
  function end(id) {
    const c = classes.get(id);
    if (!c) return;
    if (shared) void shared.end(c).catch((e) => log(`classroom: ${e.message}`));
    forget(c);
  }
  /** The teachers here hear how many students the class has (a student hears nothing of the others). */
  function tellCount(c, students) {
    const out = JSON.stringify({ type: 'count', students });
    for (const t of c.teachers) t.sendStateless(out);
  }
  const counted = (c) => (shared ? void shared.count(c.id, c.students.size).catch((e) => log(`classroom: ${e.message}`)) : tellCount(c, c.students.size));
  /** Something happened in the class (shared: its record lives IDLE_MS more, told at most once a minute). */
  const active = (c) => {
    const t = now();
    if (shared && t - (c.touchedAt ?? 0) > 60_000) {
      c.touchedAt = t;
      void shared.touch(c).catch(() => {});
    }
    c.lastActive = t;
  };
  /** Classes idle for IDLE_MS end (call now and then). */
  function sweep() {
    // (Shared, a class idle here may be busy on another process: here it is only forgotten, once no one here is in it; Redis forgets it when it is idle everywhere.)
    for (const c of [...classes.values()]) if (now() - c.lastActive > IDLE_MS) shared ? c.teachers.size + c.students.size === 0 && forget(c) : end(c.id);
  }
  const classOf = (documentName) => lookup(/^class\/([\w-]{22})$/.exec(documentName)?.[1] ?? '');

  /** Per connection: when its bucket was last filled, and what is left in it. */
  const buckets = new WeakMap();
  const allowed = (connection) => {
    const t = now();
    const b = buckets.get(connection) ?? { at: t, left: 2 * RATE };
    b.left = Math.min(2 * RATE, b.left + ((t - b.at) / 1000) * RATE);
    b.at = t;
    buckets.set(connection, b);
    if (b.left < 1) return false;
    b.left -= 1;
    return true;
  };

  /**
   * What a student's connection may not send, though Hocuspocus would pass it
   * on: a broadcast to every connection (message type 6), and an awareness
   * state with anything in it (type 1; a state of {} or null is the client's
   * own bookkeeping). Either closes the connection, and is logged.
   */
  const studentMayNotSend = (update) => {
    const d = decoding.createDecoder(update);
    decoding.readVarString(d); // the document's name
    const type = decoding.readVarUint(d);
    if (type === 6) return 'a broadcast';
    if (type !== 1) return null;
    const a = decoding.createDecoder(decoding.readVarUint8Array(d));
    for (let n = decoding.readVarUint(a); n > 0; n--) {
      decoding.readVarUint(a); // client id
      decoding.readVarUint(a); // clock
      const state = decoding.readVarString(a);
      if (state !== 'null' && state !== '{}') return 'an awareness state';
    }
    return null;
  };

  const hooks = {
    async beforeHandleMessage({ context, update }) {
      if (context?.role !== 'student') return;
      let why;
      try {
        why = studentMayNotSend(update);
      } catch {
        why = 'a message that does not read';
      }
      if (!why) return;
      log(`classroom: closed a student's connection of class ${classes.get(context.classId)?.code ?? '?'}: it sent ${why}`);
      throw Object.assign(new Error(why), { code: 4403, reason: 'not allowed' });
    },
    async onAuthenticate({ documentName, token, connectionConfig }) {
      const c = await classOf(documentName);
      if (!c) throw new Error('no such class');
      active(c);
      if (same(token, c.token)) return { role: 'teacher', classId: c.id };
      const m = /^student(?::(.*))?$/s.exec(token);
      const nickname = m ? v.safeParse(Nickname, m[1] ?? '') : null;
      if (!nickname?.success) throw new Error('not a token of this class');
      connectionConfig.readOnly = true;
      return { role: 'student', classId: c.id, nickname: nickname.output };
    },
    async connected({ context, connection }) {
      const c = classes.get(context.classId);
      if (!c) return;
      // The teachers hear how many students are connected, whenever it changes.
      const set = context.role === 'teacher' ? c.teachers : c.students;
      set.add(connection);
      connection.onClose(() => {
        set.delete(connection);
        counted(c);
      });
      counted(c);
    },
    async onChange({ context }) {
      const c = classes.get(context?.classId);
      if (c) active(c);
    },
    async onStateless({ connection, payload }) {
      const ctx = connection.context;
      const c = classes.get(ctx?.classId);
      if (!c) return;
      const drop = (why) => log(`classroom: dropped a message from a ${ctx.role} of class ${c.code}: ${why}`);
      if (Buffer.byteLength(payload) > MAX_MESSAGE) return drop(`${Buffer.byteLength(payload)} bytes`);
      let msg;
      try {
        msg = JSON.parse(payload);
      } catch {
        return drop('not JSON');
      }
      active(c);
      if (ctx.role === 'teacher') {
        if (!v.safeParse(TeacherMessage, msg).success) return drop('not a teacher message');
        end(c.id);
        return;
      }
      if (!allowed(connection)) return drop('too many messages');
      const r = v.safeParse(StudentMessage, msg);
      if (!r.success) return drop(`not an answer (${r.issues[0].message})`);
      const given = c.answers.get(r.output.question) ?? new Map();
      given.set(connection.socketId, { nickname: ctx.nickname, answer: r.output.answer, at: now() });
      c.answers.set(r.output.question, given);
      const out = JSON.stringify({ type: 'answer', question: r.output.question, from: connection.socketId, nickname: ctx.nickname, answer: r.output.answer });
      for (const t of c.teachers) t.sendStateless(out);
      if (shared) void shared.toTeachers(c.id, out).catch((e) => log(`classroom: ${e.message}`));
    },
  };

  /** `POST /classroom/new` and `GET /classroom/code/<code>`; false when the request is not the classroom's. */
  function route(req, res) {
    const url = new URL(req.url ?? '/', 'http://x');
    const json = (status, body) => res.writeHead(status, { 'content-type': 'application/json', 'cache-control': 'no-store' }).end(JSON.stringify(body));
    const failed = (e) => json(503, { error: `the classroom's store did not answer (${e.message})` });
    if (url.pathname === '/classroom/new' && req.method === 'POST') {
      const c = create();
      // (Shared, the class is in Redis before the teacher hears of it: a student on another process finds it at once.)
      void Promise.resolve(shared?.save(c)).then(() => json(200, { id: c.id, code: c.code, teacherToken: c.token }), failed);
      return true;
    }
    const m = /^\/classroom\/code\/([A-Z0-9]{6})$/.exec(url.pathname);
    if (m && req.method === 'GET') {
      void Promise.resolve(byCode.get(m[1]) ?? shared?.idOfCode(m[1]) ?? null).then((id) => json(id ? 200 : 404, id ? { id } : { error: 'no class has this code' }), failed);
      return true;
    }
    if (url.pathname === '/classroom/health') {
      json(200, { ok: true, classes: classes.size });
      return true;
    }
    return false;
  }

  return { hooks, route, create, end, sweep, classes, close: () => shared?.close() };
}
