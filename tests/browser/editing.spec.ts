import { test, expect, settle, view, shot, parseShown } from './fixtures';
import { referenceTrace, type StateLike, trsOf } from './reference';
import { modelById, vertexOf, type ModelId } from '../../src/core/models/models';
import type { Page } from '@playwright/test';

const cell = (page: Page, matrix: string, row: number, col: number) =>
  page.locator(`table.matrix[data-matrix="${matrix}"] input.cell[data-row="${row}"][data-col="${col}"]`);
const field = (page: Page, id: string) => page.locator(`#${id}`);
const state = (page: Page) =>
  page.evaluate(() => window.pipeline.getState()) as unknown as Promise<StateLike & Record<string, unknown>>;

async function typeInto(page: Page, target: ReturnType<Page['locator']>, text: string, key = 'Enter') {
  await target.click();
  await target.fill(text);
  if (key) await target.press(key);
  await settle(page);
}

test('typing a cell rewrites the parameters where the form holds, and every view and the probe follow', async ({
  app,
}) => {
  const before = await shot(view(app, 'world'), 'edit-world-before');
  const views = ['object', 'world', 'view', 'clip', 'ndc', 'screen'];
  const all = await Promise.all(views.map((s) => shot(view(app, s), `edit-${s}-before`)));
  // Row 1, column 4 of M_object→world is t_x.
  await typeInto(app, cell(app, 'modeling', 1, 4), '0.5');
  // Every view but object space (where M does not act) shows the moved model.
  for (const [k, s] of views.entries()) {
    const after = await shot(view(app, s), `edit-${s}-after`);
    expect(after.equals(all[k]!), `${s} view`).toBe(s === 'object');
  }
  const s = await state(app);
  expect(trsOf(s.modeling).translation[0]).toBe(0.5);
  expect(s.modeling.steps.map((st) => st.kind)).toEqual(['translate', 'rotate', 'rotate', 'rotate', 'scale']);
  await expect(field(app, 'modeling-step-0-t-x')).toHaveValue('0.5');
  expect((await shot(view(app, 'world'), 'edit-world-after')).equals(before)).toBe(false);
  // The probe table follows: world x against gl-matrix.
  const p = await app.evaluate(() => window.pipeline.probe());
  const ref = referenceTrace(s, p.object.slice(0, 3));
  const worldX = parseShown((await app.locator('table.probe tr[data-space="world"] td').first().textContent())!);
  expect(Math.abs(worldX - ref.world[0]!)).toBeLessThan(5e-5);

  // Row 2, column 2 of M_projection is d = 1/tan(θ_fovy/2): d = 1 means θ_fovy = 90° (hand calculation).
  await typeInto(app, cell(app, 'projection', 2, 2), '1');
  await expect(field(app, 'projection-perspective-fovyDeg')).toHaveValue('90');
  expect((await state(app)).projection.perspective.fovyDeg).toBeCloseTo(90, 9);
});

test('an oblique projection detaches the parameters; one action returns to the nearest parametric matrix', async ({
  app,
}) => {
  const screenBefore = await shot(view(app, 'screen'), 'oblique-before');
  // Row 1, column 2: x_clip now depends on y_view, which no frustum does (row 1, column 3 would only make the frustum asymmetric).
  await typeInto(app, cell(app, 'projection', 1, 2), '0.3');
  const stage = app.locator('.stage[data-stage="projection"]');
  await expect(stage.locator('.detached')).toBeVisible();
  await expect(stage.locator('.detached')).toContainText('detached');
  await expect(stage.locator('.matrix-kind')).toContainText('Projective');
  const s = await state(app);
  expect(s.projection.matrix![0]![1]).toBe(0.3);
  // The probe uses the matrix as typed: its clip coordinates are the reference's (gl-matrix and three.js, from the
  // state with the typed rows), and x_clip differs from the untyped frustum's by 0.3 y_view.
  const probe = await app.evaluate(() => window.pipeline.probe());
  const st = (await app.evaluate(() => window.pipeline.getState())) as unknown as StateLike & {
    model: ModelId;
    probe: number;
  };
  const ref = referenceTrace(st, [...vertexOf(modelById(st.model), st.probe)]);
  ref.clip.forEach((v, i) => {
    expect(Math.abs(probe.clip[i]! - v)).toBeLessThan(1e-9 * Math.max(1, Math.abs(v)));
  });
  const untyped = referenceTrace({ ...st, projection: { ...st.projection, matrix: null } }, [
    ...vertexOf(modelById(st.model), st.probe),
  ]);
  expect(ref.clip[0]! - untyped.clip[0]!).toBeCloseTo(0.3 * ref.view[1]!, 9);
  expect((await shot(view(app, 'screen'), 'oblique-after')).equals(screenBefore)).toBe(false);

  await stage.getByRole('button', { name: 'Back to parameters' }).click();
  await settle(app);
  await expect(stage.locator('.detached')).toBeHidden();
  expect((await state(app)).projection.matrix).toBeNull();
  await expect(cell(app, 'projection', 1, 2)).toHaveValue('0');
});

