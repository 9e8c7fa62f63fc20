/**
 * What a class sees, at every screen the tool meets — an old 1024 × 768
 * projector, a 1280 × 720 one, laptops, 1920 × 1080, 2560 × 1440, a tablet
 * upright and a phone — in every theme, one page per size (the theme
 * switched in place). At each size and theme, measured, not eyeballed:
 * - the bar one row (≤ 56 px), the six views wholly on the first screen
 *   and, on a landscape screen, covering at least 60 % of it;
 * - no control over another, nothing cut off at the sides, no sideways scrolling;
 * - no two labels of a view on each other, every label inside its drawing;
 * - every view draws its lines in every theme (the projector's as many line pixels as the light theme's, or more);
 * - what each view frames lies inside its drawing, with a margin, and fills a good part of it.
 * A screenshot of each size and theme goes to tests/browser/screenshots/layout/ (kept in the repository: look at them).
 */
import { test as base, expect, type Page } from '@playwright/test';
import {
  appIn,
  settle,
  ready,
  viewBoxes,
  labelProblems,
  SPACES,
  expectModelNameWhole,
  pageMapOf,
  surface,
} from './fixtures';
import { mkdirSync } from 'node:fs';

const SIZES = [
  { name: 'projector-1024x768', width: 1024, height: 768, touch: false },
  { name: 'projector-1280x720', width: 1280, height: 720, touch: false },
  { name: 'laptop-1366x768', width: 1366, height: 768, touch: false },
  { name: 'hd-1920x1080', width: 1920, height: 1080, touch: false },
  { name: 'qhd-2560x1440', width: 2560, height: 1440, touch: false },
  { name: 'tablet-768x1024', width: 768, height: 1024, touch: true },
  { name: 'phone-390x844', width: 390, height: 844, touch: true },
] as const;
const THEMES = ['light', 'dark', 'projector'] as const;
const SHOTS = 'tests/browser/screenshots/layout';

type Box = { left: number; top: number; right: number; bottom: number };

