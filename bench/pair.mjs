/**
 * npm run bench:pair — two builds of the page (or one build with a change
 * made in the page) dragged in turns, to tell whether a change makes a drag
 * draw more frames. The feel bench's drags (bench/feel.mjs), measured on
 * pages open side by side, in turns (ABAB, then BABA), each from the scene
 * the page opened with; on this machine a drag's frame rate drifts by 10 %
 * between two runs of the same build, so a change is judged over pairs.
 *
 *   PAGES='now|dist,then|old-dist'   name|folder[|fragment], one per page
 *   JS_<name>='…'                    run in that page once it is ready (a change to try without a build)
 *   KIND=handle|slider  PAIRS=4  W=1280 H=720  BARE=1 (the bare three.js page too)
 *
 * Prints each drag (and what ran in a long task), and per page its frames a
 * second (sorted) and their mean.
 */
import { open, handleDrag, sliderDrag, fromTheStart, bareUrlFor } from './feel.mjs';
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
const drag = process.env.KIND === 'slider' ? sliderDrag : handleDrag;

const tabs = {};
for (const [name, , fragment = ''] of pages) {
  tabs[name] = await open(browser, `${base}/${name}/${fragment}`, viewport, 'ours');
  if (process.env[`JS_${name}`]) await tabs[name].evaluate(process.env[`JS_${name}`]);
}
if (process.env.BARE)
  tabs.bare = await open(browser, (await bareUrlFor(base, tabs[pages[0][0]])).url, viewport, 'bare');
const got = Object.fromEntries(Object.keys(tabs).map((n) => [n, []]));
for (let k = 0; k < +(process.env.PAIRS ?? 4); k++) {
  const order = Object.keys(tabs);
  if (k % 2) order.reverse();
  for (const name of order) {
    const side = name === 'bare' ? 'bare' : 'ours';
    const page = tabs[name];
    await page.bringToFront();
    const r = await fromTheStart(page, side, drag);
    got[name].push(r.fps);
    console.log(name, k + 1, JSON.stringify(r));
    // A long task: what the browser says ran in its frame (long animation frames: the scripts, the rendering).
    if (r.longestTaskMs > 0)
      for (const f of (await longTasks(page)).frames)
        console.log(
          `  ${f.atMs} ms in: a ${f.ms} ms frame (rendering ${f.renderMs} ms) ran ${f.scripts.join(', ') || 'no script'}`,
        );
  }
}
for (const [name, fps] of Object.entries(got)) {
  const sorted = [...fps].sort((a, b) => a - b);
  console.log(
    `${name}: ${sorted.join(' ')} frames/s, mean ${(fps.reduce((a, b) => a + b, 0) / fps.length).toFixed(1)}`,
  );
}
await browser.close();
server.close();
