/**
 * A scene of parts, as a teacher opens one: chosen in the model menu, each
 * part drawn where three.js's scene graph puts it (tests/browser/reference.ts,
 * never the app's own core), in the world view and in the camera's image,
 * its matrices and its vertices' traces the reference's, and its link.
 */
import AxeBuilder from '@axe-core/playwright';
import type { Page } from '@playwright/test';
import { type mat4, vec4 } from 'gl-matrix';
import { expect, pageMapOf, ready, settle, shotWithoutLabels, surface, test } from './fixtures';
import { referenceMatrices, referenceWindowOf, threeWorldOfParts, type PartLike, type StateLike } from './reference';

const state = (app: Page) =>
  app.evaluate(() => window.pipeline.getState()) as unknown as Promise<StateLike & { parts: PartLike[]; part: number }>;

/** m · (p, 1) by gl-matrix, in 64-bit floats (vec4.create() would be 32-bit). */
const apply = (m: ArrayLike<number>, p: readonly number[]) =>
  Array.from(
    vec4.transformMat4(new Float64Array(4) as unknown as vec4, [p[0]!, p[1]!, p[2]!, 1], m as unknown as mat4),
  );

/** The colour of each page point in a screenshot with the labels hidden, and the view's background (its corner). */
async function colours(app: Page, space: string, points: [number, number][]) {
  const png = await shotWithoutLabels(app);
  const rect = (await surface(app, space).boundingBox())!;
  return app.evaluate(
    async ({ b64, points, corner }) => {
      const bmp = await createImageBitmap(await (await fetch(`data:image/png;base64,${b64}`)).blob());
      const g = new OffscreenCanvas(bmp.width, bmp.height).getContext('2d')!;
      g.drawImage(bmp, 0, 0);
      const k = bmp.width / innerWidth;
      const at = ([x, y]: [number, number]) =>
        Array.from(g.getImageData(Math.round(x * k), Math.round(y * k), 1, 1).data).slice(0, 3);
      return { points: points.map(at), background: at(corner) };
    },
    { b64: png.toString('base64'), points, corner: [rect.x + 3, rect.y + rect.height - 3] as [number, number] },
  );
}

/** Matrix rows the API gave against a column-major reference, to 9 decimals. */
function expectMatrix(rows: readonly (readonly number[])[], want: ArrayLike<number>): void {
  for (const [i, row] of rows.entries()) for (const [j, v] of row.entries()) expect(v).toBeCloseTo(want[4 * j + i]!, 9);
}
/** A point against its reference, to 9 decimals. */
function expectPoint(got: readonly number[], want: readonly number[]): void {
  for (const [i, v] of want.entries()) expect(got[i]).toBeCloseTo(v, 9);
}

/** A projector's page with the world and screen views, and the solar system chosen from the model menu. */
async function solarSystem(app: Page): Promise<void> {
  await app.setViewportSize({ width: 1280, height: 720 });
  await app.goto('/?views=world,screen');
  await ready(app);
  await settle(app);
  await app.selectOption('#model-select', 'scene:solar-system');
  await expect.poll(async () => (await state(app)).parts.map((p) => p.name)).toEqual(['sun', 'earth', 'moon']);
}

const far = (a: number[], b: number[]) => Math.max(...a.map((v, i) => Math.abs(v - b[i]!))) > 40;

test('the solar system from the model menu: each body drawn where three.js’s scene graph puts it, in the world view and in the camera’s image', async ({
  app,
}) => {
  await solarSystem(app);
  await settle(app);
  const s = await state(app);
  const worlds = threeWorldOfParts(s.parts);
  // Each sphere's centre, the origin of its frame, in world coordinates by the reference.
  const centres = worlds.map((m) => apply(m, [0, 0, 0]));
  const ref = referenceMatrices(s);
  const inWorld = await pageMapOf(app, 'world');
  // In the screen view a point is at its window x, y: the viewport of P · V · c after the division.
  const windowOf = (c: number[]) => {
    const w = referenceWindowOf(s, apply(ref.projection, apply(ref.view, c)));
    return [w[0]!, w[1]!, 0];
  };
  const inScreen = await pageMapOf(app, 'screen');
  for (const [space, at] of [
    ['world', centres.map((c) => inWorld(c))],
    ['screen', centres.map((c) => inScreen(windowOf(c)))],
  ] as const) {
    const got = await colours(app, space, at);
    for (const [i, c] of got.points.entries())
      expect(far(c, got.background), `${s.parts[i]!.name} in the ${space} view`).toBe(true);
  }
  // The API: each part's M_object→world is three.js's matrixWorld, and a moon vertex's world point the reference's.
  for (const part of [0, 1, 2]) {
    const m = await app.evaluate((part) => window.pipeline.matrices({ part })!.model, part);
    expectMatrix(m, worlds[part]!);
  }
  const moon = (await app.evaluate(() => window.pipeline.probe({ part: 2, vertex: 0 })))!;
  expectPoint(moon.world, apply(worlds[2]!, moon.object));
  expect(await app.evaluate(() => window.pipeline.probe({ part: 5, vertex: 0 }))).toBeNull();
  await app.screenshot({ path: 'test-results/parts-solar.png' });

  // Undo goes back to the scene of one part, redo to the tree; the link carries the tree.
  await app.evaluate(() => window.pipeline.undo());
  expect((await state(app)).parts).toHaveLength(1);
  await app.evaluate(() => window.pipeline.redo());
  await expect.poll(() => app.url()).toContain('parts=sun~sphere~-~');
  const url = app.url();
  await app.goto(url);
  await ready(app);
  expect((await state(app)).parts).toEqual(s.parts);
  // The page opened again without a link: the scene kept in this browser is the tree, the part in hand and all.
  await app.evaluate(() => window.pipeline.setState({ part: 2 }));
  await expect.poll(() => app.evaluate(() => localStorage.getItem('pipeline-visualizer:scene'))).toMatch(/part=2(&|$)/);
  await app.goto('/?views=world,screen');
  await ready(app);
  await expect.poll(async () => (await state(app)).part).toBe(2);
  expect((await state(app)).parts).toEqual(s.parts);
});

