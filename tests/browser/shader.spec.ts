/**
 * The student's vertex shader, as a student uses it: the card's presets and
 * editor, the errors on their lines, the views from clip space on, the link,
 * the API, and a lost context. Expected clip coordinates come from gl-matrix
 * (tests/browser/reference.ts) and a hand calculation, never from the app.
 */
import { mat4, vec4 } from 'gl-matrix';
import type { Page } from '@playwright/test';
import { expect, pageMapOf, pngDiff, probeTable, ready, settle, shot, surface, test, watchedTest } from './fixtures';
import { referenceMatrices, referenceWindowOf, type StateLike } from './reference';
import { screenPixelsInBounds } from './placement';
import { modelById, vertexOf } from '../../src/core/models/models';

const HEAD =
  '#version 300 es\nuniform mat4 modelMatrix, viewMatrix, projectionMatrix;\nin vec3 position;\n\nvoid main() {\n';
const withBody = (body: string) =>
  `${HEAD}${body
    .split('\n')
    .map((l) => `  ${l}`)
    .join('\n')}\n}\n`;

/** The card's presets, in its order, written out. */
const PRESET_IDS = [
  'default',
  'regrouped',
  'wrong-order',
  'w-zero',
  'transposed-projection',
  'no-projection',
  'projection-only',
  'wave',
  'fisheye',
];

/** The shader card, open, with its editor loaded. */
async function openCard(page: Page) {
  const card = page.locator('details.shader-card');
  await card.locator('summary').click();
  await expect(card.locator('.cm-content')).toBeVisible();
  return card;
}

/** gl_Position of each preset for object point p, by gl-matrix from the page's own matrices M, V, P. */
function presetClip(id: string, s: StateLike, p: number[]): number[] {
  const R = referenceMatrices(s);
  const M = Float64Array.from(R.model) as unknown as mat4,
    V = Float64Array.from(R.view) as unknown as mat4,
    P = Float64Array.from(R.projection) as unknown as mat4;
  const mul = (...ms: mat4[]) => ms.reduce((a, b) => mat4.multiply(new Float64Array(16) as unknown as mat4, a, b));
  const at = (m: mat4, v: number[]) =>
    Array.from(vec4.transformMat4(new Float64Array(4) as unknown as vec4, Float64Array.from(v) as unknown as vec4, m));
  const point = [p[0]!, p[1]!, p[2]!, 1];
  switch (id) {
    case 'default':
    case 'regrouped':
      return at(mul(P, V, M), point);
    case 'wrong-order':
      return at(mul(M, V, P), point);
    case 'w-zero':
      return at(mul(P, V, M), [p[0]!, p[1]!, p[2]!, 0]);
    case 'transposed-projection':
      return at(mul(mat4.transpose(new Float64Array(16) as unknown as mat4, P), V, M), point);
    case 'no-projection':
      return at(mul(V, M), point);
    case 'projection-only':
      return at(P, point);
    case 'wave':
      return at(mul(P, V, M), [p[0]!, p[1]! + 0.2 * Math.sin(4 * p[0]!), p[2]!, 1]);
    case 'fisheye': {
      const v = at(mul(V, M), point);
      const r = Math.hypot(v[0]!, v[1]!) / -v[2]!;
      const k = 1 + 0.6 * r * r;
      return at(P, [v[0]! * k, v[1]! * k, v[2]!, v[3]!]);
    }
    default:
      throw new Error(id);
  }
}

/** Within 1e-5 of the largest of the expected values (the GPU's 32-bit floats). */
function expectClose(got: readonly number[] | null, want: readonly number[], what: string) {
  expect(got, what).not.toBeNull();
  const scale = Math.max(1, ...want.map(Math.abs));
  got!.forEach((x, i) => {
    expect(Math.abs(x - want[i]!), `${what}[${i}]: ${x} vs ${want[i]}`).toBeLessThanOrEqual(1e-5 * scale);
  });
}

