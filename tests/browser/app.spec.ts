import {
  test,
  watchedTest,
  expect,
  ready,
  settle,
  view,
  surface,
  shot,
  pixelStats,
  parseShown,
  findColor,
  probeTable,
  frames,
  SPACES,
} from './fixtures';
import { referenceMatrices, referenceTrace, rows, type StateLike } from './reference';
import type { Page } from '@playwright/test';
import { modelById, vertexOf, type ModelId } from '../../src/core/models/models';

const TITLES: Record<string, RegExp> = {
  object: /Object space\s+right-handed/,
  world: /World space\s+right-handed/,
  view: /View \(eye\) space\s+right-handed/,
  clip: /Clip space\s+left-handed/,
  ndc: /NDC\s+left-handed/,
  screen: /Screen \(window\) space\s+left-handed/,
};

async function state(page: Page): Promise<StateLike & { probe: number; model: string }> {
  return page.evaluate(() => window.pipeline.getState()) as never;
}

function expectNear(actual: number[], expected: number[], tol: number, what: string) {
  expect(actual.length, what).toBe(expected.length);
  actual.forEach((a, i) => {
    expect(Math.abs(a - expected[i]!), `${what}[${i}]: shown ${a}, reference ${expected[i]}`).toBeLessThanOrEqual(tol);
  });
}

test('six non-blank views, each labelled with its space and handedness', async ({ app }) => {
  await shot(app, 'default-1920x1080');
  for (const s of SPACES) {
    const v = view(app, s);
    await expect(v).toBeVisible();
    await expect(v.locator('.view-title')).toHaveText(TITLES[s]!);
    const box = (await v.boundingBox())!;
    expect(box.width).toBeGreaterThan(250);
    expect(box.height).toBeGreaterThan(200);
    const stats = await pixelStats(app, await shot(v, `view-${s}`));
    // The model (coloured faces or the w ramp) covers a real area, and the view is more than background.
    expect(stats.saturated, `${s}: coloured pixels`).toBeGreaterThan(400);
    expect(stats.nonBackground / stats.total, `${s}: drawn fraction`).toBeGreaterThan(0.02);
    // Axis labels in the space's own convention.
    if (s !== 'screen')
      for (const a of ['x', 'y', 'z']) await expect(v.locator(`.label.axis-${a}`).first()).toHaveText(a);
  }
  await expect(view(app, 'screen').locator('.label.tick').first()).toBeVisible();
  await expect(view(app, 'screen').locator('.label.origin')).toHaveText('(0, 0)');
  await expect(view(app, 'clip').locator('.w-legend')).toContainText('1.5 (near) → 10 (far)');
});

test('the strip shows the four matrices in rows, matching gl-matrix and three.js', async ({ app }) => {
  const s = await state(app);
  const ref = referenceMatrices(s);
  const ids = { modeling: ref.model, viewing: ref.view, projection: ref.projection, viewport: ref.viewport } as const;
  for (const [id, m] of Object.entries(ids)) {
    const expected = rows(m);
    const cells = app.locator(`table.matrix[data-matrix="${id}"] input.cell`);
    await expect(cells).toHaveCount(16);
    const shown = (await cells.evaluateAll((els) => els.map((e) => (e as HTMLInputElement).value))).map(parseShown);
    expectNear(shown, expected.flat(), 5e-5, id);
  }
  // The API returns the same matrices in rows.
  const api = await app.evaluate(() => window.pipeline.matrices());
  expectNear(api.projection.flat(), rows(ref.projection).flat(), 1e-9, 'api projection');
  expectNear(api.model.flat(), rows(ref.model).flat(), 1e-9, 'api model');
  expectNear(api.view.flat(), rows(ref.view).flat(), 1e-6, 'api view');
  expectNear(api.viewport.flat(), rows(ref.viewport).flat(), 1e-9, 'api viewport');
  // Where each stage runs and the handedness of its output, as in the handout.
  await expect(app.locator('.stage[data-stage="projection"]')).toContainText('vertex shader');
  await expect(app.locator('.stage[data-stage="projection"]')).toContainText('left-handed');
  await expect(app.locator('.stage[data-stage="division"]')).toContainText('automatic');
  await expect(app.locator('.stage[data-stage="viewport"]')).toContainText('fixed-function');
});

