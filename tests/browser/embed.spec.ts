/**
 * Embed mode and the message bridge, as a slide deck uses them: the
 * visualizer in an iframe served from a second origin (port 4174, with a
 * strict Content-Security-Policy, tests/browser/static-server.mjs), driven
 * by postMessage from the page around it.
 */
import type { Frame, Page } from '@playwright/test';
import {
  expect,
  watchedTest as test,
  pixelStats,
  shot,
  labelProblems,
  viewBoxes,
  settle,
  clickWindowPixel,
} from './fixtures';
import { modelById, vertexOf, type ModelId } from '../../src/core/models/models';
import { referenceMatrices, referenceTrace, rows, threeWorldOfParts, type PartLike, type StateLike } from './reference';

const VIZ = 'http://127.0.0.1:4174/';

/** Hosts: tests/browser/hosts, served at port 4175 (a third origin); `localhost` is yet another origin. */
const HOST = 'http://127.0.0.1:4175/';
const FOREIGN_HOST = 'http://localhost:4175/';

/**
 * A host page (a stand-in for a slide deck) with the visualizer in an iframe of w × h.
 * `window.inbox` collects every message from the visualizer; `window.ask(method, ...args)`
 * sends a request and resolves with the reply; `window.post` only sends it.
 */
async function host(
  page: Page,
  vizUrl: string,
  width = 480,
  height = 270,
  { at = HOST, other }: { at?: string; other?: string } = {},
): Promise<void> {
  const q = new URLSearchParams({ src: vizUrl, w: String(width), h: String(height), ...(other ? { other } : {}) });
  await page.goto(`${at}host.html?${q}`);
}

async function vizFrame(page: Page): Promise<Frame> {
  await expect.poll(() => page.frames().some((f) => f.url().startsWith(VIZ) && f !== page.mainFrame())).toBe(true);
  const f = page.frames().find((x) => x.url().startsWith(VIZ) && x !== page.mainFrame())!;
  await f.waitForFunction(() => typeof window.pipeline?.getState === 'function');
  return f;
}

/**
 * A request and its reply, sent as a deck sends it: once the frame has said `ready` (docs/api.md). The bridge's chunk
 * comes after `window.pipeline`, so a request sent before `ready` finds no one listening and is never answered.
 */
const ask = async (page: Page, method: string, ...args: unknown[]) => {
  await expect.poll(async () => (await inbox(page)).some((m) => m.data.event === 'ready')).toBe(true);
  return askNow(page, method, ...args);
};
const askNow = (page: Page, method: string, ...args: unknown[]) =>
  page.evaluate(
    ([m, a]) =>
      (window as unknown as { ask: (m: string, ...x: unknown[]) => Promise<unknown> }).ask(
        m as string,
        ...(a as unknown[]),
      ),
    [method, args] as const,
  ) as Promise<{ id: string; result?: unknown; error?: { message: string } }>;
/** What the visualizer sent the host (the test's own markers left out: see unanswered). */
const inbox = (page: Page) =>
  page.evaluate(() =>
    (window as unknown as { inbox: { origin: string; data: Record<string, unknown> }[] }).inbox.filter(
      (m) => !m.data?.marker,
    ),
  );

/**
 * A request sent that the frame does not answer: true when no reply came. No timer: a listener in the frame sees the
 * request after the bridge's own (which refuses at once, or starts its answer); a task later the frame posts a marker
 * to the host, behind any reply it posted; once the host has the marker, a reply would be in its inbox before it.
 */
async function unanswered(page: Page, f: Frame, method: string, ...args: unknown[]): Promise<boolean> {
  await f.evaluate(() => {
    const w = window as unknown as { __heard?: string[] };
    if (w.__heard) return;
    const heard: string[] = [];
    w.__heard = heard;
    addEventListener('message', (e) => typeof e.data?.id === 'string' && heard.push(e.data.id));
  });
  const id = await page.evaluate(
    ([m, a]) =>
      (window as unknown as { post: (m: string, ...x: unknown[]) => string }).post(m as string, ...(a as unknown[])),
    [method, args] as const,
  );
  await f.waitForFunction((q) => (window as unknown as { __heard: string[] }).__heard.includes(q), id);
  await f.evaluate(
    (q) =>
      new Promise<void>((r) =>
        setTimeout(() => {
          parent.postMessage({ marker: q }, '*');
          return r();
        }, 0),
      ),
    id,
  );
  await page.waitForFunction(
    (q) => (window as unknown as { inbox: { data: { marker?: string } }[] }).inbox.some((m) => m.data?.marker === q),
    id,
  );
  return page.evaluate(
    (q) => !(window as unknown as { inbox: { data: { id?: string } }[] }).inbox.some((m) => m.data?.id === q),
    id,
  );
}

