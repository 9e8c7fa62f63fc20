/**
 * What the classroom lets in: the messages a teacher's and a student's page
 * may send (valibot schemas), what a student's connection may never send,
 * and the buckets and counts that bound how much and how often
 * (classroom.mjs and start.mjs apply them; docs/classroom.md, "Limits").
 */
import * as v from 'valibot';
import * as decoding from 'lib0/decoding';

export const QuestionId = v.pipe(v.string(), v.regex(/^[\w:.,-]{1,64}$/));
export const Nickname = v.pipe(v.string(), v.maxLength(32), v.regex(/^[\p{L}\p{N} ._-]*$/u));
/** What a student may send: an answer to the question posed. */
export const StudentMessage = v.strictObject({
  type: v.literal('answer'),
  question: QuestionId,
  answer: v.union([
    v.strictObject({ numbers: v.pipe(v.array(v.pipe(v.number(), v.finite())), v.maxLength(8)) }),
    v.strictObject({ kept: v.literal(true) }),
    v.strictObject({ plane: v.picklist(['left', 'right', 'bottom', 'top', 'near', 'far', 'behind the eye']) }),
    v.strictObject({ option: v.pipe(v.number(), v.integer(), v.minValue(0), v.maxValue(15)) }),
    v.strictObject({
      matrix: v.pipe(v.array(v.pipe(v.array(v.pipe(v.number(), v.finite())), v.length(4))), v.length(4)),
    }),
    // A set-up's scene: the student's document, as plain JSON (the teacher's page checks what it means before it uses it).
    v.strictObject({ params: v.looseObject({}) }),
  ]),
});
/**
 * What the teacher may send besides the document: end the class, or ask for every answer to a question (a page that
 * reloaded or reconnected).
 */
export const TeacherMessage = v.union([
  v.strictObject({ type: v.literal('end') }),
  v.strictObject({ type: v.literal('recall'), question: QuestionId }),
]);

/**
 * What a student's connection may not send, though Hocuspocus would pass it
 * on: a broadcast to every connection (message type 6), and an awareness
 * state with anything in it (type 1; a state of {} or null is the client's
 * own bookkeeping). Either closes the connection, and is logged.
 */
export const studentMayNotSend = (update) => {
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

/**
 * A token bucket: `rate` a second, holding twice as many. `take(n)` takes n
 * when it has them (true), or leaves the bucket as it is (false).
 */
export function bucket(rate, now = Date.now) {
  let left = 2 * rate;
  let at = now();
  return (n = 1) => {
    const t = now();
    left = Math.min(2 * rate, left + ((t - at) / 1000) * rate);
    at = t;
    if (left < n) return false;
    left -= n;
    return true;
  };
}

/**
 * At most `limit` a minute per key (a client's address): `wait(key)` counts one
 * and returns 0, or, over the limit, the seconds until the next may come;
 * `sweep()` lets go of the keys with nothing in the last minute.
 */
export function perMinute(limit, now = Date.now) {
  const times = new Map();
  return {
    wait(key) {
      const t = now();
      const recent = (times.get(key) ?? []).filter((x) => t - x < 60_000);
      times.set(key, recent);
      if (recent.length < limit) {
        recent.push(t);
        return 0;
      }
      return Math.max(1, Math.ceil((recent[0] + 60_000 - t) / 1000));
    },
    sweep() {
      for (const [key, at] of times) if (at.every((t) => now() - t >= 60_000)) times.delete(key);
    },
  };
}

/** Frames a connection may send before it is let into a class (Hocuspocus holds them until then). */
const UNAUTHENTICATED_FRAMES = 50;
/** Documents one connection may ask for (the page asks for one). */
const DOCUMENTS_PER_CONNECTION = 4;

/**
 * What one WebSocket connection may send: `framesPerSecond` frames and
 * `bytesPerSecond` bytes a second (in buckets of twice as many), at most
 * UNAUTHENTICATED_FRAMES before it is let in, and ask for at most
 * DOCUMENTS_PER_CONNECTION documents. Returns a check of each frame: why the
 * connection must close, or null.
 */
export function connectionGuard({ framesPerSecond, bytesPerSecond }, isIn) {
  const frames = bucket(framesPerSecond);
  const bytes = bucket(bytesPerSecond);
  let before = 0;
  const documents = new Set();
  return (data) => {
    if (!frames(1)) return 'too many messages';
    if (!bytes(data.length)) return 'too many bytes';
    if (!isIn() && ++before > UNAUTHENTICATED_FRAMES) return 'too many messages before it was let in';
    try {
      documents.add(decoding.readVarString(decoding.createDecoder(data)));
    } catch {
      // (Hocuspocus closes a frame that does not read itself.)
    }
    return documents.size > DOCUMENTS_PER_CONNECTION ? 'too many documents' : null;
  };
}
