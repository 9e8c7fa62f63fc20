/**
 * A frame draws only the views whose picture changed, and the ones it leaves
 * keep their pixels: an edit of the viewport's place draws the screen view
 * alone, θ_fovy the five views it changes, turning one view that view alone,
 * and nothing is drawn while nothing changes. Which views a frame drew is read
 * from the scissor rectangles it cleared, each matched to a view's drawing.
 */
import type { Page } from '@playwright/test';
import { watchedTest as test, expect, ready, settle, surface, frames, SPACES, pngDiff } from './fixtures';

/** Init script: the scissor rectangles of the clears since the last `__cleared = []`. */
function recordClears(): void {
  const w = window as unknown as { __cleared: string[] };
  w.__cleared = [];
  const proto = WebGL2RenderingContext.prototype;
  const scissor = proto.scissor,
    clear = proto.clear;
  let box = '';
  proto.scissor = function (this: WebGL2RenderingContext, x: number, y: number, width: number, height: number) {
    box = `${x},${y},${width},${height}`;
    return scissor.call(this, x, y, width, height);
  };
  proto.clear = function (this: WebGL2RenderingContext, mask: number) {
    if (this.isEnabled(this.SCISSOR_TEST)) w.__cleared.push(box);
    return clear.call(this, mask);
  };
}

/** How many times each view was cleared in its rectangle on the canvas since the last `__cleared = []`. */
function clearsByView(page: Page): Promise<Record<string, number>> {
  return page.evaluate(
    (spaces) => {
      const canvas = document.querySelector('.views canvas')!.getBoundingClientRect();
      const cleared = (window as unknown as { __cleared: string[] }).__cleared;
      return Object.fromEntries(
        spaces.map((s) => {
          const r = document.querySelector(`.view[data-space="${s}"] .view-surface`)!.getBoundingClientRect();
          const box = `${Math.round(r.left - canvas.left)},${Math.round(canvas.bottom - r.bottom)},${Math.round(r.width)},${Math.round(r.height)}`;
          return [s, cleared.filter((c) => c === box).length];
        }),
      );
    },
    [...SPACES],
  );
}

/** Which views the frames after `edit` cleared and drew, by their drawing's rectangle on the canvas. */
async function viewsDrawnBy(page: Page, edit: () => Promise<unknown>): Promise<string[]> {
  await settle(page);
  await page.evaluate(() => ((window as unknown as { __cleared: string[] }).__cleared = []));
  await edit();
  await settle(page);
  const drawn = await clearsByView(page);
  return SPACES.filter((s) => drawn[s]! > 0);
}

/** A view's pixels on the canvas: a hash, and how many are not the background. */
function canvasPixels(page: Page, space: string): Promise<{ hash: number; inked: number }> {
  return page.evaluate((space) => {
    const canvas = document.querySelector<HTMLCanvasElement>('.views canvas')!;
    const c = canvas.getBoundingClientRect(),
      r = document.querySelector(`.view[data-space="${space}"] .view-surface`)!.getBoundingClientRect();
    const k = canvas.width / c.width;
    const g = new OffscreenCanvas(canvas.width, canvas.height).getContext('2d')!;
    g.drawImage(canvas, 0, 0);
    const d = g.getImageData(
      Math.round((r.left - c.left) * k),
      Math.round((r.top - c.top) * k),
      Math.round(r.width * k),
      Math.round(r.height * k),
    ).data;
    let hash = 0,
      inked = 0;
    for (let i = 0; i < d.length; i += 4) {
      hash = (Math.imul(hash, 31) + ((d[i]! << 16) | (d[i + 1]! << 8) | d[i + 2]!)) | 0;
      if (Math.abs(d[i]! - d[0]!) + Math.abs(d[i + 1]! - d[1]!) + Math.abs(d[i + 2]! - d[2]!) > 30) inked++;
    }
    return { hash, inked };
  }, space);
}

test.use({ viewport: { width: 1280, height: 720 } });

