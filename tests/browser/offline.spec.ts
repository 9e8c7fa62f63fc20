import { test, expect } from '@playwright/test';
import { resolve } from 'node:path';
import { countDraws, settle, shot } from './fixtures';
// @ts-expect-error (a JavaScript module: the bench runs on Node without a build)
import { onSlowNetwork } from '../../bench/network.mjs';

test('the single-file build works from file:// with no network', async ({ page }) => {
  const errors: string[] = [];
  const requests: string[] = [];
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('request', (r) => {
    if (!r.url().startsWith('file:') && !r.url().startsWith('data:') && !r.url().startsWith('blob:'))
      requests.push(r.url());
  });
  await page.addInitScript(countDraws);
  await page.goto(`file://${resolve('dist-single/index.html')}?model=cube`);
  await page.waitForFunction(() => typeof window.pipeline?.getState === 'function');
  await settle(page);
  expect(await page.evaluate(() => window.pipeline.getState().model)).toBe('cube');
  await expect(page.locator('.view[data-space]')).toHaveCount(6);
  // KaTeX is inlined too: the formulas get typeset.
  await expect(page.locator('.stage[data-stage="projection"] .symbolic.typeset .katex')).toBeVisible({
    timeout: 15000,
  });
  await shot(page, 'single-file');
  // A model file is read on the page here (no worker file beside the one file).
  await page.locator('#model-file').setInputFiles('tests/fixtures/tetrahedron.stl');
  await expect(page.locator('.model-file-status')).toContainText(
    '“tetrahedron.stl”: 4 vertices (merged by position from the 12 corners listed), 4 triangles',
  );
  expect(await page.evaluate(() => window.pipeline.getState().model)).toBe('file');
  expect(requests, 'network requests').toEqual([]);
  expect(errors).toEqual([]);
});

/** Load a page, recording errors, Content-Security-Policy violations and failed or non-200 responses. */
async function loadWatched(page: import('@playwright/test').Page, url: string) {
  const errors: string[] = [];
  const bad: string[] = [];
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('requestfailed', (r) => bad.push(`${r.url()} ${r.failure()?.errorText}`));
  page.on('response', (r) => r.status() >= 400 && bad.push(`${r.url()} ${r.status()}`));
  await page.addInitScript(() => {
    (window as unknown as { __csp: string[] }).__csp = [];
    document.addEventListener('securitypolicyviolation', (e) =>
      (window as unknown as { __csp: string[] }).__csp.push(
        `${e.violatedDirective} ${e.blockedURI} ${e.sourceFile}:${e.lineNumber}`,
      ),
    );
  });
  await page.addInitScript(countDraws);
  const response = await page.goto(url);
  await page.waitForFunction(() => typeof window.pipeline?.getState === 'function');
  await settle(page);
  // KaTeX (a chunk loaded after the first frame, with its fonts) typesets the formulas.
  await expect(page.locator('.stage[data-stage="projection"] .symbolic.typeset .katex')).toBeVisible({
    timeout: 15000,
  });
  return {
    response: response!,
    errors,
    bad,
    csp: () => page.evaluate(() => (window as unknown as { __csp: string[] }).__csp),
  };
}

test('the app works under a strict Content-Security-Policy: no inline script, no eval, no inline style', async ({
  page,
}) => {
  const r = await loadWatched(page, 'http://127.0.0.1:4174/?model=cube');
  const policy = r.response.headers()['content-security-policy'] ?? '';
  expect(policy).toContain("script-src 'self'");
  expect(policy).not.toContain('unsafe');
  // Edit through the UI and the API: still no violation.
  await page.locator('#projection-perspective-fovyDeg').fill('55');
  await page.locator('#projection-perspective-fovyDeg').press('Enter');
  await page.evaluate(() => window.pipeline.setView({ theme: 'projector' }));
  await settle(page);
  expect(await page.evaluate(() => window.pipeline.getState().projection.perspective.fovyDeg)).toBe(55);
  // The worker that reads a model file is a script of the page's own origin: allowed.
  await page.locator('#model-file').setInputFiles('tests/fixtures/tetrahedron.glb');
  await expect(page.locator('.model-file-status')).toContainText(
    '“tetrahedron.glb”: 4 vertices (as the file lists them), 4 triangles',
  );
  // The shader's editor (CodeMirror, its styles in a shadow root's constructed sheet) and a shader typed in it.
  await page.locator('details.shader-card summary').click();
  await page.locator('details.shader-card .cm-content').click();
  await page.keyboard.press('Control+End');
  await page.keyboard.type('\n// a comment');
  await expect(page.locator('details.shader-card .cm-line').last()).toHaveText('// a comment');
  await page.locator('details.shader-card button[data-preset="wave"]').click();
  await expect.poll(() => page.evaluate(() => window.pipeline.getState().shader)).toContain('sin(4.0');
  expect(await r.csp()).toEqual([]);
  expect(r.errors).toEqual([]);
  expect(r.bad).toEqual([]);
  await shot(page, 'csp');
  // The control: the policy is really enforced here, and the watch sees a violation.
  await page.evaluate(() => {
    const s = document.createElement('script');
    s.textContent = 'window.__ran = 1';
    document.head.append(s);
  });
  expect(await page.evaluate(() => (window as unknown as { __ran?: number }).__ran)).toBeUndefined();
  await expect.poll(async () => (await r.csp()).some((v) => v.startsWith('script-src'))).toBe(true);
});

