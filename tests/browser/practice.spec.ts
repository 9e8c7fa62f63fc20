/**
 * Practice in the browser, as a student does it: a set opened from its link,
 * done by keyboard alone (a wrong answer told what is off, a hint, a bad
 * number, "Show me", a right one), the summary, progress kept over a reload,
 * leaving gives the scene back; a broken link says so. The right answers
 * come from the reference (gl-matrix and three.js), never from the page.
 */
import AxeBuilder from '@axe-core/playwright';
import { test, expect, ready, settle, shot, pixelStats, writeTeapotObj, appIn, clickWindowPixel } from './fixtures';
import { askedIn, fittedByHand, referenceMatrices, referenceTrace, rows, type StateLike } from './reference';
import { modelById, vertexOf, type ModelId } from '../../src/core/models/models';
import { makeExercise } from '../../src/core/practice/exercise';

const SET = 'set:compute,clipped,matrix:3:2:4242';

async function exerciseVertex(page: import('@playwright/test').Page): Promise<number> {
  const text = await page.locator('.practice-prompt').textContent();
  const m = /Vertex (\d+)|vertex (\d+)/.exec(text ?? '');
  if (!m) throw new Error(`no vertex in the prompt “${text}”`);
  return Number(m[1] ?? m[2]);
}

test('a practice set by keyboard alone: told what is off, a hint, a bad number, shown, right, a summary kept over a reload', async ({
  app,
}) => {
  const before = await app.evaluate(() => window.pipeline.getState());
  await app.goto(`/#practice=${SET}`);
  await ready(app);
  const card = app.locator('.practice');
  await expect(card).toBeVisible();
  await expect(app.locator('.practice-where')).toHaveText(/Exercise 1 of 3 · level 2/);
  // The panel's other cards, which would give the answer away, are hidden.
  await expect(app.locator('.probe-panel')).toBeHidden();

  // 1 · compute: the first field has the focus.
  const state = (await app.evaluate(() => window.pipeline.getState())) as StateLike & { model: ModelId; probe: number };
  const k = await exerciseVertex(app);
  expect(state.probe).toBe(k);
  const prompt = (await app.locator('.practice-prompt').textContent())!;
  const want = askedIn(prompt, referenceTrace(state, [...vertexOf(modelById(state.model), k)]));
  const inputs = card.locator('.practice-number input');
  await expect(inputs).toHaveCount(want.length);
  await expect(inputs.first()).toBeFocused();
  const typeAll = async (values: string[]) => {
    await inputs.first().focus();
    for (const [i, v] of values.entries()) {
      await app.keyboard.press('Control+A');
      await app.keyboard.type(v);
      if (i < values.length - 1) await app.keyboard.press('Tab');
    }
    await app.keyboard.press('Enter');
  };
  // A letter: the field says so, nothing is checked.
  await typeAll(want.map((v, i) => (i === 0 ? 'abc' : String(v))));
  await expect(card.locator('#practice-e0')).toContainText('is not a number');
  await expect(app.locator('.practice-verdict')).toHaveText('');
  // One component off by 1: the verdict names it and says which way, never by how much.
  await typeAll(want.map((v, i) => String(i === 0 ? v + 1 : v)));
  await expect(app.locator('.practice-verdict')).toHaveText(
    /^x is too large; .* (is|are) right \(each within ±[\d.]+ is right\)\.$/,
  );
  await expect(app.locator('.practice-next')).toBeDisabled();
  // A hint: the first step of the worked arithmetic.
  await app.getByRole('button', { name: 'Hint' }).focus();
  await app.keyboard.press('Enter');
  await expect(app.locator('.practice-hints > li')).toHaveCount(1);
  await expect(app.locator('.practice-hints > li').first()).toContainText('Modeling');
  // The right numbers (rounded as a student would write them).
  await typeAll(want.map((v) => v.toFixed(4)));
  await expect(app.locator('.practice-verdict')).toHaveText('Right.');
  await shot(app, 'practice-compute-right');
  await app.locator('.practice-next').focus();
  await app.keyboard.press('Enter');

  // 2 · clipped: shown (recorded, not punished).
  await expect(app.locator('.practice-where')).toHaveText(/Exercise 2 of 3/);
  await expect(card.locator('.practice-choice input[type=radio]')).toHaveCount(8);
  await app.getByRole('button', { name: 'Show me' }).focus();
  await app.keyboard.press('Enter');
  await expect(app.locator('.practice-verdict')).toHaveText(/^The answer: (kept|cut by)/);
  await app.locator('.practice-next').focus();
  await app.keyboard.press('Enter');

  // 3 · which matrix: the option that is the reference M_projection, chosen with the arrow keys.
  await expect(app.locator('.practice-where')).toHaveText(/Exercise 3 of 3/);
  const s3 = (await app.evaluate(() => window.pipeline.getState())) as StateLike;
  const P = rows(referenceMatrices(s3).projection).map((r) => r.map((v) => Number(v.toFixed(3)) + 0));
  const tables = await card
    .locator('.practice-matrix')
    .evaluateAll((ts) =>
      ts.map((t) =>
        [...t.querySelectorAll('tr')].map((tr) =>
          [...tr.querySelectorAll('td')].map((td) => Number(td.textContent!.replace('−', '-'))),
        ),
      ),
    );
  expect(tables).toHaveLength(4);
  const right = tables.findIndex((m) => m.every((r, i) => r.every((v, j) => Math.abs(v - P[i]![j]!) < 2e-3)));
  expect(right).toBeGreaterThanOrEqual(0);
  await card.locator('.practice-choice input[type=radio]').first().focus();
  await app.keyboard.press('Space');
  for (let i = 0; i < right; i++) await app.keyboard.press('ArrowDown');
  await app.keyboard.press('Enter');
  await expect(app.locator('.practice-verdict')).toHaveText('Right.');
  await shot(app, 'practice-matrix-right');
  await app.locator('.practice-next').focus();
  await app.keyboard.press('Enter');

  // The summary: 2 of 3 right (the shown one is not counted), the hint listed.
  const summary = app.locator('.practice-summary');
  await expect(summary).toContainText('2 of 3 right');
  await expect(summary).toContainText('1. compute');
  await expect(summary).toContainText('1 hint');
  await expect(summary).toContainText('2. clipped');
  await expect(summary).toContainText('shown');
  await shot(app, 'practice-summary');

  // Progress is kept in this browser: a reload comes back to the summary.
  await app.reload();
  await ready(app);
  await expect(app.locator('.practice-summary')).toContainText('2 of 3 right');

  // Leaving gives the scene and all six views back.
  await app.getByRole('button', { name: 'Leave practice' }).click();
  await expect(card).toBeHidden();
  await expect(app.locator('.probe-panel')).toBeVisible();
  await settle(app);
  expect(new URL(app.url()).hash).toBe('');
  expect(await app.evaluate(() => window.pipeline.getState())).toEqual(before);
});