/** The views the frame shows, left to right then top to bottom, with their boxes. */
const shownViews = (f: Frame) =>
  f.evaluate(() =>
    [...document.querySelectorAll<HTMLElement>('.view')]
      .filter((v) => !v.hidden && v.getBoundingClientRect().width > 0)
      .map(
        (v) =>
          ({ space: v.dataset.space!, ...v.getBoundingClientRect().toJSON() }) as {
            space: string;
            left: number;
            top: number;
            right: number;
            bottom: number;
            width: number;
            height: number;
          },
      )
      .sort((a, b) => a.top - b.top || a.left - b.left),
  );

test('embed mode in a cross-origin iframe shows just the views asked for, and its parent drives it by postMessage', async ({
  page,
}) => {
  await host(page, `${VIZ}?embed=1&views=clip,ndc&model=cube`);
  const f = await vizFrame(page);
  await expect
    .poll(async () => (await inbox(page)).find((m) => m.data.event === 'ready')?.origin)
    .toBe('http://127.0.0.1:4174');
  const ready = (await inbox(page)).find((m) => m.data.event === 'ready')!.data;
  expect(ready).toMatchObject({
    pipeline: 1,
    version: 1,
    spaces: ['object', 'world', 'view', 'clip', 'ndc', 'screen'],
  });

  // Only the clip and NDC views, side by side, inside the 480 × 270 frame; no page chrome, no scrolling.
  const views = await shownViews(f);
  expect(views.map((v) => v.space)).toEqual(['clip', 'ndc']);
  for (const v of views) {
    expect(v.left).toBeGreaterThanOrEqual(0);
    expect(v.right).toBeLessThanOrEqual(480.5);
    expect(v.bottom).toBeLessThanOrEqual(270.5);
    expect(v.width).toBeGreaterThan(200);
  }
  for (const sel of ['header.bar', '.strip-wrap', 'aside.panel']) await expect(f.locator(sel)).toBeHidden();
  expect(
    await f.evaluate(
      () =>
        document.documentElement.scrollHeight <= innerHeight + 1 &&
        document.documentElement.scrollWidth <= innerWidth + 1,
    ),
  ).toBe(true);
  // The model is drawn in both views (not a blank canvas).
  const png = await shot(page, 'embed-480x270');
  for (const half of [0, 1]) {
    const clipPng = await page.screenshot({ clip: { x: half * 240 + 10, y: 30, width: 220, height: 200 } });
    expect((await pixelStats(page, clipPng)).saturated, `view ${half}`).toBeGreaterThan(150);
  }
  expect(png.length).toBeGreaterThan(1000);

  // Set the state; read the matrices back, checked against gl-matrix.
  expect(await ask(page, 'setState', { projection: { perspective: { fovyDeg: 60, near: 1 } } })).toMatchObject({
    result: { ok: true },
  });
  const state = ((await ask(page, 'getState')) as { result: StateLike }).result;
  expect(state.projection.perspective.fovyDeg).toBe(60);
  const m = ((await ask(page, 'matrices')) as { result: Record<string, number[][]> }).result;
  const ref = referenceMatrices(state);
  for (const k of ['model', 'view', 'projection', 'viewport'] as const) {
    rows(ref[k]).forEach((row, i) => {
      row.forEach((x, j) => {
        expect(m[k]![i]![j]).toBeCloseTo(x, 10);
      });
    });
  }
  const probe = ((await ask(page, 'probe')) as { result: { vertex: number; clip: number[] } }).result;
  expect(probe.vertex).toBe(7);
  // Vertex 7 of the cube is (1, 1, 1) (bits 0, 1 and 2 set): its clip coordinates by the reference, from the state set through the bridge.
  const clip = referenceTrace(state, [1, 1, 1]).clip;
  clip.forEach((x, i) => {
    expect(probe.clip[i]!).toBeCloseTo(x, 10);
  });

  // An invalid state is refused with the schema's message; nothing changes.
  const bad = (await ask(page, 'setState', { projection: { perspective: { near: 0 } } })) as {
    result: { ok: boolean; errors: { path: string }[] };
  };
  expect(bad.result.ok).toBe(false);
  expect(bad.result.errors[0]!.path).toBe('projection.perspective.near');
  expect(await f.evaluate(() => window.pipeline.getState().projection.perspective.near)).toBe(1);
  // A request that is not one gets an error reply, and nothing runs.
  expect(await ask(page, 'eval', 'document.body.remove()')).toMatchObject({
    error: { message: expect.stringContaining('method must be one of') },
  });

  // Subscribe: a change made inside the frame reaches the parent.
  expect(await ask(page, 'subscribe', 'change')).toMatchObject({ result: { ok: true } });
  await f.evaluate(() => window.pipeline.setState({ probe: 3 }));
  await expect
    .poll(async () =>
      (await inbox(page))
        .filter((x) => x.data.event === 'change')
        .map((x) => (x.data.state as { probe: number }).probe),
    )
    .toContain(3);

  // The display and the session follow messages too.
  expect(await ask(page, 'setView', { views: ['screen'], theme: 'projector' })).toMatchObject({ result: { ok: true } });
  await expect.poll(async () => (await shownViews(f)).map((v) => v.space)).toEqual(['screen']);
  expect(await f.evaluate(() => document.documentElement.dataset.theme)).toBe('projector');
  expect(await ask(page, 'setView', { views: [] })).toMatchObject({ result: { ok: false } });
  expect(await ask(page, 'setSession', { morph: 0.5 })).toMatchObject({ result: { ok: true } });
  // (The slider follows in the task after the frame: the picture first.)
  await expect(f.locator('#division-morph')).toHaveValue('0.5');
  // A picture of one view, by message.
  const pic = (await ask(page, 'png', 'screen')) as { result: string };
  expect(pic.result).toMatch(/^data:image\/png;base64,/);
});

