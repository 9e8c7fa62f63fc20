/**
 * No input ends the classroom server: a real server process (`node
 * server/start.mjs`) takes 5,000 hostile inputs made by fast-check, then
 * the same process still serves the page, makes a class, and lets a student
 * join and follow the teacher.
 *
 * - HTTP, over raw TCP: random methods, paths of random bytes and escapes
 *   (broken percent-encoding, encoded separators, NUL), up to 120 headers of
 *   up to 40 kB, and bodies that never end (a length never reached, chunks
 *   never closed). Every answer is a status line or a closed connection.
 * - WebSocket, on /classroom/ws: frames of random bytes and text, and
 *   well-formed Hocuspocus frames (a document's name, a message type, an
 *   authentication as a student, the teacher or anyone) with random payloads.
 *   What the server did with each, by kind, is counted: each kind must be
 *   answered or refused as it should be, not merely survived.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { connect } from 'node:net';
import WebSocket from 'ws';
import * as encoding from 'lib0/encoding';
import { frame, joinClass, newClass, until } from './classClient';
import { freshDir, siteDir, startProcess, type ServerProcess } from './classroomProcess';

let server: ServerProcess;
beforeAll(async () => {
  // (The throttles are opened wide here: this test is one client sending thousands of inputs; classroomLimits.test.ts tests them.)
  server = await startProcess({
    CLASSROOM_ROOT: siteDir(),
    CLASSROOM_DATA: freshDir(),
    CLASSROOM_CLASSES_PER_MINUTE: '100000',
    CLASSROOM_CONNECTS_PER_MINUTE: '100000',
    CLASSROOM_MAX_CLASSES: '100000',
  });
});
afterAll(() => server.stop());

/** Send `bytes` on a fresh TCP connection; resolves to the answer's status line, 'closed' (closed without one) or 'silent' (nothing within `ms`). */
function raw(bytes: Buffer, ms = 5000): Promise<string> {
  return new Promise((done) => {
    const s = connect(server.port, '127.0.0.1');
    let got = '';
    const finish = (what: string) => {
      clearTimeout(timer);
      s.destroy();
      done(what);
    };
    const timer = setTimeout(() => finish(got ? got.split('\r\n')[0]! : 'silent'), ms);
    s.on('error', () => finish(got ? got.split('\r\n')[0]! : 'closed'));
    s.on('data', (d) => {
      got += d.toString('latin1');
      if (got.includes('\r\n')) finish(got.split('\r\n')[0]!);
    });
    s.on('end', () => finish(got ? got.split('\r\n')[0]! : 'closed'));
    s.write(bytes, () => {});
  });
}

