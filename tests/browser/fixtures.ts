import {
  test as base,
  expect,
  type Frame,
  type Page,
  type Locator,
  type Browser,
  type BrowserContextOptions,
} from '@playwright/test';
import { type mat4, vec4 } from 'gl-matrix';
import { mkdirSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import decodeQR from '@paulmillr/qr/decode.js';

/** Every test fails on a console error or an uncaught exception in the page. */
export const test = base.extend<{ app: Page }>({
  app: async ({ page }, use) => {
    const errors: string[] = [];
    page.on('console', (m) => {
      if (m.type() === 'error') errors.push(m.text());
    });
    page.on('pageerror', (e) => errors.push(`uncaught: ${e.message}`));
    await page.addInitScript(countDraws);
    await page.addInitScript(keepErrorContext);
    await page.goto('/');
    await ready(page);
    await settle(page);
    await use(page);
    // With the first errors' stacks and the state then, so that a rare one can be traced.
    const context = errors.length
      ? await page
          .evaluate(() =>
            JSON.stringify((window as unknown as { __errorContext?: unknown }).__errorContext ?? null, null, 1),
          )
          .catch(() => 'no context')
      : '';
    expect(errors, `console errors during the test ${context}`).toEqual([]);
  },
});
export { expect };

/** In the page: keep the stack and the scene of the first three console errors (a message alone, from three.js say, does not say which object). */
function keepErrorContext(): void {
  const w = window as unknown as { __errorContext: unknown[]; pipeline?: { getState(): unknown } };
  w.__errorContext = [];
  const original = console.error.bind(console);
  console.error = (...args: unknown[]) => {
    try {
      if (w.__errorContext.length < 3)
        w.__errorContext.push({
          message: String(args[0]).slice(0, 120),
          stack: new Error().stack,
          state: w.pipeline?.getState(),
        });
    } catch {
      // (the context is a help, never a second error)
    }
    original(...args);
  };
}

/** The plain `page`, failing the test on a console error or an uncaught exception in it or any of its frames; draws are counted. */
export const watchedTest = base.extend({
  page: async ({ page }, use) => {
    const errors: string[] = [];
    page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
    page.on('pageerror', (e) => errors.push(e.message));
    await page.addInitScript(countDraws);
    await use(page);
    expect(errors, 'console errors in the page or its frames').toEqual([]);
  },
});

/** Init script: count WebGL draw calls in window.__draws, to prove that nothing is drawn while nothing changes. */
export function countDraws(): void {
  const w = window as unknown as { __draws: number };
  w.__draws = 0;
  for (const proto of [WebGL2RenderingContext.prototype, WebGLRenderingContext.prototype]) {
    for (const name of ['drawArrays', 'drawElements'] as const) {
      const orig = proto[name] as (...a: unknown[]) => unknown;
      (proto as unknown as Record<string, unknown>)[name] = function (this: unknown, ...a: unknown[]) {
        w.__draws++;
        return orig.apply(this, a);
      };
    }
  }
}

/**
 * Wait until the page's API is there and the teaching panels, which load right after the first frame
 * (src/ui/panel/panels.ts), are in, with every card filled (those out of sight are filled when the page is
 * idle: src/ui/panel/sight.ts).
 */
export async function ready(page: Page): Promise<void> {
  await page.waitForFunction(() => typeof window.pipeline?.getState === 'function');
  await page.locator('.stage[data-stage="projection"] input.cell').first().waitFor({ state: 'attached' });
  await page.waitForFunction(() => !document.querySelector('.panel-body [aria-busy]'));
}

/** Wait until two animation frames have passed with no new draw call. */
export async function settle(page: Page | Frame): Promise<void> {
  await page.waitForFunction(
    () =>
      new Promise<boolean>((resolve) => {
        const w = window as unknown as { __draws: number };
        const before = w.__draws;
        requestAnimationFrame(() => requestAnimationFrame(() => resolve(w.__draws === before && before > 0)));
      }),
    undefined,
    { polling: 100 },
  );
}

/**
 * Let `n` of the page's animation frames pass: a "nothing is drawn" check waits for frames, not for a time, since a
 * permanent render loop would draw in each of them, however slow the machine.
 */
export async function frames(page: Page | Frame, n: number): Promise<void> {
  await page.evaluate(
    (count) =>
      new Promise<void>((resolve) => {
        let k = 0;
        const tick = () => (++k >= count ? resolve() : requestAnimationFrame(tick));
        requestAnimationFrame(tick);
      }),
    n,
  );
}

export const SPACES = ['object', 'world', 'view', 'clip', 'ndc', 'screen'] as const;

/** The frustum handles' colours (src/render/handles/targets.ts). */
export const HANDLE_COLORS = { near: '#06b6d4', far: '#1e3a8a', fovy: '#c026d3', eye: '#7c3aed' } as const;

export function view(page: Page, space: string): Locator {
  return page.locator(`.view[data-space="${space}"]`);
}

/** A view's drawing alone, without its title strip and its controls. */
export function surface(page: Page, space: string): Locator {
  return view(page, space).locator('.view-surface');
}

/** Open one of the bar's menus ('share-menu', 'display-menu'), as a person clicks its button. */
export async function openMenu(page: Page, id: 'share-menu' | 'display-menu'): Promise<void> {
  if (await page.locator(`#${id}`).isVisible()) return;
  // (A phone's bar has them in its More menu.)
  if (!(await page.locator(`button[popovertarget="${id}"]`).isVisible())) await openMore(page);
  await page.locator(`button[popovertarget="${id}"]`).click();
  await page.locator(`#${id}`).waitFor({ state: 'visible' });
}

/** Open a phone's More menu, where the bar's controls other than the model and the panel's button are. */
export async function openMore(page: Page): Promise<void> {
  if (await page.locator('#more-menu').isVisible()) return;
  await page.locator('button[popovertarget="more-menu"]').click();
  await page.locator('#more-menu').waitFor({ state: 'visible' });
}

/** Save a screenshot under tests/browser/screenshots to look at. */
export async function shot(target: Page | Locator, name: string): Promise<Buffer> {
  mkdirSync('tests/browser/screenshots', { recursive: true });
  return target.screenshot({ path: `tests/browser/screenshots/${name}.png` });
}

type Scan = { saturated: number; nonBackground: number; total: number; x: number; y: number; count: number };

/** Decode a PNG in the page (no image library needed) and scan its pixels: statistics, and where a colour is. */
async function scanPng(page: Page, png: Buffer, hex = '#000000', tol = -1): Promise<Scan> {
  return page.evaluate(
    async ({ b64, hex, tol }) => {
      const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
      const bmp = await createImageBitmap(new Blob([bytes], { type: 'image/png' }));
      const c = new OffscreenCanvas(bmp.width, bmp.height);
      const g = c.getContext('2d')!;
      g.drawImage(bmp, 0, 0);
      const d = g.getImageData(0, 0, bmp.width, bmp.height).data;
      const want = [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16));
      let saturated = 0,
        nonBackground = 0,
        sx = 0,
        sy = 0,
        n = 0;
      for (let i = 0; i < d.length; i += 4) {
        const r = d[i]!,
          gg = d[i + 1]!,
          b = d[i + 2]!;
        if (Math.max(r, gg, b) - Math.min(r, gg, b) > 90) saturated++;
        if (Math.abs(r - 251) + Math.abs(gg - 251) + Math.abs(b - 253) > 30) nonBackground++;
        if (Math.abs(r - want[0]!) + Math.abs(gg - want[1]!) + Math.abs(b - want[2]!) <= tol) {
          const p = i / 4;
          sx += p % bmp.width;
          sy += Math.floor(p / bmp.width);
          n++;
        }
      }
      return { saturated, nonBackground, total: d.length / 4, x: n ? sx / n : NaN, y: n ? sy / n : NaN, count: n };
    },
    { b64: png.toString('base64'), hex, tol },
  );
}

