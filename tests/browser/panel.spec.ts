/**
 * The panel beside the views, as a teacher at a 1280 × 720 projector uses
 * it: the views large with it folded away, a stage opened from its view
 * without losing the views, a card and its view marked together, the
 * panel resized by dragging and by keys (and kept), the views alone and
 * back; and the labels kept apart while a view is turned and zoomed.
 */
import type { Page } from '@playwright/test';
import { appIn, expect, labelProblems, settle, shot, test, view, viewBoxes, watchedTest } from './fixtures';

const viewsShare = (page: Page) =>
  page.evaluate(
    () =>
      [...document.querySelectorAll<HTMLElement>('.view')]
        .filter((v) => !v.hidden)
        .reduce((a, v) => a + v.getBoundingClientRect().width * v.getBoundingClientRect().height, 0) /
      (innerWidth * innerHeight),
  );
const allOnScreen = (page: Page) =>
  page.evaluate(() =>
    [...document.querySelectorAll<HTMLElement>('.view')].every((v) => {
      const r = v.getBoundingClientRect();
      return r.width > 100 && r.top >= 0 && r.bottom <= innerHeight + 0.5 && r.right <= innerWidth + 0.5;
    }),
  );
const shownCards = (page: Page) =>
  page
    .locator('.strip .stage')
    .evaluateAll((cs) =>
      cs.filter((c) => (c as HTMLElement).offsetParent !== null).map((c) => (c as HTMLElement).dataset.stage),
    );

test('a 1280 × 720 projector: the views take the window, a stage opens from its view and the views stay', async ({
  browser,
}) => {
  const { page, errors, close } = await appIn(browser, { viewport: { width: 1280, height: 720 } });
  await page.goto('/?theme=projector');
  await page.locator('.stage[data-stage="projection"] input.cell').first().waitFor({ state: 'attached' });
  await settle(page);
  const toggle = page.locator('button.panel-toggle');
  await expect(toggle).toHaveAttribute('aria-expanded', 'true');
  // Folded away (the P key): the six views have the window but for the bar.
  await page.keyboard.press('p');
  await expect(toggle).toHaveAttribute('aria-expanded', 'false');
  await expect(page.locator('#panel')).toBeHidden();
  await settle(page);
  expect(await viewsShare(page)).toBeGreaterThan(0.85);
  await shot(page, 'panel-closed-1280x720-projector');

  // The clip view's stage button opens the panel on the projection alone; the six views stay on the screen.
  await view(page, 'clip')
    .getByRole('button', { name: /^P, stage 3, Projection/ })
    .click();
  await expect(page.locator('#panel')).toBeVisible();
  await expect.poll(() => shownCards(page)).toEqual(['projection']);
  await expect(page.locator('#panel-stage')).toHaveValue('projection');
  await expect.poll(() => new URL(page.url()).searchParams.get('stage')).toBe('projection');
  await settle(page);
  expect(await allOnScreen(page)).toBe(true);
  expect(await viewsShare(page)).toBeGreaterThan(0.6);
  expect(labelProblems(await page.evaluate(viewBoxes))).toEqual([]);
  await shot(page, 'panel-projection-1280x720-projector');

  // Card and view are marked together when either is pointed at.
  await page.locator('.stage[data-stage="projection"] h3').hover();
  await expect(view(page, 'clip')).toHaveClass(/linked/);
  await expect(page.locator('.stage[data-stage="projection"]')).toHaveClass(/linked/);
  await page.mouse.move(0, 0);
  await expect(view(page, 'clip')).not.toHaveClass(/linked/);

  // All five again, from the panel's own menu.
  await page.locator('#panel-stage').selectOption('');
  await expect.poll(() => shownCards(page)).toEqual(['modeling', 'viewing', 'projection', 'division', 'viewport']);
  expect(errors).toEqual([]);
  await close();
});

