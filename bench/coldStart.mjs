/**
 * npm run bench:cold — where a cold load's time goes, from navigation to the first frame, on our page and on the bare
 * three.js page (docs/performance.md, "The cold start"). Each page is built with source maps into a folder of its
 * own and loaded cold (a fresh context) LOADS times in turns at 1280 × 720, under Chromium's tracing:
 *   - the main thread's time by kind (the trace's events, each counted once: its own time less its children's);
 *   - the JavaScript's own time by source folder (the V8 sampling profile, mapped back through the source maps);
 *   - the shader programs linked, and the time in compiling and linking them (measured in the page);
 *   - the fonts and scripts fetched before the first frame;
 *   - on our page, the same from the first frame to the panels ready.
 * And, in untraced cold loads of their own in between, when each page's first frame is drawn (its draw calls made,
 * the 'first-frame' mark) and when its pixels are (the GPU done with them: markFirstPixels). Medians over the loads.
 * Last, what a new shader program costs this GPU (programCost), and what each pipeline of each page's first frame
 * costs at its first draw (pipelinesOfFirstFrame). Prints tables and writes bench/cold-start.json.
 */
import { execSync } from 'node:child_process';
import { mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, relative } from 'node:path';
import { SourceMapConsumer } from 'source-map-js';
import { markFirstPixels } from './inPage.mjs';
import { launchBrowser, serveRoots } from './serve.mjs';

const LOADS = Number(process.env.LOADS ?? 5);
const VIEWPORT = { width: 1280, height: 720 };
/** The bare page's canvas at 1280 × 720: the size our views' canvas takes there (bench/feel.mjs measures it). */
const BARE_CANVAS = { width: 900, height: 658 };
const CATEGORIES = [
  'devtools.timeline',
  'disabled-by-default-devtools.timeline',
  'v8',
  'v8.execute',
  'disabled-by-default-v8.cpu_profiler',
  'blink.user_timing',
  'loading',
].join(',');

const median = (xs) => (xs.length ? [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)] : 0);

/** The kinds of main-thread work, by trace event name. */
const KIND_OF = {
  ParseHTML: 'parse HTML',
  'v8.compile': 'compile JavaScript',
  'v8.compileModule': 'compile JavaScript',
  'V8.CompileCode': 'compile JavaScript',
  'v8.produceModuleCache': 'compile JavaScript',
  'v8.parseOnBackground': 'compile JavaScript',
  EvaluateScript: 'run JavaScript',
  'v8.evaluateModule': 'run JavaScript',
  FunctionCall: 'run JavaScript',
  TimerFire: 'run JavaScript',
  FireAnimationFrame: 'run JavaScript',
  RunMicrotasks: 'run JavaScript',
  'v8.run': 'run JavaScript',
  EventDispatch: 'run JavaScript',
  ParseAuthorStyleSheet: 'style and layout',
  UpdateLayoutTree: 'style and layout',
  Layout: 'style and layout',
  PrePaint: 'paint',
  Paint: 'paint',
  Layerize: 'paint',
  UpdateLayer: 'paint',
  MinorGC: 'garbage collection',
  MajorGC: 'garbage collection',
  'V8.GCScavenger': 'garbage collection',
  'V8.GCFinalizeMC': 'garbage collection',
  'BlinkGC.AtomicPhase': 'garbage collection',
  DecodeImage: 'images and fonts',
  ResourceReceivedData: 'network (main thread)',
  ResourceFinish: 'network (main thread)',
};

/** Counts the shader programs linked and the time spent compiling and linking them, from the page's start. */
function countShaders() {
  const gl = WebGL2RenderingContext.prototype;
  const s = { linked: 0, ms: 0, at: [] };
  window.__shaders = s;
  for (const name of ['compileShader', 'linkProgram', 'getShaderParameter', 'getProgramParameter']) {
    const f = gl[name];
    gl[name] = function (...args) {
      const t = performance.now();
      try {
        return f.apply(this, args);
      } finally {
        s.ms += performance.now() - t;
        if (name === 'linkProgram') {
          s.linked++;
          s.at.push(t);
        }
      }
    };
  }
}

/** One cold load, untraced: the first frame's mark and its pixels (markFirstPixels), in ms from navigation. */
async function pixelsLoad(browser, url) {
  const context = await browser.newContext({ viewport: VIEWPORT });
  const page = await context.newPage();
  await page.addInitScript(markFirstPixels);
  await page.goto(url);
  await page.waitForFunction(() => performance.getEntriesByName('first-pixels').length > 0, undefined, {
    timeout: 60_000,
  });
  const t = await page.evaluate(() => ({
    drawn: performance.getEntriesByName('first-frame')[0].startTime,
    pixels: performance.getEntriesByName('first-pixels')[0].startTime,
  }));
  await context.close();
  return t;
}

