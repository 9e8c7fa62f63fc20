/**
 * Hostile input everywhere at once: 10,000 random and hostile inputs
 * (fast-check) through the link, setState, postMessage and the matrix
 * cells of the running page. No uncaught exception or console error (the
 * fixture fails the test on one), the state always valid, and every valid
 * value among the junk applied.
 */
import fc from 'fast-check';
import { real } from '../unit/arbitraries';
import type { Page } from '@playwright/test';
import { test, expect, settle, ready } from './fixtures';

const hostileKey = fc.oneof(
  fc.constantFrom(
    '__proto__',
    'constructor',
    'prototype',
    'toString',
    'valueOf',
    'M[0]',
    'near.',
    '',
    'allow',
    'embed',
    'views',
    'theme',
  ),
  fc.string(),
);
const hostileValue = fc.oneof(
  fc.constantFrom(
    'NaN',
    'Infinity',
    '-Infinity',
    '1e999',
    '',
    ',,,',
    '<img src=x onerror=alert(1)>',
    '{"__proto__":{"x":1}}',
    '0x10',
    '\u0000',
    '-0',
  ),
  fc.string(),
  fc.string({ unit: 'grapheme' }),
);
const hostileNumber = fc.oneof(
  fc.constantFrom(NaN, Infinity, -Infinity, -0, 0, 1e308, -1e308, 5e-324),
  fc.double(),
  fc.string(),
  fc.constant(null),
  fc.constant(undefined),
  fc.array(fc.double(), { maxLength: 5 }),
);

/** Checks of the state that do not use the code under test: finite numbers, 0 < n < f, a known model. */
async function expectValid(page: Page, when: string): Promise<void> {
  const r = await page.evaluate(() => {
    const s = window.pipeline.getState() as unknown as Record<string, unknown>;
    const bad: string[] = [];
    const walk = (v: unknown, path: string) => {
      if (typeof v === 'number' && !Number.isFinite(v)) bad.push(`${path} = ${v}`);
      else if (v && typeof v === 'object') for (const [k, x] of Object.entries(v)) walk(x, `${path}.${k}`);
    };
    walk(s, 'state');
    const p = (s.projection as { perspective: { near: number; far: number; fovyDeg: number } }).perspective;
    if (!(p.near > 0 && p.near < p.far)) bad.push(`perspective near ${p.near}, far ${p.far}`);
    if (!(p.fovyDeg > 0 && p.fovyDeg < 180)) bad.push(`fovy ${p.fovyDeg}`);
    if (!['letter-f', 'cube', 'sphere', 'plane', 'points', 'teapot', 'mesh-1m', 'file'].includes(s.model as string))
      bad.push(`model ${String(s.model)}`);
    // The volumes and the viewport are non-empty; a typed matrix is four rows of four.
    const pr = s.projection as {
      orthographic: Record<string, number>;
      frustum: Record<string, number>;
      matrix: unknown;
    };
    for (const [name, b] of [
      ['orthographic', pr.orthographic],
      ['frustum', pr.frustum],
    ] as const) {
      if (!(b.left! < b.right! && b.bottom! < b.top! && b.near! < b.far!)) bad.push(`${name} ${JSON.stringify(b)}`);
      if (name === 'frustum' && !(b.near! > 0)) bad.push(`frustum near ${b.near}`);
    }
    const vp = s.viewport as { width: number; height: number };
    if (!(vp.width > 0 && vp.height > 0)) bad.push(`viewport ${JSON.stringify(vp)}`);
    for (const stage of ['modeling', 'viewing', 'projection'] as const) {
      const m = (s[stage] as { matrix: unknown }).matrix;
      if (
        m !== null &&
        m !== undefined &&
        !(Array.isArray(m) && m.length === 4 && m.every((r) => Array.isArray(r) && r.length === 4))
      )
        bad.push(`${stage} matrix ${JSON.stringify(m)}`);
    }
    if (({} as Record<string, unknown>).x !== undefined || Object.hasOwn(Object.prototype, 'polluted'))
      bad.push('prototype polluted');
    return bad;
  });
  expect(r, when).toEqual([]);
}

