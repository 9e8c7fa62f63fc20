/**
 * A phone's bar: from 360 px up to 600 px the bar holds the model, its
 * Open…, More and the panel's button, and every other control of the bar is
 * in the More menu, by touch and by keyboard, with its name. At each size,
 * one page, in the light and the projector themes: every control of the bar
 * (those in More with the menu open) lies within the window, nothing scrolls
 * sideways, and axe has nothing to report, the menu shut and open.
 * Screenshots go to tests/browser/screenshots/phone/.
 */
import AxeBuilder from '@axe-core/playwright';
import type { Page } from '@playwright/test';
import { mkdirSync } from 'node:fs';
import { appIn, ready, settle, test, expect, expectModelNameWhole } from './fixtures';

const SIZES = [
  { width: 360, height: 640 },
  { width: 390, height: 844 },
  { width: 430, height: 932 },
  { width: 768, height: 1024 },
] as const;
const SHOTS = 'tests/browser/screenshots/phone';
/** Every control of the bar, by its name: those a phone puts in More and those it keeps. */
const IN_MORE = ['Conventions', 'Tour', 'Undo', 'Redo', 'Reset scene', 'Display ▾', 'Share ▾'];
const KEPT = ['Model', 'Open…', 'Panel'];

/** The bar's controls a person can see: name and box, and whether they lie in the More menu. */
const barControls = (page: Page) =>
  page.evaluate(() =>
    [...document.querySelectorAll<HTMLElement>('header.bar button, header.bar select')]
      .filter((e) => e.getClientRects().length > 0 && !e.closest('[popover]:not(:popover-open)'))
      .filter((e) => !e.closest('.menu:not(.more-menu)'))
      .map((e) => {
        const r = e.getBoundingClientRect();
        const label = e.closest('label')?.querySelector('.bar-label')?.textContent;
        return {
          name: (label ?? e.getAttribute('aria-label') ?? e.textContent ?? '').trim(),
          inMore: e.closest('.more-menu') !== null,
          left: r.left,
          right: r.right,
          top: r.top,
          bottom: r.bottom,
        };
      }),
  );

async function violations(page: Page) {
  const r = await new AxeBuilder({ page }).analyze();
  return r.violations.map((v) => `${v.id}: ${v.nodes.slice(0, 3).map((n) => n.target.join(' '))}`);
}

for (const size of SIZES) {
  test(`the bar at ${size.width}×${size.height}: every control within the window, by the More menu on a phone; axe clean — light, projector`, async ({
    browser,
  }) => {
    test.setTimeout(120_000);
    mkdirSync(SHOTS, { recursive: true });
    const { page, errors, close } = await appIn(browser, { viewport: size, hasTouch: true, isMobile: false });
    await ready(page);
    const phone = size.width <= 600;
    const more = page.getByRole('button', { name: 'More ▾' });
    for (const theme of ['light', 'projector'] as const) {
      await page.evaluate((t) => window.pipeline.setView({ theme: t }), theme);
      await settle(page);
      const where = `${size.width}×${size.height}, ${theme}`;
      const scroll = await page.locator('header.bar').evaluate((b) => b.scrollWidth - b.clientWidth);
      expect(scroll, `${where}: the bar does not scroll sideways`).toBeLessThanOrEqual(1);
      const shut = await barControls(page);
      expect(
        shut.map((c) => c.name),
        `${where}: the bar's own controls`,
      ).toEqual(phone ? ['Model', 'Open…', 'More ▾', 'Panel'] : ['Model', 'Open…', ...IN_MORE, 'Panel']);
      expect(await more.isVisible(), `${where}: More only on a phone`).toBe(phone);
      await expectModelNameWhole(page, where);
      expect(await violations(page), `${where}: axe, the menu shut`).toEqual([]);
      await page.screenshot({ path: `${SHOTS}/${size.width}x${size.height}-${theme}.png` });
      if (!phone) {
        for (const c of shut)
          expect(c.left >= 0 && c.right <= size.width, `${where}: ${c.name} within the window`).toBe(true);
        continue;
      }
      // Tapped open: every control of the bar in sight, each within the window.
      await more.tap();
      await expect(page.locator('#more-menu')).toBeVisible();
      const open = await barControls(page);
      expect(open.filter((c) => c.inMore).map((c) => c.name)).toEqual(IN_MORE);
      expect(open.filter((c) => !c.inMore).map((c) => c.name)).toEqual([...KEPT.slice(0, 2), 'More ▾', 'Panel']);
      for (const c of open)
        expect(
          c.left >= 0 && c.right <= size.width && c.top >= 0 && c.bottom <= size.height,
          `${where}: ${c.name} within the window (${Math.round(c.left)}–${Math.round(c.right)} × ${Math.round(c.top)}–${Math.round(c.bottom)})`,
        ).toBe(true);
      expect(await violations(page), `${where}: axe, the menu open`).toEqual([]);
      await page.screenshot({ path: `${SHOTS}/${size.width}x${size.height}-${theme}-more.png` });
      // A menu in the menu: Share opens under its button, its link within reach.
      await page.getByRole('button', { name: 'Share ▾' }).tap();
      await expect(page.locator('#share-menu')).toBeVisible();
      await expect(page.locator('#more-menu')).toBeVisible();
      const share = (await page.locator('#share-menu').boundingBox())!;
      expect(share.x >= 0 && share.x + share.width <= size.width, `${where}: the Share menu within the window`).toBe(
        true,
      );
      await page.keyboard.press('Escape');
      await expect(page.locator('#share-menu')).toBeHidden();
      await page.keyboard.press('Escape');
      await expect(page.locator('#more-menu')).toBeHidden();
    }
    expect(errors).toEqual([]);
    await close();
  });
}

