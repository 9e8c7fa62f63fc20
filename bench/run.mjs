/**
 * npm run bench — a benchmark, not a test. In one headless Chromium run it
 * measures, against a bare three.js page that draws the same mesh in six
 * scissored views, both sides of each triangle as the visualizer does (bench/baseline):
 *   (a) the median frame time, as a ratio (ours / baseline);
 *   (b) the gzipped JS loaded before the first frame, as a ratio (chunks loaded later, and those preloaded on a slow
 *       network while the first frame is made for after it, listed apart);
 *   (c) the frames drawn during 2 s with no input (target 0);
 *   (d) with the million-triangle mesh: the frame-time ratio against the baseline drawing
 *       the same mesh, and the longest task while a slider is dragged and while the far
 *       plane's handle is dragged in a view (target ≤ 50 ms each);
 *   (e) exact CPU clipping of a model of CPU_CLIP_LIMIT triangles cut by the view volume
 *       (target ≤ 25 ms: half a long task's 50, the rest of the frame beside it);
 *   (f) opening a binary STL of 2 million triangles (the file limit) with the file picker:
 *       the time until the page says what it read, and the longest task meanwhile (reported;
 *       the GPU upload of its 6 million corners is one call of the browser's);
 *   (g) what a user feels, at 1280 × 720 and 1920 × 1080 (bench/feel.mjs): an edit (setState,
 *       and a key on a slider) to its pixels read back, as a ratio (target ≤ 1.25); the frames
 *       drawn per second while a slider and a handle are dragged, as a ratio (target ≥ 0.6), with
 *       no task of 50 ms or more; cold loads to the first frame (target ≤ 1.3) and to the panels
 *       ready (target ≤ 2, against the bare page's first frame). Each ratio is the median of the
 *       rounds' own, with the 95 % interval of that median (rounds are added until it is at most
 *       0.1 wide, up to a limit);
 *   (h) the low-end profile at 1280 × 720 (the CPU 4 × slower, 1.6 Mbit/s at 150 ms latency):
 *       the edit to its pixels and the cold loads, with (g)'s targets.
 * Prints a table and writes bench/results.json. Expects `vite build` to have run (npm run bench does it).
 */
