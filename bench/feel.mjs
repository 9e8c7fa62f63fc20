/**
 * What a user feels, measured the same way in the visualizer and in the bare
 * three.js page (bench/baseline) at one window size:
 *   - edit → pixels: from an edit to its pixels read back, EDITS_PER_ROUND
 *     edits in each round (see ROUNDS), for an edit through the API (setState; the bare page's edit())
 *     and for a real key press on a slider (from the keydown's time stamp);
 *     the key also to the frame on screen (Event Timing's duration: the
 *     pixels the compositor presented, not only those read back);
 *   - drag: the frames drawn per second while a slider and a handle (the bare
 *     page: its canvas) are dragged for DRAG_S seconds, a pointer move every
 *     16 ms, and the longest task meanwhile;
 *   - cold load: from navigation (a fresh context, nothing cached) to the
 *     first frame of the views, and to the teaching panels ready.
 */
import { instrument, watchLongTasks, longTasks, farHandle, markFirstPixels } from './inPage.mjs';
import { onSlowNetwork } from './network.mjs';

/** Edits of each side in `npm run bench:pair`'s turns. */
export const EDITS = 45;
/** Edits (and slider keys) of each side in one round. */
const EDITS_PER_ROUND = 9;
const WARMUP = 4;
export const DRAG_S = 3;
/** Cold loads of each page, in pairs (ours, the bare page; then the other way round): at least, and at most. */
const LOADS = 9;
const MAX_LOADS = 21;
/** The low-end profile's loads take seconds each: at most this many pairs. */
const MAX_LOW_END_LOADS = 15;
/** A ratio is known well enough when the 95 % interval of its median is at most this wide. */
export const SPREAD = 0.1;

export const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
/** The 25th, 50th and 75th percentiles of xs (by the nearest rank). */
const quartiles = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  return [0.25, 0.5, 0.75].map((q) => s[Math.min(s.length - 1, Math.floor(q * s.length))]);
};
/**
 * The distribution-free 95 % interval of the median of n values: [x₍ₖ₎, x₍ₙ₊₁₋ₖ₎] of the sorted values, k the largest
 * with P(B < k) ≤ 2.5 % for B ~ Binomial(n, ½) (the median lies below x₍ₖ₎ only if fewer than k values do). For
 * n = 9 that is the 2nd and 8th values (96 %), for 15 the 4th and 12th, for 21 the 6th and 16th. Needs n ≥ 6.
 */
export function medianInterval(xs) {
  const s = [...xs].sort((a, b) => a - b);
  const n = s.length;
  let k = 0,
    below = 0, // P(B < k + 1) = P(B ≤ k)
    choose = 1; // C(n, k)
  for (;;) {
    below += choose / 2 ** n;
    if (below > 0.025) break;
    k++;
    choose = (choose * (n - k + 1)) / k;
  }
  // (Now P(B ≤ k − 1) ≤ 2.5 % < P(B ≤ k): the interval is the k-th value from each end; below n = 6 the whole range.)
  return k < 1 ? [s[0], s[n - 1]] : [s[k - 1], s[n - k]];
}
/**
 * A ratio over rounds: each round's (or pair of loads') ours / bare, reported as the median of those ratios, with
 * their quartiles (how far one round may be from it) and the 95 % interval of the median (how well the median is
 * known). A target is met when the median is.
 */
/** Each round's ours / bare. */
const ratiosOf = (ours, bare) => ours.map((o, k) => o / bare[k]);
export function roundRatio(ours, bare) {
  const ratios = ratiosOf(ours, bare);
  const [q1, m, q3] = quartiles(ratios);
  const r = (x) => +x.toFixed(3);
  return { ratio: r(m), quartiles: [r(q1), r(q3)], interval: medianInterval(ratios).map(r), rounds: ratios.length };
}
/** Whether the 95 % interval of the median of ours / bare is wider than SPREAD. */
const unsettled = (ours, bare) => {
  const [lo, hi] = medianInterval(ratiosOf(ours, bare));
  return hi - lo > SPREAD;
};
const fpsRatioOf = ({ ratio, ...spread }) => ({ fpsRatio: ratio, ...spread });
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