/**
 * A page's first frame's draw calls one by one, each waited for by a read of one pixel (in a cold load of its own, so
 * the frame comes later than it would): for each pipeline (its program's shaders, the primitive, the depth test,
 * blending, culling, the canvas or a render target), how many draws used it and the time of its first draw, where
 * SwiftShader compiles it, and of the others together.
 */
async function pipelinesOfFirstFrame(browser, url) {
  const context = await browser.newContext({ viewport: VIEWPORT });
  const page = await context.newPage();
  await page.addInitScript(() => {
    const C = WebGL2RenderingContext.prototype;
    const rows = new Map();
    window.__pipelines = rows;
    let program = null;
    const source = C.shaderSource;
    C.shaderSource = function (s, src) {
      s.__chars = src.length;
      return source.call(this, s, src);
    };
    const attach = C.attachShader;
    C.attachShader = function (p, s) {
      p.__chars = [...(p.__chars ?? []), s.__chars];
      return attach.call(this, p, s);
    };
    const use = C.useProgram;
    C.useProgram = function (p) {
      program = p;
      return use.call(this, p);
    };
    const modes = ['points', 'lines', 'line loop', 'line strip', 'triangles', 'triangle strip', 'triangle fan'];
    for (const name of ['drawArrays', 'drawElements']) {
      const draw = C[name];
      C[name] = function (...a) {
        if (performance.getEntriesByName('first-frame').length) return draw.apply(this, a);
        const key = [
          `program of ${program?.__chars?.join(' + ')} characters`,
          modes[a[0]],
          this.isEnabled(this.DEPTH_TEST) ? 'depth test' : 'no depth test',
          this.isEnabled(this.BLEND) ? 'blending' : '',
          this.isEnabled(this.CULL_FACE) ? 'culling' : '',
          this.isEnabled(this.POLYGON_OFFSET_FILL) ? 'polygon offset' : '',
          this.getParameter(this.FRAMEBUFFER_BINDING) ? 'into a render target' : 'into the canvas',
        ]
          .filter(Boolean)
          .join(', ');
        const one = () => this.readPixels(0, 0, 1, 1, this.RGBA, this.UNSIGNED_BYTE, new Uint8Array(4));
        one();
        const t = performance.now();
        const r = draw.apply(this, a);
        one();
        const ms = performance.now() - t;
        const row = rows.get(key) ?? { draws: 0, firstMs: ms, othersMs: 0 };
        if (row.draws > 0) row.othersMs += ms;
        row.draws++;
        rows.set(key, row);
        return r;
      };
    }
  });
  await page.goto(url);
  await page.waitForFunction(() => performance.getEntriesByName('first-frame').length > 0, undefined, {
    timeout: 60_000,
  });
  const rows = await page.evaluate(() => [...window.__pipelines]);
  await context.close();
  return rows.map(([pipeline, r]) => ({
    pipeline,
    draws: r.draws,
    firstDrawMs: +r.firstMs.toFixed(1),
    otherDrawsMs: +r.othersMs.toFixed(1),
  }));
}

/**
 * What a new program costs this GPU, on a blank page of its own with a canvas of the views' size (antialiased, as
 * both pages' are): the link, its first draw of one triangle (where SwiftShader compiles it), the same draw again,
 * that draw after a resize of the canvas, and with blending on (a new pipeline of the same program); each waited
 * for by a read of one pixel. Medians of five programs, each a trivial shader with a constant of its own.
 */