test('a frame draws only the views that changed, and the others keep their pixels', async ({ page }) => {
  await page.addInitScript(recordClears);
  await page.goto('/');
  await ready(page);
  const setState = (patch: unknown) => () => page.evaluate((p) => window.pipeline.setState(p as never), patch);

  // Nothing changes: nothing is drawn.
  expect(await viewsDrawnBy(page, () => frames(page, 30))).toEqual([]);

  // The viewport moves in the window: only the screen view shows it; the object view keeps its pixels (read
  // from the canvas itself, its drawing buffer kept between frames).
  const before = { object: await canvasPixels(page, 'object'), screen: await canvasPixels(page, 'screen') };
  expect(await viewsDrawnBy(page, setState({ viewport: { x: 40 } }))).toEqual(['screen']);
  expect(await canvasPixels(page, 'object')).toEqual(before.object);
  expect(await canvasPixels(page, 'screen')).not.toEqual(before.screen);
  expect(before.object.inked, 'the object view has a picture to keep').toBeGreaterThan(1000);

  // θ_fovy changes the volume (world, view), the clip coordinates (clip, NDC) and the image: not the object view.
  expect(await viewsDrawnBy(page, setState({ projection: { perspective: { fovyDeg: 52 } } }))).toEqual([
    'world',
    'view',
    'clip',
    'ndc',
    'screen',
  ]);

  // Turning the world view with the mouse draws it alone.
  const world = (await surface(page, 'world').boundingBox())!;
  expect(
    await viewsDrawnBy(page, async () => {
      await page.mouse.move(world.x + world.width * 0.3, world.y + world.height * 0.5);
      await page.mouse.down();
      await page.mouse.move(world.x + world.width * 0.6, world.y + world.height * 0.45, { steps: 4 });
      await page.mouse.up();
    }),
  ).toEqual(['world']);

  // A new model changes every view.
  expect(await viewsDrawnBy(page, setState({ model: 'cube' }))).toEqual([...SPACES]);
});

for (const theme of ['light', 'projector'])
  test(`buffers rewritten in place draw what new ones drew: a clipped mesh, its dots and the lines (${theme === 'projector' ? 'wide, ' : ''}${theme}), as θ_fovy cuts more and less away`, async ({
    page,
  }) => {
    // The NDC view's CPU-clipped mesh, the clip and NDC views' dots where clipping made vertices, and the lines keep
    // their GPU buffers while what they hold fits, drawing only as many vertices as an edit gave them
    // (src/render/buffers.ts, setGeometry). The page's opening picture, drawn from new buffers, is the reference:
    // after θ_fovy has cut more away and less (other counts in the same buffers), coming back draws it again, pixel
    // for pixel; and so does each θ_fovy visited twice. (Each view keeps its observer meanwhile: no edit here changes
    // its content's size enough to frame it anew.) The projector theme draws its lines wide (src/render/wideLines.ts).
    await page.goto(`/?theme=${theme}`);
    await ready(page);
    await settle(page);
    const views = ['clip', 'ndc', 'world', 'view'] as const;
    const pictures = async () =>
      Object.fromEntries(await Promise.all(views.map(async (v) => [v, await canvasPixels(page, v)])));
    const clipNote = () => page.locator('.clip-note').innerText();
    const fovy = await page.evaluate(() => window.pipeline.getState().projection.perspective.fovyDeg);
    const seen = new Map<number, { got: Record<string, unknown>; note: string }>([
      [fovy, { got: await pictures(), note: await clipNote() }],
    ]);
    const notes = new Set<string>();
    let last = seen.get(fovy)!;
    for (const f of [30, fovy, 80, fovy, 30, 80]) {
      await page.evaluate((deg) => window.pipeline.setState({ projection: { perspective: { fovyDeg: deg } } }), f);
      await settle(page);
      const now = { got: await pictures(), note: await clipNote() };
      notes.add(now.note);
      // Every view shows the change (the world and view spaces only in the lines of the view volume).
      for (const v of views) expect(now.got[v], `the ${v} view at θ_fovy = ${f}`).not.toEqual(last.got[v]);
      last = now;
      const before = seen.get(f);
      if (before) expect(now, `θ_fovy = ${f} again`).toEqual(before);
      else seen.set(f, now);
    }
    expect(notes.size, 'the three θ_fovy clip differently').toBe(3);
  });

