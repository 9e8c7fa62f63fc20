/** Every built-in model, chosen from the menu, shows in all six views (not a blank canvas), and the probe follows it. */
import { test, expect, settle, view, shot, pixelStats, SPACES } from './fixtures';

const MODELS = [
  ['sphere', 362],
  ['plane', 9],
  ['points', 125],
  ['teapot', null],
  ['mesh-1m', 500_063],
] as const;

for (const [id, vertices] of MODELS) {
  test(`the ${id} model shows in all six views`, async ({ app }) => {
    test.setTimeout(90_000);
    const before = await Promise.all(SPACES.map(async (s) => (await pixelStats(app, await view(app, s).screenshot())).nonBackground));
    await app.locator('#model-select').selectOption(id);
    await expect.poll(() => app.evaluate(() => window.pipeline.getState().model), { timeout: 20_000 }).toBe(id);
    await settle(app);
    expect(new URL(app.url()).searchParams.get('model')).toBe(id);
    const probe = await app.evaluate(() => window.pipeline.probe());
    if (vertices !== null) expect(await app.locator('.probe-nav').textContent()).toMatch(new RegExp(`of ${vertices}\\b`));
    expect(probe.object).toHaveLength(4);
    for (const [k, s] of SPACES.entries()) {
      const png = await shot(view(app, s), `model-${id}-${s}`);
      const stats = await pixelStats(app, png);
      // Something is drawn beyond the view's furniture: a different picture from the F's, and not blank.
      expect(stats.nonBackground, `${id} in ${s}`).toBeGreaterThan(2000);
      expect(stats.nonBackground, `${id} in ${s} changed`).not.toBe(before[k]);
    }
  });
}
