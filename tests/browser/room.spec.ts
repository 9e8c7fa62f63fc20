/**
 * A live class in a real room: the server as the README starts it (listening
 * on the network), the teacher's page on this computer (127.0.0.1), and the
 * students on a second device, a Chromium in a network namespace of the
 * test's own that reaches this machine only across a veth link
 * (secondDevice.ts), as a phone on the room's Wi-Fi does. Nothing is sent to
 * any address but loopback and that link: the server reads its interfaces,
 * the page offers them, and the test picks the link's.
 *
 * Students join by the QR code, by the join page's code and by the app's own
 * field; the teacher pauses the class and shows it one answer, and both are
 * kept through the teacher's reload.
 */
import { networkInterfaces } from 'node:os';
import AxeBuilder from '@axe-core/playwright';
import { chromium, type Browser, type Page } from '@playwright/test';
import { test, expect, ready, settle, frames, shot, findColor, qrText } from './fixtures';
import { freshDir, startProcess, type ServerProcess } from '../unit/classroomProcess';
import { makeSecondDevice, type SecondDevice } from './secondDevice';
import { referenceTrace, type StateLike } from './reference';
import { modelById, vertexOf, type ModelId } from '../../src/core/models/models';
import config from '../../playwright.config';

test.describe.configure({ mode: 'serial' });

let device: SecondDevice;
let server: ServerProcess;
/** Where the server keeps its classes: the same folder when it is started again. */
const data = freshDir();
/** The student's browser, in the device's namespace. */
let phone: Browser;
/** The teacher's page, on 127.0.0.1, and the class's join link and code as the card gives them. */
let t: Page;
let join = '';
let code = '';
const errors: string[] = [];

/** A page in a browser, every console error kept (a refused code's 404 is a "Failed to load resource": allowed). */
async function pageIn(browser: Browser, viewport = { width: 390, height: 844 }): Promise<Page> {
  const page = await (await browser.newContext({ viewport })).newPage();
  page.on('console', (m) => m.type() === 'error' && !/Failed to load resource/.test(m.text()) && errors.push(m.text()));
  page.on('pageerror', (e) => errors.push(e.message));
  return page;
}

/** Drop the browser's own log lines of refused connections to the class's socket since `from` (a server stopped on purpose). */
function forgiveRefusals(from: number): void {
  const refused = /^WebSocket connection to '.*\/classroom\/ws' failed: .*ERR_CONNECTION_REFUSED$/;
  errors.splice(from, errors.length - from, ...errors.slice(from).filter((e) => !refused.test(e)));
}

/** The QR code in `page`'s class card, read back from its pixels. */
const cardQr = (page: Page) => qrText(page, page.locator('details.class-card .class-qr svg'));

/** Students on the second device, each a page of its own that opened the join link and is in the class. */
async function studentsIn(viewports: { width: number; height: number }[]): Promise<Page[]> {
  const pages = [];
  for (const viewport of viewports) {
    const s = await pageIn(phone, viewport);
    await s.goto(join);
    await ready(s);
    await expect(s.locator('details.class-card .class-status')).toHaveText('In the class.');
    pages.push(s);
  }
  return pages;
}

test.beforeAll(async () => {
  device = makeSecondDevice();
  // The README's command: no HOST, so the server's own default (the network).
  server = await startProcess({ HOST: '', CLASSROOM_DATA: data, CLASSROOM_CLASSES_PER_MINUTE: '100' });
  phone = await chromium.launch({ ...config.use?.launchOptions, executablePath: device.chromium });
});
test.afterAll(async () => {
  await phone?.close();
  await server?.stop();
  device?.remove();
  expect(errors, 'console errors in the pages').toEqual([]);
});