/**
 * Pixel statistics of a PNG: how many pixels are strongly coloured (the
 * model's faces, the w ramp) and how many differ from the view background.
 */
export async function pixelStats(
  page: Page,
  png: Buffer,
): Promise<{ saturated: number; nonBackground: number; total: number }> {
  const { saturated, nonBackground, total } = await scanPng(page, png);
  return { saturated, nonBackground, total };
}

/**
 * How two PNGs of the same size differ: how many pixels by more than `above` (the sum over r, g, b), and the largest
 * difference of one; within `region` of both (in pixels) when given. `total` is the pixels compared.
 */
export async function pngDiff(
  page: Page,
  a: Buffer,
  b: Buffer,
  above = 0,
  region?: { x: number; y: number; width: number; height: number },
): Promise<{ count: number; max: number; total: number }> {
  // (Two pictures of different sizes are no comparison: the test fails, rather than call them different.)
  const r = await page.evaluate(
    async ([a, b, above, region]) => {
      const load = async (s: string) => {
        const bmp = await createImageBitmap(await (await fetch(`data:image/png;base64,${s}`)).blob());
        const g = new OffscreenCanvas(bmp.width, bmp.height).getContext('2d')!;
        g.drawImage(bmp, 0, 0);
        return { data: g.getImageData(0, 0, bmp.width, bmp.height).data, width: bmp.width, height: bmp.height };
      };
      const [x, y] = [await load(a), await load(b)];
      if (x.width !== y.width || x.height !== y.height)
        return { mismatch: `${x.width} × ${x.height} against ${y.width} × ${y.height}` };
      const r = (region as { x: number; y: number; width: number; height: number } | null) ?? {
        x: 0,
        y: 0,
        width: x.width,
        height: x.height,
      };
      let count = 0,
        max = 0,
        total = 0;
      for (let py = Math.max(0, r.y); py < Math.min(x.height, r.y + r.height); py++)
        for (let px = Math.max(0, r.x); px < Math.min(x.width, r.x + r.width); px++) {
          const i = 4 * (py * x.width + px);
          const d =
            Math.abs(x.data[i]! - y.data[i]!) +
            Math.abs(x.data[i + 1]! - y.data[i + 1]!) +
            Math.abs(x.data[i + 2]! - y.data[i + 2]!);
          total++;
          if (d > (above as number)) count++;
          max = Math.max(max, d);
        }
      return { count, max, total };
    },
    [a.toString('base64'), b.toString('base64'), above, region ?? null] as const,
  );
  if ('mismatch' in r) throw new Error(`pngDiff: the two pictures differ in size, ${r.mismatch}`);
  return r;
}

