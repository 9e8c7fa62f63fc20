/**
 * A whole lesson with the keyboard alone: every control is reached with Tab
 * (never clicked), changed with keys, and the views are turned with keys.
 */
import type { Page } from '@playwright/test';
import { test, expect, settle, view, shot, parseShown, pngDiff, shiftOf } from './fixtures';
import { trsOf } from './reference';

/** Press Tab until the focused element matches `selector` (at most `max` presses); fails if it is never reached. */
async function tabTo(page: Page, selector: string, max = 400): Promise<void> {
  for (let i = 0; i < max; i++) {
    if (await page.evaluate((s) => document.activeElement?.matches(s) ?? false, selector)) return;
    await page.keyboard.press('Tab');
  }
  throw new Error(`Tab never reached ${selector}`);
}

/** The focused element is shown with a visible outline: its own, or (a view, whose ring lies over the shared canvas) its ::after's. */
async function focusVisible(page: Page): Promise<boolean> {
  return page.evaluate(() => {
    const el = document.activeElement as HTMLElement;
    const ringed = (s: CSSStyleDeclaration) =>
      (s.outlineStyle !== 'none' && parseFloat(s.outlineWidth) >= 2) || s.boxShadow !== 'none';
    const after = getComputedStyle(el, '::after');
    return (
      ringed(getComputedStyle(el)) ||
      (after.content !== 'none' &&
        Number(after.zIndex) > Number(getComputedStyle(document.querySelector('.views-canvas')!).zIndex) &&
        ringed(after))
    );
  });
}

test('a lesson by keyboard alone: model, probe, parameters, a matrix cell, the views, undo and the tour', async ({
  app,
}) => {
  test.setTimeout(120_000);
  const state = () => app.evaluate(() => window.pipeline.getState());
  await app.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());

  // 1. The model: the cube, from the menu.
  await tabTo(app, '#model-select');
  expect(await focusVisible(app)).toBe(true);
  await app.keyboard.press('ArrowDown'); // letter F → cube
  await expect.poll(async () => (await state()).model).toBe('cube');

  // 2. The probe: step to the next vertex, then type one.
  await tabTo(app, 'button[aria-label="Next vertex"]');
  expect(await focusVisible(app)).toBe(true);
  const first = (await state()).probe;
  await app.keyboard.press('Enter');
  await app.keyboard.press('Space');
  await expect.poll(async () => (await state()).probe).toBe((first + 2) % 8);
  await tabTo(app, '#probe-vertex');
  await app.keyboard.press('Control+A');
  await app.keyboard.type('6');
  await app.keyboard.press('Enter');
  await expect.poll(async () => (await state()).probe).toBe(6);
  await app.keyboard.press('Control+A');
  await app.keyboard.type('99');
  await app.keyboard.press('Enter');
  await expect(app.locator('#probe-vertex-msg')).toHaveText('Type a vertex number from 0 to 7. It stays 6.');
  expect((await state()).probe).toBe(6);

  // 3. The field of view by its slider (the frustum handle's parameter), and the near plane by its field.
  await tabTo(app, 'input.param-slider[aria-label^="theta fovy"]');
  const fovy = (await state()).projection.perspective.fovyDeg;
  for (let i = 0; i < 5; i++) await app.keyboard.press('ArrowRight');
  await expect.poll(async () => (await state()).projection.perspective.fovyDeg).toBe(fovy + 5);
  await tabTo(app, 'input.param-number[aria-label^="n, distance to the near plane"]');
  await app.keyboard.press('Control+A');
  await app.keyboard.type('0.5');
  await app.keyboard.press('Enter');
  await expect.poll(async () => (await state()).projection.perspective.near).toBe(0.5);

  // 4. A matrix cell: the modeling matrix's translation in x (row 1, column 4).
  const tx = trsOf((await state()).modeling).translation[0];
  await tabTo(app, 'table.matrix[data-matrix="modeling"] input.cell[aria-label*="row 1, column 4"]');
  expect(await focusVisible(app)).toBe(true);
  await app.keyboard.press('Control+A');
  await app.keyboard.type('0.75');
  await app.keyboard.press('Enter');
  await expect.poll(async () => trsOf((await state()).modeling).translation[0]).toBeCloseTo(0.75, 9);

  // 5. Undo the cell by keys.
  await app.keyboard.press('Escape');
  await app.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await app.keyboard.press('Control+z');
  await expect.poll(async () => trsOf((await state()).modeling).translation[0]).toBe(tx);

  // 6. Turn the world view with the arrow keys, zoom with +, and go back with Home (which frames what the view shows now).
  const world = view(app, 'world');
  await tabTo(app, '.view[data-space="world"]');
  expect(await focusVisible(app)).toBe(true);
  await app.keyboard.press('Home');
  await settle(app);
  const start = await shot(world, 'keyboard-world-start');
  for (let i = 0; i < 6; i++) await app.keyboard.press('ArrowLeft');
  await app.keyboard.press('+');
  await settle(app);
  const turned = await shot(world, 'keyboard-world-turned');
  await app.keyboard.press('Home');
  await settle(app);
  // The same picture: the observer's place comes back through OrbitControls' spherical coordinates, so a few
  // pixels of an edge may round the other way, by a shade (the turned picture differs in thousands).
  const home = await pngDiff(app, await shot(world, 'keyboard-world-home'), start);
  expect(home.count, `pixels that differ after Home (the largest by ${home.max})`).toBeLessThanOrEqual(8);
  expect(home.max).toBeLessThanOrEqual(12);
  expect((await pngDiff(app, turned, start)).count).toBeGreaterThan(1000);
  // The view says what it shows, the probed vertex included.
  await expect(app.locator('#view-alt-world')).toContainText('vertex 6 probed, at (');

  // 7. The guided tour, opened, stepped and closed by keys.
  await tabTo(app, 'button.tour-start');
  await app.keyboard.press('Enter');
  await expect(app.locator('.tour')).toBeVisible();
  await app.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await app.keyboard.press('ArrowRight');
  await expect(app.locator('.tour-counter')).toHaveText(/^Step 2 of/);
  await app.keyboard.press('Escape');
  await expect(app.locator('.tour')).toBeHidden();
  const cell = parseShown(await app.locator('table.matrix[data-matrix="projection"] input.cell').first().inputValue());
  expect(cell).toBeGreaterThan(0);
});

