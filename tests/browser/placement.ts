/**
 * Where a model is drawn, measured against the reference: its bounding box's corners are taken to each view by
 * gl-matrix (tests/browser/reference.ts) and the view's own map to its drawing, and the model's pixels must lie inside
 * the box they span. A model that is not drawn, or drawn through the wrong matrix, fails.
 */
import type { Page } from '@playwright/test';
import { type mat4, vec4 } from 'gl-matrix';
import { expect, settle, surface, view, type SPACES } from './fixtures';
import { referenceTrace, type StateLike } from './reference';

type Space = (typeof SPACES)[number];
/** A box in object space: its lowest and highest x, y, z. */
export interface Box {
  lo: number[];
  hi: number[];
}
/**
 * The colours a model's faces are given (src/core/models/models.ts, src/render/primitives.ts): `flat` colours (r, g, b in
 * [0, 1]); or, with `shell`, smooth ones c = 0.5 + 0.45 n for unit vectors n (the large mesh's, by position);
 * `checker`: times 0.92 and 0.3 (the checker texture); `dots`: drawn as 9 px dots.
 */
export interface Colours {
  flat: number[][];
  shell?: boolean;
  checker?: boolean;
  dots?: boolean;
}

/**
 * The screen view's picture of the model, measured: the window's axis ticks (their numbers' centres) give the map from
 * window pixels to the page; every pixel inside the viewport that is not the camera image's own grey is the model's,
 * and it must lie inside `bounds` (window pixels: the box where the reference puts the model), within 3 px. Returns
 * the count of the model's pixels inside and outside it.
 */
export async function screenPixelsInBounds(
  app: Page,
  windowBounds: { x0: number; y0: number; x1: number; y1: number },
): Promise<{ inside: number; outside: number }> {
  const s = (await app.evaluate(() => window.pipeline.getState())) as unknown as StateLike;
  const screen = view(app, 'screen');
  // (The numbered ticks: the origin's "(0, 0)" is not one number.)
  const ticks = (
    await screen.locator('.view-labels .label.tick').evaluateAll((ls) =>
      ls.map((l) => {
        const r = l.getBoundingClientRect();
        return { v: Number(l.textContent!.replace('−', '-')), x: r.left + r.width / 2, y: r.top + r.height / 2 };
      }),
    )
  ).filter((t) => Number.isFinite(t.v));
  // x ticks share a row, y ticks a column: the two lines through them give the map (square pixels, y up).
  const rowOf = (t: (typeof ticks)[number]) => ticks.filter((u) => Math.abs(u.y - t.y) < 2).length;
  const xs = ticks.filter((t) => rowOf(t) >= 2),
    ys = ticks.filter((t) => rowOf(t) < 2);
  expect(xs.length, 'x ticks').toBeGreaterThanOrEqual(2);
  expect(ys.length, 'y ticks').toBeGreaterThanOrEqual(2);
  const lineThrough = (p: { v: number; at: number }[]) => {
    const [a, b] = [p[0]!, p.at(-1)!];
    const k = (b.at - a.at) / (b.v - a.v);
    return (v: number) => a.at + k * (v - a.v);
  };
  const pageX = lineThrough(xs.map((t) => ({ v: t.v, at: t.x }))),
    pageY = lineThrough(ys.map((t) => ({ v: t.v, at: t.y })));
  const vp = s.viewport;
  const box = (wx0: number, wy0: number, wx1: number, wy1: number) => ({
    left: Math.min(pageX(wx0), pageX(wx1)),
    right: Math.max(pageX(wx0), pageX(wx1)),
    top: Math.min(pageY(wy0), pageY(wy1)),
    bottom: Math.max(pageY(wy0), pageY(wy1)),
  });
  const image = box(vp.x, vp.y, vp.x + vp.width, vp.y + vp.height);
  const bounds = box(windowBounds.x0, windowBounds.y0, windowBounds.x1, windowBounds.y1);
  // The page without its labels (the probe's marker is one), read in page pixels.
  const hide = await app.addStyleTag({ content: '.view-labels { visibility: hidden !important; }' });
  await settle(app);
  const png = await app.screenshot();
  await hide.evaluate((el) => (el as HTMLElement).remove());
  return app.evaluate(
    async ({ b64, image, bounds }) => {
      const bmp = await createImageBitmap(await (await fetch(`data:image/png;base64,${b64}`)).blob());
      const g = new OffscreenCanvas(bmp.width, bmp.height).getContext('2d')!;
      g.drawImage(bmp, 0, 0);
      const k = bmp.width / innerWidth;
      const [x0, y0, x1, y1] = [image.left + 3, image.top + 3, image.right - 3, image.bottom - 3].map((v) =>
        Math.round(v * k),
      );
      const d = g.getImageData(x0!, y0!, x1! - x0!, y1! - y0!).data;
      // The camera image's grey: the commonest colour inside the viewport.
      const seen = new Map<number, number>();
      for (let i = 0; i < d.length; i += 4) {
        const rgb = (d[i]! << 16) | (d[i + 1]! << 8) | d[i + 2]!;
        seen.set(rgb, (seen.get(rgb) ?? 0) + 1);
      }
      const grey = [...seen.entries()].sort((a, b) => b[1] - a[1])[0]![0];
      const [gr, gg, gb] = [grey >> 16, (grey >> 8) & 255, grey & 255];
      let inside = 0,
        outside = 0;
      for (let i = 0; i < d.length; i += 4) {
        if (Math.abs(d[i]! - gr) + Math.abs(d[i + 1]! - gg) + Math.abs(d[i + 2]! - gb) <= 40) continue;
        const p = i / 4,
          x = (x0! + (p % (x1! - x0!))) / k,
          y = (y0! + Math.floor(p / (x1! - x0!))) / k;
        if (x >= bounds.left - 3 && x <= bounds.right + 3 && y >= bounds.top - 3 && y <= bounds.bottom + 3) inside++;
        else outside++;
      }
      return { inside, outside };
    },
    { b64: png.toString('base64'), image, bounds },
  );
}

