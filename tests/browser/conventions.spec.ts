/**
 * The conventions switch as a student uses it: pick an API, and the
 * matrices, the NDC and screen views and the stage cards change; checked
 * against gl-matrix and three.js (tests/browser/reference.ts and below).
 */
import { mat4 } from 'gl-matrix';
import { Matrix4, WebGPUCoordinateSystem } from 'three';
import { test, expect, settle, view, shot, pixelStats } from './fixtures';
import { referenceTrace, rows, type StateLike } from './reference';

const DEG = Math.PI / 180;

test('switching to Vulkan flips y in M_projection, turns NDC and the window y-down, and keeps the picture', async ({
  app,
}) => {
  const before = await app.evaluate(() => window.pipeline.probe());
  const gl = await pixelStats(app, await shot(view(app, 'screen'), 'conventions-opengl-screen'));
  expect(gl.saturated, 'the OpenGL picture is drawn').toBeGreaterThan(1000);
  await app.locator('#api-select').selectOption('vulkan');
  await settle(app);
  const s = (await app.evaluate(() => window.pipeline.getState())) as unknown as StateLike & { api: string };
  expect([s.api, s.depth.range]).toEqual(['vulkan', 'ZO']);
  expect(new URL(app.url()).searchParams.get('api')).toBe('vulkan');
  // gl-matrix perspectiveZO with row 2 negated (proj[1][1] *= −1).
  const q = s.projection.perspective;
  const zo = Array.from(
    mat4.perspectiveZO(new Float64Array(16), q.fovyDeg * DEG, q.aspect, q.near, q.far) as Float64Array,
  );
  const want = rows(zo.map((v, k) => (k % 4 === 1 ? -v : v)));
  const P = (await app.evaluate(() => window.pipeline.matrices().projection)) as number[][];
  want.forEach((r, i) => {
    r.forEach((x, j) => {
      expect(P[i]![j]).toBeCloseTo(x, 10);
    });
  });
  // The cells say so: −d in row 2, shown on screen.
  const cell = app.locator('.stage[data-stage="projection"] input.cell').nth(5);
  expect(Number((await cell.inputValue()).replace('−', '-'))).toBeCloseTo(want[1]![1]!, 3);
  await expect(app.locator('.stage[data-stage="projection"] .convention-explain')).toContainText('Vulkan');
  await expect(view(app, 'ndc').locator('.hand')).toHaveText('right-handed');
  await expect(view(app, 'screen').locator('.hand')).toHaveText('right-handed');
  // The same pixel of the same picture, now counted from the top: y' = h_s − y.
  const after = await app.evaluate(() => window.pipeline.probe());
  expect(after.screen![0]).toBeCloseTo(before.screen![0]!, 9);
  expect(after.screen![1]).toBeCloseTo(400 - before.screen![1]!, 9);
  // The picture is still drawn (not a blank or upside-down-culled quad).
  const png = await shot(view(app, 'screen'), 'conventions-vulkan-screen');
  // (Drawn smaller in a small view: the axes move to the top, under the view's controls.)
  expect((await pixelStats(app, png)).saturated).toBeGreaterThan(gl.saturated * 0.3);
  await shot(app, 'conventions-vulkan');
  // The window's origin label sits at the upper left now: above the viewport rectangle's top edge.
  const origin = await view(app, 'screen').locator('.label.origin').boundingBox();
  const ticks = await view(app, 'screen')
    .locator('.label.tick:not(.origin)')
    .evaluateAll((els) =>
      els
        .filter((e) => getComputedStyle(e).visibility !== 'hidden')
        .map(
          (e) =>
            ({ text: e.textContent, ...e.getBoundingClientRect().toJSON() }) as {
              text: string;
              left: number;
              right: number;
              top: number;
            },
        ),
    );
  // The y ticks are the ones left of the y axis (the x ticks run along the top).
  const yTicks = ticks.filter((t) => t.right <= origin!.x + origin!.width + 2).sort((a, b) => a.top - b.top);
  expect(yTicks.map((t) => t.text)).toEqual(['200', '400']); // counting down from the origin
  expect(yTicks[0]!.top).toBeGreaterThan(origin!.y);
});

test('Direct3D, Metal and WebGPU: z in [0, 1] and an upper-left window; WebGPU matches three.js', async ({ app }) => {
  for (const api of ['direct3d', 'metal', 'webgpu'] as const) {
    await app.locator('#api-select').selectOption(api);
    await settle(app);
    const s = (await app.evaluate(() => window.pipeline.getState())) as unknown as StateLike;
    expect(s.depth.range).toBe('ZO');
    const q = s.projection.perspective;
    const top = q.near * Math.tan((q.fovyDeg * DEG) / 2);
    const three = rows(
      new Matrix4().makePerspective(-top * q.aspect, top * q.aspect, top, -top, q.near, q.far, WebGPUCoordinateSystem)
        .elements,
    );
    const P = (await app.evaluate(() => window.pipeline.matrices().projection)) as number[][];
    three.forEach((r, i) => {
      r.forEach((x, j) => {
        expect(P[i]![j]).toBeCloseTo(x, 10);
      });
    });
    // M_viewport negates y; the probe lands where gl-matrix says, counted from the top.
    const V = (await app.evaluate(() => window.pipeline.matrices().viewport)) as number[][];
    expect(V[1]![1]).toBe(-200);
    const ref = referenceTrace(
      { ...s, depth: { range: 'ZO', reversed: false } },
      await app.evaluate(() => window.pipeline.probe().object),
    );
    const probe = await app.evaluate(() => window.pipeline.probe());
    expect(probe.screen![0]).toBeCloseTo(ref.screen![0]!, 9);
    expect(probe.screen![1]).toBeCloseTo(400 - ref.screen![1]!, 9);
    await expect(view(app, 'ndc').locator('.hand')).toHaveText('left-handed');
    await expect(view(app, 'screen').locator('.hand')).toHaveText('right-handed');
  }
  // Back to OpenGL: NO again, y up.
  await app.locator('#api-select').selectOption('opengl');
  expect(await app.evaluate(() => window.pipeline.getState().depth.range)).toBe('NO');
});