/** The two sides' ways of doing the same things. */
export const SIDES = {
  ours: {
    /** An edit through the API: θ_fovy between two values (it changes the world, view, clip, NDC and screen views). */
    edit: (k) => window.pipeline.setState({ projection: { perspective: { fovyDeg: k % 2 ? 40 : 46 } } }),
    slider: 'input.param-slider[aria-label^="theta fovy"]',
    ready: () => performance.getEntriesByName('panels-ready').length > 0,
    /** Back to the scene the page opened with (kept by `open`). */
    reset: () => window.pipeline.setState(window.__opened),
    handle: (page) => farHandle(page, 500),
    /** The handle's drag: towards the eye and back (the far plane moves). */
    handlePath: (at, i) => ({ x: at.x - 40 * Math.abs(Math.sin(i / 10)), y: at.y + 10 * Math.abs(Math.sin(i / 10)) }),
  },
  bare: {
    edit: (k) => window.__bench.edit(k % 2 ? 0.3 : 0.6),
    slider: '#s',
    ready: () => performance.getEntriesByName('first-frame').length > 0,
    reset: () => window.__bench.edit(0),
    handle: async (page) => {
      const box = await page.locator('canvas').boundingBox();
      return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
    },
    handlePath: (at, i) => ({ x: at.x - 40 * Math.abs(Math.sin(i / 10)), y: at.y + 10 * Math.abs(Math.sin(i / 10)) }),
  },
};

export async function open(browser, url, viewport, side) {
  const page = await browser.newPage({ viewport });
  await page.addInitScript(instrument);
  await page.goto(url);
  await page.waitForFunction(SIDES[side].ready);
  if (side === 'ours') {
    // (Ours fills its cards out of sight once it is idle: the edits are measured with every card there.)
    await page.waitForFunction(() => !document.querySelector('.panel-body [aria-busy]'));
    await page.evaluate(() => (window.__opened = window.pipeline.getState()));
  }
  await page.waitForTimeout(800);
  return page;
}