async function programCost(browser) {
  const page = await browser.newPage({ viewport: VIEWPORT });
  await page.setContent(`<canvas width="${BARE_CANVAS.width}" height="${BARE_CANVAS.height}"></canvas>`);
  const rows = await page.evaluate(() => {
    const canvas = document.querySelector('canvas');
    const gl = canvas.getContext('webgl2', { antialias: true, preserveDrawingBuffer: true });
    const wait = () => gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
    gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer());
    gl.bufferData(gl.ARRAY_BUFFER, new Float32Array([-1, -1, 3, -1, -1, 3]), gl.STATIC_DRAW);
    wait();
    const timed = (f) => {
      const t = performance.now();
      f();
      wait();
      return performance.now() - t;
    };
    return Array.from({ length: 5 }, (_, k) => {
      const program = gl.createProgram();
      const sources = [
        [gl.VERTEX_SHADER, '#version 300 es\nin vec2 p; void main() { gl_Position = vec4(p, 0.0, 1.0); }'],
        [
          gl.FRAGMENT_SHADER,
          `#version 300 es\nprecision highp float; out vec4 c; void main() { c = vec4(0.${k + 1}); }`,
        ],
      ];
      for (const [type, source] of sources) {
        const shader = gl.createShader(type);
        gl.shaderSource(shader, source);
        gl.compileShader(shader);
        gl.attachShader(program, shader);
      }
      const draw = () => gl.drawArrays(gl.TRIANGLES, 0, 3);
      const link = timed(() => {
        gl.linkProgram(program);
        gl.getProgramParameter(program, gl.LINK_STATUS);
      });
      gl.useProgram(program);
      gl.enableVertexAttribArray(0);
      gl.vertexAttribPointer(0, 2, gl.FLOAT, false, 0, 0);
      const first = timed(draw);
      const again = timed(draw);
      canvas.width += 2;
      gl.viewport(0, 0, canvas.width, canvas.height);
      const resized = timed(draw);
      // The same program blending what it draws over the picture: a pipeline SwiftShader has not made, compiled anew.
      gl.enable(gl.BLEND);
      gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA);
      const newState = timed(draw);
      gl.disable(gl.BLEND);
      return { link, first, again, resized, newState };
    });
  });
  await page.close();
  return Object.fromEntries(
    ['link', 'first', 'again', 'resized', 'newState'].map((k) => [k, +median(rows.map((r) => r[k])).toFixed(1)]),
  );
}

/** One cold load under tracing: the trace's events, and what the page measured. */
async function tracedLoad(browser, url) {
  const context = await browser.newContext({ viewport: VIEWPORT });
  const page = await context.newPage();
  await page.addInitScript(countShaders);
  await browser.startTracing(page, { categories: CATEGORIES.split(',') });
  await page.goto(url);
  // (Our page: until its panels are ready too, the second window; the bare page has none.)
  await page.waitForFunction(
    () =>
      performance.getEntriesByName(document.title.startsWith('Baseline') ? 'first-frame' : 'panels-ready').length > 0,
    undefined,
    { timeout: 60_000 },
  );
  const measured = await page.evaluate(() => {
    const ff = performance.getEntriesByName('first-frame')[0].startTime;
    const shaders = window.__shaders;
    return {
      firstFrameMs: ff,
      programs: shaders.at.filter((t) => t <= ff).length,
      shaderMs: shaders.ms,
      fetched: performance
        .getEntriesByType('resource')
        .filter((r) => r.responseEnd <= ff)
        .map((r) => ({ name: r.name.split('/').pop(), type: r.initiatorType, endMs: Math.round(r.responseEnd) })),
    };
  });
  const trace = JSON.parse((await browser.stopTracing()).toString());
  await context.close();
  return { events: trace.traceEvents ?? trace, measured };
}

/**
 * The renderer's main thread that marked the first frame, and its navigation's start and the mark, in µs; or, with
 * `after`, the window from the first frame's mark to that mark (the panels ready).
 */
function windowOf(events, after = null) {
  const markOf = (name) => events.find((e) => e.name === name && e.cat.includes('blink.user_timing'));
  const mark = markOf('first-frame');
  const nav = events.find(
    (e) => e.name === 'navigationStart' && e.pid === mark.pid && e.args?.data?.isLoadingMainFrame,
  );
  const main = events.find(
    (e) => e.ph === 'M' && e.name === 'thread_name' && e.pid === mark.pid && e.args.name === 'CrRendererMain',
  );
  if (after) return { pid: mark.pid, tid: main.tid, from: mark.ts, to: markOf(after).ts };
  return {
    pid: mark.pid,
    tid: main.tid,
    from: nav?.ts ?? events.find((e) => e.name === 'navigationStart' && e.pid === mark.pid).ts,
    to: mark.ts,
  };
}