test('a shear in M and a non-rigid V detach their parameters and say what the matrix is', async ({ app }) => {
  await typeInto(app, cell(app, 'modeling', 1, 2), '0.5');
  const m = app.locator('.stage[data-stage="modeling"]');
  await expect(m.locator('.matrix-kind')).toContainText('shear');
  await expect(m.locator('.detached')).toBeVisible();
  await typeInto(app, cell(app, 'viewing', 1, 1), '2');
  const v = app.locator('.stage[data-stage="viewing"]');
  await expect(v.locator('.matrix-kind')).toContainText('not orthonormal');
  await expect(v.locator('.detached')).toBeVisible();
  // The sheared M is one typed step in the list; "Back to parameters" makes it the five steps of its nearest T · R · S.
  await expect(m.locator('.step-list > li')).toHaveCount(1);
  await expect(m.locator('.step-list > li').first()).toHaveAttribute('aria-label', 'S₁: a typed matrix');
  await m.getByRole('button', { name: 'Back to parameters' }).click();
  await expect(m.locator('.step-list > li')).toHaveCount(5);
  await expect(m.locator('.detached')).toBeHidden();
  await typeInto(app, field(app, 'modeling-step-4-s-x'), '-1');
  await expect(m.locator('.matrix-kind')).toContainText('reflection');
  await expect(m.locator('.det')).toContainText('flips handedness');
  // A zero scale is allowed, and flagged: the model is flattened.
  await typeInto(app, field(app, 'modeling-step-4-s-y'), '0');
  expect(trsOf((await state(app)).modeling).scale[1]).toBe(0);
  await expect(m.locator('.matrix-kind')).toContainText('Singular');
});

test('the keyboard moves through the cells: arrows, Tab; Escape cancels what was typed', async ({ app }) => {
  await cell(app, 'projection', 1, 1).focus();
  await app.keyboard.press('ArrowRight');
  await expect(cell(app, 'projection', 1, 2)).toBeFocused();
  await app.keyboard.press('ArrowDown');
  await expect(cell(app, 'projection', 2, 2)).toBeFocused();
  await app.keyboard.press('Tab');
  await expect(cell(app, 'projection', 2, 3)).toBeFocused();
  await app.keyboard.press('ArrowLeft');
  await expect(cell(app, 'projection', 2, 2)).toBeFocused();
  await expect(cell(app, 'projection', 2, 2)).toHaveAttribute(
    'aria-label',
    'projection matrix M_projection, row 2, column 2, 2.7475',
  );
  const before = await state(app);
  await app.keyboard.type('7');
  await app.keyboard.press('Escape');
  await expect(cell(app, 'projection', 2, 2)).toHaveValue('2.7475');
  await app.keyboard.press('Tab');
  await settle(app);
  expect(await state(app)).toEqual(before);
  // The wheel on a focused cell nudges it.
  await cell(app, 'modeling', 1, 4).focus();
  const box = (await cell(app, 'modeling', 1, 4).boundingBox())!;
  await app.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await app.mouse.wheel(0, -100);
  await expect.poll(async () => trsOf((await state(app)).modeling).translation[0]).toBeCloseTo(2.0, 9);
  // A vertical drag scrubs it: 20 px up is 5 steps of 0.1 (a step per 4 px), committed on release as one undo step.
  const x = box.x + box.width / 2,
    y = box.y + box.height / 2;
  await app.mouse.move(x, y);
  await app.mouse.down();
  for (let k = 1; k <= 5; k++) await app.mouse.move(x, y - 4 * k);
  await app.mouse.up();
  await expect.poll(async () => trsOf((await state(app)).modeling).translation[0]).toBeCloseTo(2.5, 9);
  await app.locator('body').click({ position: { x: 5, y: 5 } });
  await app.keyboard.press('Control+z');
  await expect.poll(async () => trsOf((await state(app)).modeling).translation[0]).toBeCloseTo(2.0, 9);
});