test('the panel resizes by dragging its edge or with the arrow keys, and keeps its size and state', async ({ app }) => {
  const panel = app.locator('#panel');
  const edge = app.locator('.panel-resizer');
  const w0 = (await panel.boundingBox())!.width;
  const e = (await edge.boundingBox())!;
  await app.mouse.move(e.x + e.width / 2, e.y + e.height / 2);
  await app.mouse.down();
  await app.mouse.move(e.x + e.width / 2 - 120, e.y + e.height / 2, { steps: 6 });
  await app.mouse.up();
  await expect.poll(async () => (await panel.boundingBox())!.width).toBeCloseTo(w0 + 120, -1);
  // The views gave way: the grid is narrower, nothing overlaps the panel.
  const viewsRight = await app.evaluate(() =>
    Math.max(...[...document.querySelectorAll('.view')].map((v) => v.getBoundingClientRect().right)),
  );
  expect(viewsRight).toBeLessThanOrEqual((await panel.boundingBox())!.x);
  // Keys: each arrow press 24 px; → narrows it beside the views.
  await edge.focus();
  const w1 = (await panel.boundingBox())!.width;
  await app.keyboard.press('ArrowRight');
  await app.keyboard.press('ArrowRight');
  await expect.poll(async () => (await panel.boundingBox())!.width).toBeCloseTo(w1 - 48, 0);
  await expect(edge).toHaveAttribute('aria-valuenow', String(Math.round(w1 - 48)));
  await app.keyboard.press('Home');
  await expect.poll(async () => (await panel.boundingBox())!.width).toBeCloseTo(260, 0);
  // Kept in this browser: a reload has the same size; closed stays closed.
  await app.reload();
  await app.locator('.stage[data-stage="projection"] input.cell').first().waitFor({ state: 'attached' });
  await expect.poll(async () => (await panel.boundingBox())!.width).toBeCloseTo(260, 0);
  await app.locator('button.panel-toggle').click();
  await app.reload();
  await app.waitForFunction(() => typeof window.pipeline?.getState === 'function');
  await expect(app.locator('button.panel-toggle')).toHaveAttribute('aria-expanded', 'false');
  await expect(panel).toBeHidden();
});

test('views only: the bar and the panel go, the views take the whole window, and come back', async ({ app }) => {
  await app.locator('body').click({ position: { x: 400, y: 5 } });
  await app.keyboard.press('v');
  await expect(app.locator('header.bar')).toBeHidden();
  await expect(app.locator('#panel')).toBeHidden();
  await settle(app);
  expect(await viewsShare(app)).toBeGreaterThan(0.93);
  await shot(app, 'views-only');
  await app.keyboard.press('Escape');
  await expect(app.locator('header.bar')).toBeVisible();
  await expect(app.locator('#panel')).toBeVisible();
  // And from the Display menu, back with the corner button.
  await app.locator('button[popovertarget="display-menu"]').click();
  await app.getByRole('button', { name: /Views only/ }).click();
  await expect(app.locator('header.bar')).toBeHidden();
  await app.getByRole('button', { name: 'Show the bar and the panel again' }).click();
  await expect(app.locator('header.bar')).toBeVisible();
});

test('labels stay apart while a view is turned and zoomed', async ({ app }) => {
  for (const space of ['world', 'clip', 'view'] as const) {
    const s = (await view(app, space).locator('.view-surface').boundingBox())!;
    const c = { x: s.x + s.width / 2, y: s.y + s.height / 2 };
    for (const [dx, dy, wheel] of [
      [60, 10, -200],
      [-140, 40, 300],
      [30, -70, -400],
    ] as const) {
      await app.mouse.move(c.x, c.y);
      await app.mouse.down();
      await app.mouse.move(c.x + dx, c.y + dy, { steps: 4 });
      await app.mouse.up();
      await app.mouse.wheel(0, wheel);
      await settle(app);
      // (Zoomed out, the drawing is small and the layout drops the labels that would cover another: one at least stays.)
      expect(
        labelProblems(await app.evaluate(viewBoxes), 1),
        `${space} turned by (${dx}, ${dy}), zoomed ${wheel}`,
      ).toEqual([]);
    }
  }
  await shot(app, 'labels-turned');
});

test('a stored panel size that makes no sense (huge, negative, text) is held to the limits; the views keep the page', async ({
  app,
}) => {
  for (const kept of [
    '{"open":true,"size":99999}',
    '{"open":true,"size":-5}',
    '{"open":"yes","size":"wide"}',
    'not json',
  ]) {
    await app.evaluate((k) => localStorage.setItem('pipeline.panel', k), kept);
    await app.reload();
    await app.locator('.stage[data-stage="projection"] input.cell').first().waitFor({ state: 'attached' });
    await settle(app);
    const panel = await app.locator('#panel').boundingBox();
    const width = (await app.locator('.views').boundingBox())!.width;
    expect(panel === null || (panel.width >= 259 && panel.width <= 0.6 * 1280), `panel for ${kept}`).toBe(true);
    expect(width, `views for ${kept}`).toBeGreaterThan(0.38 * 1280);
  }
});

