/**
 * A scene of parts, as a teacher opens one: chosen in the model menu, each
 * part drawn where three.js's scene graph puts it (tests/browser/reference.ts,
 * never the app's own core), in the world view and in the camera's image,
 * its matrices and its vertices' traces the reference's, and its link.
 */
import type { Page } from '@playwright/test';
import { type mat4, vec4 } from 'gl-matrix';
import { expect, ready, settle, surface, test } from './fixtures';
import { referenceMatrices, threeWorldOfParts, type PartLike, type StateLike } from './reference';

const state = (app: Page) =>
  app.evaluate(() => window.pipeline.getState()) as unknown as Promise<StateLike & { parts: PartLike[]; part: number }>;

const apply = (m: ArrayLike<number>, p: readonly number[]) =>
  Array.from(vec4.transformMat4(vec4.create(), [p[0]!, p[1]!, p[2]!, 1], m as unknown as mat4));

/** The page point where a view shows a point of its space (its surface's `data-observer-from-space`). */
async function pageMap(app: Page, space: string): Promise<(p: readonly number[]) => [number, number]> {
  const el = surface(app, space);
  const rect = (await el.boundingBox())!;
  const observer = (await el.getAttribute('data-observer-from-space'))!.split(' ').map(Number);
  return (p) => {
    const q = apply(observer, p);
    return [rect.x + ((q[0]! / q[3]! + 1) / 2) * rect.width, rect.y + ((1 - q[1]! / q[3]!) / 2) * rect.height];
  };
}

/** The colour of each page point in a screenshot with the labels hidden, and the view's background (its corner). */
async function colours(app: Page, space: string, points: [number, number][]) {
  const hide = await app.addStyleTag({ content: '.view-labels { visibility: hidden !important; }' });
  await settle(app);
  const png = await app.screenshot();
  await hide.evaluate((e) => (e as HTMLElement).remove());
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

const far = (a: number[], b: number[]) => Math.max(...a.map((v, i) => Math.abs(v - b[i]!))) > 40;

test('the solar system from the model menu: each body drawn where three.js’s scene graph puts it, in the world view and in the camera’s image', async ({
  app,
}) => {
  await app.setViewportSize({ width: 1280, height: 720 });
  await app.goto('/?views=world,screen');
  await ready(app);
  await settle(app);
  await app.selectOption('#model-select', 'scene:solar-system');
  await expect.poll(async () => (await state(app)).parts.map((p) => p.name)).toEqual(['sun', 'earth', 'moon']);
  await settle(app);
  const s = await state(app);
  const worlds = threeWorldOfParts(s.parts);
  // Each sphere's centre, the origin of its frame, in world coordinates by the reference.
  const centres = worlds.map((m) => apply(m, [0, 0, 0]));
  const ref = referenceMatrices(s);
  const inWorld = await pageMap(app, 'world');
  // In the screen view a point is at its window x, y: the viewport of P · V · c after the division.
  const windowOf = (c: number[]) => {
    const clip = apply(ref.projection, apply(ref.view, c));
    const w = apply(ref.viewport, [clip[0]! / clip[3]!, clip[1]! / clip[3]!, clip[2]! / clip[3]!]);
    return [w[0]!, w[1]!, 0];
  };
  const inScreen = await pageMap(app, 'screen');
  for (const [space, at] of [
    ['world', centres.map((c) => inWorld(c))],
    ['screen', centres.map((c) => inScreen(windowOf(c)))],
  ] as const) {
    const got = await colours(app, space, at);
    got.points.forEach((c, i) => expect(far(c, got.background), `${s.parts[i]!.name} in the ${space} view`).toBe(true));
  }
  // The API: each part's M_object→world is three.js's matrixWorld, and a moon vertex's world point the reference's.
  for (const part of [0, 1, 2]) {
    const m = await app.evaluate((part) => window.pipeline.matrices({ part })!.model, part);
    const want = worlds[part]!;
    m.forEach((row, i) => row.forEach((v, j) => expect(v).toBeCloseTo(want[4 * j + i]!, 9)));
  }
  const moon = (await app.evaluate(() => window.pipeline.probe({ part: 2, vertex: 0 })))!;
  apply(worlds[2]!, moon.object).forEach((v, i) => expect(moon.world[i]).toBeCloseTo(v, 9));
  expect(await app.evaluate(() => window.pipeline.probe({ part: 5, vertex: 0 }))).toBeNull();
  await app.screenshot({ path: 'test-results/parts-solar.png' });

  // Undo goes back to the scene of one part, redo to the tree; the link carries the tree.
  await app.evaluate(() => window.pipeline.undo());
  expect((await state(app)).parts).toHaveLength(1);
  await app.evaluate(() => window.pipeline.redo());
  await settle(app);
  const url = app.url();
  expect(url).toContain('parts=sun~sphere~-~');
  await app.goto(url);
  await ready(app);
  expect((await state(app)).parts).toEqual(s.parts);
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
