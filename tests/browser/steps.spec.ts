/**
 * The modeling stage as a list of steps, as a student uses it: reorder by
 * keyboard and by drag, add, copy, switch off and remove, bad input beside
 * its field, and the world view's ghosts of the partial products, each
 * checked against gl-matrix (tests/browser/reference.ts) or a hand calculation.
 */
import AxeBuilder from '@axe-core/playwright';
import type { Page } from '@playwright/test';
import { type mat4, vec4 } from 'gl-matrix';
import { expect, probeTable, ready, settle, surface, test, view } from './fixtures';
import { glMatrixProduct, pointThroughSteps, referenceTrace, type StateLike, type StepLike } from './reference';

const state = (app: Page) => app.evaluate(() => window.pipeline.getState()) as unknown as Promise<StateLike>;
/** Open the app at a link, ready (its API there) and still. */
async function open(app: Page, url: string): Promise<void> {
  await app.goto(url);
  await ready(app);
  await settle(app);
}
const steps = (app: Page) => app.locator('.stage[data-stage="modeling"] .step-list > li');

/** The probe's world row against the reference's world coordinates of the probed vertex. */
async function expectProbeWorld(app: Page, object: number[], want?: number[]): Promise<void> {
  await settle(app);
  const ref = referenceTrace(await state(app), object).world;
  if (want) expect(ref.slice(0, 3).map((v) => +v.toFixed(9) + 0)).toEqual(want);
  const shown = (await probeTable(app)).world!;
  for (let i = 0; i < 3; i++) expect(Math.abs(shown[i]! - ref[i]!), `world ${'xyz'[i]}`).toBeLessThan(5e-4);
}

// The cube's vertex 7 is (1, 1, 1) (src/core/models/models.ts: x by bit 0, y by bit 1, z by bit 2).
const V7 = [1, 1, 1];

test('reorder the steps by keyboard and by drag: the model moves, the probe follows gl-matrix, the move is announced', async ({
  app,
}) => {
  await open(app, '/?model=cube&probe=7&steps=rz90;t2,0,0');
  const list = app.getByRole('list', { name: /Steps of M_object→world/ });
  await expect(list).toBeVisible();
  await expect(list.getByRole('listitem')).toHaveCount(2);
  // Rz(90°) · T(2, 0, 0): (1, 1, 1) is moved to (3, 1, 1), then turned (x → y) to (−1, 3, 1).
  await expectProbeWorld(app, V7, [-1, 3, 1]);

  // Alt+↓ on S₁ moves it down: T · Rz(90°), turned first to (−1, 1, 1), then moved to (1, 1, 1).
  await steps(app).first().focus();
  await app.keyboard.press('Alt+ArrowDown');
  await expect(app.locator('.modeling-steps [aria-live="polite"]').last()).toHaveText(/moved down: now S₂ of 2/);
  await expect(steps(app).nth(1)).toBeFocused();
  expect((await state(app)).modeling.steps.map((s) => s.kind)).toEqual(['translate', 'rotate']);
  await expectProbeWorld(app, V7, [1, 1, 1]);
  // Undo puts it back: one step.
  await app.locator('body').click({ position: { x: 5, y: 5 } });
  await app.keyboard.press('Control+z');
  await expectProbeWorld(app, V7, [-1, 3, 1]);
  await app.keyboard.press('Control+y');
  await expectProbeWorld(app, V7, [1, 1, 1]);

  // Drag S₂'s grip above S₁: Rz(90°) · T again.
  const grip = steps(app).nth(1).locator('.step-grip');
  const from = (await grip.boundingBox())!;
  const to = (await steps(app).first().boundingBox())!;
  await app.mouse.move(from.x + from.width / 2, from.y + from.height / 2);
  await app.mouse.down();
  for (let k = 1; k <= 8; k++)
    await app.mouse.move(from.x + from.width / 2, from.y + from.height / 2 + ((to.y + 4 - from.y) * k) / 8);
  await app.mouse.up();
  expect((await state(app)).modeling.steps.map((s) => s.kind)).toEqual(['rotate', 'translate']);
  await expect(steps(app).first()).toBeFocused();
  await expectProbeWorld(app, V7, [-1, 3, 1]);
  // The step with focus is the gizmo's; Escape on it lets it go.
  expect((await app.evaluate(() => window.pipeline.getSession().steps)).selected).toBe(0);
  await app.keyboard.press('Escape');
  expect((await app.evaluate(() => window.pipeline.getSession().steps)).selected).toBeNull();
});