/**
 * In the page: in the frame that first paints the panels (its animation frame, before the paint), each stage card,
 * whether it is still a shell, and whether it is in sight in the panel.
 */
function noteCardsInPanelsFirstFrame(): void {
  const seenFirst = new MutationObserver(() => {
    if (!document.querySelector('.strip')) return;
    seenFirst.disconnect();
    requestAnimationFrame(() => {
      const body = document.querySelector('.panel-body')!.getBoundingClientRect();
      (window as unknown as { __cardsInFirstFrame: unknown }).__cardsInFirstFrame = [
        ...document.querySelectorAll<HTMLElement>('.strip .stage'),
      ].map((c) => {
        const r = c.getBoundingClientRect();
        return {
          stage: c.dataset.stage,
          shell: c.hasAttribute('aria-busy'),
          cells: c.querySelectorAll('input.cell').length,
          seen: r.width > 0 && r.bottom > Math.max(body.top, 0) && r.top < Math.min(body.bottom, innerHeight),
        };
      });
    });
  });
  seenFirst.observe(document, { childList: true, subtree: true });
}
type CardInFirstFrame = { stage: string; shell: boolean; cells: number; seen: boolean };
const cardsInFirstFrame = async (page: Page): Promise<CardInFirstFrame[]> => {
  await page.waitForFunction(() => (window as unknown as { __cardsInFirstFrame?: unknown }).__cardsInFirstFrame);
  return page.evaluate(() => (window as unknown as { __cardsInFirstFrame: CardInFirstFrame[] }).__cardsInFirstFrame);
};
const stageCard = (page: Page, stage: string) => page.locator(`.strip .stage[data-stage="${stage}"]`);

// The stage cards are made when needed (src/ui/panel/sight.ts): those in sight for the frame that paints the panels.
watchedTest(
  'at 1920 × 1080 the first frame of the panels shows whole stage cards, and the rest follow',
  async ({ page }) => {
    await page.setViewportSize({ width: 1920, height: 1080 });
    await page.addInitScript(noteCardsInPanelsFirstFrame);
    await page.goto('/');
    const at = await cardsInFirstFrame(page);
    expect(at.map((c) => c.stage)).toEqual(['modeling', 'viewing', 'projection', 'division', 'viewport']);
    expect(at.filter((c) => c.seen).length).toBeGreaterThan(0);
    for (const c of at.filter((c) => c.seen))
      expect(c, `${c.stage} is in sight`).toMatchObject({ shell: false, cells: 16 });
    // The rest are filled when the page is idle.
    await expect(page.locator('.strip .stage[aria-busy]')).toHaveCount(0);
    for (const stage of ['modeling', 'viewing', 'projection', 'viewport'])
      await expect(stageCard(page, stage).locator('input.cell')).toHaveCount(16);
  },
);

/** Run `act` (a click) and say whether the stage's card was filled when the frame after the click began. */
async function filledByTheNextFrame(page: Page, stage: string, act: () => Promise<void>): Promise<boolean> {
  await page.evaluate((stage) => {
    const w = window as unknown as { __filledAtFrame?: boolean };
    delete w.__filledAtFrame;
    addEventListener(
      'click',
      () =>
        requestAnimationFrame(() => {
          w.__filledAtFrame = !document
            .querySelector(`.strip .stage[data-stage="${stage}"]`)!
            .hasAttribute('aria-busy');
        }),
      { capture: true, once: true },
    );
  }, stage);
  await act();
  await page.waitForFunction(() => (window as unknown as { __filledAtFrame?: boolean }).__filledAtFrame !== undefined);
  return page.evaluate(() => (window as unknown as { __filledAtFrame: boolean }).__filledAtFrame);
}