test('nothing traps the focus: Tab goes through every control, in page order, and comes round again', async ({
  app,
}) => {
  test.setTimeout(120_000);
  // The controls a keyboard user can reach, in page order (visible, enabled, not taken out of the tab order).
  const tabbable = await app.evaluate(
    () =>
      [...document.querySelectorAll<HTMLElement>('a[href], button, input, select, textarea, summary, [tabindex]')]
        .filter(
          (e) =>
            e.tabIndex >= 0 &&
            !(e as HTMLButtonElement).disabled &&
            e.getClientRects().length > 0 &&
            getComputedStyle(e).visibility !== 'hidden' &&
            !e.closest('[hidden], [inert]'),
        )
        .filter((e) => !(e instanceof HTMLInputElement && e.type === 'radio' && !e.checked)) // a radio group is one stop
        .filter((e) => {
          // Inside a closed <details> only its summary can be reached.
          for (let d = e.closest('details'); d; d = d.parentElement?.closest('details') ?? null)
            if (!d.open && !(e.tagName === 'SUMMARY' && e.parentElement === d)) return false;
          return true;
        })
        .map((e, k) => (e.dataset.tabOrder = String(k))).length,
  );
  await app.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  const seen: number[] = [];
  for (let i = 0; i < tabbable + 20; i++) {
    await app.keyboard.press('Tab');
    const k = await app.evaluate(() => Number((document.activeElement as HTMLElement | null)?.dataset.tabOrder ?? -1));
    if (k >= 0 && seen.includes(k)) break; // round again
    if (k >= 0) seen.push(k);
  }
  const missed = await app.evaluate(
    (seen) =>
      [...document.querySelectorAll<HTMLElement>('[data-tab-order]')]
        .filter((e) => !seen.includes(Number(e.dataset.tabOrder)))
        .map((e) => e.outerHTML.slice(0, 120)),
    seen,
  );
  // Every control was reached once, and in page order: no loop held the focus.
  expect(missed).toEqual([]);
  expect(seen.length).toBe(tabbable);
  expect(seen).toEqual([...seen].sort((a, b) => a - b));
});