test('10,000 random and hostile inputs through the link, setState, postMessage and the matrix cells', async ({
  app,
}) => {
  test.setTimeout(600_000);
  const origin = new URL(app.url()).origin;
  // Messages from the page itself are answered when its own origin is allowed.
  await app.goto(`/?allow=${encodeURIComponent(origin)}`);
  await ready(app);
  await settle(app);
  let count = 0;

  // 1. The link: 3,000 queries, restored as Back would (popstate). Valid parameters among the junk are applied.
  const valid = fc.record(
    {
      fovy: fc.integer({ min: 1, max: 179 }).map(String),
      near: real(0.01, 1.4).map(String),
      far: fc.integer({ min: 11, max: 500 }).map(String),
      model: fc.constantFrom('letter-f', 'cube', 'sphere'),
    },
    { requiredKeys: [] },
  );
  const queries = fc.sample(fc.tuple(valid, fc.array(fc.tuple(hostileKey, hostileValue), { maxLength: 6 })), {
    numRuns: 3000,
    seed: 1,
  });
  for (let b = 0; b < queries.length; b += 250) {
    const batch = queries.slice(b, b + 250).map(([good, junk]) => ({
      good,
      q: new URLSearchParams([...Object.entries(good), ...junk.filter(([k]) => !(k in good))]).toString(),
    }));
    const wrong = await app.evaluate((batch) => {
      const out: string[] = [];
      for (const { good, q } of batch) {
        history.pushState(null, '', `?${q}`);
        dispatchEvent(new PopStateEvent('popstate'));
        const s = window.pipeline.getState();
        const p = s.projection.perspective;
        if (good.fovy && p.fovyDeg !== Number(good.fovy)) out.push(`fovy ${good.fovy} from ?${q}`);
        if (good.near && p.near !== Number(good.near)) out.push(`near ${good.near} from ?${q}`);
        if (good.far && p.far !== Number(good.far)) out.push(`far ${good.far} from ?${q}`);
        if (good.model && s.model !== good.model) out.push(`model ${good.model} from ?${q}`);
      }
      return out;
    }, batch);
    expect(wrong, 'valid link parameters dropped').toEqual([]);
    count += batch.length;
    await expectValid(app, `after link ${b + batch.length}`);
  }

  // 2. setState: 3,000 patches, hostile or valid; a valid one is applied, a refused one changes nothing.
  const patch = fc.oneof(
    fc.anything({ withNullPrototype: true, withObjectString: true }),
    fc.record(
      {
        projection: fc.record(
          {
            perspective: fc.record(
              { fovyDeg: hostileNumber, near: hostileNumber, far: hostileNumber },
              { requiredKeys: [] },
            ),
            kind: fc.oneof(fc.constantFrom('perspective', 'orthographic', 'frustum'), fc.string()),
          },
          { requiredKeys: [] },
        ),
      },
      { requiredKeys: [] },
    ),
    fc.record({
      modeling: fc.record({
        translation: fc.oneof(fc.tuple(real(-5, 5), real(-5, 5), real(-5, 5)), hostileNumber),
      }),
    }),
    fc.constantFrom(
      JSON.parse('{"__proto__": {"polluted": 1}}'),
      JSON.parse('{"projection": {"__proto__": {"polluted": 1}, "perspective": {"near": 0.5}}}'),
    ),
    fc.constantFrom(
      null,
      1,
      'x',
      [],
      [1, 2],
      { probe: -1 },
      { probe: 1e9 },
      { model: 'nope' },
      { api: 'glide' },
      { viewport: { width: 0 } },
    ),
  );
  const patches = fc.sample(patch, { numRuns: 3000, seed: 2 });
  for (let b = 0; b < patches.length; b += 300) {
    const wrong = await app.evaluate(
      (batch) => {
        const out: string[] = [];
        for (const p of batch) {
          const before = JSON.stringify(window.pipeline.getState());
          let r: { ok: boolean };
          try {
            r = window.pipeline.setState(p);
          } catch (e) {
            out.push(`threw ${String(e)}`);
            continue;
          }
          const after = window.pipeline.getState();
          if (!r.ok && JSON.stringify(after) !== before) out.push(`refused, yet changed: ${JSON.stringify(p)}`);
          const t = (p as { modeling?: { translation?: unknown } } | null)?.modeling?.translation;
          // The API's old field t is read as the first of the five steps, T.
          const first = after.modeling.steps[0] as { by?: number[] } | undefined;
          if (r.ok && Array.isArray(t) && JSON.stringify(first?.by) !== JSON.stringify(t))
            out.push(`accepted, not applied: ${JSON.stringify(p)}`);
        }
        return out;
      },
      patches.slice(b, b + 300),
    );
    expect(wrong).toEqual([]);
    count += Math.min(300, patches.length - b);
    await expectValid(app, `after setState ${b + 300}`);
  }

  // 3. postMessage: 2,000 messages, requests and junk; every valid request is answered.
  const message = fc.oneof(
    fc.anything(),
    fc.record(
      {
        pipeline: fc.oneof(fc.constant(1), fc.anything()),
        id: fc.oneof(fc.integer(), fc.string(), fc.anything()),
        method: fc.oneof(
          fc.constantFrom(
            'getState',
            'setState',
            'undo',
            'redo',
            'probe',
            'matrices',
            'getView',
            'setView',
            'subscribe',
            'png',
            'nope',
            '__proto__',
            'constructor',
          ),
          fc.string(),
        ),
        args: fc.oneof(fc.array(fc.anything(), { maxLength: 3 }), fc.anything()),
      },
      { requiredKeys: ['pipeline'] },
    ),
    fc.integer({ min: 1, max: 179 }).map((fovyDeg) => ({
      pipeline: 1,
      id: `fovy-${fovyDeg}`,
      method: 'setState',
      args: [{ projection: { perspective: { fovyDeg } } }],
    })),
  );
  // (No png: a picture per message would only measure SwiftShader.)
  const messages = fc.sample(
    message.filter((m) => !(m && typeof m === 'object' && (m as { method?: unknown }).method === 'png')),
    { numRuns: 2000, seed: 3 },
  );
  for (let b = 0; b < messages.length; b += 250) {
    const wrong = await app.evaluate(
      async (batch) => {
        const out: string[] = [];
        const replies = new Map<unknown, unknown>();
        // Every message is answered in turn: wait until the valid requests all were (the test's own timeout is the limit).
        const wanted = batch
          .map((m) => (m as { id?: unknown } | null)?.id)
          .filter((id) => typeof id === 'string' && id.startsWith('fovy-'));
        let all: () => void = () => {};
        const answered = new Promise<void>((r) => (all = r));
        const on = (e: MessageEvent) => {
          if (e.data && typeof e.data === 'object' && 'id' in e.data && ('result' in e.data || 'error' in e.data))
            replies.set(e.data.id, e.data);
          if (wanted.every((id) => replies.has(id))) all();
        };
        addEventListener('message', on);
        for (const m of batch) postMessage(m, '*');
        if (wanted.length === 0) all();
        await answered;
        removeEventListener('message', on);
        for (const m of batch) {
          const id = (m as { id?: unknown } | null)?.id;
          if (typeof id !== 'string' || !id.startsWith('fovy-')) continue;
          const reply = replies.get(id) as { result?: { ok?: boolean } } | undefined;
          if (!reply) out.push(`no answer to ${id}`);
          else if (reply.result?.ok !== true) out.push(`${id} refused: ${JSON.stringify(reply)}`);
        }
        return out;
      },
      messages.slice(b, b + 250),
    );
    expect(wrong).toEqual([]);
    count += Math.min(250, messages.length - b);
    await expectValid(app, `after postMessage ${b + 250}`);
  }

  // 4. The matrix cells: 2,000 entries typed and committed (Enter), junk or numbers; a number in t_x's cell is t_x.
  await app.evaluate(() =>
    window.pipeline.setState({
      model: 'letter-f',
      modeling: { translation: [0, 0, 0], rotationDeg: [0, 0, 0], scale: [1, 1, 1], matrix: null },
    }),
  );
  const entry = fc.oneof(
    fc.tuple(
      fc.constantFrom('modeling', 'viewing', 'projection', 'viewport'),
      fc.integer({ min: 0, max: 15 }),
      fc.oneof(
        hostileValue,
        fc.double().map(String),
        fc.constantFrom('1,5', '½', '2e', '--1', '1e309', ' 3 ', '0.0000001'),
      ),
    ),
    fc
      .double({ min: -4, max: 4, noNaN: true })
      .map((v) => ['modeling', 3, String(Math.round(v * 1000) / 1000)] as [string, number, string]),
  );
  const entries = fc.sample(entry, { numRuns: 2000, seed: 4 });
  let typedChecked = 0;
  for (let b = 0; b < entries.length; b += 250) {
    const { wrong, checked } = await app.evaluate(
      (batch) => {
        const out: string[] = [];
        let checked = 0;
        for (const [stage, k, text] of batch) {
          const cell = document.querySelectorAll<HTMLInputElement>(`table.matrix[data-matrix="${stage}"] input.cell`)[
            k
          ]!;
          // (the stage's 4 × 4 cells in row order: k = 4i + j)
          cell.focus();
          cell.value = text;
          cell.dispatchEvent(new Event('input', { bubbles: true }));
          cell.dispatchEvent(new KeyboardEvent('keydown', { key: 'Enter', bubbles: true }));
          const s = window.pipeline.getState();
          // A number in t_x's cell is t_x: T's while M is T · R · S, the typed step's row 1, column 4 once a shear made M one.
          if (stage === 'modeling' && k === 3 && /^-?\d+(\.\d+)?$/.test(text)) {
            checked++;
            const first = s.modeling.steps[0]!;
            const got = first.kind === 'matrix' ? first.rows[0]![3]! : (first as { by: readonly number[] }).by[0]!;
            if (Math.abs(got - Number(text)) > 1e-9) out.push(`t_x cell ${text} gave ${got}`);
          }
        }
        (document.activeElement as HTMLElement | null)?.blur();
        return { wrong: out, checked };
      },
      entries.slice(b, b + 250),
    );
    expect(wrong).toEqual([]);
    typedChecked += checked;
    count += Math.min(250, entries.length - b);
    await expectValid(app, `after cells ${b + 250}`);
  }
  expect(count).toBe(10_000);
  // (The check of typed cells ran on every number typed in t_x's cell, not only until the first shear.)
  expect(typedChecked).toBeGreaterThan(500);
  await settle(app);
});
