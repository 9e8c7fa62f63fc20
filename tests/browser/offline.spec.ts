import { test, expect } from '@playwright/test';
import { resolve } from 'node:path';
import { countDraws, settle, shot } from './fixtures';

test('the single-file build works from file:// with no network', async ({ page }) => {
  const errors: string[] = [];
  const requests: string[] = [];
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('request', (r) => {
    if (!r.url().startsWith('file:') && !r.url().startsWith('data:') && !r.url().startsWith('blob:')) requests.push(r.url());
  });
  await page.addInitScript(countDraws);
  await page.goto(`file://${resolve('dist-single/index.html')}?model=cube`);
  await page.waitForFunction(() => typeof window.pipeline?.getState === 'function');
  await settle(page);
  expect(await page.evaluate(() => window.pipeline.getState().model)).toBe('cube');
  await expect(page.locator('.view[data-space]')).toHaveCount(6);
  // KaTeX is inlined too: the formulas get typeset.
  await expect(page.locator('.stage[data-stage="projection"] .symbolic.typeset .katex')).toBeVisible({ timeout: 15000 });
  await shot(page, 'single-file');
  expect(requests, 'network requests').toEqual([]);
  expect(errors).toEqual([]);
});
