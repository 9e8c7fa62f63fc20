import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { signal } from '@preact/signals-core';
import { PANELS, defaultDisplay, displayOfLink, encodeDisplay, gridFor, type Display } from '../../src/state/display';
import { decodeDisplay, patchDisplay } from '../../src/state/displayPatch';
import { decodeQuery } from '../../src/state/url';
import { createStore } from '../../src/state/store';
import { createPipelineApi } from '../../src/api/pipelineApi';
import { handleRequest, parseAllow } from '../../src/api/bridge';
import { SPACES } from '../../src/core/pipeline/spaces';
import { loadPartsSupport } from '../../src/state/partModels';
import { setSession } from '../../src/state/session';

describe('the display in the link', () => {
  it('reads embed mode, views, layout, panels and theme written by hand', () => {
    const { display, problems } = decodeDisplay(
      '?embed=1&views=clip,ndc&layout=row&panels=probe,strip&theme=projector&order=memory&stage=projection',
    );
    expect(problems).toEqual([]);
    expect(display).toEqual({
      embed: true,
      views: ['clip', 'ndc'],
      layout: 'row',
      panels: ['probe', 'strip'],
      theme: 'projector',
      order: 'memory',
      stage: 'projection',
    });
    expect(decodeDisplay('?stage=all').display.stage).toBe(null);
  });

  it('embed mode has no panels but the in-view controls; the full page has them all', () => {
    expect(decodeDisplay('?embed=1').display.panels).toEqual(['controls']);
    expect(decodeDisplay('').display).toEqual({
      embed: false,
      views: [...SPACES],
      layout: 'auto',
      panels: [...PANELS],
      theme: 'light',
      order: 'math',
      stage: null,
    });
    expect(decodeDisplay('?panels=').display.panels).toEqual([]);
  });

  it('a link is read as decodeDisplay reads it, with or without display parameters', async () => {
    // (A link without them takes the defaults without the reader's chunk: the answer must be the reader's all the same.)
    for (const q of ['', '?fovy=50&bench', '?embed=1', '?views=clip,ndc&theme=dark', '?theme=neon', '?embed=2&stage=P'])
      expect(await displayOfLink(q)).toEqual(decodeDisplay(q));
    expect((await displayOfLink('?theme=neon')).problems.map((p) => p.path)).toEqual(['theme']);
  });

  it('practice and the live class are panels: on the full page by default, in a slide only when asked for', () => {
    expect(decodeDisplay('').display.panels).toEqual(expect.arrayContaining(['practice', 'class']));
    expect(decodeDisplay('?embed=1&views=screen&panels=practice').display.panels).toEqual(['practice']);
    expect(decodeDisplay('?embed=1&panels=class,probe').display.panels).toEqual(['class', 'probe']);
    expect(decodeDisplay('?panels=probe,strip').display.panels).toEqual(['probe', 'strip']);
    // A link keeps them as it was given: the full page's default writes nothing, a slide's choice is written.
    expect(encodeDisplay(decodeDisplay('').display)).toEqual([]);
    expect(encodeDisplay(decodeDisplay('?embed=1&panels=practice').display)).toEqual([
      ['embed', '1'],
      ['panels', 'practice'],
    ]);
  });

  it('names each bad display parameter and keeps its default', () => {
    const { display, problems } = decodeDisplay(
      '?embed=yes&views=clip,nope&layout=spiral&panels=probe,probe&theme=neon&stage=clipping',
    );
    const by = Object.fromEntries(problems.map((p) => [p.path, p.message]));
    expect(Object.keys(by).sort()).toEqual(['embed', 'layout', 'panels', 'stage', 'theme', 'views']);
    expect(by.stage).toMatch(/must be one of modeling, viewing, projection, division, viewport/);
    expect(by.views).toMatch(/“nope” is not one of object, world, view, clip, ndc, screen/);
    expect(by.panels).toMatch(/twice/);
    expect(by.theme).toMatch(/light, dark, projector/);
    expect(display).toEqual(defaultDisplay(false));
    expect(decodeDisplay('?views=').problems[0]!.message).toMatch(/at least one view/);
  });

  it('the display keys are not reported as unknown settings of the scene', () => {
    expect(
      decodeQuery('?embed=1&views=clip&layout=row&panels=probe&theme=dark&allow=https://a.example', [
        'embed',
        'views',
        'layout',
        'panels',
        'theme',
        'allow',
      ]).problems,
    ).toEqual([]);
  });

  it('round-trips any display: display → link → display', () => {
    const arb = fc.record({
      embed: fc.boolean(),
      views: fc.uniqueArray(fc.constantFrom(...SPACES), { minLength: 1, maxLength: 6 }),
      layout: fc.constantFrom('auto', 'row', 'column', 'grid'),
      panels: fc.uniqueArray(fc.constantFrom(...PANELS), { maxLength: 6 }),
      theme: fc.constantFrom('light', 'dark', 'projector'),
      order: fc.constantFrom('math', 'memory'),
      stage: fc.constantFrom(null, 'modeling', 'viewing', 'projection', 'division', 'viewport'),
    }) as fc.Arbitrary<Display>;
    fc.assert(
      fc.property(arb, (d) => {
        const q = `?${new URLSearchParams(encodeDisplay(d))}`;
        expect(decodeDisplay(q)).toEqual({ display: d, problems: [] });
      }),
    );
    expect(encodeDisplay(defaultDisplay(false))).toEqual([]);
    expect(encodeDisplay(defaultDisplay(true))).toEqual([['embed', '1']]);
  });

  it('a patch is applied whole or not at all; unknown keys and __proto__ are refused', () => {
    const d = defaultDisplay();
    expect(patchDisplay(d, { theme: 'dark', views: ['world'] })).toEqual({
      ok: true,
      display: { ...d, theme: 'dark', views: ['world'] },
    });
    const bad = patchDisplay(d, { theme: 'dark', views: ['nowhere'] });
    expect(bad.ok).toBe(false);
    const proto = patchDisplay(d, JSON.parse('{"__proto__": {"polluted": 1}}'));
    expect(proto.ok).toBe(false);
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
  });

  it('lays views out by hand-checked grids', () => {
    expect(gridFor(6, 1800, 700, 'auto')).toEqual({ columns: 3, rows: 2 });
    expect(gridFor(2, 480, 270, 'auto')).toEqual({ columns: 2, rows: 1 });
    expect(gridFor(2, 400, 700, 'auto')).toEqual({ columns: 1, rows: 2 });
    expect(gridFor(1, 480, 270, 'auto')).toEqual({ columns: 1, rows: 1 });
    expect(gridFor(4, 1000, 800, 'auto')).toEqual({ columns: 2, rows: 2 });
    expect(gridFor(3, 300, 300, 'row')).toEqual({ columns: 3, rows: 1 });
    expect(gridFor(3, 300, 300, 'column')).toEqual({ columns: 1, rows: 3 });
    expect(gridFor(5, 300, 300, 'grid')).toEqual({ columns: 3, rows: 2 });
  });
});