test('undo and redo by keys and buttons; a slider drag is one step; reset', async ({ app }) => {
  const s0 = await state(app);
  await typeInto(app, field(app, 'projection-perspective-near'), '2');
  expect((await state(app)).projection.perspective.near).toBe(2);
  await app.locator('body').click({ position: { x: 5, y: 5 } });
  await app.keyboard.press('Control+z');
  await settle(app);
  expect((await state(app)).projection.perspective.near).toBe(s0.projection.perspective.near);
  await app.keyboard.press('Control+Shift+z');
  await settle(app);
  expect((await state(app)).projection.perspective.near).toBe(2);
  // Ctrl+Y redoes too.
  await app.keyboard.press('Control+z');
  expect((await state(app)).projection.perspective.near).toBe(s0.projection.perspective.near);
  await app.keyboard.press('Control+y');
  expect((await state(app)).projection.perspective.near).toBe(2);
  await app.getByRole('button', { name: /Undo/ }).click();
  expect((await state(app)).projection.perspective.near).toBe(1.5);
  await app.getByRole('button', { name: /Redo/ }).click();
  expect((await state(app)).projection.perspective.near).toBe(2);

  // Drag the θ_fovy slider: many previews, one undo step.
  const slider = app.locator('[data-field="projection-perspective-fovyDeg"] input[type=range]');
  await slider.scrollIntoViewIfNeeded();
  const b = (await slider.boundingBox())!;
  await app.mouse.move(b.x + b.width * 0.2, b.y + b.height / 2);
  await app.mouse.down();
  for (let k = 1; k <= 6; k++) await app.mouse.move(b.x + b.width * (0.2 + k * 0.05), b.y + b.height / 2);
  await app.mouse.up();
  await settle(app);
  const fovy = (await state(app)).projection.perspective.fovyDeg;
  expect(fovy).toBeGreaterThan(60);
  await app.keyboard.press('Control+z');
  expect((await state(app)).projection.perspective.fovyDeg).toBe(40);
  expect((await state(app)).projection.perspective.near).toBe(2);

  // A slider's input is tried in a task after the event's; its change (the release, a key) applies a waiting input before it commits.
  const committed = await slider.evaluate((el: HTMLInputElement) => {
    el.value = '50';
    el.dispatchEvent(new Event('input', { bubbles: true }));
    el.dispatchEvent(new Event('change', { bubbles: true }));
    return window.pipeline.getState().projection.perspective.fovyDeg;
  });
  expect(committed).toBe(50);
  await app.getByRole('button', { name: /Undo/ }).click();
  expect((await state(app)).projection.perspective.fovyDeg).toBe(40);

  await app.getByRole('button', { name: 'Reset scene' }).click();
  expect(await state(app)).toEqual(s0);
});

const BAD: [string, string, string, RegExp][] = [
  ['projection-perspective-near', 'abc', 'letters', /“abc” is not a number/],
  ['projection-perspective-near', '', 'an empty field', /Type a number/],
  ['projection-perspective-near', 'NaN', 'NaN', /finite number, not NaN/],
  ['projection-perspective-far', 'Infinity', 'Infinity', /finite number, not Infinity/],
  ['modeling-step-0-t-x', '2e6', 'a magnitude beyond 1e6', /too large/],
  ['projection-perspective-near', '0', 'n = 0', /n must be greater than 0/],
  ['projection-perspective-near', '-1', 'n < 0', /n must be greater than 0/],
  ['projection-perspective-near', '10', 'n = f', /n must be less than f/],
  ['projection-perspective-fovyDeg', '0', 'θ_fovy = 0°', /between 0° and 180°/],
  ['projection-perspective-fovyDeg', '180', 'θ_fovy = 180°', /between 0° and 180°/],
  ['projection-perspective-aspect', '0', 'a = 0', /greater than 0/],
  ['viewport-width', '0', 'w_s = 0', /w_s must be greater than 0 pixels/],
];