test('a phone’s More menu by keyboard: ↓ opens it at its first control, the arrows move, Escape closes it back to its button; its controls work', async ({
  browser,
}) => {
  const { page, errors, close } = await appIn(browser, { viewport: { width: 390, height: 844 } });
  await ready(page);
  const more = page.getByRole('button', { name: 'More ▾' });
  await more.focus();
  await page.keyboard.press('ArrowDown');
  await expect(page.locator('#more-menu')).toBeVisible();
  const focused = () =>
    page.evaluate(() => {
      const e = document.activeElement as HTMLElement;
      return (
        e.closest('label')?.querySelector('.bar-label')?.textContent ??
        e.getAttribute('aria-label') ??
        e.textContent ??
        ''
      ).trim();
    });
  expect(await focused()).toBe('Conventions');
  const api = await page.evaluate(() => window.pipeline.getState().api);
  // ↓ on the conventions moves on; it does not change them.
  await page.keyboard.press('ArrowDown');
  expect(await focused()).toBe('Tour');
  expect(await page.evaluate(() => window.pipeline.getState().api)).toBe(api);
  // (Undo and Redo are disabled with nothing to undo: the keys go past them.)
  await page.keyboard.press('ArrowDown');
  expect(await focused()).toBe('Reset scene');
  await page.keyboard.press('End');
  expect(await focused()).toBe('Share ▾');
  await page.keyboard.press('ArrowDown');
  expect(await focused()).toBe('Conventions');
  await page.keyboard.press('ArrowUp');
  expect(await focused()).toBe('Share ▾');
  await page.keyboard.press('Escape');
  await expect(page.locator('#more-menu')).toBeHidden();
  expect(await focused()).toBe('More ▾');
  // The controls in it are the bar's own: the conventions chosen there change the scene, and undo takes it back.
  await more.click();
  await page.locator('#more-menu #api-select').selectOption('vulkan');
  await expect.poll(() => page.evaluate(() => window.pipeline.getState().api)).toBe('vulkan');
  await page.locator('#more-menu').getByRole('button', { name: 'Undo' }).click();
  await expect.poll(() => page.evaluate(() => window.pipeline.getState().api)).toBe(api);
  // Wider, they are back in the bar in their order, and More is gone.
  await page.keyboard.press('Escape');
  await page.setViewportSize({ width: 900, height: 844 });
  await expect(more).toBeHidden();
  await expect(page.locator('#more-menu #api-select')).toHaveCount(0);
  const order = await page.evaluate(() =>
    [...document.querySelectorAll('header.bar > *')].map((e) => e.className.split(' ')[0] || e.tagName.toLowerCase()),
  );
  expect(order.filter((c) => c !== 'bar-title')).toEqual([
    'bar-group',
    'api-picker',
    'tour-start',
    'toolbar',
    'bar-spacer',
    'menu-wrap',
    'menu-wrap',
    'menu-wrap',
    'panel-toggle',
  ]);
  expect(errors).toEqual([]);
  await close();
});
