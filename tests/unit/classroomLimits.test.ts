/**
 * What the classroom server holds is bounded, and what it serves is
 * contained (server/start.mjs, server/classroom.mjs; docs/classroom.md):
 * class creation per client address (429 with Retry-After), live classes
 * (503), connections per class, WebSocket frames a second, new connections
 * a minute per address (Hocuspocus's throttle); only files under dist/,
 * checked with encoded separators; unknown methods 405; every response with
 * the app's security headers; one log line per refusal, without a name.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { request } from 'node:http';
import { mkdirSync, rmSync } from 'node:fs';
import WebSocket from 'ws';
import * as decoding from 'lib0/decoding';
import * as encoding from 'lib0/encoding';
import { frame, joinClass, newClass, until } from './classClient';
import { SENTINEL, freshDir, siteDir } from './classroomProcess';
// @ts-expect-error (a JavaScript module: the server runs on Node without a build)
import { startClassroom } from '../../server/start.mjs';
// @ts-expect-error (as above)
import { CSP } from '../../server/headers.mjs';

type Server = { url: string; stop(): Promise<void>; classroom: { classes: Map<string, unknown> } };
const logged: string[] = [];
let server: Server;
beforeAll(async () => {
  server = await startClassroom({
    port: 0,
    quiet: true,
    root: siteDir(),
    dir: freshDir(),
    limits: { classesPerMinute: 3, classes: 5, connectionsPerClass: 3, framesPerSecond: 20, connectsPerMinute: 40 },
    log: (m: string) => logged.push(m),
  });
});
afterAll(() => server.stop());

/** A request with the path sent as it is written (fetch would normalise `..` and `%2e`). */
const get = (path: string, method = 'GET') =>
  new Promise<{ status: number; headers: Record<string, string | string[] | undefined>; body: string }>(
    (done, fail) => {
      const { port } = new URL(server.url);
      const r = request({ host: '127.0.0.1', port, path, method }, (res) => {
        let body = '';
        res.on('data', (d) => (body += d));
        res.on('end', () => done({ status: res.statusCode!, headers: res.headers, body }));
      });
      r.on('error', fail);
      r.end();
    },
  );