test('each preset is one click, and the probe’s clip, NDC and screen rows are its gl_Position by gl-matrix', async ({
  app,
}) => {
  const card = await openCard(app);
  const state = (await app.evaluate(() => window.pipeline.getState())) as unknown as StateLike;
  const ids = await card.locator('.shader-presets button').evaluateAll((bs) => bs.map((b) => b.dataset.preset!));
  expect(ids).toEqual(PRESET_IDS);
  for (const id of ids) {
    await card.locator(`button[data-preset="${id}"]`).click();
    await settle(app);
    const probe = await app.evaluate(() => window.pipeline.probe());
    const clip = presetClip(id, state, probe.object);
    expectClose(probe.clip, clip, `${id} clip`);
    // The division and the viewport act on it as on P · V · M · p (gl-matrix's viewport matrix).
    if (clip[3]! > 0) {
      const ndc = clip.slice(0, 3).map((x) => x / clip[3]!);
      expectClose(probe.ndc, ndc, `${id} ndc`);
      expectClose(probe.screen, referenceWindowOf(state, clip), `${id} screen`);
    } else expect(probe.ndc, `${id}: behind the eye`).toBeNull();
    // The card names what the preset is.
    await expect(card.locator('.shader-preset-note')).toContainText(
      id === 'default' || id === 'regrouped'
        ? 'Right:'
        : id === 'wave' || id === 'fisheye'
          ? 'Beyond a matrix:'
          : 'A classic mistake:',
    );
  }
  // The probe table shows the last one (the fisheye) as gl-matrix puts the probed vertex through it.
  const table = await probeTable(app);
  const st = (await app.evaluate(() => window.pipeline.getState())) as unknown as StateLike & {
    model: string;
    probe: number;
  };
  const fisheye = presetClip('fisheye', st, [...vertexOf(modelById(st.model as 'letter-f'), st.probe)]);
  table.clip!.forEach((x, i) => {
    expect(x).toBeCloseTo(fisheye[i]!, 3);
  });
  // The matrix cards say the picture is the shader's now; with the regrouped product, that it is still theirs.
  await expect(app.locator('.stage[data-stage="projection"] .shader-note')).toContainText('is not P · V · M · p');
  await card.locator('button[data-preset="regrouped"]').click();
  await expect(app.locator('.stage[data-stage="projection"] .shader-note')).toContainText('is still P · V · M · p');
  await expect(card.locator('.shader-verdict')).toContainText('written its own way');
  // The default's own text is the default: nothing runs, nothing is noted.
  await card.locator('button[data-preset="default"]').click();
  expect(await app.evaluate(() => window.pipeline.getState().shader)).toBeNull();
  await expect(app.locator('.stage[data-stage="projection"] .shader-note')).toBeHidden();
});

test('the wave’s clip coordinates are those of a hand calculation, and the worked arithmetic starts from them', async ({
  app,
}) => {
  const card = await openCard(app);
  await card.locator('button[data-preset="wave"]').click();
  await settle(app);
  // Vertex 7 of the F is (−0.2, 1, −0.1): y becomes 1 + 0.2 · sin(−0.8) = 1 − 0.2 · 0.7173560909 = 0.85652878.
  const state = (await app.evaluate(() => window.pipeline.getState())) as unknown as StateLike;
  const R = referenceMatrices(state);
  const pvm = [R.projection, R.view, R.model].reduce((a, b) =>
    Array.from(mat4.multiply(new Float64Array(16) as unknown as mat4, a as unknown as mat4, b as unknown as mat4)),
  );
  const want = Array.from(
    vec4.transformMat4(
      new Float64Array(4) as unknown as vec4,
      Float64Array.from([-0.2, 0.85652878, -0.1, 1]) as unknown as vec4,
      pvm as unknown as mat4,
    ),
  );
  const probe = await app.evaluate(() => window.pipeline.probe());
  expect(probe.vertex).toBe(7);
  expectClose(probe.clip, want, 'wave clip');
  // It differs from P · V · M · p there: the wave moved the vertex.
  const plain = Array.from(
    vec4.transformMat4(
      new Float64Array(4) as unknown as vec4,
      Float64Array.from([-0.2, 1, -0.1, 1]) as unknown as vec4,
      pvm as unknown as mat4,
    ),
  );
  expect(Math.abs(probe.clip[1]! - plain[1]!)).toBeGreaterThan(0.1);
  const worked = app.locator('details.worked');
  await expect(worked.locator('li[data-step="shader"]')).toContainText('Your vertex shader');
  await expect(worked.locator('li[data-step="modeling"]')).toHaveCount(0);
  await expect(worked.locator('[data-out="x_ndc"] b')).toHaveText(
    String(Number((want[0]! / want[3]!).toPrecision(4))).replace('-', '−'),
  );
});

