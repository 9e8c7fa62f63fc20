/**
 * A long session: 1,000 mixed edits through the page as a student makes
 * them (typing in fields, slider steps, models, projections, conventions,
 * undo and redo, orbiting, resizing). The same edits through the API, in a
 * second page, must end in the same state; no console error on the way;
 * nothing replaced is kept (GPU buffers, textures, vertex arrays and
 * programs, and event listeners, counted as they are made and deleted); and
 * the JS heap after 1,000 edits is within 10 % of where it was after 100.
 *
 * The JS heap is measured from a heap snapshot: every object, array, string
 * and closure, without V8's compiled code. The code grows by about 1 MB over
 * such a session as the JIT optimises more functions (V8's InstructionStream
 * and its tables): that is the engine warming up, not the page keeping
 * anything. The whole used heap, code included, is printed too.
 */
import type { Page } from '@playwright/test';
import { test, expect, settle, ready, view, SPACES } from './fixtures';

const FIELDS = [
  'modeling-translation',
  'modeling-rotationDeg',
  'modeling-scale',
  'viewing-eye',
  'viewing-target',
] as const;
const MODELS = ['letter-f', 'cube', 'sphere', 'plane', 'points'] as const;
const KINDS = ['perspective', 'orthographic', 'frustum'] as const;
const APIS = ['opengl', 'direct3d', 'vulkan', 'metal', 'webgpu'] as const;

type Edit =
  | { kind: 'field'; field: (typeof FIELDS)[number]; axis: 0 | 1 | 2; value: number }
  | { kind: 'model'; model: (typeof MODELS)[number] }
  | { kind: 'projection'; to: (typeof KINDS)[number] }
  | { kind: 'api'; api: (typeof APIS)[number] }
  | { kind: 'undo' | 'redo' | 'orbit' | 'resize' | 'slider' };