test('a key on a slider right after an edit, before the panels have followed it, steps from the new value', async ({
  app,
}) => {
  // (The panels follow in the next frame; frames are held back here, so they follow only after the 100 ms a
  // hidden page waits: the key comes while the slider still shows the old value.)
  const slider = app.locator('.stage[data-stage="modeling"] input.param-slider').first(); // t_x, steps of 0.05
  await slider.focus();
  await settle(app);
  const before = await slider.inputValue();
  // (What the slider shows when the key reaches it, recorded by a listener that runs before the page's own.)
  await slider.evaluate((el) =>
    el.addEventListener(
      'keydown',
      () => ((window as unknown as { __atKey: string }).__atKey = (el as HTMLInputElement).value),
      {
        capture: true,
        once: true,
      },
    ),
  );
  await app.evaluate(() => {
    const raf = window.requestAnimationFrame.bind(window);
    window.requestAnimationFrame = (f) => {
      setTimeout(() => raf(f), 400);
      return 0;
    };
    window.pipeline.setState({ modeling: { translation: [2, 0.5, 0] } });
  });
  await app.keyboard.press('ArrowRight');
  await settle(app);
  // The precondition held: the key came while the slider still showed the value before the edit.
  expect(before).not.toBe('2');
  expect(await app.evaluate(() => (window as unknown as { __atKey: string }).__atKey)).toBe(before);
  expect(trsOf((await state(app)).modeling).translation[0]).toBeCloseTo(2.05, 9);
  // The same for a field: focused and typed into at its end, it starts from the store's value.
  const ty = field(app, 'modeling-step-0-t-y');
  await app.evaluate(() => window.pipeline.setState({ modeling: { translation: [2.05, 0.75, 0] } }));
  await ty.focus();
  await app.keyboard.press('End');
  await app.keyboard.type('5');
  await app.keyboard.press('Enter');
  await settle(app);
  expect(trsOf((await state(app)).modeling).translation[1]).toBe(0.755);
});

test('every bad input gets a message beside its field, and the state does not change', async ({ app }) => {
  for (const [id, text, what, message] of BAD) {
    const before = await state(app);
    const f = field(app, id);
    await f.click();
    await f.fill(text);
    await settle(app);
    const msg = app.locator(`#${id}-msg`);
    await expect(msg, what).toBeVisible();
    await expect(msg, what).toHaveText(message);
    await expect(msg, what).toContainText('It stays');
    await expect(f).toHaveAttribute('aria-invalid', 'true');
    await f.press('Enter');
    await settle(app);
    expect(await state(app), what).toEqual(before);
    // The field shows the kept valid value again.
    await expect(f).not.toHaveValue(text);
  }
  // l = r in the orthographic box.
  await app.locator('#projection-kind-orthographic').check();
  await settle(app);
  const before = await state(app);
  await field(app, 'projection-orthographic-right').fill('-3');
  await expect(app.locator('#projection-orthographic-right-msg')).toContainText('l and r must differ');
  await field(app, 'projection-orthographic-right').press('Enter');
  expect(await state(app)).toEqual(before);
  // t − b of a billionth: 2 / (t − b) in the matrix would overflow the GPU's 32-bit floats (the fuzz once sent such a volume to the GPU).
  const b = before.projection.orthographic.bottom;
  await field(app, 'projection-orthographic-top').fill(String(b + 1e-9));
  await expect(app.locator('#projection-orthographic-top-msg')).toContainText(
    't − b = 1e−9 is too small: keep b and t at least 0.000001 apart',
  );
  await expect(app.locator('#projection-orthographic-top-msg')).toContainText('32-bit');
  await field(app, 'projection-orthographic-top').press('Enter');
  expect(await state(app)).toEqual(before);
  // up parallel to the view direction: a target right under the eye at (2.5, 2, 4.5) makes target − eye parallel to up = +y.
  expect((await app.evaluate(() => window.pipeline.setState({ viewing: { target: [2.5, 0, 4.6] } }))).ok).toBe(true);
  await settle(app);
  const before2 = await state(app);
  await field(app, 'viewing-target-z').fill('4.5');
  await expect(app.locator('#viewing-target-z-msg')).toContainText('parallel to the view direction');
  await field(app, 'viewing-target-z').press('Escape');
  expect(await state(app)).toEqual(before2);
  await shot(app, 'bad-inputs');
});