test('an error is shown on the student’s own line, in the editor and in words, and the last shader that worked keeps running', async ({
  app,
}) => {
  const card = await openCard(app);
  await card.locator('button[data-preset="wave"]').click();
  await settle(app);
  const running = await app.evaluate(() => window.pipeline.probe().clip);
  const editor = card.locator('.cm-content');
  /** Replace the editor's text by typing it (select all, then type, as a student would). */
  const typeSource = async (text: string) => {
    await editor.click();
    await app.keyboard.press('Control+A');
    await app.keyboard.press('Delete');
    await app.keyboard.insertText(text);
  };
  // A vec3 times a mat4, on line 6.
  await typeSource(withBody('gl_Position = projectionMatrix * viewMatrix * modelMatrix * position;'));
  const errors = card.locator('.shader-errors');
  await expect(errors).toBeVisible();
  await expect(errors.locator('li[data-line="6"]').first()).toContainText('A mat4 multiplies a vec4, not a vec3');
  await expect(errors).toContainText('The last shader that worked keeps running.');
  // The editor marks line 6 (a lint range on it, a mark in its gutter).
  await expect(card.locator('.cm-lintRange-error')).toHaveCount(1);
  const marked = await card.locator('.cm-lintRange-error').evaluate((e) => e.closest('.cm-line')!.textContent);
  expect(marked).toContain('* position;');
  // A screen reader hears it after a pause.
  await expect(card.locator('.shader-status')).toContainText('Line 6: A mat4 multiplies a vec4');
  // Nothing changed: the wave runs on.
  expect(await app.evaluate(() => window.pipeline.probe().clip)).toEqual(running);
  expect(await app.evaluate(() => window.pipeline.getState().shader)).toContain('sin(4.0');

  // gl_Position never written: told on the line of main().
  await typeSource(withBody('vec4 p = vec4(position, 1.0);'));
  await expect(errors.locator('li[data-line="5"]')).toContainText('gl_Position is never written');
  // A name not declared.
  await typeSource(withBody('gl_Position = projectionMatrix * viewMatrix * modelMatrx * vec4(position, 1.0);'));
  await expect(errors.locator('li[data-line="6"]')).toContainText('“modelMatrx” is not declared');
  // A loop is refused before the driver sees it.
  await typeSource(withBody('for (int i = 0; i < 3; i++) {}\ngl_Position = vec4(position, 1.0);'));
  await expect(errors.locator('li[data-line="6"]')).toContainText('loops');
  // Fixed: it runs, the errors go, and the pause makes it one undo step.
  await typeSource(withBody('gl_Position = projectionMatrix * vec4(position, 1.0);'));
  await expect(errors).toBeHidden();
  await expect(card.locator('.shader-status')).toHaveText('Your shader compiled and runs.');
  await expect(card.locator('.cm-lintRange-error')).toHaveCount(0);
  await expect
    .poll(() => app.evaluate(() => window.pipeline.getState().shader))
    .toBe(withBody('gl_Position = projectionMatrix * vec4(position, 1.0);'));
  // The page's undo (the toolbar's) goes back to the wave, and the editor shows it.
  await app.locator('button', { hasText: 'Undo' }).click();
  await expect.poll(() => app.evaluate(() => window.pipeline.getState().shader)).toContain('sin(4.0');
  await expect(editor).toContainText('sin(4.0 * p.x)');
});

test('the views from clip space on draw the shader’s picture: three presets, measured and looked at', async ({
  app,
}) => {
  const card = await openCard(app);
  const pictures = async () => ({
    clip: await surface(app, 'clip').screenshot(),
    ndc: await surface(app, 'ndc').screenshot(),
    screen: await surface(app, 'screen').screenshot(),
    world: await surface(app, 'world').screenshot(),
  });
  await settle(app);
  const plain = await pictures();
  for (const id of ['regrouped', 'wave', 'wrong-order', 'no-projection']) {
    await card.locator(`button[data-preset="${id}"]`).click();
    await settle(app);
    const now = await pictures();
    for (const space of ['clip', 'ndc', 'screen'] as const) {
      const d = await pngDiff(app, plain[space], now[space], 30);
      if (id === 'regrouped') expect(d.count, `${id} ${space}: the same picture`).toBeLessThan(0.002 * d.total);
      else expect(d.count, `${id} ${space}: another picture`).toBeGreaterThan(0.003 * d.total);
    }
    // World space comes before the shader: it does not change.
    const w = await pngDiff(app, plain.world, now.world, 30);
    expect(w.count, `${id} world`).toBeLessThan(0.002 * w.total);
    // In the camera's image the model is where the preset's gl_Position puts it by gl-matrix: every vertex taken
    // through the preset, divided and put through the viewport by the reference, spans the box its pixels lie in.
    // (Not for the wrong order, whose picture has vertices behind the eye: clipping makes its own corners there.)
    if (id === 'wrong-order') continue;
    const s = (await app.evaluate(() => window.pipeline.getState())) as unknown as StateLike;
    const f = modelById('letter-f');
    const clips = Array.from({ length: f.vertices.length / 3 }, (_, i) => presetClip(id, s, [...vertexOf(f, i)]));
    expect(
      clips.every((c) => c[3]! > 0),
      `${id}: every vertex in front of the eye`,
    ).toBe(true);
    const at = clips.map((c) => referenceWindowOf(s, c));
    const xs = at.map((p) => p[0]!),
      ys = at.map((p) => p[1]!);
    const placed = await screenPixelsInBounds(app, {
      x0: Math.min(...xs),
      y0: Math.min(...ys),
      x1: Math.max(...xs),
      y1: Math.max(...ys),
    });
    // (Without P, gl_Position is the view space's point with w = 1: the model lies beyond the depth range, and all of it
    // is clipped away; the camera's image must show none of it.)
    const low = s.depth?.range === 'ZO' ? 0 : -1;
    if (clips.every((c) => c[2]! / c[3]! < low || c[2]! / c[3]! > 1)) {
      expect(placed, `${id}: all of it clipped, nothing drawn`).toEqual({ inside: 0, outside: 0 });
      continue;
    }
    expect(placed.inside, `${id}: the model is drawn`).toBeGreaterThan(200);
    expect(placed.outside, `${id}: drawn where the reference puts it`).toBeLessThanOrEqual(0.01 * placed.inside);
    if (id !== 'regrouped') {
      for (const space of ['clip', 'ndc', 'screen'] as const) await shot(surface(app, space), `shader-${id}-${space}`);
    }
  }
});

