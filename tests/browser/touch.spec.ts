/**
 * A tablet, portrait and landscape, with touch only (coarse pointer,
 * multi-touch through the DevTools protocol): one finger orbits, two fingers
 * pinch to zoom, a tap probes a vertex, and a finger drags a frustum handle.
 */
import { test, expect, type Page } from '@playwright/test';
import { appIn, settle, view, shot, findColor, HANDLE_COLORS } from './fixtures';
import { trsOf } from './reference';

type Pt = { x: number; y: number };
/** Touch events through one DevTools session (the touch state lives in the session). */
async function touchscreen(page: Page) {
  const cdp = await page.context().newCDPSession(page);
  return (type: 'touchStart' | 'touchMove' | 'touchEnd', points: Pt[]) =>
    cdp.send('Input.dispatchTouchEvent', { type, touchPoints: points.map((p, id) => ({ x: p.x, y: p.y, id })) });
}

const TABLETS = [
  ['portrait', { width: 768, height: 1024 }],
  ['landscape', { width: 1024, height: 768 }],
] as const;

for (const [name, viewport] of TABLETS) {
  test(`a tablet, ${name} ${viewport.width}×${viewport.height}: one finger orbits, two fingers pinch, a tap probes, a finger drags the near plane`, async ({
    browser,
  }) => {
    const { page, errors, close } = await appIn(browser, { hasTouch: true, viewport });
    await settle(page);
    const touch = await touchscreen(page);
    const v = view(page, 'object');
    await v.scrollIntoViewIfNeeded();
    const box = (await v.boundingBox())!;
    const c = { x: box.x + box.width / 2, y: box.y + box.height / 2 };
    const before = await shot(v, `touch-${name}-before`);

    await touch('touchStart', [c]);
    for (let k = 1; k <= 8; k++) await touch('touchMove', [{ x: c.x + 12 * k, y: c.y + 3 * k }]);
    await touch('touchEnd', []);
    await settle(page);
    const orbited = await shot(v, `touch-${name}-orbited`);
    expect(orbited.equals(before), 'one-finger drag orbits').toBe(false);

    await touch('touchStart', [
      { x: c.x - 20, y: c.y },
      { x: c.x + 20, y: c.y },
    ]);
    for (let k = 1; k <= 8; k++)
      await touch('touchMove', [
        { x: c.x - 20 - 8 * k, y: c.y },
        { x: c.x + 20 + 8 * k, y: c.y },
      ]);
    await touch('touchEnd', []);
    await settle(page);
    const pinched = await shot(v, `touch-${name}-pinched`);
    expect(pinched.equals(orbited), 'pinch zooms').toBe(false);

    // Tap: find where vertex 3 of the cube is drawn (its probe marker), probe another, then tap there.
    await page.evaluate(() => window.pipeline.setState({ model: 'cube', probe: 3 }));
    await view(page, 'ndc').scrollIntoViewIfNeeded();
    await settle(page);
    const m = (await view(page, 'ndc').locator('.probe-marker').boundingBox())!;
    await page.evaluate(() => window.pipeline.setState({ probe: 6 }));
    await settle(page);
    await page.touchscreen.tap(m.x + m.width / 2 + 4, m.y + m.height / 2 - 3);
    await settle(page);
    expect((await page.evaluate(() => window.pipeline.probe())).vertex).toBe(3);

    // A handle: touch has no hover, so the handles show once a tap gives the view focus (a tap off the model, which probes nothing).
    const eyeView = view(page, 'view');
    await eyeView.scrollIntoViewIfNeeded();
    // (Its top left corner: the frustum's apex, with the near plane's handles, is at the bottom left.)
    const sb = (await eyeView.locator('.view-surface').boundingBox())!;
    await page.touchscreen.tap(sb.x + 10, sb.y + 10);
    const vb = (await eyeView.boundingBox())!;
    await expect(eyeView).toBeFocused();
    expect((await page.evaluate(() => window.pipeline.probe())).vertex, 'the tap off the model probes nothing').toBe(3);
    await settle(page);
    const png = await shot(eyeView, `touch-${name}-handles`);
    const near = await findColor(page, png, HANDLE_COLORS.near);
    const far = await findColor(page, png, HANDLE_COLORS.far);
    expect(near.count, 'the near-plane handle shows').toBeGreaterThan(20);
    const n0 = (await page.evaluate(() => window.pipeline.getState())).projection.perspective.near;
    const [x0, y0] = [vb.x + near.x, vb.y + near.y];
    await touch('touchStart', [{ x: x0, y: y0 }]);
    for (let k = 1; k <= 6; k++)
      await touch('touchMove', [{ x: x0 + ((far.x - near.x) * k) / 20, y: y0 + ((far.y - near.y) * k) / 20 }]);
    await touch('touchEnd', []);
    await settle(page);
    const s = await page.evaluate(() => window.pipeline.getState());
    expect(s.projection.perspective.near, 'the finger pulled the near plane toward the far one').toBeGreaterThan(n0);
    expect(s.projection.perspective.near).toBeLessThan(s.projection.perspective.far);
    await expect(page.locator('#projection-perspective-near')).toHaveValue(
      String(Number(s.projection.perspective.near.toFixed(6))),
    );
    expect(errors).toEqual([]);
    await close();
  });
}