test('the probe table matches an independent trace, for the default and after changes', async ({ app }) => {
  for (const patch of [
    {},
    { probe: 2 },
    { model: 'cube', probe: 5 },
    { projection: { kind: 'orthographic' } },
    { depth: { range: 'ZO', reversed: true } },
  ]) {
    const r = await app.evaluate((p) => window.pipeline.setState(p), patch);
    expect(r).toEqual({ ok: true });
    await settle(app);
    const s = await state(app);
    // The probed vertex's object coordinates come from the model's data; everything after from gl-matrix.
    const vertex = [...vertexOf(modelById(s.model as ModelId), (s as unknown as { probe: number }).probe)];
    const ref = referenceTrace(s, vertex);
    const shown = await probeTable(app);
    expectNear(shown.object!, ref.object, 5e-5, 'object');
    expectNear(shown.world!, ref.world, 5e-5, 'world');
    expectNear(shown.view!, ref.view, 5e-5, 'view');
    expectNear(shown.clip!, ref.clip, 5e-5, 'clip');
    expectNear(shown.ndc!, ref.ndc!, 5e-5, 'ndc');
    expectNear(shown.screen!, ref.screen!, 5e-3, 'screen');
    const api = await app.evaluate(() => window.pipeline.probe());
    expectNear(api.clip, ref.clip, 1e-6, 'api clip');
    expectNear(api.screen!, ref.screen!, 1e-4, 'api screen');
  }
});

test('a point behind the eye: the table says so instead of showing NDC and pixels', async ({ app }) => {
  // Put the model behind the camera at (2.5, 2, 4.5), looking towards the origin.
  const r = await app.evaluate(() => window.pipeline.setState({ modeling: { translation: [5, 4, 9] } }));
  expect(r.ok).toBe(true);
  await settle(app);
  const shown = await probeTable(app);
  expect(shown.ndc).toBeNull();
  expect(shown.screen).toBeNull();
  await expect(app.locator('table.probe tr[data-space="ndc"] td.behind')).toContainText('behind the eye');
  expect(shown.clip![3]).toBeLessThan(0);
  const api = await app.evaluate(() => window.pipeline.probe());
  expect(api.ndc).toBeNull();
  expect(api.screen).toBeNull();
  // The probe marker is hidden in NDC and screen views, shown in the others (the world view framed again, with a double-click, to hold the moved model).
  await expect(view(app, 'ndc').locator('.probe-marker')).toBeHidden();
  await surface(app, 'world').dblclick({ position: { x: 8, y: 8 } });
  await expect(view(app, 'world').locator('.probe-marker')).toBeVisible();
  await shot(app, 'behind-the-eye');
});

test('setState: a valid patch applies, an invalid one changes nothing and lists the errors', async ({ app }) => {
  const before = await state(app);
  const bad = await app.evaluate(() =>
    window.pipeline.setState({ projection: { perspective: { near: 0, fovyDeg: 200 } } }),
  );
  expect(bad.ok).toBe(false);
  if (!bad.ok) {
    const paths = bad.errors.map((e: { path: string }) => e.path);
    expect(paths).toContain('projection.perspective.near');
    expect(paths).toContain('projection.perspective.fovyDeg');
    expect(bad.errors.find((e: { path: string }) => e.path === 'projection.perspective.near')!.message).toMatch(
      /greater than 0/,
    );
  }
  expect(await state(app)).toEqual(before);

  for (const patch of [
    { nonsense: 1 },
    { viewing: { up: [0, 0, 0] } },
    { viewport: { width: 'wide' } },
    { model: 'dragon' },
    { probe: 999 },
    42,
    null,
  ]) {
    const r = await app.evaluate((p) => window.pipeline.setState(p), patch as never);
    expect(r.ok, JSON.stringify(patch)).toBe(false);
  }
  // Prototype pollution through a patch is impossible.
  const polluted = await app.evaluate(() => {
    const r = window.pipeline.setState(
      JSON.parse('{"__proto__": {"polluted": 1}, "constructor": {"prototype": {"polluted": 1}}}'),
    );
    return { ok: r.ok, polluted: ({} as { polluted?: number }).polluted };
  });
  expect(polluted).toEqual({ ok: false, polluted: undefined });
  expect(await state(app)).toEqual(before);

  const changes: unknown[] = [];
  await app.exposeFunction('recordChange', (s: unknown) => changes.push(s));
  await app.evaluate(() => {
    window.pipeline.on('change', (s) => (window as unknown as { recordChange(s: unknown): void }).recordChange(s));
  });
  const good = await app.evaluate(() =>
    window.pipeline.setState({ projection: { perspective: { fovyDeg: 60, near: 0.5, far: 20, aspect: 1.5 } } }),
  );
  expect(good).toEqual({ ok: true });
  await settle(app);
  await expect.poll(() => changes.length).toBe(1);
  // The reference values of docs/pipeline.md, shown in the strip.
  const cells = (
    await app
      .locator('table.matrix[data-matrix="projection"] input.cell')
      .evaluateAll((els) => els.map((e) => (e as HTMLInputElement).value))
  ).map(parseShown);
  expect(cells).toEqual([1.1547, 0, 0, 0, 0, 1.7321, 0, 0, 0, 0, -1.0513, -1.0256, 0, 0, -1, 0]);
});