import { readFileSync, writeFileSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import { execSync } from 'node:child_process';
import { createServer as createViteServer } from 'vite';
import { instrument, watchLongTasks, longTasks, farHandle } from './inPage.mjs';
import { feelAt, lowEndAt } from './feel.mjs';
import { shaderBench } from './shader.mjs';
import { serveRoots, launchBrowser } from './serve.mjs';

const FRAMES = 80;
const WARMUP = 10;
const VIEWPORT = { width: 1920, height: 1080 };
const FEEL_SIZES = [
  { width: 1280, height: 720 },
  { width: 1920, height: 1080 },
];
const TARGETS = {
  frameRatio: 1.25,
  bundleRatio: 1.35,
  idleFrames: 0,
  bigFrameRatio: 1.25,
  longestTaskMs: 50,
  clipAtLimitMs: 25,
  editRatio: 1.25,
  dragFpsRatio: 0.6,
  coldFirstFrameRatio: 1.3,
  coldPanelsReadyRatio: 2,
};

execSync('npx vite build --config bench/vite.config.mjs', { stdio: 'inherit' });

/**
 * (e) Exact CPU clipping at its limit: a sphere of CPU_CLIP_LIMIT triangles, placed where the
 * default scene puts the model, with n and θ_fovy chosen so that the near plane and the sides
 * cut it; the median of 15 runs of clipMesh (the same module the page runs, loaded by vite).
 */
async function clipAtLimit() {
  const vite = await createViteServer({
    server: { middlewareMode: true, hmr: false },
    appType: 'custom',
    logLevel: 'silent',
  });
  try {
    const { clipMesh, CPU_CLIP_LIMIT } = await vite.ssrLoadModule('/src/core/volume/clipMesh.ts');
    const { uvSphere } = await vite.ssrLoadModule('/src/core/models/models.ts');
    const { computePipeline } = await vite.ssrLoadModule('/src/core/pipeline/pipeline.ts');
    const { defaultDocument } = await vite.ssrLoadModule('/src/state/document.ts');
    const segments = 100,
      rings = CPU_CLIP_LIMIT / (2 * segments) + 1; // 2 · segments · (rings − 1) triangles
    const model = uvSphere('sphere', 'bench sphere', rings, segments, false);
    const doc = defaultDocument();
    doc.projection.perspective = { ...doc.projection.perspective, near: 3.8, fovyDeg: 20 };
    const r = computePipeline(doc);
    if (!r.ok) throw new Error('bench: the clipping scene is not valid');
    const times = [];
    let cut = 0;
    for (let i = 0; i < 20; i++) {
      const t0 = performance.now();
      const c = clipMesh(model, r.pipeline.clipFromObject, doc.depth.range);
      if (i >= 5) times.push(performance.now() - t0);
      cut = c.cut;
    }
    if (cut === 0) throw new Error('bench: the view volume does not cut the sphere');
    times.sort((a, b) => a - b);
    return { triangles: model.triangles.length / 3, cut, ms: +times[Math.floor(times.length / 2)].toFixed(2) };
  } finally {
    await vite.close();
  }
}
const clip = process.env.BENCH_ONLY === 'feel' ? null : await clipAtLimit();

const roots = { '/app/': 'dist', '/baseline/': 'bench/dist' };
const { server, base } = await serveRoots(roots);
const browser = await launchBrowser();

async function measure(path, { frames = FRAMES, warmup = WARMUP } = {}) {
  const page = await browser.newPage({ viewport: VIEWPORT });
  await page.addInitScript(instrument);
  const scripts = [];
  page.on('response', (r) => {
    if (r.url().endsWith('.js')) scripts.push(new URL(r.url()).pathname);
  });
  await page.goto(base + path);
  await page.waitForFunction(() => performance.getEntriesByName('first-frame').length > 0 && window.__bench);
  // Our page goes on starting after its first frame: the idle window (c) opens once its panels have come, too.
  if (path.startsWith('/app/'))
    await page.waitForFunction(
      () =>
        performance.getEntriesByName('panels-ready').length > 0 && !document.querySelector('.panel-body [aria-busy]'),
      undefined,
      { timeout: 60_000 },
    );
  await page.waitForTimeout(500);
  const canvasSize = await page.evaluate(() => {
    const r = document.querySelector('canvas').getBoundingClientRect();
    return { width: Math.round(r.width), height: Math.round(r.height) };
  });

  // (b) JS bytes: scripts whose response ended before the first frame, gzipped from disk. Not counted there: the
  // preloads our page makes on a slow network (its links marked data-after-first-frame, see vite.config.ts), of what
  // it loads after its first frame: the first frame waits for none of them (listed apart).
  const timing = await page.evaluate(() => ({
    firstFrame: performance.getEntriesByName('first-frame')[0].startTime,
    resources: performance
      .getEntriesByType('resource')
      .map((e) => ({ name: new URL(e.name).pathname, end: e.responseEnd })),
    preloads: [...document.querySelectorAll('link[data-after-first-frame]')].map((l) => new URL(l.href).pathname),
  }));
  const prefix = Object.keys(roots).find((p) => path.startsWith(p));
  const gz = (p) => gzipSync(readFileSync(join(roots[prefix], p.slice(prefix.length))), { level: 9 }).length;
  const before = [],
    preloaded = [],
    later = [];
  for (const s of new Set(scripts)) {
    const r = timing.resources.find((e) => e.name === s);
    const into = !r || r.end > timing.firstFrame ? later : timing.preloads.includes(s) ? preloaded : before;
    into.push({ file: s.slice(prefix.length), gzip: gz(s) });
  }

  // (c) idle frames over 2 s.
  const idleFrames = await page.evaluate(async () => {
    const f0 = window.__frames;
    await new Promise((r) => setTimeout(r, 2000));
    return window.__frames - f0;
  });

  // (a) frame time: draw a frame, then wait for the GPU with a 1-pixel readPixels.
  const times = await page.evaluate(
    ({ frames, warmup }) => {
      const { frame, gl } = window.__bench;
      const px = new Uint8Array(4);
      const out = [];
      for (let i = 0; i < frames + warmup; i++) {
        const t0 = performance.now();
        frame();
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
        const t = performance.now() - t0;
        if (i >= warmup) out.push(t);
      }
      return out;
    },
    { frames, warmup },
  );
  await page.close();
  times.sort((a, b) => a - b);
  return {
    canvasSize,
    medianFrameMs: times[Math.floor(times.length / 2)],
    times,
    before,
    preloaded,
    later,
    jsBeforeFirstFrame: before.reduce((s, f) => s + f.gzip, 0),
    idleFrames,
  };
}

/** The long tasks (and what blocked) while `drag(page)` runs, with the million-triangle mesh loaded. */
async function longestTaskDuring(path, prepare, drag) {
  const page = await browser.newPage({ viewport: VIEWPORT });
  await page.goto(base + path);
  await page.waitForFunction(() => performance.getEntriesByName('first-frame').length > 0 && window.__bench);
  const at = await prepare(page);
  await page.waitForTimeout(1500);
  await watchLongTasks(page);
  const t0 = Date.now();
  await drag(page, at);
  const dragS = +((Date.now() - t0) / 1000).toFixed(1);
  await page.waitForTimeout(1000);
  const { tasks, frames } = await longTasks(page);
  await page.close();
  return { longestMs: Math.max(0, ...tasks.map((t) => t.ms)), dragS, tasks, blockingFrames: frames };
}

/** A binary STL of `n` triangles: a grid of squares in z = 0.1 sin(x/20) cos(y/20), written to a temporary file. */
function bigStl(n) {
  const dir = mkdtempSync(join(tmpdir(), 'bench-stl-'));
  const path = join(dir, 'grid-2m.stl');
  const buf = Buffer.alloc(84 + 50 * n);
  buf.writeUInt32LE(n, 80);
  const side = Math.ceil(Math.sqrt(n / 2));
  const z = (x, y) => 0.1 * Math.sin(x / 20) * Math.cos(y / 20);
  for (let t = 0; t < n; t++) {
    const q = t >> 1,
      i = q % side,
      j = Math.floor(q / side);
    const corners =
      t & 1
        ? [
            [i, j],
            [i + 1, j + 1],
            [i, j + 1],
          ]
        : [
            [i, j],
            [i + 1, j],
            [i + 1, j + 1],
          ];
    corners.forEach(([x, y], k) => {
      const o = 84 + 50 * t + 12 + 12 * k;
      buf.writeFloatLE(x, o);
      buf.writeFloatLE(y, o + 4);
      buf.writeFloatLE(z(x, y), o + 8);
    });
  }
  writeFileSync(path, buf);
  return { path, dir, bytes: buf.length };
}

/** The θ_fovy slider dragged back and forth by the mouse. */
const sliderDrag = [
  async (page) => {
    const slider = page.locator('input.param-slider[aria-label^="theta fovy"]');
    await slider.waitFor();
    await slider.scrollIntoViewIfNeeded();
    return null;
  },
  async (page) => {
    const box = await page.locator('input.param-slider[aria-label^="theta fovy"]').boundingBox();
    await page.mouse.move(box.x + box.width * 0.3, box.y + box.height / 2);
    await page.mouse.down();
    for (let i = 0; i <= 40; i++)
      await page.mouse.move(box.x + box.width * (0.3 + 0.4 * Math.abs(Math.sin(i / 8))), box.y + box.height / 2, {
        steps: 2,
      });
    await page.mouse.up();
  },
];

/** The far plane's handle in the view-space view dragged towards the eye and back. */
const handleDrag = [
  (page) => farHandle(page, 4000),
  async (page, at) => {
    await page.mouse.move(at.x, at.y);
    await page.mouse.down();
    for (let i = 0; i <= 20; i++)
      await page.mouse.move(at.x - 40 * Math.abs(Math.sin(i / 5)), at.y + 10 * Math.abs(Math.sin(i / 5)), { steps: 2 });
    await page.mouse.up();
    const far = await page.evaluate(() => window.pipeline.getState().projection.perspective.far);
    if (!(far < 10)) throw new Error(`bench: the handle drag did not move the far plane (f = ${far})`);
  },
];

// What a user feels (bench/feel.mjs), at a projector's and a monitor's size. BENCH_ONLY=feel runs this part alone.
const feel = {};
for (const viewport of FEEL_SIZES)
  feel[`${viewport.width}x${viewport.height}`] = await feelAt(browser, base, viewport, (m) =>
    console.error(`feel ${viewport.width}x${viewport.height}: ${m}`),
  );
// The low-end profile: the CPU four times slower and a slow network, at the projector's size (bench/feel.mjs).
const lowEnd = await lowEndAt(browser, base, FEEL_SIZES[0], (m) => console.error(`low-end: ${m}`));
// The student's vertex shader: a key in its editor to the pixels, against a key in a matrix cell (bench/shader.mjs).
const shader = await shaderBench(browser, base);
console.error(`shader: ${JSON.stringify(shader)}`);
if (process.env.BENCH_ONLY === 'feel') {
  console.log(JSON.stringify(feel, null, 2));
  await browser.close();
  server.close();
  process.exit(0);
}

// Alternate the runs so that both see the same machine state.
const ours = [],
  bare = [];
for (let k = 0; k < 3; k++) {
  ours.push(await measure('/app/?bench'));
  const { width, height } = ours[0].canvasSize;
  bare.push(await measure(`/baseline/?w=${width}&h=${height}`));
}
// (d) The million-triangle mesh: fewer frames (each draws six million triangles), in turns (ours, the bare
// page, the bare page, ours: the machine's speed drifts within a minute), the median of all frames of a side.
const big = { frames: 4, warmup: 1 };
const pooled = (runs) => {
  const times = runs.flatMap((r) => r.times).sort((a, b) => a - b);
  return { ...runs[0], times, medianFrameMs: times[Math.floor(times.length / 2)] };
};
const bigRuns = { ours: [await measure('/app/?bench&model=mesh-1m', big)], bare: [] };
const bigSize = bigRuns.ours[0].canvasSize;
const bigBarePath = `/baseline/?model=mesh-1m&w=${bigSize.width}&h=${bigSize.height}`;
bigRuns.bare.push(await measure(bigBarePath, big), await measure(bigBarePath, big));
bigRuns.ours.push(await measure('/app/?bench&model=mesh-1m', big));
const bigOurs = pooled(bigRuns.ours),
  bigBare = pooled(bigRuns.bare);
// For comparison only: the baseline culling back faces (half the triangles of a closed mesh rasterized).
const bigFront = await measure(
  `/baseline/?model=mesh-1m&side=front&w=${bigOurs.canvasSize.width}&h=${bigOurs.canvasSize.height}`,
  big,
);
const slider = await longestTaskDuring('/app/?bench&model=mesh-1m', ...sliderDrag);
const handle = await longestTaskDuring('/app/?bench&model=mesh-1m', ...handleDrag);
const stl = bigStl(2_000_000);
let openS = 0;
const fileOpen = await longestTaskDuring(
  '/app/?bench',
  async () => null,
  async (page) => {
    const t0 = Date.now();
    await page.locator('#model-file').setInputFiles(stl.path);
    await page.locator('.model-file-status').filter({ hasText: '2,000,000 triangles;' }).waitFor({ timeout: 180_000 });
    openS = +((Date.now() - t0) / 1000).toFixed(1);
  },
);
rmSync(stl.dir, { recursive: true, force: true });
const longestSlider = slider.longestMs,
  longestHandle = handle.longestMs;
const longestTask = Math.max(longestSlider, longestHandle);
await browser.close();
server.close();

const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const frameOurs = median(ours.map((r) => r.medianFrameMs));
const frameBare = median(bare.map((r) => r.medianFrameMs));
const result = {
  date: new Date().toISOString(),
  viewport: VIEWPORT,
  canvas: ours[0].canvasSize,
  frame: {
    oursMs: +frameOurs.toFixed(3),
    baselineMs: +frameBare.toFixed(3),
    ratio: +(frameOurs / frameBare).toFixed(3),
    target: TARGETS.frameRatio,
  },
  bundle: {
    oursGzipBytes: ours[0].jsBeforeFirstFrame,
    baselineGzipBytes: bare[0].jsBeforeFirstFrame,
    ratio: +(ours[0].jsBeforeFirstFrame / bare[0].jsBeforeFirstFrame).toFixed(3),
    target: TARGETS.bundleRatio,
    oursBeforeFirstFrame: ours[0].before,
    oursPreloaded: ours[0].preloaded,
    oursLoadedLater: ours[0].later,
  },
  idle: {
    oursFrames: Math.max(...ours.map((r) => r.idleFrames)),
    baselineFrames: Math.max(...bare.map((r) => r.idleFrames)),
    target: TARGETS.idleFrames,
  },
  millionTriangles: {
    frame: {
      oursMs: +bigOurs.medianFrameMs.toFixed(1),
      baselineMs: +bigBare.medianFrameMs.toFixed(1),
      ratio: +(bigOurs.medianFrameMs / bigBare.medianFrameMs).toFixed(3),
      target: TARGETS.bigFrameRatio,
    },
    baselineFrontOnlyMs: +bigFront.medianFrameMs.toFixed(1),
    longestTaskDuringDragMs: longestTask,
    longestTaskSliderMs: longestSlider,
    longestTaskHandleMs: longestHandle,
    longestTaskTarget: TARGETS.longestTaskMs,
    drags: { slider, handle },
  },
  cpuClipAtLimit: { ...clip, target: TARGETS.clipAtLimitMs },
  fileOpen2M: {
    bytes: stl.bytes,
    triangles: 2_000_000,
    shownAfterS: openS,
    longestTaskMs: fileOpen.longestMs,
    tasks: fileOpen.tasks,
    blockingFrames: fileOpen.blockingFrames,
  },
};
result.feel = feel;
result.lowEnd = lowEnd;
result.shader = shader;
const feelRows = Object.values(feel);
result.feelPass = feelRows.every(
  (f) =>
    f.editToPixels.ratio <= TARGETS.editRatio &&
    f.sliderKeyToPixels.ratio <= TARGETS.editRatio &&
    f.sliderDrag.fpsRatio >= TARGETS.dragFpsRatio &&
    f.handleDrag.fpsRatio >= TARGETS.dragFpsRatio &&
    f.coldLoad.firstPixels.ratio <= TARGETS.coldFirstFrameRatio &&
    f.coldLoad.panelsReady.ratio <= TARGETS.coldPanelsReadyRatio &&
    Math.max(f.sliderDrag.ours.longestTaskMs, f.handleDrag.ours.longestTaskMs) <= TARGETS.longestTaskMs &&
    f.editToPixels.picturesUnchanged + f.sliderKeyToPixels.picturesUnchanged === 0,
);
result.lowEndPass =
  lowEnd.editToPixels.ratio <= TARGETS.editRatio &&
  lowEnd.coldLoad.firstPixels.ratio <= TARGETS.coldFirstFrameRatio &&
  lowEnd.coldLoad.panelsReady.ratio <= TARGETS.coldPanelsReadyRatio &&
  lowEnd.editToPixels.picturesUnchanged === 0;
result.pass =
  result.feelPass &&
  result.lowEndPass &&
  shader.ratio <= shader.target &&
  shader.picturesUnchanged === 0 &&
  result.frame.ratio <= TARGETS.frameRatio &&
  result.bundle.ratio <= TARGETS.bundleRatio &&
  result.idle.oursFrames <= TARGETS.idleFrames &&
  result.millionTriangles.frame.ratio <= TARGETS.bigFrameRatio &&
  longestTask <= TARGETS.longestTaskMs &&
  clip.ms <= TARGETS.clipAtLimitMs;
writeFileSync('bench/results.json', `${JSON.stringify(result, null, 2)}\n`);

/** A ratio over rounds with the 95 % interval of its median and the rounds: "1.21 (1.15–1.30, 9)". */
const spread = (f, ratio = f.ratio) => `${ratio} (${f.interval[0]}–${f.interval[1]}, ${f.rounds})`;
const row = (a, b, c, d, e) =>
  console.log(
    `${a.padEnd(28)}${String(b).padStart(12)}${String(c).padStart(12)}${String(d).padStart(26)}${String(e).padStart(10)}`,
  );
/** The cold loads' rows: the first frame's pixels (the target), its draw calls made, the panels ready. */
const coldLoadRows = (c) => {
  row(
    "cold load: 1st frame's pixels",
    c.firstPixels.oursMs,
    c.firstPixels.baselineMs,
    spread(c.firstPixels),
    `≤ ${TARGETS.coldFirstFrameRatio}`,
  );
  row('cold load: 1st frame drawn', c.firstFrame.oursMs, c.firstFrame.baselineMs, spread(c.firstFrame), '(info)');
  row(
    'cold load: panels ready (ms)',
    c.panelsReady.oursMs,
    c.panelsReady.baselineFirstFrameMs,
    spread(c.panelsReady),
    `≤ ${TARGETS.coldPanelsReadyRatio}`,
  );
};
console.log('');
row('measure', 'ours', 'baseline', 'ratio', 'target');
row(
  'median frame time (ms)',
  result.frame.oursMs,
  result.frame.baselineMs,
  result.frame.ratio,
  `≤ ${TARGETS.frameRatio}`,
);
row(
  'JS before 1st frame (gz B)',
  result.bundle.oursGzipBytes,
  result.bundle.baselineGzipBytes,
  result.bundle.ratio,
  `≤ ${TARGETS.bundleRatio}`,
);
row('frames in 2 s idle', result.idle.oursFrames, result.idle.baselineFrames, '', '= 0');
row(
  '1M triangles: frame (ms)',
  result.millionTriangles.frame.oursMs,
  result.millionTriangles.frame.baselineMs,
  result.millionTriangles.frame.ratio,
  `≤ ${TARGETS.bigFrameRatio}`,
);
row(
  '1M: baseline front faces only',
  '',
  result.millionTriangles.baselineFrontOnlyMs,
  +(bigOurs.medianFrameMs / bigFront.medianFrameMs).toFixed(3),
  '(info)',
);
// (The browser reports only tasks of 50 ms or more: 0 means there was none.)
const task = (ms) => (ms ? `${ms} ms` : 'none ≥ 50');
row('1M: longest task, slider', task(longestSlider), '', '', `≤ ${TARGETS.longestTaskMs} ms`);
row('1M: longest task, handle', task(longestHandle), '', '', `≤ ${TARGETS.longestTaskMs} ms`);
for (const [name, d] of [
  ['slider', slider],
  ['handle', handle],
])
  for (const f of d.blockingFrames)
    console.log(
      `  ${name} drag, ${f.atMs} ms in: a ${f.ms} ms frame (rendering ${f.renderMs} ms) ran ${f.scripts.join(', ') || 'no script'}`,
    );
row(`CPU clip, ${clip.triangles} tri (ms)`, clip.ms, '', '', `≤ ${TARGETS.clipAtLimitMs} ms`);
row('2M-triangle STL: shown (s)', openS, '', '', '(info)');
row('2M STL: longest task', task(fileOpen.longestMs), '', '', '(info)');
for (const f of fileOpen.blockingFrames)
  console.log(
    `  opening the STL, ${f.atMs} ms in: a ${f.ms} ms frame (rendering ${f.renderMs} ms) ran ${f.scripts.join(', ') || 'no script'}`,
  );
for (const [size, f] of Object.entries(feel)) {
  console.log(`\nwhat a user feels at ${size} (canvas ${f.canvas.width} × ${f.canvas.height})`);
  row(
    'edit → pixels (ms)',
    f.editToPixels.oursMs,
    f.editToPixels.baselineMs,
    spread(f.editToPixels),
    `≤ ${TARGETS.editRatio}`,
  );
  row(
    'slider key → pixels (ms)',
    f.sliderKeyToPixels.oursMs,
    f.sliderKeyToPixels.baselineMs,
    spread(f.sliderKeyToPixels),
    `≤ ${TARGETS.editRatio}`,
  );
  row(
    'slider key → on screen (ms)',
    f.sliderKeyToScreen.oursMs,
    f.sliderKeyToScreen.baselineMs,
    spread(f.sliderKeyToScreen),
    '(info)',
  );
  row(
    'slider drag (frames/s)',
    f.sliderDrag.ours.fps,
    f.sliderDrag.baseline.fps,
    spread(f.sliderDrag, f.sliderDrag.fpsRatio),
    `≥ ${TARGETS.dragFpsRatio}`,
  );
  row(
    'handle drag (frames/s)',
    f.handleDrag.ours.fps,
    f.handleDrag.baseline.fps,
    spread(f.handleDrag, f.handleDrag.fpsRatio),
    `≥ ${TARGETS.dragFpsRatio}`,
  );
  row(
    'drags: longest task',
    task(Math.max(f.sliderDrag.ours.longestTaskMs, f.handleDrag.ours.longestTaskMs)),
    '',
    '',
    `≤ ${TARGETS.longestTaskMs} ms`,
  );
  coldLoadRows(f.coldLoad);
}
console.log(
  `\nthe low-end profile at ${lowEnd.viewport.width}x${lowEnd.viewport.height}: the CPU 4 × slower, 1.6 Mbit/s at 150 ms`,
);
row(
  'edit → pixels (ms)',
  lowEnd.editToPixels.oursMs,
  lowEnd.editToPixels.baselineMs,
  spread(lowEnd.editToPixels),
  `≤ ${TARGETS.editRatio}`,
);
coldLoadRows(lowEnd.coldLoad);
if (result.bundle.oursLoadedLater.length)
  console.log(
    'loaded after the first frame:',
    result.bundle.oursLoadedLater.map((f) => `${f.file} (${f.gzip} B gz)`).join(', '),
  );
console.log(result.pass ? '\nall targets met' : '\nTARGET MISSED');
console.log('written: bench/results.json');