test('a broken practice link says what is wrong next to where the exercise would be, and the page works on', async ({
  app,
}) => {
  await app.goto('/#practice=set:compute,foo:3:2:1');
  await ready(app);
  await expect(app.locator('.practice-prompt')).toContainText('not foo');
  await expect(app.locator('.practice-answer')).toBeHidden();
  const r = await app.evaluate(() => window.pipeline.setState({ probe: 3 }));
  expect(r).toMatchObject({ ok: true });
});

test('on a phone, a practice link shows the question, its fields and Check together, the first field ready to type in; Next does it again', async ({
  browser,
}) => {
  const { page, errors, close } = await appIn(browser, {
    viewport: { width: 390, height: 844 },
    hasTouch: true,
    isMobile: true,
  });
  await page.goto('/#practice=set:compute,clipped:2:2:4242');
  await ready(page);
  const inSight = () =>
    page.evaluate(() => {
      const outside = (sel: string) => {
        const r = document.querySelector(sel)!.getBoundingClientRect();
        return r.height > 0 && r.top >= -0.5 && r.bottom <= innerHeight + 0.5
          ? null
          : `${sel} at ${Math.round(r.top)}–${Math.round(r.bottom)} of ${innerHeight}`;
      };
      return ['.practice-where', '.practice-prompt', '.practice-fields', '.practice-check']
        .map(outside)
        .filter(Boolean);
    });
  await expect.poll(inSight).toEqual([]);
  await expect(page.locator('.practice-number input').first()).toBeFocused();
  await shot(page, 'practice-phone');
  // The first answer, right (from the reference), then Next: the next question in sight the same way.
  const state = (await page.evaluate(() => window.pipeline.getState())) as StateLike & { model: ModelId };
  const prompt = (await page.locator('.practice-prompt').textContent())!;
  const want = askedIn(
    prompt,
    referenceTrace(state, [...vertexOf(modelById(state.model), await exerciseVertex(page))]),
  );
  const fields = page.locator('.practice-number input');
  await expect(fields).toHaveCount(want.length);
  for (const [i, v] of want.entries()) await fields.nth(i).fill(v.toFixed(4));
  await page.locator('.practice-check').click();
  await expect(page.locator('.practice-verdict')).toHaveAttribute('data-correct', 'true');
  await page.evaluate(() => scrollTo(0, 0));
  await page.locator('.practice-next').click();
  await expect(page.locator('.practice-where')).toHaveText(/Exercise 2 of 2/);
  await expect.poll(inSight).toEqual([]);
  expect(errors).toEqual([]);
  await close();
});