describe('the classroom server is bounded', () => {
  it('a client address makes at most classesPerMinute classes a minute (429, Retry-After), and a process holds at most `classes` (503); each refusal logged in a line', async () => {
    const made = [];
    for (let i = 0; i < 3; i++) made.push(await fetch(`${server.url}/classroom/new`, { method: 'POST' }));
    expect(made.map((r) => r.status)).toEqual([200, 200, 200]);
    const refused = await fetch(`${server.url}/classroom/new`, { method: 'POST' });
    expect(refused.status).toBe(429);
    expect(Number(refused.headers.get('retry-after'))).toBeGreaterThanOrEqual(1);
    expect(Number(refused.headers.get('retry-after'))).toBeLessThanOrEqual(60);
    expect(await refused.text()).toMatch(/made 3 classes in the last minute/);
    expect(logged.at(-1)).toMatch(/^classroom: refused "POST" "\/classroom\/new": 429 /);
    // The cap on live classes, reached by classes made here without the address's count.
    const room = (server as unknown as { classroom: { create(): Promise<unknown> } }).classroom;
    while (server.classroom.classes.size < 5) await room.create();
    const other = await startClassroom({ port: 0, quiet: true, dir: freshDir(), limits: { classes: 1 } });
    expect((await fetch(`${other.url}/classroom/new`, { method: 'POST' })).status).toBe(200);
    const full = await fetch(`${other.url}/classroom/new`, { method: 'POST' });
    expect(full.status).toBe(503);
    expect(await full.text()).toMatch(/holds 1 classes, as many as it may/);
    await other.stop();
  });

  it('a class takes at most connectionsPerClass connections; one past it is refused, and the class goes on', async () => {
    const other = await startClassroom({ port: 0, quiet: true, dir: freshDir(), limits: { connectionsPerClass: 3 } });
    const c = await newClass(other.url);
    const teacher = joinClass(other.url, c.id, c.teacherToken);
    const a = joinClass(other.url, c.id, 'student');
    const b = joinClass(other.url, c.id, 'student');
    await Promise.all([teacher.synced, a.synced, b.synced]);
    expect([teacher.failed(), a.failed(), b.failed()]).toEqual(['', '', '']);
    const late = joinClass(other.url, c.id, 'student');
    await late.synced;
    expect(late.failed()).not.toBe('');
    teacher.state().set('scene', 'still on');
    expect(await until(() => a.state().get('scene') === 'still on')).toBe(true);
    for (const x of [teacher, a, b, late]) x.close();
    await other.stop();
  });

  it('a connection that sends more than framesPerSecond frames a second (past a burst of twice as many), or frames before it is let in, is closed with 1008', async () => {
    // (A class the first test made: this address may make no more this minute.)
    const id = [...server.classroom.classes.keys()][0]!;
    /**
     * A socket let into class `id` as a student, then Yjs's sync step 1
     * (harmless: it asks for the document, and each is answered with a sync
     * step 2) `n` times at once. Returns how the connection closed, or 'open'
     * once all n answers came (every frame was taken, and the connection
     * stands), whichever comes first: no timer.
     */
    const flood = async (n: number, authenticate: boolean | 'eager') => {
      const ws = new WebSocket(`${server.url.replace('http', 'ws')}/classroom/ws`);
      await new Promise((r) => ws.on('open', r));
      const closed = new Promise<[number, string]>((r) => ws.on('close', (code, why) => r([code, why.toString()])));
      const answered = new Promise<Buffer>((r) => ws.once('message', r));
      if (authenticate)
        ws.send(
          frame(`class/${id}`, 2, (e) => {
            encoding.writeVarUint(e, 0);
            return encoding.writeVarString(e, 'student');
          }),
        );
      if (authenticate === true) {
        // (Let in once the server says so: its answer to the authentication is the first frame it sends.)
        const d = decoding.createDecoder(new Uint8Array(await answered));
        decoding.readVarString(d);
        // (Auth, "authenticated": the student is in.)
        expect([decoding.readVarUint(d), decoding.readVarUint(d)]).toEqual([2, 2]);
      }
      let steps2 = 0;
      const allTaken = new Promise<'open'>((r) =>
        ws.on('message', (data: Buffer) => {
          const d = decoding.createDecoder(new Uint8Array(data));
          decoding.readVarString(d);
          if (decoding.readVarUint(d) === 0 && decoding.readVarUint(d) === 1 && ++steps2 === n) r('open');
        }),
      );
      for (let i = 0; i < n && ws.readyState === ws.OPEN; i++)
        ws.send(
          frame(`class/${id}`, 0, (e) => {
            encoding.writeVarUint(e, 0);
            return encoding.writeVarUint8Array(e, new Uint8Array([0]));
          }),
        );
      const result = await Promise.race([closed, allTaken]);
      ws.terminate();
      return result;
    };
    expect(await flood(100, true)).toEqual([1008, 'too many messages']);
    // Within the rate, let in: open. Not let in, past the frames Hocuspocus would hold: closed.
    expect(await flood(20, true)).toBe('open');
    // Frames right behind the authentication, before the class's document is open: Hocuspocus holds them, then
    // emits them on the socket again. Counted twice, 30 would be 61 frames, past the burst of 40; they are 31.
    expect(await flood(30, 'eager')).toBe('open');
    const other = await startClassroom({ port: 0, quiet: true, dir: freshDir(), limits: { framesPerSecond: 1000 } });
    const ws = new WebSocket(`${other.url.replace('http', 'ws')}/classroom/ws`);
    await new Promise((r) => ws.on('open', r));
    const closed = new Promise<[number, string]>((r) => ws.on('close', (code, why) => r([code, why.toString()])));
    for (let i = 0; i < 60; i++) ws.send(frame('class/nothing', 0, (e) => encoding.writeVarUint(e, 0)));
    expect(await closed).toEqual([1008, 'too many messages before it was let in']);
    await other.stop();
  });

  it('one address opens at most connectsPerMinute connections a minute (Hocuspocus’s throttle); past it, a class cannot be joined from there', async () => {
    const other = await startClassroom({ port: 0, quiet: true, dir: freshDir(), limits: { connectsPerMinute: 2 } });
    const c = await newClass(other.url);
    const joined = [];
    for (let i = 0; i < 4; i++) {
      const s = joinClass(other.url, c.id, 'student');
      // (Synced, or refused: either settles it.)
      await s.synced;
      joined.push(s);
    }
    expect(joined.map((s) => [s.provider.isSynced, s.failed() !== ''])).toEqual([
      [true, false],
      [true, false],
      [false, true],
      [false, true],
    ]);
    for (const s of joined) s.close();
    await other.stop();
  });
});

