// @ts-check
/**
 * Classes shared by several classroom processes through Redis (issue 17):
 * behind one address, a teacher on one process and a student on another are
 * in the same class. Hocuspocus's Redis extension shares the class's
 * document (what the students follow); this shares the rest:
 *
 * - the class itself (`pipeline:class:<id>`: its code and the teacher's
 *   token; `pipeline:code:<code>`: its id), which expires after IDLE_MS with
 *   nothing from anyone, so a process that restarts, or the other one, still
 *   knows the class;
 * - what goes to the teachers alone (a student's answer, the number of
 *   students connected: each process counts its own, in
 *   `pipeline:class:<id>:students`), and a class's end, on the channel
 *   `pipeline:classroom`, which every process hears and passes on to its own
 *   connections.
 */
import RedisClient from 'ioredis';

const CHANNEL = 'pipeline:classroom';

/**
 * `onEvent` hears what another process (or this one) published:
 * `{ type: 'teachers', id, payload }`, `{ type: 'count', id }`, `{ type: 'ended', id }`.
 */
export function sharedClasses({ host = '127.0.0.1', port = 6379, idleMs, processId, onEvent }) {
  const redis = new RedisClient({ host, port, lazyConnect: false, maxRetriesPerRequest: 2 });
  const sub = redis.duplicate();
  const ttl = Math.ceil(idleMs / 1000);
  const ready = sub.subscribe(CHANNEL);
  sub.on('message', (_channel, text) => {
    try {
      onEvent(JSON.parse(text));
    } catch {
      // (not ours)
    }
  });
  const key = (id) => `pipeline:class:${id}`;
  let closed = false;
  const publish = async (event) => {
    if (!closed) await redis.publish(CHANNEL, JSON.stringify(event));
  };
  return {
    ready,
    async save(c) {
      await redis.multi().hset(key(c.id), { code: c.code, token: c.token }).expire(key(c.id), ttl).set(`pipeline:code:${c.code}`, c.id, 'EX', ttl).exec();
    },
    /** The class with this id, or null. */
    async find(id) {
      const h = await redis.hgetall(key(id));
      return h && h.code && h.token ? { id, code: h.code, token: h.token } : null;
    },
    async idOfCode(code) {
      return redis.get(`pipeline:code:${code}`);
    },
    /** Something happened in the class: it lives IDLE_MS more. */
    async touch(c) {
      await redis.multi().expire(key(c.id), ttl).expire(`pipeline:code:${c.code}`, ttl).expire(`${key(c.id)}:students`, ttl).exec();
    },
    async end(c) {
      await redis.del(key(c.id), `pipeline:code:${c.code}`, `${key(c.id)}:students`);
      await publish({ type: 'ended', id: c.id });
    },
    toTeachers: (id, payload) => publish({ type: 'teachers', id, payload, from: processId }),
    /** This process has `n` students of the class: the teachers, wherever they are, hear the total. */
    async count(id, n) {
      if (closed) return; // (the connections closing as the process stops)
      await redis.multi().hset(`${key(id)}:students`, processId, n).expire(`${key(id)}:students`, ttl).exec();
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