for (const theme of ['light', 'projector'])
  test(`axe: no violations in a practice set, in the ${theme} theme (a number question, an error shown, a choice, a repair with a bad cell, a set-up)`, async ({
    app,
  }) => {
    await app.goto(`/?theme=${theme}#practice=set:compute,matrix,repair,setup:4:3:${theme === 'light' ? 77 : 78}`);
    await ready(app);
    await app.reload(); // (the hash alone does not reload; the theme comes with the page)
    await ready(app);
    await expect(app.locator('.practice-number input').first()).toBeVisible();
    await app.locator('.practice-number input').first().fill('x');
    await app.keyboard.press('Enter');
    await expect(app.locator('#practice-e0')).not.toHaveText('');
    await settle(app);
    const found = async () =>
      (await new AxeBuilder({ page: app }).analyze()).violations.map(
        (v) =>
          `${v.id}: ${v.nodes
            .slice(0, 3)
            .map((n) => n.target.join(' '))
            .join(', ')}`,
      );
    expect(await found()).toEqual([]);
    await app.getByRole('button', { name: 'Show me' }).click();
    await app.locator('.practice-next').click();
    await expect(app.locator('.practice-matrix')).toHaveCount(4);
    expect(await found()).toEqual([]);
    await app.getByRole('button', { name: 'Show me' }).click();
    await app.locator('.practice-next').click();
    await app.locator('.practice-cell:not([readonly])').first().fill('y');
    await app.keyboard.press('Enter');
    await expect(app.locator('#practice-repair-error')).not.toHaveText('');
    await settle(app);
    expect(await found()).toEqual([]);
    await shot(app, `practice-repair-${theme}`);
    await app.getByRole('button', { name: 'Show me' }).click();
    await app.locator('.practice-next').click();
    await expect(app.locator('.practice-prompt')).toContainText(/plane|pixel|wide/);
    await settle(app);
    expect(await found()).toEqual([]);
    await app.getByRole('button', { name: 'Leave practice' }).click();
  });

test('pipeline.practice: a script (or a slide deck) starts a set, answers, goes on and gets the summary; bad answers change nothing', async ({
  app,
}) => {
  type Api = { practice: Record<string, (x?: unknown) => unknown> };
  const call = (action: string, arg?: unknown) =>
    app.evaluate(([a, x]) => (window.pipeline as unknown as Api).practice[a as string]!(x), [action, arg] as const);
  await app.waitForFunction(() => (window.pipeline as unknown as Api).practice !== undefined);
  expect(await call('start', 'nope:1')).toMatchObject({
    ok: false,
    errors: [{ path: 'practice', message: expect.stringMatching(/not a kind/) }],
  });
  const started = (await call('start', 'set:depth,compute:2:2:31')) as {
    ok: boolean;
    state: { index: number; count: number; exercise: { kind: string; vertex: number; parts: string[] } };
  };
  expect(started).toMatchObject({
    ok: true,
    state: { index: 0, count: 2, exercise: { kind: 'depth', parts: ['depth'] } },
  });
  // Bad answers: a message, nothing recorded, the exercise stays.
  for (const bad of ['3', { numbers: 'x' }, { numbers: [NaN] }, { numbers: [1, 2] }, { option: 1 }, null]) {
    const v = (await call('answer', bad)) as { correct: boolean; message: string };
    expect(v.correct).toBe(false);
    expect(v.message.length).toBeGreaterThan(5);
  }
  expect(await call('next')).toMatchObject({ ok: false, state: { index: 0 } });
  // The right window depth, from the reference.
  const s = (await app.evaluate(() => window.pipeline.getState())) as StateLike & { model: ModelId };
  const t = referenceTrace(s, [...vertexOf(modelById(s.model), started.state.exercise.vertex)]);
  expect(await call('answer', { numbers: [t.screen![2]!] })).toMatchObject({
    correct: true,
    message: 'Right.',
    parts: [{ name: 'depth', ok: true }],
  });
  await expect(app.locator('.practice-verdict')).toHaveText('Right.');
  expect(await call('next')).toMatchObject({ ok: true, state: { index: 1, exercise: { kind: 'compute' } } });
  expect(await call('summary')).toMatch(/^Practice set:depth,compute:2:2:31 \(level 2\): 1 of 2 right/);
  expect(await call('leave')).toMatchObject({ active: false });
  await expect(app.locator('.practice')).toBeHidden();
});