test('an infinite far plane: the checkbox sets A = −1, B = −2n, and the stage card says so', async ({ app }) => {
  await app.locator('#infinite-far').check();
  await settle(app);
  const s = (await app.evaluate(() => window.pipeline.getState())) as unknown as StateLike;
  const q = s.projection.perspective;
  const want = rows(
    Array.from(mat4.perspectiveNO(new Float64Array(16), q.fovyDeg * DEG, q.aspect, q.near, Infinity) as Float64Array),
  );
  const P = (await app.evaluate(() => window.pipeline.matrices().projection)) as number[][];
  want.forEach((r, i) => {
    r.forEach((x, j) => {
      expect(P[i]![j]).toBeCloseTo(x, 10);
    });
  });
  expect(P[2]).toEqual([0, 0, -1, -2 * q.near]);
  expect(new URL(app.url()).searchParams.get('inf')).toBe('1');
  // The volume is still drawn (to f) and the views are not blank.
  const png = await shot(view(app, 'world'), 'infinite-far-world');
  expect((await pixelStats(app, png)).saturated).toBeGreaterThan(500);
  // An orthographic box has no infinite form: the checkbox is disabled and says why.
  await app.locator('.stage[data-stage="projection"] input[type="radio"][value="orthographic"]').check();
  await expect(app.locator('#infinite-far')).toBeDisabled();
});

test('matrices as written in math or as stored in memory (column-major), each element with its index', async ({
  app,
}) => {
  const card = (stage: string) => app.locator(`.stage[data-stage="${stage}"]`);
  const shown = (stage: string) =>
    card(stage)
      .locator('input.cell')
      .evaluateAll((cs) => cs.map((c) => Number((c as HTMLInputElement).value.replace('−', '-'))));
  const indexes = (stage: string) => card(stage).locator('.cell-index').allTextContents();
  // Math order: the screen reads the rows of M_projection.
  const P = (await app.evaluate(() => window.pipeline.matrices().projection)) as number[][];
  // The cards update in a task after the change, so the check waits for them (up to the usual timeout).
  const close = async (stage: string, b: number[]) => {
    const off = (a: number[]) => (a.length !== b.length ? Infinity : Math.max(...a.map((x, k) => Math.abs(x - b[k]!))));
    await expect
      .poll(async () => off(await shown(stage)), { message: `${stage} cells against ${b.join(', ')}` })
      .toBeLessThan(5e-4);
  };
  await expect(card('projection').locator('input.cell')).toHaveCount(16); // the strip arrives right after the first frame
  await close('projection', P.flat());
  expect((await indexes('projection')).slice(0, 5)).toEqual(['11', '12', '13', '14', '21']);
  await expect(card('projection').locator('.cell-index').first()).toBeHidden(); // in math the place is the row and column

  await app.getByRole('radio', { name: /as stored in memory/ }).check();
  await expect.poll(() => new URL(app.url()).searchParams.get('order')).toBe('memory');
  // Memory order: the screen reads gl-matrix's array, element [0] to [15].
  const s = (await app.evaluate(() => window.pipeline.getState())) as unknown as StateLike;
  const q = s.projection.perspective;
  const glm = Array.from(
    mat4.perspectiveNO(new Float64Array(16), q.fovyDeg * DEG, q.aspect, q.near, q.far) as Float64Array,
  );
  await close('projection', glm);
  expect(await indexes('projection')).toEqual(Array.from({ length: 16 }, (_, k) => `[${k}]`));
  await expect(card('projection').locator('.cell-index').first()).toBeVisible();
  // [11] is −1 (w = −z) and [14] is 2nf/(n−f): the two the classic transposition bug swaps.
  expect((await shown('projection'))[11]).toBe(-1);
  const el14 = card('projection').locator('input.cell').nth(14);
  await expect(el14).toHaveAttribute('aria-label', /element \[14\] in memory \(row 3, column 4\)/);
  // The composites follow too.
  await app.locator('details.composites summary').click();
  await expect(app.locator('table[data-matrix="pvm"]')).toHaveAttribute('data-order', 'memory');

  // Typing into element [12] of M_object→world sets t_x; arrows move as the screen shows.
  const t12 = card('modeling').locator('input.cell').nth(12);
  await t12.fill('2.5');
  await t12.press('Enter');
  expect(
    await app.evaluate(() => (window.pipeline.getState().modeling.steps[0] as { by: readonly number[] }).by[0]),
  ).toBe(2.5);
  await t12.press('ArrowRight');
  await expect(card('modeling').locator('input.cell').nth(13)).toBeFocused();
  await app.keyboard.press('ArrowDown');
  await expect(card('modeling').locator('input.cell').nth(1)).toBeFocused(); // wraps to the first line: element [1]
  await shot(card('projection'), 'matrix-memory-order');

  await app.getByRole('radio', { name: /as written in math/ }).check();
  await close('projection', P.flat());
});