describe('a client cannot say where it is', () => {
  it.each([
    ['without a proxy', false],
    ['behind a proxy (TRUST_PROXY)', true],
  ])(
    '%s, X-Forwarded-For and X-Real-IP made up by a client neither get it past the throttle nor bar the address they name',
    async (_what, trustProxy) => {
      const other = await startClassroom({
        port: 0,
        quiet: true,
        dir: freshDir(),
        trustProxy,
        limits: { connectsPerMinute: 2 },
      });
      const c = await newClass(other.url);
      const victim = '198.51.100.8';
      const join = async (headers: Record<string, string>) => {
        const s = joinClass(other.url, c.id, 'student', headers);
        await s.synced;
        s.close();
        return s.provider.isSynced;
      };
      // Four connections from one place, each naming another address (and the last two, a victim's); behind a proxy,
      // the proxy's own entry is the last of X-Forwarded-For.
      const spoofed = [];
      for (let i = 0; i < 4; i++)
        spoofed.push(
          await join({
            'x-real-ip': i < 2 ? `203.0.113.${i}` : victim,
            'x-forwarded-for': trustProxy ? `${victim}, 198.51.100.7` : victim,
          }),
        );
      expect(spoofed).toEqual([true, true, false, false]);
      // The victim, behind the proxy, still gets in: its address is the proxy's to say.
      if (trustProxy) expect(await join({ 'x-forwarded-for': victim })).toBe(true);
      await other.stop();
    },
  );
});

describe('the classroom server serves dist/ and nothing else', () => {
  it.each([
    ['/..%2Fdist-single/index.html', 404],
    ['/..%2f..%2fpackage.json', 404],
    ['/%2e%2e/package.json', 404],
    ['/%2e%2e%2fpackage.json', 404],
    ['/..%5c..%5cpackage.json', 404],
    ['/assets/..%2F..%2Fserver%2Fstart.mjs', 404],
    ['/assets/app.js', 200],
    ['//etc/passwd', 404],
    ['/%00', 400],
    ['/%ZZ', 400],
    ['/index.html%00.png', 400],
  ])('%s is answered %i, and the process goes on', async (path, status) => {
    const r = await get(path);
    expect(r.status).toBe(status);
    // (Each path that climbs out would reach a file beside the site, which says so: tests/unit/classroomProcess.ts.)
    if (status !== 200) expect(r.body).not.toMatch(new RegExp(`${SENTINEL}|root:`));
    expect((await get('/classroom/health')).status).toBe(200);
  });

  it('a file of dist/ is served with the app’s security headers; a method the server does not take is 405 with Allow', async () => {
    const page = await get('/');
    expect(page.status).toBe(200);
    expect(page.body).toContain('<meta name="pipeline-classroom"');
    expect(page.headers['content-security-policy']).toBe(CSP);
    expect(page.headers['x-content-type-options']).toBe('nosniff');
    expect(page.headers['referrer-policy']).toBe('no-referrer');
    for (const method of ['PUT', 'DELETE', 'PATCH', 'OPTIONS', 'PROPFIND']) {
      const r = await get('/index.html', method);
      expect([method, r.status, r.headers.allow]).toEqual([method, 405, 'GET, HEAD']);
    }
    const wrong = await get('/classroom/new', 'GET');
    expect([wrong.status, wrong.headers.allow]).toEqual([405, 'POST']);
    expect((await get('/', 'HEAD')).status).toBe(200);
  });

  it('every kind of response carries the security headers: a page, a JSON reply, a refusal', async () => {
    // (A class made past the limits, which the tests above used up: its code is looked up below.)
    const { code } = await (server.classroom as unknown as { create(): Promise<{ code: string }> }).create();
    // (And one made: from a server of its own, whose limits are untouched.)
    const fresh = await startClassroom({ port: 0, quiet: true, dir: freshDir() });
    const made = await fetch(`${fresh.url}/classroom/new`, { method: 'POST' });
    await fresh.stop();
    const kinds = {
      page: await get('/'),
      'made class': { status: made.status, headers: Object.fromEntries(made.headers) },
      'refused class': await get('/classroom/new', 'POST'),
      code: await get(`/classroom/code/${code}`),
      'no code': await get('/classroom/code/ZZ'),
      health: await get('/classroom/health'),
      addresses: await get('/classroom/addresses'),
      'not found': await get('/no/such/file'),
      'wrong method': await get('/index.html', 'PUT'),
      'a folder without a page': await get('/assets'),
    };
    const seen = Object.entries(kinds).map(([kind, r]) => [
      kind,
      r.status,
      r.headers['content-security-policy'] === CSP,
      r.headers['x-content-type-options'],
      r.headers['referrer-policy'],
    ]);
    expect(seen).toEqual(Object.entries(kinds).map(([kind, r]) => [kind, r.status, true, 'nosniff', 'no-referrer']));
    expect(seen.map(([, status]) => status)).toEqual([200, 200, 503, 200, 400, 200, 200, 404, 405, 404]); // (503: the server is full)
    expect(made.headers.get('content-type')).toMatch(/^application\/json/);
  });

  it('a refusal is logged in one line that names no student', async () => {
    logged.length = 0;
    await get('/no/such/file');
    const s = joinClass(server.url, 'A'.repeat(22), 'student:Zelda');
    await s.synced;
    s.close();
    expect(logged.some((m) => /^classroom: refused "GET" "\/no\/such\/file": 404 not found$/.test(m))).toBe(true);
    expect(logged.join('\n')).not.toContain('Zelda');
  });
});