test('a pixel question: the screen view shows the window without the model, and a click there is the answer, in window pixels', async ({
  app,
}) => {
  await app.goto('/#practice=pixel:2027:2');
  await ready(app);
  await expect(app.locator('.practice-where')).toHaveText(/Exercise 1 of 1/);
  await expect(app.locator('.view[data-space="ndc"]')).toBeHidden();
  const screen = app.locator('.view[data-space="screen"] .view-surface');
  await expect(screen).toBeVisible();
  await settle(app);
  const blind = await pixelStats(app, await shot(screen, 'practice-pixel-blind'));
  // The reference pixel of the vertex asked for.
  const s = (await app.evaluate(() => window.pipeline.getState())) as StateLike & { model: ModelId };
  const k = await exerciseVertex(app);
  const want = referenceTrace(s, [...vertexOf(modelById(s.model), k)]).screen!;
  await clickWindowPixel(app, want);
  await expect(app.locator('.practice-verdict')).toHaveText('Right.');
  // Answered: the model is back in the screen view, and the NDC view too.
  await expect(app.locator('.view[data-space="ndc"]')).toBeVisible();
  await settle(app);
  const seen = await pixelStats(app, await shot(screen, 'practice-pixel-answered'));
  expect(seen.saturated).toBeGreaterThan(blind.saturated + 200);
});

test('a level-4 pixel with the viewport off the window’s corner: the pixel without s_x and s_y is named, and a click at the window pixel is right', async ({
  app,
}) => {
  const seed = [...Array(300).keys()].find((k) => {
    const vp = makeExercise('pixel', k, 4).scene.params.viewport;
    return vp.x > 0 && vp.y > 0;
  })!;
  await app.goto(`/#practice=pixel:${seed}:4`);
  await ready(app);
  const s = (await app.evaluate(() => window.pipeline.getState())) as StateLike & {
    model: ModelId;
    viewport: { x: number; y: number };
  };
  expect(s.viewport.x).toBeGreaterThan(0);
  expect(s.viewport.y).toBeGreaterThan(0);
  const want = referenceTrace(s, [...vertexOf(modelById(s.model), await exerciseVertex(app))]).screen!;
  // The pixel counted from the viewport's own corner, as a student who leaves s_x and s_y out would.
  const inputs = app.locator('.practice .practice-number input');
  await inputs.nth(0).fill((want[0]! - s.viewport.x).toFixed(1));
  await inputs.nth(1).fill((want[1]! - s.viewport.y).toFixed(1));
  await app.locator('.practice-check').click();
  const verdict = app.locator('.practice-verdict');
  await expect(verdict).toContainText('s_x and s_y are left out: the viewport starts at its own corner (s_x, s_y)');
  await expect(verdict).not.toContainText(String(Math.round(want[0]!)));
  await settle(app);
  await clickWindowPixel(app, want);
  await expect(verdict).toHaveText('Right.');
  await shot(app, 'practice-pixel-viewport-offset');
});

test('"Show me" plays the answer in the views: the view where it is read is lit, and the division plays when the answer lies past it', async ({
  app,
}) => {
  await app.goto('/#practice=pixel:2027:2');
  await ready(app);
  const screenView = app.locator('.view[data-space="screen"]');
  await expect(screenView).not.toHaveClass(/answer-here/);
  await app.getByRole('button', { name: 'Show me' }).click();
  // The answer, the reference's pixel, and where to look.
  const s = (await app.evaluate(() => window.pipeline.getState())) as StateLike & { model: ModelId };
  const k = await exerciseVertex(app);
  const want = referenceTrace(s, [...vertexOf(modelById(s.model), k)]).screen!;
  const verdict = (await app.locator('.practice-verdict').textContent())!;
  const [x, y] = /The answer: (−?\d+(?:\.\d+)?), (−?\d+(?:\.\d+)?)/
    .exec(verdict)!
    .slice(1)
    .map((v) => Number(v.replace('−', '-')));
  expect(x).toBeCloseTo(want[0]!, 1);
  expect(y).toBeCloseTo(want[1]!, 1);
  expect(verdict).toContain('See the lit screen view');
  await expect(screenView).toHaveClass(/answer-here/);
  await expect(app.locator('.view[data-space="ndc"]')).toBeVisible();
  // The division plays: s goes from 0 to 1 in the clip view, frame by frame.
  // (Read in every animation frame until it reaches 1, so that no value between is missed on a slow machine.)
  const seen = await app.evaluate(
    () =>
      new Promise<number[]>((resolve) => {
        const s: number[] = [];
        const tick = () => {
          s.push(window.pipeline.getSession().morph);
          if (s.at(-1)! < 1 && s.length < 5000) requestAnimationFrame(tick);
          else resolve(s);
        };
        tick();
      }),
  );
  expect(seen.at(-1)).toBe(1);
  expect(
    seen.some((m) => m > 0 && m < 1),
    `s passed through the values between (${seen.join(', ')})`,
  ).toBe(true);
  await shot(app, 'practice-show-me');
  // The lit view goes dark when the set goes on or is left.
  await app.getByRole('button', { name: 'Leave practice' }).click();
  await expect(screenView).not.toHaveClass(/answer-here/);
  expect(await app.evaluate(() => window.pipeline.getSession().morph), 'and the clip view is clip space again').toBe(0);
});