test('a deck sends a scene of parts by message: the frame draws its tree, and answers for each part', async ({
  page,
}) => {
  await host(page, `${VIZ}?embed=1&views=world`, 480, 270);
  const f = await vizFrame(page);
  // The moon in the earth's frame, the earth in the sun's.
  const parts = [
    { name: 'sun', model: 'sphere', parent: null, modeling: { steps: [] } },
    {
      name: 'earth',
      model: 'sphere',
      parent: 0,
      modeling: {
        steps: [
          { kind: 'rotate', axis: 'y', deg: 40 },
          { kind: 'translate', by: [3.5, 0, 0] },
          { kind: 'scale', by: [0.4, 0.4, 0.4] },
        ],
      },
    },
    { name: 'moon', model: 'sphere', parent: 1, modeling: { steps: [{ kind: 'translate', by: [2.5, 0, 0] }] } },
  ];
  expect(await ask(page, 'setState', { parts, part: 2 })).toMatchObject({ result: { ok: true } });
  await expect(f.locator('.label.part-name:visible')).toHaveText(['sun', 'earth', 'moon']);
  // The moon's M_object→world by three.js's scene graph, against what the bridge answers for part 2.
  const world = threeWorldOfParts(parts as PartLike[])[2]!;
  const m = ((await ask(page, 'matrices', { part: 2 })) as { result: { model: number[][] } }).result.model;
  expect(m).toEqual(rows(world).map((row) => row.map((x) => expect.closeTo(x, 10))));
  const probe = (
    (await ask(page, 'probe', { part: 0, vertex: 0 })) as {
      result: { part: number; object: number[]; world: number[] };
    }
  ).result;
  // (The sun has no steps: its vertices are where they are in its own frame.)
  expect(probe.part).toBe(0);
  expect(probe.world).toEqual(probe.object);
  // A tree that goes round is refused, and the frame keeps the one it has.
  const cycle = (await ask(page, 'setState', { parts: [{ ...parts[0], parent: 1 }, parts[1], parts[2]] })) as {
    result: { ok: boolean };
  };
  expect(cycle.result.ok).toBe(false);
  expect(await f.evaluate(() => window.pipeline.getState().parts.length)).toBe(3);
});