test('a tablet: a finger on a step’s grip drags the step to another place in M, and the model follows', async ({
  browser,
}) => {
  const { page, errors, close } = await appIn(browser, { hasTouch: true, viewport: { width: 768, height: 1024 } });
  await page.goto('/?model=cube&probe=7&steps=rz90;t2,0,0');
  await page.waitForFunction(() => typeof window.pipeline?.getState === 'function');
  await settle(page);
  const panel = page.locator('button.panel-toggle[aria-expanded="false"]');
  if (await panel.isVisible()) await panel.click();
  const items = page.locator('.stage[data-stage="modeling"] .step-list > li');
  await items.nth(1).scrollIntoViewIfNeeded();
  const touch = await touchscreen(page);
  const grip = (await items.nth(1).locator('.step-grip').boundingBox())!;
  const top = (await items.first().boundingBox())!;
  const from = { x: grip.x + grip.width / 2, y: grip.y + grip.height / 2 };
  await touch('touchStart', [from]);
  for (let k = 1; k <= 8; k++) await touch('touchMove', [{ x: from.x, y: from.y + ((top.y + 4 - from.y) * k) / 8 }]);
  await touch('touchEnd', []);
  await settle(page);
  const kinds = await page.evaluate(() => window.pipeline.getState().modeling.steps.map((s) => s.kind));
  expect(kinds, 'the move is now S₁').toEqual(['translate', 'rotate']);
  // T(2, 0, 0) · Rz(90°): the cube's (1, 1, 1) turns to (−1, 1, 1), then moves to (1, 1, 1) (hand calculation).
  const world = (await page.evaluate(() => window.pipeline.probe())).world;
  expect(world.slice(0, 3).map((v) => +v.toFixed(9) + 0)).toEqual([1, 1, 1]);
  expect(errors).toEqual([]);
  await close();
});

test('a touch screen at 1920 × 1080: a tap shows the model’s gizmo, and a finger on its x arrow moves the model along x', async ({
  browser,
}) => {
  // (A large world view: the gizmo's x arrow stands clear of its plane handles, to be found by its colour.)
  const { page, errors, close } = await appIn(browser, {
    viewport: { width: 1920, height: 1080 },
    hasTouch: true,
    isMobile: false,
  });
  await settle(page);
  const touch = await touchscreen(page);
  const world = view(page, 'world');
  const sb = (await world.locator('.view-surface').boundingBox())!;
  // The gizmo is hidden (out of the scene) until the view has focus: a tap off the model gives it.
  const hidden = await findColor(page, await shot(world, 'touch-gizmo-hidden'), '#ff0000');
  expect(hidden.count, 'no gizmo before the tap').toBeLessThan(5);
  await page.touchscreen.tap(sb.x + 12, sb.y + sb.height - 12);
  await expect(world).toBeFocused();
  await settle(page);
  const vb = (await world.boundingBox())!;
  const arrow = await findColor(page, await shot(world, 'touch-gizmo-shown'), '#ff0000');
  expect(arrow.count, 'the gizmo’s x arrow shows').toBeGreaterThan(20);
  const t0 = trsOf((await page.evaluate(() => window.pipeline.getState())).modeling).translation;
  // The arrow's head, below the red pixels' middle (the shaft starts at the model, where the camera's target handle is).
  const head = await findColor(
    page,
    await page.screenshot({ clip: { x: vb.x + arrow.x - 40, y: vb.y + arrow.y + 12, width: 80, height: 60 } }),
    '#ff0000',
  );
  expect(head.count, 'the arrow’s head').toBeGreaterThan(10);
  const [x0, y0] = [vb.x + arrow.x - 40 + head.x, vb.y + arrow.y + 12 + head.y];
  await touch('touchStart', [{ x: x0, y: y0 }]);
  for (let k = 1; k <= 6; k++) await touch('touchMove', [{ x: x0 + 8 * k, y: y0 + 3 * k }]);
  await expect(world.locator('.label.handle-readout'), 'the finger holds the gizmo’s arrow').toHaveText(/^t = \(/);
  await touch('touchEnd', []);
  await settle(page);
  const t1 = trsOf((await page.evaluate(() => window.pipeline.getState())).modeling).translation;
  expect(t1[0], 'the finger moved the model along x').not.toBeCloseTo(t0[0], 3);
  expect(t1[1]).toBeCloseTo(t0[1], 9);
  expect(t1[2]).toBeCloseTo(t0[2], 9);
  expect(errors).toEqual([]);
  await close();
});