test('the static build works under a sub-path', async ({ page }) => {
  const base = 'http://127.0.0.1:4174/course/graphics/visualizer/';
  const loaded: string[] = [];
  page.on('request', (q) => loaded.push(q.url()));
  const r = await loadWatched(page, `${base}?model=cube&views=world,screen`);
  expect(r.bad).toEqual([]);
  expect(r.errors).toEqual([]);
  // Every script, style and font came from under the sub-path.
  const assets = loaded.filter((u) => /\.(js|css|woff2?|ttf)$/.test(new URL(u).pathname));
  expect(assets.length).toBeGreaterThan(2);
  for (const u of assets) expect(u.startsWith(base)).toBe(true);
  expect(await page.evaluate(() => window.pipeline.getView().views)).toEqual(['world', 'screen']);
  // The URL keeps the sub-path while it follows edits.
  await page.evaluate(() => window.pipeline.setState({ probe: 2 }));
  await expect.poll(() => page.url()).toContain('/course/graphics/visualizer/?');
  await expect.poll(() => new URL(page.url()).searchParams.get('probe')).toBe('2'); // (the new entry is pushed after the frame)
});

/** Our page's loading, by its panels' being ready: its first script, live and inert preloads, and what it fetched. */
async function loadingOf(page: import('@playwright/test').Page) {
  await page.goto('http://127.0.0.1:4174/');
  await page.waitForFunction(() => performance.getEntriesByName('panels-ready').length > 0, undefined, {
    timeout: 60_000,
  });
  return page.evaluate(() => {
    const ready = performance.getEntriesByName('panels-ready')[0]!.startTime;
    const first = performance.getEntriesByName('first-frame')[0]!.startTime;
    const file = (url: string) => new URL(url).pathname.split('/').pop()!;
    const src = document.querySelector<HTMLScriptElement>('script[type="module"][src]')!.src;
    const came = performance.getEntriesByName(src)[0] as PerformanceResourceTiming;
    return {
      first,
      scriptMs: came.responseEnd - came.startTime,
      script: file(src),
      inert: document.querySelector<HTMLTemplateElement>('template#after-first-frame')!.content.children.length,
      preloads: [...document.querySelectorAll<HTMLLinkElement>('link[data-after-first-frame]')].map((l) => ({
        file: file(l.href),
        rel: l.rel,
      })),
      fetched: (performance.getEntriesByType('resource') as PerformanceResourceTiming[])
        .filter((e) => e.responseEnd <= ready && /\.(js|css)$/.test(new URL(e.name).pathname))
        .map((e) => ({ file: file(e.name), start: e.startTime, end: e.responseEnd })),
    };
  });
}

test('on a slow network, what the page loads right after its first frame is preloaded once its first script has come', async ({
  page,
}) => {
  await onSlowNetwork(await page.context().newCDPSession(page));
  const got = await loadingOf(page);
  const preloaded = got.preloads.map((p) => p.file);
  expect(got.inert).toBe(0);
  // The chunk of the panels, the API and the views' controls, its styles, and the document's schema.
  expect(preloaded).toContainEqual(expect.stringMatching(/^afterFirstFrame-.*\.js$/));
  expect(preloaded).toContainEqual(expect.stringMatching(/^afterFirstFrame-.*\.css$/));
  expect(preloaded).toContainEqual(expect.stringMatching(/^documentSchema-.*\.js$/));
  expect(new Set(got.preloads.map((p) => p.rel))).toEqual(new Set(['modulepreload', 'preload']));
  // Each asked for once the first frame's script had come (not sharing the network with it), and before the first
  // frame; and fetched once: the imports after the first frame took the preloaded modules.
  const scriptEnd = got.fetched.find((f) => f.file === got.script)!.end;
  for (const file of preloaded) {
    const fetches = got.fetched.filter((f) => f.file === file);
    expect(fetches, file).toHaveLength(1);
    expect(fetches[0]!.start, file).toBeGreaterThanOrEqual(scriptEnd);
    expect(fetches[0]!.start, file).toBeLessThan(got.first);
  }
});

test('on a fast network the preloads stay inert: what comes after the first frame is asked for after it', async ({
  page,
}) => {
  const got = await loadingOf(page);
  // (The rule, src/ui/later.ts: live when the first script took over 250 ms to come; a loaded machine may be so slow.)
  if (got.scriptMs > 250) {
    expect(got.preloads.length).toBeGreaterThan(5);
    return;
  }
  expect(got.preloads).toEqual([]);
  expect(got.inert).toBeGreaterThan(5);
  const later = got.fetched.filter((f) => /^afterFirstFrame-.*\.js$/.test(f.file));
  expect(later).toHaveLength(1);
  expect(later[0]!.start).toBeGreaterThan(got.first);
});
