/**
 * Accessibility, checked by axe-core in the real page: the default view,
 * every panel open, embed mode and the projector theme report no violation.
 */
import AxeBuilder from '@axe-core/playwright';
import type { Page } from '@playwright/test';
import { test, expect, settle } from './fixtures';

async function violations(page: Page) {
  const r = await new AxeBuilder({ page }).analyze();
  return r.violations.map((v) => ({ id: v.id, impact: v.impact, help: v.help, nodes: v.nodes.slice(0, 5).map((n) => n.target.join(' ')) }));
}

test('axe: no violations in the default view', async ({ app }) => {
  expect(await violations(app)).toEqual([]);
});

test('axe: no violations with every panel open (details, tour, mistakes, an error message)', async ({ app }) => {
  for (const d of await app.locator('details').all()) await d.evaluate((el) => ((el as HTMLDetailsElement).open = true));
  const cell = app.locator('table.matrix[data-matrix="projection"] input.cell').first();
  await cell.fill('abc');
  await cell.press('Enter');
  await app.locator('.tour-start').click();
  await settle(app);
  expect(await violations(app)).toEqual([]);
});

for (const [what, query] of [
  ['embed mode', '?embed=1&views=clip,ndc&panels=probe'],
  ['the projector theme', '?theme=projector'],
  ['the dark theme', '?theme=dark'],
] as const) {
  test(`axe: no violations in ${what}`, async ({ app }) => {
    await app.goto(`/${query}`);
    await app.waitForFunction(() => typeof window.pipeline?.getState === 'function');
    await app.locator('.stage[data-stage="projection"] input.cell').first().waitFor({ state: 'attached' });
    await settle(app);
    expect(await violations(app)).toEqual([]);
  });
}