test('opening the page draws each view once, the world view and the screen view too when their handles and demos come, which draw nothing yet', async ({
  page,
}) => {
  await page.addInitScript(recordClears);
  await page.goto('/');
  await ready(page);
  await settle(page);
  await frames(page, 30);
  // How many times each view was drawn since the page opened (the layout stands still meanwhile).
  const drawn = await clearsByView(page);
  // Once each: a second drawing of the same picture (a uniform that the draw itself wrote, the observer's framing
  // counted in the camera's image, a holder of handles that shows none) costs the GPU a frame while the page is
  // still loading.
  expect(drawn).toEqual({ object: 1, world: 1, view: 1, clip: 1, ndc: 1, screen: 1 });
});

test.describe('at 1920 × 1080, where the views show their notes', () => {
  test.use({ viewport: { width: 1920, height: 1080 } });

  test('a note that shrinks from two lines to one (what clipping did) leaves the views their size: the edit draws its views once', async ({
    page,
  }) => {
    await page.addInitScript(recordClears);
    await page.goto('/');
    await ready(page);
    const note = page.locator('.view[data-space="ndc"] .clip-note');
    const fovy = (deg: number) => () =>
      page.evaluate((d) => window.pipeline.setState({ projection: { perspective: { fovyDeg: d } } }), deg);
    await fovy(40)();
    await expect(note).toContainText('Clipping cut');
    await settle(page);
    const rects = () =>
      page.evaluate(
        (spaces) =>
          spaces.map((s) =>
            JSON.stringify(document.querySelector(`.view[data-space="${s}"] .view-surface`)!.getBoundingClientRect()),
          ),
        [...SPACES],
      );
    const before = await rects();
    const lines = await note.evaluate((e) => {
      const r = document.createRange();
      r.selectNodeContents(e);
      return new Set([...r.getClientRects()].map((b) => Math.round(b.top))).size;
    });
    expect(lines, 'the note of what was cut wraps to two lines at this size').toBe(2);
    expect(await viewsDrawnBy(page, fovy(46))).toEqual(['world', 'view', 'clip', 'ndc', 'screen']);
    await expect(note).toContainText('All of the model is inside');
    expect(await rects(), 'no view changed its size (which would draw all six again in a second frame)').toEqual(
      before,
    );
  });
});

/** The composited layers that draw something, each by its element's classes and its area (CDP's LayerTree, sent when the page next changes). */
async function drawnLayers(page: Page, change: () => Promise<unknown>): Promise<{ classes: string; area: number }[]> {
  const cdp = await page.context().newCDPSession(page);
  type Layer = { layerId: string; backendNodeId?: number; width: number; height: number; drawsContent: boolean };
  let layers: Layer[] = [];
  cdp.on('LayerTree.layerTreeDidChange', (e: { layers?: Layer[] }) => {
    if (e.layers) layers = e.layers;
  });
  await cdp.send('DOM.enable');
  await cdp.send('LayerTree.enable');
  await change();
  await expect.poll(() => layers.length, { timeout: 5000 }).toBeGreaterThan(2);
  await settle(page);
  const drawn: { classes: string; area: number }[] = [];
  for (const l of layers.filter((l) => l.drawsContent && l.backendNodeId)) {
    const { node } = await cdp.send('DOM.describeNode', { backendNodeId: l.backendNodeId! });
    const attrs = node.attributes ?? [];
    drawn.push({ classes: attrs[attrs.indexOf('class') + 1] ?? node.nodeName, area: l.width * l.height });
  }
  await cdp.detach();
  return drawn;
}

