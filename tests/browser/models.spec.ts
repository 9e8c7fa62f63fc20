/**
 * Every built-in model, chosen from the menu, shows in all six views (not a blank canvas), and the probe follows it;
 * in the screen view it is drawn where it belongs: inside its bounding box's corners taken to the window by the
 * reference (gl-matrix and three.js), read against the view's own axis ticks.
 */
import type { Page } from '@playwright/test';
import { test, expect, settle, view, shot, pixelStats, findColor, SPACES } from './fixtures';
import { referenceTrace, type StateLike } from './reference';
import { modelById, vertexCount, vertexOf, type ModelId } from '../../src/core/models';

/** A model's bounding box in object space: from its vertices; the teapot (made by the page) is fitted to [−1, 1]³ (src/render/teapotModel.ts). */
function boundsOf(id: ModelId): { lo: number[]; hi: number[] } {
  if (id === 'teapot') return { lo: [-1, -1, -1], hi: [1, 1, 1] };
  const m = modelById(id);
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let k = 0; k < vertexCount(m); k++) vertexOf(m, k).forEach((v, i) => ((lo[i] = Math.min(lo[i]!, v)), (hi[i] = Math.max(hi[i]!, v))));
  return { lo, hi };
}

/**
 * The screen view's picture of the model, measured: the window's axis ticks (their numbers' centres) give the map from
 * window pixels to the page; every pixel inside the viewport that is not the camera image's own grey is the model's,
 * and it must lie inside the box the model's bounding box projects to (by the reference), within 3 px. Returns the
 * count of the model's pixels.
 */
async function screenModelInBounds(app: Page, id: ModelId): Promise<{ inside: number; outside: number }> {
  const s = (await app.evaluate(() => window.pipeline.getState())) as unknown as StateLike;
  const { lo, hi } = boundsOf(id);
  const corners = [0, 1, 2, 3, 4, 5, 6, 7].map((k) => referenceTrace(s, [k & 1 ? hi[0]! : lo[0]!, k & 2 ? hi[1]! : lo[1]!, k & 4 ? hi[2]! : lo[2]!]).screen);
  expect(corners.every((c) => c !== null), 'the bounding box lies in front of the eye').toBe(true);
  const screen = view(app, 'screen');
  // (The numbered ticks: the origin's "(0, 0)" is not one number.)
  const ticks = (await screen.locator('.view-labels .label.tick').evaluateAll((ls) => ls.map((l) => { const r = l.getBoundingClientRect(); return { v: Number(l.textContent!.replace('−', '-')), x: r.left + r.width / 2, y: r.top + r.height / 2 }; }))).filter((t) => Number.isFinite(t.v));
  // x ticks share a row, y ticks a column: the two lines through them give the map (square pixels, y up).
  const rowOf = (t: (typeof ticks)[number]) => ticks.filter((u) => Math.abs(u.y - t.y) < 2).length;
  const xs = ticks.filter((t) => rowOf(t) >= 2), ys = ticks.filter((t) => rowOf(t) < 2);
  expect(xs.length, 'x ticks').toBeGreaterThanOrEqual(2);
  expect(ys.length, 'y ticks').toBeGreaterThanOrEqual(2);
  const fit = (p: { v: number; at: number }[]) => { const [a, b] = [p[0]!, p.at(-1)!]; const k = (b.at - a.at) / (b.v - a.v); return (v: number) => a.at + k * (v - a.v); };
  const pageX = fit(xs.map((t) => ({ v: t.v, at: t.x }))), pageY = fit(ys.map((t) => ({ v: t.v, at: t.y })));
  const vp = s.viewport;
  const box = (wx0: number, wy0: number, wx1: number, wy1: number) => ({ left: Math.min(pageX(wx0), pageX(wx1)), right: Math.max(pageX(wx0), pageX(wx1)), top: Math.min(pageY(wy0), pageY(wy1)), bottom: Math.max(pageY(wy0), pageY(wy1)) });
  const image = box(vp.x, vp.y, vp.x + vp.width, vp.y + vp.height);
  const cx = corners.map((c) => c![0]!), cy = corners.map((c) => c![1]!);
  const bounds = box(Math.min(...cx), Math.min(...cy), Math.max(...cx), Math.max(...cy));
  // The page without its labels (the probe's marker is one), read in page pixels.
  const hide = await app.addStyleTag({ content: '.view-labels { visibility: hidden !important; }' });
  await settle(app);
  const png = await app.screenshot();
  await hide.evaluate((el) => (el as HTMLElement).remove());
  return app.evaluate(
    async ({ b64, image, bounds }) => {
      const bmp = await createImageBitmap(await (await fetch(`data:image/png;base64,${b64}`)).blob());
      const g = new OffscreenCanvas(bmp.width, bmp.height).getContext('2d')!;
      g.drawImage(bmp, 0, 0);
      const k = bmp.width / innerWidth;
      const [x0, y0, x1, y1] = [image.left + 3, image.top + 3, image.right - 3, image.bottom - 3].map((v) => Math.round(v * k));
      const d = g.getImageData(x0!, y0!, x1! - x0!, y1! - y0!).data;
      // The camera image's grey: the commonest colour inside the viewport.
      const seen = new Map<number, number>();
      for (let i = 0; i < d.length; i += 4) {
        const rgb = (d[i]! << 16) | (d[i + 1]! << 8) | d[i + 2]!;
        seen.set(rgb, (seen.get(rgb) ?? 0) + 1);
      }
      const grey = [...seen.entries()].sort((a, b) => b[1] - a[1])[0]![0];
      const [gr, gg, gb] = [grey >> 16, (grey >> 8) & 255, grey & 255];
      let inside = 0, outside = 0;
      for (let i = 0; i < d.length; i += 4) {
        if (Math.abs(d[i]! - gr) + Math.abs(d[i + 1]! - gg) + Math.abs(d[i + 2]! - gb) <= 40) continue;
        const p = i / 4, x = (x0! + (p % (x1! - x0!))) / k, y = (y0! + Math.floor(p / (x1! - x0!))) / k;
        if (x >= bounds.left - 3 && x <= bounds.right + 3 && y >= bounds.top - 3 && y <= bounds.bottom + 3) inside++;
        else outside++;
      }
      return { inside, outside };
    },
    { b64: png.toString('base64'), image, bounds },
  );
}