describe('the limits docs/classroom.md promises, each met', () => {
  /** A raw WebSocket to the server, open, with what closed it (code and reason) once it closes. */
  const socket = async (url: string) => {
    const ws = new WebSocket(`${url.replace('http', 'ws')}/classroom/ws`);
    const closed = new Promise<[number, string]>((r) => ws.on('close', (code, why) => r([code, why.toString()])));
    await new Promise((r, fail) => {
      ws.once('open', r);
      ws.once('error', fail);
    });
    return { ws, closed };
  };

  it('past `sockets` WebSocket connections, the upgrade is answered 503 with Retry-After', async () => {
    const other = await startClassroom({ port: 0, quiet: true, dir: freshDir(), limits: { sockets: 2 } });
    const open = [await socket(other.url), await socket(other.url)];
    const refused = await new Promise<{ status: number; retry: string | undefined }>((done) => {
      const ws = new WebSocket(`${other.url.replace('http', 'ws')}/classroom/ws`);
      ws.on('unexpected-response', (_req, res) => done({ status: res.statusCode!, retry: res.headers['retry-after'] }));
      ws.on('error', () => {});
    });
    expect(refused).toEqual({ status: 503, retry: '10' });
    for (const s of open) s.ws.terminate();
    await other.stop();
  });

  it('a connection that sends more than bytesPerSecond bytes a second (past a burst of twice as many) is closed, 1008', async () => {
    const other = await startClassroom({ port: 0, quiet: true, dir: freshDir(), limits: { bytesPerSecond: 1000 } });
    const { ws, closed } = await socket(other.url);
    // Three frames of 1,500 bytes: 4,500 bytes at once, past the burst of 2,000.
    for (let i = 0; i < 3; i++)
      ws.send(frame('class/nothing', 0, (e) => encoding.writeVarUint8Array(e, new Uint8Array(1500))));
    expect(await closed).toEqual([1008, 'too many bytes']);
    await other.stop();
  });

  it('a connection that asks for a fifth document is closed, 1008', async () => {
    const other = await startClassroom({ port: 0, quiet: true, dir: freshDir() });
    const { ws, closed } = await socket(other.url);
    for (let i = 0; i < 5; i++) ws.send(frame(`class/${String(i).repeat(22)}`, 0, (e) => encoding.writeVarUint(e, 0)));
    expect(await closed).toEqual([1008, 'too many documents']);
    await other.stop();
  });

  it('a nickname is up to 32 letters, digits, spaces and . _ -: any other is refused, and the student is not let in', async () => {
    const other = await startClassroom({ port: 0, quiet: true, dir: freshDir(), log: () => {} });
    const c = await newClass(other.url);
    const tries: [string, boolean][] = [
      ['student:Ada Lovelace', true],
      ['student:Grace_H.-2', true],
      ['student:Ömer', true],
      [`student:${'a'.repeat(32)}`, true],
      [`student:${'a'.repeat(33)}`, false],
      ['student:<b>Eve</b>', false],
      ['student:Eve;drop', false],
    ];
    for (const [token, ok] of tries) {
      const s = joinClass(other.url, c.id, token);
      await s.synced;
      expect([token, s.failed() === '']).toEqual([token, ok]);
      s.close();
    }
    await other.stop();
  });

  it('an answer the class store cannot keep is told to the student as lost, and reaches no teacher', async () => {
    const dir = freshDir();
    const other = await startClassroom({ port: 0, quiet: true, dir, log: () => {} });
    const c = await newClass(other.url);
    const teacher = joinClass(other.url, c.id, c.teacherToken);
    const student = joinClass(other.url, c.id, 'student:Ada');
    await Promise.all([teacher.synced, student.synced]);
    // The store's folder is gone: the answer's write fails.
    rmSync(dir, { recursive: true, force: true });
    student.provider.sendStateless(
      JSON.stringify({ type: 'answer', question: 'pixel:1:2', answer: { numbers: [1, 2] } }),
    );
    expect(await until(() => student.heard.length > 0)).toBe(true);
    expect(student.heard).toEqual([JSON.stringify({ type: 'lost', question: 'pixel:1:2' })]);
    expect(teacher.heard.filter((m) => JSON.parse(m).type === 'answer')).toEqual([]);
    // (The folder back, so that the class's document is kept as the connections close.)
    mkdirSync(dir);
    teacher.close();
    student.close();
    await other.stop();
  });
});