test('clicking a vertex in a view probes it, and it is highlighted in all six views', async ({ app }) => {
  await app.evaluate(() => window.pipeline.setState({ model: 'cube', probe: 3 }));
  await settle(app);
  // Where vertex 3 is drawn in the clip view (a view without handles to grab): the probe marker sits on it.
  const marker = (await view(app, 'clip').locator('.probe-marker').boundingBox())!;
  await app.evaluate(() => window.pipeline.setState({ probe: 0 }));
  await settle(app);
  await app.mouse.click(marker.x + marker.width / 2, marker.y + marker.height / 2);
  await settle(app);
  expect((await app.evaluate(() => window.pipeline.probe())).vertex).toBe(3);
  await expect(app.locator('.probe-which')).toContainText('vertex 3 of 8');
  for (const s of SPACES) await expect(view(app, s).locator('.probe-marker')).toBeVisible();
  // The table shows vertex 3 of the cube: (+1, +1, −1) by its bit pattern.
  expect((await probeTable(app)).object).toEqual([1, 1, -1, 1]);
  // The vertex numbers are drawn next to the cube's corners.
  await expect(view(app, 'object').locator('.label.vertex-number')).toHaveCount(8);
  await shot(app, 'cube-probed');
});

test('render on demand: no frame while idle, frames while orbiting, double-click resets the observer', async ({
  app,
}) => {
  const draws = () => app.evaluate(() => (window as unknown as { __draws: number }).__draws);
  const idle0 = await draws();
  await frames(app, 60);
  expect(await draws(), 'draw calls while idle').toBe(idle0);

  const v = view(app, 'object');
  const before = await shot(v, 'orbit-before');
  const box = (await v.boundingBox())!;
  await app.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await app.mouse.down();
  await app.mouse.move(box.x + box.width / 2 + 120, box.y + box.height / 2 + 30, { steps: 8 });
  await app.mouse.up();
  await settle(app);
  expect(await draws()).toBeGreaterThan(idle0);
  const orbited = await shot(v, 'orbit-after');
  expect(orbited.equals(before)).toBe(false);

  await app.mouse.wheel(0, -300);
  await settle(app);
  await v.dblclick({ position: { x: 10, y: box.height - 10 } });
  await settle(app);
  const reset = await shot(v, 'orbit-reset');
  expect(reset.equals(before), 'double-click restores the first view').toBe(true);
  // The probe did not move: a drag is not a click.
  expect((await app.evaluate(() => window.pipeline.probe())).vertex).toBe(7);
});

test('the screen view shows the camera image: the model vanishes when moved out of the frustum', async ({ app }) => {
  const screen = surface(app, 'screen');
  const inside = await pixelStats(app, await shot(screen, 'screen-inside'));
  await app.evaluate(() => window.pipeline.setState({ modeling: { translation: [-30, 0, 0] } }));
  await settle(app);
  const outside = await pixelStats(app, await shot(screen, 'screen-outside'));
  expect(inside.saturated).toBeGreaterThan(1500);
  // Only the blue viewport frame and the red/green axis names stay coloured.
  expect(inside.saturated - outside.saturated, 'the model’s pixels').toBeGreaterThan(1000);
  expect(outside.saturated).toBeLessThan(inside.saturated / 2);
});

test('every viewport carries data-space, and the layout has no horizontal overflow at 1920 × 1080', async ({ app }) => {
  const spaces = await app
    .locator('[data-space].view')
    .evaluateAll((els) => els.map((e) => e.getAttribute('data-space')));
  expect(spaces).toEqual([...SPACES]);
  const overflow = await app.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
  expect(overflow).toBeLessThanOrEqual(0);
});

test('the worked arithmetic writes every product as sums, and its results are the probe table’s', async ({ app }) => {
  const worked = app.locator('details.worked');
  await expect(worked).toBeVisible();
  const result = async (name: string) =>
    parseShown((await worked.locator(`.sum[data-out="${name}"] b`).textContent())!);
  const table = await probeTable(app);
  const pairs: [string, number][] = [
    ['x_world', table.world![0]!],
    ['y_world', table.world![1]!],
    ['z_world', table.world![2]!],
    ['x_view', table.view![0]!],
    ['z_view', table.view![2]!],
    ['x_clip', table.clip![0]!],
    ['w_clip', table.clip![3]!],
    ['x_ndc', table.ndc![0]!],
    ['z_ndc', table.ndc![2]!],
    ['x_screen', table.screen![0]!],
    ['depth', table.screen![2]!],
  ];
  for (const [name, shown] of pairs) expect(Math.abs((await result(name)) - shown), name).toBeLessThan(6e-3);
  // A row is a sum of four products (errata 3), e.g. x_world = a11·p1 + a12·p2 + a13·p3 + t1·1.
  await expect(worked.locator('.sum[data-out="x_world"]')).toHaveText(
    /^x_world = \S+·\S+ \+ \S+·\S+ \+ \S+·\S+ \+ \S+·1 = \S+$/,
  );
  await expect(worked.locator('[data-step="division"] h3')).toContainText('divide by w');
  await expect(worked.locator('[data-step="modeling"] h3')).toContainText('(−0.2, 1, −0.1, 1)');
  // Behind the eye: the division step says so.
  await app.evaluate(() => window.pipeline.setState({ modeling: { translation: [5, 4, 9] } }));
  await settle(app);
  await expect(worked.locator('[data-step="division"]')).toContainText('behind the eye');
  await shot(worked, 'worked-arithmetic');
});