/**
 * One edit, read at the end of the animation frame that draws it (a callback
 * asked for after the edit runs after the views' own) and then until the
 * worked arithmetic and the probe table both follow: the probe table's clip
 * x (its full value, from its title) and the worked arithmetic's clip x of
 * the projection step.
 */
function editAndRead(page: Page, fovyDeg: number) {
  return page.evaluate(
    (fovy) =>
      new Promise<{
        before: string;
        inFrame: string;
        after: string;
        probeBefore: number;
        probeInFrame: number;
        probeAfter: number;
        frameMs: number;
      }>((resolve) => {
        const probe = () =>
          Number(
            document.querySelector('tr[data-space="clip"] td[data-col="1"]')!.getAttribute('title')!.split('= ')[1],
          );
        const worked = () =>
          document.querySelector('.worked li[data-step="projection"] [data-out="x_clip"] b')!.textContent!;
        const before = worked(),
          probeBefore = probe();
        const edited = performance.now();
        window.pipeline.setState({ projection: { perspective: { fovyDeg: fovy } } });
        requestAnimationFrame(() => {
          const inFrame = worked(),
            probeInFrame = probe(),
            frameMs = performance.now() - edited;
          const t0 = performance.now();
          const check = () =>
            (worked() !== before && probe() !== probeBefore) || performance.now() - t0 > 2000
              ? resolve({ before, inFrame, after: worked(), probeBefore, probeInFrame, probeAfter: probe(), frameMs })
              : setTimeout(check, 0);
          setTimeout(check, 0);
        });
      }),
    fovyDeg,
  );
}

/**
 * editAndRead until the frame came within 80 ms of the edit: a frame later
 * than 100 ms (a loaded machine) lets every card's run go before it (the
 * panels do not wait longer for a frame; src/state/deferred.ts).
 */
async function editOnTime(page: Page, fovys: number[]) {
  for (const fovy of fovys) {
    const r = await editAndRead(page, fovy);
    if (r.frameMs < 80 || fovy === fovys[fovys.length - 1]) return r;
    await settle(page);
  }
  throw new Error('no edit');
}

test('an edit updates the cards in sight in the frame that draws it, and those out of sight right after it, with the same numbers', async ({
  page,
}) => {
  await page.goto('/');
  await ready(page);
  await settle(page);
  const worked = page.locator('.worked');
  // The panel scrolled to its top at 1280 × 800: the probe table in sight, the worked arithmetic far below it.
  expect(await worked.evaluate((el) => el.getBoundingClientRect().top)).toBeGreaterThan(800 + 400);
  const away = await editOnTime(page, [52, 50, 48, 46, 44]);
  expect(away.probeInFrame, 'the probe table (in sight) changed in the frame').not.toBe(away.probeBefore);
  expect(away.inFrame, 'the worked arithmetic (out of sight) waits for the frame to end').toBe(away.before);
  expect(away.after, 'and then follows').not.toBe(away.before);
  expect(Number(away.after)).toBeCloseTo(away.probeInFrame, 3);

  // Scrolled into sight, the worked arithmetic follows in the frame itself; the probe table, now out of sight, after it.
  await worked.evaluate((el) => el.scrollIntoView({ block: 'start' }));
  await settle(page);
  expect(await page.locator('table.probe').evaluate((el) => el.getBoundingClientRect().bottom)).toBeLessThan(-200);
  const seen = await editOnTime(page, [40, 42, 38, 36, 34]);
  expect(seen.inFrame, 'in sight, the worked arithmetic changed in the frame').not.toBe(seen.before);
  expect(seen.probeInFrame, 'the probe table, out of sight, waits').toBe(seen.probeBefore);
  expect(seen.probeAfter).not.toBe(seen.probeBefore);
  expect(Number(seen.inFrame)).toBeCloseTo(seen.probeAfter, 3);
});