watchedTest(
  'on a page never idle at 1280 × 720, a stage card is filled as a scroll brings it near, when its stage is chosen, and for the tour',
  async ({ page }) => {
    await page.setViewportSize({ width: 1280, height: 720 });
    await page.addInitScript(noteCardsInPanelsFirstFrame);
    await page.addInitScript(() => {
      window.requestIdleCallback = () => 0;
    });
    await page.goto('/');
    const at = await cardsInFirstFrame(page);
    // Below the probe table, out of sight: shells with their headings, busy for a screen reader.
    expect(at.every((c) => !c.seen && c.shell && c.cells === 0)).toBe(true);
    const projection = stageCard(page, 'projection');
    await expect(projection.locator('h3')).toHaveText(/^3 · Projection /);
    await expect(projection).toHaveAttribute('aria-busy', 'true');

    // Scrolled to 100 px below the panel's visible part (the cards above it filled on the way push it down, never
    // up): it is filled before it is seen.
    await expect
      .poll(() =>
        projection.evaluate((c) => {
          const body = c.closest('.panel-body')!;
          body.scrollTop += c.getBoundingClientRect().top - body.getBoundingClientRect().bottom - 100;
          return c.hasAttribute('aria-busy') ? 'shell' : 'filled';
        }),
      )
      .toBe('filled');
    expect(
      await projection.evaluate(
        (c) => c.getBoundingClientRect().top > c.closest('.panel-body')!.getBoundingClientRect().bottom,
      ),
    ).toBe(true);
    // Its editor takes a value.
    const cell = projection.locator('input.cell').first();
    await cell.scrollIntoViewIfNeeded();
    await cell.fill('2');
    await cell.press('Enter');
    await expect.poll(() => page.evaluate(() => (window.pipeline.matrices().projection as number[][])[0]![0])).toBe(2);

    // The viewport's stage chosen from its view: the frame that shows its card alone shows it filled.
    await expect(stageCard(page, 'viewport')).toHaveAttribute('aria-busy', 'true');
    expect(
      await filledByTheNextFrame(page, 'viewport', () =>
        view(page, 'screen')
          .getByRole('button', { name: /^Vp, stage 5, Viewport/ })
          .click(),
      ),
    ).toBe(true);
    await expect.poll(() => shownCards(page)).toEqual(['viewport']);
    await expect(stageCard(page, 'viewport').locator('input.cell')).toHaveCount(16);

    // The tour's step on a stage: its card is filled before the panel scrolls to it.
    await page.goto('/#tour=2');
    await expect(stageCard(page, 'viewing')).toHaveClass(/tour-focus/);
    await expect(stageCard(page, 'viewing').locator('input.cell')).toHaveCount(16);
    await expect(projection).toHaveAttribute('aria-busy', 'true');
    expect(
      await filledByTheNextFrame(page, 'projection', () => page.getByRole('button', { name: 'Next →' }).click()),
    ).toBe(true);
    await expect(projection).toHaveClass(/tour-focus/);
    await expect(projection.locator('h3')).toBeInViewport();
    await expect(stageCard(page, 'viewport')).toHaveAttribute('aria-busy', 'true');
  },
);

watchedTest(
  'on a page never idle at 1280 × 720, the worked arithmetic and the depth plot are their summaries until they are needed, then whole',
  async ({ page }) => {
    await page.setViewportSize({ width: 1280, height: 720 });
    await page.addInitScript(() => {
      window.requestIdleCallback = () => 0;
    });
    await page.goto('/');
    await page.waitForFunction(() => performance.getEntriesByName('panels-ready').length > 0);
    const worked = page.locator('details.worked');
    const depth = page.locator('details.depth');
    // Far below the fold: each is its summary, busy for a screen reader.
    await expect(worked.locator('summary')).toHaveText('Worked arithmetic for the probed vertex');
    await expect(depth.locator('summary')).toHaveText('Depth: z_ndc, window depth and the depth buffer');
    for (const card of [worked, depth]) {
      await expect(card).toHaveAttribute('aria-busy', 'true');
      await expect(card).not.toBeInViewport();
    }
    await expect(worked.locator('.worked-steps')).toHaveCount(0);

    // The depth plot opened where it is (by a script; a click needs it in sight, which fills it anyway): whole.
    await depth.evaluate((d) => ((d as HTMLDetailsElement).open = true));
    await expect(depth.locator('svg.depth-plot path.curve')).toHaveCount(2);
    await expect(depth).not.toHaveAttribute('aria-busy');

    // Scrolled into sight, the worked arithmetic has the probed vertex's steps (vertex 7 of the letter F, at
    // (−0.2, 1, −0.1) in its own frame).
    await expect
      .poll(async () => {
        await worked.locator('summary').scrollIntoViewIfNeeded();
        return worked.evaluate((c) => (c.hasAttribute('aria-busy') ? 'shell' : 'filled'));
      })
      .toBe('filled');
    await expect(worked.locator('[data-step="modeling"] h3')).toContainText('(−0.2, 1, −0.1, 1)');
    await expect(worked.locator('.sum[data-out="x_world"]')).toHaveCount(1);
  },
);
