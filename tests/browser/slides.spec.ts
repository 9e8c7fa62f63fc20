/**
 * The example deck (examples/slides.html, reveal.js) stepping through its
 * stage slides, driving one visualizer served from another origin, and still
 * right after reveal.js unloads and reloads the iframe.
 */
import type { Frame, Page } from '@playwright/test';
import { expect, watchedTest as test } from './fixtures';
import { referenceTrace, type StateLike } from './reference';
import { modelById, vertexOf, type ModelId } from '../../src/core/models/models';

const VIZ = 'http://127.0.0.1:4174/';
type RevealLike = { next(): void; slide(h: number, v?: number): void; getIndices(): { h: number; v: number } };

const frameOf = (page: Page): Frame | undefined =>
  page.frames().find((f) => f !== page.mainFrame() && f.url().startsWith(VIZ));

/** The stage slides, in order: what each one shows, and which coordinates its readout gives. */
const STAGES = [
  { stage: 'modeling', views: ['object', 'world'], space: 'world', morph: 0 },
  { stage: 'viewing', views: ['world', 'view'], space: 'view', morph: 0 },
  { stage: 'projection', views: ['view', 'clip'], space: 'clip', morph: 0 },
  { stage: 'division', views: ['clip', 'ndc'], space: 'ndc', morph: 1 },
  { stage: 'viewport', views: ['ndc', 'screen'], space: 'screen', morph: 0 },
] as const;

/** The readout a slide should give for `space`: the probed vertex's coordinates there, by the reference (gl-matrix) from the frame's state, to 3 decimals. */
async function referenceReadout(f: Frame, space: (typeof STAGES)[number]['space']): Promise<string> {
  const st = (await f.evaluate(() => window.pipeline.getState())) as unknown as StateLike & {
    model: ModelId;
    probe: number;
  };
  const at = referenceTrace(st, [...vertexOf(modelById(st.model), st.probe)])[space]!;
  return `(${at.map((x) => x.toFixed(3)).join(', ')})`;
}

async function expectStage(page: Page, s: (typeof STAGES)[number]): Promise<void> {
  await expect
    .poll(
      async () =>
        frameOf(page) &&
        (await frameOf(page)!
          .evaluate(() => window.pipeline?.getView().views)
          .catch(() => null)),
    )
    .toEqual(s.views);
  const f = frameOf(page)!;
  await expect.poll(() => f.evaluate(() => window.pipeline.getSession().morph)).toBe(s.morph);
  // The slide's readout is the probed vertex in the slide's space, read through the bridge: as the reference has it.
  const readout = page.locator(`section[data-stage="${s.stage}"] .readout`);
  await expect(readout).toHaveAttribute('data-ready', 'true');
  await expect(readout.locator('span')).toHaveText(await referenceReadout(f, s.space));
  // Only the slide's views are drawn, side by side or stacked, inside the frame.
  const shown = await f.evaluate(() =>
    [...document.querySelectorAll<HTMLElement>('.view')].filter((v) => !v.hidden).map((v) => v.dataset.space),
  );
  expect(shown.sort()).toEqual([...s.views].sort());
}

/** The deck at 1280 × 720, driving the visualizer of the second origin; `reveal(fn, ...args)` calls reveal.js. */
async function openDeck(page: Page) {
  await page.setViewportSize({ width: 1280, height: 720 });
  await page.goto(`/examples/slides.html?visualizer=${VIZ}`);
  await page.waitForFunction(() => typeof (window as unknown as { Reveal?: RevealLike }).Reveal?.next === 'function');
  return (fn: string, ...args: number[]) =>
    page.evaluate(
      ([f, a]) =>
        (window as unknown as { Reveal: Record<string, (...x: number[]) => void> }).Reveal[f as string]!(
          ...(a as number[]),
        ),
      [fn, args] as const,
    );
}