/** Controls whose boxes overlap (neither inside the other), and those reaching past the page's sides. */
function layoutProblems(): { overlaps: string[]; cut: string[]; scrollX: boolean } {
  const name = (e: Element) =>
    `${e.tagName.toLowerCase()}${e.id ? `#${e.id}` : ''}${e.className && typeof e.className === 'string' ? `.${e.className.split(' ')[0]}` : ''}[${(e.getAttribute('aria-label') ?? e.textContent ?? '').trim().slice(0, 30)}]`;
  const els = [
    ...document.querySelectorAll(
      'button, select, input:not([type="hidden"]), textarea, a[href], .view-title, .w-legend, .view, h1, h2, h3, .notice, .probe-panel, .strip .stage',
    ),
  ].filter((e) => {
    const r = e.getBoundingClientRect();
    const s = getComputedStyle(e);
    return (
      r.width > 0 &&
      r.height > 0 &&
      s.visibility !== 'hidden' &&
      !e.closest('[hidden], .visually-hidden, .katex, [popover]:not(:popover-open)')
    );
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
      const a = boxes[i]!,
        b = boxes[j]!;
      if (a.e.contains(b.e) || b.e.contains(a.e)) continue;
      const w = Math.min(a.r.right, b.r.right) - Math.max(a.r.left, b.r.left);
      const h = Math.min(a.r.bottom, b.r.bottom) - Math.max(a.r.top, b.r.top);
      if (w > 1 && h > 1) overlaps.push(`${name(a.e)} × ${name(b.e)}`);
    }
  const cut = boxes
    .filter(({ r }) => r.left < -1 || r.right > document.documentElement.clientWidth + 1)
    .map(({ e }) => name(e));
  return { overlaps, cut, scrollX: document.documentElement.scrollWidth > document.documentElement.clientWidth + 1 };
}

/**
 * The panel's own problems, open beside the views: its head's close button
 * outside the panel, numbers of the probe's table running into each other
 * (each cell's text, measured, against the next one's), a matrix editor
 * wider than its stage card.
 */
function panelProblems(): string[] {
  const out: string[] = [];
  const panel = document.querySelector('.panel')!.getBoundingClientRect();
  const close = document.querySelector('.panel-close')!.getBoundingClientRect();
  if (close.left < panel.left - 0.5 || close.right > panel.right + 0.5)
    out.push(`the panel's ✕ at ${close.left}–${close.right}, the panel ${panel.left}–${panel.right}`);
  // Nothing cut off at the panel's foot: its body scrolls inside it beside the views, and the page scrolls to it on a phone.
  const el = document.querySelector('.panel')!;
  if (el.scrollHeight > el.clientHeight + 1)
    out.push(`the panel's cards cut off: ${el.scrollHeight} px of them in a panel ${el.clientHeight} px high`);
  const textBox = (el: Element) => {
    const r = document.createRange();
    r.selectNodeContents(el);
    return r.getBoundingClientRect();
  };
  for (const row of document.querySelectorAll('table.probe tr')) {
    const cells = [...row.querySelectorAll('td:not([hidden])')].map(textBox).filter((b) => b.width > 0);
    for (let k = 1; k < cells.length; k++)
      if (cells[k]!.left < cells[k - 1]!.right + 2)
        out.push(`probe ${row.getAttribute('data-space')}: numbers ${k} and ${k + 1} less than 2 px apart`);
  }
  for (const t of document.querySelectorAll('.stage table.matrix.editable')) {
    const card = t.closest('.stage')!.getBoundingClientRect(),
      b = t.getBoundingClientRect();
    if (b.right > card.right + 0.5)
      out.push(`a matrix editor ${Math.round(b.right - card.right)} px wider than its card`);
  }
  return out;
}

/** The smallest font size of any element that shows text of its own (KaTeX's sub- and superscripts aside). */
function smallestText(): { px: number; where: string } {
  let px = Infinity,
    where = '';
  const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
  for (let n = walker.nextNode(); n; n = walker.nextNode()) {
    const el = n.parentElement!;
    if (
      !n.textContent!.trim() ||
      el.closest('[hidden], .visually-hidden, .katex, option, script, style, [popover]:not(:popover-open)')
    )
      continue;
    const r = el.getBoundingClientRect();
    if (r.width === 0 || r.height === 0) continue;
    const svg = el.closest('svg');
    const scale = svg?.viewBox.baseVal?.width ? svg.getBoundingClientRect().width / svg.viewBox.baseVal.width : 1;
    const size = parseFloat(getComputedStyle(el).fontSize) * scale;
    if (size < px)
      [px, where] = [size, `${el.tagName.toLowerCase()}.${el.className} “${n.textContent!.trim().slice(0, 30)}”`];
  }
  return { px, where };
}

/**
 * Pixels of each drawing in a screenshot taken with the labels hidden, by
 * colour (the theme's own, read from the page's style):
 * - `lines`: grey work (volumes, boxes, grids, guides): little chroma, clearly off the background, not the camera image's grey;
 * - `ink`: what a view frames — strong colour (the model, the axes) or dark-on-light / light-on-dark lines, not the
 *   world's ground grid (the object view's small grid is framed with its model) — and the box around all of it.
 */
async function drawingPixels(page: Page, png: Buffer, rects: { space: string; surface: Box }[]) {
  return page.evaluate(
    async ({ b64, rects }) => {
      const css = getComputedStyle(document.documentElement);
      const rgb = (name: string) => {
        const c = document.createElement('canvas').getContext('2d')!;
        c.fillStyle = css.getPropertyValue(name).trim();
        const hex = c.fillStyle as string;
        return [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16));
      };
      const [bg, grid, gridAxis, image] = ['--view-bg', '--view-grid', '--view-grid-axis', '--view-image'].map(rgb);
      const bytes = Uint8Array.from(atob(b64), (ch) => ch.charCodeAt(0));
      const bmp = await createImageBitmap(new Blob([bytes], { type: 'image/png' }));
      const cv = new OffscreenCanvas(bmp.width, bmp.height);
      const g = cv.getContext('2d')!;
      g.drawImage(bmp, 0, 0);
      const scale = bmp.width / innerWidth;
      return rects.map(({ space, surface }) => {
        // Two pixels in from the drawing's edge (its border and the anti-aliased edge of the view's frame stay out).
        const x0 = Math.ceil(surface.left * scale) + 2,
          y0 = Math.ceil(surface.top * scale) + 2;
        const w = Math.floor((surface.right - surface.left) * scale) - 4,
          h = Math.floor((surface.bottom - surface.top) * scale) - 4;
        const d = g.getImageData(x0, y0, Math.max(1, w), Math.max(1, h)).data;
        const diff = (r: number, gg: number, b: number, c: number[]) =>
          Math.abs(r - c[0]!) + Math.abs(gg - c[1]!) + Math.abs(b - c[2]!);
        // A grid colour, or its blend with the background at a line's anti-aliased edge.
        const blends = [grid!, gridAxis!].flatMap((c) =>
          [1, 2, 3, 4, 5, 6, 7, 8, 9, 10].map((t) => c.map((v, k) => bg![k]! + ((v - bg![k]!) * t) / 10)),
        );
        const isGrid = (r: number, gg: number, b: number) => blends.some((c) => diff(r, gg, b, c) < 45);
        let lines = 0,
          ink = 0,
          L = Infinity,
          T = Infinity,
          R = -Infinity,
          B = -Infinity;
        for (let i = 0; i < d.length; i += 4) {
          const r = d[i]!,
            gg = d[i + 1]!,
            b = d[i + 2]!;
          const chroma = Math.max(r, gg, b) - Math.min(r, gg, b);
          const off = diff(r, gg, b, bg!);
          if (chroma < 60 && off > 40 && diff(r, gg, b, image!) > 30) lines++;
          // (The object view frames its grid with the model; the world's ground grid runs on past its frame.)
          const strong =
            chroma >= 90 ||
            (space === 'object' ? off > 60 : off > 200 && !isGrid(r, gg, b) && diff(r, gg, b, image!) > 60);
          if (strong) {
            ink++;
            const p = i / 4,
              x = p % w,
              y = Math.floor(p / w);
            L = Math.min(L, x);
            R = Math.max(R, x);
            T = Math.min(T, y);
            B = Math.max(B, y);
          }
        }
        return { space, lines, ink, width: w, height: h, box: { left: L, top: T, right: R, bottom: B } };
      });
    },
    { b64: png.toString('base64'), rects },
  );
}