/** The screen view's picture of the model, against the box its bounding box `{ lo, hi }` projects to by the reference. */
async function screenModelInBounds(app: Page, { lo, hi }: Box): Promise<{ inside: number; outside: number }> {
  const s = (await app.evaluate(() => window.pipeline.getState())) as unknown as StateLike;
  const corners = [0, 1, 2, 3, 4, 5, 6, 7].map(
    (k) => referenceTrace(s, [k & 1 ? hi[0]! : lo[0]!, k & 2 ? hi[1]! : lo[1]!, k & 4 ? hi[2]! : lo[2]!]).screen,
  );
  expect(
    corners.every((c) => c !== null),
    'the bounding box lies in front of the eye',
  ).toBe(true);
  const cx = corners.map((c) => c![0]!),
    cy = corners.map((c) => c![1]!);
  return screenPixelsInBounds(app, {
    x0: Math.min(...cx),
    y0: Math.min(...cy),
    x1: Math.max(...cx),
    y1: Math.max(...cy),
  });
}

/**
 * One of the five 3D views, measured: where the model's own colours are drawn, and where its bounding box's corners
 * go by the reference (gl-matrix: the space's coordinates of each corner), then through the view's observer (the map
 * the drawing carries in data-observer-from-space). A pixel is the model's when it and its four neighbours have one
 * of the colours the model's shader gives its faces (src/render/modelMaterial.ts: the face's colour, darker at the
 * back, in clip space the w ramp shaded by it, ghosted outside the volume), so the anti-aliased edges of lines never
 * count. Counts the model's pixels inside the corners' box (with 3 px to spare) and outside it.
 */
