// @ts-check
/**
 * The live classroom's server side, on Hocuspocus (Yjs): one class is one
 * document, `class/<id>`, that only the teacher's page may change (the
 * scene, views, session and open question the students follow); students'
 * connections are read-only. A student sends answers as stateless messages,
 * each validated (schema, at most MAX_MESSAGE bytes, RATE per second per
 * connection: guards.mjs), kept in the class's store (classStore.mjs) and
 * then passed to the teacher's connections alone; a student never sees
 * another's. A class
 * and all it did are kept until the teacher ends it or it has been idle
 * IDLE_MS; then they are deleted. What a process holds is bounded (LIMITS).
 *
 * - `POST /classroom/new` makes a class: `{ id, code, teacherToken }`. The id
 *   (128 random bits) is what a join link holds; the code (6 characters,
 *   classCode.mjs) is for typing in a room, `GET /classroom/code/<code as
 *   typed>` gives its id; the teacher's token (256 bits) is the secret that
 *   drives the class.
 * - A connection's token: the teacher's token, or `student` / `student:<nickname>`,
 *   optionally with the student's own key, `student/<key>` / `student/<key>:<nickname>`
 *   (22 characters the student's page made: its answers stay its own over reconnections).
 */
import { randomBytes, timingSafeEqual } from 'node:crypto';
import * as v from 'valibot';
import { sharedClasses } from './sharedClasses.mjs';
import { canonicalCode, newCode } from './classCode.mjs';
import { SECURITY_HEADERS } from './headers.mjs';
import { fileStore } from './classStore.mjs';
import { bucket, Nickname, perMinute, StudentMessage, studentMayNotSend, TeacherMessage } from './guards.mjs';

export const MAX_MESSAGE = 64 * 1024;
export const IDLE_MS = 4 * 60 * 60 * 1000;
/** Messages a student's connection may send per second (a burst of twice as many). */
export const RATE = 5;
/**
 * What one process holds at most; each is configurable (start.mjs reads them from the environment).
 * - `classes`: live classes (a new one is answered 503);
 * - `classesPerMinute`: classes made by one client address in a minute (429, with Retry-After);
 * - `connectionsPerClass`: connections to one class, the teacher's included (refused: the class is full);
 * - `framesPerSecond`: WebSocket frames one connection may send a second, in bursts of twice as many (closed, 1008);
 * - `codesPerMinute`: codes one client address may look up in a minute (429; a school behind one address has every
 *   student on it, and at this rate finding a class by guessing takes days).
 */
export const LIMITS = {
  classes: 500,
  classesPerMinute: 20,
  connectionsPerClass: 400,
  framesPerSecond: 100,
  codesPerMinute: 1000,
};

const base64url = (bytes) => randomBytes(bytes).toString('base64url');
const same = (a, b) => {
  const x = Buffer.from(String(a)),
    y = Buffer.from(String(b));
  return x.length === y.length && timingSafeEqual(x, y);
};

/** A class's document's name, `class/<id>`: its id, or null. */
const idOf = (documentName) => /^class\/([\w-]{22})$/.exec(documentName)?.[1] ?? null;

/** What a teacher's page is told of a student's entry: the latest answer, the first, how many tries, when. */
const told = (from, { nickname, first, latest, tries }) => ({
  from,
  nickname,
  answer: latest.answer,
  first: first.answer,
  tries,
  at: latest.at,
});
/** The teachers here hear how many students the class has (a student hears nothing of the others). */
function tellCount(c, students) {
  const out = JSON.stringify({ type: 'count', students });
  for (const t of c.teachers) t.sendStateless(out);
}
/** A student's answer: kept, then passed to the teachers; the student hears it is kept. */
async function keepAnswer({ now, store, failed, shared }, c, connection, ctx, { question, answer }) {
  const at = now();
  let entry;
  try {
    entry = await store.answer(c.id, question, ctx.student, ctx.nickname, answer, at);
  } catch (e) {
    failed(e);
  }
  if (!entry) return void connection.sendStateless(JSON.stringify({ type: 'lost', question }));
  connection.sendStateless(JSON.stringify({ type: 'kept', question }));
  const out = JSON.stringify({ type: 'answer', question, ...told(ctx.student, entry) });
  for (const t of c.teachers) t.sendStateless(out);
  if (shared) void shared.toTeachers(c.id, out).catch(failed);
}