test('an edit rewrites the worked arithmetic in place (the same elements, new numbers), and a change of shape rebuilds it', async ({
  app,
}) => {
  const worked = app.locator('details.worked');
  const zNdc = worked.locator('.sum[data-out="z_ndc"] b');
  const before = await zNdc.elementHandle();
  const shown0 = parseShown((await zNdc.textContent())!);
  await app.evaluate(() => window.pipeline.setState({ projection: { perspective: { far: 4 } } }));
  await expect.poll(async () => parseShown((await zNdc.textContent())!)).not.toBeCloseTo(shown0, 3);
  expect(
    await app.evaluate(([a, b]) => a === b, [before, await zNdc.elementHandle()]),
    'the same element, its text changed',
  ).toBe(true);
  await expect
    .poll(async () => Math.abs(parseShown((await zNdc.textContent())!) - (await probeTable(app)).ndc![2]!))
    .toBeLessThan(6e-3);
  // Behind the eye, the division step has another shape; back in front, it has its sums again.
  await app.evaluate(() => window.pipeline.setState({ modeling: { translation: [5, 4, 9] } }));
  await expect(worked.locator('[data-step="division"]')).toContainText('behind the eye');
  await app.evaluate(() => window.pipeline.setState({ modeling: { translation: [1.9, 0.7, 0.6] } }));
  await expect
    .poll(async () => Math.abs(parseShown((await zNdc.textContent())!) - (await probeTable(app)).ndc![2]!))
    .toBeLessThan(6e-3);
});

test('the division morph: s = 0 shows clip coordinates, s = 1 shows NDC; play runs to the end and stops', async ({
  app,
}) => {
  const clip = view(app, 'clip');
  const slider = clip.locator('#division-morph');
  const where = clip.locator('.morph-where');
  // The last parenthesis of "÷ (1 − s + s·w): the probe is shown at (x, y, z)".
  const shown = async () =>
    (await where.textContent())!
      .match(/\(([^)]*)\)$/)![1]!
      .split(', ')
      .map(parseShown);
  const table = await probeTable(app);
  expect(await shown()).toEqual(table.clip!.slice(0, 3).map((v) => +v.toFixed(3)));
  const before = await shot(clip, 'morph-0');
  await slider.fill('1');
  await settle(app);
  const ndc = await shown();
  ndc.forEach((v, i) => {
    expect(Math.abs(v - table.ndc![i]!)).toBeLessThan(1e-3);
  });
  const after = await shot(clip, 'morph-1');
  expect(after.equals(before)).toBe(false);
  // Play from the start: s runs to 1 in about two seconds, then no more frames are drawn.
  await slider.fill('0');
  await clip.getByRole('button', { name: 'Play the division by w' }).click();
  await expect(clip.locator('.morph-value')).toHaveText('s = 1.00', { timeout: 8000 });
  await settle(app);
  const draws = await app.evaluate(() => (window as unknown as { __draws: number }).__draws);
  await frames(app, 40);
  expect(await app.evaluate(() => (window as unknown as { __draws: number }).__draws)).toBe(draws);
  // Orthographic: w = 1, so nothing moves — and the panel says so.
  await app.evaluate(() => window.pipeline.setState({ projection: { kind: 'orthographic' } }));
  await expect(where).toContainText('w = 1 everywhere');
});

test('the depth panel plots z_ndc and window depth, and its buffer steps follow the formula and n', async ({ app }) => {
  const panel = app.locator('details.depth');
  await panel.locator('summary').click();
  await expect(panel.locator('svg.depth-plot path.curve')).toHaveCount(2);
  const cellAt = (bits: number, col: number) => panel.locator(`tr[data-bits="${bits}"] td`).nth(col);
  const s = await app.evaluate(() => window.pipeline.getState());
  const { near: n, far: f } = s.projection.perspective;
  // Hand formula (NO, perspective): d z_ndc/dz = |2nf/(n−f)| / z², window depth scales it by (f_s − n_s)/2.
  const expected = (bits: number, z: number) =>
    2 ** -bits / (((2 * n * f) / (f - n) / (z * z)) * ((s.viewport.far - s.viewport.near) / 2));
  const read = async (bits: number, col: number) => Number((await cellAt(bits, col).textContent())!.replace('−', '-'));
  expect((await read(24, 2)) / expected(24, f)).toBeCloseTo(1, 2);
  expect((await read(16, 0)) / expected(16, n)).toBeCloseTo(1, 2);
  const farBefore = await read(16, 2);
  await app.evaluate(() => window.pipeline.setState({ projection: { perspective: { near: 3 } } }));
  await settle(app);
  expect(await read(16, 2)).toBeLessThan(farBefore / 1.5); // a larger n: far away the buffer resolves much finer
  await shot(panel, 'depth-panel');
});

