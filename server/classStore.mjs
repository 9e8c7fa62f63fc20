// @ts-check
/**
 * Where a class's work is kept, so that a reload, a dropped network or a
 * restart of the process loses nothing (docs/classroom.md, "What is kept").
 * Two stores with one interface:
 *
 * - `fileStore(dir)`, the default: one folder on this machine, nothing else to
 *   start. Per class `<id>.json` (its record and every answer) and
 *   `<id>.ydoc` (the document the students follow, as one Yjs update). Each
 *   file is written whole to a temporary name and renamed, so a process
 *   that dies mid-write leaves the last complete file.
 * - the Redis store (sharedClasses.mjs), for processes that share classes.
 *
 * A class's record: `{ id, code, token, lastActive }`. An answer entry, one
 * per student and question: `{ nickname, first, latest, tries }`, where
 * `first` and `latest` are `{ answer, at }` (server time, ms).
 *
 * Every write resolves once it is on disk: the server acknowledges an
 * answer to the student only then.
 */
import { canonicalCode } from './classCode.mjs';
import { mkdir, readdir, readFile, rename, rm, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import { randomBytes } from 'node:crypto';

const ID = /^[\w-]{22}$/;

/** Write `data` to `file` whole: a temporary file, then a rename over the old one. */
async function writeWhole(file, data) {
  const tmp = `${file}.${randomBytes(6).toString('hex')}.tmp`;
  await writeFile(tmp, data);
  await rename(tmp, file);
}

/**
 * One write at a time per file, and calls made while one runs share the
 * next: `write()` reads the state when it starts, so that next write holds
 * every change made before it. Resolves when a write that holds the
 * caller's change is done.
 */
function coalesced(write) {
  /** @type {Promise<void> | null} */
  let running = null;
  /** @type {Promise<void> | null} */
  let next = null;
  const run = () => {
    if (next) return next;
    if (!running) {
      running = write().finally(() => {
        running = null;
      });
      return running;
    }
    next = running.then(
      () => {
        next = null;
        return run();
      },
      () => {
        next = null;
        return run();
      },
    );
    return next;
  };
  return run;
}

/** A student's entry for a question after one more answer: the first stays, the latest and the count move on. */
export const nextEntry = (was, nickname, answer, at) => ({
  nickname,
  first: was?.first ?? { answer, at },
  latest: { answer, at },
  tries: (was?.tries ?? 0) + 1,
});

/** The classes of one folder. `log` hears a file that does not read (it is left alone). */
export async function fileStore(dir, log = (m) => console.warn(m)) {
  await mkdir(dir, { recursive: true });
  /**
   * Per class: its record, and its answers by question and student (Maps: a question's name is the student's text,
   * never an object's key).
   */
  /** @type {Map<string, { record: any, answers: Map<string, Map<string, any>>, write: () => Promise<void> }>} */
  const held = new Map();
  const jsonFile = (id) => join(dir, `${id}.json`);
  const docFile = (id) => join(dir, `${id}.ydoc`);
  const hold = (record, answers = new Map()) => {
    const entry = { record, answers, write: () => Promise.resolve() };
    const text = () =>
      JSON.stringify({
        ...entry.record,
        answers: Object.fromEntries([...entry.answers].map(([q, given]) => [q, Object.fromEntries(given)])),
      });
    entry.write = coalesced(() => writeWhole(jsonFile(record.id), text()));
    held.set(record.id, entry);
    return entry;
  };
  for (const name of await readdir(dir)) {
    if (name.endsWith('.tmp')) {
      await rm(join(dir, name), { force: true });
      continue;
    }
    const id = name.slice(0, -'.json'.length);
    if (!name.endsWith('.json') || !ID.test(id)) continue;
    try {
      const { answers, ...record } = JSON.parse(await readFile(join(dir, name), 'utf8'));
      if (record.id !== id || typeof record.code !== 'string' || typeof record.token !== 'string')
        throw new Error('not a class record');
      const given = new Map(
        Object.entries(typeof answers === 'object' && answers ? answers : {}).map(([q, a]) => [
          q,
          new Map(Object.entries(a ?? {})),
        ]),
      );
      hold({ id, code: record.code, token: record.token, lastActive: Number(record.lastActive) || Date.now() }, given);
    } catch (e) {
      log(`classroom: ${name} in ${dir} does not read (${e instanceof Error ? e.message : e}); left as it is`);
    }
  }
  return {
    /** Every class kept (a process that starts takes them up again). */
    all: async () => [...held.values()].map((e) => e.record),
    async save(c) {
      const e = held.get(c.id) ?? hold({ id: c.id, code: c.code, token: c.token, lastActive: c.lastActive });
      e.record = { id: c.id, code: c.code, token: c.token, lastActive: c.lastActive };
      await e.write();
    },
    find: async (id) => held.get(id)?.record ?? null,
    /** The id of the class whose code reads as `code` (classCode.mjs: a code made before its alphabet is found too). */
    idOfCode: async (code) => [...held.values()].find((e) => canonicalCode(e.record.code) === code)?.record.id ?? null,
    async touch(c) {
      const e = held.get(c.id);
      if (!e) return;
      e.record.lastActive = c.lastActive;
      await e.write();
    },
    async remove(c) {
      held.delete(c.id);
      await Promise.all([rm(jsonFile(c.id), { force: true }), rm(docFile(c.id), { force: true })]);
    },
    /** Keep a student's answer (`key`: the student's own, stable over reconnections); resolves to the entry once it is on disk. */
    async answer(id, question, key, nickname, answer, at) {
      const e = held.get(id);
      if (!e) return null;
      const given = e.answers.get(question) ?? new Map();
      e.answers.set(question, given);
      const entry = nextEntry(given.get(key), nickname, answer, at);
      given.set(key, entry);
      await e.write();
      return entry;
    },
    /** Every answer to `question`: `[key, entry]` pairs. */
    answers: async (id, question) => [...(held.get(id)?.answers.get(question) ?? [])],
    async fetchDoc(id) {
      try {
        return new Uint8Array(await readFile(docFile(id)));
      } catch {
        return null;
      }
    },
    async storeDoc(id, state) {
      if (held.has(id)) await writeWhole(docFile(id), state);
    },
    close: async () => {},
  };
}