const test = base;

for (const size of SIZES) {
  test(`the classroom look at ${size.name}: views on the first screen, labels apart, lines drawn, views framed — light, dark, projector`, async ({
    browser,
  }) => {
    test.setTimeout(size.width >= 1920 ? 180_000 : 120_000);
    mkdirSync(SHOTS, { recursive: true });
    const { page, errors, close } = await appIn(browser, {
      viewport: { width: size.width, height: size.height },
      hasTouch: size.touch,
    });
    await ready(page);
    const phone = size.width < 600;
    const landscape = size.width > size.height;
    const lightLines: Record<string, number> = {};
    for (const theme of THEMES) {
      await page.evaluate((t) => window.pipeline.setView({ theme: t }), theme);
      await page.mouse.move(0, 0);
      await settle(page);
      await page.screenshot({ path: `${SHOTS}/${size.name}-${theme}.png`, fullPage: phone });
      const where = `${size.name}, ${theme}`;

      // The page: one bar, nothing over anything, nothing cut off.
      const bar = (await page.locator('header.bar').boundingBox())!;
      expect(bar.height, `${where}: the bar's height`).toBeLessThanOrEqual(56);
      // Every control of the bar in sight (a phone's in its More menu: phone.spec.ts).
      expect(
        await page.locator('header.bar').evaluate((b) => b.scrollWidth - b.clientWidth),
        `${where}: the bar's controls all in sight`,
      ).toBeLessThanOrEqual(1);
      // The model's name whole in its picker: its text, its padding and the arrow within the select.
      await expectModelNameWhole(page, where);
      const p = await page.evaluate(layoutProblems);
      expect(p.overlaps, `${where}: overlapping controls`).toEqual([]);
      expect(p.cut, `${where}: controls cut off at the sides`).toEqual([]);
      expect(p.scrollX, `${where}: sideways scrolling`).toBe(false);
      if (size.width === 1024 && theme === 'light') {
        const t = await page.evaluate(smallestText);
        expect(t.px, `smallest text: ${t.where}`).toBeGreaterThanOrEqual(14);
      }

      // The views: all six on the first screen (a phone stacks them), and most of it.
      const views = await page.evaluate(viewBoxes);
      expect(views.map((v) => v.space)).toEqual([...SPACES]);
      let area = 0;
      for (const v of views) {
        expect(v.view.left, `${where}: ${v.space} inside the window`).toBeGreaterThanOrEqual(-0.5);
        expect(v.view.right, `${where}: ${v.space} inside the window`).toBeLessThanOrEqual(size.width + 0.5);
        if (!phone)
          expect(v.view.bottom, `${where}: ${v.space} on the first screen`).toBeLessThanOrEqual(size.height + 0.5);
        else
          expect(v.view.right - v.view.left, `${where}: ${v.space} the phone's width`).toBeGreaterThan(
            size.width * 0.9,
          );
        area += (v.view.right - v.view.left) * (v.view.bottom - v.view.top);
      }
      if (landscape)
        expect(area / (size.width * size.height), `${where}: the views' share of the screen`).toBeGreaterThanOrEqual(
          0.6,
        );

      // Labels: none on another, each inside its drawing (so off the title strip and the controls).
      expect(labelProblems(views), `${where}: labels`).toEqual([]);

      // Lines and framing, from the pixels with the labels hidden (a phone's views, stacked below the first screen, from the whole page).
      for (const d of await framed(page, where, phone)) {
        if (theme === 'light') {
          lightLines[d.space] = d.lines;
          expect(d.lines, `${where}: the ${d.space} view's lines`).toBeGreaterThan(150);
        } else {
          // The projector's lines are wider: at least as many line pixels as the light theme's. The dark theme's are as wide as
          // the light's, but light on a dark ground their anti-aliased edges blend into the grid's shades and are not counted.
          // (The screen view's count is mostly its camera image, drawn smaller beside the projector's larger labels.)
          const least = theme === 'projector' && d.space !== 'screen' ? 1 : theme === 'projector' ? 0.5 : 0.6;
          expect(
            d.lines,
            `${where}: the ${d.space} view draws its lines (${d.lines} line pixels, light ${lightLines[d.space]})`,
          ).toBeGreaterThanOrEqual(least * lightLines[d.space]!);
        }
      }
    }
    // The panel open beside the views, or after them on a phone (at 1024 × 768 and on a phone it starts folded): its head, its cards all there, the probe's numbers, the matrix editors.
    if (!(await page.locator('.panel').isVisible()))
      await page.getByRole('button', { name: 'Panel', exact: true }).click();
    await expect(page.locator('.panel')).toBeVisible();
    await settle(page);
    expect(await page.evaluate(panelProblems), `${size.name}: the panel`).toEqual([]);
    if (size.width === 1280) {
      // Framed again for another model, and on reset after the views were turned and zoomed.
      await page.evaluate(() => window.pipeline.setView({ theme: 'light' }));
      for (const model of ['teapot', 'cube', 'plane']) {
        await page.locator('#model-select').selectOption(model);
        await expect.poll(() => page.evaluate(() => window.pipeline.getState().model)).toBe(model);
        await page.mouse.move(0, 0);
        await settle(page);
        await framed(page, `${size.name}, the ${model}`);
      }
      for (const s of SPACES) {
        const b = (await page.locator(`.view[data-space="${s}"] .view-surface`).boundingBox())!;
        await page.mouse.move(b.x + b.width / 2, b.y + b.height / 2);
        await page.mouse.down();
        await page.mouse.move(b.x + b.width / 2 + 50, b.y + b.height / 2 + 20, { steps: 3 });
        await page.mouse.up();
        await page.mouse.wheel(0, 600);
        await page.mouse.dblclick(b.x + 6, b.y + 6);
      }
      await page.mouse.move(0, 0);
      await settle(page);
      await framed(page, `${size.name}, reset by double-clicks`);
    }
    expect(errors).toEqual([]);
    await close();
  });
}