/** The main thread's own time by kind in the window, in ms: each event's time less its children's. */
function kindsOf(events, w) {
  const xs = events
    .filter((e) => e.pid === w.pid && e.tid === w.tid && e.ph === 'X' && e.dur !== undefined)
    .filter((e) => e.ts + e.dur > w.from && e.ts < w.to)
    .sort((a, b) => a.ts - b.ts || b.dur - a.dur);
  const own = {};
  const stack = [];
  const clip = (e) => Math.min(e.ts + e.dur, w.to) - Math.max(e.ts, w.from);
  for (const e of xs) {
    while (stack.length && stack.at(-1).ts + stack.at(-1).dur <= e.ts) stack.pop();
    const parent = stack.at(-1);
    const kind = KIND_OF[e.name] ?? (parent ? parent.kind : 'other tasks');
    e.kind = kind;
    own[kind] = (own[kind] ?? 0) + clip(e) / 1000;
    if (parent) own[parent.kind] -= clip(e) / 1000;
    stack.push(e);
  }
  const busy = Object.values(own).reduce((a, b) => a + b, 0);
  own['idle (waiting for the network, a frame, the GPU)'] = (w.to - w.from) / 1000 - busy;
  return own;
}

/** The JavaScript's own time by source folder in the window, in ms, from the sampling profile and the source maps. */
function sourcesOf(events, w, maps) {
  const nodes = new Map();
  const byFolder = {};
  let t = null;
  for (const e of events.filter((x) => x.pid === w.pid && (x.name === 'Profile' || x.name === 'ProfileChunk'))) {
    if (e.name === 'Profile') {
      t = e.args.data.startTime;
      continue;
    }
    const { cpuProfile, timeDeltas } = e.args.data;
    for (const n of cpuProfile?.nodes ?? []) nodes.set(n.id, n);
    (cpuProfile?.samples ?? []).forEach((id, i) => {
      const dt = timeDeltas[i];
      t += dt;
      if (t < w.from || t > w.to) return;
      const f = nodes.get(id)?.callFrame;
      if (!f) return;
      const folder = folderOf(f, maps);
      byFolder[folder] = (byFolder[folder] ?? 0) + (timeDeltas[i + 1] ?? dt) / 1000;
    });
  }
  return byFolder;
}

/**
 * Where a sampled frame's code comes from: our own source file (src/…), a package's function (three.js: the
 * original line that starts the function, which names it), or V8's own entries ((program), (garbage collector)).
 */
function folderOf(frame, maps) {
  if (!frame.url) return frame.functionName.startsWith('(') ? frame.functionName : '(native)';
  const map = maps.get(frame.url.split('/').pop());
  if (!map) return frame.url.split('/').pop();
  const p = map.originalPositionFor({ line: frame.lineNumber + 1, column: frame.columnNumber });
  if (!p.source) return '(unmapped)';
  const own = p.source.match(/(?:^|\/)((?:src|bench)\/.*)$/);
  if (own && !p.source.includes('node_modules')) return process.env.LINES ? `${own[1]}:${p.line}` : own[1];
  const pkg = p.source.match(/node_modules\/((?:@[^/]+\/)?[^/]+)/)?.[1] ?? p.source;
  const line = map.sourceContentFor(p.source, true)?.split('\n')[p.line - 1]?.trim().slice(0, 70);
  return pkg === 'three' && line ? `three: ${line}` : pkg;
}

function mapsOf(dir) {
  const maps = new Map();
  for (const f of readdirSync(join(dir, 'assets')).filter((x) => x.endsWith('.js.map')))
    maps.set(f.replace(/\.map$/, ''), new SourceMapConsumer(JSON.parse(readFileSync(join(dir, 'assets', f), 'utf8'))));
  return maps;
}

const sumInto = (acc, o) => {
  for (const [k, v] of Object.entries(o)) {
    acc[k] ??= [];
    acc[k].push(v);
  }
};
const medians = (acc) =>
  Object.fromEntries(
    Object.entries(acc)
      .map(([k, v]) => [k, +median(v).toFixed(1)])
      .sort((a, b) => b[1] - a[1]),
  );

