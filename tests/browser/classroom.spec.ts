/**
 * A live class, as a teacher and students use it: the
 * app served by the classroom server (server/start.mjs, port 4176), one
 * teacher and three students, each in a browser context of its own. The
 * teacher starts a class from the panel; each student opens the join link and
 * follows the teacher's scene, views and session; a student who breaks away
 * keeps their own scene until "Back to the teacher"; the teacher who reloads
 * keeps the class; the static site says that a class needs the server.
 */
import type { Browser, Page } from '@playwright/test';
import { test, expect, appIn, ready, settle, shot, qrText } from './fixtures';
import { freshDir, startProcess } from '../unit/classroomProcess';
import { referenceTrace, threeWorldOfParts, type PartLike, type StateLike } from './reference';
import { makeExercise } from '../../src/core/practice/exercise';
import { modelById, vertexOf, type ModelId } from '../../src/core/models/models';

const CLASS = 'http://127.0.0.1:4176';

/** A teacher's page (1280 × 800) that has started a class through the API: the page, its join link and the class's id. */
async function classStarted(browser: Browser) {
  const teacher = await appIn(browser, { baseURL: CLASS, viewport: { width: 1280, height: 800 } });
  await ready(teacher.page);
  const { joinUrl } = await teacher.page.evaluate(() => window.pipeline.classroom!.start());
  return { teacher, t: teacher.page, joinUrl, id: /#class=([\w-]{22})$/.exec(joinUrl)![1]! };
}

/** A student's page that opened the class's join link and is in the class. */
async function studentJoined(browser: Browser, joinUrl: string) {
  const student = await appIn(browser, { baseURL: CLASS });
  await student.page.goto(joinUrl);
  await ready(student.page);
  await expect(student.page.locator('details.class-card .class-status')).toHaveText('In the class.');
  return student;
}

/**
 * The page's sockets, kept where the test can break them off as a lost network does (`network(page, false)`);
 * while it is off, a new one goes nowhere (a closed port), as without a network. (Offline emulation does not
 * stop sockets on loopback.) Takes effect from the page's next load.
 */
async function breakableSockets(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const w = window as unknown as { __sockets: WebSocket[]; __offline: boolean };
    const Native = window.WebSocket;
    const all: WebSocket[] = [];
    w.__sockets = all;
    w.__offline = false;
    window.WebSocket = class extends Native {
      constructor(url: string | URL, protocols?: string | string[]) {
        super(w.__offline ? 'ws://127.0.0.1:9/' : url, protocols);
        all.push(this);
      }
    } as typeof WebSocket;
  });
}
/**
 * Students, a plain WebSocket each from `page`: each authenticates (let in when the server answers), then sends its
 * answers (Hocuspocus frames: classMessages) in turn, each once the one before is kept (the server's "kept").
 */
async function studentsOnSockets(page: Page, students: { auth: number[]; answers: number[][] }[]): Promise<void> {
  await page.evaluate(async (all) => {
    for (const s of all) {
      const ws = new WebSocket(`${location.origin.replace('http', 'ws')}/classroom/ws`);
      ws.binaryType = 'arraybuffer';
      await new Promise((r) => (ws.onopen = r));
      const heard = (what: (text: string) => boolean) =>
        new Promise<void>((r) => (ws.onmessage = (e) => what(new TextDecoder().decode(e.data as ArrayBuffer)) && r()));
      const letIn = heard(() => true);
      ws.send(new Uint8Array(s.auth));
      await letIn;
      for (const a of s.answers) {
        const kept = heard((text) => text.includes('"type":"kept"'));
        ws.send(new Uint8Array(a));
        await kept;
      }
    }
  }, students);
}

/** The network goes (every open socket breaks off, no new one is made) or comes back. */
async function network(page: Page, on: boolean): Promise<void> {
  await page.evaluate((up) => {
    const w = window as unknown as { __sockets: WebSocket[]; __offline: boolean };
    w.__offline = !up;
    if (!up)
      w.__sockets.forEach((s) => {
        s.close();
      });
  }, on);
}

/** Hocuspocus's messages for class `id`, as a plain WebSocket sends them: [document name][type][body], lib0's encoding. */
async function classMessages(id: string) {
  const encoding = await import('lib0/encoding');
  const message = (type: number, body: (e: ReturnType<typeof encoding.createEncoder>) => void) => {
    const e = encoding.createEncoder();
    encoding.writeVarString(e, `class/${id}`);
    encoding.writeVarUint(e, type);
    body(e);
    return [...encoding.toUint8Array(e)];
  };
  return {
    message,
    /** The authentication with a token (type 2, sub-type 0). */
    auth: (token: string) =>
      message(2, (e) => {
        encoding.writeVarUint(e, 0);
        return encoding.writeVarString(e, token);
      }),
    /** A stateless message (type 5), what an answer is. */
    stateless: (payload: string) => message(5, (e) => encoding.writeVarString(e, payload)),
    /** A broadcast to every connection (type 6), which a student may not send. */
    broadcast: (text: string) => message(6, (e) => encoding.writeVarString(e, text)),
    /** Yjs's sync step 1 with an empty state vector (type 0, sub-type 0): the server answers it with a step 2, after every frame sent before it. */
    syncStep1: () =>
      message(0, (e) => {
        encoding.writeVarUint(e, 0);
        return encoding.writeVarUint8Array(e, new Uint8Array([0]));
      }),
  };
}

