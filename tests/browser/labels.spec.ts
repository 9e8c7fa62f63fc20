/**
 * The views' labels are drawn in the views' own canvas (src/render/labelSprites.ts),
 * each on the box of its element on the page (which stays, transparent, for
 * the layout, the screen reader and the other tests).
 */
import { test, expect, type Page } from '@playwright/test';
import { appIn, ready, settle } from './fixtures';

/**
 * Per shown vertex number (its colour is its own: no line or face of the
 * views has it), where the canvas has that colour near its element's box:
 * the ink's box, in CSS pixels, and how many pixels it has.
 */
async function vertexNumberInk(page: Page) {
  const png = await page.screenshot();
  return page.evaluate(async (b64) => {
    const bmp = await createImageBitmap(new Blob([Uint8Array.from(atob(b64), (c) => c.charCodeAt(0))], { type: 'image/png' }));
    const g = new OffscreenCanvas(bmp.width, bmp.height).getContext('2d')!;
    g.drawImage(bmp, 0, 0);
    const s = bmp.width / innerWidth;
    return [...document.querySelectorAll<HTMLElement>('.view-labels .label.vertex-number')]
      .filter((l) => getComputedStyle(l).visibility !== 'hidden' && l.offsetWidth > 0)
      .map((l) => {
        const want = getComputedStyle(l).color.match(/\d+/g)!.map(Number);
        const r = l.getBoundingClientRect();
        const x0 = Math.floor((r.left - 4) * s), y0 = Math.floor((r.top - 4) * s), w = Math.ceil((r.width + 8) * s), h = Math.ceil((r.height + 8) * s);
        const d = g.getImageData(x0, y0, w, h).data;
        let n = 0, L = Infinity, T = Infinity, R = -Infinity, B = -Infinity;
        for (let i = 0; i < d.length; i += 4) {
          if (Math.abs(d[i]! - want[0]!) + Math.abs(d[i + 1]! - want[1]!) + Math.abs(d[i + 2]! - want[2]!) > 60) continue;
          const x = (i / 4) % w, y = Math.floor(i / 4 / w);
          n++;
          L = Math.min(L, x), R = Math.max(R, x + 1), T = Math.min(T, y), B = Math.max(B, y + 1);
        }
        const ink = { left: (x0 + L) / s, top: (y0 + T) / s, right: (x0 + R) / s, bottom: (y0 + B) / s };
        return { text: l.closest<HTMLElement>('.view')!.dataset.space + ' ' + l.textContent, n, ink, box: { left: r.left, top: r.top, right: r.right, bottom: r.bottom } };
      });
  }, png.toString('base64'));
}

for (const { theme, scale } of [
  { theme: 'light', scale: 1 },
  { theme: 'projector', scale: 2 },
]) {
  test(`the labels are drawn in the views' canvas, each on its element's box (${theme}, pixel ratio ${scale})`, async ({ browser }) => {
    const { page, errors, close } = await appIn(browser, { viewport: { width: 1280, height: 720 }, deviceScaleFactor: scale });
    await page.goto(`/?model=cube&theme=${theme}`);
    await ready(page);
    await expect(page.locator('.view-labels.in-canvas')).toHaveCount(6);
    await settle(page);
    // The page's label elements are there (the tests and the screen reader read them) but paint nothing.
    expect(await page.locator('.view-labels').first().evaluate((l) => getComputedStyle(l).opacity)).toBe('0');
    const numbers = await vertexNumberInk(page);
    expect(numbers.length, "the cube's vertex numbers are shown in several views").toBeGreaterThan(16);
    for (const v of numbers) {
      // The canvas drew the number, and inside its element's box (within the pixel by which the view's box may sit between the canvas's pixels).
      expect(v.n, `vertex ${v.text}: drawn in the canvas`).toBeGreaterThan(6 * scale * scale);
      const m = 1.5;
      const inside = v.ink.left >= v.box.left - m && v.ink.top >= v.box.top - m && v.ink.right <= v.box.right + m && v.ink.bottom <= v.box.bottom + m;
      expect(inside, `vertex ${v.text}: its ink ${JSON.stringify(v.ink)} inside its element's box ${JSON.stringify(v.box)}`).toBe(true);
    }

    // The picture of the views has them too: it is the canvas's pixels (src/render/snapshot.ts).
    const picture = await page.evaluate(() => window.pipeline.png('screen'));
    const ink = await page.evaluate(async (url) => {
      const bmp = await createImageBitmap(await (await fetch(url)).blob());
      const g = new OffscreenCanvas(bmp.width, bmp.height).getContext('2d')!;
      g.drawImage(bmp, 0, 0);
      const view = document.querySelector('.view[data-space="screen"]')!.getBoundingClientRect();
      const label = [...document.querySelectorAll<HTMLElement>('.view[data-space="screen"] .label.axis')].find((l) => l.textContent === 'x (px)')!.getBoundingClientRect();
      const s = bmp.width / view.width;
      const d = g.getImageData(Math.round((label.left - view.left) * s), Math.round((label.top - view.top) * s), Math.round(label.width * s), Math.round(label.height * s)).data;
      const want = getComputedStyle(document.querySelector('.view[data-space="screen"] .label.axis-x')!).color.match(/\d+/g)!.map(Number);
      let n = 0;
      for (let i = 0; i < d.length; i += 4) if (Math.abs(d[i]! - want[0]!) + Math.abs(d[i + 1]! - want[1]!) + Math.abs(d[i + 2]! - want[2]!) < 60) n++;
      return n;
    }, picture);
    expect(ink, 'the picture of the screen view has its "x (px)" label, in its colour').toBeGreaterThan(20 * scale * scale);
    expect(errors).toEqual([]);
    await close();
  });
}