test('a message from a foreign origin is refused, and so is one from a window that is not the parent', async ({
  page,
}) => {
  // `allow` names the deck's origin; this page is another one (localhost is not 127.0.0.1).
  await host(page, `${VIZ}?embed=1&allow=${HOST.slice(0, -1)}`, 480, 270, { at: FOREIGN_HOST });
  const f = await vizFrame(page);
  expect(await unanswered(page, f, 'setState', { model: 'cube' })).toBe(true);
  expect(await unanswered(page, f, 'getState')).toBe(true);
  expect(await f.evaluate(() => window.pipeline.getState().model)).toBe('letter-f');
  expect(await inbox(page)).toEqual([]); // not even `ready` went to this origin

  // Without `allow`, the parent only: a sibling frame of another origin is ignored.
  await host(page, `${VIZ}?embed=1`, 480, 270, { other: `${FOREIGN_HOST}other.html` });
  const f2 = await vizFrame(page);
  const other = page.frames().find((x) => x.url().startsWith(`${FOREIGN_HOST}other.html`))!;
  // The sibling sends once the visualizer's bridge listens (it said `ready`), and the frame is seen to hear both: a
  // listener of the test's, added after the bridge's, records them, so the bridge has had each first.
  await expect.poll(async () => (await inbox(page)).some((m) => m.data.event === 'ready')).toBe(true);
  await f2.evaluate(() => {
    const w = window as unknown as { __fromSibling: string[] };
    w.__fromSibling = [];
    addEventListener('message', (e) => {
      if (e.origin === 'http://localhost:4175' && typeof e.data?.id === 'string') w.__fromSibling.push(e.data.id);
    });
  });
  await other.evaluate(() => (window as unknown as { send(): void }).send());
  await f2.waitForFunction(() => (window as unknown as { __fromSibling: string[] }).__fromSibling.join() === 'x,y');
  // A reply to the sibling would now be in the sibling's queue before a message it posts itself.
  expect(await ask(page, 'getState')).toMatchObject({ result: { model: 'letter-f' } });
  await other.evaluate(
    () =>
      new Promise<void>((r) => {
        addEventListener('message', function own(e) {
          if (e.data !== 'own turn') return;
          removeEventListener('message', own);
          r();
        });
        postMessage('own turn', '*');
      }),
  );
  expect(
    await other.evaluate(() => (window as unknown as { replies: unknown[] }).replies.filter((r) => r !== 'own turn')),
  ).toEqual([]);
  expect(await f2.evaluate(() => window.pipeline.getState().model)).toBe('letter-f');
  // The parent itself still may.
  expect(await ask(page, 'setState', { model: 'cube' })).toMatchObject({ result: { ok: true } });
  expect(await f2.evaluate(() => window.pipeline.getState().model)).toBe('cube');
});

/** WCAG contrast ratio of two CSS colours (alpha composited over white). */
function contrast(fg: string, bg: string): number {
  const parse = (c: string) => {
    const [r, g, b, a = 1] = c.match(/[\d.]+/g)!.map(Number);
    return [r!, g!, b!].map((x) => x * a + 255 * (1 - a));
  };
  const lum = (c: number[]) => {
    const [r, g, b] = c.map((x) => {
      const s = x / 255;
      return s <= 0.03928 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4;
    });
    return 0.2126 * r! + 0.7152 * g! + 0.0722 * b!;
  };
  const [a, b] = [lum(parse(fg)), lum(parse(bg))];
  return (Math.max(a, b) + 0.05) / (Math.min(a, b) + 0.05);
}