/** Edits through the API: each to its pixels read back; checks that every edit changed the picture. */
export async function editLatency(page, side, n) {
  return page.evaluate(
    async ({ n, warmup, edit }) => {
      const doEdit = new Function(`return (${edit})`)();
      const times = [];
      let before = null,
        unchanged = 0;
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
    { n, warmup: WARMUP, edit: SIDES[side].edit.toString() },
  );
}

/** Key presses on the slider (focused), each from the keydown to its pixels read back. */
export async function sliderLatency(page, side, n) {
  const slider = page.locator(SIDES[side].slider);
  await slider.scrollIntoViewIfNeeded();
  await slider.focus();
  const times = [];
  let before = null,
    unchanged = 0;
  await page.evaluate(() => (window.__presented = []));
  for (let k = 0; k < n + WARMUP; k++) {
    await page.evaluate(() => {
      window.__pixels = window.__nextPixels();
    });
    await page.keyboard.press(k % 2 ? 'ArrowLeft' : 'ArrowRight');
    const { t, hash, at } = await page.evaluate(async () => ({ ...(await window.__pixels), at: window.__inputAt }));
    if (k >= WARMUP) times.push(t - at);
    if (hash === before) unchanged++;
    before = hash;
    await sleep(150);
  }
  await sleep(300);
  // (A key presented within 16 ms has no entry: counted as 16.)
  const presented = await page.evaluate(() => window.__presented);
  const onScreen = [...presented, ...Array(Math.max(0, n + WARMUP - presented.length)).fill(16)].slice(WARMUP);
  return { times, unchanged, onScreen };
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
  return {
    fps: +((f1.frames - f0.frames) / s).toFixed(1),
    movesPerS: +((f1.moves - f0.moves) / s).toFixed(1),
    longestTaskMs: Math.max(0, ...tasks.map((t) => t.ms)),
  };
}

export async function sliderDrag(page, side) {
  const slider = page.locator(SIDES[side].slider);
  await slider.scrollIntoViewIfNeeded();
  const box = await slider.boundingBox();
  const at = { x: box.x + box.width * 0.3, y: box.y + box.height / 2 };
  return dragRate(page, at, (a, i) => ({ x: box.x + box.width * (0.3 + 0.4 * Math.abs(Math.sin(i / 20))), y: a.y }));
}

export async function handleDrag(page, side) {
  const at = await SIDES[side].handle(page);
  return dragRate(page, at, SIDES[side].handlePath);
}

/**
 * The low-end profile: the CPU four times slower (CDP's CPU throttling) and a slow network, 1.6 Mbit/s down and
 * 750 kbit/s up at 150 ms latency: a classroom's Chromebook on a school's shared connection.
 */
export async function throttle(page) {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Emulation.setCPUThrottlingRate', { rate: 4 });
  await onSlowNetwork(cdp);
}

/**
 * A cold load in a fresh context: the navigation's time to the first frame (its draw calls made, the page's
 * 'first-frame' mark) and to the panels ready (the bare page: its first frame); or, with `pixels`, to the first
 * frame's pixels drawn (markFirstPixels: the read that waits for them would delay the panels, so it has loads of its
 * own).
 */
async function coldLoad(browser, url, viewport, side, lowEnd = false, pixels = false) {
  const context = await browser.newContext({ viewport });
  const page = await context.newPage();
  if (lowEnd) await throttle(page);
  if (pixels) await page.addInitScript(markFirstPixels);
  await page.goto(url);
  await page.waitForFunction(SIDES[side].ready, undefined, { timeout: 60_000 });
  const t = await page.evaluate(() => ({
    first: performance.getEntriesByName('first-frame')[0].startTime,
    pixels: performance.getEntriesByName('first-pixels')[0]?.startTime ?? null,
    ready: (performance.getEntriesByName('panels-ready')[0] ?? performance.getEntriesByName('first-frame')[0])
      .startTime,
  }));
  await context.close();
  return t;
}

/**
 * The two pages are measured in turns, in rounds (ours then the bare page,
 * then the other way round), so that both see the same machine: on a shared
 * 2-core runner the speed drifts by 2 × within minutes, and a side measured
 * all at once, then the other, compares two machines. At least nine rounds:
 * with three, one slow round of a drag moved its median ratio by 0.1 and more
 * (0.795 in one run, 0.625 in the next, the same build). Each ratio is the
 * median of the rounds' own ratios (roundRatio); rounds are added, up to
 * MAX_ROUNDS, while the 95 % interval of a targeted ratio's median is wider
 * than SPREAD.
 */
export const ROUNDS = 9;
const MAX_ROUNDS = 15;
/**
 * A round of the low-end profile is a few seconds of edits, not drags: up to this many, since its edit's interval
 * is the widest (a round's edits vary more at a quarter of the CPU: 0.40 wide in 15 rounds, 0.18 in 40).
 */
const MAX_LOW_END_ROUNDS = 40;

/** Rounds of `one(side)` in turns: ROUNDS, then more while `settled(rounds)` is false, up to `max`. */
async function inTurns(one, settled, log, max = MAX_ROUNDS) {
  const rounds = { ours: [], bare: [] };
  for (let k = 0; k < ROUNDS || (k < max && !settled(rounds)); k++) {
    for (const side of k % 2 ? ['bare', 'ours'] : ['ours', 'bare']) {
      rounds[side].push(await one(side));
      log(`${side}: round ${k + 1} done`);
    }
  }
  return rounds;
}

/**
 * One round of everything for one side (its page is open and ready), each
 * measurement from the scene the page opened with. (Without: the slider's
 * drag left θ_fovy at about 122°, and there the handle's drag pushed the far
 * plane against the near one, where the picture no longer changes and so
 * nothing is drawn: 14 frames a second for 39 moves.)
 */
async function roundOf(page, side, n) {
  await page.bringToFront();
  const edit = await fromTheStart(page, side, editLatency, n);
  const slider = await fromTheStart(page, side, sliderLatency, n);
  const sliderDragged = await fromTheStart(page, side, sliderDrag);
  const handleDragged = await fromTheStart(page, side, handleDrag);
  return { edit, slider, sliderDragged, handleDragged };
}

/** One measurement from the scene the page opened with. */
export async function fromTheStart(page, side, measure, n) {
  await page.evaluate(SIDES[side].reset);
  await page.waitForTimeout(300);
  return measure(page, side, n);
}

/** The bare page's address, its canvas the size of our page's views canvas (so that both fill the same pixels). */
export async function bareUrlFor(base, ours) {
  const canvas = await ours.evaluate(() => {
    const r = document.querySelector('canvas').getBoundingClientRect();
    return { width: Math.round(r.width), height: Math.round(r.height) };
  });
  return { canvas, url: `${base}/baseline/?w=${canvas.width}&h=${canvas.height}` };
}

/** The rounds of one side folded into its figures: medians of all edits and of the rounds' drags, the longest task of any. */
function figuresOf(rounds) {
  const all = (f) => rounds.flatMap(f);
  const drag = (f) => ({
    fps: median(rounds.map((r) => f(r).fps)),
    fpsByRound: rounds.map((r) => f(r).fps),
    movesPerS: median(rounds.map((r) => f(r).movesPerS)),
    longestTaskMs: Math.max(...rounds.map((r) => f(r).longestTaskMs)),
  });
  return {
    editMs: +median(all((r) => r.edit.times)).toFixed(1),
    editByRound: rounds.map((r) => median(r.edit.times)),
    sliderKeyByRound: rounds.map((r) => median(r.slider.times)),
    sliderKeyOnScreenByRound: rounds.map((r) => median(r.slider.onScreen)),
    editUnchanged: rounds.reduce((a, r) => a + r.edit.unchanged, 0),
    sliderKeyMs: +median(all((r) => r.slider.times)).toFixed(1),
    sliderKeyOnScreenMs: median(all((r) => r.slider.onScreen)),
    sliderUnchanged: rounds.reduce((a, r) => a + r.slider.unchanged, 0),
    sliderDrag: drag((r) => r.sliderDragged),
    handleDrag: drag((r) => r.handleDragged),
  };
}

/**
 * The cold loads' figures: to the first frame's pixels, to its draw calls, and to the panels ready against the bare
 * page's first frame.
 */
function coldLoadFigures(load) {
  return {
    firstPixels: {
      oursMs: +median(load.ours.pixels).toFixed(0),
      baselineMs: +median(load.bare.pixels).toFixed(0),
      ...roundRatio(load.ours.pixels, load.bare.pixels),
    },
    firstFrame: {
      oursMs: +load.ours.firstFrameMs.toFixed(0),
      baselineMs: +load.bare.firstFrameMs.toFixed(0),
      ...roundRatio(load.ours.first, load.bare.first),
    },
    panelsReady: {
      oursMs: +load.ours.panelsReadyMs.toFixed(0),
      baselineFirstFrameMs: +load.bare.firstFrameMs.toFixed(0),
      ...roundRatio(load.ours.ready, load.bare.first),
    },
  };
}

/**
 * Cold loads of both pages, in pairs in turns: LOADS pairs, then more while the first frame's pixels or the panels
 * ready are unsettled, up to `max` pairs.
 */
async function coldLoadsOf(browser, urls, viewport, lowEnd = false, log = () => {}) {
  const got = { ours: { first: [], ready: [], pixels: [] }, bare: { first: [], ready: [], pixels: [] } };
  const settled = () => !unsettled(got.ours.pixels, got.bare.pixels) && !unsettled(got.ours.ready, got.bare.first);
  const max = lowEnd ? MAX_LOW_END_LOADS : MAX_LOADS;
  for (let k = 0; k < LOADS || (k < max && !settled()); k++) {
    for (const side of k % 2 ? ['bare', 'ours'] : ['ours', 'bare']) {
      const t = await coldLoad(browser, urls[side], viewport, side, lowEnd);
      got[side].first.push(t.first);
      got[side].ready.push(t.ready);
      got[side].pixels.push((await coldLoad(browser, urls[side], viewport, side, lowEnd, true)).pixels);
    }
    log(`cold loads: pair ${k + 1} done`);
  }
  const fold = (g) => ({
    firstFrameMs: median(g.first),
    panelsReadyMs: median(g.ready),
    first: g.first,
    ready: g.ready,
    pixels: g.pixels,
  });
  return { ours: fold(got.ours), bare: fold(got.bare) };
}

/** Both pages open at one size: ours, then the bare page with its canvas at the size of ours. */
async function openBoth(browser, base, viewport) {
  const urls = { ours: `${base}/app/` };
  const pages = { ours: await open(browser, urls.ours, viewport, 'ours') };
  const { canvas, url } = await bareUrlFor(base, pages.ours);
  urls.bare = url;
  pages.bare = await open(browser, urls.bare, viewport, 'bare');
  return { urls, pages, canvas };
}

/** Ours against the bare page at one size, in turns; the bare page's canvas takes the size of ours. */
export async function feelAt(browser, base, viewport, log = () => {}) {
  const { urls, pages, canvas } = await openBoth(browser, base, viewport);
  // (Settled when the edit's, the slider key's and both drags' ratios are; the key's time on screen is information.)
  const targeted = [
    (r) => median(r.edit.times),
    (r) => median(r.slider.times),
    (r) => r.sliderDragged.fps,
    (r) => r.handleDragged.fps,
  ];
  const settled = (rs) => targeted.every((f) => !unsettled(rs.ours.map(f), rs.bare.map(f)));
  const rounds = await inTurns((side) => roundOf(pages[side], side, EDITS_PER_ROUND), settled, log);
  await pages.ours.close();
  await pages.bare.close();
  const ours = figuresOf(rounds.ours),
    bare = figuresOf(rounds.bare);
  const load = await coldLoadsOf(browser, urls, viewport, false, log);
  return {
    viewport,
    canvas,
    rounds: rounds.ours.length,
    editToPixels: {
      oursMs: ours.editMs,
      baselineMs: bare.editMs,
      ...roundRatio(ours.editByRound, bare.editByRound),
      picturesUnchanged: ours.editUnchanged + bare.editUnchanged,
    },
    sliderKeyToPixels: {
      oursMs: ours.sliderKeyMs,
      baselineMs: bare.sliderKeyMs,
      ...roundRatio(ours.sliderKeyByRound, bare.sliderKeyByRound),
      picturesUnchanged: ours.sliderUnchanged + bare.sliderUnchanged,
    },
    sliderKeyToScreen: {
      oursMs: ours.sliderKeyOnScreenMs,
      baselineMs: bare.sliderKeyOnScreenMs,
      ...roundRatio(ours.sliderKeyOnScreenByRound, bare.sliderKeyOnScreenByRound),
    },
    sliderDrag: {
      ours: ours.sliderDrag,
      baseline: bare.sliderDrag,
      ...fpsRatioOf(roundRatio(ours.sliderDrag.fpsByRound, bare.sliderDrag.fpsByRound)),
    },
    handleDrag: {
      ours: ours.handleDrag,
      baseline: bare.handleDrag,
      ...fpsRatioOf(roundRatio(ours.handleDrag.fpsByRound, bare.handleDrag.fpsByRound)),
    },
    coldLoad: coldLoadFigures(load),
  };
}

/**
 * The low-end profile (`throttle`) at one size: edits through the API to their pixels, in rounds (inTurns), and cold
 * loads, against the bare page under the same throttling. (Drags are left out: at a quarter of the CPU both pages
 * draw a few frames a second, and the ratio says little.)
 */
export async function lowEndAt(browser, base, viewport, log = () => {}) {
  const { urls, pages, canvas } = await openBoth(browser, base, viewport);
  for (const side of ['ours', 'bare']) await throttle(pages[side]);
  const byRound = (rs) => rs.map((r) => median(r.times));
  const rounds = await inTurns(
    async (side) => {
      await pages[side].bringToFront();
      return fromTheStart(pages[side], side, editLatency, EDITS_PER_ROUND);
    },
    (rs) => !unsettled(byRound(rs.ours), byRound(rs.bare)),
    log,
    MAX_LOW_END_ROUNDS,
  );
  await pages.ours.close();
  await pages.bare.close();
  const load = await coldLoadsOf(browser, urls, viewport, true, log);
  return {
    viewport,
    canvas,
    rounds: rounds.ours.length,
    editToPixels: {
      oursMs: +median(rounds.ours.flatMap((r) => r.times)).toFixed(1),
      baselineMs: +median(rounds.bare.flatMap((r) => r.times)).toFixed(1),
      ...roundRatio(byRound(rounds.ours), byRound(rounds.bare)),
      picturesUnchanged: [...rounds.ours, ...rounds.bare].reduce((a, r) => a + r.unchanged, 0),
    },
    coldLoad: coldLoadFigures(load),
  };
}
