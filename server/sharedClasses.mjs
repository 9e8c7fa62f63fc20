// @ts-check
/**
 * Classes shared by several classroom processes through Redis: behind one
 * address, a teacher on one process and a student on another are in the
 * same class. Hocuspocus's Redis extension passes the class's document
 * (what the students follow) between the processes as it changes; this is
 * the class store of classStore.mjs kept in Redis, and the channel between
 * the processes:
 *
 * - the class itself (`pipeline:class:<id>`: its code and the teacher's
 *   token; `pipeline:code:<code>`: its id), its answers
 *   (`pipeline:class:<id>:answers`, a field per question and student) and
 *   its document (`pipeline:class:<id>:doc`, one Yjs update), which expire
 *   after IDLE_MS with nothing from anyone, so a process that restarts, or
 *   the other one, or both, still know the class and all it did;
 * - what goes to the teachers alone (a student's answer, the number of
 *   students connected: each process counts its own, in
 *   `pipeline:class:<id>:students`), and a class's end, on the channel
 *   `pipeline:classroom`, which every process hears and passes on to its own
 *   connections.
 */
import { redisClient } from './redisClient.mjs';
import * as Y from 'yjs';
import { nextEntry } from './classStore.mjs';

const CHANNEL = 'pipeline:classroom';

/**
 * `onEvent` hears what another process (or this one) published:
 * `{ type: 'teachers', id, payload }`, `{ type: 'count', id }`, `{ type: 'ended', id }`.
 */
export function sharedClasses({ host = '127.0.0.1', port = 6379, idleMs, processId, onEvent, log = console.warn }) {
  const redis = redisClient({ host, port }, log, { maxRetriesPerRequest: 2 });
  const sub = redisClient({ host, port }, log, { maxRetriesPerRequest: 2 });
  const ttl = Math.ceil(idleMs / 1000);
  const ready = sub.subscribe(CHANNEL);
  // (A process that closes before the subscription is made, one that could not listen, say: nothing to tell.)
  ready.catch(() => {});
  sub.on('message', (_channel, text) => {
    try {
      onEvent(JSON.parse(text));
    } catch {
      // (not ours)
    }
  });
  const key = (id) => `pipeline:class:${id}`;
  const keys = (c) => [
    key(c.id),
    `pipeline:code:${c.code}`,
    `${key(c.id)}:students`,
    `${key(c.id)}:answers`,
    `${key(c.id)}:doc`,
  ];
  /** A question and a student, as one field of the answers' hash (a question has no space: classroom.mjs). */
  const field = (question, student) => `${question} ${student}`;
  let closed = false;
  const publish = async (event) => {
    if (!closed) await redis.publish(CHANNEL, JSON.stringify(event));
  };
  return {
    ready,
    async save(c) {
      await redis
        .multi()
        .hset(key(c.id), { code: c.code, token: c.token })
        .expire(key(c.id), ttl)
        .set(`pipeline:code:${c.code}`, c.id, 'EX', ttl)
        .exec();
    },
    /** The class with this id, or null. */
    async find(id) {
      const h = await redis.hgetall(key(id));
      return h?.code && h.token ? { id, code: h.code, token: h.token } : null;
    },
    async idOfCode(code) {
      return redis.get(`pipeline:code:${code}`);
    },
    /** Something happened in the class: it lives IDLE_MS more. */
    async touch(c) {
      const m = redis.multi();
      for (const k of keys(c)) m.expire(k, ttl);
      await m.exec();
    },
    /** The class and all it kept are gone; every process hears it has ended. */
    async remove(c) {
      await redis.del(...keys(c));
      await publish({ type: 'ended', id: c.id });
    },
    /** Keep a student's answer; resolves to the entry once Redis has it. */
    async answer(id, question, student, nickname, answer, at) {
      const f = field(question, student);
      const was = await redis.hget(`${key(id)}:answers`, f);
      const entry = nextEntry(was ? JSON.parse(was) : undefined, nickname, answer, at);
      await redis
        .multi()
        .hset(`${key(id)}:answers`, f, JSON.stringify(entry))
        .expire(`${key(id)}:answers`, ttl)
        .exec();
      return entry;
    },
    /** Every answer to `question`: `[student, entry]` pairs. */
    async answers(id, question) {
      const all = await redis.hgetall(`${key(id)}:answers`);
      return Object.entries(all).flatMap(([f, text]) =>
        f.startsWith(`${question} `) ? [[f.slice(question.length + 1), JSON.parse(text)]] : [],
      );
    },
    async fetchDoc(id) {
      return redis.getBuffer(`${key(id)}:doc`);
    },
    /**
     * The document as this process has it, merged with what is kept (another process may have stored an update this
     * one has not heard yet).
     */
    async storeDoc(id, state) {
      if (!(await redis.exists(key(id)))) return;
      const kept = await redis.getBuffer(`${key(id)}:doc`);
      await redis.set(`${key(id)}:doc`, Buffer.from(kept ? Y.mergeUpdates([kept, state]) : state), 'EX', ttl);
    },
    all: async () => [],
    toTeachers: (id, payload) => publish({ type: 'teachers', id, payload, from: processId }),
    /** This process has `n` students of the class: the teachers, wherever they are, hear the total. */
    async count(id, n) {
      if (closed) return; // (the connections closing as the process stops)
      await redis
        .multi()
        .hset(`${key(id)}:students`, processId, n)
        .expire(`${key(id)}:students`, ttl)
        .exec();
      await publish({ type: 'count', id });
    },
    async total(id) {
      const all = await redis.hgetall(`${key(id)}:students`);
      return Object.values(all).reduce((sum, n) => sum + Number(n), 0);
    },
    async close() {
      closed = true;
      sub.disconnect();
      redis.disconnect();
    },
  };
}
