/**
 * Every built-in model, chosen from the menu, shows in all six views, and the probe follows it; in every view it is
 * drawn where it belongs: inside its bounding box's corners taken to that view by the reference (placement.ts).
 */
import type { Page } from '@playwright/test';
import { test, expect, settle, view, shot, pixelStats, findColor, SPACES } from './fixtures';
import { drawnWhereItBelongs, type Box, type Colours } from './placement';
import { FACE_COLORS, modelById, vertexCount, vertexOf, type ModelId } from '../../src/core/models/models';

/** A model's bounding box in object space: from its vertices; the teapot (made by the page) is fitted to [−1, 1]³ (src/render/teapotModel.ts). */
function boundsOf(id: ModelId): Box {
  if (id === 'teapot') return { lo: [-1, -1, -1], hi: [1, 1, 1] };
  const m = modelById(id);
  const lo = [Infinity, Infinity, Infinity],
    hi = [-Infinity, -Infinity, -Infinity];
  for (let k = 0; k < vertexCount(m); k++)
    vertexOf(m, k).forEach((v, i) => {
      lo[i] = Math.min(lo[i]!, v);
      hi[i] = Math.max(hi[i]!, v);
    });
  return { lo, hi };
}

/** The colours of a built-in model's faces (src/core/models/models.ts; the points' dots, src/render/primitives.ts). */
function coloursOf(id: ModelId): Colours {
  if (id === 'points') return { flat: [[0.12, 0.3, 0.85]], dots: true };
  if (id === 'plane') return { flat: [[1, 1, 1]], checker: true };
  if (id === 'mesh-1m') return { flat: [], shell: true };
  return { flat: Object.values(FACE_COLORS).map((c) => [...c]) };
}

const MODELS = [
  ['cube', 8],
  ['sphere', 362],
  ['plane', 9],
  ['points', 125],
  ['teapot', null],
] as const;

/** Choose `id` from the menu, and check that it is in the link, the probe counts its vertices, and all six views draw it. */
async function showsInAllViews(app: Page, id: string, vertices: number | null): Promise<void> {
  const before = await Promise.all(SPACES.map(async (s) => pixelStats(app, await view(app, s).screenshot())));
  await app.locator('#model-select').selectOption(id);
  await expect.poll(() => app.evaluate(() => window.pipeline.getState().model), { timeout: 20_000 }).toBe(id);
  await settle(app);
  expect(new URL(app.url()).searchParams.get('model')).toBe(id);
  const probe = await app.evaluate(() => window.pipeline.probe());
  if (vertices !== null) expect(await app.locator('.probe-nav').textContent()).toMatch(new RegExp(`of ${vertices}\\b`));
  expect(probe.object).toHaveLength(4);
  // In every view, the model lies where its bounding box projects to, and is drawn there.
  await drawnWhereItBelongs(app, id, boundsOf(id as ModelId), coloursOf(id as ModelId));
  for (const [k, s] of SPACES.entries()) {
    const png = await shot(view(app, s), `model-${id}-${s}`);
    const stats = await pixelStats(app, png);
    // Something is drawn beyond the view's furniture: a different picture from the F's, and not blank.
    expect(stats.nonBackground, `${id} in ${s}`).toBeGreaterThan(2000);
    // (The screen view's image is one grey rectangle either way: the model's colours tell the two apart.)
    expect([stats.nonBackground, stats.saturated], `${id} in ${s} changed`).not.toEqual([
      before[k]!.nonBackground,
      before[k]!.saturated,
    ]);
  }
}

test('the F, the model a page starts with, is drawn where it belongs in all six views', async ({ app }) => {
  await drawnWhereItBelongs(app, 'the F', boundsOf('letter-f'), coloursOf('letter-f'));
});

for (const [id, vertices] of MODELS) {
  test(`the ${id} model shows in all six views`, async ({ app }) => {
    test.setTimeout(90_000);
    await showsInAllViews(app, id, vertices);
  });
}