const pathPiece = fc.oneof(
  {
    weight: 12,
    arbitrary: fc.constantFrom(
      '/',
      '.',
      '..',
      '%',
      '%2F',
      '%2f',
      '%5C',
      '%2e%2e',
      '%00',
      '%ZZ',
      '%E0%A4%A',
      '%C0%AF',
      '?',
      '#',
      '\\',
      '~',
      ' ',
      'classroom',
      'code',
      'new',
      'ws',
      'health',
      'index.html',
      'assets',
      'dist-single',
      'package.json',
      'etc',
      'passwd',
    ),
  },
  { weight: 1, arbitrary: fc.integer({ min: 0, max: 255 }).map((b) => String.fromCharCode(b)) },
  { weight: 1, arbitrary: fc.string({ unit: 'binary', maxLength: 3 }) },
);
const path = fc.array(pathPiece, { maxLength: 16 }).map((p) => `/${p.join('')}`);
const method = fc.oneof(
  { weight: 3, arbitrary: fc.constantFrom('GET', 'HEAD', 'POST') },
  fc.constantFrom('GET', 'HEAD', 'POST', 'PUT', 'DELETE', 'OPTIONS', 'PATCH', 'TRACE', 'CONNECT', 'PROPFIND'),
  fc.stringMatching(/^[A-Z]{1,12}$/),
  fc.string({ maxLength: 6 }),
);
const header = fc.tuple(
  fc.oneof(
    { weight: 6, arbitrary: fc.stringMatching(/^[a-z][a-z-]{0,19}$/) },
    {
      weight: 2,
      arbitrary: fc.constantFrom(
        'content-length',
        'transfer-encoding',
        'host',
        'connection',
        'upgrade',
        'x-forwarded-for',
        'accept',
      ),
    },
    { weight: 1, arbitrary: fc.string({ maxLength: 6 }) },
  ),
  fc.oneof(
    { weight: 8, arbitrary: fc.string({ maxLength: 40 }) },
    { weight: 1, arbitrary: fc.nat({ max: 40_000 }).map((n) => 'v'.repeat(n)) },
  ),
);
/** A body: none, a part of one whose length is never reached, chunks never closed, or a length that lies. */
const body = fc.oneof(
  fc.constant({ headers: [] as string[], bytes: '' }),
  fc
    .tuple(fc.nat({ max: 1e9 }), fc.string({ maxLength: 200 }))
    .map(([n, part]) => ({ headers: [`Content-Length: ${n + part.length + 1}`], bytes: part })),
  fc
    .string({ maxLength: 200 })
    .map((part) => ({ headers: ['Transfer-Encoding: chunked'], bytes: `${part.length.toString(16)}\r\n${part}\r\n` })),
  fc
    .constantFrom('-1', 'abc', '1e3', '99999999999999999999')
    .map((n) => ({ headers: [`Content-Length: ${n}`], bytes: 'x' })),
);
const request = fc.record({
  method,
  path,
  headers: fc.oneof(
    { weight: 4, arbitrary: fc.array(header, { maxLength: 6 }) },
    { weight: 1, arbitrary: fc.array(header, { maxLength: 120 }) },
  ),
  body: fc.oneof({ weight: 3, arbitrary: fc.constant({ headers: [] as string[], bytes: '' }) }, body),
});