test('bad input in a matrix cell: a message under the matrix, the value kept', async ({ app }) => {
  const before = await state(app);
  for (const [matrix, r, c, text, message] of [
    ['projection', 1, 1, 'x1', /is not a number/],
    ['modeling', 4, 3, '1', /must be affine/],
    ['viewport', 1, 2, '5', /fixed-function.*row 1, column 2 must be 0/],
    ['projection', 3, 3, 'Infinity', /finite/],
    ['projection', 4, 3, '0', /singular|no view volume|too large/],
    // 2 / (t − b) = 7.87e147 still has the orthographic form: it was taken as t − b = 2.5e−148, and −∞ reached the GPU (found by the fuzz test).
    ['projection', 2, 2, '7.87e147', /This entry = 7\.87e\+147 is too large: keep it between −1,000,000 and 1,000,000/],
  ] as const) {
    await typeInto(app, cell(app, matrix, r, c), text);
    await expect(app.locator(`#${matrix}-msg`)).toHaveText(message);
    await expect(app.locator(`#${matrix}-msg`)).toContainText('It stays');
    expect(await state(app)).toEqual(before);
  }
});

test('copy a matrix as GLSL (column-major), as an array, as LaTeX and as rows: each against the rows on screen', async ({
  page,
  context,
}) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await page.goto('/?fovy=60&near=1&far=10');
  await page.waitForFunction(() => typeof window.pipeline?.getState === 'function');
  const stage = page.locator('.stage[data-stage="projection"]');
  await expect(stage.locator('input.cell')).toHaveCount(16);
  // The matrix as the page shows it: 16 cells, row by row (U+2212 for minus).
  const shown = (
    await stage.locator('input.cell').evaluateAll((cells) => cells.map((c) => (c as HTMLInputElement).value))
  ).map((v) => Number(v.replace('−', '-')));
  expect(shown).toHaveLength(16);
  const onScreen = [0, 1, 2, 3].map((i) => shown.slice(4 * i, 4 * i + 4));
  // By hand for θ = 60°, a = 1.5, n = 1, f = 10: row 4 is (0, 0, −1, 0), d = 1/tan 30° = √3.
  expect(onScreen[3]).toEqual([0, 0, -1, 0]);
  expect(onScreen[1]![1]).toBeCloseTo(Math.sqrt(3), 3);
  const copy = async (format: string) => {
    await stage.locator('select.copy-format').selectOption(format);
    await page.evaluate(() => navigator.clipboard.writeText(''));
    await stage.getByRole('button', { name: 'Copy' }).click();
    await expect.poll(() => page.evaluate(() => navigator.clipboard.readText())).not.toBe('');
    return page.evaluate(() => navigator.clipboard.readText());
  };
  const close = (got: number[][], want: number[][]) =>
    want.forEach((r, i) => {
      r.forEach((x, j) => {
        expect(got[i]![j]).toBeCloseTo(x, 3);
      });
    });
  const column = (j: number) => onScreen.map((r) => r[j]!);

  // GLSL: mat4( column 1, column 2, column 3, column 4 ), every literal a float.
  const glsl = await copy('glsl');
  expect(glsl).toMatch(/^mat4\(/);
  const glslCols = glsl
    .replace(/mat4\(|\)/g, '')
    .trim()
    .split(/,\s*\n\s*/)
    .map((c) => c.split(',').map((x) => x.trim()));
  for (const c of glslCols) for (const x of c) expect(x).toMatch(/[.e]/);
  close(
    glslCols.map((c) => c.map(Number)),
    [0, 1, 2, 3].map(column),
  );
  // The third column is (0, 0, (n+f)/(n−f), −1): −1 is the last number of GLSL's third group.
  expect(Number(glslCols[2]![3])).toBe(-1);

  // gl-matrix / three.js array: the same 16 numbers column by column.
  const array = JSON.parse(await copy('array')) as number[];
  close(
    [0, 1, 2, 3].map((j) => array.slice(4 * j, 4 * j + 4)),
    [0, 1, 2, 3].map(column),
  );
  expect(array[11]).toBe(-1);

  // LaTeX and plain rows: row by row, as on screen.
  const latex = await copy('latex');
  expect(latex).toMatch(/^\\begin\{bmatrix\}[\s\S]*\\end\{bmatrix\}$/);
  const latexRows = latex
    .replace(/\\(begin|end)\{bmatrix\}/g, '')
    .trim()
    .split(/\s*\\\\\s*/)
    .map((r) => r.split('&').map(Number));
  close(latexRows, onScreen);
  const plain = await copy('rows');
  close(
    plain.split('\n').map((r) => r.split('\t').map(Number)),
    onScreen,
  );
});