// One test for the million-triangle mesh (it takes a while to make and draw): it shows, and picking goes through a hierarchy.
test('the million-triangle mesh shows in all six views, and a click probes the vertex under the pointer, through a hierarchy built in a worker', async ({
  app,
}) => {
  test.setTimeout(150_000);
  const workers: string[] = [];
  app.on('request', (r) => r.resourceType() === 'script' && /worker/i.test(r.url()) && workers.push(r.url()));
  await showsInAllViews(app, 'mesh-1m', 500_063);
  // The hierarchy is built off the page's thread; the page says when (a performance mark).
  await expect
    .poll(
      () => app.evaluate(() => performance.getEntriesByName('pick-index').map((e) => (e as PerformanceMark).detail)),
      { timeout: 30_000 },
    )
    .toEqual([{ model: 'mesh-1m', triangles: 1_000_122 }]);
  expect(workers.some((u) => /generateMeshBVH\.worker/.test(u))).toBe(true);
  for (const [target, from] of [
    [250_000, 0],
    [123_456, 250_000],
  ] as const) {
    await app.evaluate((probe) => window.pipeline.setState({ probe }), target);
    await settle(app);
    const marker = (await view(app, 'clip').locator('.probe-marker').boundingBox())!;
    const at = { x: marker.x + marker.width / 2, y: marker.y + marker.height / 2 };
    await app.evaluate((probe) => window.pipeline.setState({ probe }), from);
    await settle(app);
    await app.mouse.click(at.x, at.y);
    await expect.poll(() => app.evaluate(() => window.pipeline.getState().probe)).not.toBe(from);
    await settle(app);
    // Vertices lie closer than a pixel here, so the probed one is where the pointer was, within a pixel or so.
    const got = (await view(app, 'clip').locator('.probe-marker').boundingBox())!;
    expect(Math.hypot(got.x + got.width / 2 - at.x, got.y + got.height / 2 - at.y)).toBeLessThan(1.5);
  }
});

test('the checker plane keeps its texture where the CPU clips it (NDC), and turns affine with the floor in the camera image', async ({
  app,
}) => {
  const DARK = '#4d4d4d',
    LIGHT = '#ebebeb'; // 0.3 and 0.92 of the plane's white
  await app.locator('#model-select').selectOption('plane');
  await settle(app);
  // Part of the plane is outside the volume at the default camera: the CPU clips it, and the kept part carries both checks.
  const ndc = await shot(view(app, 'ndc'), 'plane-ndc-clipped');
  expect((await findColor(app, ndc, DARK, 8)).count).toBeGreaterThan(600);
  expect((await findColor(app, ndc, LIGHT, 4)).count).toBeGreaterThan(600);
  expect(await app.locator('.clip-note, .views').first().textContent()).toMatch(/Clipping cut \d+ triangles/);
  // The camera's image: the floor's affine setting applies to the plane's own texture coordinates too.
  const screen = view(app, 'screen');
  const plain = await shot(screen, 'plane-image-correct');
  await screen.locator('#checker-mode').selectOption('affine');
  await settle(app);
  const withFloorAffine = await shot(screen, 'plane-image-affine');
  await screen.locator('#checker-mode').selectOption('correct');
  await settle(app);
  const withFloorCorrect = await shot(screen, 'plane-image-floor-correct');
  // Where the plane is drawn (its checks, in the image without the floor), the two images differ: its checks moved.
  const moved = await app.evaluate(
    async (pngs) => {
      const load = async (b64: string) => {
        const img = await createImageBitmap(await (await fetch(`data:image/png;base64,${b64}`)).blob());
        const c = new OffscreenCanvas(img.width, img.height);
        const g = c.getContext('2d')!;
        g.drawImage(img, 0, 0);
        return g.getImageData(0, 0, img.width, img.height).data;
      };
      const [mask, p, q] = await Promise.all(pngs.map(load));
      let plane = 0,
        differ = 0;
      for (let i = 0; i < mask!.length; i += 4) {
        const v = mask![i]!;
        if (Math.abs(v - 0x4d) > 8 && Math.abs(v - 0xeb) > 4) continue;
        if (mask![i + 1] !== v || mask![i + 2] !== v) continue;
        plane++;
        if (Math.abs(p![i]! - q![i]!) > 60) differ++;
      }
      return { plane, differ };
    },
    [plain, withFloorAffine, withFloorCorrect].map((b) => b.toString('base64')),
  );
  expect(moved.plane).toBeGreaterThan(3000);
  expect(moved.differ).toBeGreaterThan(150);
  expect(plain.equals(withFloorCorrect)).toBe(false); // the floor is on
});