const MODELS = [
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
  // In the screen view, the model lies where its bounding box projects to, and is drawn there.
  const placed = await screenModelInBounds(app, id as ModelId);
  expect(placed.outside, `${id}: pixels of the model outside its projected bounding box (${placed.inside} inside)`).toBeLessThanOrEqual(2);
  expect(placed.inside, `${id}: the model's pixels in the screen view`).toBeGreaterThan(100);
  for (const [k, s] of SPACES.entries()) {
    const png = await shot(view(app, s), `model-${id}-${s}`);
    const stats = await pixelStats(app, png);
    // Something is drawn beyond the view's furniture: a different picture from the F's, and not blank.
    expect(stats.nonBackground, `${id} in ${s}`).toBeGreaterThan(2000);
    // (The screen view's image is one grey rectangle either way: the model's colours tell the two apart.)
    expect([stats.nonBackground, stats.saturated], `${id} in ${s} changed`).not.toEqual([before[k]!.nonBackground, before[k]!.saturated]);
  }
}

for (const [id, vertices] of MODELS) {
  test(`the ${id} model shows in all six views`, async ({ app }) => {
    test.setTimeout(90_000);
    await showsInAllViews(app, id, vertices);
  });
}

// One test for the million-triangle mesh (it takes a while to make and draw): it shows, and picking goes through a hierarchy.
test('the million-triangle mesh shows in all six views, and a click probes the vertex under the pointer, through a hierarchy built in a worker', async ({ app }) => {
  test.setTimeout(150_000);
  const workers: string[] = [];
  app.on('request', (r) => r.resourceType() === 'script' && /worker/i.test(r.url()) && workers.push(r.url()));
  await showsInAllViews(app, 'mesh-1m', 500_063);
  // The hierarchy is built off the page's thread; the page says when (a performance mark).
  await expect.poll(() => app.evaluate(() => performance.getEntriesByName('pick-index').map((e) => (e as PerformanceMark).detail)), { timeout: 30_000 }).toEqual([{ model: 'mesh-1m', triangles: 1_000_122 }]);
  expect(workers.some((u) => /generateMeshBVH\.worker/.test(u))).toBe(true);
  for (const [target, from] of [[250_000, 0], [123_456, 250_000]] as const) {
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

test('the checker plane keeps its texture where the CPU clips it (NDC), and turns affine with the floor in the camera image', async ({ app }) => {
  const DARK = '#4d4d4d', LIGHT = '#ebebeb'; // 0.3 and 0.92 of the plane's white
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
  const moved = await app.evaluate(async (pngs) => {
    const load = async (b64: string) => {
      const img = await createImageBitmap(await (await fetch(`data:image/png;base64,${b64}`)).blob());
      const c = new OffscreenCanvas(img.width, img.height);
      const g = c.getContext('2d')!;
      g.drawImage(img, 0, 0);
      return g.getImageData(0, 0, img.width, img.height).data;
    };
    const [mask, p, q] = await Promise.all(pngs.map(load));
    let plane = 0, differ = 0;
    for (let i = 0; i < mask!.length; i += 4) {
      const v = mask![i]!;
      if (Math.abs(v - 0x4d) > 8 && Math.abs(v - 0xeb) > 4) continue;
      if (mask![i + 1] !== v || mask![i + 2] !== v) continue;
      plane++;
      if (Math.abs(p![i]! - q![i]!) > 60) differ++;
    }
    return { plane, differ };
  }, [plain, withFloorAffine, withFloorCorrect].map((b) => b.toString('base64')));
  expect(moved.plane).toBeGreaterThan(3000);
  expect(moved.differ).toBeGreaterThan(150);
  expect(plain.equals(withFloorCorrect)).toBe(false); // the floor is on
});