describe('the message bridge', () => {
  const setup = () => {
    const store = createStore();
    const display = signal(defaultDisplay(true));
    const api = createPipelineApi(store, SPACES, display);
    const subs: [string, boolean][] = [];
    const ask = (data: unknown) => handleRequest(api, data, (e, on) => subs.push([e, on]));
    return { store, display, api, ask, subs };
  };

  it('answers each method of window.pipeline', async () => {
    const { ask, store, display } = setup();
    expect(
      await ask({ pipeline: 1, id: 1, method: 'setState', args: [{ projection: { perspective: { fovyDeg: 60 } } }] }),
    ).toEqual({ pipeline: 1, id: 1, result: { ok: true } });
    expect(store.doc.value.projection.perspective.fovyDeg).toBe(60);
    const got = (await ask({ pipeline: 1, id: 'g', method: 'getState' })) as {
      result: { projection: { perspective: { fovyDeg: number } } };
    };
    expect(got.result.projection.perspective.fovyDeg).toBe(60);
    // f / tan(30°) = √3 for θ = 60°: a hand value, not the code's.
    const m = (await ask({ pipeline: 1, id: 2, method: 'matrices' })) as { result: { projection: number[][] } };
    expect(m.result.projection[1]![1]).toBeCloseTo(Math.sqrt(3), 12);
    expect(((await ask({ pipeline: 1, id: 3, method: 'probe' })) as { result: { vertex: number } }).result.vertex).toBe(
      7,
    );
    expect(await ask({ pipeline: 1, id: 4, method: 'undo' })).toEqual({ pipeline: 1, id: 4, result: true });
    expect(store.doc.value.projection.perspective.fovyDeg).toBe(40);
    expect(await ask({ pipeline: 1, id: 5, method: 'redo' })).toEqual({ pipeline: 1, id: 5, result: true });
    expect(
      await ask({ pipeline: 1, id: 6, method: 'setView', args: [{ views: ['clip', 'ndc'], theme: 'projector' }] }),
    ).toEqual({ pipeline: 1, id: 6, result: { ok: true } });
    expect(display.value.views).toEqual(['clip', 'ndc']);
    expect(((await ask({ pipeline: 1, id: 7, method: 'getView' })) as { result: Display }).result.theme).toBe(
      'projector',
    );
    expect(await ask({ pipeline: 1, id: 8, method: 'setSession', args: [{ morph: 0.5, checker: 'affine' }] })).toEqual({
      pipeline: 1,
      id: 8,
      result: { ok: true },
    });
    expect(await ask({ pipeline: 1, id: 9, method: 'getSession' })).toEqual({
      pipeline: 1,
      id: 9,
      result: {
        morph: 0.5,
        divideFirst: false,
        checker: 'affine',
        zFight: false,
        steps: { selected: null, shown: false, reading: 'world', at: null },
      },
    });
  });

  it('carries a scene of parts: set by message, a part’s matrices and a part’s vertex asked for by number', async () => {
    await loadPartsSupport();
    const { ask } = setup();
    // The arm T(2, 0, 0) on a base turned Rz(90°): its origin is at (0, 2, 0) in the world, by hand.
    const parts = [
      { name: 'base', model: 'cube', parent: null, modeling: { steps: [{ kind: 'rotate', axis: 'z', deg: 90 }] } },
      { name: 'arm', model: 'cube', parent: 0, modeling: { steps: [{ kind: 'translate', by: [2, 0, 0] }] } },
    ];
    expect(await ask({ pipeline: 1, id: 1, method: 'setState', args: [{ parts, part: 0 }] })).toMatchObject({
      result: { ok: true },
    });
    const m = (await ask({ pipeline: 1, id: 2, method: 'matrices', args: [{ part: 1 }] })) as {
      result: { model: number[][] };
    };
    expect(m.result.model.map((row) => row[3])).toEqual([expect.closeTo(0, 12), expect.closeTo(2, 12), 0, 1]);
    // Vertex 0 of the cube is (−1, −1, −1): the arm's Rz(90°) · (1, −1, −1) = (1, 1, −1) in the world.
    const t = (await ask({ pipeline: 1, id: 3, method: 'probe', args: [{ part: 1, vertex: 0 }] })) as {
      result: { part: number; world: number[] };
    };
    expect(t.result.part).toBe(1);
    expect(t.result.world).toEqual([1, 1, -1, 1].map((x) => expect.closeTo(x, 12)));
    expect(await ask({ pipeline: 1, id: 4, method: 'probe', args: [{ part: 7 }] })).toEqual({
      pipeline: 1,
      id: 4,
      result: null,
    });
    expect(await ask({ pipeline: 1, id: 5, method: 'probe', args: [{ part: 'arm' }] })).toMatchObject({
      error: { message: 'probe takes one argument: part must be a number' },
    });
    expect(await ask({ pipeline: 1, id: 6, method: 'matrices', args: [{ vertex: 1 }] })).toMatchObject({
      error: { message: expect.stringMatching(/^matrices takes one argument: /) },
    });
    // A tree that goes round is refused by message too, with its words.
    const cycle = (await ask({
      pipeline: 1,
      id: 7,
      method: 'setState',
      args: [{ parts: [parts[0], { ...parts[1], parent: 1 }] }],
    })) as { result: { ok: boolean; errors: { message: string }[] } };
    expect(cycle.result.ok).toBe(false);
    expect(cycle.result.errors[0]!.message).toMatch(/itself/);
  });

  it('routes a practice action to pipeline.practice once it is there, and says so before', async () => {
    const { ask, api } = setup();
    expect(await ask({ pipeline: 1, id: 1, method: 'practice', args: ['state'] })).toMatchObject({
      id: 1,
      error: { message: expect.stringMatching(/still loading/) },
    });
    const calls: unknown[] = [];
    const fake = {
      start: (x: unknown) => {
        calls.push(['start', x]);
        return { ok: true };
      },
      state: () => ({ active: true }),
      answer: (x: unknown) => {
        calls.push(['answer', x]);
        return { correct: true, message: 'Right.' };
      },
      next: () => ({ ok: true }),
      summary: () => 'S',
      leave: () => ({ active: false }),
    };
    api.practice = fake as unknown as NonNullable<typeof api.practice>;
    expect(await ask({ pipeline: 1, id: 2, method: 'practice', args: ['start', 'compute:1'] })).toEqual({
      pipeline: 1,
      id: 2,
      result: { ok: true },
    });
    expect(await ask({ pipeline: 1, id: 3, method: 'practice', args: ['answer', { numbers: [1, 2, 3] }] })).toEqual({
      pipeline: 1,
      id: 3,
      result: { correct: true, message: 'Right.' },
    });
    expect(calls).toEqual([
      ['start', 'compute:1'],
      ['answer', { numbers: [1, 2, 3] }],
    ]);
    expect(await ask({ pipeline: 1, id: 4, method: 'practice', args: ['summary'] })).toEqual({
      pipeline: 1,
      id: 4,
      result: 'S',
    });
    expect(await ask({ pipeline: 1, id: 5, method: 'practice', args: ['cheat'] })).toMatchObject({
      error: { message: 'practice takes one of start, state, answer, next, summary, leave' },
    });
    expect(await ask({ pipeline: 1, id: 6, method: 'practice', args: [] })).toMatchObject({
      error: { message: expect.stringMatching(/practice takes/) },
    });
    expect(await ask({ pipeline: 1, id: 7, method: 'practice', args: ['x'.repeat(50)] })).toMatchObject({ error: {} });
  });

  it('an invalid state is refused by the document schema and nothing changes', async () => {
    const { ask, store } = setup();
    const r = (await ask({
      pipeline: 1,
      id: 1,
      method: 'setState',
      args: [{ projection: { perspective: { near: 0 } } }],
    })) as { result: { ok: boolean; errors: { path: string }[] } };
    expect(r.result.ok).toBe(false);
    expect(r.result.errors[0]!.path).toBe('projection.perspective.near');
    expect(store.doc.value.projection.perspective.near).toBe(1.5);
  });

  it('malformed requests get an error reply naming what is wrong, and never throw', async () => {
    const { ask } = setup();
    expect(await ask({ pipeline: 1, id: 1, method: 'eval', args: ['alert(1)'] })).toMatchObject({
      id: 1,
      error: { message: expect.stringMatching(/method must be one of getState/) },
    });
    expect(await ask({ pipeline: 2, id: 1, method: 'getState' })).toMatchObject({
      error: { message: expect.stringMatching(/pipeline must be 1/) },
    });
    expect(await ask({ pipeline: 1, id: 1, method: 'getState', extra: 1 })).toMatchObject({
      error: { message: expect.stringMatching(/“extra” is not a field of a request/) },
    });
    expect(await ask({ pipeline: 1, id: 1, method: 'setState', args: [] })).toMatchObject({
      error: { message: 'setState takes one argument' },
    });
    expect(await ask({ pipeline: 1, id: 1, method: 'subscribe', args: ['everything'] })).toMatchObject({
      error: { message: expect.stringMatching(/change, view, session, practice/) },
    });
    expect(await ask({ pipeline: 1, id: { x: 1 }, method: 'getState' })).toMatchObject({ id: null, error: {} });
    expect(await ask({ pipeline: 1, method: 'setSession', args: [{ morph: 2 }] })).toMatchObject({
      result: { ok: false, errors: [{ path: 'morph' }] },
    });
  });

  it('hostile payloads cannot pollute prototypes', async () => {
    const { ask } = setup();
    const evil = JSON.parse('{"__proto__": {"polluted": 1}, "constructor": {"prototype": {"polluted": 1}}}');
    for (const method of ['setState', 'setView', 'setSession']) await ask({ pipeline: 1, method, args: [evil] });
    await ask(JSON.parse('{"pipeline": 1, "method": "getState", "__proto__": {"polluted": 1}}'));
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
    expect((Object.prototype as Record<string, unknown>).polluted).toBeUndefined();
  });

  it('any random message gets a reply and leaves a valid state', async () => {
    await fc.assert(
      fc.asyncProperty(
        fc.anything(),
        fc.constantFrom('setState', 'setView', 'setSession', 'getState', 'nope', 42),
        async (arg, method) => {
          const { ask, store } = setup();
          const r = await ask({ pipeline: 1, id: 1, method, args: [arg] });
          expect(r.pipeline).toBe(1);
          expect(store.pipeline.value).toBeTruthy();
        },
      ),
      { numRuns: 300 },
    );
  });

  it('subscribe and unsubscribe name an event', async () => {
    const { ask, subs } = setup();
    await ask({ pipeline: 1, method: 'subscribe', args: ['change'] });
    await ask({ pipeline: 1, method: 'unsubscribe', args: ['change'] });
    await ask({ pipeline: 1, method: 'subscribe', args: ['practice'] });
    expect(subs).toEqual([
      ['change', true],
      ['change', false],
      ['practice', true],
    ]);
  });

  it('on("practice") hears each answer checked, a copy of its verdict without the answer given, and nothing before', () => {
    const store = createStore();
    const api = createPipelineApi(store, SPACES, signal(defaultDisplay()));
    const heard: unknown[] = [];
    const off = api.on('practice', (c) => heard.push(c));
    const checked = {
      link: 'pixel:42:2',
      index: 0,
      kind: 'pixel',
      correct: false,
      message: 'x is too large.',
      mistake: null,
      attempt: 1,
    };
    // (The answer the student gave stays on the page: the event is the verdict.)
    const answer = { numbers: [310, 182] };
    expect(heard).toEqual([]);
    store.checked.value = { ...checked, answer };
    // The same verdict again is another answer: heard again.
    store.checked.value = { ...checked, answer, attempt: 2 };
    expect(heard).toEqual([checked, { ...checked, attempt: 2 }]);
    expect(heard[0]).not.toBe(checked);
    off();
    store.checked.value = { ...checked, answer, attempt: 3 };
    expect(heard).toHaveLength(2);
  });

  it('allow takes origins only', async () => {
    expect(parseAllow('https://slides.example.org, http://127.0.0.1:4174')).toEqual({
      origins: ['https://slides.example.org', 'http://127.0.0.1:4174'],
      problems: [],
    });
    const r = parseAllow('*,javascript:alert(1),https://a.example/path,ftp://x.example');
    expect(r.origins).toEqual([]);
    expect(r.problems).toHaveLength(4);
  });

  it('the session is checked as a whole', async () => {
    const { store } = setup();
    expect(setSession(store, { morph: 0.3, zFight: 'yes' })).toMatchObject({ ok: false, errors: [{ path: 'zFight' }] });
    expect(store.morph.value).toBe(0);
    expect(setSession(store, { morph: Number.NaN })).toMatchObject({ ok: false, errors: [{ path: 'morph' }] });
  });
});

import { isForBridge } from '../../src/api/bridge';

describe('the bridge never answers an answer', () => {
  it('takes requests, and leaves replies, errors and events alone (two bridges that hear each other would echo for ever)', () => {
    expect(isForBridge({ pipeline: 1, id: 1, method: 'getState', args: [] })).toBe(true);
    expect(isForBridge({ pipeline: 1, id: 1 })).toBe(true); // a broken request: it gets an error reply
    expect(isForBridge({ pipeline: 1, id: 1, result: { ok: true } })).toBe(false);
    expect(isForBridge({ pipeline: 1, id: 1, error: { message: 'x' } })).toBe(false);
    expect(isForBridge({ pipeline: 1, event: 'ready', state: {} })).toBe(false);
    expect(isForBridge({ other: 1 })).toBe(false);
    expect(isForBridge(JSON.parse('{"pipeline": 1, "__proto__": {"result": 1}}'))).toBe(true);
  });
});