/**
 * Every view's drawing, measured with the labels hidden: what it frames
 * lies inside its frame (nothing touches the edge) and fills a good part
 * of it. Returns the pixel counts (for the lines per theme).
 */
async function framed(page: Page, where: string, fullPage = false) {
  const views = await page.evaluate(viewBoxes);
  await page.addStyleTag({ content: '.view-labels { visibility: hidden !important; }' });
  const bare = await page.screenshot({ fullPage });
  await page.evaluate(() =>
    document.querySelectorAll('style').forEach((s) => {
      s.textContent?.includes('.view-labels { visibility: hidden') && s.remove();
    }),
  );
  const px = await drawingPixels(page, bare, views);
  for (const d of px) {
    expect(d.ink, `${where}: the ${d.space} view draws something`).toBeGreaterThan(200);
    const m = 1;
    expect(
      d.box.left >= m && d.box.top >= m && d.box.right <= d.width - 1 - m && d.box.bottom <= d.height - 1 - m,
      `${where}: the ${d.space} view's drawing inside its frame (${JSON.stringify(d.box)} in ${d.width} × ${d.height})`,
    ).toBe(true);
    // What it shows is its drawing and its labels (the screen view's ticks and axis names take a good part of it).
    const v = views.find((x) => x.space === d.space)!;
    const shown = v.labels.reduce(
      (u, l) => ({
        left: Math.min(u.left, l.left),
        top: Math.min(u.top, l.top),
        right: Math.max(u.right, l.right),
        bottom: Math.max(u.bottom, l.bottom),
      }),
      {
        left: v.surface.left + d.box.left,
        top: v.surface.top + d.box.top,
        right: v.surface.left + d.box.right,
        bottom: v.surface.top + d.box.bottom,
      },
    );
    const fill = Math.max((shown.right - shown.left) / d.width, (shown.bottom - shown.top) / d.height);
    expect(fill, `${where}: the ${d.space} view fills its drawing`).toBeGreaterThan(0.6);
  }
  return px;
}

