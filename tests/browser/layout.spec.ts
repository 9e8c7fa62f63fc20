/**
 * Every screen the tool meets: an old 1024 × 768 projector, 1280 × 720,
 * 1920 × 1080, 2560 × 1440, and a tablet in portrait and landscape. At each:
 * a screenshot (look at them), no control overlapping another or cut off,
 * no sideways scrolling, the six views drawn, and at 1024 × 768 no text
 * under 14 px.
 */
import { test as base, expect } from '@playwright/test';
import { appIn, settle, ready, pixelStats, view, SPACES } from './fixtures';

const SIZES = [
  { name: 'projector-1024x768', width: 1024, height: 768, touch: false },
  { name: 'laptop-1280x720', width: 1280, height: 720, touch: false },
  { name: 'hd-1920x1080', width: 1920, height: 1080, touch: false },
  { name: 'qhd-2560x1440', width: 2560, height: 1440, touch: false },
  { name: 'tablet-portrait-768x1024', width: 768, height: 1024, touch: true },
  { name: 'tablet-landscape-1024x768', width: 1024, height: 768, touch: true },
] as const;

/** Controls whose boxes overlap (neither inside the other), and those reaching past the page's sides. */
function layoutProblems(): { overlaps: string[]; cut: string[]; scrollX: boolean } {
  const name = (e: Element) => `${e.tagName.toLowerCase()}${e.id ? `#${e.id}` : ''}${e.className && typeof e.className === 'string' ? `.${e.className.split(' ')[0]}` : ''}[${(e.getAttribute('aria-label') ?? e.textContent ?? '').trim().slice(0, 30)}]`;
  const els = [...document.querySelectorAll('button, select, input:not([type="hidden"]), textarea, a[href], .view-title, .view, h1, h2, h3, .notice, .probe-panel, .strip .stage')].filter((e) => {
    const r = e.getBoundingClientRect();
    const s = getComputedStyle(e);
    return r.width > 0 && r.height > 0 && s.visibility !== 'hidden' && !e.closest('[hidden], .visually-hidden, .katex');
  });
  // What shows of each: its box cut by every scrolling or clipping box around it (a scrolled panel hides the rest).
  const shownBox = (e: Element) => {
    let r = e.getBoundingClientRect();
    let [l, t, rt, b] = [r.left, r.top, r.right, r.bottom];
    for (let a = e.parentElement; a; a = a.parentElement) {
      if (getComputedStyle(a).overflow === 'visible') continue;
      r = a.getBoundingClientRect();
      [l, t, rt, b] = [Math.max(l, r.left), Math.max(t, r.top), Math.min(rt, r.right), Math.min(b, r.bottom)];
    }
    return { left: l, top: t, right: rt, bottom: b };
  };
  const boxes = els.map((e) => ({ e, r: shownBox(e) })).filter(({ r }) => r.right - r.left > 1 && r.bottom - r.top > 1);
  const overlaps: string[] = [];
  for (let i = 0; i < boxes.length; i++)
    for (let j = i + 1; j < boxes.length; j++) {
      const a = boxes[i]!, b = boxes[j]!;
      if (a.e.contains(b.e) || b.e.contains(a.e)) continue;
      const w = Math.min(a.r.right, b.r.right) - Math.max(a.r.left, b.r.left);
      const h = Math.min(a.r.bottom, b.r.bottom) - Math.max(a.r.top, b.r.top);
      if (w > 1 && h > 1) overlaps.push(`${name(a.e)} × ${name(b.e)}`);
    }
  const cut = boxes.filter(({ r }) => r.left < -1 || r.right > document.documentElement.clientWidth + 1).map(({ e }) => name(e));
  return { overlaps, cut, scrollX: document.documentElement.scrollWidth > document.documentElement.clientWidth + 1 };
}

/** The smallest font size of any element that shows text of its own (KaTeX's sub- and superscripts aside). */
function smallestText(): { px: number; where: string } {
  let px = Infinity, where = '';
  const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
  for (let n = walker.nextNode(); n; n = walker.nextNode()) {
    const el = n.parentElement!;
    if (!n.textContent!.trim() || el.closest('[hidden], .visually-hidden, .katex, option, script, style')) continue;
    const r = el.getBoundingClientRect();
    if (r.width === 0 || r.height === 0) continue;
    // SVG text is drawn at its font size times the drawing's scale.
    const svg = el.closest('svg');
    const scale = svg && svg.viewBox.baseVal?.width ? svg.getBoundingClientRect().width / svg.viewBox.baseVal.width : 1;
    const size = parseFloat(getComputedStyle(el).fontSize) * scale;
    if (size < px) [px, where] = [size, `${el.tagName.toLowerCase()}.${el.className} “${n.textContent!.trim().slice(0, 30)}”`];
  }
  return { px, where };
}

const test = base;

for (const size of SIZES) {
  test(`layout at ${size.name}: nothing overlaps or is cut off, and the views are drawn`, async ({ browser }) => {
    const { page, errors, close } = await appIn(browser, { viewport: { width: size.width, height: size.height }, hasTouch: size.touch });
    await ready(page);
    await settle(page);
    await page.screenshot({ path: `tests/browser/screenshots/layout-${size.name}.png` });
    await page.screenshot({ path: `tests/browser/screenshots/layout-${size.name}-full.png`, fullPage: true });
    const p = await page.evaluate(layoutProblems);
    expect(p.overlaps, 'overlapping controls').toEqual([]);
    expect(p.cut, 'controls cut off at the sides').toEqual([]);
    expect(p.scrollX, 'sideways scrolling').toBe(false);
    for (const s of SPACES) {
      const box = (await view(page, s).boundingBox())!;
      expect(box.width, `${s} width`).toBeGreaterThan(size.width < 1000 ? 200 : 280);
      expect(box.height, `${s} height`).toBeGreaterThan(150);
      expect((await pixelStats(page, await view(page, s).screenshot())).nonBackground, s).toBeGreaterThan(1500);
    }
    if (size.width === 1024 && size.height === 768) {
      const t = await page.evaluate(smallestText);
      expect(t.px, `smallest text: ${t.where}`).toBeGreaterThanOrEqual(14);
      // On a 768-high projector the header takes three rows of controls at most, and all six views are on the first screen.
      const header = (await page.locator('header.top').boundingBox())!;
      expect(header.height, 'header height').toBeLessThanOrEqual(140);
      const views = (await page.locator('.views').boundingBox())!;
      expect(views.y + views.height, 'bottom of the views').toBeLessThanOrEqual(size.height);
    }
    expect(errors).toEqual([]);
    await close();
  });
}