/** A seeded sequence (mulberry32), so a failure can be replayed. */
function edits(n: number, seed: number): Edit[] {
  let a = seed;
  const rnd = () => {
    a = (a + 0x6d2b79f5) | 0;
    let t = Math.imul(a ^ (a >>> 15), 1 | a);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  const pick = <T>(xs: readonly T[]) => xs[Math.floor(rnd() * xs.length)]!;
  return Array.from({ length: n }, (): Edit => {
    const r = rnd();
    if (r < 0.4)
      return {
        kind: 'field',
        field: pick(FIELDS),
        axis: pick([0, 1, 2] as const),
        value: Math.round((rnd() * 4 - 1) * 100) / 100,
      };
    if (r < 0.5) return { kind: 'slider' };
    if (r < 0.58) return { kind: 'model', model: pick(MODELS) };
    if (r < 0.66) return { kind: 'projection', to: pick(KINDS) };
    if (r < 0.72) return { kind: 'api', api: pick(APIS) };
    if (r < 0.82) return { kind: 'undo' };
    if (r < 0.88) return { kind: 'redo' };
    if (r < 0.95) return { kind: 'orbit' };
    return { kind: 'resize' };
  });
}

async function byPage(page: Page, e: Edit, k: number): Promise<void> {
  switch (e.kind) {
    case 'field': {
      const c = 'xyz'[e.axis];
      // The modeling stage's fields are its five steps' (T, Rx, Ry, Rz, S).
      const id =
        e.field === 'modeling-translation'
          ? `modeling-step-0-t-${c}`
          : e.field === 'modeling-scale'
            ? `modeling-step-4-s-${c}`
            : e.field === 'modeling-rotationDeg'
              ? `modeling-step-${e.axis + 1}-deg`
              : `${e.field}-${c}`;
      const input = page.locator(`#${id}`);
      // Typed as a person types, without waiting for the page to stand still: into the field, all of it
      // selected, the number, Enter. (Playwright's fill selects, then focuses: where the panel had written the
      // field while it was not focused, Chrome put the caret at the end on focus, and the number was appended.)
      await input.focus();
      await page.keyboard.press('Control+A');
      await page.keyboard.type(String(e.value));
      await page.keyboard.press('Enter');
      return;
    }
    case 'slider': {
      // The first slider of the modeling stage (t x), one step up by keyboard.
      const s = page.locator('.stage[data-stage="modeling"] input.param-slider').first();
      await s.focus();
      await page.keyboard.press('ArrowRight');
      return;
    }
    case 'model':
      return void (await page.locator('#model-select').selectOption(e.model, { force: true }));
    case 'projection':
      // A click lands where the radio is: the panel's cards above it change height as the last edit's
      // panels update, so wait for the page to stand still and for the radio to be there (no force).
      await settle(page);
      return void (await page.locator(`#projection-kind-${e.to}`).check());
    case 'api':
      return void (await page.locator('#api-select').selectOption(e.api, { force: true }));
    case 'undo':
    case 'redo': {
      const b = page.getByRole('button', { name: e.kind === 'undo' ? /Undo/ : /Redo/ });
      if (await b.isEnabled()) await b.click({ force: true });
      return;
    }
    case 'orbit': {
      // (A field lower down may have scrolled the views away.)
      await view(page, 'object').scrollIntoViewIfNeeded();
      const box = (await view(page, 'object').boundingBox())!;
      await page.mouse.move(box.x + box.width * 0.3, box.y + box.height * 0.6);
      await page.mouse.down();
      await page.mouse.move(box.x + box.width * 0.6, box.y + box.height * 0.5);
      await page.mouse.up();
      return;
    }
    case 'resize':
      return void (await page.setViewportSize(k % 2 ? { width: 1024, height: 768 } : { width: 1280, height: 720 })); // the projector and the laptop
  }
}

/** The same edit through the API (window.pipeline), on the API page's own state. */
async function byApi(page: Page, e: Edit): Promise<void> {
  await page.evaluate((e) => {
    const p = window.pipeline;
    const doc = p.getState();
    // The modeling stage read as the API's old fields of its five steps (the API still takes them).
    const m = doc.modeling.steps as unknown as { by?: number[]; deg?: number }[];
    const s = {
      ...doc,
      modeling: { translation: m[0]!.by!, rotationDeg: [m[1]!.deg!, m[2]!.deg!, m[3]!.deg!], scale: m[4]!.by! },
    } as unknown as Record<string, Record<string, number[]>>;
    switch (e.kind) {
      case 'field': {
        const [stage, k] = e.field.split('-') as [string, string];
        const v = [...s[stage]![k]!];
        v[e.axis] = e.value;
        p.setState({ [stage]: { [k]: v, matrix: null } });
        return;
      }
      case 'slider': {
        const t = [...s.modeling!.translation!];
        // The range input snaps to min + k · step, then steps once; its value reads back as a short decimal.
        t[0] = Number(Math.min(10, -10 + (Math.round((t[0]! + 10) / 0.05) + 1) * 0.05).toFixed(6));
        p.setState({ modeling: { translation: t, matrix: null } });
        return;
      }
      case 'model':
        return void p.setState({ model: e.model });
      case 'projection':
        return void p.setState({ projection: { kind: e.to, matrix: null } });
      case 'api':
        return void p.setState({ api: e.api, depth: { range: e.api === 'opengl' ? 'NO' : 'ZO' } });
      case 'undo':
        return void p.undo();
      case 'redo':
        return void p.redo();
    }
  }, e);
}

/** Init script: how many GPU objects and event listeners are alive (made and not deleted), in window.__live. */
function countLive(): void {
  type Live = Record<'buffers' | 'textures' | 'vertexArrays' | 'programs' | 'listeners', number>;
  const live: Live = { buffers: 0, textures: 0, vertexArrays: 0, programs: 0, listeners: 0 };
  (window as unknown as { __live: Live }).__live = live;
  const gl = WebGL2RenderingContext.prototype as unknown as Record<string, (...a: unknown[]) => unknown>;
  const pair = (make: string, drop: string, key: keyof Live) => {
    const m = gl[make]!,
      d = gl[drop]!;
    gl[make] = function (this: unknown, ...a: unknown[]) {
      live[key]++;
      return m.apply(this, a);
    };
    gl[drop] = function (this: unknown, x: unknown) {
      if (x) live[key]--;
      return d.call(this, x);
    };
  };
  pair('createBuffer', 'deleteBuffer', 'buffers');
  pair('createTexture', 'deleteTexture', 'textures');
  pair('createVertexArray', 'deleteVertexArray', 'vertexArrays');
  pair('createProgram', 'deleteProgram', 'programs');
  // A listener is one (target, type, capture, function); adding the same again is no new one.
  const held = new WeakMap<object, WeakMap<object, Set<string>>>();
  const key = (type: string, o: unknown) =>
    `${type}:${typeof o === 'boolean' ? o : Boolean((o as { capture?: boolean } | undefined)?.capture)}`;
  const add = EventTarget.prototype.addEventListener,
    remove = EventTarget.prototype.removeEventListener;
  EventTarget.prototype.addEventListener = function (this: EventTarget, type: string, fn: unknown, o?: unknown) {
    if ((fn && typeof fn === 'object') || typeof fn === 'function') {
      let byTarget = held.get(fn as object);
      if (!byTarget) {
        byTarget = new WeakMap();
        held.set(fn as object, byTarget);
      }
      let keys = byTarget.get(this);
      if (!keys) {
        keys = new Set();
        byTarget.set(this, keys);
      }
      if (!keys.has(key(type, o))) {
        keys.add(key(type, o));
        live.listeners++;
      }
    }
    return add.call(this, type, fn as EventListener, o as AddEventListenerOptions);
  } as typeof add;
  EventTarget.prototype.removeEventListener = function (this: EventTarget, type: string, fn: unknown, o?: unknown) {
    if (
      fn &&
      held
        .get(fn as object)
        ?.get(this)
        ?.delete(key(type, o))
    )
      live.listeners--;
    return remove.call(this, type, fn as EventListener, o as EventListenerOptions);
  } as typeof remove;
}

/** After two garbage collections: V8's used heap, and the heap snapshot's objects without compiled code (bytes). */
async function heap(page: Page): Promise<{ used: number; objects: number; code: number }> {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('HeapProfiler.collectGarbage');
  await cdp.send('HeapProfiler.collectGarbage');
  const { usedSize } = await cdp.send('Runtime.getHeapUsage');
  const chunks: string[] = [];
  cdp.on('HeapProfiler.addHeapSnapshotChunk', (e) => chunks.push(e.chunk));
  await cdp.send('HeapProfiler.takeHeapSnapshot', { reportProgress: false });
  await cdp.detach();
  const snap = JSON.parse(chunks.join('')) as {
    snapshot: { meta: { node_fields: string[]; node_types: [string[]] } };
    nodes: number[];
  };
  const fields = snap.snapshot.meta.node_fields,
    types = snap.snapshot.meta.node_types[0];
  const n = fields.length,
    type = fields.indexOf('type'),
    size = fields.indexOf('self_size');
  let objects = 0,
    code = 0;
  for (let i = 0; i < snap.nodes.length; i += n) {
    const t = types[snap.nodes[i + type]!];
    if (t === 'code') code += snap.nodes[i + size]!;
    else if (t !== 'native' && t !== 'synthetic') objects += snap.nodes[i + size]!; // (native: Blink's C++ objects, not the JS heap)
  }
  return { used: usedSize, objects, code };
}

/**
 * The same short tour in both pages, ending in the first scene, then what is alive in the page. Some things
 * are made the first time they are needed and kept for the next time (the cut faces when clipping first cuts
 * the model, a view's handles when it is first hovered): the tour needs each once, so that after it only
 * what was replaced and not deleted can differ between two counts.
 */
async function liveAfterTour(first: Record<string, unknown>, app: Page, apiPage: Page): Promise<unknown> {
  const tour: unknown[] = [
    ...MODELS.map((model) => ({ model })),
    ...KINDS.map((kind) => ({ projection: { kind } })),
    ...APIS.map((api) => ({ api, depth: { range: api === 'opengl' ? 'NO' : 'ZO' } })),
    // A cube around the eye, mirrored: clipping cuts it, and back faces show.
    {
      model: 'cube',
      modeling: { translation: [2.15, 1.84, 2.9], scale: [-0.36, 1.48, 0.23] },
      viewing: { eye: [2.5, 0.98, 1.71], target: [2.41, 0.07, -0.38] },
    },
    first,
  ];
  for (const scene of tour) {
    for (const p of [app, apiPage])
      expect(await p.evaluate((s) => window.pipeline.setState(s), scene)).toEqual({ ok: true });
    await settle(app);
  }
  // The same scene, with the world view's gizmo on all of T · R · S (no step chosen in the panel), as it was.
  await app.evaluate(() => window.pipeline.setSession({ steps: { selected: null } }));
  for (const s of SPACES) {
    await view(app, s).scrollIntoViewIfNeeded();
    const box = (await view(app, s).boundingBox())!;
    await app.mouse.move(box.x + 8, box.y + box.height - 8);
    await settle(app);
  }
  await app.mouse.move(1, 1);
  await settle(app);
  return app.evaluate(() => (window as unknown as { __live: unknown }).__live);
}

test.use({ viewport: { width: 1024, height: 768 } });

test('1,000 mixed edits: no error, the same state as through the API, nothing replaced is kept, and the heap levels off', async ({
  app,
  browser,
}) => {
  test.setTimeout(600_000);
  // Count what is made and deleted from the start.
  await app.addInitScript(countLive);
  await app.reload();
  await ready(app);
  // The edits use the panel's fields: open it (a 1024-wide projector starts with the views alone).
  await app.locator('button.panel-toggle[aria-expanded="false"]').click();
  const seq = edits(1000, 20261215);
  const first = (await app.evaluate(() => window.pipeline.getState())) as unknown as Record<string, unknown>;
  const apiPage = await browser.newPage({ viewport: { width: 640, height: 480 } }); // its views are not looked at: small is quicker
  await apiPage.goto('/?embed=1&views=screen&panels='); // (the same store; one view, no panels: quicker)
  await apiPage.waitForFunction(() => typeof window.pipeline?.getState === 'function');
  const mb = (b: number) => (b / 1e6).toFixed(2);
  let at100 = { used: 0, objects: 0, code: 0 },
    at500 = at100,
    live100: unknown = null;
  for (const [k, e] of seq.entries()) {
    await byPage(app, e, k);
    await byApi(apiPage, e);
    if (k % 50 === 49) {
      await settle(app);
      const [a, b] = await Promise.all([
        app.evaluate(() => window.pipeline.getState()),
        apiPage.evaluate(() => window.pipeline.getState()),
      ]);
      expect(a, `after edit ${k + 1} (${JSON.stringify(e)})`).toEqual(b);
    }
    if (k === 99) {
      live100 = await liveAfterTour(first, app, apiPage);
      at100 = await heap(app);
    }
    if (k === 499) at500 = await heap(app);
  }
  const live1000 = await liveAfterTour(first, app, apiPage);
  expect(await app.evaluate(() => window.pipeline.getState())).toEqual(
    await apiPage.evaluate(() => window.pipeline.getState()),
  );
  const end = await heap(app);
  console.log(
    `JS heap objects (no compiled code) after 100 edits ${mb(at100.objects)} MB, after 500 ${mb(at500.objects)} MB, after 1000 ${mb(end.objects)} MB`,
  );
  console.log(
    `V8 used heap ${mb(at100.used)} → ${mb(at500.used)} → ${mb(end.used)} MB, of which compiled code ${mb(at100.code)} → ${mb(at500.code)} → ${mb(end.code)} MB`,
  );
  console.log(`alive after 100 edits ${JSON.stringify(live100)}, after 1000 ${JSON.stringify(live1000)}`);
  expect(live1000, 'GPU objects and listeners alive, in the same scene').toEqual(live100);
  expect(end.objects).toBeLessThanOrEqual(at100.objects * 1.1);
  expect(end.used, 'the whole used heap, code included, levels off').toBeLessThanOrEqual(at500.used * 1.1);
  await apiPage.close();
});