test('add, copy, switch off and remove steps: M is their product, every change one undo step', async ({ app }) => {
  await open(app, '/?model=cube&probe=7&steps=t1,0,0');
  const card = app.locator('.stage[data-stage="modeling"]');
  await card.getByRole('button', { name: 'Add a scale step' }).click();
  await expect(steps(app)).toHaveCount(2);
  // The new step does nothing until it is changed: S = I.
  await expectProbeWorld(app, V7, [2, 1, 1]);
  await app.locator('#modeling-step-1-s-x').fill('3');
  await app.locator('#modeling-step-1-s-x').press('Enter');
  // T(1, 0, 0) · S(3, 1, 1): (1, 1, 1) → (3, 1, 1) → (4, 1, 1).
  await expectProbeWorld(app, V7, [4, 1, 1]);
  await card.getByRole('button', { name: 'Copy S₁' }).click();
  await expect(steps(app)).toHaveCount(3);
  await expectProbeWorld(app, V7, [5, 1, 1]);
  // Switch the copy off: out of the product, still in the list.
  await card.getByRole('checkbox', { name: 'S₂ on (in the product)' }).uncheck();
  await expect(steps(app).nth(1)).toHaveAttribute('aria-label', /\(off\)$/);
  await expectProbeWorld(app, V7, [4, 1, 1]);
  expect((await state(app)).modeling.steps[1]).toEqual({ kind: 'translate', by: [1, 0, 0], on: false });
  await card.getByRole('button', { name: 'Remove S₁' }).click();
  await expect(steps(app)).toHaveCount(2);
  await expectProbeWorld(app, V7, [3, 1, 1]);
  // Every step off: M = I, and the card says so.
  await card.getByRole('checkbox', { name: 'S₂ on (in the product)' }).uncheck();
  await expect(card.locator('.step-empty')).toHaveText(/Every step is off: M_object→world = I/);
  await expectProbeWorld(app, V7, [1, 1, 1]);
  // The link carries the steps, the one off with its "!".
  await expect
    .poll(async () => decodeURIComponent(await app.evaluate(() => location.search)))
    .toContain('steps=!t1,0,0;!s3,1,1');
});

test('bad input in a step gets a message beside its field and changes nothing', async ({ app }) => {
  await open(app, '/?model=cube&steps=ra1,0,0,30');
  const before = await state(app);
  for (const [id, text, message] of [
    ['modeling-step-0-axis-x', '0', /no direction/],
    ['modeling-step-0-deg', 'abc', /not a number/],
    ['modeling-step-0-deg', 'Infinity', /finite/],
  ] as const) {
    await app.locator(`#${id}`).fill(text);
    await expect(app.locator(`#${id}-msg`)).toHaveText(message);
    await app.locator(`#${id}`).press('Escape');
    await settle(app);
    expect(await state(app)).toEqual(before);
  }
  // A typed matrix step that projects is refused at its cell.
  await open(app, '/?model=cube&steps=m1,0,0,0,0,1,0,0,0,0,1,0');
  const cell = app.locator('#modeling-step-0-m11');
  await cell.fill('x');
  await expect(app.locator('#modeling-step-0-matrix-msg')).toHaveText(/Row 1, column 1: .*not a number/);
  // Sixteen steps at most: the add buttons are off, and the card says why.
  const many = Array.from({ length: 16 }, () => 's1').join(';');
  await open(app, `/?model=cube&steps=${many}`);
  await expect(app.getByRole('button', { name: 'Add a rotate step' })).toBeDisabled();
  await expect(app.locator('.modeling-steps')).toContainText('At most 16 steps');
});

