/**
 * Your own model, as a student brings it: the file picker and drag and drop,
 * with the project's small files of each format (tests/fixtures) and files
 * that are malformed, empty, truncated, oversized or of another type.
 */
import { readFileSync } from 'node:fs';
import type { Page } from '@playwright/test';
import { test, expect, settle, view, shot, SPACES, writeTeapotObj } from './fixtures';
import { drawnWhereItBelongs } from './placement';
import { fittedByHand } from './reference';
import { FACE_COLORS } from '../../src/core/models/models';

const FIX = 'tests/fixtures';
const status = (page: Page) => page.locator('.model-file-status');

for (const name of ['tetrahedron.obj', 'tetrahedron.stl', 'tetrahedron.gltf', 'tetrahedron.glb']) {
  test(`open ${name} with the file picker: it is fitted, said, and shown in all six views`, async ({ app }) => {
    // Read in a worker, so that a large file does not freeze the page.
    const worker = app.waitForEvent('worker', (w) => /modelFile\/worker\.ts|\/worker-[\w-]+\.js$/.test(w.url()));
    await app.locator('#model-file').setInputFiles(`${FIX}/${name}`);
    await worker;
    await expect(status(app)).toContainText(`“${name}”:`);
    // One vertex per corner of the tetrahedron in every format: the OBJ and the glTF as they list them, the STL merged by position.
    await expect(status(app)).toContainText(
      /4 vertices \((numbered as the file’s v lines: vertex 0 is line v 1|as the file lists them|merged by position from the 12 corners listed)\), 4 triangles/,
    );
    await expect(status(app)).toContainText('bounds x 0 … 4, y 0 … 2, z 0 … 1');
    await expect(status(app)).toContainText('scaled by 0.5');
    await expect(status(app)).not.toHaveClass(/problem/);
    expect(await app.evaluate(() => window.pipeline.getState().model)).toBe('file');
    await expect(app.locator('#model-select option:checked')).toHaveText(`Your model: ${name}`);
    // A file cannot travel in a link: the link keeps the default model.
    expect(new URL(app.url()).searchParams.get('model')).toBeNull();
    await settle(app);
    // The fitted tetrahedron: the vertex (4, 0, 0) of the file is at (1, −0.5, −0.25) in object space.
    const objects = await app.evaluate(() => {
      const out: number[][] = [];
      const n = Number(/of (\d+)/.exec(document.querySelector('.probe-nav')!.textContent!)![1]);
      for (let i = 0; i < n; i++) {
        window.pipeline.setState({ probe: i });
        out.push(window.pipeline.probe().object);
      }
      return out;
    });
    expect(
      objects.some((p) => Math.abs(p[0]! - 1) < 1e-6 && Math.abs(p[1]! + 0.5) < 1e-6 && Math.abs(p[2]! + 0.25) < 1e-6),
    ).toBe(true);
    for (const s of SPACES) await shot(view(app, s), `file-${name}-${s}`);
    // Fitted: x 0 … 4, y 0 … 2, z 0 … 1, scaled by 0.5 about its centre. Its faces are coloured by the way they point.
    await drawnWhereItBelongs(
      app,
      name,
      { lo: [-1, -0.5, -0.25], hi: [1, 0.5, 0.25] },
      { flat: Object.values(FACE_COLORS).map((c) => [...c]) },
    );
  });
}

const BAD: [string, RegExp][] = [
  ['broken.obj', /“broken\.obj” is not a readable OBJ file: line 2: a vertex needs three finite coordinates/],
  ['empty.obj', /“empty\.obj” is empty/],
  ['truncated.stl', /“truncated\.stl” is truncated or damaged/],
  ['truncated.glb', /“truncated\.glb” is not a readable glTF file/],
  ['truncated.gltf', /“truncated\.gltf” is not a readable glTF file/],
  ['lines-only.obj', /“lines-only\.obj” has no triangles/],
  [
    'picture.png',
    /“picture\.png” is a \.png file: the visualizer reads OBJ \(\.obj\), glTF \(\.gltf, \.glb\) and STL \(\.stl\)/,
  ],
];