test('a focused view pans with Shift and the arrow keys and zooms with + and −; the screen view pans under a drag where the others orbit', async ({
  app,
}) => {
  const object = view(app, 'object');
  await object.focus();
  await app.keyboard.press('Home');
  await settle(app);
  // The drawing alone, 8 px in from its edges (the focus ring around the view is as blue as the model).
  const drawing = async (v: typeof object, name: string) => {
    const b = (await v.locator('.view-surface').boundingBox())!;
    const png = await app.screenshot({ clip: { x: b.x + 8, y: b.y + 8, width: b.width - 16, height: b.height - 16 } });
    await shot(v, name);
    return png;
  };
  const start = await drawing(object, 'keyboard-object-start');
  // Shift + arrows: the picture moves sideways, whole (its coloured pixels where they were, shifted), at its size.
  for (let i = 0; i < 2; i++) await app.keyboard.press('Shift+ArrowLeft');
  await settle(app);
  const panned = await shiftOf(app, start, await drawing(object, 'keyboard-object-panned'));
  expect(Math.abs(panned.dx), `panned by ${panned.dx}, ${panned.dy}`).toBeGreaterThan(10);
  expect(Math.abs(panned.dy)).toBeLessThan(Math.abs(panned.dx) / 4);
  expect(panned.match, 'the same picture, moved').toBeGreaterThan(0.6);
  expect(panned.countB / panned.countA).toBeGreaterThan(0.85);
  expect(panned.countB / panned.countA).toBeLessThan(1.15);
  await app.keyboard.press('Home');
  await settle(app);
  for (let i = 0; i < 2; i++) await app.keyboard.press('ArrowLeft');
  await settle(app);
  // The arrows alone orbit about what the view frames: the picture turns where it is.
  const orbited = await shiftOf(app, start, await drawing(object, 'keyboard-object-orbited'));
  expect(Math.abs(orbited.dx), `orbited: the picture's centre moved by ${orbited.dx}, ${orbited.dy}`).toBeLessThan(
    Math.abs(panned.dx) / 4,
  );
  expect(orbited.match).toBeLessThan(0.97);
  // + zooms in, − out: more coloured pixels, then fewer than at the start.
  await app.keyboard.press('Home');
  await settle(app);
  for (let i = 0; i < 3; i++) await app.keyboard.press('+');
  await settle(app);
  const zoomedIn = await shiftOf(app, start, await drawing(object, 'keyboard-object-zoomed-in'));
  expect(zoomedIn.countB).toBeGreaterThan(1.2 * zoomedIn.countA);
  for (let i = 0; i < 6; i++) await app.keyboard.press('-');
  await settle(app);
  const zoomedOut = await shiftOf(app, start, await drawing(object, 'keyboard-object-zoomed-out'));
  expect(zoomedOut.countB).toBeLessThan(0.85 * zoomedOut.countA);

  // The screen view pans under a drag: its picture moves with the pointer, by as much.
  const screen = view(app, 'screen');
  const box = (await screen.locator('.view-surface').boundingBox())!;
  await settle(app);
  const before = await drawing(screen, 'screen-pan-before');
  await app.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await app.mouse.down();
  await app.mouse.move(box.x + box.width / 2 - 40, box.y + box.height / 2 + 20, { steps: 5 });
  await app.mouse.up();
  await settle(app);
  const moved = await shiftOf(app, before, await drawing(screen, 'screen-pan-after'));
  expect([moved.dx, moved.dy]).toEqual([expect.closeTo(-40, -0.5), expect.closeTo(20, -0.5)]);
  expect(moved.match).toBeGreaterThan(0.9);
});