for (const theme of ['light', 'dark', 'projector'])
  test(`the ghosts of the partial products are drawn where gl-matrix puts them, in the steps’ own colour (${theme})`, async ({
    app,
  }) => {
    // T(4, 0, 0) · Rz(90°) · S(1, 2, 1) on the cube, read right to left: S p, then Rz · S p, then M p (the model).
    await open(app, `/?theme=${theme}&model=cube&views=world&steps=t4,0,0;rz90;s1,2,1`);
    await app.locator('#steps-shown').check();
    await settle(app);
    const list: readonly StepLike[] = (await state(app)).modeling.steps;
    const ghosts = [list.slice(2), list.slice(1)].map(glMatrixProduct);
    const el = surface(app, 'world');
    const rect = (await el.boundingBox())!;
    const observer = (await el.getAttribute('data-observer-from-space'))!.split(' ').map(Number);
    /** The page box of the cube [−1, 1]³ placed by m (world), through the view's observer. */
    const boxOf = (m: Float64Array) => {
      const pts = [0, 1, 2, 3, 4, 5, 6, 7].map((k) => {
        const w = vec4.transformMat4(
          vec4.create(),
          [k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1, 1],
          m as unknown as mat4,
        );
        const q = vec4.transformMat4(vec4.create(), w, observer as unknown as mat4);
        return [rect.x + ((q[0]! / q[3]! + 1) / 2) * rect.width, rect.y + ((1 - q[1]! / q[3]!) / 2) * rect.height];
      });
      return {
        left: Math.min(...pts.map((p) => p[0]!)) - 3,
        right: Math.max(...pts.map((p) => p[0]!)) + 3,
        top: Math.min(...pts.map((p) => p[1]!)) - 3,
        bottom: Math.max(...pts.map((p) => p[1]!)) + 3,
      };
    };
    const boxes = ghosts.map(boxOf);
    const hide = await app.addStyleTag({ content: '.view-labels { visibility: hidden !important; }' });
    await settle(app);
    const png = await app.screenshot();
    await hide.evaluate((e) => (e as HTMLElement).remove());
    // The steps' colour (--view-step) as drawn: at 0.55 of the way from the background, and its anti-aliased edges.
    const step = await app.evaluate(() =>
      getComputedStyle(document.documentElement).getPropertyValue('--view-step').trim(),
    );
    const counts = await app.evaluate(
      async ({ b64, rect, boxes, step }) => {
        const bmp = await createImageBitmap(await (await fetch(`data:image/png;base64,${b64}`)).blob());
        const g = new OffscreenCanvas(bmp.width, bmp.height).getContext('2d')!;
        g.drawImage(bmp, 0, 0);
        const k = bmp.width / innerWidth;
        const d = g.getImageData(
          Math.round(rect.x * k),
          Math.round(rect.y * k),
          Math.round(rect.width * k),
          Math.round(rect.height * k),
        );
        const bg = [d.data[0]!, d.data[1]!, d.data[2]!];
        const c = [1, 3, 5].map((i) => Number.parseInt(step.slice(i, i + 2), 16));
        const drawn = c.map((v, i) => 0.55 * v + 0.45 * bg[i]!);
        let inside = 0,
          outside = 0;
        for (let i = 0; i < d.data.length; i += 4) {
          // Of the colour: on the line from the background to the drawn colour, at least half way.
          const px = [d.data[i]!, d.data[i + 1]!, d.data[i + 2]!];
          const t = px.map((v, j) => (v - bg[j]!) / (drawn[j]! - bg[j]! || 1));
          const tm = (t[0]! + t[1]! + t[2]!) / 3;
          if (!(tm > 0.5 && tm < 1.2 && t.every((x) => Math.abs(x - tm) < 0.15))) continue;
          const p = i / 4,
            x = rect.x + (p % d.width) / k,
            y = rect.y + Math.floor(p / d.width) / k;
          if (boxes.some((b) => x >= b.left && x <= b.right && y >= b.top && y <= b.bottom)) inside++;
          else outside++;
        }
        return { inside, outside };
      },
      { b64: png.toString('base64'), rect, boxes, step },
    );
    expect(counts.inside, 'ghost pixels where the reference puts the ghosts').toBeGreaterThan(150);
    expect(counts.outside, 'ghost pixels elsewhere').toBeLessThan(counts.inside * 0.05);
    // Each ghost is named by its product.
    await expect(app.locator('.label.step-ghost:visible')).toHaveText(['S₃', 'S₂·S₃']);
    // Off again: no ghost.
    await app.locator('#steps-shown').uncheck();
    await settle(app);
    await expect(app.locator('.label.step-ghost:visible')).toHaveCount(0);
  });

