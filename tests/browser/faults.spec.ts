/**
 * Faults in front of a lecture hall: the GPU context lost and restored, and
 * a browser with no WebGL at all. (A failing KaTeX load is in app.spec.ts.)
 */
import {
  test,
  expect,
  settle,
  view,
  shot,
  pixelStats,
  pngDiff,
  probeTable,
  SPACES,
  watchedTest,
  parseShown,
} from './fixtures';
import { referenceTrace, type StateLike } from './reference';
import { modelById, vertexOf, type ModelId } from '../../src/core/models/models';

test('a lost WebGL context: a notice while it lasts, the edits still work, and everything is drawn again with the state intact', async ({
  app,
}) => {
  await app.evaluate(() =>
    window.pipeline.setState({ model: 'cube', probe: 3, projection: { perspective: { fovyDeg: 50 } } }),
  );
  await settle(app);
  const before = await Promise.all(SPACES.map((s) => view(app, s).screenshot()));
  const notice = app.locator('.context-notice');
  await expect(notice).toBeHidden();
  await app.evaluate(() => {
    const gl = document.querySelector('canvas')!.getContext('webgl2')!;
    (window as unknown as { __lose: WEBGL_lose_context }).__lose = gl.getExtension('WEBGL_lose_context')!;
    (window as unknown as { __lose: WEBGL_lose_context }).__lose.loseContext();
  });
  await expect(notice).toBeVisible();
  await expect(notice).toHaveAttribute('role', 'status');
  await shot(app.locator('.views'), 'context-lost');
  // While it lasts, the matrices and the tables follow edits.
  await app.evaluate(() => window.pipeline.setState({ projection: { perspective: { fovyDeg: 60 } } }));
  const cell = app.locator('table.matrix[data-matrix="projection"] input.cell').first();
  await expect
    .poll(async () => parseShown(await cell.inputValue()))
    .toBeCloseTo(
      1 / Math.tan(Math.PI / 6) / (await app.evaluate(() => window.pipeline.getState().projection.perspective.aspect)),
      3,
    );
  await app.evaluate(() => window.pipeline.setState({ projection: { perspective: { fovyDeg: 50 } } }));
  await app.evaluate(() => (window as unknown as { __lose: WEBGL_lose_context }).__lose.restoreContext());
  await expect(notice).toBeHidden();
  await settle(app);
  expect(await app.evaluate(() => window.pipeline.getState().probe)).toBe(3);
  for (const [k, s] of SPACES.entries()) {
    const png = await shot(view(app, s), `context-restored-${s}`);
    // The same picture as before the loss, pixel for pixel (antialiasing may shade a few edge pixels otherwise);
    // a blank, mirrored or shifted redraw differs in thousands.
    const d = await pngDiff(app, png, before[k]!);
    const { total, saturated } = await pixelStats(app, png);
    expect(d.count, `${s}: pixels that differ from before the loss (by up to ${d.max})`).toBeLessThan(0.002 * total);
    expect(saturated, `${s}: the model is drawn`).toBeGreaterThan(200);
  }
});

watchedTest(
  'no WebGL at all: a clear message where the views would be, and the matrices, tables and cards still work',
  async ({ page }) => {
    await page.addInitScript(() => {
      const get = HTMLCanvasElement.prototype.getContext;
      HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, ...rest: unknown[]) {
        return /webgl/i.test(type)
          ? null
          : (get as (...a: unknown[]) => RenderingContext | null).call(this, type, ...rest);
      } as typeof HTMLCanvasElement.prototype.getContext;
    });
    await page.goto('/');
    await expect(page.locator('.fatal[role="alert"]')).toContainText(
      'The 3D views could not start (this browser or device offers no WebGL 2)',
    );
    await expect(page.locator('.fatal')).toContainText('The matrices and the probe table still work.');
    await page.locator('.stage[data-stage="projection"] input.cell').first().waitFor();
    // Edit through a field, as a student would: the matrix, the probe table and the card follow.
    const fovy = page.locator('.stage[data-stage="projection"] input.param-number[aria-label^="theta fovy"]');
    await fovy.fill('90');
    await fovy.press('Enter');
    const aspect = await page.evaluate(() => window.pipeline.getState().projection.perspective.aspect);
    await expect
      .poll(async () =>
        parseShown(await page.locator('table.matrix[data-matrix="projection"] input.cell').first().inputValue()),
      )
      .toBeCloseTo(1 / aspect, 3);
    // The probe table shows the probed vertex's NDC by the reference (gl-matrix and three.js, from the state).
    const st = (await page.evaluate(() => window.pipeline.getState())) as unknown as StateLike & {
      model: ModelId;
      probe: number;
    };
    const ndc = referenceTrace(st, [...vertexOf(modelById(st.model), st.probe)]).ndc!;
    await expect
      .poll(async () => (await probeTable(page)).ndc?.map((v, k) => Math.abs(v - ndc[k]!) < 1e-3))
      .toEqual([true, true, true]);
    await shot(page.locator('body'), 'no-webgl');
  },
);

test('the panels’ chunk lost on the way: the page says so under the bar, the views still draw and answer, and a reload brings the panels with the scene', async ({
  page,
}) => {
  let lost = true;
  // (What waits for the chunk says nothing more: no exception escapes the page.)
  const escaped: string[] = [];
  page.on('pageerror', (e) => escaped.push(e.message));
  await page.route(/\/assets\/afterFirstFrame-[^/]*\.js$/, (r) => (lost ? r.abort('connectionreset') : r.continue()));
  await page.goto('/?fovy=50');
  const alert = page.getByRole('alert').filter({ hasText: 'The teaching panels could not load' });
  await expect(alert).toBeVisible();
  await expect(alert).toContainText('The views still work');
  // Under the bar, not over the views.
  const bar = (await page.locator('header').first().boundingBox())!;
  const box = (await alert.boundingBox())!;
  expect(box.y).toBeGreaterThanOrEqual(bar.y + bar.height - 1);
  await expect(page.locator('.probe-panel')).toHaveCount(0);
  // The views drew the scene of the link.
  for (const s of ['world', 'clip'] as const) {
    const { saturated } = await pixelStats(page, await shot(view(page, s), `panels-lost-${s}`));
    expect(saturated, `${s}: the model is drawn`).toBeGreaterThan(200);
  }
  // The network is back: the button reloads, and the panels come with the same scene.
  lost = false;
  await alert.getByRole('button', { name: 'Reload the page' }).click();
  await page.waitForFunction(() => performance.getEntriesByName('panels-ready').length > 0);
  await expect(page.getByRole('alert').filter({ hasText: 'The teaching panels could not load' })).toHaveCount(0);
  await expect(page.locator('.probe-panel')).toBeVisible();
  expect(await page.evaluate(() => window.pipeline.getState().projection.perspective.fovyDeg)).toBe(50);
  expect(escaped).toEqual([]);
});
