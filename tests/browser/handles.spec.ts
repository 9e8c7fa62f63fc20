import { test, watchedTest, expect, settle, view, shot, findColor, HANDLE_COLORS } from './fixtures';
import type { Locator, Page } from '@playwright/test';
import { Euler, Quaternion } from 'three';
import { trsOf } from './reference';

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

test('drag the far plane in the view space with the mouse: f follows, the value shows, one undo step', async ({
  app,
}) => {
  const v = view(app, 'view');
  const far = await handle(app, v, FAR, 'far');
  const near = await handle(app, v, NEAR, 'near');
  const f0 = (await state(app)).projection.perspective.far;
  await app.mouse.move(far.x, far.y);
  await app.mouse.down();
  // Towards the near plane: f must shrink.
  for (let k = 1; k <= 6; k++)
    await app.mouse.move(far.x + ((near.x - far.x) * k) / 12, far.y + ((near.y - far.y) * k) / 12);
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

test('dragging the near plane past the far plane is refused with the reason, and the last valid n stays', async ({
  app,
}) => {
  const v = view(app, 'view');
  const near = await handle(app, v, NEAR, 'near2');
  const far = await handle(app, v, FAR, 'far2');
  await app.mouse.move(near.x, near.y);
  await app.mouse.down();
  const beyond = { x: near.x + (far.x - near.x) * 1.4, y: near.y + (far.y - near.y) * 1.4 };
  for (let k = 1; k <= 8; k++)
    await app.mouse.move(near.x + ((beyond.x - near.x) * k) / 8, near.y + ((beyond.y - near.y) * k) / 8);
  await expect(v.locator('.label.handle-readout')).toContainText('less than f');
  await app.mouse.up();
  await settle(app);
  const s = await state(app);
  expect(s.projection.perspective.near).toBeLessThan(s.projection.perspective.far);
});

/** Drag the gizmo's x arrow (TransformControls draws it in pure red) to the right; `during` runs before the release. t before and after. */
async function dragGizmoX(page: Page, v: Locator, name: string, during: () => Promise<unknown> = async () => {}) {
  const arrow = await handle(page, v, '#ff0000', name);
  const t0 = trsOf((await state(page)).modeling).translation;
  await page.mouse.move(arrow.x, arrow.y);
  await page.mouse.down();
  for (let k = 1; k <= 6; k++) await page.mouse.move(arrow.x + 8 * k, arrow.y + 3 * k);
  await during();
  await page.mouse.up();
  await settle(page);
  return { t0, t1: trsOf((await state(page)).modeling).translation };
}

test.describe('at 1920 × 1080', () => {
  // The gizmo's x arrow must stand clear of its plane handles to be found by colour: a large world view.
  test.use({ viewport: { width: 1920, height: 1080 } });
  // The gizmo is built when the page is next idle after its panels; a pointer that comes first has it at once.
  watchedTest(
    'on a page never idle, the gizmo is built for the first pointer over the world view, and moves the model',
    async ({ page }) => {
      await page.addInitScript(() => {
        window.requestIdleCallback = () => 0;
      });
      await page.goto('/');
      // (Never idle, the stage cards out of sight are never filled: ready() would wait for them.)
      await page.waitForFunction(() => performance.getEntriesByName('panels-ready').length > 0);
      await settle(page);
      const { t0, t1 } = await dragGizmoX(page, view(page, 'world'), 'gizmo-x-not-idle');
      expect(t1[0]).not.toBeCloseTo(t0[0], 3);
      expect(t1[1]).toBeCloseTo(t0[1], 9);
    },
  );

  test('move the model with the gizmo: t changes, one undo step', async ({ app }) => {
    const v = view(app, 'world');
    const { t0, t1 } = await dragGizmoX(app, v, 'gizmo-x', () =>
      expect(v.locator('.label.handle-readout')).toHaveText(/^t = \(/),
    );
    expect(t1[0]).not.toBeCloseTo(t0[0], 3);
    expect(t1[1]).toBeCloseTo(t0[1], 9); // moved along x only
    expect(t1[2]).toBeCloseTo(t0[2], 9);
    await expect(app.locator('#modeling-step-0-t-x')).toHaveValue(String(Number(t1[0].toFixed(6))));
    await app.keyboard.press('Control+z');
    expect(trsOf((await state(app)).modeling).translation).toEqual(t0);
    // Rotate mode by its button.
    await v.getByRole('button', { name: 'Rotate' }).click();
    await expect(v.getByRole('button', { name: 'Rotate' })).toHaveAttribute('aria-pressed', 'true');
  });

  test('rotate and scale the model with the gizmo: a drag on its x ring turns about x alone, on its x handle scales x alone; one undo step each', async ({
    app,
  }) => {
    const v = view(app, 'world');
    /** The leftmost pure-red pixel of the view (TransformControls' x handles): on the x ring, whose centre is the gizmo's. */
    const leftmostRed = async (name: string) => {
      const box = (await v.boundingBox())!;
      await app.mouse.move(box.x + 8, box.y + box.height - 8);
      await settle(app);
      const png = await shot(v, `handles-${name}`);
      const p = await app.evaluate(async (b64) => {
        const bmp = await createImageBitmap(await (await fetch(`data:image/png;base64,${b64}`)).blob());
        const g = new OffscreenCanvas(bmp.width, bmp.height).getContext('2d')!;
        g.drawImage(bmp, 0, 0);
        const d = g.getImageData(0, 0, bmp.width, bmp.height).data;
        let best: [number, number] | null = null;
        for (let i = 0; i < d.length; i += 4) {
          if (d[i]! < 230 || d[i + 1]! > 40 || d[i + 2]! > 40) continue;
          const x = (i / 4) % bmp.width,
            y = Math.floor(i / 4 / bmp.width);
          if (!best || x < best[0]) best = [x, y];
        }
        return best;
      }, png.toString('base64'));
      expect(p, `${name}: the x ring is drawn`).not.toBeNull();
      // (Two pixels in from the ring's outer edge, onto its stroke.)
      return { x: box.x + p![0] + 2, y: box.y + p![1] };
    };
    const drag = async (name: string, ring: boolean) => {
      // TransformControls draws its x handles (the ring, the scale handle) in pure red.
      const at = ring ? await leftmostRed(name) : await handle(app, v, '#ff0000', name);
      await app.mouse.move(at.x, at.y);
      await app.mouse.down();
      for (let k = 1; k <= 6; k++) await app.mouse.move(at.x + 3 * k, at.y - 7 * k);
      await app.mouse.up();
      await settle(app);
    };
    const m0 = trsOf((await state(app)).modeling);
    await v.getByRole('button', { name: 'Rotate' }).click();
    await drag('gizmo-rotate-x', true);
    const r = trsOf((await state(app)).modeling);
    // The turn from before to after (three.js's quaternions of the XYZ Euler angles) is about the world's x axis (the gizmo's rings are the world's).
    const q = (deg: number[]) =>
      new Quaternion().setFromEuler(
        new Euler(...(deg.map((d) => (d * Math.PI) / 180) as [number, number, number]), 'XYZ'),
      );
    const turn = q(r.rotationDeg).multiply(q(m0.rotationDeg).invert());
    const angle = 2 * Math.acos(Math.min(1, Math.abs(turn.w)));
    expect(angle, 'turned').toBeGreaterThan(0.02);
    expect(Math.abs(turn.x) / Math.sin(angle / 2), 'about x').toBeCloseTo(1, 6);
    expect(r.translation).toEqual(m0.translation);
    await app.keyboard.press('Control+z');
    expect(trsOf((await state(app)).modeling).rotationDeg).toEqual(m0.rotationDeg);
    await v.getByRole('button', { name: 'Scale' }).click();
    await expect(v.getByRole('button', { name: 'Scale' })).toHaveAttribute('aria-pressed', 'true');
    await drag('gizmo-scale-x', false);
    const sc = trsOf((await state(app)).modeling);
    expect(Math.abs(sc.scale[0] - m0.scale[0]), 'scaled in x').toBeGreaterThan(0.01);
    expect(sc.scale[1]).toBeCloseTo(m0.scale[1], 9);
    expect(sc.scale[2]).toBeCloseTo(m0.scale[2], 9);
    await app.keyboard.press('Control+z');
    expect(trsOf((await state(app)).modeling).scale).toEqual(m0.scale);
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