test('a vertex is picked where the shader put it, in the views after it', async ({ app }) => {
  const card = await openCard(app);
  await card.locator('button[data-preset="no-projection"]').click();
  await settle(app);
  // Where the screen view shows vertex 3 now, by the reference: its gl_Position through the preset (V · M · p, by
  // gl-matrix), divided and put through the viewport, then the view's own map from window pixels to the page.
  await app.evaluate(() => window.pipeline.setState({ probe: 0 }));
  await settle(app);
  const s = (await app.evaluate(() => window.pipeline.getState())) as unknown as StateLike;
  const c = presetClip('no-projection', s, [...vertexOf(modelById('letter-f'), 3)]);
  const w = referenceWindowOf(s, c);
  const [x, y] = (await pageMapOf(app, 'screen'))([w[0]!, w[1]!, 0]);
  await app.mouse.click(x, y);
  await expect.poll(() => app.evaluate(() => window.pipeline.getState().probe)).toBe(3);
});

test('the shader travels in the link, with undo and redo, and a reload keeps it', async ({ app }) => {
  const card = await openCard(app);
  await card.locator('button[data-preset="wave"]').click();
  await expect.poll(() => new URL(app.url()).searchParams.get('shader')).toContain('sin(4.0 * p.x)');
  const probe = await app.evaluate(() => window.pipeline.probe());
  const link = app.url();
  const other = await app.context().newPage();
  await other.goto(link);
  await other.waitForFunction(() => typeof window.pipeline?.shader?.get === 'function');
  expect(await other.evaluate(() => window.pipeline.shader.get())).toBe(
    await app.evaluate(() => window.pipeline.shader.get()),
  );
  expect((await other.evaluate(() => window.pipeline.probe())).clip).toEqual(probe.clip);
  await expect(other.locator('.notice')).toBeHidden();
  await other.close();
  // Undo, redo, and the scene kept for the next visit.
  await app.locator('button', { hasText: 'Undo' }).click();
  expect(await app.evaluate(() => window.pipeline.getState().shader)).toBeNull();
  await app.locator('button', { hasText: 'Redo' }).click();
  expect(await app.evaluate(() => window.pipeline.getState().shader)).toContain('sin(4.0');
  // The scene is kept for the next visit (twice a second at most): with the shader in it. (Polled until the kept
  // scene is the link's and has the shader: the undo's scene, kept before the redo's, is the link's too for a while.)
  await expect
    .poll(() =>
      app.evaluate(() => {
        const kept = localStorage.getItem('pipeline-visualizer:scene');
        return kept === location.search && (new URLSearchParams(kept).get('shader') ?? '').includes('sin(4.0');
      }),
    )
    .toBe(true);
  expect(new URL(app.url()).searchParams.get('shader')).toContain('sin(4.0');
  await app.goto('/');
  await app.waitForFunction(() => typeof window.pipeline?.getState === 'function');
  expect(await app.evaluate(() => window.pipeline.getState().shader)).toContain('sin(4.0');
});

watchedTest('a hostile or broken shader in a link is refused with a message; the scene stands', async ({ page }) => {
  const loop = withBody('for (;;) {}\ngl_Position = vec4(position, 1.0);');
  const broken = withBody('gl_Position = vec3(position);');
  const script = `${withBody('gl_Position = vec4(position, 1.0);')}</li><img src=x onerror="window.__ran=1"><script>window.__ran=1</script>`;
  for (const [bad, says] of [
    [loop, 'loops are not run'],
    [broken, 'gl_Position is a vec4'],
    ['\u0000\u0007', 'control character'],
    [script, 'GLSL could not read'],
  ] as const) {
    await page.goto(`/?near=2&shader=${encodeURIComponent(bad)}`);
    await page.waitForFunction(() => typeof window.pipeline?.getState === 'function');
    const notice = page.locator('.notice li[data-param="shader"]');
    await expect(notice).toContainText(says);
    const s = await page.evaluate(() => window.pipeline.getState());
    expect(s.shader).toBeNull();
    expect(s.projection.perspective.near).toBe(2);
    // Text, never markup: nothing of it ran.
    expect(await page.locator('.notice img').count()).toBe(0);
    expect(await page.evaluate(() => (window as unknown as { __ran?: number }).__ran)).toBeUndefined();
  }
  // Over 16 kB (a link that long is refused by most hosts before the page sees it; the API is told the same).
  const long = await page.evaluate(
    (s) => window.pipeline.shader.set(s),
    `${withBody('gl_Position = vec4(position, 1.0);')}//${'x'.repeat(17000)}`,
  );
  expect(long).toMatchObject({ ok: false, errors: [{ line: null, message: expect.stringContaining('16 kB') }] });
});