test('the server listens on the network and says where; the teacher’s QR code, from 127.0.0.1, opens on a student’s device', async ({
  browser,
}) => {
  test.setTimeout(120_000);
  // It prints every address of this machine's that students can use, the link's among them, as Vite does.
  const printed = server.stdout();
  expect(printed).toContain(`Local:   http://127.0.0.1:${server.port}/`);
  // (Less the links of other runs' devices, which come and go while this one runs: `--repeat-each` runs two at once.)
  const others = (name: string, list: { address: string }[]) =>
    /^pvh/.test(name) && !list.some((i) => i.address === device.hostAddress);
  const ours = Object.entries(networkInterfaces()).flatMap(([name, list]) =>
    others(name, list ?? [])
      ? []
      : (list ?? []).filter((i) => !i.internal && i.family === 'IPv4').map((i) => i.address),
  );
  expect(ours).toContain(device.hostAddress);
  for (const a of ours) expect(printed).toContain(`Network: http://${a}:${server.port}/`);
  expect(printed).not.toContain('Network: none');

  t = await pageIn(browser, { width: 1280, height: 720 });
  await t.goto(`${server.url}/`);
  await ready(t);
  const card = t.locator('details.class-card');
  // On a classroom server the card is open: start a class, or join one.
  await expect(card).toHaveAttribute('open', '');
  await card.getByRole('button', { name: 'Start a class' }).click();
  await expect(card.locator('.class-code')).toHaveText(/^Class code [0-9A-HJKMNP-TV-Z]{3} [0-9A-HJKMNP-TV-Z]{3}$/);
  code = (await t.evaluate(() => window.pipeline.classroom!.status().code))!;
  // This machine has more than one address students could use: the card offers them all and the test takes the link's.
  const choice = card.getByLabel('Students join at');
  // (The card asks the server for its addresses when the class starts: wait for its answer.)
  await expect(choice.locator('option')).not.toHaveCount(0);
  const offered = (await choice.locator('option').allTextContents()).filter(
    (o) => !/\(pvh/.test(o) || o.startsWith(`${device.hostAddress}:`),
  );
  expect(offered.length).toBe(ours.length);
  for (const a of ours) expect(offered.some((o) => o.startsWith(`${a}:${server.port}`))).toBe(true);
  if (ours.length > 1) await choice.selectOption(`http://${device.hostAddress}:${server.port}`);
  else await expect(choice).toBeHidden();
  await expect(card.locator('.class-link')).toHaveValue(
    new RegExp(`^http://${device.hostAddress.replace(/\./g, '\\.')}:${server.port}/#class=[\\w-]{22}$`),
  );
  await expect(card.locator('.class-how')).toHaveText(
    `Students: scan the QR code, or open http://${device.hostAddress}:${server.port}/join and type the code.`,
  );
  await expect(card.locator('.class-warning')).toBeHidden();
  // The QR code, read back from its pixels, is the join link at the link's address: not loopback, one of this machine's.
  join = await card.locator('.class-link').inputValue();
  await expect.poll(() => cardQr(t)).toBe(join);
  const host = new URL(join).hostname;
  expect(host).not.toMatch(/^(127\.|localhost$|\[::1\]$)/);
  expect(ours).toContain(host);
  await shot(card, 'room-teacher-card');

  // The student's device opens it, joins and follows.
  const s = await pageIn(phone);
  await s.goto(join);
  await ready(s);
  await expect(s.locator('details.class-card .class-status')).toHaveText('In the class.');
  await expect(t.locator('details.class-card .class-count')).toHaveText('1 student connected');
  await t.evaluate(() => window.pipeline.setState({ projection: { perspective: { fovyDeg: 41 } } }));
  await expect.poll(() => s.evaluate(() => window.pipeline.getState().projection.perspective.fovyDeg)).toBe(41);
  await shot(s, 'room-student-phone');
  await s.context().close();
});

test('a student joins by typing the code on the join page, in any case and with a space; a wrong code is told so', async () => {
  const s = await pageIn(phone);
  await s.goto(`http://${device.hostAddress}:${server.port}/join`);
  // (/join is the page at /join/, so that its relative addresses hold.)
  await expect(s).toHaveURL(`http://${device.hostAddress}:${server.port}/join/`);
  const field = s.getByLabel('Class code');
  await expect(field).toBeFocused();
  const said = s.locator('.join-code-said');
  // A code that is no class's (of the alphabet, so only the server can tell), then one too short, then nothing.
  const other = code.startsWith('Z') ? 'YYYYYY' : 'ZZZZZZ';
  await field.fill(other.toLowerCase());
  await field.press('Enter');
  await expect(said).toHaveText(
    'No class has this code. Check it against the teacher’s screen: the class may have ended.',
  );
  await expect(field).toHaveAttribute('aria-invalid', '');
  await field.fill('ab1');
  await s.getByRole('button', { name: 'Join' }).click();
  await expect(said).toHaveText('A class code has 6 letters and digits. Check it against the teacher’s screen.');
  await field.fill('');
  await field.press('Enter');
  await expect(said).toHaveText('Type the class code from the teacher’s screen: 6 letters and digits.');
  await shot(s, 'room-join-wrong');
  // The code as a student types it off the projector: mixed case, a space in the middle, an O for a 0 and an I for a 1.
  const typed = `${code.slice(0, 3).toLowerCase()} ${code.slice(3)}`.replace(/0/g, 'O').replace(/1/g, 'i');
  await field.fill(typed);
  await field.press('Enter');
  await expect(s).toHaveURL(new RegExp(`^http://${device.hostAddress.replace(/\./g, '\\.')}:${server.port}/#class=`));
  await ready(s);
  await expect(s.locator('details.class-card .class-status')).toHaveText('In the class.');
  await expect.poll(() => s.evaluate(() => window.pipeline.getState().projection.perspective.fovyDeg)).toBe(41);
  await s.context().close();
});

test('a student joins from the app’s own start page on the classroom server, with the card’s field', async () => {
  const s = await pageIn(phone);
  await s.goto(`http://${device.hostAddress}:${server.port}/`);
  await ready(s);
  const card = s.locator('details.class-card');
  await expect(card).toHaveAttribute('open', '');
  const field = card.getByLabel('Or join a class with its code');
  await field.fill(` ${code.toLowerCase()} `);
  await field.press('Enter');
  await expect(card.locator('.class-status')).toHaveText('In the class.');
  await expect(field).toBeHidden();
  await expect.poll(() => s.evaluate(() => window.pipeline.getState().projection.perspective.fovyDeg)).toBe(41);
  await s.context().close();
});

/** axe-core's findings on a page, in short. */
async function violations(page: Page) {
  const r = await new AxeBuilder({ page }).analyze();
  return r.violations.map((v) => ({
    id: v.id,
    help: v.help,
    nodes: v.nodes.slice(0, 5).map((n) => n.target.join(' ')),
  }));
}

test('the join page works on a phone by keyboard alone and with a screen reader, in every theme', async () => {
  const s = await pageIn(phone);
  for (const theme of ['light', 'dark', 'projector']) {
    await s.goto(`http://${device.hostAddress}:${server.port}/join/?theme=${theme}`);
    const field = s.getByRole('textbox', { name: 'Class code' });
    await expect(field).toBeFocused();
    // A wrong code, typed and sent with Enter alone: the message is the field's description, so a screen reader says it there.
    await s.keyboard.type('zzz zzz');
    await s.keyboard.press('Enter');
    await expect(field).toHaveAccessibleDescription(/^No class has this code/);
    await expect(s.locator('.join-code-said')).toHaveRole('status');
    await shot(s, `room-join-${theme}`);
    expect(await violations(s), theme).toEqual([]);
    // The field and Join are finger-sized, and the page is no wider than the phone.
    for (const el of [field, s.getByRole('button', { name: 'Join' })])
      expect((await el.boundingBox())!.height).toBeGreaterThanOrEqual(44);
    expect(await s.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(390);
  }
  // Tab from the field reaches Join, then the link to the visualizer alone.
  await s.getByRole('textbox', { name: 'Class code' }).focus();
  await s.keyboard.press('Tab');
  await expect(s.getByRole('button', { name: 'Join' })).toBeFocused();
  await s.keyboard.press('Tab');
  await expect(s.getByRole('link', { name: 'Open the visualizer without a class' })).toBeFocused();
  await s.context().close();
});

test('a teacher on a real host name keeps it; a server on this computer only says that students cannot join, and how to fix it', async () => {
  // A host name for this machine's loopback, in the teacher's browser alone: as a page behind a real name.
  const named = await chromium.launch({
    ...config.use?.launchOptions,
    args: [...(config.use?.launchOptions?.args ?? []), '--host-resolver-rules=MAP class.test 127.0.0.1'],
  });
  const local = await startProcess({ HOST: '', CLASSROOM_DATA: freshDir() }, undefined, ['--local']);
  try {
    const p = await pageIn(named, { width: 1280, height: 720 });
    const asked: string[] = [];
    p.on('request', (r) => asked.push(new URL(r.url()).pathname));
    await p.goto(`http://class.test:${server.port}/`);
    await ready(p);
    const card = p.locator('details.class-card');
    await card.getByRole('button', { name: 'Start a class' }).click();
    await expect(card.locator('.class-link')).toHaveValue(
      new RegExp(`^http://class\\.test:${server.port}/#class=[\\w-]{22}$`),
    );
    await expect(card.locator('.class-how')).toHaveText(
      `Students: scan the QR code, or open http://class.test:${server.port}/join and type the code.`,
    );
    await expect(card.getByLabel('Students join at')).toBeHidden();
    await expect(card.locator('.class-warning')).toBeHidden();
    expect(asked).not.toContain('/classroom/addresses');
    await p.evaluate(() => window.pipeline.classroom!.status().code);

    const l = await pageIn(named, { width: 1280, height: 720 });
    await l.goto(`${local.url}/`);
    await ready(l);
    const lcard = l.locator('details.class-card');
    await lcard.getByRole('button', { name: 'Start a class' }).click();
    await expect(lcard.locator('.class-warning')).toHaveText(
      'Students’ devices cannot join: the classroom server listens on this computer only (it was started with --local or HOST=127.0.0.1). Stop it and start it again with npm run classroom.',
    );
    await expect(lcard.locator('.class-link')).toHaveValue(new RegExp(`^${local.url}/#class=`));
    await shot(lcard, 'room-local-only');
    expect(await violations(l)).toEqual([]);
  } finally {
    await named.close();
    await local.stop();
  }
});

/** What a student's input could change: the scene, the display, the probe, the views' cameras. */
const observed = (page: Page) =>
  page.evaluate(() => ({
    state: JSON.stringify(window.pipeline.getState()),
    display: JSON.stringify(window.pipeline.getView()),
    cameras: [...document.querySelectorAll<HTMLElement>('.view-surface')].map((v) => v.dataset.observerFromSpace),
    focused: document.activeElement?.className ?? '',
  }));

/** A student's click on a vertex, a drag across a view, the wheel and keys. */
async function tryEverything(s: Page): Promise<void> {
  const box = (await s.locator('.view[data-space="object"] .view-surface').boundingBox())!;
  const [cx, cy] = [box.x + box.width / 2, box.y + box.height / 2];
  await s.mouse.click(cx, cy);
  await s.mouse.move(cx, cy);
  await s.mouse.down();
  await s.mouse.move(cx + 80, cy + 40, { steps: 5 });
  await s.mouse.up();
  await s.mouse.wheel(0, -300);
  for (const key of ['Tab', 'Tab', 'Enter', '2', 'Home', 'ArrowLeft', 'p', 'Control+z']) await s.keyboard.press(key);
}

test('the teacher pauses the class: every student’s page shows “Eyes on the teacher” and takes no input, through the teacher’s reload and the server’s restart, until it resumes', async () => {
  test.setTimeout(120_000);
  const s = (await studentsIn([{ width: 1024, height: 768 }]))[0]!;
  // The student stops following: a change of theirs would then stay theirs, so a pause is the only thing that stops it.
  await s.locator('details.class-card').getByLabel('Follow the teacher').uncheck();
  const card = t.locator('details.class-card');
  await card.getByRole('button', { name: 'Pause the class' }).click();
  await expect(card.locator('.class-paused-note')).toHaveText(/The class is paused/);
  const sheet = s.getByRole('dialog', { name: 'Eyes on the teacher' });
  await expect(sheet).toBeVisible();
  expect(await s.evaluate(() => window.pipeline.classroom!.status().paused)).toBe(true);
  await settle(s);
  await shot(s, 'room-paused');
  expect(await violations(s)).toEqual([]);
  const before = await observed(s);
  await tryEverything(s);
  // (Three frames: a change that came through would be drawn, its camera written, by then.)
  await frames(s, 3);
  const after = await observed(s);
  expect(after.state).toBe(before.state);
  expect(after.cameras).toEqual(before.cameras);
  expect(after.display).toBe(before.display);

  // The teacher reloads: the class is still paused, and so is the student's page; a student who joins now is paused too.
  await t.reload();
  await ready(t);
  // (And the card keeps the address the teacher chose for the QR code.)
  await expect(card.locator('.class-link')).toHaveValue(join);
  await expect(card.getByRole('button', { name: 'Resume the class' })).toBeVisible();
  await expect(sheet).toBeVisible();
  const late = await pageIn(phone);
  await late.goto(join);
  await ready(late);
  await expect(late.getByRole('dialog', { name: 'Eyes on the teacher' })).toBeVisible();
  // The server is stopped and started again: the class is still paused, for the teacher who reloads and a student who joins.
  const downFrom = errors.length;
  await server.stop();
  server = await startProcess({ HOST: '', CLASSROOM_DATA: data, CLASSROOM_CLASSES_PER_MINUTE: '100' }, server.port);
  await expect(t.locator('details.class-card .class-status')).toHaveText(/Your class is on/, { timeout: 30_000 });
  await t.reload();
  await ready(t);
  await expect(card.getByRole('button', { name: 'Resume the class' })).toBeVisible();
  const later = await pageIn(phone);
  await later.goto(join);
  await ready(later);
  await expect(later.getByRole('dialog', { name: 'Eyes on the teacher' })).toBeVisible();
  await later.context().close();
  for (const p of [s, late])
    await expect(p.locator('details.class-card .class-status')).toHaveText('In the class.', { timeout: 30_000 });
  // (A page that tried to reconnect while the server was down was refused, and the browser logs each refusal itself:
  // that is the restart, not a fault of the page. Any other error stays.)
  forgiveRefusals(downFrom);

  // Resumed: the sheet goes, and the same input changes the student's page again (so the check above could fail).
  await card.getByRole('button', { name: 'Resume the class' }).click();
  await expect(sheet).toBeHidden();
  await expect(late.getByRole('dialog', { name: 'Eyes on the teacher' })).toBeHidden();
  expect(await s.evaluate(() => window.pipeline.classroom!.status().paused)).toBe(false);
  await tryEverything(s);
  await frames(s, 3);
  const resumed = await observed(s);
  expect(resumed.cameras).not.toEqual(before.cameras);
  for (const p of [s, late]) await p.context().close();
});

test('the teacher shows the class one answer, without its name: on the projector and every student’s page, through a reload, until it is cleared', async () => {
  test.setTimeout(120_000);
  const [ada, bo] = (await studentsIn([
    { width: 1024, height: 768 },
    { width: 1024, height: 768 },
  ])) as [Page, Page];
  await ada.locator('details.class-card').getByLabel('Your name for the teacher (optional)').fill('Ada');
  await ada.locator('details.class-card').getByRole('button', { name: 'Set my name' }).click();
  await expect(ada.locator('details.class-card .class-status')).toHaveText('In the class.');
  await t.evaluate(() => window.pipeline.classroom!.ask('pixel:4242:2'));
  for (const s of [ada, bo])
    await expect.poll(() => s.evaluate(() => window.pipeline.practice!.state().active)).toBe(true);
  // Ada's answer is a pixel off the right one (the reference: gl-matrix and three.js on the scene posed); Bo's is right.
  const posed = (await ada.evaluate(() => window.pipeline.getState())) as unknown as StateLike & { model: ModelId };
  const vertex = await ada.evaluate(() => window.pipeline.practice!.state().exercise!.vertex);
  const [rx, ry] = referenceTrace(posed, [...vertexOf(modelById(posed.model), vertex)]).screen!;
  const given = [Math.round(rx! + 120), Math.round(ry! - 90)] as const;
  await ada.evaluate((n) => window.pipeline.practice!.answer({ numbers: n }), [...given]);
  await bo.evaluate((n) => window.pipeline.practice!.answer({ numbers: n }), [rx!, ry!]);
  await expect.poll(() => t.evaluate(() => window.pipeline.classroom!.answers().length)).toBe(2);
  const entries = await t.evaluate(() => window.pipeline.classroom!.answers());
  const adas = entries.find((e) => e.nickname === 'Ada')!;
  expect(adas.id).toMatch(/^a[0-9a-z]+$/);
  expect(new Set(entries.map((e) => e.id)).size).toBe(2);

  // The teacher picks Ada's among the answers, listed without names, and shows it.
  const card = t.locator('details.class-card');
  const pick = card.getByLabel('One answer:');
  const options = await pick.locator('option').allTextContents();
  expect(options.join(' ')).not.toContain('Ada');
  await pick.selectOption(adas.id);
  await card.getByRole('button', { name: 'Show it to the class' }).click();
  const words = `x = ${given[0]} px, y = ${given[1]} px`;
  const shownOn = async (p: Page) => {
    const box = p.locator('details.class-card .class-shown');
    await expect(box).toBeVisible();
    await expect(box.locator('.class-shown-answer')).toHaveText(words);
    await expect(box).not.toContainText('Ada');
  };
  for (const p of [t, ada, bo]) await shownOn(p);
  await expect(ada.locator('details.class-card .class-shown').getByRole('button')).toHaveCount(0);

  // On a student's page the pixel is a ring in the screen view, where the answer's window pixel is drawn.
  await bo.bringToFront();
  await settle(bo);
  const ringAt = async (p: Page) => {
    const surface = p.locator('.view[data-space="screen"] .view-surface');
    const m = (await surface.getAttribute('data-observer-from-space'))!.split(' ').map(Number);
    const [x, y, w] = [0, 1, 3].map((r) => m[r]! * given[0] + m[4 + r]! * given[1] + m[12 + r]!) as [
      number,
      number,
      number,
    ];
    const box = (await surface.boundingBox())!;
    const png = await surface.screenshot();
    return {
      want: { x: ((x / w + 1) / 2) * box.width, y: ((1 - y / w) / 2) * box.height },
      found: await findColor(p, png, '#9333ea', 40),
    };
  };
  const ring = await ringAt(bo);
  expect(ring.found.count, 'the ring of the answer shown').toBeGreaterThan(60);
  expect(Math.hypot(ring.found.x - ring.want.x, ring.found.y - ring.want.y)).toBeLessThan(4);
  await shot(bo, 'room-shown-student');

  // The teacher reloads: the answer is still shown, there and on the students' pages.
  await t.reload();
  await ready(t);
  for (const p of [t, ada, bo]) await shownOn(p);
  await shot(t, 'room-shown-teacher');
  // Cleared: gone from every page, the ring too.
  await card.getByRole('button', { name: 'Stop showing it' }).click();
  for (const p of [t, ada, bo]) await expect(p.locator('details.class-card .class-shown')).toBeHidden();
  await bo.bringToFront();
  await settle(bo);
  expect((await ringAt(bo)).found.count).toBe(0);
  for (const p of [ada, bo]) await p.context().close();
});

test('for a set-up question the teacher shows the class one student’s scene: every page’s views show it and the students’ pages hold still, then each page’s own scene comes back', async () => {
  test.setTimeout(120_000);
  const [ada, bo] = (await studentsIn([
    { width: 1280, height: 720 },
    { width: 1024, height: 768 },
  ])) as [Page, Page];
  await t.evaluate(() => window.pipeline.classroom!.ask('setup:5150:2'));
  const fovy = (p: Page) => p.evaluate(() => window.pipeline.getState().projection.perspective.fovyDeg);
  for (const s of [ada, bo])
    await expect.poll(() => s.evaluate(() => window.pipeline.practice!.state().exercise?.kind)).toBe('setup');
  const teacherOwn = await fovy(t);
  // Each sets up a scene of their own (a field of view of their own choosing) and checks it.
  for (const [s, deg] of [
    [ada, 33],
    [bo, 71],
  ] as const) {
    await s.evaluate((d) => window.pipeline.setState({ projection: { perspective: { fovyDeg: d } } }), deg);
    await s.evaluate(() => window.pipeline.practice!.answer({ scene: true }));
  }
  await expect.poll(() => t.evaluate(() => window.pipeline.classroom!.answers().length)).toBe(2);
  const card = t.locator('details.class-card');
  const pick = card.getByLabel('One answer:');
  const scenes = await t.evaluate(() =>
    window.pipeline
      .classroom!.answers()
      .map((a) => [
        a.id,
        (a.answer as { params: { projection: { perspective: { fovyDeg: number } } } }).params.projection.perspective
          .fovyDeg,
      ]),
  );
  const adas = scenes.find(([, d]) => d === 33)![0] as string;
  await pick.selectOption(adas);
  await card.getByRole('button', { name: 'Show it to the class' }).click();
  // Every page's views show Ada's scene; the students' pages say so and take no input meanwhile.
  for (const p of [t, ada, bo]) await expect.poll(() => fovy(p)).toBe(33);
  const banner = bo.getByRole('dialog', { name: 'One student’s scene' });
  await expect(banner).toBeVisible();
  await expect(bo.locator('details.class-card .class-shown-answer')).toHaveText('a scene: the views show it');
  await bo.bringToFront();
  await settle(bo);
  await shot(bo, 'room-shown-scene');
  const before = await observed(bo);
  await tryEverything(bo);
  await frames(bo, 3);
  expect((await observed(bo)).state).toBe(before.state);
  expect((await observed(bo)).cameras).toEqual(before.cameras);
  // Cleared: each page has its own scene again, and the students' pages take input.
  await card.getByRole('button', { name: 'Stop showing it' }).click();
  await expect.poll(() => fovy(bo)).toBe(71);
  await expect.poll(() => fovy(ada)).toBe(33);
  await expect.poll(() => fovy(t)).toBe(teacherOwn);
  await expect(banner).toBeHidden();
  await card.getByRole('button', { name: 'Close the question' }).click();
  for (const p of [ada, bo]) await p.context().close();
});

test('a class that ends while paused lets its students go: their pages take input again', async () => {
  const s = (await studentsIn([{ width: 1024, height: 768 }]))[0]!;
  await t.evaluate(() => window.pipeline.classroom!.pause());
  const sheet = s.getByRole('dialog', { name: 'Eyes on the teacher' });
  await expect(sheet).toBeVisible();
  await t.locator('details.class-card').getByRole('button', { name: 'End the class' }).click();
  await expect(s.locator('details.class-card .class-status')).toHaveText(
    'The class has ended: this page is yours again.',
  );
  await expect(sheet).toBeHidden();
  expect(await s.evaluate(() => document.getElementById('app')!.inert)).toBe(false);
  const before = await observed(s);
  await tryEverything(s);
  await frames(s, 3);
  expect((await observed(s)).cameras).not.toEqual(before.cameras);
  await s.context().close();
});