/** The class's document, kept and taken up again (Hocuspocus's database extension): only a live class's. */
function classDocuments(classes, store) {
  return {
    fetch: async ({ documentName }) => {
      const id = idOf(documentName);
      return id && classes.has(id) ? store.fetchDoc(id) : null;
    },
    store: async ({ documentName, state }) => {
      const id = idOf(documentName);
      if (id && classes.has(id)) await store.storeDoc(id, state);
    },
  };
}

/**
 * Hocuspocus's hooks for the classes: a student's messages held to what a
 * student may send, each connection let in by its token (the teacher's, or
 * a student's with its key and nickname), the teachers told how many
 * students are connected, the teacher's and the students' own messages.
 */
function classHooks({
  configured,
  classes,
  classOf,
  limit,
  log,
  active,
  counted,
  store,
  failed,
  told,
  end,
  allowed,
  answered,
}) {
  return {
    async onConfigure(data) {
      configured(data.instance);
    },
    async beforeHandleMessage({ context, update }) {
      if (context?.role !== 'student') return;
      let why;
      try {
        why = studentMayNotSend(update);
      } catch {
        why = 'a message that does not read';
      }
      if (!why) return;
      log(
        `classroom: closed a student's connection of class ${classes.get(context.classId)?.code ?? '?'}: it sent ${why}`,
      );
      throw Object.assign(new Error(why), { code: 4403, reason: 'not allowed' });
    },
    async onAuthenticate({ documentName, token, connectionConfig }) {
      const c = await classOf(documentName);
      if (!c) throw new Error('no such class');
      if (c.teachers.size + c.students.size >= limit.connectionsPerClass) {
        log(`classroom: refused a connection to class ${c.code}: it has ${limit.connectionsPerClass} already`);
        throw new Error('the class is full');
      }
      active(c);
      if (same(token, c.token)) return { role: 'teacher', classId: c.id };
      const m = /^student(?:\/([\w-]{22}))?(?::(.*))?$/s.exec(typeof token === 'string' ? token : '');
      const nickname = m ? v.safeParse(Nickname, m[2] ?? '') : null;
      if (!nickname?.success) throw new Error('not a token of this class');
      connectionConfig.readOnly = true;
      return { role: 'student', classId: c.id, nickname: nickname.output, key: m?.[1] ?? null };
    },
    async connected({ context, connection }) {
      const c = classes.get(context.classId);
      if (!c) return;
      // A student's answers are filed under the key the page made, or this connection's own id.
      if (context.role === 'student') context.student = context.key ?? connection.socketId;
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
        const r = v.safeParse(TeacherMessage, msg);
        if (!r.success) return drop('not a teacher message');
        if (r.output.type === 'end') return end(c.id);
        const given = await store.answers(c.id, r.output.question).catch((e) => {
          failed(e);
          return [];
        });
        connection.sendStateless(
          JSON.stringify({
            type: 'answers',
            question: r.output.question,
            answers: given.map(([from, entry]) => told(from, entry)),
          }),
        );
        return;
      }
      if (!allowed(connection)) return drop('too many messages');
      const r = v.safeParse(StudentMessage, msg);
      if (!r.success) return drop(`not an answer (${r.issues[0].message})`);
      await answered(c, connection, ctx, r.output);
    },
  };
}

/**
 * The classroom's requests: `POST /classroom/new`, `GET /classroom/code/<code>`,
 * `GET /classroom/health`. Resolves to false when the request is not the
 * classroom's; `address` is the client's, `refuse(status, why, headers)` answers a refusal.
 */