test('pipeline.shader: set answers with the errors and their lines and changes nothing on one; get, reset; probe follows', async ({
  app,
}) => {
  const r = await app.evaluate(() =>
    window.pipeline.shader.set(
      '#version 300 es\nin vec3 position;\nvoid main() {\n  gl_Position = vec4(position, 1.0)\n}\n',
    ),
  );
  expect(r.ok).toBe(false);
  if (r.ok) return;
  expect(r.errors[0]!.line).toBe(5);
  expect(r.errors[0]!.message).toMatch(/syntax error/);
  expect(await app.evaluate(() => window.pipeline.getState().shader)).toBeNull();
  const def = await app.evaluate(() => window.pipeline.shader.get());
  expect(def).toContain('gl_Position = projectionMatrix * viewMatrix * modelMatrix * vec4(position, 1.0);');
  const before = await app.evaluate(() => window.pipeline.probe());
  expect(
    await app.evaluate(() =>
      window.pipeline.shader.set(
        '#version 300 es\nin vec3 position;\nvoid main() {\n  gl_Position = vec4(position, 2.0);\n}\n',
      ),
    ),
  ).toEqual({ ok: true });
  const after = await app.evaluate(() => window.pipeline.probe());
  expect(after.clip).toEqual([...before.object.slice(0, 3).map(Math.fround), 2]);
  expect(await app.evaluate(() => window.pipeline.shader.set(42 as unknown as string))).toMatchObject({ ok: false });
  expect(await app.evaluate(() => window.pipeline.shader.reset())).toEqual({ ok: true });
  expect(await app.evaluate(() => window.pipeline.probe().clip)).toEqual(before.clip);
  expect(await app.evaluate(() => window.pipeline.shader.get())).toBe(def);
});

/** Keep each WebGL 2 context the page makes, so that a test can lose the shader's (a 1 × 1 canvas of its own). */
async function keepContexts(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const kept: WebGL2RenderingContext[] = [];
    (window as unknown as { __contexts: typeof kept }).__contexts = kept;
    const original = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, ...args: unknown[]) {
      const c = (original as (...a: unknown[]) => unknown).apply(this, args);
      if (args[0] === 'webgl2' && c) kept.push(c as WebGL2RenderingContext);
      return c;
    } as typeof original;
  });
}

watchedTest(
  'a lost context stops the shader: the views show the matrices and say why, and it runs again only when the student asks',
  async ({ page }) => {
    await keepContexts(page);
    await page.goto('/');
    await page.waitForFunction(() => typeof window.pipeline?.shader?.get === 'function');
    const matrices = await page.evaluate(() => window.pipeline.probe().clip);
    const wave = withBody(
      'vec3 p = position;\np.y += 0.2 * sin(4.0 * p.x);\ngl_Position = projectionMatrix * viewMatrix * modelMatrix * vec4(p, 1.0);',
    );
    expect(await page.evaluate((s) => window.pipeline.shader.set(s), wave)).toEqual({ ok: true });
    const running = await page.evaluate(() => window.pipeline.probe().clip);
    expect(running).not.toEqual(matrices);
    await page.locator('details.shader-card summary').click();
    const contexts = () =>
      page.evaluate(
        () =>
          (window as unknown as { __contexts: WebGL2RenderingContext[] }).__contexts.filter(
            (c) => c.canvas.width === 1 && c.canvas.height === 1,
          ).length,
      );
    expect(await contexts()).toBe(1);
    await page.evaluate(() =>
      (window as unknown as { __contexts: WebGL2RenderingContext[] }).__contexts
        .find((c) => c.canvas.width === 1)!
        .getExtension('WEBGL_lose_context')!
        .loseContext(),
    );
    const stopped = page.locator('.shader-stopped');
    await expect(stopped).toContainText('The views show the matrices’ picture until you run the shader again');
    // Nothing runs the shader by itself: the probe is the matrices' (by the page's own numbers before the shader),
    // the student's shader is still the document's, and no new context is made while the page waits.
    await expect.poll(() => page.evaluate(() => window.pipeline.probe().clip)).toEqual(matrices);
    expect(await page.evaluate(() => window.pipeline.shader.get())).toBe(wave);
    await settle(page);
    expect(await contexts()).toBe(1);
    // The student asks: the shader runs again, in a new context; the views' own context was never touched.
    await stopped.getByRole('button', { name: 'Run the shader again' }).click();
    await expect.poll(() => page.evaluate(() => window.pipeline.probe().clip)).toEqual(running);
    await expect(stopped).toBeHidden();
    expect(await contexts()).toBe(2);
    await expect(page.locator('.context-notice')).toBeHidden();
  },
);