test('the probe’s arithmetic takes the vertex through the steps one by one, and the card writes M as their product', async ({
  app,
}) => {
  await open(app, '/?model=cube&probe=7&steps=t4,0,0;rz90;s1,2,1');
  const through = app.locator('.worked [data-step="modeling"] .through-steps > li');
  // p = (1, 1, 1); S(1, 2, 1) p = (1, 2, 1); Rz(90°) → (−2, 1, 1); T(4, 0, 0) → (2, 1, 1) (hand calculation).
  await expect(through).toHaveText([
    'p = (1, 1, 1)',
    'S₃ p = (1, 2, 1) (after S₃)',
    'S₂·S₃ p = (−2, 1, 1) (after S₂)',
    'S₁⋯S₃ p = (2, 1, 1) (after S₁)',
  ]);
  const product = app.locator('.steps-product');
  await expect(product).toHaveAttribute(
    'aria-label',
    'M_object→world = T · R_z · S = T(4, 0, 0) · R_z(90°) · S(1, 2, 1)',
  );
});

test.describe('at 1920 × 1080', () => {
  test.use({ viewport: { width: 1920, height: 1080 } });

  test('gimbal lock: with Ry at 90°, the handles of Rx and of Rz move the probe the same way; Ry’s moves it another way', async ({
    app,
  }) => {
    await open(app, '/?model=cube&probe=7');
    await app.locator('#steps-preset').selectOption('gimbal-lock');
    await expect(steps(app)).toHaveCount(4);
    await expect(app.locator('.steps-preset-explain')).toContainText('same axis as Rx');
    const v = view(app, 'world');
    const world = async () => (await probeTable(app)).world!.slice(0, 3);
    const start = await world();
    /** Choose step i in the panel, hover the world view, and drag its gizmo's ring (the pure colour of its axis) a little. */
    const turn = async (i: number, colour: [number, number, number]) => {
      await steps(app).nth(i).focus();
      const box = (await v.boundingBox())!;
      await app.mouse.move(box.x + 8, box.y + box.height - 8);
      await settle(app);
      const png = await v.screenshot();
      const p = await app.evaluate(
        async ({ b64, colour }) => {
          const bmp = await createImageBitmap(await (await fetch(`data:image/png;base64,${b64}`)).blob());
          const g = new OffscreenCanvas(bmp.width, bmp.height).getContext('2d')!;
          g.drawImage(bmp, 0, 0);
          const d = g.getImageData(0, 0, bmp.width, bmp.height).data;
          let best: [number, number] | null = null;
          for (let k = 0; k < d.length; k += 4) {
            if ([0, 1, 2].some((c) => Math.abs(d[k + c]! - colour[c]!) > 30)) continue;
            const x = (k / 4) % bmp.width,
              y = Math.floor(k / 4 / bmp.width);
            if (!best || x < best[0]) best = [x, y];
          }
          return best;
        },
        { b64: png.toString('base64'), colour },
      );
      expect(p, `S${i + 1}'s ring is drawn`).not.toBeNull();
      const at = { x: box.x + p![0] + 2, y: box.y + p![1] };
      await app.mouse.move(at.x, at.y);
      await app.mouse.down();
      for (let k = 1; k <= 5; k++) await app.mouse.move(at.x + 2 * k, at.y - 6 * k);
      await app.mouse.up();
      await settle(app);
      const s = (await state(app)).modeling.steps[i] as { deg: number };
      const moved = await world();
      return { deg: s.deg, move: moved.map((m, j) => m - start[j]!) };
    };
    const undo = async () => {
      await app.locator('body').click({ position: { x: 5, y: 5 } });
      await app.keyboard.press('Control+z');
      await settle(app);
      expect(await world()).toEqual(start);
    };
    const cos = (a: number[], b: number[]) =>
      a.reduce((s, x, i) => s + x * b[i]!, 0) / (Math.hypot(...a) * Math.hypot(...b));
    const rx = await turn(1, [255, 0, 0]);
    await undo();
    const rz = await turn(3, [0, 0, 255]);
    await undo();
    const ry = await turn(2, [0, 255, 0]);
    await undo();
    for (const r of [rx, ry, rz]) expect(Math.hypot(...r.move), 'the probe moved').toBeGreaterThan(0.01);
    // Rx's and Rz's turns are about one line: the probe moves along the same direction (or its opposite).
    expect(Math.abs(cos(rx.move, rz.move)), 'Rx and Rz move the probe the same way').toBeGreaterThan(0.999);
    expect(Math.abs(cos(rx.move, ry.move)), 'Ry moves it another way').toBeLessThan(0.9);
    // And exactly: θ of Rz turned by the angle Rx was turned by puts the probe where Rx's turn put it (gl-matrix).
    const turned = (await state(app)).modeling.steps.map((s, j) =>
      j === 3 && s.kind === 'rotate' ? { ...s, deg: s.deg + (rx.deg - 20) } : s,
    );
    const byZ = referenceTrace({ ...(await state(app)), modeling: { steps: turned } }, V7).world;
    const byX = start.map((x, j) => x + rx.move[j]!);
    for (let j = 0; j < 3; j++) expect(Math.abs(byZ[j]! - byX[j]!)).toBeLessThan(5e-4);

    // The way out: the three rotations as one turn about an axis, the same M; its axis can be tilted any way.
    await app.getByRole('button', { name: /Make the three rotations one/ }).click();
    await expect(steps(app)).toHaveCount(2);
    await expect(steps(app).nth(1)).toHaveAttribute('aria-label', /S₂: rotate by [\d.]+° about \(/);
    const same = await world();
    for (let j = 0; j < 3; j++) expect(Math.abs(same[j]! - start[j]!)).toBeLessThan(5e-4);
  });
});

test('practice, where after a step: the answer by gl-matrix is right, the steps in written order are named, a hint takes the point one step, Show me plays the steps', async ({
  app,
}) => {
  await open(app, '/#practice=set:after-step:2:2:42');
  const card = app.locator('.practice');
  await expect(card).toBeVisible();
  const prompt = (await app.locator('.practice-prompt').textContent())!;
  expect(prompt).toMatch(
    /^M_object→world = .* in the order code calls them\. Where is .*, p = \(.*\), after .*, the last two steps\? Its coordinates \(x, y, z\), each to ±0\.01\.$/,
  );
  const s = await state(app);
  const list = s.modeling.steps;
  expect(list).toHaveLength(3);
  const p = /p = \(([^)]*)\)/
    .exec(prompt)![1]!
    .split(', ')
    .map((v) => Number(v.replace('−', '-')));
  const by = (steps: readonly StepLike[]) => pointThroughSteps(steps, p);
  const right = by(list.slice(1));
  const reversed = by([...list.slice(1)].reverse());
  const inputs = card.locator('.practice-number input');
  await expect(inputs).toHaveCount(3);
  const typeAll = async (values: number[]) => {
    for (const [i, v] of values.entries()) await inputs.nth(i).fill(String(Number(v.toFixed(4))));
    await inputs.last().press('Enter');
  };
  // The other cards are hidden, and the world view draws no ghost.
  await expect(app.locator('.stage[data-stage="modeling"]')).toBeHidden();
  await expect(app.locator('.label.step-ghost:visible')).toHaveCount(0);
  // A hint: the last step first, written out.
  await app.getByRole('button', { name: 'Hint' }).click();
  await expect(app.locator('.practice-hints > li').first()).toContainText('Modeling: S₃ ·');
  if (reversed.some((v, i) => Math.abs(v - right[i]!) > 0.05)) {
    await typeAll(reversed);
    await expect(app.locator('.practice-verdict')).toContainText('applied in the order they are written');
    for (const x of right)
      if (Math.abs(x) >= 2)
        await expect(app.locator('.practice-verdict')).not.toContainText(String(Number(x.toFixed(2))));
  }
  await typeAll(right);
  await expect(app.locator('.practice-verdict')).toHaveText(/^Right/);
  // The next one: Show me lights the world view and plays the steps to the answer.
  await app.getByRole('button', { name: 'Next' }).click();
  await app.getByRole('button', { name: 'Show me' }).click();
  await expect(app.locator('.practice-verdict')).toContainText('See the lit world view');
  await expect(view(app, 'world')).toHaveClass(/answer-here/);
  // The model after S₂·S₃ is the strong copy, named by its product; no faint ghost lies under it.
  await expect(app.locator('.label.step-ghost:visible', { hasText: 'now' })).toHaveText(['S₂·S₃ (now)']);
  expect((await app.evaluate(() => window.pipeline.getSession().steps)).at).toBe(2);
});