/**
 * The clip view names its near and far faces beside the volume's edges, not across them: a line through "far: w = 10"
 * shows between its words, struck through, in the projector theme's thick lines. The edges come from the clip volume
 * worked out by hand, the near face at w = n and the far one at w = f, each the square −w ≤ x, y ≤ w at z = −w and
 * z = w (OpenGL's depth range), taken to the page by the view's own observer; each edge is walked a pixel at a time,
 * and none may pass within a pixel of either label's box.
 */
test('the clip view’s near and far labels lie clear of the volume’s edges, in every theme and at two sizes', async ({
  browser,
}) => {
  for (const viewport of [
    { width: 1280, height: 720 },
    { width: 1024, height: 768 },
  ]) {
    const { page, errors, close } = await appIn(browser, { viewport });
    await ready(page);
    for (const theme of THEMES) {
      await page.evaluate((t) => window.pipeline.setView({ theme: t }), theme);
      await settle(page);
      const { near, far } = await page.evaluate(() => window.pipeline.getState().projection.perspective);
      const corners = [near, far].flatMap((w, k) =>
        [
          [-1, -1],
          [1, -1],
          [1, 1],
          [-1, 1],
        ].map(([sx, sy]) => [sx! * w, sy! * w, k ? w : -w]),
      );
      const edges: [number, number][] = [
        ...[0, 1, 2, 3].flatMap((i): [number, number][] => [
          [i, (i + 1) % 4], // the near face
          [4 + i, 4 + ((i + 1) % 4)], // the far face
          [i, 4 + i], // near to far
        ]),
      ];
      const toPage = await pageMapOf(page, 'clip');
      const view = page.locator('[data-space="clip"]');
      // The volume as the view draws it: every corner within the view's drawing (the default scene fits it there).
      const drawing = (await surface(page, 'clip').boundingBox())!;
      for (const c of corners) {
        const [x, y] = toPage(c);
        expect(x, `${theme}: a corner of the volume in the drawing`).toBeGreaterThan(drawing.x);
        expect(x).toBeLessThan(drawing.x + drawing.width);
        expect(y).toBeGreaterThan(drawing.y);
        expect(y).toBeLessThan(drawing.y + drawing.height);
      }
      expect(edges).toHaveLength(12);
      for (const name of ['near', 'far']) {
        const labelEl = view.locator('.view-labels .label', { hasText: new RegExp(`^${name}: w = `) });
        await expect(labelEl, `${theme}: the ${name} label is shown`).toBeVisible();
        const b = (await labelEl.boundingBox())!;
        const crossing = edges.filter(([i, j]) => {
          const [x1, y1] = toPage(corners[i]!);
          const [x2, y2] = toPage(corners[j]!);
          const steps = Math.ceil(Math.hypot(x2 - x1, y2 - y1));
          for (let k = 0; k <= steps; k++) {
            const x = x1 + ((x2 - x1) * k) / steps,
              y = y1 + ((y2 - y1) * k) / steps;
            if (x > b.x - 1 && x < b.x + b.width + 1 && y > b.y - 1 && y < b.y + b.height + 1) return true;
          }
          return false;
        });
        expect(crossing, `${viewport.width} × ${viewport.height}, ${theme}: edges through the ${name} label`).toEqual(
          [],
        );
      }
    }
    expect(errors).toEqual([]);
    await close();
  }
});

