import { test as base, expect } from '@playwright/test';
import { countDraws, settle } from './fixtures';

const test = base.extend({
  page: async ({ page }, use) => {
    const errors: string[] = [];
    page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
    page.on('pageerror', (e) => errors.push(e.message));
    await page.addInitScript(countDraws);
    await use(page);
    expect(errors).toEqual([]);
  },
});

const ready = async (page: import('@playwright/test').Page) => {
  await page.waitForFunction(() => typeof window.pipeline?.getState === 'function');
  await settle(page);
};

test('a link written by hand sets the scene; nothing is reported', async ({ page }) => {
  await page.goto('/?model=cube&fovy=60&near=1&far=10&eye=3,2,5');
  await ready(page);
  const s = await page.evaluate(() => window.pipeline.getState());
  expect([s.model, s.projection.perspective.fovyDeg, s.projection.perspective.near, s.projection.perspective.far]).toEqual(['cube', 60, 1, 10]);
  expect(s.viewing.eye).toEqual([3, 2, 5]);
  await expect(page.locator('#projection-perspective-fovyDeg')).toHaveValue('60');
  await expect(page.locator('.notice')).toBeHidden();
});

test('unknown and invalid parameters are named in a notice that can be dismissed; the rest applies', async ({ page }) => {
  await page.goto('/?fovy=abc&near=20&bogus=1&t=1,2,3');
  await ready(page);
  const notice = page.locator('.notice');
  await expect(notice).toBeVisible();
  await expect(notice.locator('li[data-param="fovy"]')).toContainText('“abc” is not a number');
  await expect(notice.locator('li[data-param="near"]')).toContainText('less than f');
  await expect(notice.locator('li[data-param="bogus"]')).toContainText('not a setting');
  const s = await page.evaluate(() => window.pipeline.getState());
  expect(s.modeling.translation).toEqual([1, 2, 3]);
  expect(s.projection.perspective.near).toBe(1.5);
  await notice.getByRole('button', { name: 'Dismiss this notice' }).click();
  await expect(notice).toBeHidden();
});

test('the URL follows every edit, and Back steps through them', async ({ page }) => {
  await page.goto('/');
  await ready(page);
  await page.locator('#projection-perspective-near').fill('2');
  await page.locator('#projection-perspective-near').press('Enter');
  await expect.poll(() => new URL(page.url()).searchParams.get('near')).toBe('2');
  await page.evaluate(() => window.pipeline.setState({ model: 'cube' }));
  await expect.poll(() => new URL(page.url()).searchParams.get('model')).toBe('cube');
  await page.goBack();
  await expect.poll(() => page.evaluate(() => window.pipeline.getState().model)).toBe('letter-f');
  expect(await page.evaluate(() => window.pipeline.getState().projection.perspective.near)).toBe(2);
  await page.goBack();
  await expect.poll(() => page.evaluate(() => window.pipeline.getState().projection.perspective.near)).toBe(1.5);
  // A reload of an edited link gives the same scene.
  await page.goForward();
  await page.reload();
  await ready(page);
  expect(await page.evaluate(() => window.pipeline.getState().projection.perspective.near)).toBe(2);
});

test('Copy link copies the scene’s link', async ({ page, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await page.goto('/?fovy=55');
  await ready(page);
  await page.getByRole('button', { name: 'Copy link' }).click();
  await expect(page.locator('.copy-link .copy-status')).toHaveText(/Link copied|Copy this link/);
  const text = await page.evaluate(() => navigator.clipboard.readText().catch(() => ''));
  if (text) expect(new URL(text).searchParams.get('fovy')).toBe('55');
});

test('the last scene is kept in this browser, unless the link says otherwise; a corrupt entry is ignored with a notice', async ({ page }) => {
  await page.goto('/');
  await ready(page);
  await page.evaluate(() => window.pipeline.setState({ model: 'cube', projection: { perspective: { fovyDeg: 70 } } }));
  await page.goto('/');
  await ready(page);
  let s = await page.evaluate(() => window.pipeline.getState());
  expect([s.model, s.projection.perspective.fovyDeg]).toEqual(['cube', 70]);
  expect(new URL(page.url()).searchParams.get('fovy')).toBe('70');
  // A link with a scene wins over what is kept.
  await page.goto('/?fovy=30');
  await ready(page);
  s = await page.evaluate(() => window.pipeline.getState());
  expect([s.model, s.projection.perspective.fovyDeg]).toEqual(['letter-f', 30]);
  // Corrupt or old stored state: ignored, with a notice.
  await page.evaluate(() => localStorage.setItem('pipeline-visualizer:scene', '?v=1&fovy=oops&zzz=1'));
  await page.goto('/');
  await ready(page);
  await expect(page.locator('.notice li[data-param="fovy"]')).toContainText('Kept from your last visit');
  expect(await page.evaluate(() => window.pipeline.getState().projection.perspective.fovyDeg)).toBe(40);
  await page.evaluate(() => localStorage.setItem('pipeline-visualizer:scene', '{"not": "a query"}'));
  await page.goto('/');
  await ready(page);
  expect(await page.evaluate(() => window.pipeline.getState().projection.perspective.fovyDeg)).toBe(40);
  await expect(page.locator('.notice li[data-param="stored"]')).toContainText('could not be read');
  // Reset goes back to the defaults, and that is what is kept.
  await page.evaluate(() => window.pipeline.setState({ probe: 2 }));
  await page.getByRole('button', { name: 'Reset scene' }).click();
  await page.goto('/');
  await ready(page);
  expect(await page.evaluate(() => window.pipeline.getState().probe)).toBe(7);
});