function classRoutes({ classes, byCode, limit, makers, lookers, create, store }) {
  return async function route(req, res, address, refuse) {
    const { pathname } = new URL(req.url ?? '/', 'http://x');
    const json = (status, body) =>
      res
        .writeHead(status, { 'content-type': 'application/json', 'cache-control': 'no-store', ...SECURITY_HEADERS })
        .end(JSON.stringify(body));
    const storeFailed = (e) => refuse(503, `the classroom's store did not answer (${e.message})`);
    if (pathname === '/classroom/new') {
      if (req.method !== 'POST') {
        refuse(405, 'a class is made with POST', { allow: 'POST' });
        return true;
      }
      if (classes.size >= limit.classes) {
        refuse(503, `this server holds ${limit.classes} classes, as many as it may; try again when one has ended`, {
          'retry-after': '60',
        });
        return true;
      }
      const wait = makers.wait(address);
      if (wait) {
        refuse(429, `this address made ${limit.classesPerMinute} classes in the last minute; try again in ${wait} s`, {
          'retry-after': String(wait),
        });
        return true;
      }
      await create().then((c) => json(200, { id: c.id, code: c.code, teacherToken: c.token }), storeFailed);
      return true;
    }
    const m = /^\/classroom\/code\/(.*)$/s.exec(pathname);
    if (m) {
      if (req.method !== 'GET' && req.method !== 'HEAD') {
        refuse(405, 'a code is looked up with GET', { allow: 'GET, HEAD' });
        return true;
      }
      const wait = lookers.wait(address);
      if (wait) {
        refuse(429, `this address looked up ${limit.codesPerMinute} codes in the last minute; try again in ${wait} s`, {
          'retry-after': String(wait),
        });
        return true;
      }
      let typed = null;
      try {
        typed = canonicalCode(decodeURIComponent(m[1]));
      } catch {
        // (not valid percent-encoding: no code)
      }
      if (!typed) {
        refuse(400, 'a class code has 6 letters and digits');
        return true;
      }
      await Promise.resolve(byCode.get(typed) ?? store.idOfCode(typed)).then(
        (id) => (id ? json(200, { id }) : refuse(404, 'no class has this code')),
        storeFailed,
      );
      return true;
    }
    if (pathname === '/classroom/health') {
      // (A process started with --expose-gc, as the soak bench starts it, collects first: its memory then is what it holds.)
      globalThis.gc?.();
      const { rss, heapUsed } = process.memoryUsage();
      json(200, { ok: true, classes: classes.size, memory: { rss, heapUsed } });
      return true;
    }
    return false;
  };
}

/**
 * The classroom: its classes, the Hocuspocus hooks that guard them, and the
 * HTTP routes that make and find them. `log` hears what is refused or
 * dropped and why (never a student's name). The classes and all they did
 * are kept in `dir` (classStore.mjs), or, with `redis` ({ host, port }), in
 * Redis, shared with the other processes there (sharedClasses.mjs).
 */