test('practice without a link: the panel’s folded card makes a set (kinds, how many, level, seed) by keyboard, says what is wrong, starts it and copies its link', async ({
  app,
  context,
}) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  const card = app.locator('details.practice-launch');
  await expect(card).toBeVisible();
  await expect(card.locator('form')).toBeHidden(); // folded: one line of the panel
  await card.locator('summary').focus();
  await app.keyboard.press('Enter');
  await expect(card.locator('form')).toBeVisible();
  // Only two kinds: unticked by keyboard (Space on each).
  for (const kind of [
    'where a vertex lands',
    'window depth',
    'which matrix',
    'wrong matrix cell',
    'meet a goal',
    'vertex shader',
    'after the last steps',
    'which order of the steps',
    'child part’s vertex',
  ]) {
    await card.getByRole('checkbox', { name: new RegExp(kind) }).focus();
    await app.keyboard.press('Space');
  }
  const count = card.locator('#practice-count'),
    seed = card.locator('#practice-seed');
  await count.fill('abc');
  await seed.fill('1e99');
  await card.getByRole('button', { name: 'Start' }).click();
  await expect(card.locator('#practice-count-msg')).toContainText('is not a number');
  await expect(card.locator('#practice-seed-msg')).toContainText('whole number from 0 to 4294967295');
  await shot(card, 'practice-launcher-errors');
  expect(new URL(app.url()).hash, 'nothing starts while a field is wrong').toBe('');
  await count.fill('2');
  await seed.fill('77');
  await card.locator('#practice-level').selectOption('1');
  await expect(card.locator('#practice-count-msg')).toHaveText('');
  // The link a teacher hands out: the set's fragment, nothing else needed.
  await card.getByRole('button', { name: 'Copy link' }).click();
  await expect(card.locator('.copy-status')).toContainText('Link copied');
  const link = await app.evaluate(() => navigator.clipboard.readText());
  expect(new URL(link).hash).toBe('#practice=set:compute,clipped:2:1:77');
  // Start: the set is posed as its link would pose it.
  await seed.focus();
  await app.keyboard.press('Enter');
  await expect(app.locator('.practice-where')).toHaveText(/Exercise 1 of 2 · level 1/);
  expect(new URL(app.url()).hash).toBe('#practice=set:compute,clipped:2:1:77');
  await expect(card).toBeHidden(); // the set alone in the panel
  await expect(app.locator('.practice-prompt')).toContainText('coordinates');
  await app.getByRole('button', { name: 'Leave practice' }).click();
  await expect(card).toBeVisible();
});