/**
 * How picture `b` is picture `a` moved: the shift of the strongly coloured pixels' centre (the model's faces, the
 * axes), and the share of a's coloured pixels that are coloured in b at that shift (1: b is a, moved; an orbit or a
 * zoom changes the shape, and the share drops). Also both counts of coloured pixels (a zoom changes them).
 */
export async function shiftOf(
  page: Page,
  a: Buffer,
  b: Buffer,
): Promise<{ dx: number; dy: number; match: number; countA: number; countB: number }> {
  return page.evaluate(
    async ([a, b]) => {
      const load = async (s: string) => {
        const bmp = await createImageBitmap(await (await fetch(`data:image/png;base64,${s}`)).blob());
        const g = new OffscreenCanvas(bmp.width, bmp.height).getContext('2d')!;
        g.drawImage(bmp, 0, 0);
        const d = g.getImageData(0, 0, bmp.width, bmp.height).data;
        const on = new Uint8Array(bmp.width * bmp.height);
        let sx = 0,
          sy = 0,
          n = 0;
        for (let p = 0; p < on.length; p++) {
          const r = d[4 * p]!,
            gg = d[4 * p + 1]!,
            bb = d[4 * p + 2]!;
          if (Math.max(r, gg, bb) - Math.min(r, gg, bb) > 90) {
            on[p] = 1;
            sx += p % bmp.width;
            sy += Math.floor(p / bmp.width);
            n++;
          }
        }
        return { on, w: bmp.width, h: bmp.height, x: sx / n, y: sy / n, n };
      };
      const [p, q] = [await load(a), await load(b)];
      const dx = Math.round(q.x - p.x),
        dy = Math.round(q.y - p.y);
      let inside = 0,
        kept = 0;
      for (let i = 0; i < p.on.length; i++) {
        if (!p.on[i]) continue;
        const x = (i % p.w) + dx,
          y = Math.floor(i / p.w) + dy;
        if (x < 0 || y < 0 || x >= q.w || y >= q.h) continue;
        inside++;
        if (q.on[y * q.w + x]) kept++;
      }
      return { dx, dy, match: inside ? kept / inside : 0, countA: p.n, countB: q.n };
    },
    [a.toString('base64'), b.toString('base64')] as const,
  );
}

/** Numbers as the page writes them (U+2212 minus). */
export function parseShown(s: string): number {
  return Number(s.trim().replace('−', '-'));
}

/**
 * Where a colour is drawn in a PNG: the centre (in the image's pixels) of the
 * pixels within `tol` of it, and how many there are. Used to find a handle
 * the way a person does, by looking.
 */
export async function findColor(
  page: Page,
  png: Buffer,
  hex: string,
  tol = 24,
): Promise<{ x: number; y: number; count: number }> {
  const { x, y, count } = await scanPng(page, png, hex, tol);
  return { x, y, count };
}

