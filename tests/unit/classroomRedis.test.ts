/**
 * Two classroom processes behind one Redis (server/sharedClasses.mjs and
 * Hocuspocus's Redis extension), on loopback: a class made on one is joined
 * on the other; the teacher's change reaches a student on the other
 * process; the student's answer reaches the teacher there, the count too;
 * a process that restarts still knows the class, and its teacher reconnects.
 * Redis is Debian's redis-server, started here on a port of its own (CI
 * installs it: .ci/run).
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { spawn, spawnSync, type ChildProcess } from 'node:child_process';
import { createServer } from 'node:net';
import { behind, eventually, joinClass, newClass, until } from './classClient';
// @ts-expect-error (a JavaScript module: the server runs on Node without a build)
import { startClassroom } from '../../server/start.mjs';

type Server = { url: string; stop(): Promise<void> };
const hasRedis = spawnSync('redis-server', ['--version']).status === 0;
const freePort = () =>
  new Promise<number>((done) => {
    const s = createServer().listen(0, '127.0.0.1', () => {
      const p = (s.address() as { port: number }).port;
      s.close(() => done(p));
    });
  });
let redisProcess: ChildProcess | null = null;
let redis: { host: string; port: number };

beforeAll(async () => {
  if (!hasRedis && process.env.CI)
    throw new Error('redis-server is not installed: .ci/run installs it, and CI runs this test');
  if (!hasRedis) return;
  redis = { host: '127.0.0.1', port: await freePort() };
  redisProcess = spawn(
    'redis-server',
    ['--port', String(redis.port), '--bind', '127.0.0.1', '--save', '', '--appendonly', 'no'],
    { stdio: 'ignore' },
  );
  for (
    let i = 0;
    i < 100 &&
    spawnSync('redis-cli', ['-p', String(redis.port), 'ping'])
      .stdout?.toString()
      .trim() !== 'PONG';
    i++
  )
    await new Promise((r) => setTimeout(r, 50));
});
afterAll(() => {
  redisProcess?.kill();
});

const join = (server: Server, id: string, token: string) => joinClass(server.url, id, token);

// Without redis-server the test is skipped on a developer's machine; in CI, which installs it, it runs and fails.
describe.skipIf(!hasRedis && !process.env.CI)('two classroom processes sharing classes through Redis', () => {
  it('a class made on one is followed, answered and counted across both, and survives a restart of one', async () => {
    const a: Server = await startClassroom({ port: 0, quiet: true, redis });
    let b: Server = await startClassroom({ port: 0, quiet: true, redis });
    const c = await newClass(a.url);
    // The other process finds it by its code too.
    expect(await (await fetch(`${b.url}/classroom/code/${c.code}`)).json()).toEqual({ id: c.id });

    const teacher = join(a, c.id, c.teacherToken);
    const student = join(b, c.id, 'student:Ada');
    await Promise.all([teacher.synced, student.synced]);
    expect([teacher.failed(), student.failed()]).toEqual(['', '']);
    // The teacher hears the student on the other process counted.
    expect(
      await until(() => teacher.heard.some((m) => JSON.parse(m).type === 'count' && JSON.parse(m).students === 1)),
    ).toBe(true);
    // The teacher's change reaches the student on the other process.
    teacher.state().set('scene', '{"probe":5}');
    expect(await until(() => student.state().get('scene') === '{"probe":5}')).toBe(true);
    // The student's answer reaches the teacher on the other process, once.
    student.provider.sendStateless(
      JSON.stringify({ type: 'answer', question: 'pixel:1:2', answer: { numbers: [10, 20] } }),
    );
    // (Once the student's marker, sent after it, has reached the teacher, a second copy of the answer would have too.)
    await behind(student, teacher, 'marker');
    expect(
      teacher.heard.map((m) => JSON.parse(m)).filter((m) => m.type === 'answer' && m.question !== 'marker'),
    ).toEqual([
      {
        type: 'answer',
        question: 'pixel:1:2',
        from: expect.any(String),
        nickname: 'Ada',
        answer: { numbers: [10, 20] },
        first: { numbers: [10, 20] },
        tries: 1,
        at: expect.any(Number),
      },
    ]);
    // A made-up token is refused on either process.
    const guess = join(b, c.id, 'teacher');
    await guess.synced;
    expect(guess.failed()).not.toBe('');
    guess.close();

    // Process b restarts (its port changes): the class is still known there, and the student rejoins and catches up.
    student.close();
    await b.stop();
    b = await startClassroom({ port: 0, quiet: true, redis });
    teacher.state().set('scene', '{"probe":6}');
    const again = join(b, c.id, 'student');
    await again.synced;
    expect(again.failed()).toBe('');
    expect(await until(() => again.state().get('scene') === '{"probe":6}')).toBe(true);

    // The teacher ends the class: both processes forget it.
    teacher.provider.sendStateless(JSON.stringify({ type: 'end' }));
    expect(await until(() => teacher.heard.some((m) => JSON.parse(m).type === 'ended'))).toBe(true);
    // The other process forgets it too, as soon as Redis tells it (the test's timeout is the limit).
    while ((await fetch(`${b.url}/classroom/code/${c.code}`)).status !== 404)
      await new Promise((r) => setTimeout(r, 20));
    const late = join(b, c.id, 'student');
    await late.synced;
    expect(late.failed()).not.toBe('');
    for (const x of [teacher, again, late]) x.close();
    await a.stop();
    await b.stop();
  }, 30_000);

  it('both processes restart: the class, its scene and every answer are still in Redis; ended, nothing of it is left there', async () => {
    let a: Server = await startClassroom({ port: 0, quiet: true, redis });
    let b: Server = await startClassroom({ port: 0, quiet: true, redis });
    const c = await newClass(a.url);
    const teacher = join(a, c.id, c.teacherToken);
    const student = join(b, c.id, `student/${'r'.repeat(22)}:Bo`);
    await Promise.all([teacher.synced, student.synced]);
    teacher.state().set('scene', '{"question":{"id":"depth:3:1","revealed":true}}');
    expect(await until(() => student.state().get('scene') !== undefined)).toBe(true);
    student.provider.sendStateless(
      JSON.stringify({ type: 'answer', question: 'depth:3:1', answer: { numbers: [0.5] } }),
    );
    expect(await until(() => student.heard.some((m) => JSON.parse(m).type === 'kept'))).toBe(true);
    teacher.close();
    student.close();
    await a.stop();
    await b.stop();
    a = await startClassroom({ port: 0, quiet: true, redis });
    b = await startClassroom({ port: 0, quiet: true, redis });
    expect(await (await fetch(`${b.url}/classroom/code/${c.code}`)).json()).toEqual({ id: c.id });
    const back = join(b, c.id, c.teacherToken);
    await back.synced;
    expect(back.state().get('scene')).toBe('{"question":{"id":"depth:3:1","revealed":true}}');
    back.provider.sendStateless(JSON.stringify({ type: 'recall', question: 'depth:3:1' }));
    expect(await until(() => back.heard.some((m) => JSON.parse(m).type === 'answers'))).toBe(true);
    expect(JSON.parse(back.heard.find((m) => JSON.parse(m).type === 'answers')!).answers).toEqual([
      {
        from: 'r'.repeat(22),
        nickname: 'Bo',
        answer: { numbers: [0.5] },
        first: { numbers: [0.5] },
        tries: 1,
        at: expect.any(Number),
      },
    ]);
    back.provider.sendStateless(JSON.stringify({ type: 'end' }));
    expect(await until(() => back.heard.some((m) => JSON.parse(m).type === 'ended'))).toBe(true);
    // Nothing of the class is left in Redis once its end has been written there (the test's timeout is the limit).
    const left = () =>
      spawnSync('redis-cli', ['-p', String(redis.port), '--scan', '--pattern', `pipeline:*${c.id}*`])
        .stdout.toString()
        .trim();
    await eventually(() => left() === '');
    expect(left()).toBe('');
    back.close();
    await a.stop();
    await b.stop();
  }, 30_000);
});