test('a whole mixed set: a pixel clicked, a wrong matrix cell found and fixed at the keyboard, a scene set up in the parameters, then the summary', async ({
  app,
}) => {
  await app.goto('/#practice=set:pixel,repair,setup:3:2:7');
  await ready(app);
  const card = app.locator('.practice');
  const verdict = app.locator('.practice-verdict');
  const next = async () => {
    await app.locator('.practice-next').focus();
    await app.keyboard.press('Enter');
  };
  const check = async () => {
    await card.getByRole('button', { name: 'Check' }).focus();
    await app.keyboard.press('Enter');
  };

  // 1 · pixel, with the mouse, at the reference pixel.
  await expect(app.locator('.practice-where')).toHaveText(/Exercise 1 of 3/);
  const s1 = (await app.evaluate(() => window.pipeline.getState())) as StateLike & { model: ModelId };
  await settle(app);
  await clickWindowPixel(
    app,
    referenceTrace(s1, [...vertexOf(modelById(s1.model), await exerciseVertex(app))]).screen!,
  );
  await expect(verdict).toHaveText('Right.');
  await next();

  // 2 · repair: the grid is the reference M_projection (gl-matrix, from the scene's parameters) with one cell off.
  await expect(app.locator('.practice-where')).toHaveText(/Exercise 2 of 3/);
  await expect(app.locator('.practice-prompt')).toContainText('One cell of M_projection is wrong');
  // Only the world and the screen views: the picture is large beside the panel.
  await expect(app.locator('.view[data-space="clip"]')).toBeHidden();
  const s2 = (await app.evaluate(() => window.pipeline.getState())) as StateLike;
  // (From the parameters: the scene posed has the wrong matrix typed in.)
  const P = rows(referenceMatrices({ ...s2, projection: { ...s2.projection, matrix: null } }).projection).map((r) =>
    r.map((v) => Number(v.toFixed(3)) + 0),
  );
  const cells = card.locator('.practice-cell');
  await expect(cells).toHaveCount(16);
  await expect(cells.first()).toBeFocused();
  const grid = (
    await cells.evaluateAll((cs) => cs.map((c) => Number((c as HTMLInputElement).value.replace('−', '-'))))
  ).map((v, k) => ({ v, i: Math.floor(k / 4), j: k % 4 }));
  const off = grid.filter(({ v, i, j }) => Math.abs(v - P[i]![j]!) > 1e-9);
  expect(off).toHaveLength(1);
  const { i, j } = off[0]!;
  const screen = app.locator('.view[data-space="screen"] .view-surface');
  await settle(app);
  const wrongPicture = await shot(screen, 'practice-repair-wrong');
  // The picture beside the grid: the dashed picture (now) is not the solid one (the target).
  const apart = () =>
    card.locator('.practice-picture').evaluate((svg) => {
      const ends = (cls: string) =>
        [...svg.querySelectorAll(`.${cls} line`)].map((l) =>
          ['x1', 'y1', 'x2', 'y2'].map((a) => Number(l.getAttribute(a))),
        );
      const t = ends('target'),
        n = ends('now');
      return t.length === n.length && t.length > 0
        ? Math.max(...t.map((e, k) => Math.max(...e.map((v, m) => Math.abs(v - n[k]![m]!)))))
        : Infinity;
    });
  expect(await apart()).toBeGreaterThan(10);
  // Tab to the wrong cell; a letter first: said beside the grid, the scene unchanged.
  for (let k = 0; k < 4 * i + j; k++) await app.keyboard.press('Tab');
  await expect(cells.nth(4 * i + j)).toBeFocused();
  await app.keyboard.press('Control+A');
  await app.keyboard.type('x1');
  await app.keyboard.press('Enter');
  await expect(card.locator('#practice-repair-error')).toContainText(`Row ${i + 1}, column ${j + 1}`);
  expect(
    ((await app.evaluate(() => window.pipeline.getState())) as { projection: { matrix: number[][] } }).projection
      .matrix[i]![j],
  ).toBe(grid[4 * i + j]!.v);
  await expect(verdict).toHaveText('');
  // The reference value: Enter tries it (the scene's matrix and the screen view follow), Check answers.
  await app.keyboard.press('Control+A');
  await app.keyboard.type(String(P[i]![j]));
  await app.keyboard.press('Enter');
  await expect(card.locator('#practice-repair-error')).toHaveText('');
  await expect
    .poll(
      async () =>
        ((await app.evaluate(() => window.pipeline.getState())) as { projection: { matrix: number[][] } }).projection
          .matrix[i]![j],
    )
    .toBe(P[i]![j]);
  expect(await apart()).toBeLessThan(0.01);
  await settle(app);
  const fixedPicture = await shot(screen, 'practice-repair-fixed');
  expect(fixedPicture.equals(wrongPicture)).toBe(false);
  await check();
  await expect(verdict).toHaveText(
    new RegExp(`^Right: the picture is the target's\\. row ${i + 1}, column ${j + 1} was wrong`),
  );
  // This seed's wrong cell is −d at (2, 2) (by the reference: the negated value), NDC y the other way: the verdict names that mistake.
  expect([i, j, grid[4 * i + j]!.v]).toEqual([1, 1, -P[1]![1]!]);
  await expect(verdict).toContainText('The wrong value is a common mistake. NDC y runs the other way');
  await settle(app);
  await shot(app, 'practice-repair-right');
  await next();

  // 3 · set up: the near plane just in front of the vertex nearest the eye, typed in the projection's parameters.
  await expect(app.locator('.practice-where')).toHaveText(/Exercise 3 of 3/);
  await expect(app.locator('.practice-prompt')).toContainText('near plane');
  const s3 = (await app.evaluate(() => window.pipeline.getState())) as StateLike & { model: ModelId };
  const m = modelById(s3.model);
  const depths = Array.from(
    { length: m.vertices.length / 3 },
    (_, k) => -referenceTrace(s3, [...vertexOf(m, k)]).view[2]!,
  );
  const nearest = depths.indexOf(Math.min(...depths));
  await expect(app.locator('.practice-prompt')).toContainText(`vertex ${nearest},`);
  // Checked as it is: nothing cut, but the near plane far in front.
  await expect(card.getByRole('button', { name: 'Check' })).toBeFocused();
  await app.keyboard.press('Enter');
  await expect(verdict).toHaveText(
    new RegExp(
      `^Nothing is cut, but the near plane \\(n = 1\\) is more than [0-9.]+ in front of vertex ${nearest}: bring it closer`,
    ),
  );
  // Too far: the plane cuts the vertex.
  const near = app.getByRole('textbox', { name: 'n, distance to the near plane' });
  await expect(near).toBeVisible();
  const typeNear = async (v: number) => {
    await near.focus();
    await app.keyboard.press('Control+A');
    await app.keyboard.type(v.toFixed(3));
    await app.keyboard.press('Enter');
    await expect
      .poll(
        async () => ((await app.evaluate(() => window.pipeline.getState())) as StateLike).projection.perspective.near,
      )
      .toBe(Number(v.toFixed(3)));
  };
  await typeNear(depths[nearest]! + 0.2);
  await check();
  await expect(verdict).toContainText('cuts it');
  await typeNear(depths[nearest]! - 0.04);
  await check();
  await expect(verdict).toHaveText(/^Right: the near plane/);
  // (The parameters stay in sight once it is right: the student sees what did it.)
  await expect(near).toBeVisible();
  await settle(app);
  await shot(app, 'practice-setup-right');
  await next();

  await expect(app.locator('.practice-summary')).toContainText('3 of 3 right');
  await expect(app.locator('.practice-summary')).toContainText('2. repair');
  await expect(app.locator('.practice-summary')).toContainText('3. setup');
});