test('the student’s shader runs on every part with that part’s modelMatrix: each part’s clip row and its pixels follow the shader', async ({
  app,
}) => {
  await solarSystem(app);
  // The textbook's product, then every vertex half the picture's width to the left: NDC x − 0.5.
  const source = [
    '#version 300 es',
    'uniform mat4 modelMatrix, viewMatrix, projectionMatrix;',
    'in vec3 position;',
    'void main() {',
    '  gl_Position = projectionMatrix * viewMatrix * modelMatrix * vec4(position, 1.0);',
    '  gl_Position.x -= 0.5 * gl_Position.w;',
    '}',
  ].join('\n');
  expect(await app.evaluate((s) => window.pipeline.shader.set(s), source)).toEqual({ ok: true });
  await settle(app);
  const s = await state(app);
  const worlds = threeWorldOfParts(s.parts);
  const ref = referenceMatrices(s);
  const shaded = (world: number[]) => {
    const c = apply(ref.projection, apply(ref.view, world));
    return [c[0]! - 0.5 * c[3]!, c[1]!, c[2]!, c[3]!];
  };
  // The clip row of a vertex of each part is the shader's, from that part's own M_object→world (float32 on the GPU).
  for (const part of [0, 1, 2]) {
    const t = (await app.evaluate((part) => window.pipeline.probe({ part, vertex: 7 }), part))!;
    const want = shaded(apply(worlds[part]!, t.object));
    for (const [i, v] of want.entries()) expect(t.clip[i]).toBeCloseTo(v, 4);
  }
  // Each body's centre, as the shader moves it, is drawn in the screen view; where the matrices alone put the moon, nothing is.
  const windowOf = (c: number[]) => {
    const w = referenceWindowOf(s, c);
    return [w[0]!, w[1]!, 0];
  };
  const inScreen = await pageMapOf(app, 'screen');
  const centres = worlds.map((m) => apply(m, [0, 0, 0]));
  const moved = await colours(
    app,
    'screen',
    centres.map((c) => inScreen(windowOf(shaded(c)))),
  );
  for (const [i, c] of moved.points.entries())
    expect(far(c, moved.background), `${s.parts[i]!.name}, moved by the shader`).toBe(true);
  const unmoved = apply(ref.projection, apply(ref.view, centres[2]!));
  // (Against the window's own grey, at its top right corner, where no body is.)
  const { points: left } = await colours(app, 'screen', [inScreen(windowOf(unmoved)), inScreen([595, 395, 0])]);
  expect(far(left[0]!, left[1]!), 'the moon where the matrices alone put it').toBe(false);
  await app.screenshot({ path: 'test-results/parts-shader.png' });
});

test('a link whose parts go round in a circle is refused with its message; the rest of the link applies', async ({
  app,
}) => {
  await app.goto('/?parts=a~cube~-~none|b~cube~2~none|c~cube~1~none&near=2');
  await ready(app);
  await expect(app.locator('.notice li[data-param="parts"]')).toContainText('leads back round');
  const s = await state(app);
  expect(s.parts).toHaveLength(1);
  expect(s.projection.perspective.near).toBe(2);
});

