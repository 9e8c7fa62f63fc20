/**
 * What a user feels, measured the same way in the visualizer and in the bare
 * three.js page (bench/baseline) at one window size:
 *   - edit → pixels: from an edit to its pixels read back, median of EDITS
 *     edits, for an edit through the API (setState; the bare page's edit())
 *     and for a real key press on a slider (from the keydown's time stamp);
 *   - drag: the frames drawn per second while a slider and a handle (the bare
 *     page: its canvas) are dragged for DRAG_S seconds, a pointer move every
 *     16 ms, and the longest task meanwhile;
 *   - cold load: from navigation (a fresh context, nothing cached) to the
 *     first frame of the views, and to the teaching panels ready.
 */
import { instrument, watchLongTasks, longTasks, farHandle } from './inPage.mjs';

export const EDITS = 25;
const WARMUP = 4;
export const DRAG_S = 3;
const LOADS = 3;

const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

/** The two sides' ways of doing the same things. */
export const SIDES = {
  ours: {
    /** An edit through the API: θ_fovy between two values (it changes the world, view, clip, NDC and screen views). */
    edit: (k) => window.pipeline.setState({ projection: { perspective: { fovyDeg: k % 2 ? 40 : 46 } } }),
    slider: 'input.param-slider[aria-label^="theta fovy"]',
    ready: () => performance.getEntriesByName('panels-ready').length > 0,
    handle: (page) => farHandle(page, 500),
    /** The handle's drag: towards the eye and back (the far plane moves). */
    handlePath: (at, i) => ({ x: at.x - 40 * Math.abs(Math.sin(i / 10)), y: at.y + 10 * Math.abs(Math.sin(i / 10)) }),
  },
  bare: {
    edit: (k) => window.__bench.edit(k % 2 ? 0.3 : 0.6),
    slider: '#s',
    ready: () => performance.getEntriesByName('first-frame').length > 0,
    handle: async (page) => {
      const box = await page.locator('canvas').boundingBox();
      return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
    },
    handlePath: (at, i) => ({ x: at.x - 40 * Math.abs(Math.sin(i / 10)), y: at.y + 10 * Math.abs(Math.sin(i / 10)) }),
  },
};

async function open(browser, url, viewport, side) {
  const page = await browser.newPage({ viewport });
  await page.addInitScript(instrument);
  await page.goto(url);
  await page.waitForFunction(SIDES[side].ready);
  await page.waitForTimeout(800);
  return page;
}

/** Edits through the API: each to its pixels read back; checks that every edit changed the picture. */
async function editLatency(page, side) {
  return page.evaluate(
    async ({ n, warmup, edit }) => {
      const doEdit = new Function(`return (${edit})`)();
      const times = [];
      let before = null, unchanged = 0;
      for (let k = 0; k < n + warmup; k++) {
        const pixels = window.__nextPixels();
        const t0 = performance.now();
        doEdit(k);
        const { t, hash } = await pixels;
        if (k >= warmup) times.push(t - t0);
        if (hash === before) unchanged++;
        before = hash;
        await new Promise((r) => setTimeout(r, 150)); // the page stands still before the next edit
      }
      return { times, unchanged };
    },
    { n: EDITS, warmup: WARMUP, edit: SIDES[side].edit.toString() },
  );
}

/** Key presses on the slider (focused), each from the keydown to its pixels read back. */
async function sliderLatency(page, side) {
  const slider = page.locator(SIDES[side].slider);
  await slider.scrollIntoViewIfNeeded();
  await slider.focus();
  const times = [];
  let before = null, unchanged = 0;
  for (let k = 0; k < EDITS + WARMUP; k++) {
    await page.evaluate(() => void (window.__pixels = window.__nextPixels()));
    await page.keyboard.press(k % 2 ? 'ArrowLeft' : 'ArrowRight');
    const { t, hash, at } = await page.evaluate(async () => ({ ...(await window.__pixels), at: window.__inputAt }));
    if (k >= WARMUP) times.push(t - at);
    if (hash === before) unchanged++;
    before = hash;
    await sleep(150);
  }
  return { times, unchanged };
}

/** Frames drawn per second while the pointer drags from `at` along `path`, a move every 16 ms. */
async function dragRate(page, at, path) {
  await page.mouse.move(at.x, at.y);
  await page.waitForTimeout(300);
  await watchLongTasks(page);
  await page.mouse.down();
  const f0 = await page.evaluate(() => ({ frames: window.__frames, moves: window.__moves, t: performance.now() }));
  const end = Date.now() + DRAG_S * 1000;
  for (let i = 1, next = Date.now(); Date.now() < end; i++) {
    const p = path(at, i);
    await page.mouse.move(p.x, p.y);
    next += 16;
    const wait = next - Date.now();
    if (wait > 0) await sleep(wait);
  }
  const f1 = await page.evaluate(() => ({ frames: window.__frames, moves: window.__moves, t: performance.now() }));
  await page.mouse.up();
  await page.waitForTimeout(500);
  const { tasks } = await longTasks(page);
  const s = (f1.t - f0.t) / 1000;
  return { fps: +((f1.frames - f0.frames) / s).toFixed(1), movesPerS: +((f1.moves - f0.moves) / s).toFixed(1), longestTaskMs: Math.max(0, ...tasks.map((t) => t.ms)) };
}

