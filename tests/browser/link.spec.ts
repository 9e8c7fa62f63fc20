import { expect, watchedTest as test, pixelStats, pngDiff, settle, openMenu } from './fixtures';
import { writeFileSync } from 'node:fs';
import { trsOf } from './reference';

const ready = async (page: import('@playwright/test').Page) => {
  await page.waitForFunction(() => typeof window.pipeline?.getState === 'function');
  await settle(page);
};

test('a link written by hand sets the scene; nothing is reported', async ({ page }) => {
  await page.goto('/?model=cube&fovy=60&near=1&far=10&eye=3,2,5');
  await ready(page);
  const s = await page.evaluate(() => window.pipeline.getState());
  expect([
    s.model,
    s.projection.perspective.fovyDeg,
    s.projection.perspective.near,
    s.projection.perspective.far,
  ]).toEqual(['cube', 60, 1, 10]);
  expect(s.viewing.eye).toEqual([3, 2, 5]);
  await expect(page.locator('#projection-perspective-fovyDeg')).toHaveValue('60');
  await expect(page.locator('.notice')).toBeHidden();
});

test('unknown and invalid parameters are named in a notice that can be dismissed; the rest applies', async ({
  page,
}) => {
  await page.goto('/?fovy=abc&near=20&bogus=1&t=1,2,3');
  await ready(page);
  const notice = page.locator('.notice');
  await expect(notice).toBeVisible();
  await expect(notice.locator('li[data-param="fovy"]')).toContainText('“abc” is not a number');
  await expect(notice.locator('li[data-param="near"]')).toContainText('less than f');
  await expect(notice.locator('li[data-param="bogus"]')).toContainText('not a setting');
  const s = await page.evaluate(() => window.pipeline.getState());
  expect(trsOf(s.modeling).translation).toEqual([1, 2, 3]);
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

test('a run of arrow keys on one slider is one history entry: Back undoes the run, and the URL follows it', async ({
  page,
}) => {
  await page.goto('/');
  await ready(page);
  const fovy = () => page.evaluate(() => window.pipeline.getState().projection.perspective.fovyDeg);
  const start = await fovy();
  await page.evaluate(() => window.pipeline.setState({ model: 'cube' })); // a step of its own before the run
  await expect.poll(() => new URL(page.url()).searchParams.get('model')).toBe('cube');
  const slider = page.locator('input.param-slider[aria-label^="theta fovy"]');
  await slider.focus();
  for (let k = 0; k < 4; k++) await slider.press('ArrowRight');
  const after = await fovy();
  expect(after).toBeGreaterThan(start);
  await expect.poll(() => Number(new URL(page.url()).searchParams.get('fovy'))).toBe(after);
  await page.goBack();
  await expect.poll(fovy).toBe(start);
  expect(
    await page.evaluate(() => window.pipeline.getState().model),
    'Back went to the entry before the run, not before the model',
  ).toBe('cube');
});

test('Copy link copies the scene’s link', async ({ page, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await page.goto('/?fovy=55');
  await ready(page);
  await openMenu(page, 'share-menu');
  await page.getByRole('button', { name: 'Copy link' }).click();
  await expect(page.locator('.copy-link .copy-status')).toHaveText('Link copied.');
  const text = await page.evaluate(() => navigator.clipboard.readText());
  expect(new URL(text).searchParams.get('fovy')).toBe('55');
});

test('where the clipboard refuses, Copy link shows the link to copy by hand', async ({ page }) => {
  await page.addInitScript(() => {
    Object.defineProperty(navigator, 'clipboard', {
      value: { writeText: () => Promise.reject(new DOMException('denied', 'NotAllowedError')) },
    });
  });
  await page.goto('/?fovy=55');
  await ready(page);
  await openMenu(page, 'share-menu');
  await page.getByRole('button', { name: 'Copy link' }).click();
  const status = page.locator('.copy-link .copy-status');
  await expect(status).toHaveText(/^Copy this link: /);
  const shown = ((await status.textContent()) ?? '').replace(/^Copy this link: /, '');
  expect(new URL(shown).searchParams.get('fovy')).toBe('55');
});

test('the last scene is kept in this browser, unless the link says otherwise; a corrupt entry is ignored with a notice', async ({
  page,
}) => {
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

test('what is shown travels in the link too: views, theme; edits keep it, the theme picker writes it', async ({
  page,
}) => {
  await page.goto('/?views=world,ndc&theme=dark&fovy=50');
  await ready(page);
  await expect(page.locator('.notice')).toBeHidden();
  const shown = () =>
    page.evaluate(() =>
      [...document.querySelectorAll<HTMLElement>('.view')].filter((v) => !v.hidden).map((v) => v.dataset.space),
    );
  expect(await shown()).toEqual(['world', 'ndc']);
  expect(await page.evaluate(() => document.documentElement.dataset.theme)).toBe('dark');
  // The page really is dark: its background colour.
  expect(await page.evaluate(() => getComputedStyle(document.documentElement).backgroundColor)).toBe('rgb(15, 17, 21)');
  await page.locator('#projection-perspective-near').fill('2');
  await page.locator('#projection-perspective-near').press('Enter');
  await expect.poll(() => new URL(page.url()).searchParams.get('near')).toBe('2');
  const q = new URL(page.url()).searchParams;
  expect([q.get('views'), q.get('theme'), q.get('fovy')]).toEqual(['world,ndc', 'dark', '50']);
  await openMenu(page, 'display-menu');
  await page.locator('#theme-select').selectOption('projector');
  await expect.poll(() => new URL(page.url()).searchParams.get('theme')).toBe('projector');
  // The projector's views have larger titles, for the back of the room.
  expect(
    await page.evaluate(() => parseFloat(getComputedStyle(document.querySelector('.view-title')!).fontSize)),
  ).toBeGreaterThanOrEqual(20);
  await page.keyboard.press('Escape'); // (the menu closes)
  // Presenter keys: 5 shows NDC alone, again goes back to the link's two views.
  await page.locator('body').click({ position: { x: 5, y: 5 } });
  await page.keyboard.press('5');
  await expect.poll(shown).toEqual(['ndc']);
  await page.keyboard.press('5');
  await expect.poll(shown).toEqual(['world', 'ndc']);
  // A reload gives the same display.
  await page.reload();
  await ready(page);
  expect(await shown()).toEqual(['world', 'ndc']);
  expect(await page.evaluate(() => document.documentElement.dataset.theme)).toBe('projector');
});

test('bad display settings in a link are named; the defaults stand for them', async ({ page }) => {
  await page.goto('/?views=clip,moon&theme=neon&embed=maybe&allow=*&model=cube');
  await ready(page);
  const notice = page.locator('.notice');
  await expect(notice.locator('li[data-param="views"]')).toContainText('“moon” is not one of');
  await expect(notice.locator('li[data-param="theme"]')).toContainText('light, dark, projector');
  await expect(notice.locator('li[data-param="embed"]')).toContainText('must be 1 or 0');
  await expect(notice.locator('li[data-param="allow"]')).toContainText('not an origin');
  expect(await page.evaluate(() => window.pipeline.getState().model)).toBe('cube');
  expect(await page.evaluate(() => window.pipeline.getView())).toEqual({
    embed: false,
    views: ['object', 'world', 'view', 'clip', 'ndc', 'screen'],
    layout: 'auto',
    panels: ['toolbar', 'probe', 'worked', 'depth', 'strip', 'controls', 'practice', 'class', 'shader'],
    theme: 'light',
    order: 'math',
    stage: null,
  });
});

/** Width and height of a PNG, from its header. */
const pngSize = (b: Buffer) => ({ width: b.readUInt32BE(16), height: b.readUInt32BE(20) });

test('Save PNG downloads a picture of all the views, or of one', async ({ page }) => {
  await page.goto('/?model=cube');
  await ready(page);
  const save = async (which: string) => {
    await openMenu(page, 'share-menu');
    await page.locator('#png-which').selectOption(which);
    const [download] = await Promise.all([
      page.waitForEvent('download'),
      page.getByRole('button', { name: 'Save PNG' }).click(),
    ]);
    const path = await download.path();
    const { readFileSync } = await import('node:fs');
    return { name: download.suggestedFilename(), png: readFileSync(path) };
  };
  const dpr = await page.evaluate(() => Math.min(devicePixelRatio || 1, 2));
  const box = (space: string) => page.locator(`.view[data-space="${space}"]`).boundingBox();

  const one = await save('clip');
  expect(one.name).toBe('pipeline-clip.png');
  const b = (await box('clip'))!;
  expect(pngSize(one.png).width).toBeCloseTo(b.width * dpr, -1);
  expect(pngSize(one.png).height).toBeCloseTo(b.height * dpr, -1);
  const stats = await pixelStats(page, one.png);
  expect(stats.saturated).toBeGreaterThan(500); // the model and the w ramp of the cube, not a blank picture
  // Its drawing is the view's drawing on screen, pixel for pixel but for anti-aliased edges, which the view's place a
  // fraction of a pixel off the grid shades differently (by less than 100 of 765; the model alone is 500 pixels or more).
  // Compared with the labels hidden, on the page and so in the file: the file sets their text again, with its own anti-aliasing.
  const size = pngSize(one.png);
  const hide = await page.addStyleTag({ content: '.view-labels { visibility: hidden !important; }' });
  const bare = await save('clip');
  const onScreen = await page.screenshot({
    clip: { x: b.x, y: b.y, width: size.width / dpr, height: size.height / dpr },
  });
  // Through the API, the same file.
  const byApi = Buffer.from((await page.evaluate(() => window.pipeline.png('clip'))).split(',')[1]!, 'base64');
  await hide.evaluate((el) => (el as HTMLElement).remove());
  const surface = (await page.locator('.view[data-space="clip"] .view-surface').boundingBox())!;
  const drawing = {
    x: Math.ceil((surface.x - b.x) * dpr) + 2,
    y: Math.ceil((surface.y - b.y) * dpr) + 2,
    width: Math.floor(surface.width * dpr) - 4,
    height: Math.floor(surface.height * dpr) - 4,
  };
  const d = await pngDiff(page, bare.png, onScreen, 100, drawing);
  expect(d.total).toBeGreaterThan(0.5 * size.width * size.height);
  expect(d.count, `pixels of the drawing that differ by more than 100 (by up to ${d.max})`).toBeLessThan(
    0.008 * d.total,
  );
  expect((await pngDiff(page, byApi, bare.png)).count).toBe(0);

  const all = await save('');
  expect(all.name).toBe('pipeline-views.png');
  const o = (await box('object'))!,
    s = (await box('screen'))!;
  expect(pngSize(all.png).width).toBeCloseTo((s.x + s.width - o.x) * dpr, -1);
  expect(pngSize(all.png).height).toBeCloseTo((s.y + s.height - o.y) * dpr, -1);
  expect((await pixelStats(page, all.png)).saturated).toBeGreaterThan(stats.saturated);
  writeFileSync('tests/browser/screenshots/export-all.png', all.png);
  // The same picture through the API.
  const url = await page.evaluate(() => window.pipeline.png('clip'));
  expect(pngSize(Buffer.from(url.split(',')[1]!, 'base64'))).toEqual(pngSize(one.png));
  expect(await page.evaluate(() => window.pipeline.png('nowhere' as never).catch((e: Error) => e.message))).toMatch(
    /png takes one of object/,
  );
});