/** A product as the page writes it, "T(1, 0, 0) · R_z(90°) · S(2, 1, 1)", read back as steps (the test's own reading). */
function stepsOfText(text: string): StepLike[] {
  const num = (v: string) => Number(v.trim().replace('−', '-'));
  return text.split(' · ').map((f) => {
    const t = /^T\((.*)\)$/.exec(f);
    if (t) return { kind: 'translate', by: t[1]!.split(',').map(num) };
    const s = /^S\((.*)\)$/.exec(f);
    if (s) return { kind: 'scale', by: s[1]!.split(',').map(num) };
    const r = /^R_([xyz])\((.*)°\)$/.exec(f);
    if (r) return { kind: 'rotate', axis: r[1] as 'x', deg: num(r[2]!) };
    throw new Error(`not a step: ${f}`);
  });
}

test('practice, which order: the option gl-matrix finds for the picture is right; another order is told the reading, not the answer', async ({
  app,
}) => {
  await open(app, '/#practice=order:3:2');
  const card = app.locator('.practice');
  await expect(card.locator('.practice-prompt')).toContainText('Which order made the picture?');
  const m = glMatrixProduct((await state(app)).modeling.steps);
  const options = card.locator('.practice-option');
  const texts = (await options.allTextContents()).map((t) => t.replace(/^\s*order [A-D]: /, '').trim());
  expect(texts.length).toBeGreaterThanOrEqual(2);
  const same = texts.map((t) => glMatrixProduct(stepsOfText(t)).every((v, i) => Math.abs(v - m[i]!) < 1e-6));
  expect(same.filter(Boolean)).toHaveLength(1);
  const right = same.indexOf(true);
  const wrong = same.indexOf(false);
  await options.nth(wrong).locator('input').check();
  await card.getByRole('button', { name: 'Check' }).click();
  await expect(app.locator('.practice-verdict')).toHaveText(
    /^That order places the model elsewhere: read right to left/,
  );
  for (const t of texts) await expect(app.locator('.practice-verdict')).not.toContainText(t);
  await options.nth(right).locator('input').check();
  await card.getByRole('button', { name: 'Check' }).click();
  await expect(app.locator('.practice-verdict')).toHaveText(/^Right/);
});