/** The probe table as numbers, row by row (null for a row that says "behind the eye"). */
export async function probeTable(page: Page): Promise<Record<string, number[] | null>> {
  const out: Record<string, number[] | null> = {};
  for (const s of SPACES) {
    const row = page.locator(`table.probe tr[data-space="${s}"]`);
    const behind = row.locator('td.behind');
    if (await behind.isVisible()) {
      out[s] = null;
      continue;
    }
    const texts = await row.locator('td:not(.behind):visible').allTextContents();
    out[s] = texts.map(parseShown);
  }
  return out;
}

/**
 * The app in a browser context of its own (a screen size, touch), with draws
 * counted and console errors and uncaught exceptions collected in `errors`.
 */
export async function appIn(
  browser: Browser,
  options: BrowserContextOptions,
): Promise<{ page: Page; errors: string[]; close(): Promise<void> }> {
  const context = await browser.newContext(options);
  const page = await context.newPage();
  const errors: string[] = [];
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  page.on('pageerror', (e) => errors.push(e.message));
  await page.addInitScript(countDraws);
  await page.goto('/');
  await page.waitForFunction(() => typeof window.pipeline?.getState === 'function');
  return { page, errors, close: () => context.close() };
}

/** Per view: its box, its drawing's box, and its shown text labels' boxes and texts. */
export function viewBoxes() {
  const box = (e: Element) => {
    const r = e.getBoundingClientRect();
    return { left: r.left, top: r.top, right: r.right, bottom: r.bottom };
  };
  return [...document.querySelectorAll<HTMLElement>('.view')]
    .filter((v) => !v.hidden)
    .map((v) => ({
      space: v.dataset.space!,
      view: box(v),
      surface: box(v.querySelector('.view-surface')!),
      labels: [...v.querySelectorAll<HTMLElement>('.view-labels .label')]
        .filter(
          (l) =>
            l.textContent!.trim() && getComputedStyle(l).visibility !== 'hidden' && l.getBoundingClientRect().width > 0,
        )
        .map((l) => ({ text: l.textContent!.trim(), tick: l.classList.contains('tick'), ...box(l) })),
    }));
}

type Box = { left: number; top: number; right: number; bottom: number };
const overlap = (a: Box, b: Box) =>
  Math.min(a.right, b.right) - Math.max(a.left, b.left) > 0.5 &&
  Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top) > 0.5;

/**
 * Labels of a view outside its drawing, pairs of labels on each other, and a view with fewer than `least` labels
 * shown (its axes' names at least: a check of labels passes on nothing when none is drawn). None is right.
 */
export function labelProblems(views: ReturnType<typeof viewBoxes>, least = 3): string[] {
  const out: string[] = [];
  for (const v of views) {
    if (v.labels.length < least) out.push(`${v.space}: ${v.labels.length} labels shown, fewer than ${least}`);
    for (const l of v.labels) {
      if (
        !(
          l.left >= v.surface.left - 0.5 &&
          l.right <= v.surface.right + 0.5 &&
          l.top >= v.surface.top - 0.5 &&
          l.bottom <= v.surface.bottom + 0.5
        )
      )
        out.push(`${v.space}: “${l.text}” outside the drawing`);
    }
    v.labels.forEach((a, i) => {
      v.labels.slice(i + 1).forEach((b) => {
        overlap(a, b) && out.push(`${v.space}: “${a.text}” × “${b.text}”`);
      });
    });
    // Two ticks' numbers side by side with less than a third of their height between them read as one number.
    const ticks = v.labels.filter((l) => l.tick);
    ticks.forEach((a, i) => {
      ticks.slice(i + 1).forEach((b) => {
        const gap = Math.max(b.left - a.right, a.left - b.right, b.top - a.bottom, a.top - b.bottom);
        if (gap < (a.bottom - a.top) / 3)
          out.push(`${v.space}: the numbers “${a.text}” and “${b.text}” ${gap.toFixed(1)} px apart`);
      });
    });
  }
  return out;
}

/** The teapot package's OBJ (792 v lines, its faces) written to `path`: a model file whose own vertex numbers differ from a merge by position's. Returns its positions. */
export function writeTeapotObj(path: string): number[][] {
  const teapot = createRequire(import.meta.url)('teapot') as { positions: number[][]; cells: number[][] };
  writeFileSync(
    path,
    [
      ...teapot.positions.map((p) => `v ${p.join(' ')}`),
      ...teapot.cells.map((c) => `f ${c.map((k) => k + 1).join(' ')}`),
    ].join('\n'),
  );
  return teapot.positions;
}

/**
 * Answer a pixel question with the mouse: three clicks off the vertex give
 * the map from the screen view's drawing to window pixels (read back from
 * the fields a click fills; an orthographic view: linear), then a click on
 * the reference pixel `want`.
 */