describe('the classroom server under hostile input', () => {
  it('takes 5,000 random HTTP requests and WebSocket frames without ending, then serves, makes a class and lets a student follow', async () => {
    const seen = new Map<string, number>();
    let sent = 0;
    await fc.assert(
      fc.asyncProperty(request, async (r) => {
        const head = `${r.method} ${r.path} HTTP/1.1\r\nHost: 127.0.0.1\r\n${[...r.headers.map(([k, v]) => `${k}: ${v}`), ...r.body.headers].join('\r\n')}\r\n\r\n`;
        const answer = await raw(Buffer.concat([Buffer.from(head, 'latin1'), Buffer.from(r.body.bytes, 'utf8')]));
        sent++;
        const status = /^HTTP\/1\.1 (\d{3})/.exec(answer)?.[1] ?? answer;
        seen.set(status, (seen.get(status) ?? 0) + 1);
        // An answer, or a connection closed: never a request left hanging, never a 500.
        expect(status).toMatch(/^(200|301|400|404|405|413|429|431|503|closed)$/);
        expect(server.child.exitCode).toBeNull();
      }),
      { numRuns: 3000, seed: 20261221 },
    );

    const c = await newClass(server.url);
    const doc = `class/${c.id}`;
    const payload = fc.uint8Array({ maxLength: 300 });
    type Kind = 'bytes' | 'text' | 'authentication' | 'typed' | 'stateless';
    const wsFrame = fc.oneof(
      payload.map((b) => ({ kind: 'bytes' as Kind, data: b as Uint8Array | string })),
      fc.string({ maxLength: 200 }).map((t) => ({ kind: 'text' as Kind, data: t as Uint8Array | string })),
      // Well-formed frames: an authentication with some token, then messages of every type with random bodies.
      fc
        .tuple(
          fc.oneof(fc.constant(doc), fc.string({ maxLength: 30 })),
          fc.oneof(
            fc.constantFrom('student', 'student:Eve', `student/${'k'.repeat(22)}`, c.teacherToken),
            fc.string({ maxLength: 40 }),
          ),
        )
        .map(([name, token]) => ({
          kind: (name === doc && ['student', 'student:Eve', `student/${'k'.repeat(22)}`, c.teacherToken].includes(token)
            ? 'authentication'
            : 'typed') as Kind,
          data: frame(name, 2, (e) => {
            encoding.writeVarUint(e, 0);
            return encoding.writeVarString(e, token);
          }) as Uint8Array | string,
        })),
      fc
        .tuple(
          fc.oneof(fc.constant(doc), fc.string({ maxLength: 30 })),
          fc.nat({ max: 12 }),
          fc.nat({ max: 4 }),
          payload,
        )
        .map(([name, type, sub, bytes]) => ({
          kind: 'typed' as Kind,
          data: frame(name, type, (e) => {
            encoding.writeVarUint(e, sub);
            return encoding.writeVarUint8Array(e, bytes);
          }) as Uint8Array | string,
        })),
      fc.tuple(fc.string({ maxLength: 300 })).map(([text]) => ({
        kind: 'stateless' as Kind,
        data: frame(doc, 5, (e) => encoding.writeVarString(e, text)) as Uint8Array | string,
      })),
    );
    let frames = 0;
    let connections = 0;
    /** What the server did with each connection, by the kind of its first frame: how many answered, how many it closed and how. */
    const outcomes = new Map<string, number>();
    await fc.assert(
      fc.asyncProperty(fc.array(wsFrame, { minLength: 1, maxLength: 8 }), async (list) => {
        const ws = new WebSocket(`${server.url.replace('http', 'ws')}/classroom/ws`);
        const opened = await new Promise<boolean>((done) => {
          ws.once('open', () => done(true));
          ws.once('error', () => done(false));
        });
        if (opened) {
          connections++;
          let answered = false;
          let closed: number | null = null;
          ws.on('message', () => {
            answered = true;
          });
          ws.on('close', (code) => {
            closed = code;
          });
          for (const f of list) if (ws.readyState === ws.OPEN) ws.send(f.data);
          frames += list.length;
          await new Promise((r) => setTimeout(r, 2));
          const count = (what: string) => {
            const key = `${list[0]!.kind}: ${what}`;
            outcomes.set(key, (outcomes.get(key) ?? 0) + 1);
          };
          if (answered) count('answered');
          if (closed !== null) count(`closed ${closed}`);
        }
        ws.on('error', () => {});
        ws.terminate();
        sent++;
        expect(server.child.exitCode).toBeNull();
      }),
      { numRuns: 2000, seed: 20261222 },
    );
    // The inputs were sent and answered as they came: every kind of answer was met.
    expect(sent).toBe(5000);
    expect(connections).toBeGreaterThan(1900);
    expect(frames).toBeGreaterThan(4000);
    // Each kind of frame was judged, not only survived: an authentication is answered; bytes and text before one are
    // refused (4401, unauthorized); frames of every type are answered or refused.
    for (const want of [
      'authentication: answered',
      'bytes: closed 4401',
      'text: closed 4401',
      'typed: answered',
      'typed: closed 4401',
      'stateless: answered',
      'stateless: closed 4401',
    ])
      expect(outcomes.get(want) ?? 0, `${want} (${JSON.stringify([...outcomes].sort())})`).toBeGreaterThan(0);
    for (const status of ['200', '400', '404', '405', '413'])
      expect(seen.get(status) ?? 0, `answers ${status}: ${JSON.stringify([...seen])}`).toBeGreaterThan(0);

    // The same process: the page, a class, a teacher and a student who follows.
    expect(server.child.exitCode).toBeNull();
    const page = await fetch(`${server.url}/`);
    expect(page.status).toBe(200);
    expect(await page.text()).toContain('pipeline-classroom');
    const fresh = await newClass(server.url);
    const teacher = joinClass(server.url, fresh.id, fresh.teacherToken);
    const student = joinClass(server.url, fresh.id, 'student:Ada');
    await Promise.all([teacher.synced, student.synced]);
    expect([teacher.failed(), student.failed()]).toEqual(['', '']);
    teacher.state().set('scene', '{"after":"the fuzz"}');
    expect(await until(() => student.state().get('scene') === '{"after":"the fuzz"}')).toBe(true);
    teacher.close();
    student.close();
    // Nothing escaped to the last line of defence.
    expect(server.stderr()).not.toMatch(/nothing caught|Unhandled|uncaught/i);
  }, 300_000);
});