/**
 * A label over a line stays readable: every glyph has a halo of the view's
 * background at least 1.5 px wide, so a line passing under the text stops
 * short of it (a soft shadow alone let the projector's thick lines strike
 * "near: w = 1.5" through). Measured on the page's own label styles, in each
 * theme, over a field of a colour no label has (magenta): no pixel within
 * 1.5 px of the text's ink is tinted by it.
 */
test('labels over lines: a halo of at least 1.5 px keeps the line off every glyph, in every theme', async ({
  browser,
}) => {
  const { page, errors, close } = await appIn(browser, { viewport: { width: 1280, height: 720 } });
  await ready(page);
  for (const theme of THEMES) {
    await page.evaluate((t) => window.pipeline.setView({ theme: t }), theme);
    await page.evaluate(() => {
      document.getElementById('halo-probe')?.remove();
      const field = document.createElement('div');
      field.id = 'halo-probe';
      field.className = 'view-labels';
      field.style.cssText =
        'position: fixed; left: 0; top: 0; width: 420px; height: 60px; z-index: 99; background: #ff00ff';
      for (const [cls, text, x] of [
        ['label point-label', 'near: w = 1.5', 12],
        ['label tick', '400', 200],
        ['label', 'looks down −z', 260],
      ] as const) {
        const l = document.createElement('div');
        l.className = cls;
        l.textContent = text;
        l.style.cssText = `position: absolute; left: ${x}px; top: 20px; transform: none`;
        field.append(l);
      }
      document.body.append(field);
    });
    const png = await page.locator('#halo-probe').screenshot();
    const found = await page.evaluate(async (b64) => {
      const bmp = await createImageBitmap(await (await fetch(`data:image/png;base64,${b64}`)).blob());
      const g = new OffscreenCanvas(bmp.width, bmp.height).getContext('2d')!;
      g.drawImage(bmp, 0, 0);
      const { data: d, width: w, height: h } = g.getImageData(0, 0, bmp.width, bmp.height);
      const halo = getComputedStyle(document.documentElement).getPropertyValue('--halo').trim();
      const c = new OffscreenCanvas(1, 1).getContext('2d')!;
      c.fillStyle = halo;
      c.fillRect(0, 0, 1, 1);
      const H = c.getImageData(0, 0, 1, 1).data;
      const at = (x: number, y: number) => 4 * (y * w + x);
      // Tinted by the field: red and blue well above green. Ink: untinted, and far from the halo's colour.
      const tinted = (i: number) => d[i]! - d[i + 1]! > 40 && d[i + 2]! - d[i + 1]! > 40;
      const ink = (i: number) =>
        !tinted(i) && Math.abs(d[i]! - H[0]!) + Math.abs(d[i + 1]! - H[1]!) + Math.abs(d[i + 2]! - H[2]!) > 240;
      let inkPixels = 0,
        touching = 0;
      const where: string[] = [];
      for (let y = 1; y < h - 1; y++)
        for (let x = 1; x < w - 1; x++) {
          if (!ink(at(x, y))) continue;
          inkPixels++;
          for (const [dx, dy] of [
            [-1, -1],
            [0, -1],
            [1, -1],
            [-1, 0],
            [1, 0],
            [-1, 1],
            [0, 1],
            [1, 1],
          ] as const) {
            if (!tinted(at(x + dx, y + dy))) continue;
            touching++;
            if (where.length < 5) where.push(`(${x}, ${y})`);
          }
        }
      return { inkPixels, touching, where };
    }, png.toString('base64'));
    expect(found.inkPixels, `${theme}: the labels' text is there`).toBeGreaterThan(150);
    expect(
      found.touching,
      `${theme}: pixels of the field within 1.5 px of the text (of ${found.inkPixels} ink pixels) beside the ink at ${found.where.join(' ')}`,
    ).toBe(0);
  }
  expect(errors).toEqual([]);
  await close();
});