test('what is painted again in a drag is a small layer of its own: each label over the canvas, the slider row in use', async ({
  page,
}) => {
  await page.setViewportSize({ width: 1280, height: 720 });
  await page.goto('/');
  await ready(page);
  await settle(page);
  // (A hover over a view changes the page, so the tree is sent.)
  const view = await surface(page, 'view').boundingBox();
  const drawn = await drawnLayers(page, () => page.mouse.move(view!.x + 20, view!.y + 20));
  const canvas = drawn.find((d) => d.classes.includes('views-canvas'))!;
  const labels = drawn.filter((d) => /(^| )label( |$)/.test(d.classes));
  expect(canvas.area).toBeGreaterThan(500_000);
  expect(
    drawn.filter((d) => d.classes.includes('view-labels')),
    'no layer the size of a view holds its labels',
  ).toEqual([]);
  expect(labels.length, 'the labels in sight are layers of their own').toBeGreaterThan(10);
  const labelArea = labels.reduce((a, d) => a + d.area, 0);
  expect(labelArea, 'the labels’ layers cover a small part of the canvas').toBeLessThan(0.15 * canvas.area);
  expect(
    drawn.filter((d) => /(^| )param( |$)/.test(d.classes)),
    'no slider row is a layer while none is in use',
  ).toEqual([]);

  // The θ_fovy slider in use: its row is a layer, the size of the row.
  const slider = page.locator('input.param-slider[aria-label^="theta fovy"]');
  await slider.scrollIntoViewIfNeeded();
  const row = await slider.locator('xpath=..').boundingBox();
  const inUse = await drawnLayers(page, async () => {
    await slider.focus();
    await page.keyboard.press('ArrowRight');
  });
  const rows = inUse.filter((d) => /(^| )param( |$)/.test(d.classes));
  expect(rows).toHaveLength(1);
  expect(rows[0]!.area).toBeLessThan(1.5 * row!.width * row!.height);
  expect(await page.evaluate(() => window.pipeline.getState().projection.perspective.fovyDeg)).toBe(41);
});

test('pngDiff, the measure of “the picture changed”, refuses two pictures of different sizes instead of calling them different', async ({
  page,
}) => {
  await page.setViewportSize({ width: 400, height: 300 });
  await page.setContent('<body style="margin:0;background:#fff"></body>');
  const a = await page.screenshot();
  const same = await pngDiff(page, a, await page.screenshot());
  expect(same).toEqual({ count: 0, max: 0, total: 400 * 300 });
  await page.setViewportSize({ width: 401, height: 300 });
  const b = await page.screenshot();
  await expect(pngDiff(page, a, b)).rejects.toThrow('the two pictures differ in size, 400 × 300 against 401 × 300');
});

/** Init script: every size written to a canvas, and the size a WebGL context was made at, in `__canvasSizes`. */
function recordCanvasSizes(): void {
  const w = window as unknown as { __canvasSizes: string[] };
  w.__canvasSizes = [];
  const proto = HTMLCanvasElement.prototype;
  for (const side of ['width', 'height'] as const) {
    const d = Object.getOwnPropertyDescriptor(proto, side)!;
    Object.defineProperty(proto, side, {
      ...d,
      set(this: HTMLCanvasElement, v: number) {
        if (this.closest('.views')) w.__canvasSizes.push(`${side} ${v}`);
        d.set!.call(this, v);
      },
    });
  }
  const getContext = proto.getContext;
  proto.getContext = function (this: HTMLCanvasElement, ...a: Parameters<typeof getContext>) {
    if (this.closest('.views')) w.__canvasSizes.push(`context ${this.width} × ${this.height}`);
    return getContext.apply(this, a);
  } as typeof getContext;
}