export async function clickWindowPixel(app: Page, want: readonly number[]): Promise<void> {
  const box = (await app.locator('.view[data-space="screen"] .view-surface').boundingBox())!;
  const fields = app.locator('.practice-number input');
  const clickAt = async (x: number, y: number) => {
    await app.mouse.click(box.x + x, box.y + y);
    await expect(app.locator('.practice-verdict')).not.toHaveText('');
    const read = async (i: number) => Number((await fields.nth(i).inputValue()).replace('−', '-')); // (shown with a true minus)
    return [await read(0), await read(1)] as const;
  };
  const o = { x: box.width * 0.3, y: box.height * 0.3 };
  const a = await clickAt(o.x, o.y);
  await expect(app.locator('.practice-verdict')).toHaveText(/is too (large|small)/);
  const b = await clickAt(o.x + 40, o.y);
  const c = await clickAt(o.x, o.y + 40);
  const sx = (b[0] - a[0]) / 40,
    sy = (c[1] - a[1]) / 40;
  expect(Math.abs(sx)).toBeGreaterThan(0.5);
  expect(Math.abs(sy)).toBeCloseTo(Math.abs(sx), 1); // square pixels
  expect(Math.abs(b[1] - a[1])).toBeLessThan(0.2); // a click to the right moves x only
  await clickAt(o.x + (want[0]! - a[0]) / sx, o.y + (want[1]! - a[1]) / sy);
}

/** The model's name whole in the bar's picker: its text, the select's padding and its arrow (20 px) within the select. */
export async function expectModelNameWhole(page: Page, where: string): Promise<void> {
  const pick = await page.locator('#model-select').evaluate((el: HTMLSelectElement) => {
    const cs = getComputedStyle(el);
    const g = new OffscreenCanvas(1, 1).getContext('2d')!;
    g.font = `${cs.fontWeight} ${cs.fontSize} ${cs.fontFamily}`;
    return {
      text: el.selectedOptions[0]!.text,
      need: g.measureText(el.selectedOptions[0]!.text).width + parseFloat(cs.paddingLeft) + 20,
      width: el.clientWidth,
    };
  });
  expect(pick.need, `${where}: “${pick.text}” whole in the model's picker (${pick.width} px)`).toBeLessThanOrEqual(
    pick.width,
  );
}

/** The text of a QR code drawn in `page`, read back from its pixels as a camera would (null: none reads). */
export async function qrText(page: Page, qr: Locator): Promise<string | null> {
  const png = await qr.screenshot();
  const image = await page.evaluate(async (b64) => {
    const bmp = await createImageBitmap(
      new Blob([Uint8Array.from(atob(b64), (c) => c.charCodeAt(0))], { type: 'image/png' }),
    );
    const g = new OffscreenCanvas(bmp.width, bmp.height).getContext('2d')!;
    g.drawImage(bmp, 0, 0);
    return { width: bmp.width, height: bmp.height, data: [...g.getImageData(0, 0, bmp.width, bmp.height).data] };
  }, png.toString('base64'));
  // (The decoder throws when it finds no code, or, on a picture caught mid-paint, fails inside itself: none reads.)
  try {
    return decodeQR({ width: image.width, height: image.height, data: Uint8Array.from(image.data) });
  } catch {
    return null;
  }
}

/** A screenshot of the page without the views' labels (the probe's marker is one), once the views are still. */
export async function shotWithoutLabels(page: Page): Promise<Buffer> {
  const hide = await page.addStyleTag({ content: '.view-labels { visibility: hidden !important; }' });
  await settle(page);
  const png = await page.screenshot();
  await hide.evaluate((el) => (el as HTMLElement).remove());
  return png;
}

/** The page point where a view shows a point of its space (its surface's `data-observer-from-space`). */
export async function pageMapOf(app: Page, space: string): Promise<(p: readonly number[]) => [number, number]> {
  const el = surface(app, space);
  const rect = (await el.boundingBox())!;
  const observer = (await el.getAttribute('data-observer-from-space'))!.split(' ').map(Number);
  return (p) => {
    const q = Array.from(
      vec4.transformMat4(new Float64Array(4) as unknown as vec4, [p[0]!, p[1]!, p[2]!, 1], observer as unknown as mat4),
    );
    return [rect.x + ((q[0]! / q[3]! + 1) / 2) * rect.width, rect.y + ((1 - q[1]! / q[3]!) / 2) * rect.height];
  };
}