test('clipping: new vertices shown where the volume cuts the model; "divide before clipping" shows the wrong result', async ({
  app,
}) => {
  const ndc = view(app, 'ndc');
  const note = ndc.locator('.clip-note');
  const MADE = '#be185d';
  // A small cube well inside the frustum: nothing to clip, no new vertices drawn.
  await app.evaluate(() =>
    window.pipeline.setState({
      model: 'cube',
      modeling: { translation: [0, 0.2, 0], scale: [0.3, 0.3, 0.3], rotationDeg: [0, 0, 0] },
    }),
  );
  await settle(app);
  await expect(note).toHaveText('All of the model is inside the view volume: nothing to clip.');
  expect((await findColor(app, await shot(ndc, 'clip-none'), MADE, 30)).count).toBe(0);
  // The cube around the eye: part of it behind the camera.
  await app.evaluate(() => window.pipeline.setState({ modeling: { translation: [2.5, 1.6, 3.6], scale: [1, 1, 1] } }));
  await settle(app);
  await expect(note).toContainText(/Clipping cut \d+ triangles, dropped \d+, and made \d+ new vertices/);
  await expect(note).toContainText('behind the eye (w ≤ 0)');
  const made = Number((await note.textContent())!.match(/made (\d+) new/)![1]);
  expect(made).toBeGreaterThan(0);
  const right = await shot(ndc, 'clip-cut');
  expect((await findColor(app, right, MADE, 30)).count, 'the new vertices are drawn as dots').toBeGreaterThan(20);
  expect((await findColor(app, await shot(view(app, 'clip'), 'clip-cut-clipview'), MADE, 30)).count).toBeGreaterThan(
    20,
  );
  // The wrong order: the picture changes and the note says why.
  await ndc.locator('#divide-first').check();
  await settle(app);
  await expect(note).toContainText('Wrong order');
  const wrong = await shot(ndc, 'clip-divide-first');
  expect(wrong.equals(right)).toBe(false);
  expect((await findColor(app, wrong, MADE, 30)).count).toBe(0);
});

test('stage cards: the symbolic form typeset by KaTeX beside the numbers, following the depth convention', async ({
  app,
}) => {
  const tex = (stage: string) => app.locator(`.stage[data-stage="${stage}"] .symbolic annotation`).first();
  await expect(app.locator('.stage[data-stage="projection"] .symbolic.typeset .katex')).toBeVisible();
  await expect(tex('projection')).toContainText('\\frac{n+f}{n-f}');
  await expect(tex('projection')).toContainText('\\frac{d}{a}');
  await expect(tex('viewport')).toContainText('\\frac{w_s}{2}');
  await expect(tex('division')).toContainText('w_{\\text{clip}}');
  await app.evaluate(() => window.pipeline.setState({ depth: { range: 'ZO' } }));
  await expect(tex('projection')).toContainText('\\frac{f}{n-f}');
  await expect(tex('viewport')).toContainText('f_s-n_s');
  await app.evaluate(() => window.pipeline.setState({ projection: { kind: 'orthographic' } }));
  await expect(tex('projection')).toContainText('\\frac{2}{r-l}'); // errata 2: not 2n/(r−l)
  for (const s of ['modeling', 'viewing', 'projection', 'division', 'viewport'])
    await expect(app.locator(`.stage[data-stage="${s}"] .explain`)).not.toBeEmpty();
  await shot(app.locator('.strip-wrap'), 'stage-cards');
});

test('when KaTeX cannot load, the symbolic forms stay as plain text', async ({ page }) => {
  await page.route('**/katex-*.js', (r) => r.abort());
  await page.goto('/');
  await page.waitForFunction(() => typeof window.pipeline?.getState === 'function');
  const sym = page.locator('.stage[data-stage="projection"] .symbolic');
  // (The page has given up on KaTeX: the plain text is final.)
  await expect(sym).toHaveClass(/\bplain\b/);
  const text = ((await sym.textContent()) ?? '').replace(/\s+/g, ' ');
  expect(text).toBe('M_projection = [ d/a 0 0 0 ; 0 d 0 0 ; 0 0 (n+f)/(n−f) 2nf/(n−f) ; 0 0 −1 0 ]');
  await expect(sym).not.toHaveClass(/typeset/);
});

