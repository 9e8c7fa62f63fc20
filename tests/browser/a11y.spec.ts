/**
 * Accessibility, checked by axe-core in the real page: the default view,
 * every panel open, embed mode and the projector theme report no violation.
 */
import AxeBuilder from '@axe-core/playwright';
import type { Page } from '@playwright/test';
import { test, expect, settle, ready } from './fixtures';

async function violations(page: Page) {
  const r = await new AxeBuilder({ page }).analyze();
  return r.violations.map((v) => ({
    id: v.id,
    impact: v.impact,
    help: v.help,
    nodes: v.nodes.slice(0, 5).map((n) => n.target.join(' ')),
  }));
}

test('axe: no violations in the default view', async ({ app }) => {
  expect(await violations(app)).toEqual([]);
});

test('axe: no violations with every panel open (details, tour, mistakes, an error message)', async ({ app }) => {
  for (const d of await app.locator('details').all())
    await d.evaluate((el) => ((el as HTMLDetailsElement).open = true));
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
    await ready(app);
    await settle(app);
    expect(await violations(app)).toEqual([]);
  });
}

test('the projector theme: all text, every panel open, has a contrast of at least 7:1 (axe’s enhanced contrast rule)', async ({
  app,
}) => {
  await app.goto('/?theme=projector');
  await ready(app);
  for (const d of await app.locator('details').all())
    await d.evaluate((el) => ((el as HTMLDetailsElement).open = true));
  await settle(app);
  // WCAG 1.4.6 (AAA): 7:1, or 4.5:1 for large text (24 px, or 18.66 px bold).
  const r = await new AxeBuilder({ page: app }).withRules(['color-contrast-enhanced']).analyze();
  expect(r.violations.flatMap((v) => v.nodes.map((n) => `${n.target.join(' ')}: ${n.any[0]?.message ?? ''}`))).toEqual(
    [],
  );
  expect(r.passes.flatMap((v) => v.nodes).length, 'text was checked').toBeGreaterThan(50);
});
