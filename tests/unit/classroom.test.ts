/**
 * The live classroom's server (server/classroom.mjs, server/start.mjs), with
 * real Hocuspocus clients over WebSockets on loopback: a class is made over
 * HTTP and found by its short code; the teacher's changes reach a student;
 * a student cannot change the class, cannot join with a made-up token, and
 * its answers reach the teacher alone; hostile messages (malformed, the
 * wrong shape, oversize, a flood) are dropped and logged, never passed on.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { readdirSync } from 'node:fs';
import WebSocket from 'ws';
import * as encoding from 'lib0/encoding';
import { behind, eventually, joinClass, newClass as newClassAt, until } from './classClient';
import { freshDir, siteDir } from './classroomProcess';
// @ts-expect-error (a JavaScript module: the server runs on Node without a build)
import { startClassroom } from '../../server/start.mjs';
// @ts-expect-error (as above)
import { IDLE_MS, MAX_MESSAGE, RATE, createClassroom } from '../../server/classroom.mjs';

let server: { url: string; stop(): Promise<void>; classroom: { classes: Map<string, unknown> } };
const logged: string[] = [];
const warn = console.warn;
beforeAll(async () => {
  console.warn = (m: string) => logged.push(m);
  server = await startClassroom({
    port: 0,
    quiet: true,
    root: siteDir(),
    dir: freshDir(),
    limits: { classesPerMinute: 1000 },
  });
});
afterAll(async () => {
  console.warn = warn;
  await server.stop();
});

const newClass = () => newClassAt(server.url);

const join = (id: string, token: string) => joinClass(server.url, id, token);

describe('the classroom server', () => {
  it('makes a class with a 128-bit id, a 6-letter code that finds it, and a teacher token', async () => {
    const c = await newClass();
    expect(c.id).toMatch(/^[\w-]{22}$/);
    expect(c.code).toMatch(/^[0-9A-HJKMNP-TV-Z]{6}$/); // (Crockford’s base 32: server/classCode.mjs)
    expect(Buffer.from(c.teacherToken, 'base64url').length).toBe(32);
    expect(await (await fetch(`${server.url}/classroom/code/${c.code}`)).json()).toEqual({ id: c.id });
    expect((await fetch(`${server.url}/classroom/code/AAAAAA`)).status).toBe(404);
  });

  it('the teacher’s change reaches a student; a student’s own change reaches no one', async () => {
    const c = await newClass();
    const teacher = join(c.id, c.teacherToken);
    const student = join(c.id, 'student:Ada');
    await Promise.all([teacher.synced, student.synced]);
    expect(teacher.failed()).toBe('');
    expect(student.failed()).toBe('');
    teacher.state().set('scene', '{"probe":3}');
    expect(await until(() => student.state().get('scene') === '{"probe":3}')).toBe(true);
    const late = join(c.id, 'student');
    await late.synced;
    const seen: unknown[] = [];
    late.state().observe(() => seen.push(late.state().get('scene')));
    student.state().set('scene', '{"probe":99}');
    // Once the teacher hears the student's marker, the server has handled the change sent before it: it reached no one.
    await behind(student, teacher, 'marker');
    expect(teacher.state().get('scene')).toBe('{"probe":3}');
    // The teacher's next change reaches the late student, after anything the server relayed before it: nothing else came.
    teacher.state().set('scene', 'after');
    await eventually(() => late.state().get('scene') === 'after');
    expect(seen).toEqual(['after']);
    for (const x of [teacher, student, late]) x.close();
  });

  it('refuses a made-up token, and a class that does not exist', async () => {
    const c = await newClass();
    const guess = join(c.id, 'teacher');
    await guess.synced;
    expect(guess.failed()).not.toBe('');
    const none = join('A'.repeat(22), 'student');
    await none.synced;
    expect(none.failed()).not.toBe('');
    guess.close();
    none.close();
  });

  it('a student’s answer reaches the teacher, not the other students; hostile messages are dropped and logged', async () => {
    const c = await newClass();
    const teacher = join(c.id, c.teacherToken);
    const a = join(c.id, 'student:Ada');
    const b = join(c.id, 'student:Bo');
    await Promise.all([teacher.synced, a.synced, b.synced]);
    // (The teacher also hears how many students are connected: 2 now.)
    expect(
      await until(() => teacher.heard.some((m) => JSON.parse(m).type === 'count' && JSON.parse(m).students === 2)),
    ).toBe(true);
    const answers = () => teacher.heard.filter((m) => JSON.parse(m).type === 'answer');
    a.provider.sendStateless(JSON.stringify({ type: 'answer', question: 'q1', answer: { numbers: [1, 2] } }));
    expect(await until(() => answers().length === 1)).toBe(true);
    expect(JSON.parse(answers()[0]!)).toMatchObject({
      type: 'answer',
      question: 'q1',
      nickname: 'Ada',
      answer: { numbers: [1, 2] },
      first: { numbers: [1, 2] },
      tries: 1,
    });
    logged.length = 0;
    a.provider.sendStateless('not json');
    a.provider.sendStateless(JSON.stringify({ type: 'answer', question: 'q1', answer: { numbers: ['1'] } }));
    a.provider.sendStateless(JSON.stringify({ type: 'end' })); // a student may not end the class
    expect(await until(() => logged.length >= 3)).toBe(true);
    expect(logged.join('\n')).toMatch(/not JSON[\s\S]*not an answer[\s\S]*not an answer/);
    // A flood: beyond the burst, dropped.
    logged.length = 0;
    for (let k = 0; k < 4 * RATE; k++)
      b.provider.sendStateless(JSON.stringify({ type: 'answer', question: `q${k}`, answer: { kept: true } }));
    // Every message of the flood is handled one way or the other: kept (the sender is told) or dropped (logged).
    const keptForB = () => b.heard.filter((m) => JSON.parse(m).type === 'kept').length;
    const dropped = () => logged.filter((m) => m.includes('too many')).length;
    await eventually(() => keptForB() + dropped() === 4 * RATE);
    await eventually(() => answers().length === 1 + keptForB());
    expect(dropped()).toBeGreaterThan(0);
    expect(keptForB()).toBeLessThanOrEqual(2 * RATE + 1);
    // A student hears nothing of the others (no answers, no count): only that its own answers are kept.
    expect(a.heard).toEqual([JSON.stringify({ type: 'kept', question: 'q1' })]);
    expect(b.heard.every((m) => JSON.parse(m).type === 'kept')).toBe(true);
    expect(server.classroom.classes.has(c.id)).toBe(true);
    for (const x of [teacher, a, b]) x.close();
  });

  it('an oversize frame closes the connection that sent it; the class goes on', async () => {
    const c = await newClass();
    const teacher = join(c.id, c.teacherToken);
    const student = join(c.id, 'student:Ada');
    await Promise.all([teacher.synced, student.synced]);
    const raw = new WebSocket(`${server.url.replace('http', 'ws')}/classroom/ws`);
    await new Promise((r) => raw.on('open', r));
    const closed = new Promise<number>((r) => raw.on('close', (code) => r(code)));
    raw.send(Buffer.alloc(MAX_MESSAGE + 1));
    expect(await closed).toBe(1009); // "message too big"
    // The class goes on: the teacher's change after it reaches the student, through the server.
    teacher.state().set('scene', 'still here');
    expect(await until(() => student.state().get('scene') === 'still here')).toBe(true);
    teacher.close();
    student.close();
  });

  it('the teacher ends the class: it is gone', async () => {
    const c = await newClass();
    const teacher = join(c.id, c.teacherToken);
    await teacher.synced;
    teacher.provider.sendStateless(JSON.stringify({ type: 'end' }));
    expect(await until(() => !server.classroom.classes.has(c.id))).toBe(true);
    expect((await fetch(`${server.url}/classroom/code/${c.code}`)).status).toBe(404);
    teacher.close();
  });
});

describe('a class’s life', () => {
  it('ends after four hours without anything from its teacher or students, and not before; then what it kept is deleted', async () => {
    let t = 0;
    const dir = freshDir();
    const room = await createClassroom({ now: () => t, dir });
    const c = await room.create();
    expect(readdirSync(dir)).toEqual([`${c.id}.json`]);
    t = IDLE_MS - 1;
    await room.sweep();
    expect(room.classes.has(c.id)).toBe(true);
    t = IDLE_MS + 1;
    await room.sweep();
    expect(room.classes.has(c.id)).toBe(false);
    expect(readdirSync(dir)).toEqual([]);
  });
});

describe('what a student may not send', () => {
  /** A Hocuspocus message for document `class/<id>`: its type and body written as the protocol does. */
  const message = (type: number, body: (e: encoding.Encoder) => void) => {
    const e = encoding.createEncoder();
    encoding.writeVarString(e, 'class/x');
    encoding.writeVarUint(e, type);
    body(e);
    return encoding.toUint8Array(e);
  };
  const awareness = (state: string) =>
    message(1, (e) => {
      const a = encoding.createEncoder();
      encoding.writeVarUint(a, 1);
      encoding.writeVarUint(a, 123);
      encoding.writeVarUint(a, 1);
      encoding.writeVarString(a, state);
      encoding.writeVarUint8Array(e, encoding.toUint8Array(a));
    });
  it('a broadcast to every connection or an awareness state with something in it closes the connection; its own empty awareness does not', async () => {
    const said: string[] = [];
    const room = await createClassroom({ log: (m: string) => said.push(m), dir: freshDir() });
    const student = { role: 'student', classId: (await room.create()).id };
    const check = (update: Uint8Array, context = student) => room.hooks.beforeHandleMessage({ context, update });
    await expect(check(message(6, (e) => encoding.writeVarString(e, 'to everyone')))).rejects.toThrow('a broadcast');
    await expect(check(awareness('{"name":"Eve"}'))).rejects.toThrow('an awareness state');
    await expect(check(awareness('{}'))).resolves.toBeUndefined();
    await expect(check(awareness('null'))).resolves.toBeUndefined();
    await expect(check(message(5, (e) => encoding.writeVarString(e, '{}')))).resolves.toBeUndefined();
    await expect(check(Uint8Array.from([1, 2]))).rejects.toThrow('does not read');
    // The teacher may.
    await expect(
      check(
        message(6, (e) => encoding.writeVarString(e, 'to everyone')),
        { role: 'teacher', classId: student.classId },
      ),
    ).resolves.toBeUndefined();
    expect(said).toHaveLength(3);
  });

  it('a real student client, whose awareness is empty, stays connected and follows', async () => {
    const c = await newClass();
    const teacher = join(c.id, c.teacherToken);
    const s = join(c.id, 'student');
    await Promise.all([teacher.synced, s.synced]);
    // (Its awareness went first: once its marker is heard, the server has taken that without closing the connection.)
    await behind(s, teacher, 'marker');
    teacher.state().set('scene', 'after');
    expect(await until(() => s.state().get('scene') === 'after')).toBe(true);
    teacher.close();
    s.close();
  });
});