async function sliderDrag(page, side) {
  const slider = page.locator(SIDES[side].slider);
  await slider.scrollIntoViewIfNeeded();
  const box = await slider.boundingBox();
  const at = { x: box.x + box.width * 0.3, y: box.y + box.height / 2 };
  return dragRate(page, at, (a, i) => ({ x: box.x + box.width * (0.3 + 0.4 * Math.abs(Math.sin(i / 20))), y: a.y }));
}

async function handleDrag(page, side) {
  const at = await SIDES[side].handle(page);
  return dragRate(page, at, SIDES[side].handlePath);
}

/** Cold loads in fresh contexts: the navigation's time to the first frame and to the panels ready (the bare page: its first frame). */
async function coldLoads(browser, url, viewport, side) {
  const first = [], ready = [];
  for (let k = 0; k < LOADS; k++) {
    const context = await browser.newContext({ viewport });
    const page = await context.newPage();
    await page.goto(url);
    await page.waitForFunction(SIDES[side].ready, undefined, { timeout: 60_000 });
    const t = await page.evaluate(() => ({
      first: performance.getEntriesByName('first-frame')[0].startTime,
      ready: (performance.getEntriesByName('panels-ready')[0] ?? performance.getEntriesByName('first-frame')[0]).startTime,
    }));
    first.push(t.first);
    ready.push(t.ready);
    await context.close();
  }
  return { firstFrameMs: median(first), panelsReadyMs: median(ready) };
}

/** Everything above for one side at one size. */
export async function feelOf(browser, url, viewport, side, log = () => {}) {
  const page = await open(browser, url, viewport, side);
  const canvas = await page.evaluate(() => {
    const r = document.querySelector('canvas').getBoundingClientRect();
    return { width: Math.round(r.width), height: Math.round(r.height) };
  });
  const edit = await editLatency(page, side);
  log(`${side}: edits done`);
  const slider = await sliderLatency(page, side);
  log(`${side}: slider keys done`);
  const sliderDragged = await sliderDrag(page, side);
  log(`${side}: slider drag done`);
  const handleDragged = await handleDrag(page, side);
  log(`${side}: handle drag done`);
  await page.close();
  const load = await coldLoads(browser, url, viewport, side);
  return {
    canvas,
    editMs: +median(edit.times).toFixed(1),
    editUnchanged: edit.unchanged,
    sliderKeyMs: +median(slider.times).toFixed(1),
    sliderUnchanged: slider.unchanged,
    sliderDrag: sliderDragged,
    handleDrag: handleDragged,
    ...load,
  };
}

/** Ours against the bare page at one size; the bare page's canvas takes the size of ours. */
export async function feelAt(browser, base, viewport) {
  const ours = await feelOf(browser, `${base}/app/`, viewport, 'ours');
  const bare = await feelOf(browser, `${base}/baseline/?w=${ours.canvas.width}&h=${ours.canvas.height}`, viewport, 'bare');
  const ratio = (a, b) => +(a / b).toFixed(3);
  return {
    viewport,
    canvas: ours.canvas,
    editToPixels: { oursMs: ours.editMs, baselineMs: bare.editMs, ratio: ratio(ours.editMs, bare.editMs), picturesUnchanged: ours.editUnchanged + bare.editUnchanged },
    sliderKeyToPixels: { oursMs: ours.sliderKeyMs, baselineMs: bare.sliderKeyMs, ratio: ratio(ours.sliderKeyMs, bare.sliderKeyMs), picturesUnchanged: ours.sliderUnchanged + bare.sliderUnchanged },
    sliderDrag: { ours: ours.sliderDrag, baseline: bare.sliderDrag, fpsRatio: ratio(ours.sliderDrag.fps, bare.sliderDrag.fps) },
    handleDrag: { ours: ours.handleDrag, baseline: bare.handleDrag, fpsRatio: ratio(ours.handleDrag.fps, bare.handleDrag.fps) },
    coldLoad: {
      firstFrame: { oursMs: +ours.firstFrameMs.toFixed(0), baselineMs: +bare.firstFrameMs.toFixed(0), ratio: ratio(ours.firstFrameMs, bare.firstFrameMs) },
      panelsReady: { oursMs: +ours.panelsReadyMs.toFixed(0), baselineFirstFrameMs: +bare.firstFrameMs.toFixed(0), ratio: ratio(ours.panelsReadyMs, bare.firstFrameMs) },
    },
  };
}