test('a bad file gets a message naming it and what is wrong; the current model stays', async ({ app }) => {
  await app.locator('#model-select').selectOption('cube');
  await settle(app);
  for (const [name, message] of BAD) {
    await app.locator('#model-file').setInputFiles(`${FIX}/${name}`);
    await expect(status(app)).toHaveText(message);
    await expect(status(app)).toContainText('The current model stays.');
    await expect(status(app)).toHaveClass(/problem/);
    expect(await app.evaluate(() => window.pipeline.getState().model)).toBe('cube');
  }
  // The message is right under the button, in sight, and stays until it is dismissed.
  await expect(app.locator('.bar-status')).toBeVisible();
  const button = (await app.getByRole('button', { name: 'Open…' }).boundingBox())!;
  const box = (await app.locator('.bar-status').boundingBox())!;
  expect(box.y).toBeGreaterThanOrEqual(button.y + button.height);
  expect(box.y).toBeLessThan(button.y + button.height + 12);
  await shot(app, 'file-problem');
  await app.getByRole('button', { name: 'Dismiss this message' }).click();
  await expect(app.locator('.bar-status')).toBeHidden();
});

/** Drop a file (bytes from the test, or `size` zero bytes made in the page) on the views, as a person drags one there. */
async function drop(page: Page, name: string, bytes: Buffer | null, size = 0) {
  await page.evaluate(
    ({ name, b64, size }) => {
      const data = b64 ? Uint8Array.from(atob(b64), (c) => c.charCodeAt(0)) : new Uint8Array(size);
      const dt = new DataTransfer();
      dt.items.add(new File([data], name));
      const target = document.querySelector('.views')!;
      for (const type of ['dragenter', 'dragover', 'drop'])
        target.dispatchEvent(new DragEvent(type, { dataTransfer: dt, bubbles: true, cancelable: true }));
    },
    { name, b64: bytes ? bytes.toString('base64') : '', size },
  );
}

test('drop a model file on the views; an oversized one is refused before it is read', async ({ app }) => {
  await drop(app, 'tetrahedron.glb', readFileSync(`${FIX}/tetrahedron.glb`));
  await expect(status(app)).toContainText('“tetrahedron.glb”: 4 vertices (as the file lists them), 4 triangles');
  expect(await app.evaluate(() => window.pipeline.getState().model)).toBe('file');
  await drop(app, 'huge.stl', null, 101 * 1024 * 1024);
  await expect(status(app)).toContainText('“huge.stl” is 105,906,176 bytes (101 MB): files up to 100 MB');
  await expect(status(app)).toContainText('The current model stays.');
  expect(await app.evaluate(() => window.pipeline.getState().model)).toBe('file');
  // Undo goes back to the model before the file.
  await app.evaluate(() => window.pipeline.undo());
  expect(await app.evaluate(() => window.pipeline.getState().model)).toBe('letter-f');
});

test('undo and redo bring back each file read, with its scene', async ({ app }) => {
  await app.locator('#model-file').setInputFiles(`${FIX}/tetrahedron.obj`);
  await expect(app.locator('#model-select option:checked')).toHaveText('Your model: tetrahedron.obj');
  await app.evaluate(() => window.pipeline.setState({ probe: 2 }));
  await app.locator('#model-file').setInputFiles(`${FIX}/tetrahedron.stl`);
  await expect(app.locator('#model-select option:checked')).toHaveText('Your model: tetrahedron.stl');
  await app.getByRole('button', { name: /Undo/ }).click();
  await expect(app.locator('#model-select option:checked')).toHaveText('Your model: tetrahedron.obj');
  expect(await app.evaluate(() => window.pipeline.getState().probe)).toBe(2);
  await app.getByRole('button', { name: /Redo/ }).click();
  await expect(app.locator('#model-select option:checked')).toHaveText('Your model: tetrahedron.stl');
});

test('an OBJ keeps its own vertex numbers: the teapot’s 792 v lines are 792 vertices, and vertex 600 is probed as line v 601', async ({
  app,
}, info) => {
  const path = info.outputPath('teapot.obj');
  const positions = writeTeapotObj(path);
  await app.locator('#model-file').setInputFiles(path);
  await expect(status(app)).toContainText(
    '“teapot.obj”: 792 vertices (numbered as the file’s v lines: vertex 0 is line v 1), 992 triangles',
  );
  const pick = app.locator('#probe-vertex');
  await pick.fill('600');
  await pick.press('Enter');
  await expect(app.locator('.probe-count')).toContainText('of 792 (0–791) · line v 601 of the file');
  const probe = await app.evaluate(() => window.pipeline.probe());
  expect(probe.vertex).toBe(600);
  // It is the file's line v 601, fitted as the page fits a file (by hand).
  fittedByHand(positions, 600).forEach((x, k) => {
    expect(probe.object[k]!).toBeCloseTo(x, 5);
  });
});