test('the steps go everywhere M goes: the kept scene, an embed, and the vertex shader’s modelMatrix', async ({
  app,
}) => {
  // The kept scene: opened again without a link, the steps are back.
  // (A scene is kept once it is edited: here a move, S₁ down.)
  await open(app, '/?model=cube&probe=7&steps=rz90;t2,0,0;!s3');
  await steps(app).first().focus();
  await app.keyboard.press('Alt+ArrowDown');
  const kept = (await state(app)).modeling.steps;
  expect(kept.map((s) => s.kind)).toEqual(['translate', 'rotate', 'scale']);
  await expect.poll(() => app.evaluate(() => localStorage.length)).toBeGreaterThan(0);
  await open(app, '/');
  expect((await state(app)).modeling.steps).toEqual(kept);
  // T(2, 0, 0) · Rz(90°): (1, 1, 1) turns to (−1, 1, 1), then moves to (1, 1, 1).
  await expectProbeWorld(app, V7, [1, 1, 1]);

  // An embed with steps=: the same M, by gl-matrix.
  await open(app, '/?embed=1&views=world,clip&panels=probe&model=cube&probe=7&steps=t0,1,0;ry90');
  expect((await state(app)).modeling.steps).toEqual([
    { kind: 'translate', by: [0, 1, 0] },
    { kind: 'rotate', axis: 'y', deg: 90 },
  ]);
  // T(0, 1, 0) · Ry(90°): (1, 1, 1) turns (z towards x) to (1, 1, −1), then moves up to (1, 2, −1).
  await expectProbeWorld(app, V7, [1, 2, -1]);

  // A vertex shader that uses modelMatrix gets M's product: its gl_Position is P · V · M · p by the reference.
  await open(app, '/?model=cube&probe=7&steps=rz90;t2,0,0;s1,2,1');
  const shader =
    '#version 300 es\nin vec3 position;\nuniform mat4 modelMatrix, viewMatrix, projectionMatrix;\nvoid main() {\n  vec4 world = modelMatrix * vec4(position, 1.0);\n  gl_Position = projectionMatrix * (viewMatrix * world);\n}\n';
  expect(await app.evaluate((s) => window.pipeline.shader.set(s), shader)).toEqual({ ok: true });
  await settle(app);
  const clip = (await app.evaluate(() => window.pipeline.probe())).clip;
  const ref = referenceTrace(await state(app), V7).clip;
  for (let i = 0; i < 4; i++)
    expect(Math.abs(clip[i]! - ref[i]!), `clip ${'xyzw'[i]}`).toBeLessThan(1e-4 * (1 + Math.abs(ref[i]!)));
});

test.describe('on a phone', () => {
  test.use({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });

  for (const theme of ['light', 'dark', 'projector'])
    test(`axe finds nothing in the steps card, every kind of step and the player open (${theme})`, async ({ app }) => {
      await open(app, `/?theme=${theme}&model=cube&steps=t1,0,0;rx30;ra1,1,0,45;!s2;m1,0.5,0,0,0,1,0,0,0,0,1,0`);
      const panel = app.locator('button.panel-toggle[aria-expanded="false"]');
      if (await panel.isVisible()) await panel.click();
      await app.locator('#steps-shown').check();
      await steps(app).nth(2).focus();
      await settle(app);
      const r = await new AxeBuilder({ page: app }).analyze();
      expect(r.violations.map((v) => `${v.id}: ${v.nodes.slice(0, 3).map((n) => n.target.join(' '))}`)).toEqual([]);
      // The card's controls lie inside the window's width.
      const widths = await app
        .locator('.modeling-steps button, .modeling-steps input, .modeling-steps select')
        .evaluateAll((els) =>
          els.filter((e) => (e as HTMLElement).offsetParent).map((e) => e.getBoundingClientRect().right),
        );
      expect(Math.max(...widths)).toBeLessThanOrEqual(390);
    });
});