for (const ratio of [1, 2])
  test.describe(`at a device pixel ratio of ${ratio}`, () => {
    test.use({ deviceScaleFactor: ratio });

    test('the views’ drawing buffer is made at the canvas’s size, before the first frame, and not resized for it', async ({
      page,
    }) => {
      await page.addInitScript(recordCanvasSizes);
      await page.goto('/');
      await ready(page);
      await settle(page);
      const { css, buffer, sizes } = await page.evaluate(() => {
        const c = document.querySelector<HTMLCanvasElement>('.views canvas')!;
        const r = c.getBoundingClientRect();
        return {
          css: [r.width, r.height],
          buffer: [c.width, c.height],
          sizes: (window as unknown as { __canvasSizes: string[] }).__canvasSizes,
        };
      });
      // Hand-worked: the buffer is the CSS size times the ratio, rounded down.
      expect(buffer).toEqual([Math.floor(css[0]! * ratio), Math.floor(css[1]! * ratio)]);
      expect(css[0], 'the canvas fills its views').toBeGreaterThan(800);
      // Sized first; the context is made at that size; every size written after it is the same (a write of a new
      // size makes a new drawing buffer, which the first frame waited for).
      const made = sizes.findIndex((s) => s.startsWith('context'));
      expect(sizes[made]).toBe(`context ${buffer[0]} × ${buffer[1]}`);
      expect(sizes.slice(made + 1)).toEqual(
        sizes.slice(made + 1).map((s) => (s.startsWith('width') ? `width ${buffer[0]}` : `height ${buffer[1]}`)),
      );
      // And the views are drawn into it.
      for (const space of ['object', 'screen']) expect((await canvasPixels(page, space)).inked).toBeGreaterThan(1000);
    });
  });

/**
 * Init script: each program linked, in `__programs`: when it was linked and how many draw calls were made with it
 * before the page's `first-frame` mark, that is in the first frame.
 */
function recordPrograms(): void {
  type Program = { linkedAt: number; firstFrameDraws: number };
  const w = window as unknown as { __programs: Program[] };
  w.__programs = [];
  const seen = new Map<WebGLProgram, Program>();
  const proto = WebGL2RenderingContext.prototype;
  let current: WebGLProgram | null = null;
  let frameOver = false;
  // (The mark is made in a microtask of the frame's task, after all its draws.)
  const mark = performance.mark.bind(performance);
  performance.mark = (name: string, options?: PerformanceMarkOptions) => {
    if (name === 'first-frame') frameOver = true;
    return mark(name, options);
  };
  const link = proto.linkProgram;
  proto.linkProgram = function (this: WebGL2RenderingContext, p: WebGLProgram) {
    const entry = { linkedAt: performance.now(), firstFrameDraws: 0 };
    seen.set(p, entry);
    w.__programs.push(entry);
    return link.call(this, p);
  };
  const use = proto.useProgram;
  proto.useProgram = function (this: WebGL2RenderingContext, p: WebGLProgram | null) {
    current = p;
    return use.call(this, p);
  };
  for (const name of ['drawArrays', 'drawElements'] as const) {
    const draw = proto[name] as (...a: unknown[]) => void;
    (proto as unknown as Record<string, unknown>)[name] = function (this: WebGL2RenderingContext, ...a: unknown[]) {
      const entry = current && seen.get(current);
      if (entry && !frameOver) entry.firstFrameDraws++;
      return draw.apply(this, a);
    };
  }
}

test('every program linked before the first frame is drawn with in it: the GPU compiles none that the first frame does not need', async ({
  page,
}) => {
  // (three.js makes a program from an object's geometry as well as its material, and links those of hidden objects
  // too: an empty geometry on the model's hidden dots was a program of its own, twice, compiled for nothing.)
  await page.addInitScript(recordPrograms);
  await page.goto('/');
  await ready(page);
  const { programs, firstFrame } = await page.evaluate(() => ({
    programs: (window as unknown as { __programs: { linkedAt: number; firstFrameDraws: number }[] }).__programs,
    firstFrame: performance.getEntriesByName('first-frame')[0]!.startTime,
  }));
  const before = programs.filter((p) => p.linkedAt < firstFrame);
  // The model (the affine spaces, clip and NDC), the lines, the clipping's points, the camera's image and its quad.
  expect(before.length, 'the programs of the first frame').toBe(5);
  expect(before.map((p) => p.firstFrameDraws > 0)).toEqual(before.map(() => true));
});