export async function createClassroom({
  now = () => Date.now(),
  log = (m) => console.warn(m),
  redis = null,
  dir = 'classroom-data',
  limits = {},
} = {}) {
  const limit = { ...LIMITS, ...limits };
  /**
   * @type {Map<string, { id: string, code: string, token: string, lastActive: number, touchedAt?: number, teachers:
   * Set<any>, students: Set<any> }>}
   */
  const classes = new Map();
  const byCode = new Map();
  /** Hocuspocus itself (onConfigure): a class that ends closes its connections. */
  let instance = null;

  const processId = base64url(9);
  /** What every process hears through Redis: an answer for the teachers, a new count, a class's end. */
  const heard = async (e) => {
    const c = classes.get(e?.id);
    if (!c) return;
    if (e.type === 'teachers' && e.from !== processId && typeof e.payload === 'string')
      for (const t of c.teachers) t.sendStateless(e.payload);
    if (e.type === 'count') tellCount(c, await shared.total(c.id));
    if (e.type === 'ended') forget(c);
  };
  const shared = redis
    ? sharedClasses({
        ...redis,
        idleMs: IDLE_MS,
        processId,
        onEvent: (e) => void heard(e).catch((err) => log(`classroom: ${err.message}`)),
        log,
      })
    : null;
  const store = shared ?? (await fileStore(dir, log));
  const failed = (e) => log(`classroom: the class store: ${e instanceof Error ? e.message : e}`);

  /**
   * A class's record in this process (its connections here), made from the kept one after a restart or when another
   * process made the class.
   */
  const local = ({ id, code, token, lastActive = now() }) => {
    const c = { id, code, token, lastActive, teachers: new Set(), students: new Set() };
    classes.set(id, c);
    byCode.set(canonicalCode(code) ?? code, id);
    return c;
  };
  for (const r of await store.all()) local(r);
  async function create() {
    let code;
    do code = newCode();
    while (byCode.has(code));
    const c = local({ id: base64url(16), code, token: base64url(32) });
    // (The class is kept before the teacher hears of it: a restart, or a student on another process, finds it at once.)
    try {
      await store.save(c);
    } catch (e) {
      classes.delete(c.id);
      byCode.delete(c.code);
      throw e;
    }
    return c;
  }
  /** The class with this id: this process's, or (shared) the one another process made; null when there is none. */
  async function lookup(id) {
    const c = classes.get(id);
    if (c || !shared) return c ?? null;
    const found = await shared.find(id);
    return found ? (classes.get(id) ?? local(found)) : null;
  }
  /** The class is gone: its teachers and students here hear it has ended, and its connections here close. */
  function forget(c) {
    if (classes.get(c.id) !== c) return;
    const ended = JSON.stringify({ type: 'ended' });
    for (const x of [...c.teachers, ...c.students]) x.sendStateless(ended);
    classes.delete(c.id);
    byCode.delete(canonicalCode(c.code) ?? c.code);
    // (After a moment: the pages hear 'ended' first. A student's page that reconnects is refused: the class has ended.)
    setTimeout(() => instance?.closeConnections(`class/${c.id}`), 500).unref();
  }
  /** The class ends: forgotten here, and its record, document and answers deleted (shared: every process hears it). */
  async function end(id) {
    const c = classes.get(id);
    if (!c) return;
    forget(c);
    await store.remove(c).catch(failed);
  }
  /** The class's students here changed (a class that has ended counts no more: its connections close after it). */
  const counted = (c) => {
    if (classes.get(c.id) !== c) return;
    if (shared) void shared.count(c.id, c.students.size).catch(failed);
    else tellCount(c, c.students.size);
  };
  /** Something happened in the class: it lives IDLE_MS more (kept at most once a minute). */
  const active = (c) => {
    const t = now();
    c.lastActive = t;
    if (t - (c.touchedAt ?? 0) > 60_000) {
      c.touchedAt = t;
      void store.touch(c).catch(failed);
    }
  };
  /** Classes idle for IDLE_MS end, and clients' counts of classes made are let go (call now and then). */
  async function sweep() {
    makers.sweep();
    lookers.sweep();
    // (Shared, a class idle here may be busy on another process: here it is only forgotten, once no one here is in it;
    // Redis forgets it when it is idle everywhere.)
    for (const c of [...classes.values()]) {
      if (now() - c.lastActive <= IDLE_MS) continue;
      if (!shared) await end(c.id);
      else if (c.teachers.size + c.students.size === 0) forget(c);
    }
  }
  const classOf = (documentName) => lookup(idOf(documentName) ?? '');

  /** Per student connection: its bucket of RATE messages a second. */
  const buckets = new WeakMap();
  const allowed = (connection) => {
    if (!buckets.has(connection)) buckets.set(connection, bucket(RATE, now));
    return buckets.get(connection)();
  };
  /** Per client address: the classes it made in the last minute, and the codes it looked up. */
  const makers = perMinute(limit.classesPerMinute, now);
  const lookers = perMinute(limit.codesPerMinute, now);

  const hooks = classHooks({
    configured: (i) => (instance = i),
    classes,
    classOf,
    limit,
    log,
    active,
    counted,
    store,
    failed,
    told,
    end,
    allowed,
    answered: (c, connection, ctx, msg) => keepAnswer({ now, store, failed, shared }, c, connection, ctx, msg),
  });

  const documents = classDocuments(classes, store);
  const route = classRoutes({ classes, byCode, limit, makers, lookers, create, store });

  return { hooks, documents, route, create, end, sweep, classes, close: () => store.close() };
}