test('the reveal.js deck steps the visualizer through the pipeline, and it is right again after an unload and reload', async ({
  page,
}) => {
  const reveal = await openDeck(page);
  await reveal('next'); // title → the first stage
  for (const [i, s] of STAGES.entries()) {
    if (i > 0) await reveal('next');
    expect(await page.evaluate(() => (window as unknown as { Reveal: RevealLike }).Reveal.getIndices())).toMatchObject({
      h: 1,
      v: i,
    });
    await expectStage(page, s);
    await page.screenshot({ path: `tests/browser/screenshots/slides-${s.stage}.png` });
  }
  // An edit in the visualizer shows in the slide's readout at once (the deck subscribed to changes).
  await frameOf(page)!.evaluate(() => window.pipeline.setState({ viewport: { width: 800 } }));
  const f = frameOf(page)!;
  await expect(page.locator('section[data-stage="viewport"] .readout span')).toHaveText(
    await referenceReadout(f, 'screen'),
  );

  // Two slides further on, reveal.js unloads the iframe (viewDistance 2) …
  await reveal('slide', 3);
  await expect.poll(() => page.locator('#visualizer').getAttribute('src')).toBeNull();
  // … and reloads it on the way back: the deck sends the slide again on `ready`.
  await reveal('slide', 1, 3);
  await expectStage(page, STAGES[3]);
  // The slide's own scene, not the edit made before the reload, nor the last scene of the full page.
  expect(await frameOf(page)!.evaluate(() => window.pipeline.getState().viewport.width)).toBe(600);
  await reveal('slide', 1, 0);
  await expectStage(page, STAGES[0]);
});

test('a self-check slide poses its exercise in the deck: only the screen view and the practice card show, and each answer’s verdict comes back to the slide', async ({
  page,
}) => {
  const reveal = await openDeck(page);
  await reveal('slide', 1, 5);
  await expect
    .poll(() =>
      frameOf(page)
        ?.evaluate(() => window.pipeline?.practice?.state().link)
        .catch(() => null),
    )
    .toBe('pixel:42:2');
  const f = frameOf(page)!;
  // Nothing of the page but the screen view and the exercise.
  const shown = await f.evaluate(() =>
    Object.fromEntries(
      [
        'header.bar',
        '.probe-panel',
        '.strip-wrap',
        'details.worked',
        '.view-foot',
        '.practice-launch',
        '.class-card',
        '.panel-stages',
        'section.practice',
      ].map((sel) => [sel, [...document.querySelectorAll(sel)].some((e) => e.getBoundingClientRect().width > 0)]),
    ),
  );
  expect(Object.entries(shown).filter(([, on]) => on)).toEqual([['section.practice', true]]);
  await expect.poll(() => f.evaluate(() => window.pipeline.getView().views)).toEqual(['screen']);

  // The right pixel, by the reference (gl-matrix) from the exercise's scene.
  const st = (await f.evaluate(() => window.pipeline.getState())) as unknown as StateLike & {
    model: ModelId;
    probe: number;
  };
  const [x, y] = referenceTrace(st, [...vertexOf(modelById(st.model), st.probe)]).screen!;
  const verdict = page.locator('section[data-stage="check"] .verdict');
  // A wrong answer: the slide hears that it is wrong and what is off, and no number of the answer.
  await f.locator('#practice-n0').fill(String(Math.round(x! + 120)));
  await f.locator('#practice-n1').fill(String(Math.round(y!)));
  // (By the keys: reveal.js scales the slide, and Playwright's pointer misses the button in a scaled frame; a person's does not.)
  await f.locator('#practice-n1').press('Enter');
  await expect(verdict).toHaveAttribute('data-correct', 'false');
  const wrong = (await verdict.textContent())!;
  expect(wrong).toMatch(/^Try 1: /);
  for (const n of [x!, y!]) expect(wrong).not.toContain(String(Math.round(n)));
  await page.screenshot({ path: 'tests/browser/screenshots/slides-check.png' });
  // The right one.
  await f.locator('#practice-n0').fill(x!.toFixed(1));
  await f.locator('#practice-n1').fill(y!.toFixed(1));
  await f.getByRole('button', { name: 'Check' }).press('Enter');
  await expect(verdict).toHaveAttribute('data-correct', 'true');
  await expect(verdict).toContainText(/^Try 2: /);

  // Back to the viewport stage: the set is left, the slide's own scene, views and panels come back.
  await reveal('slide', 1, 4);
  await expectStage(page, STAGES[4]);
  expect(await f.evaluate(() => window.pipeline.practice!.state().active)).toBe(false);
  expect(await f.evaluate(() => window.pipeline.getView().panels)).toEqual(['controls']);
});
