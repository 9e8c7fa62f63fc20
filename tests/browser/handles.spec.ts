import { test, expect, settle, view, shot, findColor, HANDLE_COLORS } from './fixtures';
import type { Locator, Page } from '@playwright/test';

const { near: NEAR, far: FAR, fovy: FOVY, eye: EYE } = HANDLE_COLORS; // (dragging by touch: touch.spec.ts)

const state = (page: Page) => page.evaluate(() => window.pipeline.getState());

/** Hover a view so that its handles show, then find a handle by its colour; page coordinates. */
async function handle(page: Page, v: Locator, color: string, name: string) {
  const box = (await v.boundingBox())!;
  await page.mouse.move(box.x + 8, box.y + box.height - 8);
  await settle(page);
  const png = await shot(v, `handles-${name}`);
  const at = await findColor(page, png, color);
  expect(at.count, `${name} handle is drawn`).toBeGreaterThan(20);
  return { x: box.x + at.x, y: box.y + at.y, box };
}

test('drag the far plane in the view space with the mouse: f follows, the value shows, one undo step', async ({ app }) => {
  const v = view(app, 'view');
  const far = await handle(app, v, FAR, 'far');
  const near = await handle(app, v, NEAR, 'near');
  const f0 = (await state(app)).projection.perspective.far;
  await app.mouse.move(far.x, far.y);
  await app.mouse.down();
  // Towards the near plane: f must shrink.
  for (let k = 1; k <= 6; k++) await app.mouse.move(far.x + ((near.x - far.x) * k) / 12, far.y + ((near.y - far.y) * k) / 12);
  await expect(v.locator('.label.handle-readout')).toHaveText(/^f = \d/);
  await shot(v, 'handles-far-dragging');
  await app.mouse.up();
  await settle(app);
  const f1 = (await state(app)).projection.perspective.far;
  expect(f1).toBeLessThan(f0);
  expect(f1).toBeGreaterThan((await state(app)).projection.perspective.near);
  await expect(app.locator('#projection-perspective-far')).toHaveValue(String(Number(f1.toFixed(6))));
  await app.keyboard.press('Control+z');
  expect((await state(app)).projection.perspective.far).toBe(f0);
});

test('drag the top edge of the frustum in the world view: θ_fovy opens', async ({ app }) => {
  const v = view(app, 'world');
  const top = await handle(app, v, FOVY, 'fovy');
  const fovy0 = (await state(app)).projection.perspective.fovyDeg;
  await app.mouse.move(top.x, top.y);
  await app.mouse.down();
  for (let k = 1; k <= 6; k++) await app.mouse.move(top.x, top.y - 6 * k);
  await expect(v.locator('.label.handle-readout')).toHaveText(/θ_fovy = \d/);
  await app.mouse.up();
  await settle(app);
  const fovy1 = (await state(app)).projection.perspective.fovyDeg;
  expect(fovy1).toBeGreaterThan(fovy0);
  await expect(app.locator('#projection-perspective-fovyDeg')).toHaveValue(String(Number(fovy1.toFixed(6))));
  // The probe followed: its clip coordinates use the new θ_fovy (d = 1/tan(θ/2) in row 2).
  const m = await app.evaluate(() => window.pipeline.matrices());
  expect(m.projection[1][1]).toBeCloseTo(1 / Math.tan((fovy1 * Math.PI) / 360), 9);
});

test('dragging the near plane past the far plane is refused with the reason, and the last valid n stays', async ({ app }) => {
  const v = view(app, 'view');
  const near = await handle(app, v, NEAR, 'near2');
  const far = await handle(app, v, FAR, 'far2');
  await app.mouse.move(near.x, near.y);
  await app.mouse.down();
  const beyond = { x: near.x + (far.x - near.x) * 1.4, y: near.y + (far.y - near.y) * 1.4 };
  for (let k = 1; k <= 8; k++) await app.mouse.move(near.x + ((beyond.x - near.x) * k) / 8, near.y + ((beyond.y - near.y) * k) / 8);
  await expect(v.locator('.label.handle-readout')).toContainText('less than f');
  await app.mouse.up();
  await settle(app);
  const s = await state(app);
  expect(s.projection.perspective.near).toBeLessThan(s.projection.perspective.far);
});

test.describe('at 1920 × 1080', () => {
  // The gizmo's x arrow must stand clear of its plane handles to be found by colour: a large world view.
  test.use({ viewport: { width: 1920, height: 1080 } });
  test('move the model with the gizmo: t changes, one undo step', async ({ app }) => {
    const v = view(app, 'world');
    // TransformControls draws its x arrow in pure red.
    const arrow = await handle(app, v, '#ff0000', 'gizmo-x');
    const t0 = (await state(app)).modeling.translation;
    await app.mouse.move(arrow.x, arrow.y);
    await app.mouse.down();
    for (let k = 1; k <= 6; k++) await app.mouse.move(arrow.x + 8 * k, arrow.y + 3 * k);
    await expect(v.locator('.label.handle-readout')).toHaveText(/^t = \(/);
    await app.mouse.up();
    await settle(app);
    const t1 = (await state(app)).modeling.translation;
    expect(t1[0]).not.toBeCloseTo(t0[0], 3);
    expect(t1[1]).toBeCloseTo(t0[1], 9); // moved along x only
    expect(t1[2]).toBeCloseTo(t0[2], 9);
    await expect(app.locator('#modeling-translation-x')).toHaveValue(String(Number(t1[0].toFixed(6))));
    await app.keyboard.press('Control+z');
    expect((await state(app)).modeling.translation).toEqual(t0);
    // Rotate mode by its button.
    await v.getByRole('button', { name: 'Rotate' }).click();
    await expect(v.getByRole('button', { name: 'Rotate' })).toHaveAttribute('aria-pressed', 'true');
  });
});

test('drag the camera’s eye in the world view: V follows', async ({ app }) => {
  const v = view(app, 'world');
  const eye = await handle(app, v, EYE, 'eye');
  const e0 = (await state(app)).viewing.eye;
  await app.mouse.move(eye.x, eye.y);
  await app.mouse.down();
  for (let k = 1; k <= 5; k++) await app.mouse.move(eye.x, eye.y - 6 * k);
  await expect(v.locator('.label.handle-readout')).toHaveText(/^eye = \(/);
  await app.mouse.up();
  await settle(app);
  const e1 = (await state(app)).viewing.eye;
  expect(e1).not.toEqual(e0);
  expect(e1[1]).toBeGreaterThan(e0[1]); // dragged up on the screen: the eye rises
  await shot(app, 'after-eye-drag');
});
