import { test as base, expect } from '@playwright/test';
import { appIn, settle, view, shot } from './fixtures';

/** A tablet-like page: touch input (coarse pointer, multi-touch through the DevTools protocol). */
const test = base.extend({
  page: async ({ browser }, use) => {
    const { page, errors, close } = await appIn(browser, { hasTouch: true, viewport: { width: 1280, height: 800 } });
    await settle(page);
    await use(page);
    expect(errors).toEqual([]);
    await close();
  },
});

type Pt = { x: number; y: number };
/** Touch events through one DevTools session (the touch state lives in the session). */
async function touchscreen(page: import('@playwright/test').Page) {
  const cdp = await page.context().newCDPSession(page);
  return (type: 'touchStart' | 'touchMove' | 'touchEnd', points: Pt[]) =>
    cdp.send('Input.dispatchTouchEvent', { type, touchPoints: points.map((p, id) => ({ x: p.x, y: p.y, id })) });
}

test('touch: one finger orbits, two fingers pinch to zoom, a tap probes a vertex', async ({ page }) => {
  const v = view(page, 'object');
  const box = (await v.boundingBox())!;
  const c = { x: box.x + box.width / 2, y: box.y + box.height / 2 };
  const before = await shot(v, 'touch-before');
  const touch = async (type: 'touchStart' | 'touchMove' | 'touchEnd', points: Pt[]) => (await ts)(type, points);
  const ts = touchscreen(page);

  await touch('touchStart', [c]);
  for (let k = 1; k <= 8; k++) await touch('touchMove', [{ x: c.x + 12 * k, y: c.y + 3 * k }]);
  await touch('touchEnd', []);
  await settle(page);
  const orbited = await shot(v, 'touch-orbited');
  expect(orbited.equals(before), 'one-finger drag orbits').toBe(false);

  await touch('touchStart', [{ x: c.x - 20, y: c.y }, { x: c.x + 20, y: c.y }]);
  for (let k = 1; k <= 8; k++) await touch('touchMove', [{ x: c.x - 20 - 8 * k, y: c.y }, { x: c.x + 20 + 8 * k, y: c.y }]);
  await touch('touchEnd', []);
  await settle(page);
  const pinched = await shot(v, 'touch-pinched');
  expect(pinched.equals(orbited), 'pinch zooms').toBe(false);

  // Tap: find where vertex 3 of the cube is drawn (its probe marker), probe another, then tap there.
  await page.evaluate(() => window.pipeline.setState({ model: 'cube', probe: 3 }));
  await settle(page);
  const m = (await view(page, 'ndc').locator('.probe-marker').boundingBox())!;
  await page.evaluate(() => window.pipeline.setState({ probe: 6 }));
  await settle(page);
  await page.touchscreen.tap(m.x + m.width / 2 + 4, m.y + m.height / 2 - 3);
  await settle(page);
  expect((await page.evaluate(() => window.pipeline.probe())).vertex).toBe(3);
});
