/**
 * The student's vertex shader, as fast as a matrix: on our page alone, in
 * the default scene at 1280 × 720, the time from a key to its pixels read
 * back, for
 *   (a) a key typed in a matrix cell (M_object→world's t_x, the digit typed and Enter),
 *       with the default shader (the matrices draw, as in the default scene),
 *   (b) a key typed in the shader's editor (a digit of the wave's amplitude),
 *       which compiles the shader, runs it over the vertices by transform
 *       feedback, reads gl_Position back and draws the views.
 * In turns (a, b, a, b …) so that the machine's drift falls on both; medians.
 * The target: (b) ≤ 1.5 × (a). `node bench/shader.mjs` after `vite build`, or as
 * part of `npm run bench`.
 */
import { fileURLToPath } from 'node:url';
import { instrument } from './inPage.mjs';
import { launchBrowser, serveRoots } from './serve.mjs';

const KEYS = 15;
const WARMUP = 3;
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

const WAVE = (amplitude) =>
  `#version 300 es\nuniform mat4 modelMatrix, viewMatrix, projectionMatrix;\nin vec3 position;\n\nvoid main() {\n  vec3 p = position;\n  p.y += 0.${amplitude} * sin(4.0 * p.x);\n  gl_Position = projectionMatrix * viewMatrix * modelMatrix * vec4(p, 1.0);\n}\n`;

/** From the key's time stamp to its pixels read back (ms), and whether the picture changed. */
async function keyToPixels(page, press) {
  await page.evaluate(() => {
    window.__pixels = window.__nextPixels();
  });
  await press();
  return page.evaluate(async () => {
    const { t, hash } = await window.__pixels;
    return { ms: t - window.__inputAt, hash };
  });
}

export async function shaderBench(browser, base) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
  await page.addInitScript(instrument);
  await page.goto(`${base}/app/`);
  await page.waitForFunction(() => performance.getEntriesByName('panels-ready').length > 0);
  // The wave, in the card's editor; the caret on the amplitude's digit.
  const card = page.locator('details.shader-card');
  await card.locator('summary').click();
  await card.locator('.cm-content').waitFor();
  await page.evaluate((s) => window.pipeline.shader.set(s), WAVE(2));
  await sleep(500);
  const cell = page.locator('.stage[data-stage="modeling"] input.cell').nth(3); // row 1, column 4: t_x
  const cells = [],
    editor = [];
  let unchanged = 0,
    before = null;
  const count = (r) => {
    if (r.hash === before) unchanged++;
    before = r.hash;
    return r.ms;
  };
  for (let k = 0; k < KEYS + WARMUP; k++) {
    await page.evaluate(() => window.pipeline.shader.reset());
    await sleep(150);
    // (a) the cell: t_x between 1.9 and 1.8, the last digit typed, then Enter.
    await cell.click();
    await cell.press('End');
    await cell.press('Backspace');
    const a = await keyToPixels(page, () => cell.press(k % 2 ? '9' : '8').then(() => cell.press('Enter')));
    await sleep(150);
    // (b) the editor: the wave runs; then its amplitude's digit, 2 ↔ 3 (select it, type the other).
    await page.evaluate((src) => window.pipeline.shader.set(src), WAVE(k % 2 ? 3 : 2));
    await sleep(150);
    const line = card.locator('.cm-line', { hasText: 'p.y +=' });
    await line.click();
    await page.keyboard.press('End');
    for (let i = 0; i < ' * sin(4.0 * p.x);'.length; i++) await page.keyboard.press('ArrowLeft');
    await page.keyboard.press('Shift+ArrowLeft');
    const b = await keyToPixels(page, () => page.keyboard.press(k % 2 ? '2' : '3'));
    await sleep(150);
    if (k >= WARMUP) {
      cells.push(count(a));
      editor.push(count(b));
    }
  }
  const shaderNow = await page.evaluate(() => window.pipeline.getState().shader);
  if (!shaderNow?.includes('sin(4.0 * p.x)')) throw new Error('bench: the shader typed in the editor was lost');
  await page.close();
  const cellMs = median(cells),
    editorMs = median(editor);
  return {
    matrixCellKeyToPixelsMs: +cellMs.toFixed(1),
    shaderKeyToPixelsMs: +editorMs.toFixed(1),
    ratio: +(editorMs / cellMs).toFixed(3),
    target: 1.5,
    picturesUnchanged: unchanged,
  };
}

// On its own: `node bench/shader.mjs` (after `vite build`).
if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const { server, base } = await serveRoots({ '/app/': 'dist' });
  const browser = await launchBrowser();
  console.log(JSON.stringify(await shaderBench(browser, base), null, 2));
  await browser.close();
  server.close();
}