const out = mkdtempSync(join(tmpdir(), 'cold-'));
const dirs = { ours: join(out, 'app'), bare: join(out, 'bare') };
execSync(`npx vite build --sourcemap --emptyOutDir --logLevel warn --outDir ${dirs.ours}`, { stdio: 'inherit' });
execSync(
  `npx vite build --config bench/vite.config.mjs --sourcemap --emptyOutDir --logLevel warn --outDir ${dirs.bare}`,
  {
    stdio: 'inherit',
  },
);
const { server, base } = await serveRoots({ '/app/': dirs.ours, '/baseline/': dirs.bare });
const urls = { ours: `${base}/app/`, bare: `${base}/baseline/?w=${BARE_CANVAS.width}&h=${BARE_CANVAS.height}` };
const maps = { ours: mapsOf(dirs.ours), bare: mapsOf(dirs.bare) };
const browser = await launchBrowser();
const got = {
  ours: { kinds: {}, sources: {}, first: [], programs: [], shaderMs: [], drawn: [], pixels: [] },
  bare: { kinds: {}, sources: {}, first: [], programs: [], shaderMs: [], drawn: [], pixels: [] },
};
/** Our page from its first frame to its panels ready. */
const panels = { kinds: {}, sources: {}, ms: [] };
const fetched = {};
let program = null;
const pipelines = {};
try {
  for (let k = 0; k < LOADS; k++)
    for (const side of k % 2 ? ['bare', 'ours'] : ['ours', 'bare']) {
      const { events, measured } = await tracedLoad(browser, urls[side]);
      const w = windowOf(events);
      const g = got[side];
      g.first.push((w.to - w.from) / 1000);
      g.programs.push(measured.programs);
      g.shaderMs.push(measured.shaderMs);
      sumInto(g.kinds, kindsOf(events, w));
      sumInto(g.sources, sourcesOf(events, w, maps[side]));
      fetched[side] = measured.fetched;
      if (side === 'ours') {
        const p = windowOf(events, 'panels-ready');
        panels.ms.push((p.to - p.from) / 1000);
        sumInto(panels.kinds, kindsOf(events, p));
        sumInto(panels.sources, sourcesOf(events, p, maps.ours));
      }
      const px = await pixelsLoad(browser, urls[side]);
      g.drawn.push(px.drawn);
      g.pixels.push(px.pixels);
      console.log(
        `${side}: load ${k + 1} of ${LOADS}, first frame at ${g.first.at(-1).toFixed(0)} ms traced; untraced drawn at ${px.drawn.toFixed(0)}, its pixels at ${px.pixels.toFixed(0)}`,
      );
    }
  program = await programCost(browser);
  for (const side of ['ours', 'bare']) pipelines[side] = await pipelinesOfFirstFrame(browser, urls[side]);
} finally {
  await browser.close();
  server.close();
  rmSync(out, { recursive: true, force: true });
}

const result = {
  date: new Date().toISOString().slice(0, 10),
  loads: LOADS,
  viewport: VIEWPORT,
  ...Object.fromEntries(
    Object.entries(got).map(([side, g]) => [
      side,
      {
        firstFrameMs: +median(g.first).toFixed(0),
        untraced: { firstFrameMs: +median(g.drawn).toFixed(0), firstPixelsMs: +median(g.pixels).toFixed(0) },
        programsLinked: median(g.programs),
        shaderCompileAndLinkMs: +median(g.shaderMs).toFixed(1),
        mainThreadMs: medians(g.kinds),
        javascriptBySourceMs: medians(g.sources),
        fetchedBeforeFirstFrame: fetched[side],
      },
    ]),
  ),
};
result.programFirstDrawMs = program;
result.firstFramePipelines = pipelines;
result.ours.panels = {
  afterFirstFrameMs: +median(panels.ms).toFixed(0),
  mainThreadMs: medians(panels.kinds),
  javascriptBySourceMs: medians(panels.sources),
};
writeFileSync('bench/cold-start.json', `${JSON.stringify(result, null, 2)}\n`);
for (const side of ['ours', 'bare']) {
  const r = result[side];
  console.log(
    `\n${side}: first frame ${r.firstFrameMs} ms; ${r.programsLinked} programs linked, ${r.shaderCompileAndLinkMs} ms compiling and linking`,
  );
  console.table(r.mainThreadMs);
  console.table(Object.fromEntries(Object.entries(r.javascriptBySourceMs).slice(0, 30)));
}
console.log(`\nours: panels ready ${result.ours.panels.afterFirstFrameMs} ms after the first frame`);
console.table(result.ours.panels.mainThreadMs);
console.table(Object.fromEntries(Object.entries(result.ours.panels.javascriptBySourceMs).slice(0, 30)));
for (const side of ['ours', 'bare'])
  console.log(
    `${side}, untraced: first frame drawn at ${result[side].untraced.firstFrameMs} ms, its pixels at ${result[side].untraced.firstPixelsMs} ms`,
  );
console.log(
  `a new program on this GPU: linked in ${program.link} ms, drawn first in ${program.first} ms, again in ${program.again} ms, after a resize in ${program.resized} ms, blending in ${program.newState} ms`,
);
for (const side of ['ours', 'bare']) {
  console.log(`\n${side}: the first frame's pipelines, each draw waited for`);
  console.table(pipelines[side]);
}
console.log(`(written to ${relative(process.cwd(), 'bench/cold-start.json')})`);