test('when KaTeX’s fonts cannot load, the symbolic forms stay as plain text', async ({ page }) => {
  // The script loads, but every KaTeX font (woff2, woff, ttf) fails.
  await page.route(/\/KaTeX_[^/]*\.(woff2?|ttf)$/, (r) => r.abort());
  const fontFailed = page.waitForEvent('requestfailed', (r) => /KaTeX_Main/.test(r.url()));
  await page.goto('/');
  await page.waitForFunction(() => typeof window.pipeline?.getState === 'function');
  await fontFailed; // KaTeX itself is there and asked for its font
  const sym = page.locator('.stage[data-stage="projection"] .symbolic');
  await expect(sym).toHaveClass(/\bplain\b/);
  await expect(sym).not.toHaveClass(/typeset/);
  await expect(sym.locator('.katex')).toHaveCount(0);
  expect(((await sym.textContent()) ?? '').replace(/\s+/g, ' ')).toBe(
    'M_projection = [ d/a 0 0 0 ; 0 d 0 0 ; 0 0 (n+f)/(n−f) 2nf/(n−f) ; 0 0 −1 0 ]',
  );
});

test('the guided tour: steps by button and arrow keys, each with its own link, focusing its views and stage', async ({
  app,
}) => {
  await app.getByRole('button', { name: 'Tour' }).click();
  const tour = app.locator('section.tour');
  await expect(tour).toBeVisible();
  await expect(tour.locator('h2')).toHaveText('How a point becomes a pixel');
  expect(new URL(app.url()).hash).toBe('#tour=0');
  await tour.getByRole('button', { name: 'Next →' }).click();
  await expect(tour.locator('h2')).toHaveText(/Modeling/);
  await expect(app.locator('.view[data-space="world"]')).toHaveClass(/tour-focus/);
  await expect(app.locator('.view[data-space="clip"]')).not.toHaveClass(/tour-focus/);
  await expect(app.locator('.stage[data-stage="modeling"]')).toHaveClass(/tour-focus/);
  await app.locator('body').click({ position: { x: 5, y: 5 } });
  await app.keyboard.press('ArrowRight');
  await app.keyboard.press('ArrowRight');
  await expect(tour.locator('h2')).toHaveText(/Projection/);
  expect(new URL(app.url()).hash).toBe('#tour=3');
  await app.keyboard.press('ArrowLeft');
  await expect(tour.locator('h2')).toHaveText(/Viewing/);
  await shot(app, 'tour-step-2');
  // A link to a step opens the tour there.
  await app.goto('/#tour=4');
  await expect(app.locator('section.tour h2')).toHaveText(/Perspective division/);
  await expect(app.locator('.stage[data-stage="division"]')).toHaveClass(/tour-focus/);
  // Every step: its link, its title, its views and its stage card.
  const steps = [
    [/How a point becomes a pixel/, ['object', 'screen'], null],
    [/Modeling/, ['object', 'world'], 'modeling'],
    [/Viewing/, ['world', 'view'], 'viewing'],
    [/Projection/, ['view', 'clip'], 'projection'],
    [/Perspective division/, ['clip', 'ndc'], 'division'],
    [/Viewport/, ['ndc', 'screen'], 'viewport'],
  ] as const;
  for (const [k, [title, views, stage]] of steps.entries()) {
    await app.goto(`/#tour=${k}`);
    await expect(app.locator('section.tour h2')).toHaveText(title);
    await expect(app.locator('.tour-counter')).toHaveText(`Step ${k + 1} of 6`);
    for (const v of views) await expect(app.locator(`.view[data-space="${v}"]`)).toHaveClass(/tour-focus/);
    if (stage) await expect(app.locator(`.stage[data-stage="${stage}"]`)).toHaveClass(/tour-focus/);
  }
  await expect(app.locator('section.tour').getByRole('button', { name: 'Next →' })).toBeDisabled();
  await app.locator('section.tour').getByRole('button', { name: 'Close the tour' }).click();
  await expect(app.locator('section.tour')).toBeHidden();
  expect(new URL(app.url()).hash).toBe('');
});