test('a teacher and three students: following, breaking away and coming back, the teacher reloading', async ({
  browser,
}) => {
  test.setTimeout(120_000);
  const teacher = await appIn(browser, { baseURL: CLASS, viewport: { width: 1280, height: 800 } });
  await ready(teacher.page);
  const t = teacher.page;
  const card = t.locator('details.class-card');
  // On a classroom server the card is open, to start a class or join one.
  await expect(card).toHaveAttribute('open', '');
  await card.getByRole('button', { name: 'Start a class' }).click();
  await expect(card.locator('.class-code')).toHaveText(/^Class code [0-9A-HJKMNP-TV-Z]{3} [0-9A-HJKMNP-TV-Z]{3}$/);
  await expect(card.locator('.class-status')).toContainText('Your class is on');
  const join = await card.locator('.class-link').inputValue();
  expect(join).toMatch(/#class=[\w-]{22}$/);
  // The QR code, read back from its pixels, is the join link, in one screenshot. (The server's count, coming between the
  // code's box and its picture, would move the code down a line: the count's line is there from the start.) Read until
  // it reads, as room.spec does: under the browser tests' load a screenshot can catch the card mid-paint, which reads as
  // no code at all, never as another link.
  await expect(card.locator('.class-count')).toHaveText('0 students connected');
  await expect.poll(() => qrText(t, card.locator('.class-qr svg'))).toBe(join);

  const students = await Promise.all(
    [0, 1, 2].map(() => appIn(browser, { baseURL: CLASS, viewport: { width: 1024, height: 768 } })),
  );
  for (const s of students) {
    await s.page.goto(join);
    await ready(s.page);
    await expect(s.page.locator('details.class-card .class-status')).toHaveText('In the class.');
  }
  // The teacher's page counts them (the server's count), and each page says its part.
  await expect(card.locator('.class-count')).toHaveText('3 students connected');
  expect(await t.evaluate(() => window.pipeline.classroom!.status())).toEqual({
    role: 'teacher',
    code: expect.stringMatching(/^[0-9A-HJKMNP-TV-Z]{6}$/),
    following: false,
    connected: 3,
    locked: false,
    paused: false,
    joinUrl: join,
  });
  expect(await students[0]!.page.evaluate(() => window.pipeline.classroom!.status())).toEqual({
    role: 'student',
    code: null,
    following: true,
    connected: null,
    locked: false,
    paused: false,
    joinUrl: null,
  });
  const fovy = (p: typeof t) => p.evaluate(() => window.pipeline.getState().projection.perspective.fovyDeg);
  // The teacher's change reaches every student. (How fast is the load bench's to measure, bench/classroom-load.mjs:
  // a wall-clock limit here, on four SwiftShader pages sharing two cores, failed a loaded run by luck.)
  await t.evaluate(() => window.pipeline.setState({ projection: { perspective: { fovyDeg: 63 } } }));
  for (const s of students) await expect.poll(() => fovy(s.page)).toBe(63);
  // The teacher's vertex shader too: each student's page compiles it and draws with it.
  const wave =
    '#version 300 es\nuniform mat4 modelMatrix, viewMatrix, projectionMatrix;\nin vec3 position;\nvoid main() {\n  vec3 p = position;\n  p.y += 0.2 * sin(4.0 * p.x);\n  gl_Position = projectionMatrix * viewMatrix * modelMatrix * vec4(p, 1.0);\n}\n';
  expect(await t.evaluate((src) => window.pipeline.shader.set(src), wave)).toEqual({ ok: true });
  const clip = await t.evaluate(() => window.pipeline.probe().clip);
  // (Each student's page loads the shader's engine and compiles the shader on SwiftShader, four pages on two cores:
  // a whole CI run's load once took this past 10 s.)
  for (const s of students)
    await expect.poll(() => s.page.evaluate(() => window.pipeline.probe().clip), { timeout: 30_000 }).toEqual(clip);
  // The views and the session too.
  await t.evaluate(() => {
    window.pipeline.setView({ views: ['world', 'screen'] });
    window.pipeline.setSession({ morph: 0.5 });
  });
  for (const s of students) {
    await expect.poll(() => s.page.evaluate(() => window.pipeline.getView().views)).toEqual(['world', 'screen']);
    await expect.poll(() => s.page.evaluate(() => window.pipeline.getSession().morph)).toBe(0.5);
  }

  await settle(t);
  await shot(t, 'class-teacher');
  await settle(students[0]!.page);
  await shot(students[0]!.page, 'class-student');
  // A student breaks away: their own scene stays while the teacher goes on; "Back to the teacher" catches up.
  const [a, b] = students;
  const away = a!.page.locator('details.class-card');
  await away.getByRole('checkbox', { name: 'Follow the teacher' }).uncheck();
  expect(await a!.page.evaluate(() => window.pipeline.classroom!.status().following)).toBe(false);
  await a!.page.evaluate(() => window.pipeline.setState({ projection: { perspective: { fovyDeg: 30 } } }));
  await t.evaluate(() => window.pipeline.setState({ projection: { perspective: { fovyDeg: 71 } } }));
  await expect.poll(() => fovy(b!.page)).toBe(71);
  // The change has reached the student away (their card says so), and their own scene stands.
  await expect(away.locator('.class-away')).toContainText('The teacher’s scene has changed since you broke away');
  expect(await fovy(a!.page)).toBe(30);
  await shot(a!.page, 'class-student-away');
  await away.getByRole('button', { name: 'Back to the teacher' }).click();
  await expect.poll(() => fovy(a!.page)).toBe(71);
  await expect(away.locator('.class-away')).toHaveText('');

  // Eyes on the front: the student who broke away follows again and may not break away until it is off.
  await away.getByRole('checkbox', { name: 'Follow the teacher' }).uncheck();
  await t
    .locator('details.class-card')
    .getByRole('checkbox', { name: /Eyes on the front/ })
    .check();
  await expect(away.getByRole('checkbox', { name: 'Follow the teacher' })).toBeChecked();
  await expect(away.getByRole('checkbox', { name: 'Follow the teacher' })).toBeDisabled();
  await expect(away.locator('.class-locked')).toContainText('eyes on the front');
  expect(await a!.page.evaluate(() => window.pipeline.classroom!.status().locked)).toBe(true);
  await t.evaluate(() => window.pipeline.setState({ projection: { perspective: { fovyDeg: 44 } } }));
  await expect.poll(() => fovy(a!.page)).toBe(44);
  await t
    .locator('details.class-card')
    .getByRole('checkbox', { name: /Eyes on the front/ })
    .uncheck();
  await expect(away.getByRole('checkbox', { name: 'Follow the teacher' })).toBeEnabled();

  // The teacher reloads: the class goes on, with the same code, and the students still follow.
  const code = await card.locator('.class-code').textContent();
  await t.reload();
  await ready(t);
  await expect(t.locator('details.class-card .class-code')).toHaveText(code!);
  await t.evaluate(() => window.pipeline.setState({ projection: { perspective: { fovyDeg: 55 } } }));
  for (const s of students) await expect.poll(() => fovy(s.page)).toBe(55);

  // The teacher ends it: the students' pages say so.
  await t.locator('details.class-card').getByRole('button', { name: 'End the class' }).click();
  await expect(t.locator('details.class-card .class-status')).toHaveText('The class has ended.');
  for (const x of [teacher, ...students]) {
    expect(x.errors.filter((e) => !/WebSocket|ERR_CONNECTION|Failed to load resource/.test(e))).toEqual([]);
    await x.close();
  }
});

test('the static site: the class card says that a class needs the classroom server, and a class link opens the page on its own', async ({
  app,
}) => {
  const card = app.locator('details.class-card');
  // (On a static host the card is folded, and offers no code's field: only a classroom server has classes to join.)
  await card.locator('summary').click();
  await expect(card.locator('.join-code')).toBeHidden();
  await card.getByRole('button', { name: 'Start a class' }).click();
  await expect(card.locator('.class-status')).toContainText('needs the classroom server: run npm run classroom');
  // pipeline.classroom.start() says the same.
  expect(
    await app.evaluate(() =>
      window.pipeline.classroom!.start().then(
        () => 'started',
        (e: Error) => e.message,
      ),
    ),
  ).toContain('needs the classroom server');
  await app.goto(`/#class=${'A'.repeat(22)}`);
  await ready(app);
  await expect(app.locator('details.class-card .class-status')).toContainText(
    'a live class needs the classroom server',
  );
  expect(await app.evaluate(() => window.pipeline.getState().model)).toBe('letter-f');
});

test('pipeline.classroom.start() on the classroom server resolves to the code and the join link', async ({
  browser,
}) => {
  const teacher = await appIn(browser, { baseURL: CLASS });
  await ready(teacher.page);
  const r = await teacher.page.evaluate(() => window.pipeline.classroom!.start());
  expect(r.code).toMatch(/^[0-9A-HJKMNP-TV-Z]{6}$/);
  expect(r.joinUrl).toMatch(new RegExp(`^${CLASS}/#class=[\\w-]{22}$`));
  // A second start on the same page is refused, with a message.
  expect(
    await teacher.page.evaluate(() =>
      window.pipeline.classroom!.start().then(
        () => 'started',
        (e: Error) => e.message,
      ),
    ),
  ).toBe('This page already drives a class.');
  await teacher.close();
});

test('a join link heard twice before the connection is made (the card made between the hash’s change and its event) connects the student once', async ({
  browser,
}) => {
  const { teacher, joinUrl } = await classStarted(browser);
  const student = await appIn(browser, { baseURL: CLASS });
  await breakableSockets(student.page);
  await student.page.reload();
  await ready(student.page);
  await student.page.evaluate((url) => {
    history.replaceState(null, '', url);
    for (let i = 0; i < 3; i++) dispatchEvent(new HashChangeEvent('hashchange'));
  }, joinUrl);
  await expect(student.page.locator('details.class-card .class-status')).toHaveText('In the class.');
  await expect(teacher.page.locator('details.class-card .class-count')).toHaveText('1 student connected');
  // The page made one socket to the class: the three asks waited on one load of the class's code, and by the time one
  // connection is in, that load has resolved for all of them (a second socket would have been made by now, not later).
  expect(
    await student.page.evaluate(
      () =>
        (window as unknown as { __sockets: WebSocket[] }).__sockets.filter((ws) => ws.url.endsWith('/classroom/ws'))
          .length,
    ),
  ).toBe(1);
  expect(await teacher.page.evaluate(() => window.pipeline.classroom!.status().connected)).toBe(1);
  for (const p of [teacher, student]) expect(p.errors).toEqual([]);
  await Promise.all([teacher.close(), student.close()]);
});

test('a student who loses the network rejoins and catches up with what the teacher did meanwhile', async ({
  browser,
}) => {
  test.setTimeout(90_000);
  const { teacher, joinUrl } = await classStarted(browser);
  const student = await appIn(browser, { baseURL: CLASS });
  await breakableSockets(student.page);
  await student.page.goto(joinUrl);
  await student.page.reload();
  await ready(student.page);
  await expect(student.page.locator('details.class-card .class-status')).toHaveText('In the class.');
  const fovy = (p: typeof student.page) => p.evaluate(() => window.pipeline.getState().projection.perspective.fovyDeg);
  await network(student.page, false);
  await expect(student.page.locator('details.class-card .class-status')).not.toHaveText('In the class.');
  // The server has let the student go (the teacher's count says so): the change below has no way to them while off.
  await expect(teacher.page.locator('details.class-card .class-count')).toHaveText('0 students connected');
  await teacher.page.evaluate(() => window.pipeline.setState({ projection: { perspective: { fovyDeg: 77 } } }));
  expect(await fovy(student.page)).not.toBe(77);
  await network(student.page, true);
  await expect.poll(() => fovy(student.page), { timeout: 30_000 }).toBe(77);
  await expect(student.page.locator('details.class-card .class-status')).toHaveText('In the class.');
  await student.close();
  await teacher.close();
});

test('the tour followed, and a question to the class: every page poses it, the answers come as dots in the teacher’s screen view, names only when shown, the answer revealed to all, and a CSV', async ({
  browser,
}) => {
  test.setTimeout(120_000);
  const { teacher, t, joinUrl } = await classStarted(browser);
  const students = await Promise.all(
    [0, 1].map(() => appIn(browser, { baseURL: CLASS, viewport: { width: 1024, height: 768 } })),
  );
  for (const [i, s] of students.entries()) {
    await s.page.goto(joinUrl);
    await ready(s.page);
    await expect(s.page.locator('details.class-card .class-status')).toHaveText('In the class.');
    // A name for the teacher (the first student), typed in the card.
    if (i === 0) {
      // A name the server would refuse is said beside the field, and the page stays in the class as it was.
      await s.page.getByLabel('Your name for the teacher (optional)').fill('Ada<script>');
      await s.page.getByRole('button', { name: 'Set my name' }).click();
      await expect(s.page.locator('.class-nick .class-said')).toContainText('A name may have letters, digits');
      await expect(s.page.locator('details.class-card .class-status')).toHaveText('In the class.');
      await s.page.getByLabel('Your name for the teacher (optional)').fill('Ada');
      await s.page.getByRole('button', { name: 'Set my name' }).click();
      await expect(s.page.locator('details.class-card .class-status')).toHaveText('In the class.');
    }
  }
  await expect(t.locator('details.class-card .class-count')).toHaveText('2 students connected');
  // The guided tour's step is followed too, and its closing.
  await t.getByRole('button', { name: 'Tour', exact: true }).click();
  await t.locator('.tour .tour-nav button').last().click();
  await expect(t.locator('.tour')).toContainText('Step 2 of');
  for (const s of students) await expect(s.page.locator('.tour')).toContainText('Step 2 of');
  // (A student's link still names the class: the tour writes its step only over an empty link or its own.)
  for (const s of students) expect(await s.page.evaluate(() => location.hash)).toMatch(/^#class=[\w-]{22}$/);
  await t.locator('.tour-close').click();
  for (const s of students) await expect(s.page.locator('.tour')).toBeHidden();

  // A question that cannot be asked says why, and nothing is posed.
  expect(
    await t.evaluate(() => {
      try {
        window.pipeline.classroom!.ask('shader:1:2');
        return 'asked';
      } catch (e) {
        return (e as Error).message;
      }
    }),
  ).toMatch(/one exercise of a kind of pixel, compute/);
  expect(
    await t.evaluate(() => {
      try {
        window.pipeline.classroom!.ask('pixel:x');
        return 'asked';
      } catch (e) {
        return (e as Error).message;
      }
    }),
  ).toMatch(/seed must be a whole number/);
  expect(await t.evaluate(() => window.pipeline.practice!.state().active)).toBe(false);
  // The teacher asks where a vertex lands; every page poses the same exercise.
  await t.evaluate(() => window.pipeline.classroom!.ask('pixel:12345:2'));
  const prompt = await t.evaluate(() => window.pipeline.practice!.state().exercise?.prompt);
  expect(prompt).toMatch(/vertex/i);
  for (const s of students)
    await expect.poll(() => s.page.evaluate(() => window.pipeline.practice!.state().exercise?.prompt)).toBe(prompt);
  // One right answer and one far off: the vertex's pixel by the reference (gl-matrix and three.js, from the scene posed).
  const posed = (await students[0]!.page.evaluate(() => window.pipeline.getState())) as unknown as StateLike & {
    model: ModelId;
  };
  const asked = await students[0]!.page.evaluate(() => window.pipeline.practice!.state().exercise!.vertex);
  const [rx, ry] = referenceTrace(posed, [...vertexOf(modelById(posed.model), asked)]).screen!;
  await students[0]!.page.evaluate(([x, y]) => window.pipeline.practice!.answer({ numbers: [x, y] }), [
    rx!,
    ry!,
  ] as const);
  await students[1]!.page.evaluate(([x, y]) => window.pipeline.practice!.answer({ numbers: [x + 80, y - 60] }), [
    rx!,
    ry!,
  ] as const);
  await expect.poll(() => t.evaluate(() => window.pipeline.classroom!.answers().length)).toBe(2);
  const answers = await t.evaluate(() => window.pipeline.classroom!.answers());
  expect(answers.map((a) => [a.nickname, a.correct]).sort()).toEqual([
    ['', false],
    ['Ada', true],
  ]);
  const card = t.locator('details.class-card');
  await expect(card.locator('.class-answers-status')).toHaveText('2 answers.');
  // Before the reveal, nothing on the projector says which is right, and no name shows.
  await expect(card.locator('.class-names')).toBeHidden();
  // The two dots are drawn in the screen view, in the colour of an answer given.
  await t.bringToFront(); // (a page behind the others gets no animation frames)
  await settle(t);
  const dots = await t.locator('.view[data-space="screen"] .view-surface').screenshot();
  const blue = await t.evaluate(async (b64) => {
    const bmp = await createImageBitmap(
      new Blob([Uint8Array.from(atob(b64), (c) => c.charCodeAt(0))], { type: 'image/png' }),
    );
    const g = new OffscreenCanvas(bmp.width, bmp.height).getContext('2d')!;
    g.drawImage(bmp, 0, 0);
    const d = g.getImageData(0, 0, bmp.width, bmp.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4)
      if (Math.abs(d[i]! - 0x25) + Math.abs(d[i + 1]! - 0x63) + Math.abs(d[i + 2]! - 0xeb) < 40) n++;
    return n;
  }, dots.toString('base64'));
  expect(blue, 'two dots of an answer given in the screen view').toBeGreaterThan(2 * 40);
  await card.getByLabel('Show names').check();
  await expect(card.locator('.class-names li')).toHaveCount(2);
  await expect(card.locator('.class-names')).toContainText('Ada:');

  // The reveal reaches every page: each shows the answer.
  await card.getByRole('button', { name: 'Reveal the answer' }).click();
  await expect(card.locator('.class-answers-status')).toHaveText('2 answers, 1 right.');
  for (const s of students) await expect(s.page.locator('.practice-verdict')).toContainText('The answer:');
  // The CSV: a header and one row per student.
  const [download] = await Promise.all([
    t.waitForEvent('download'),
    card.getByRole('button', { name: 'Download answers (CSV)' }).click(),
  ]);
  const { readFileSync } = await import('node:fs');
  const csv = readFileSync((await download.path())!, 'utf8')
    .trim()
    .split('\r\n');
  expect(csv[0]).toBe('question,nickname,answer,verdict,time,mistake,attempts,first answer,first verdict');
  expect(
    csv
      .slice(1)
      .sort()
      .map((r) => r.split(',').slice(1, 4).join(','))
      .map((r) => r.replace(/[\d.]+ [\d.]+/, 'X Y')),
  ).toEqual([',X Y,wrong', 'Ada,X Y,right']);
  await shot(t, 'class-question-teacher');
  // A student who reloads with the link's #class= gone (edited away) rejoins the class, with the name given.
  await card.getByRole('button', { name: 'Close the question' }).click();
  const ada = students[0]!.page;
  await ada.evaluate(() => history.replaceState(null, '', location.pathname));
  await ada.reload();
  await ready(ada);
  await expect(ada.locator('details.class-card .class-status')).toHaveText('In the class.');
  await expect(ada.getByLabel('Your name for the teacher (optional)')).toHaveValue('Ada');
  await expect(card.locator('.class-count')).toHaveText('2 students connected');
  await t.evaluate(() => window.pipeline.setState({ projection: { perspective: { fovyDeg: 58 } } }));
  await expect.poll(() => ada.evaluate(() => window.pipeline.getState().projection.perspective.fovyDeg)).toBe(58);
  for (const p of [teacher, ...students]) expect(p.errors).toEqual([]);
  await Promise.all([teacher, ...students].map((p) => p.close()));
});

test('hostile messages from a browser are dropped, never applied: a forged end, a malformed answer, a flood, a broadcast, an oversize frame', async ({
  browser,
}) => {
  test.setTimeout(90_000);
  const { teacher, t, joinUrl, id } = await classStarted(browser);
  const honest = await appIn(browser, { baseURL: CLASS, viewport: { width: 1024, height: 768 } });
  await honest.page.goto(joinUrl);
  await ready(honest.page);
  await expect(t.locator('details.class-card .class-count')).toHaveText('1 student connected');
  await t.evaluate(() => window.pipeline.classroom!.ask('clipped:77:2'));

  // Hocuspocus's messages, made here and sent by a page of its own over a plain WebSocket.
  const { auth: authWith, stateless, broadcast, syncStep1 } = await classMessages(id);
  const auth = authWith('student:Mallory');
  const answer = JSON.stringify({ type: 'answer', question: 'clipped:77:2', answer: { kept: true } });
  const hostile = await appIn(browser, { baseURL: CLASS });
  const codes = await hostile.page.evaluate(
    async ({ auth, messages, broadcast, sync }) => {
      /** A socket let in: the server's first frame is its answer to the authentication. */
      const open = () =>
        new Promise<WebSocket>((resolve) => {
          const ws = new WebSocket(`${location.origin.replace('http', 'ws')}/classroom/ws`);
          ws.binaryType = 'arraybuffer';
          ws.onopen = () => ws.send(new Uint8Array(auth));
          ws.onmessage = () => {
            ws.onmessage = null;
            resolve(ws);
          };
        });
      const closed = (ws: WebSocket) => new Promise<number>((r) => (ws.onclose = (e) => r(e.code)));
      /** The next message of `type` (and, for a sync message, `sub`) the server sends on this socket, then its text: [name][type][sub or text], lib0's varints. */
      const next = (ws: WebSocket, type: number, sub?: number) =>
        new Promise<string>((resolve) => {
          ws.onmessage = (e) => {
            const b = new Uint8Array(e.data as ArrayBuffer);
            let i = 0;
            const uint = () => {
              let n = 0,
                shift = 0,
                x: number;
              do {
                x = b[i++]!;
                n |= (x & 127) << shift;
                shift += 7;
              } while (x >= 128);
              return n;
            };
            const str = () => {
              const len = uint();
              const s = new TextDecoder().decode(b.subarray(i, i + len));
              i += len;
              return s;
            };
            str();
            if (uint() !== type) return;
            if (sub === undefined) resolve(str());
            else if (uint() === sub) resolve('');
          };
        });
      const ws = await open();
      for (const m of messages) ws.send(new Uint8Array(m));
      // Every frame above has been taken by the time the server answers a sync step 1 sent after them.
      const answered = next(ws, 0, 1);
      ws.send(new Uint8Array(sync));
      await answered;
      const stillOpen = ws.readyState === WebSocket.OPEN;
      // A broadcast to everyone: the server closes the student's connection to the class (Close, type 7).
      const c1 = next(ws, 7);
      ws.send(new Uint8Array(broadcast));
      const broadcastClose = await c1;
      // A frame over 64 KB: the socket is closed (1009).
      const ws2 = await open();
      const c2 = closed(ws2);
      ws2.send(new Uint8Array(64 * 1024 + 1));
      return { stillOpen, broadcastClose, oversizeClose: await c2 };
    },
    {
      auth,
      messages: [
        stateless(JSON.stringify({ type: 'end' })), // a student's forged end of the class
        stateless('{"type":"answer","question":'), // not JSON
        stateless(JSON.stringify({ type: 'answer', question: 'clipped:77:2', answer: { kept: true, extra: 'x' } })), // the wrong shape
        ...Array.from({ length: 40 }, () => stateless(answer)), // a flood
      ],
      broadcast: broadcast('to everyone'),
      sync: syncStep1(),
    },
  );
  expect(codes).toEqual({ stillOpen: true, broadcastClose: 'not allowed', oversizeClose: 1009 });
  // The class goes on: the forged end did nothing, the teacher still drives the honest student, and of the flood one answer stands (the rest dropped or the same student's).
  await expect(t.locator('details.class-card .class-status')).toContainText('Your class is on');
  expect(await t.evaluate(() => window.pipeline.classroom!.status().role)).toBe('teacher');
  await expect(t.locator('details.class-card .class-answers-status')).toHaveText('1 answer.');
  const answers = await t.evaluate(() => window.pipeline.classroom!.answers());
  expect(answers.map((a) => a.nickname)).toEqual(['Mallory']);
  await t.locator('details.class-card').getByRole('button', { name: 'Close the question' }).click();
  await t.evaluate(() => window.pipeline.setState({ projection: { perspective: { fovyDeg: 51 } } }));
  await expect
    .poll(() => honest.page.evaluate(() => window.pipeline.getState().projection.perspective.fovyDeg))
    .toBe(51);
  for (const p of [teacher, honest, hostile]) expect(p.errors).toEqual([]);
  await Promise.all([teacher, honest, hostile].map((p) => p.close()));
});

test('numbers asked of the class: one histogram per number, and an answer far out of the others in a bar of its own', async ({
  browser,
}) => {
  const { teacher, t, id } = await classStarted(browser);
  await t.evaluate(() => window.pipeline.classroom!.ask('compute:11:2'));
  const { auth, stateless } = await classMessages(id);
  // Five students, each a socket of its own; the first number of their answers 1, 2, 2, 3 and 1000.
  const firsts = [1, 2, 2, 3, 1000];
  const sends = firsts.map((x, k) => ({
    auth: auth(`student:S${k}`),
    answers: [
      stateless(JSON.stringify({ type: 'answer', question: 'compute:11:2', answer: { numbers: [x, 0, 0, 1] } })),
    ],
  }));
  const students = await appIn(browser, { baseURL: CLASS });
  await studentsOnSockets(students.page, sends);
  const card = t.locator('details.class-card');
  await expect(card.locator('.class-answers-status')).toHaveText('5 answers.');
  const first = card.locator('.answer-histogram').first();
  const bars = first.locator('li');
  // Ten bins over 1 … 3 and one above 3 (Tukey's outer fence: q1 = 2, q3 = 3, so 6): the wild answer
  // does not squeeze the four others into one bin.
  await expect(bars).toHaveCount(11);
  const rows = await bars.evaluateAll((li) =>
    li.map((l) => [l.querySelector('.answer-label')!.textContent, l.querySelector('.answer-count')!.textContent]),
  );
  expect(rows.map(([, n]) => Number(n))).toEqual([1, 0, 0, 0, 0, 2, 0, 0, 0, 1, 1]);
  expect(rows[0]![0]).toBe('1 … 1.2');
  expect(rows[10]![0]).toBe('above 3');
  await shot(t, 'class-histogram-outlier');
  for (const p of [teacher, students]) expect(p.errors).toEqual([]);
  await Promise.all([teacher.close(), students.close()]);
});

test('nothing a class did is lost: the teacher’s reload, a second teacher tab, the teacher’s network dropping, the server killed and started again', async ({
  browser,
}) => {
  test.setTimeout(240_000);
  // A classroom process of this test's own, so that it can be killed and started again on the same port and folder.
  const dir = freshDir();
  let server = await startProcess({ CLASSROOM_DATA: dir });
  const teacher = await appIn(browser, { baseURL: server.url, viewport: { width: 1280, height: 800 } });
  const t = teacher.page;
  await breakableSockets(t);
  await t.reload();
  await ready(t);
  const { joinUrl } = await t.evaluate(() => window.pipeline.classroom!.start());
  await t.evaluate(() => window.pipeline.setState({ projection: { perspective: { fovyDeg: 41 } } }));
  await t.evaluate(() => window.pipeline.classroom!.ask('compute:42:2'));
  const prompt = await t.evaluate(() => window.pipeline.practice!.state().exercise?.prompt);
  expect(prompt).toBeTruthy();
  const [ada, bo] = await Promise.all(
    [0, 1].map(() => appIn(browser, { baseURL: server.url, viewport: { width: 1024, height: 768 } })),
  );
  for (const s of [ada!, bo!]) {
    await s.page.goto(joinUrl);
    await ready(s.page);
    await expect(s.page.locator('details.class-card .class-status')).toHaveText('In the class.');
    await expect.poll(() => s.page.evaluate(() => window.pipeline.practice!.state().exercise?.prompt)).toBe(prompt);
  }
  const answer = async (p: Page, numbers: number[]) => {
    await p.evaluate((n) => window.pipeline.practice!.answer({ numbers: n }), numbers);
    await expect(p.locator('details.class-card .class-sent')).toHaveText('The teacher has your answer.');
    await p.evaluate(() => (document.querySelector('details.class-card .class-sent')!.textContent = ''));
  };
  await answer(ada!.page, [1, 2, 3, 4]);
  await answer(ada!.page, [5, 6, 7, 8]);
  await answer(bo!.page, [9, 9, 9, 9]);
  /** The answers the teacher's page holds, by student: the latest numbers given. */
  const held = (p: Page) =>
    p.evaluate(() =>
      window.pipeline
        .classroom!.answers()
        .map((a) => JSON.stringify(a.answer))
        .sort(),
    );
  const two = [JSON.stringify({ numbers: [5, 6, 7, 8] }), JSON.stringify({ numbers: [9, 9, 9, 9] })];
  await expect.poll(() => held(t)).toEqual(two);

  /** The teacher reloads: the question is posed again and every answer is back, from the server. */
  const reloadedHolding = async (answers: string[]) => {
    await t.reload();
    await ready(t);
    await expect(t.locator('details.class-card .class-answers-status')).toHaveText(`${answers.length} answers.`);
    expect(await held(t)).toEqual(answers);
    expect(await t.evaluate(() => window.pipeline.practice!.state().exercise?.prompt)).toBe(prompt);
  };
  await reloadedHolding(two);

  // A second tab of the teacher's drives the class too: it takes up the class's scene, question and answers.
  const t2 = await t.context().newPage();
  await t2.goto('/');
  await ready(t2);
  const card2 = t2.locator('details.class-card');
  await expect(card2).toHaveAttribute('open', '');
  await card2.getByRole('button', { name: 'Drive it from this tab' }).click();
  await expect(card2.locator('.class-answers-status')).toHaveText('2 answers.');
  expect(await held(t2)).toEqual(two);
  // (The scene is the question's own, as on the first tab.)
  expect(await t2.evaluate(() => window.pipeline.getState())).toEqual(
    await t.evaluate(() => window.pipeline.getState()),
  );
  expect(await t2.evaluate(() => window.pipeline.practice!.state().exercise?.prompt)).toBe(prompt);
  await t2.close();

  // The teacher's network drops: an answer given meanwhile is kept, and the teacher has it once back.
  await network(t, false);
  await expect(t.locator('details.class-card .class-status')).not.toHaveText(/Your class is on/);
  await answer(bo!.page, [1, 1, 1, 1]);
  await network(t, true);
  const three = [JSON.stringify({ numbers: [1, 1, 1, 1] }), JSON.stringify({ numbers: [5, 6, 7, 8] })];
  await expect.poll(() => held(t), { timeout: 30_000 }).toEqual(three);

  // The server is killed (no time to save anything) and started again: every page reconnects by itself.
  await server.stop('SIGKILL');
  server = await startProcess({ CLASSROOM_DATA: dir }, server.port);
  for (const s of [ada!, bo!])
    await expect(s.page.locator('details.class-card .class-status')).toHaveText('In the class.', { timeout: 30_000 });
  await expect(t.locator('details.class-card .class-status')).toHaveText(/Your class is on/, { timeout: 30_000 });
  await answer(ada!.page, [2, 2, 2, 2]);
  const four = [JSON.stringify({ numbers: [1, 1, 1, 1] }), JSON.stringify({ numbers: [2, 2, 2, 2] })];
  await expect.poll(() => held(t)).toEqual(four);
  // And the teacher reloads after the restart: the question and its answers are still the class's.
  await reloadedHolding(four);
  // Each student's first answer and count of tries came through the kill and the reload too.
  const tries = await t.evaluate(() =>
    window.pipeline
      .classroom!.answers()
      .map((a) => [JSON.stringify(a.first.answer), a.attempts])
      .sort(),
  );
  expect(tries).toEqual(
    [
      [JSON.stringify({ numbers: [1, 2, 3, 4] }), 3],
      [JSON.stringify({ numbers: [9, 9, 9, 9] }), 2],
    ].sort(),
  );
  // The question closed, the students follow the teacher's scene again.
  await t.locator('details.class-card').getByRole('button', { name: 'Close the question' }).click();
  await t.evaluate(() => window.pipeline.setState({ projection: { perspective: { fovyDeg: 63 } } }));
  for (const s of [ada!, bo!])
    await expect.poll(() => s.page.evaluate(() => window.pipeline.getState().projection.perspective.fovyDeg)).toBe(63);
  // A tab opened now takes up that scene from the class.
  const t3 = await t.context().newPage();
  await t3.goto('/');
  await ready(t3);
  await expect(t3.locator('details.class-card')).toHaveAttribute('open', '');
  await t3.getByRole('button', { name: 'Drive it from this tab' }).click();
  await expect.poll(() => t3.evaluate(() => window.pipeline.getState().projection.perspective.fovyDeg)).toBe(63);
  await t3.close();
  for (const p of [teacher, ada!, bo!]) {
    expect(p.errors.filter((e) => !/WebSocket|ERR_CONNECTION|Failed to load resource/.test(e))).toEqual([]);
    await p.close();
  }
  await server.stop();
});

test('the teacher’s page says in words why a class could not start: too many classes from one address, a server that is full', async ({
  browser,
}) => {
  const dir = freshDir();
  const servers = [
    await startProcess({ CLASSROOM_DATA: dir, CLASSROOM_CLASSES_PER_MINUTE: '1' }),
    await startProcess({ CLASSROOM_DATA: freshDir(), CLASSROOM_MAX_CLASSES: '0' }),
  ];
  const first = await appIn(browser, { baseURL: servers[0]!.url });
  await ready(first.page);
  await first.page.evaluate(() => window.pipeline.classroom!.start());
  const second = await appIn(browser, { baseURL: servers[0]!.url });
  await ready(second.page);
  const card = second.page.locator('details.class-card');
  await expect(card).toHaveAttribute('open', '');
  await card.getByRole('button', { name: 'Start a class' }).click();
  await expect(card.locator('.class-status')).toHaveText(
    /^The class could not be started: this address has started as many classes as it may in a minute\. Try again in \d+ s\.$/,
  );
  await expect(card.getByRole('button', { name: 'Start a class' })).toBeVisible();
  const full = await appIn(browser, { baseURL: servers[1]!.url });
  await ready(full.page);
  const fullCard = full.page.locator('details.class-card');
  await expect(fullCard).toHaveAttribute('open', '');
  await fullCard.getByRole('button', { name: 'Start a class' }).click();
  await expect(fullCard.locator('.class-status')).toHaveText(
    /^The class could not be started: the classroom server holds as many classes as it may/,
  );
  for (const p of [first, second, full]) {
    expect(p.errors.filter((e) => !/Failed to load resource/.test(e))).toEqual([]);
    await p.close();
  }
  for (const s of servers) await s.stop();
});

test('the class sees its mistakes: the answers by verdict and mistake on the projector, the first answers or the latest, kept over a reload', async ({
  browser,
}) => {
  const { teacher, t, id } = await classStarted(browser);
  // A question that asks for NDC (the first such seed): clip coordinates given there are the division by w left out.
  const seed = [...Array(300).keys()].find((k) => makeExercise('compute', k, 2).space === 'ndc')!;
  const question = `compute:${seed}:2`;
  await t.evaluate((q) => window.pipeline.classroom!.ask(q), question);
  const state = (await t.evaluate(() => window.pipeline.getState())) as StateLike & { model: ModelId; probe: number };
  const ref = referenceTrace(state, [...vertexOf(modelById(state.model), state.probe)]);
  const [ndc, clip] = [ref.ndc!, ref.clip.slice(0, 3)];
  const { auth, stateless } = await classMessages(id);
  const answer = (numbers: number[]) => stateless(JSON.stringify({ type: 'answer', question, answer: { numbers } }));
  // Five students, a socket each: right; the clip coordinates twice; a random answer; the clip coordinates first, then right.
  const students = [[ndc], [clip], [clip], [[7, 7, 7]], [clip, ndc]].map((given, k) => ({
    auth: auth(`student/${String(k).repeat(22)}:S${k}`),
    answers: given.map(answer),
  }));
  const peer = await appIn(browser, { baseURL: CLASS });
  await studentsOnSockets(peer.page, students);
  const card = t.locator('details.class-card');
  await expect(card.locator('.class-answers-status')).toHaveText('5 answers.');
  const byMistake = () =>
    card
      .locator('.answer-mistakes li')
      .evaluateAll((li) =>
        li.map((l) => [
          l.querySelector('.answer-label')!.textContent,
          Number(l.querySelector('.answer-count')!.textContent),
        ]),
      );
  await expect.poll(byMistake).toEqual([
    ['right', 2],
    ['division by w missing', 2],
    ['other', 1],
  ]);
  // No name on the projector.
  await expect(card.locator('.class-names')).toBeHidden();
  await card.getByLabel('Which answers').selectOption('first');
  await expect.poll(byMistake).toEqual([
    ['right', 1],
    ['division by w missing', 3],
    ['other', 1],
  ]);
  await shot(t, 'class-mistakes');
  const entries = await t.evaluate(() => window.pipeline.classroom!.answers());
  expect(entries.find((e) => e.nickname === 'S4')).toMatchObject({
    correct: true,
    mistake: null,
    attempts: 2,
    first: { correct: false, mistake: 'no-division' },
  });
  expect(
    entries
      .filter((e) => e.mistake === 'no-division')
      .map((e) => e.nickname)
      .sort(),
  ).toEqual(['S1', 'S2']);
  // The teacher reloads: the first answers and the counts are the class's, on the server.
  await t.reload();
  await ready(t);
  await expect(card.locator('.class-answers-status')).toHaveText('5 answers.');
  await expect.poll(byMistake).toEqual([
    ['right', 2],
    ['division by w missing', 2],
    ['other', 1],
  ]);
  await card.getByLabel('Which answers').selectOption('first');
  await expect.poll(byMistake).toEqual([
    ['right', 1],
    ['division by w missing', 3],
    ['other', 1],
  ]);
  for (const p of [teacher, peer]) expect(p.errors).toEqual([]);
  await Promise.all([teacher.close(), peer.close()]);
});

test('students follow the teacher’s steps and how the world view shows them, and a class is asked where after a step and which order', async ({
  browser,
}) => {
  const { teacher, t, joinUrl } = await classStarted(browser);
  const student = await studentJoined(browser, joinUrl);
  const steps = [
    { kind: 'rotate', axis: 'z', deg: 90 },
    { kind: 'translate', by: [2, 0, 0] },
  ];
  expect(await t.evaluate((s) => window.pipeline.setState({ modeling: { steps: s } }), steps)).toEqual({ ok: true });
  expect(
    await t.evaluate(() => window.pipeline.setSession({ steps: { shown: true, reading: 'object', at: 1 } })),
  ).toEqual({
    ok: true,
  });
  await expect.poll(() => student.page.evaluate(() => window.pipeline.getState().modeling.steps)).toEqual(steps);
  await expect
    .poll(() => student.page.evaluate(() => window.pipeline.getSession().steps))
    .toMatchObject({ shown: true, reading: 'object', at: 1 });
  // Each step kind can be asked: every page poses it.
  for (const q of ['after-step:5:2', 'order:5:2']) {
    await t.evaluate((v) => window.pipeline.classroom!.ask(v), q);
    await expect(student.page.locator('.practice-prompt')).toHaveText(
      makeExercise(q.split(':')[0] as 'order', 5, 2).prompt,
    );
  }
  for (const p of [teacher, student]) expect(p.errors).toEqual([]);
  await Promise.all([teacher.close(), student.close()]);
});

test('students follow a scene of parts: the tree, the part in hand and a part’s edit come to every page; a class is asked the stack', async ({
  browser,
}) => {
  const { teacher, t, joinUrl } = await classStarted(browser);
  const student = await studentJoined(browser, joinUrl);
  // The car comes from the model menu: its models are a chunk the student's page loads before it takes the scene.
  await t.selectOption('#model-select', 'scene:car');
  const parts = () => student.page.evaluate(() => window.pipeline.getState().parts.map((p) => [p.name, p.parent]));
  await expect.poll(parts).toEqual([
    ['car', null],
    ['front left wheel', 0],
    ['front right wheel', 0],
    ['back left wheel', 0],
    ['back right wheel', 0],
  ]);
  // The teacher moves the car: the student's wheels follow, where three.js puts them.
  expect(
    await t.evaluate(() =>
      window.pipeline.setState({ part: 0, modeling: { steps: [{ kind: 'translate', by: [1, 0.45, 0] }] } }),
    ),
  ).toEqual({ ok: true });
  await expect
    .poll(() => student.page.evaluate(() => window.pipeline.getState().parts[0]!.modeling.steps))
    .toEqual([{ kind: 'translate', by: [1, 0.45, 0] }]);
  const s = (await student.page.evaluate(() => window.pipeline.getState())) as unknown as { parts: PartLike[] };
  await expect
    .poll(() => student.page.evaluate(() => window.pipeline.matrices({ part: 2 })!.model[0]![3]))
    .toBeCloseTo(threeWorldOfParts(s.parts)[2]![12]!, 9);
  expect(threeWorldOfParts(s.parts)[2]![12]).toBeCloseTo(2, 9);
  await t.evaluate(() => window.pipeline.classroom!.ask('stack:5:2'));
  await expect(student.page.locator('.practice-prompt')).toHaveText(makeExercise('stack', 5, 2).prompt);
  for (const p of [teacher, student]) expect(p.errors).toEqual([]);
  await Promise.all([teacher.close(), student.close()]);
});