watchedTest(
  'a shader whose trial run over a few vertices takes too long is refused, from a link too; the matrices draw',
  async ({ page }) => {
    // A GPU that takes 300 ms to give gl_Position back for one shader: its readback waits that long (the page times
    // the whole run, readback included). Which shader: the one that writes w = 7.
    await page.addInitScript(() => {
      const original = WebGL2RenderingContext.prototype.getBufferSubData;
      const slowSources = new WeakSet<WebGLProgram>();
      const link = WebGL2RenderingContext.prototype.linkProgram;
      const shaderSource = WebGL2RenderingContext.prototype.shaderSource;
      const sources = new WeakMap<WebGLShader, string>();
      WebGL2RenderingContext.prototype.shaderSource = function (shader, src) {
        sources.set(shader, src);
        return shaderSource.call(this, shader, src);
      };
      WebGL2RenderingContext.prototype.linkProgram = function (program) {
        for (const sh of this.getAttachedShaders(program) ?? [])
          if (/7\.0\)/.test(sources.get(sh) ?? '')) slowSources.add(program);
        return link.call(this, program);
      };
      WebGL2RenderingContext.prototype.getBufferSubData = function (this: WebGL2RenderingContext, ...args: unknown[]) {
        const program = this.getParameter(this.CURRENT_PROGRAM) as WebGLProgram | null;
        if (program && slowSources.has(program)) {
          const until = performance.now() + 300;
          while (performance.now() < until);
        }
        return (original as (...a: unknown[]) => void).apply(this, args);
      } as typeof original;
    });
    const slow = withBody('gl_Position = vec4(position, 7.0);');
    await page.goto(`/?shader=${encodeURIComponent(slow)}`);
    await ready(page);
    await expect(page.locator('.notice li[data-param="shader"]')).toContainText(
      /took \d+ ms over 8 vertices \(at most 250\)/,
    );
    expect(await page.evaluate(() => window.pipeline.getState().shader)).toBeNull();
    expect((await page.evaluate(() => window.pipeline.probe().clip))[3]).not.toBe(7);
    // Through the API too, with the same words; a shader that is quick is taken.
    const r = (await page.evaluate((s) => window.pipeline.shader.set(s), slow)) as {
      ok: boolean;
      errors: { message: string }[];
    };
    expect(r.ok).toBe(false);
    expect(r.errors[0]!.message).toMatch(/over the whole model it would stall the page/);
    expect(
      await page.evaluate((s) => window.pipeline.shader.set(s), withBody('gl_Position = vec4(position, 3.0);')),
    ).toEqual({ ok: true });
    expect((await page.evaluate(() => window.pipeline.probe().clip))[3]).toBe(3);
  },
);

watchedTest('a slide shows the shader card alone beside its views, the shader from its link', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 720 });
  const wave = withBody(
    'vec3 p = position;\np.y += 0.2 * sin(4.0 * p.x);\ngl_Position = projectionMatrix * viewMatrix * modelMatrix * vec4(p, 1.0);',
  );
  await page.goto(`/?embed=1&views=clip,screen&panels=shader&shader=${encodeURIComponent(wave)}`);
  await page.waitForFunction(() => typeof window.pipeline?.practice === 'object');
  const card = page.locator('details.shader-card');
  await expect(card).toBeVisible();
  for (const other of ['.probe-panel', 'details.worked', '.strip-wrap', 'header.bar'])
    await expect(page.locator(other)).toBeHidden();
  await card.locator('summary').click();
  await expect(card.locator('.cm-content')).toContainText('sin(4.0 * p.x)');
  await expect(card.locator('.shader-verdict')).toContainText('is not P · V · M · (p, 1)');
  await settle(page);
  await shot(page, 'shader-slide');
});