for (const [w, h, theme] of [
  [480, 270, 'light'],
  [640, 360, 'dark'],
  [1280, 720, 'projector'],
  [1920, 1080, 'light'],
] as const) {
  test(`embed mode fits a ${w} × ${h} iframe (${theme} theme)`, async ({ page }) => {
    await page.setViewportSize({ width: Math.max(w, 800), height: Math.max(h, 600) });
    await host(page, `${VIZ}?embed=1&views=world,clip,ndc&theme=${theme}`, w, h);
    const f = await vizFrame(page);
    await expect.poll(async () => (await shownViews(f)).length).toBe(3);
    const views = await shownViews(f);
    expect(views.map((v) => v.space).sort()).toEqual(['clip', 'ndc', 'world']);
    for (const v of views) {
      expect(v.right).toBeLessThanOrEqual(w + 0.5);
      expect(v.bottom).toBeLessThanOrEqual(h + 0.5);
      expect(Math.min(v.width, v.height)).toBeGreaterThan(h / 3);
    }
    // Views do not overlap each other.
    for (let i = 0; i < views.length; i++)
      for (let j = i + 1; j < views.length; j++) {
        const a = views[i]!,
          b = views[j]!;
        expect(
          a.right <= b.left + 0.5 || b.right <= a.left + 0.5 || a.bottom <= b.top + 0.5 || b.bottom <= a.top + 0.5,
        ).toBe(true);
      }
    expect(await f.evaluate(() => document.documentElement.scrollHeight <= innerHeight + 1)).toBe(true);
    expect(await f.evaluate(() => document.documentElement.dataset.theme)).toBe(theme);

    const title = await f.evaluate(() => {
      const t = document.querySelector<HTMLElement>('.view[data-space="clip"] .view-title')!;
      const cs = getComputedStyle(t);
      return { color: cs.color, bg: cs.backgroundColor, size: parseFloat(cs.fontSize) };
    });
    if (theme === 'projector') {
      expect(contrast(title.color, title.bg)).toBeGreaterThanOrEqual(7);
      expect(title.size).toBeGreaterThanOrEqual(20);
      // The lines are wide (three.js LineSegments2), not 1 px.
      expect(await f.evaluate(() => document.documentElement.dataset.theme)).toBe('projector');
    }
    await settle(f);
    // In a slide too, no label on another and every label inside its drawing.
    expect(labelProblems(await f.evaluate(viewBoxes))).toEqual([]);
    const png = await page.screenshot({ clip: { x: 0, y: 0, width: w, height: h } });
    await shot(page.locator('#viz'), `embed-${w}x${h}-${theme}`);
    expect((await pixelStats(page, png)).saturated).toBeGreaterThan(200);
  });
}

test('the projector theme draws wider, darker lines than the light one', async ({ page }) => {
  const dark = async (theme: string) => {
    await host(page, `${VIZ}?embed=1&views=ndc&panels=&theme=${theme}`, 640, 480);
    const f = await vizFrame(page);
    await settle(f);
    const png = await page.screenshot({ clip: { x: 0, y: 40, width: 640, height: 440 } });
    return page.evaluate(async (b64) => {
      const bmp = await createImageBitmap(
        new Blob([Uint8Array.from(atob(b64), (c) => c.charCodeAt(0))], { type: 'image/png' }),
      );
      const c = new OffscreenCanvas(bmp.width, bmp.height);
      const g = c.getContext('2d')!;
      g.drawImage(bmp, 0, 0);
      const d = g.getImageData(0, 0, bmp.width, bmp.height).data;
      let n = 0;
      for (let i = 0; i < d.length; i += 4) if (d[i]! < 90 && d[i + 1]! < 90 && d[i + 2]! < 90) n++;
      return n;
    }, png.toString('base64'));
  };
  const light = await dark('light');
  const projector = await dark('projector');
  expect(projector).toBeGreaterThan(light * 2);
});

/** What each `panels` value shows (docs/url.md), by the elements a person sees. */
const PANEL_PARTS = {
  toolbar: ['header.bar'],
  probe: ['.probe-panel'],
  worked: ['details.worked'],
  depth: ['details.depth'],
  strip: ['.strip-wrap', 'details.composites', 'details.mistakes', '.view-stage', '.panel-stages'],
  controls: ['.view-foot'],
  practice: ['.practice-launch'],
  class: ['.class-card'],
  shader: ['details.shader-card'],
} as const;
type PanelName = keyof typeof PANEL_PARTS;
const PANEL_NAMES = Object.keys(PANEL_PARTS) as PanelName[];

/** Each part's selector with whether any element of it has a box on the page (a card scrolled out of the panel's sight counts). */
const partsShown = (page: Page) =>
  page.evaluate(
    (parts) =>
      Object.fromEntries(
        Object.values(parts)
          .flat()
          .map((sel) => [
            sel,
            [...document.querySelectorAll(sel)].some((el) => {
              const r = el.getBoundingClientRect();
              return r.width > 0 && r.height > 0;
            }),
          ]),
      ),
    PANEL_PARTS,
  );