test('practice on the student’s own OBJ: the vertex asked for is the file’s own (its number and its v line), and the reference answer for that line is right', async ({
  app,
}, info) => {
  // The teapot package's OBJ: 792 v lines (merged by position it would be 529 vertices).
  const path = info.outputPath('teapot.obj');
  const positions = writeTeapotObj(path);
  await app.locator('#model-file').setInputFiles(path);
  await expect(app.locator('#model-select option:checked')).toHaveText('Your model: teapot.obj');
  // The launcher, by keyboard: compute only, on the model shown.
  const launch = app.locator('details.practice-launch');
  await launch.locator('summary').focus();
  await app.keyboard.press('Enter');
  for (const kind of [
    'where a vertex lands',
    'kept or clipped',
    'window depth',
    'which matrix',
    'wrong matrix cell',
    'meet a goal',
    'vertex shader',
    'after the last steps',
    'which order of the steps',
    'child part’s vertex',
  ]) {
    await launch.getByRole('checkbox', { name: new RegExp(kind) }).focus();
    await app.keyboard.press('Space');
  }
  await launch.getByRole('checkbox', { name: /On the model shown now/ }).focus();
  await app.keyboard.press('Space');
  await launch.locator('#practice-count').fill('2');
  await launch.locator('#practice-seed').fill('31');
  await launch.getByRole('button', { name: 'Start' }).focus();
  await app.keyboard.press('Enter');
  await expect(app.locator('.practice-where')).toHaveText(/Exercise 1 of 2/);
  expect(decodeURIComponent(new URL(app.url()).hash)).toBe('#practice=set:compute:2:2:31:file');
  const state = (await app.evaluate(() => window.pipeline.getState())) as StateLike & { model: string; probe: number };
  expect(state.model).toBe('file');
  const prompt = (await app.locator('.practice-prompt').textContent())!;
  const [, k, line] = /^Vertex (\d+) \(line v (\d+) of the file\)/.exec(prompt)!.map(Number);
  expect(line).toBe(k! + 1);
  // The file's line v k + 1, fitted by hand as the page fits a file: centred on its bounds, its largest side 2.
  const want = askedIn(prompt, referenceTrace(state, fittedByHand(positions, k!)));
  const inputs = app.locator('.practice-number input');
  await expect(inputs.first()).toBeFocused();
  for (const [i, v] of want.entries()) {
    await inputs.nth(i).focus();
    await app.keyboard.press('Control+A');
    await app.keyboard.type(v.toFixed(4));
  }
  await app.keyboard.press('Enter');
  await expect(app.locator('.practice-verdict')).toHaveText('Right.');
  // The probe names the same vertex the same way.
  expect(state.probe).toBe(k);
  await settle(app);
  await shot(app, 'practice-own-obj');
});

test('an answer that is a known mistake is named with its stage and gives no number away; what its stage does is shown from the verdict', async ({
  app,
}) => {
  // A compute exercise that asks for NDC (the first such seed).
  let seed = 0;
  for (; seed < 200; seed++) {
    const r = (await app.evaluate((s) => window.pipeline.practice!.start(`compute:${s}:2`), seed)) as {
      state: { exercise: { prompt: string } };
    };
    if (/its NDC coordinates/.test(r.state.exercise.prompt)) break;
  }
  expect(seed).toBeLessThan(200);
  const state = (await app.evaluate(() => window.pipeline.getState())) as StateLike & { model: ModelId; probe: number };
  const t = referenceTrace(state, [...vertexOf(modelById(state.model), await exerciseVertex(app))]);
  // The clip coordinates typed where NDC is asked (gl-matrix's reference), as a student who forgot the division would.
  const inputs = app.locator('.practice .practice-number input');
  for (const [i, v] of t.clip.slice(0, 3).entries()) await inputs.nth(i).fill(v.toFixed(4));
  await app.locator('.practice-check').click();
  const verdict = app.locator('.practice-verdict');
  await expect(verdict).toHaveText(
    'These are clip coordinates: the division by w is still to come (Perspective division, stage 4).',
  );
  for (const v of t.ndc!) expect(await verdict.textContent()).not.toContain(v.toFixed(2));
  // The API says the same, with the mistake, every match and the count of Checks.
  const checked = (await app.evaluate((n) => window.pipeline.practice!.answer({ numbers: n }), t.clip.slice(0, 3))) as {
    correct: boolean;
    mistake: { id: string; stage: string } | null;
    mistakes: unknown[];
    attempt: number;
  };
  expect(checked).toMatchObject({ correct: false, mistake: { id: 'no-division', stage: 'division' }, attempt: 2 });
  expect(checked.mistakes.length).toBeGreaterThanOrEqual(1);
  // The verdict shows what the stage's card says of the stage (the cards are hidden while an exercise is posed).
  const what = app.getByRole('button', { name: 'What stage 4, perspective division, does' });
  await what.click();
  await expect(what).toHaveAttribute('aria-expanded', 'true');
  await expect(app.locator('.practice-stage-text')).toBeVisible();
  await expect(app.locator('.practice-stage-text')).toContainText(
    '4 · Perspective division (÷ w): The GPU divides x, y and z by w',
  );
  await shot(app, 'practice-mistake-named');
  // A random answer names no mistake, and says only which way each number is off.
  const random = (await app.evaluate(() => window.pipeline.practice!.answer({ numbers: [97, -97, 97] }))) as {
    mistake: unknown;
    message: string;
  };
  expect(random.mistake).toBeNull();
  expect(random.message).toMatch(/^x is too large; y is too small; z is too large \(each within ±0\.005 is right\)\.$/);
});