test('the card by keyboard alone, read by axe with an error shown, in the dark and projector themes, at a projector’s and a phone’s size', async ({
  app,
}) => {
  const { default: AxeBuilder } = await import('@axe-core/playwright');
  await app.setViewportSize({ width: 1280, height: 720 });
  const card = app.locator('details.shader-card');
  // To the card's summary by focus, opened with Enter; Tab reaches the presets, then the editor.
  await card.locator('summary').focus();
  await app.keyboard.press('Enter');
  await expect(card.locator('.cm-content')).toBeVisible();
  // Open, the card stays inside the panel's scroller: the page itself does not grow a scroll.
  expect(await app.evaluate(() => document.documentElement.scrollHeight)).toBeLessThanOrEqual(720);
  await card.locator('button[data-preset="wave"]').focus();
  await app.keyboard.press('Enter');
  await expect.poll(() => app.evaluate(() => window.pipeline.getState().shader)).toContain('sin(4.0');
  await card.locator('button[data-preset="fisheye"]').focus();
  await app.keyboard.press('Tab');
  // The editor has the focus: the page's keys are left alone there (f is a letter, not full screen; 1 a digit, not a view).
  const focusedInEditor = () =>
    app.evaluate(() => document.activeElement?.shadowRoot?.activeElement?.classList.contains('cm-content') === true);
  await expect.poll(focusedInEditor).toBe(true);
  await app.keyboard.press('Control+End');
  await app.keyboard.type('\nf1');
  await expect(card.locator('.cm-line').last()).toHaveText('f1');
  expect(await app.evaluate(() => window.pipeline.getView().views.length)).toBe(6);
  await expect(card.locator('.shader-errors')).toBeVisible();
  // Tab indents; Escape, then Tab, leaves the editor for the next control.
  await app.keyboard.press('Tab');
  await expect(card.locator('.cm-line').last()).toHaveText(/^\s+f1$/);
  await app.keyboard.press('Escape');
  await app.keyboard.press('Tab');
  await expect.poll(focusedInEditor).toBe(false);
  for (const theme of ['dark', 'projector'] as const) {
    await app.evaluate((t) => window.pipeline.setView({ theme: t }), theme);
    await settle(app);
    const r = await new AxeBuilder({ page: app }).include('details.shader-card').analyze();
    expect(
      r.violations.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`),
      theme,
    ).toEqual([]);
    await card.scrollIntoViewIfNeeded();
    await shot(card, `shader-card-${theme}`);
  }
  // A phone: the card fits the panel's width, nothing of it is cut off at the side.
  await app.setViewportSize({ width: 390, height: 844 });
  await settle(app);
  if (!(await card.isVisible())) await app.locator('header.bar button', { hasText: 'Panel' }).click();
  await card.scrollIntoViewIfNeeded();
  await expect(card.locator('.cm-content')).toBeVisible();
  expect((await card.boundingBox())!.width).toBeGreaterThan(300);
  const overflow = await card.evaluate((el) => {
    const box = el.getBoundingClientRect();
    return [...el.querySelectorAll('button, .shader-editor, .shader-errors')]
      .map((e) => e.getBoundingClientRect())
      .filter((r) => r.width > 0 && (r.left < box.left - 1 || r.right > box.right + 1)).length;
  });
  expect(overflow).toBe(0);
  expect(await card.evaluate((el) => el.getBoundingClientRect().right <= window.innerWidth + 1)).toBe(true);
  await shot(app, 'shader-card-phone');
  // (What was measured: the nine presets' buttons and the editor, all there.)
  expect(
    await card.locator('button[data-preset]').evaluateAll((bs) => bs.map((b) => b.getAttribute('data-preset'))),
  ).toEqual(PRESET_IDS);
  await expect(card.locator('.shader-editor')).toBeVisible();
});

test('fix the shader: the wrong line posed in the card, its mistake named on Check, the fix typed, right; the other cards hidden', async ({
  app,
}) => {
  await app.goto('/#practice=set:shader,compute:2:2:31');
  await app.waitForFunction(() => window.pipeline?.practice?.state().active === true);
  const practice = app.locator('section.practice');
  const card = app.locator('details.shader-card');
  await expect(practice).toBeVisible();
  await expect(card).toBeVisible();
  await expect(app.locator('.probe-panel')).toBeHidden();
  const posed = (await app.evaluate(() => window.pipeline.practice!.state().exercise!.shader))!;
  expect(await app.evaluate(() => window.pipeline.getState().shader)).toBe(posed.source);
  await expect(card.locator('.cm-content')).toContainText('gl_Position');
  await expect(app.locator('.practice-prompt')).toContainText(`line ${posed.line}`);
  // The shader to fix comes right under the exercise.
  const [practiceBox, cardBox] = [await practice.boundingBox(), await card.boundingBox()];
  expect(cardBox!.y).toBeGreaterThanOrEqual(practiceBox!.y + practiceBox!.height - 1);
  expect(cardBox!.y).toBeLessThan(practiceBox!.y + practiceBox!.height + 40);
  // The target picture: the right picture solid, the posed shader's dashed, and they differ.
  const figure = practice.locator('figure.practice-target');
  await expect(figure.locator('g.target line').first()).toBeAttached();
  await expect(figure.locator('g.now line').first()).toBeAttached();
  const lines = () =>
    figure.evaluate((f) =>
      [...f.querySelectorAll('g.now line')].map((l) => ['x1', 'y1', 'x2', 'y2'].map((a) => l.getAttribute(a)).join()),
    );
  const target = await figure.evaluate((f) =>
    [...f.querySelectorAll('g.target line')].map((l) => ['x1', 'y1', 'x2', 'y2'].map((a) => l.getAttribute(a)).join()),
  );
  expect(await lines()).not.toEqual(target);
  // Check as posed: the mistake it makes is named, with no number.
  await practice.locator('button.practice-check').click();
  const verdict = app.locator('.practice-verdict');
  await expect(verdict).toHaveAttribute('data-correct', 'false');
  await expect(verdict).toContainText(/^Not yet\. (It looks as if|The translation is lost)/);
  expect((await verdict.textContent())!).not.toMatch(/\d\.\d{2}/);
  // The student fixes the line in the editor (its text replaced, as typed): the picture follows, and Check is right.
  const editor = card.locator('.cm-content');
  await editor.click();
  await app.keyboard.press('Control+A');
  await app.keyboard.press('Delete');
  await app.keyboard.insertText(
    withBody('gl_Position = projectionMatrix * viewMatrix * modelMatrix * vec4(position, 1.0);'),
  );
  await expect.poll(lines).toEqual(target);
  await practice.locator('button.practice-check').click();
  await expect(verdict).toHaveAttribute('data-correct', 'true');
  await expect(verdict).toContainText('Right: gl_Position is P · V · M · (p, 1) at every vertex');
  await shot(app, 'practice-shader');
  // The next exercise is the matrices' own: the shader card goes, the default shader runs.
  await practice.locator('button.practice-next').click();
  await expect(card).toBeHidden();
  expect(await app.evaluate(() => window.pipeline.getState().shader)).toBeNull();
});

test('fix the shader through the API: { shader: true } checks what the page’s shader gives', async ({ app }) => {
  await app.goto('/#practice=shader:12:1');
  await app.waitForFunction(() => window.pipeline?.practice?.state().active === true);
  const wrong = await app.evaluate(() => window.pipeline.practice!.answer({ shader: true }));
  expect(wrong.correct).toBe(false);
  // Seed 12 at level 1 poses w = 0 (vec4(position, 0.0)): the translation is lost, and the verdict names that mistake.
  expect(await app.evaluate(() => window.pipeline.shader.get())).toContain('vec4(position, 0.0)');
  expect(wrong.mistake?.id).toBe('no-translation');
  expect(
    await app.evaluate(() =>
      window.pipeline.shader.set(
        '#version 300 es\nuniform mat4 modelMatrix, viewMatrix, projectionMatrix;\nin vec3 position;\nvoid main() {\n  gl_Position = (projectionMatrix * viewMatrix) * (modelMatrix * vec4(position, 1.0));\n}\n',
      ),
    ),
  ).toEqual({ ok: true });
  const right = await app.evaluate(() => window.pipeline.practice!.answer({ shader: true }));
  expect(right.correct).toBe(true);
  // Leaving the set brings the scene from before it back, its shader too (the default).
  await app.evaluate(() => window.pipeline.practice!.leave());
  expect(await app.evaluate(() => window.pipeline.getState().shader)).toBeNull();
});

test('a loop in any spelling the browser’s compiler runs is refused: cut by a line continuation, in a macro, in an #if branch, by a link too', async ({
  app,
}) => {
  await app.goto('/');
  await expect.poll(() => app.evaluate(() => typeof window.pipeline?.shader?.set)).toBe('function');
  const loop = 'for (int i = 0; i < 3; i++) s += 1.0;';
  const spellings = [
    // (Not `withBody`, which indents: the line after a continuation goes on from its first character.)
    `${HEAD}  float s = 0.0;\n  f\\\nor (int i = 0; i < 3; i++) s += 1.0;\n  gl_Position = vec4(position, s);\n}\n`,
    `${HEAD}  float s = 0.0;\n  wh\\\r\nile (s < 3.0) s += 1.0;\n  gl_Position = vec4(position, s);\n}\n`,
    `#version 300 es\nuniform mat4 modelMatrix, viewMatrix, projectionMatrix;\nin vec3 position;\n#define L_ fo\\\nr\nvoid main() {\n  float s = 0.0;\n  L_ (int i = 0; i < 3; i++) s += 1.0;\n  gl_Position = vec4(position, s);\n}\n`,
    `#version 300 es\nuniform mat4 modelMatrix, viewMatrix, projectionMatrix;\nin vec3 position;\n#if __VERSION__ >= 300\n#define ID_(x) x\n#endif\nvoid main() {\n  float s = 0.0;\n  ID_(do) { s += 1.0; } while (s < 3.0);\n  gl_Position = vec4(position, s);\n}\n`,
    withBody(`float s = 0.0; // a note \\\n${loop}\ngl_Position = vec4(position, s);`),
  ];
  // Each is a loop the browser's own compiler takes (compiled here in a WebGL 2 context of the test's own)…
  const compiles = await app.evaluate((sources) => {
    const gl = document.createElement('canvas').getContext('webgl2')!;
    return sources.map((src) => {
      const s = gl.createShader(gl.VERTEX_SHADER)!;
      gl.shaderSource(s, src);
      gl.compileShader(s);
      return gl.getShaderParameter(s, gl.COMPILE_STATUS) as boolean;
    });
  }, spellings);
  expect(compiles).toEqual(spellings.map(() => true));
  // …and the page refuses each on a line of its own, with its reason, and keeps the shader it had.
  for (const src of spellings) {
    const r = (await app.evaluate((s) => window.pipeline.shader.set(s), src)) as {
      ok: boolean;
      errors?: { line: number | null; message: string }[];
    };
    expect(r.ok, src).toBe(false);
    expect(
      r.errors!.some((e) => e.line !== null && /loops are not run on this page/.test(e.message)),
      src,
    ).toBe(true);
    expect(await app.evaluate(() => window.pipeline.getState().shader)).toBeNull();
  }
  // A link that carries one opens with the matrices' picture and says why.
  await app.goto(`/?shader=${encodeURIComponent(spellings[0]!)}`);
  await ready(app);
  await expect(app.locator('.notice li[data-param="shader"]')).toContainText('loops are not run');
  expect(await app.evaluate(() => window.pipeline.getState().shader)).toBeNull();
});