test('common mistakes: each erratum has a live demonstration, undone in one step', async ({ app }) => {
  const panel = app.locator('details.mistakes');
  await panel.locator('summary').click();
  await expect(panel.locator('li')).toHaveCount(5);
  const screenBefore = await shot(view(app, 'screen'), 'mistake-before');
  // 1: a in place of d — (2,2) of M_projection becomes a = 1.5 and the image stretches.
  await panel.locator('button[data-mistake="1"]').click();
  await settle(app);
  expect((await app.evaluate(() => window.pipeline.matrices())).projection[1][1]).toBeCloseTo(1.5, 12);
  expect((await shot(view(app, 'screen'), 'mistake-1')).equals(screenBefore)).toBe(false);
  await app.keyboard.press('Control+z');
  await settle(app);
  expect((await app.evaluate(() => window.pipeline.matrices())).projection[1][1]).toBeCloseTo(
    1 / Math.tan((40 * Math.PI) / 360),
    9,
  );
  // 2: the handout's orthographic matrix, typed in: (1, 1) is 2n/(r − l) (by hand, from the box before), so the box it
  // reads as is n times narrower about the same centre; the picture changes.
  const o = ((await app.evaluate(() => window.pipeline.getState())) as unknown as StateLike).projection.orthographic;
  await panel.locator('button[data-mistake="2"]').click();
  await settle(app);
  const s2 = (await app.evaluate(() => window.pipeline.getState())) as unknown as StateLike;
  expect(s2.projection.kind).toBe('orthographic');
  const b = s2.projection.orthographic;
  expect(2 / (b.right - b.left)).toBeCloseTo((2 * o.near) / (o.right - o.left), 9);
  expect((b.right + b.left) / (b.right - b.left)).toBeCloseTo((o.right + o.left) / (o.right - o.left), 9);
  const shown = parseShown(await app.locator('table.matrix[data-matrix="projection"] input.cell').first().inputValue());
  expect(shown).toBeCloseTo((2 * o.near) / (o.right - o.left), 3);
  expect((await shot(view(app, 'screen'), 'mistake-2')).equals(screenBefore)).toBe(false);
  await app.keyboard.press('Control+z');
  await expect
    .poll(async () => ((await app.evaluate(() => window.pipeline.getState())) as unknown as StateLike).projection.kind)
    .toBe('perspective');
  // 3: the array of terms, whose row sums are the probed vertex's world coordinates (gl-matrix and three.js).
  await panel.locator('button[data-mistake="3"]').click();
  const sums = (await panel.locator('li[data-mistake="3"] td.sum').allTextContents()).map((t) =>
    parseShown(t.replace('Σ = ', '')),
  );
  const s3 = (await app.evaluate(() => window.pipeline.getState())) as unknown as StateLike & {
    model: ModelId;
    probe: number;
  };
  const world = referenceTrace(s3, [...vertexOf(modelById(s3.model), s3.probe)]).world;
  sums.forEach((v, i) => {
    expect(Math.abs(v - world[i]!)).toBeLessThan(6e-5);
  });
  // 4: the viewport applied to clip coordinates lands elsewhere (hand: S · (x, y, z, 1) of the reference clip point).
  await panel.locator('button[data-mistake="4"]').click();
  const wrongX = 300 * referenceTrace(s3, [...vertexOf(modelById(s3.model), s3.probe)]).clip[0]! + 300;
  await expect(panel.locator('li[data-mistake="4"] .mistake-out')).toContainText(
    `(${Number(wrongX.toFixed(2))}`.replace('-', '−'),
  );
  // 5: the half-angle reading opens the frustum to 2θ = 80°.
  await panel.locator('button[data-mistake="5"]').click();
  expect((await app.evaluate(() => window.pipeline.getState())).projection.perspective.fovyDeg).toBeCloseTo(80, 9);
  await shot(panel, 'mistakes');
});

test('perspective-correct interpolation: a checkerboard floor in the camera image, correct or affine', async ({
  app,
}) => {
  const screen = view(app, 'screen');
  const DARK = '#292e38'; // the dark checks, (0.16, 0.18, 0.22)
  expect((await findColor(app, await shot(screen, 'checker-off'), DARK, 12)).count).toBeLessThan(300); // only a few text pixels come close
  await screen.locator('#checker-mode').selectOption('correct');
  await settle(app);
  const correct = await shot(screen, 'checker-correct');
  expect((await findColor(app, correct, DARK, 12)).count).toBeGreaterThan(2000);
  await expect(screen.locator('.checker-note').first()).toContainText('Every varying is divided too');
  await screen.locator('#checker-mode').selectOption('affine');
  await settle(app);
  const affine = await shot(screen, 'checker-affine');
  expect(affine.equals(correct)).toBe(false);
  expect((await findColor(app, affine, DARK, 12)).count).toBeGreaterThan(2000);
  await expect(screen.locator('.checker-note').first()).toContainText('Affine');
});