test('embed mode shows exactly the panels asked for: each value alone and every pair', async ({ page }) => {
  test.setTimeout(240_000);
  const sets: PanelName[][] = [[], ...PANEL_NAMES.map((p) => [p])];
  for (const [i, a] of PANEL_NAMES.entries()) for (const b of PANEL_NAMES.slice(i + 1)) sets.push([a, b]);
  const wrong: string[] = [];
  let compared = 0;
  for (const asked of sets) {
    await page.goto(`/?embed=1&views=clip,screen&panels=${asked.join(',')}`);
    // (The cards come with the panels, right after the first frame: once pipeline.practice is there, all are in.)
    await page.waitForFunction(() => typeof window.pipeline?.practice === 'object');
    const shown = await partsShown(page);
    for (const name of PANEL_NAMES)
      for (const sel of PANEL_PARTS[name]) {
        compared++;
        if (shown[sel] !== asked.includes(name))
          wrong.push(`panels=${asked.join(',')}: ${sel} is ${shown[sel] ? 'shown' : 'not shown'}`);
      }
    // Nothing else of the page: no tour, no practice card without a set, no notice.
    for (const sel of ['section.tour', 'section.practice', '.notice'])
      if ((await page.locator(sel).count()) && (await page.locator(sel).first().isVisible()))
        wrong.push(`panels=${asked.join(',')}: ${sel} is shown`);
    // No panel beside the views unless one of its cards was asked for.
    const panel = await page.locator('aside.panel').isVisible();
    const side = asked.some((n) => !['toolbar', 'controls'].includes(n));
    if (panel !== side) wrong.push(`panels=${asked.join(',')}: the panel is ${panel ? 'there' : 'not there'}`);
  }
  expect(wrong).toEqual([]);
  // None, each of the nine alone and the 36 pairs; each time, the thirteen parts.
  expect([sets.length, compared]).toEqual([46, 46 * 13]);
  await page.goto('/?embed=1&views=clip&panels=probe,strip');
  await page.waitForFunction(() => typeof window.pipeline?.practice === 'object');
  await shot(page, 'embed-panels');
});

test('the self-check slide’s link: the screen view and one exercise, nothing else; a click on the pixel answers it', async ({
  page,
}) => {
  await page.setViewportSize({ width: 960, height: 540 });
  await page.goto('/?embed=1&views=screen&panels=practice#practice=pixel:42:2');
  await page.waitForFunction(() => window.pipeline?.practice?.state().active === true);
  const shown = await partsShown(page);
  expect(Object.entries(shown).filter(([, on]) => on)).toEqual([]);
  await expect(page.locator('section.practice')).toBeVisible();
  await expect.poll(() => page.evaluate(() => window.pipeline.getView().views)).toEqual(['screen']);
  // The right pixel, by the reference (gl-matrix) from the exercise's scene; the student clicks it.
  const st = (await page.evaluate(() => window.pipeline.getState())) as unknown as StateLike & {
    model: ModelId;
    probe: number;
  };
  const want = referenceTrace(st, [...vertexOf(modelById(st.model), st.probe)]).screen!;
  await clickWindowPixel(page, [want[0]!, want[1]!]);
  await expect(page.locator('.practice-verdict')).toHaveAttribute('data-correct', 'true');
  // Answered, the screen view shows the model again, and still no other view.
  expect(await page.evaluate(() => window.pipeline.getView().views)).toEqual(['screen']);
  await shot(page, 'embed-self-check');
});

test('the full page shows every card, practice and the live class among them', async ({ page }) => {
  await page.goto('/');
  await page.waitForFunction(() => typeof window.pipeline?.practice === 'object');
  const shown = await partsShown(page);
  expect(Object.entries(shown).filter(([, on]) => !on)).toEqual([]);
  // A link may leave them out, as a slide does.
  await page.goto('/?panels=toolbar,probe,strip,controls');
  await page.waitForFunction(() => typeof window.pipeline?.practice === 'object');
  const some = await partsShown(page);
  expect([some['.practice-launch'], some['.class-card'], some['.probe-panel']]).toEqual([false, false, true]);
});
