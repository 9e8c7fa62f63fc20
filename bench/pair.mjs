/**
 * npm run bench:pair — two builds of the page (or one build with a change
 * made in the page) dragged or edited in turns, to tell whether a change makes
 * a drag draw more frames or an edit reach its pixels sooner. The feel
 * bench's measures (bench/feel.mjs), on pages open side by side, in turns
 * (ABAB, then BABA), each from the scene the page opened with; on this
 * machine a drag's frame rate drifts by 10 % between two runs of the same
 * build, so a change is judged over pairs.
 *
 *   PAGES='now|dist,then|old-dist'   name|folder[|fragment], one per page
 *   JS_<name>='…'                    run in that page once it is ready (a change to try without a build)
 *   KIND=handle|slider|edit|key  PAIRS=4  W=1280 H=720  BARE=1 (the bare three.js page too)
 *   LOW=1                            the low-end profile (bench/feel.mjs's throttle) once each page is open
 *
 * A drag prints its frames a second (and what ran in a long task); an edit
 * (setState) or a key on the θ_fovy slider, the median of its EDITS times to
 * the pixels. Per page: the pairs' figures sorted, and their mean.
 */
import {
  open,
  handleDrag,
  sliderDrag,
  editLatency,
  sliderLatency,
  fromTheStart,
  throttle,
  bareUrlFor,
  EDITS,
  median,
} from './feel.mjs';
import { longTasks } from './inPage.mjs';
import { serveRoots, launchBrowser } from './serve.mjs';
import { existsSync } from 'node:fs';
import { join } from 'node:path';

const pages = (process.env.PAGES ?? 'now|dist').split(',').map((s) => s.split('|'));
for (const [name, dir] of pages) {
  if (!/^\w+$/.test(name ?? '') || !dir || !existsSync(join(dir, 'index.html'))) {
    console.error(
      `bench:pair: PAGES wants name|folder[|fragment] entries, a built page in each folder; "${[name, dir].join('|')}" is not one`,
    );
    process.exit(2);
  }
}
const roots = Object.fromEntries([...pages.map(([name, dir]) => [`/${name}/`, dir]), ['/baseline/', 'bench/dist']]);
const { server, base } = await serveRoots(roots);
const browser = await launchBrowser();
const viewport = { width: +(process.env.W ?? 1280), height: +(process.env.H ?? 720) };
/** What one pair measures in a page, and its figure (frames a second, or milliseconds to the pixels). */
const KINDS = {
  handle: { measure: handleDrag, figure: (r) => r.fps, unit: 'frames/s' },
  slider: { measure: sliderDrag, figure: (r) => r.fps, unit: 'frames/s' },
  edit: { measure: editLatency, figure: (r) => +median(r.times).toFixed(1), unit: 'ms to the pixels' },
  key: { measure: sliderLatency, figure: (r) => +median(r.times).toFixed(1), unit: 'ms to the pixels' },
};
const kind = KINDS[process.env.KIND ?? 'handle'];
if (!kind) {
  console.error(`bench:pair: KIND is one of ${Object.keys(KINDS).join(', ')}`);
  process.exit(2);
}

const tabs = {};
for (const [name, , fragment = ''] of pages) {
  tabs[name] = await open(browser, `${base}/${name}/${fragment}`, viewport, 'ours');
  if (process.env[`JS_${name}`]) await tabs[name].evaluate(process.env[`JS_${name}`]);
}
if (process.env.BARE)
  tabs.bare = await open(browser, (await bareUrlFor(base, tabs[pages[0][0]])).url, viewport, 'bare');
if (process.env.LOW) for (const page of Object.values(tabs)) await throttle(page);
const got = Object.fromEntries(Object.keys(tabs).map((n) => [n, []]));
for (let k = 0; k < +(process.env.PAIRS ?? 4); k++) {
  const order = Object.keys(tabs);
  if (k % 2) order.reverse();
  for (const name of order) {
    const side = name === 'bare' ? 'bare' : 'ours';
    const page = tabs[name];
    await page.bringToFront();
    const r = await fromTheStart(page, side, kind.measure, EDITS);
    got[name].push(kind.figure(r));
    console.log(name, k + 1, kind.figure(r), r.times ? `(${r.unchanged} unchanged)` : JSON.stringify(r));
    // A long task: what the browser says ran in its frame (long animation frames: the scripts, the rendering).
    if (r.longestTaskMs > 0)
      for (const f of (await longTasks(page)).frames)
        console.log(
          `  ${f.atMs} ms in: a ${f.ms} ms frame (rendering ${f.renderMs} ms) ran ${f.scripts.join(', ') || 'no script'}`,
        );
  }
}
for (const [name, xs] of Object.entries(got)) {
  const sorted = [...xs].sort((a, b) => a - b);
  console.log(
    `${name}: ${sorted.join(' ')} ${kind.unit}, mean ${(xs.reduce((a, b) => a + b, 0) / xs.length).toFixed(1)}`,
  );
}
await browser.close();
server.close();