test('z-fighting: two surfaces a hair apart fight when n is small, and stop as n grows', async ({ app }) => {
  const screen = view(app, 'screen');
  const FRONT = '#f59e0b',
    BACK = '#7c3aed';
  await screen.locator('#zfight').check();
  await settle(app);
  const clean = await shot(screen, 'zfight-n-1.5');
  expect((await findColor(app, clean, FRONT, 20)).count).toBeGreaterThan(1200);
  expect((await findColor(app, clean, BACK, 20)).count).toBeLessThan(50);
  await expect(screen.locator('.checker-note').last()).toContainText('they stay apart');
  await app.evaluate(() => window.pipeline.setState({ projection: { perspective: { near: 0.01 } } }));
  await settle(app);
  const fighting = await shot(screen, 'zfight-n-0.01');
  expect((await findColor(app, fighting, BACK, 20)).count).toBeGreaterThan(1000);
  await expect(screen.locator('.checker-note').last()).toContainText('they fight');
});

watchedTest('the demonstrations asked for before their chunk has come are drawn once it comes', async ({ page }) => {
  // Both are set as soon as the API is there, before the first frame: the floor and the surfaces load after it.
  await page.addInitScript(askDemos);
  await page.goto('/');
  await ready(page);
  await settle(page);
  const shown = await shot(view(page, 'screen'), 'demos-before-chunk');
  expect((await findColor(page, shown, '#292e38', 12)).count).toBeGreaterThan(2000); // the floor's dark checks
  expect((await findColor(page, shown, '#f59e0b', 20)).count).toBeGreaterThan(600); // the front surface
});

/** Init script: turn the checker floor and the z-fighting on the moment the API exists. */
function askDemos(): void {
  const w = window as unknown as { pipeline?: { setSession(p: unknown): unknown } };
  const ask = () => (w.pipeline ? w.pipeline.setSession({ checker: 'correct', zFight: true }) : setTimeout(ask, 0));
  ask();
}

test('presenter keys: 1–6 show one view full size and back, space plays the division, ? lists the keys, f goes full screen', async ({
  app,
}) => {
  await app.locator('body').click({ position: { x: 5, y: 5 } });
  const ndc = view(app, 'ndc');
  const small = (await ndc.boundingBox())!;
  await app.keyboard.press('5');
  await settle(app);
  await expect(view(app, 'world')).toBeHidden();
  const big = (await ndc.boundingBox())!;
  expect(big.width * big.height).toBeGreaterThan(small.width * small.height * 4);
  const stats = await pixelStats(app, await shot(ndc, 'presenter-ndc-full'));
  expect(stats.saturated).toBeGreaterThan(2000); // the view is drawn at its new size
  await app.keyboard.press('5');
  await expect(view(app, 'world')).toBeVisible();
  await app.keyboard.press('2');
  await expect(view(app, 'clip')).toBeHidden();
  await app.keyboard.press('Escape');
  await expect(view(app, 'clip')).toBeVisible();
  await app.keyboard.press(' ');
  await expect(view(app, 'clip').locator('.morph-value')).toHaveText('s = 1.00', { timeout: 8000 });
  await app.keyboard.press('?');
  await expect(app.locator('.help')).toBeVisible();
  await expect(app.locator('.help')).toContainText('full size');
  await app.keyboard.press('Escape');
  await expect(app.locator('.help')).toBeHidden();
  // f: full screen, and f again leaves it.
  await app.keyboard.press('f');
  await expect.poll(() => app.evaluate(() => document.fullscreenElement !== null)).toBe(true);
  await app.keyboard.press('f');
  await expect.poll(() => app.evaluate(() => document.fullscreenElement !== null)).toBe(false);
});

test('left-handed spaces are drawn with z pointing away: seen from the observer’s side, z runs right of the y axis where a right-handed z runs left, towards the observer', async ({
  app,
}) => {
  await settle(app);
  for (const [space, hand] of [
    ['object', 'right'],
    ['world', 'right'],
    ['view', 'right'],
    ['clip', 'left'],
    ['ndc', 'left'],
  ] as const) {
    await expect(view(app, space).locator('.view-title')).toContainText(`${hand}-handed`);
    // The axes' names, each at its axis's end (the world view's own axes: x, y, z, not the camera's).
    const at = await view(app, space)
      .locator('.view-labels .label')
      .evaluateAll((ls) =>
        Object.fromEntries(
          ls
            .filter((l) => ['x', 'y', 'z'].includes(l.textContent!.trim()))
            .map((l) => {
              const r = l.getBoundingClientRect();
              return [l.textContent!.trim(), { x: r.left + r.width / 2, y: r.top + r.height / 2 }];
            }),
        ),
      );
    expect(Object.keys(at).sort(), `${space}: its axes named`).toEqual(['x', 'y', 'z']);
    // x runs right in every view; the observer stands on the +x side, above: a z towards it ends left of y, one away right.
    expect(at.x!.x, `${space}: x runs right`).toBeGreaterThan(at.y!.x);
    if (hand === 'right') expect(at.z!.x, `${space}: z towards the observer`).toBeLessThan(at.y!.x);
    else expect(at.z!.x, `${space}: z away from the observer`).toBeGreaterThan(at.y!.x);
  }
});