test('the parts card: choose a part to edit its steps, rename it, move it under another parent, remove one with what is under it; undo brings each back', async ({
  app,
}) => {
  await app.goto('/');
  await ready(app);
  await app.selectOption('#model-select', 'scene:robot-arm');
  const card = app.locator('.modeling-parts');
  const picks = card.locator('.part-pick');
  await expect(picks).toHaveCount(4);
  await expect(card.locator('.parts-lesson')).toContainText('the forearm and the hand follow');
  // The hand, chosen: the probe is its vertex, and its world point is three.js's.
  await picks.filter({ hasText: /^hand/ }).click();
  await expect(picks.filter({ hasText: /^hand/ })).toHaveAttribute('aria-pressed', 'true');
  await expect(card.locator('.parts-stack')).toHaveText(/M_base · M_upper arm · M_forearm · M_hand/);
  const probeWorld = async () => {
    const s = await state(app);
    const m = threeWorldOfParts(s.parts)[s.part]!;
    const p = (await app.evaluate(() => window.pipeline.probe()))!;
    expectPoint(p.world, apply(m, p.object));
  };
  await settle(app);
  await probeWorld();
  // The worked arithmetic takes the vertex up the stack: the hand's frame, the forearm's, …, the world.
  await expect(app.locator('.through-stack li')).toHaveCount(5);
  await expect(app.locator('.through-stack li').last()).toContainText('the world');

  // Its steps are the hand's: turning the forearm moves the hand (a child follows its parent).
  await picks.filter({ hasText: /^forearm/ }).click();
  await app.evaluate(() =>
    window.pipeline.setState({
      modeling: {
        steps: [
          { kind: 'translate', by: [0, 1, 0] },
          { kind: 'rotate', axis: 'z', deg: -45 },
        ],
      },
    }),
  );
  const moved = threeWorldOfParts((await state(app)).parts)[3]!;
  const m = await app.evaluate(() => window.pipeline.matrices({ part: 3 })!.model);
  expectMatrix(m, moved);

  // Rename, with a bad name refused beside the field.
  const name = card.locator('#part-name');
  await name.fill('');
  await name.press('Enter');
  await expect(card.locator('#part-name-error')).toContainText('name must be 1 to 40 characters');
  await name.fill('elbow');
  await name.press('Enter');
  await expect(card.locator('#part-name-error')).toBeHidden();
  expect((await state(app)).parts[2]!.name).toBe('elbow');

  // Move the hand under the base: it is placed in the base's frame now.
  await picks.filter({ hasText: /^hand/ }).click();
  await card.locator('#part-parent').selectOption({ label: 'base' });
  let s = await state(app);
  expect(s.parts[3]!.parent).toBe(0);
  const under = threeWorldOfParts(s.parts)[3]!;
  expectMatrix(await app.evaluate(() => window.pipeline.matrices().model), under);

  // Remove the upper arm: the elbow goes with it (the hand, now the base's, stays), after a confirmation.
  await picks.filter({ hasText: /^upper arm/ }).click();
  await card.getByRole('button', { name: 'Remove…' }).click();
  await expect(card.locator('.part-confirm')).toContainText('Remove “upper arm” and the part under it?');
  await card.locator('.part-confirm').getByRole('button', { name: 'Remove', exact: true }).click();
  s = await state(app);
  expect(s.parts.map((p) => [p.name, p.parent])).toEqual([
    ['base', null],
    ['hand', 0],
  ]);
  await app.evaluate(() => window.pipeline.undo());
  expect((await state(app)).parts.map((p) => p.name)).toEqual(['base', 'upper arm', 'elbow', 'hand']);
  // (Choosing a part is a step too, as choosing a vertex is: two undos take back the choice and the move under the base.)
  const undo = (n: number) => app.evaluate((n) => Array.from({ length: n }, () => window.pipeline.undo()), n);
  await undo(2);
  expect((await state(app)).parts[3]!.parent).toBe(2);
  await undo(2);
  s = await state(app);
  expect(s.parts.map((p) => [p.name, p.parent])).toEqual([
    ['base', null],
    ['upper arm', 0],
    ['forearm', 1],
    ['hand', 2],
  ]);
});

for (const theme of ['light', 'dark', 'projector'])
  test(`axe finds nothing in the parts card and the world view of a scene of parts (${theme})`, async ({ app }) => {
    await app.goto(`/?theme=${theme}`);
    await ready(app);
    await app.selectOption('#model-select', 'scene:car');
    await expect(app.locator('.modeling-parts .part-pick')).toHaveCount(5);
    await app.locator('.modeling-parts .part-pick').nth(2).click();
    await app
      .locator('.modeling-parts')
      .getByRole('button', { name: /^Remove/ })
      .click();
    await settle(app);
    const r = await new AxeBuilder({ page: app }).analyze();
    expect(r.violations.map((v) => `${v.id}: ${v.nodes.slice(0, 3).map((n) => n.target.join(' '))}`)).toEqual([]);
    await app.screenshot({ path: `test-results/parts-car-${theme}.png` });
  });

test('an embed draws the tree its link names, each part’s name at its frame in the world view', async ({ app }) => {
  await app.goto('/?embed=1&views=world,screen&parts=sun~sphere~-~ry0|earth~sphere~0~ry40;t3.5,0,0;s0.4&part=1');
  await ready(app);
  await settle(app);
  await expect(app.locator('.label.part-name:visible')).toHaveText(['sun', 'earth']);
  const s = await state(app);
  expect(s.part).toBe(1);
  // The earth's name sits at its frame's origin, where three.js puts it, through the view's own map.
  const earth = apply(threeWorldOfParts(s.parts)[1]!, [0, 0, 0]);
  const [x, y] = (await pageMapOf(app, 'world'))(earth);
  const box = (await app.locator('.label.part-name', { hasText: 'earth' }).boundingBox())!;
  expect(Math.abs(box.x + box.width / 2 - x)).toBeLessThan(box.width);
  expect(Math.abs(box.y + box.height / 2 - y)).toBeLessThan(3 * box.height);
});