test('a set made in the panel adds one more exercise on the step of a named mistake, kept over a reload; a link’s set stays as its link says', async ({
  app,
  browser,
}) => {
  // A seed whose exercise asks for NDC: clip coordinates typed there are the division by w left out.
  const seed = [...Array(300).keys()].find((k) => makeExercise('compute', k, 2).space === 'ndc')!;
  const launch = app.locator('details.practice-launch');
  await launch.locator('summary').click();
  for (const kind of [
    'where a vertex lands',
    'kept or clipped',
    'window depth',
    'which matrix',
    'wrong matrix cell',
    'meet a goal',
    'after the last steps',
    'which order of the steps',
  ])
    await launch.getByRole('checkbox', { name: new RegExp(kind) }).uncheck();
  await launch.locator('#practice-count').fill('1');
  await launch.locator('#practice-seed').fill(String(seed));
  await launch.getByRole('button', { name: 'Start' }).click();
  await expect(app.locator('.practice-where')).toHaveText(/Exercise 1 of 1/);
  const clipOf = async (page: typeof app) => {
    const state = (await page.evaluate(() => window.pipeline.getState())) as StateLike & {
      model: ModelId;
      probe: number;
    };
    return referenceTrace(state, [...vertexOf(modelById(state.model), await exerciseVertex(page))]).clip.slice(0, 3);
  };
  const clip = await clipOf(app);
  const v = (await app.evaluate((n) => window.pipeline.practice!.answer({ numbers: n }), clip)) as {
    mistake: { id: string } | null;
    message: string;
  };
  expect(v.mistake?.id).toBe('no-division');
  expect(v.message).toContain('One more exercise on this step is added to your set.');
  await expect(app.locator('.practice-where')).toHaveText(/Exercise 1 of 2/);
  // Once per exercise: the same mistake again adds nothing more.
  await app.evaluate((n) => window.pipeline.practice!.answer({ numbers: n }), clip);
  await expect(app.locator('.practice-where')).toHaveText(/Exercise 1 of 2/);
  // The added exercise practises the same step: NDC coordinates again, of another scene.
  await app.getByRole('button', { name: 'Show me' }).click();
  await app.locator('.practice-next').click();
  await expect(app.locator('.practice-where')).toHaveText(/Exercise 2 of 2/);
  await expect(app.locator('.practice-prompt')).toContainText('its NDC coordinates');
  expect(await app.evaluate(() => window.pipeline.practice!.state().exercise!.seed)).not.toBe(seed);
  await app.reload();
  await ready(app);
  await expect(app.locator('.practice-where')).toHaveText(/Exercise 2 of 2/);

  // The same set from a link, in a browser of its own: a named mistake adds nothing.
  const other = await appIn(browser, { viewport: { width: 1280, height: 800 } });
  await other.page.goto(`/#practice=compute:${seed}:2`);
  await ready(other.page);
  await expect(other.page.locator('.practice-where')).toHaveText(/Exercise 1 of 1/);
  const linked = (await other.page.evaluate(
    (n) => window.pipeline.practice!.answer({ numbers: n }),
    await clipOf(other.page),
  )) as { mistake: { id: string } | null; message: string };
  expect(linked.mistake?.id).toBe('no-division');
  expect(linked.message).not.toContain('One more exercise');
  await expect(other.page.locator('.practice-where')).toHaveText(/Exercise 1 of 1/);
  expect(other.errors).toEqual([]);
  await other.close();
});