async function modelInBounds(
  app: Page,
  { lo, hi }: Box,
  colours: Colours,
  space: Exclude<Space, 'screen'>,
): Promise<{ inside: number; outside: number; area: number }> {
  const s = (await app.evaluate(() => window.pipeline.getState())) as unknown as StateLike;
  expect(await app.evaluate(() => window.pipeline.getSession().morph), 'the clip view shows clip coordinates').toBe(0);
  const el = surface(app, space);
  const rect = (await el.boundingBox())!;
  const observer = (await el.getAttribute('data-observer-from-space'))!.split(' ').map(Number);
  expect(observer).toHaveLength(16);
  const corners = [0, 1, 2, 3, 4, 5, 6, 7].map((k) => {
    const t = referenceTrace(s, [k & 1 ? hi[0]! : lo[0]!, k & 2 ? hi[1]! : lo[1]!, k & 4 ? hi[2]! : lo[2]!]);
    const at = space === 'ndc' ? t.ndc : t[space].slice(0, 3);
    expect(at, 'the bounding box lies in front of the eye').not.toBeNull();
    const q = vec4.transformMat4(vec4.create(), [at![0]!, at![1]!, at![2]!, 1], observer as unknown as mat4);
    expect(q[3], 'the corner lies in front of the observer').toBeGreaterThan(0);
    return [rect.x + ((q[0]! / q[3]! + 1) / 2) * rect.width, rect.y + ((1 - q[1]! / q[3]!) / 2) * rect.height];
  });
  const bounds = {
    left: Math.min(...corners.map((c) => c[0]!)),
    right: Math.max(...corners.map((c) => c[0]!)),
    top: Math.min(...corners.map((c) => c[1]!)),
    bottom: Math.max(...corners.map((c) => c[1]!)),
  };
  const hide = await app.addStyleTag({ content: '.view-labels { visibility: hidden !important; }' });
  await settle(app);
  const png = await app.screenshot();
  await hide.evaluate((e) => (e as HTMLElement).remove());
  const mode = space === 'clip' ? 'clip' : space === 'ndc' ? 'ndc' : 'plain';
  return app.evaluate(
    async ({ b64, rect, bounds, colours, mode, margin }) => {
      const bmp = await createImageBitmap(await (await fetch(`data:image/png;base64,${b64}`)).blob());
      const g = new OffscreenCanvas(bmp.width, bmp.height).getContext('2d')!;
      g.drawImage(bmp, 0, 0);
      const k = bmp.width / innerWidth;
      const [x0, y0, x1, y1] = [rect.x + 2, rect.y + 2, rect.x + rect.width - 2, rect.y + rect.height - 2].map((v) =>
        Math.round(v * k),
      ) as [number, number, number, number];
      const w = x1 - x0,
        h = y1 - y0;
      const d = g.getImageData(x0, y0, w, h).data;
      const bg = [d[0]!, d[1]!, d[2]!].map((v) => v / 255);
      // The model's colours, every one marked with 3 levels to spare on each channel in a table of all 2^24.
      const table = new Uint8Array(1 << 24);
      const mark = (c: number[]) => {
        const [r, gg, b] = c.map((v) => Math.round(v * 255));
        for (let i = -3; i <= 3; i++)
          for (let j = -3; j <= 3; j++)
            for (let l = -3; l <= 3; l++) {
              const R = r! + i,
                G = gg! + j,
                B = b! + l;
              if (R >= 0 && R < 256 && G >= 0 && G < 256 && B >= 0 && B < 256) table[(R << 16) | (G << 8) | B] = 1;
            }
      };
      const ramp = (t: number) => {
        const a = [0.99, 0.76, 0.17],
          b = [0.86, 0.25, 0.36],
          c = [0.27, 0.12, 0.55];
        return t < 0.5 ? a.map((v, i) => v + (b[i]! - v) * t * 2) : b.map((v, i) => v + (c[i]! - v) * (t * 2 - 1));
      };
      const scale = (c: number[], f: number) => c.map((v) => v * f);
      const ghost = (c: number[]) => c.map((v, i) => v + (bg[i]! - v) * 0.7);
      const finish = (c: number[]) => {
        for (const f of [1, 0.55]) {
          mark(scale(c, f));
          if (mode !== 'plain') mark(ghost(scale(c, f)));
        }
      };
      const shades = colours.shell
        ? Array.from({ length: 65 }, (_, i) => 0.69 + (0.22 * i) / 64)
        : colours.flat.map((c) => 0.6 + 0.4 * (c[0]! + c[1]! + c[2]!) * 0.33);
      if (mode === 'clip')
        for (const shade of shades) for (let i = 0; i <= 512; i++) finish(scale(ramp(i / 512), shade));
      else if (colours.shell)
        for (let i = 0; i <= 180; i++)
          for (let j = 0; j < 360; j++) {
            const th = (Math.PI * i) / 180,
              ph = (Math.PI * j) / 180;
            finish([Math.sin(th) * Math.cos(ph), Math.cos(th), Math.sin(th) * Math.sin(ph)].map((n) => 0.5 + 0.45 * n));
          }
      else for (const c of colours.flat) for (const f of colours.checker ? [0.92, 0.3] : [1]) finish(scale(c, f));
      const isModel = (x: number, y: number) => {
        const i = 4 * (y * w + x);
        return table[(d[i]! << 16) | (d[i + 1]! << 8) | d[i + 2]!] === 1;
      };
      let inside = 0,
        outside = 0;
      for (let y = 1; y < h - 1; y++)
        for (let x = 1; x < w - 1; x++) {
          if (!(isModel(x, y) && isModel(x - 1, y) && isModel(x + 1, y) && isModel(x, y - 1) && isModel(x, y + 1)))
            continue;
          const px = (x0 + x) / k,
            py = (y0 + y) / k;
          if (
            px >= bounds.left - margin &&
            px <= bounds.right + margin &&
            py >= bounds.top - margin &&
            py <= bounds.bottom + margin
          )
            inside++;
          else outside++;
        }
      // (In device pixels, as the counts.)
      return { inside, outside, area: (bounds.right - bounds.left) * (bounds.bottom - bounds.top) * k * k };
    },
    // A point model's dots are 9 px across (--view-dot), centred on their vertices.
    { b64: png.toString('base64'), rect, bounds, colours, mode, margin: colours.dots ? 3 + 5 : 3 },
  );
}

/**
 * In every view, the model (`name` in the messages) is drawn inside its bounding box's projection, with enough of
 * its own pixels to be seen: the screen view's camera image by its axis ticks, the five 3D views by their observers.
 */
export async function drawnWhereItBelongs(app: Page, name: string, box: Box, colours: Colours): Promise<void> {
  const image = await screenModelInBounds(app, box);
  expect(
    image.outside,
    `${name} in screen: pixels of the model outside its projected bounding box (${image.inside} inside)`,
  ).toBeLessThanOrEqual(2);
  expect(image.inside, `${name}: the model's pixels in the screen view`).toBeGreaterThan(100);
  for (const space of ['object', 'world', 'view', 'clip', 'ndc'] as const) {
    const placed = await modelInBounds(app, box, colours, space);
    expect(
      placed.outside,
      `${name} in ${space}: pixels of the model outside its projected bounding box (${placed.inside} inside)`,
    ).toBeLessThanOrEqual(2);
    // A part of the box's picture: small in the clip view, where the volume is large; the teapot's many small faces
    // leave few inner pixels, and a small tetrahedron in the world view lies mostly under the gizmo.
    expect(placed.inside, `${name} in ${space}: the model's pixels`).toBeGreaterThan(Math.max(8, 0.005 * placed.area));
  }
}
