/**
 * What the benchmark installs in both pages (the visualizer and the bare
 * three.js baseline) before their scripts run: the same instruments, so that
 * both are measured alike.
 */

/**
 * Init script. Counts the draws that drew something: each task that issued a
 * draw call counts once, in `__frames` (`__draws` counts the calls). And
 * `__nextPixels()` resolves once the next task that draws has drawn, with the
 * time its pixels were read back (a 1-pixel readPixels waits for the GPU to
 * finish the frame) and a hash of the whole picture then (read after the
 * time is taken), so that a measurement can tell the picture changed.
 * `__inputAt` holds the time stamp of the last key, pointer move or pointer
 * down the page received (the user's input, as the browser stamped it);
 * `__presented` each key's Event Timing duration (to the frame on screen).
 */
export function instrument() {
  const w = window;
  w.__draws = 0;
  w.__frames = 0;
  w.__moves = 0;
  w.__inputAt = 0;
  let inTask = false;
  let waiting = null;
  w.__nextPixels = () =>
    new Promise((resolve, reject) => {
      waiting = resolve;
      setTimeout(() => reject(new Error('bench: nothing was drawn within 10 s of the edit')), 10_000);
    });
  const readBack = (gl) => {
    const bound = gl.getParameter(gl.FRAMEBUFFER_BINDING);
    if (bound) gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    const one = new Uint8Array(4);
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, one);
    const t = performance.now();
    const all = new Uint8Array(gl.drawingBufferWidth * gl.drawingBufferHeight * 4);
    gl.readPixels(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight, gl.RGBA, gl.UNSIGNED_BYTE, all);
    if (bound) gl.bindFramebuffer(gl.FRAMEBUFFER, bound);
    let hash = 0;
    const words = new Uint32Array(all.buffer);
    for (let i = 0; i < words.length; i++) hash = (Math.imul(hash, 31) + words[i]) | 0;
    return { t, hash };
  };
  for (const proto of [WebGL2RenderingContext.prototype, WebGLRenderingContext.prototype]) {
    for (const name of ['drawArrays', 'drawElements', 'drawArraysInstanced', 'drawElementsInstanced']) {
      const orig = proto[name];
      if (!orig) continue;
      proto[name] = function (...a) {
        // (The vertex shader's engine draws into a 1 × 1 canvas of its own, the rasterizer off: no picture, no frame.)
        if (this.canvas.width <= 1 && this.canvas.height <= 1) return orig.apply(this, a);
        w.__draws++;
        if (!inTask) {
          inTask = true;
          w.__frames++;
          setTimeout(() => (inTask = false), 0);
          const resolve = waiting;
          waiting = null;
          // (A microtask runs when the callback that draws has returned: the whole frame is issued.)
          if (resolve) queueMicrotask(() => resolve(readBack(this)));
        }
        return orig.apply(this, a);
      };
    }
  }
  // Event Timing: from a key's time stamp to the presentation of the frame after its handlers, the pixels on
  // the screen and not only in the drawing buffer (reported from 16 ms, in steps of 8 ms).
  w.__presented = [];
  new PerformanceObserver((l) =>
    l.getEntries().forEach((e) => {
      e.name === 'keydown' && w.__presented.push(e.duration);
    }),
  ).observe({ type: 'event', durationThreshold: 16 });
  const stamp = (e) => (w.__inputAt = e.timeStamp);
  addEventListener('keydown', stamp, true);
  addEventListener('pointerdown', stamp, true);
  addEventListener(
    'pointermove',
    (e) => {
      stamp(e);
      return w.__moves++;
    },
    true,
  );
}

/**
 * Start recording long tasks (PerformanceObserver 'longtask'; the browser
 * reports only those of 50 ms or more) and, to say what ran in them, the
 * long animation frames that blocked ('long-animation-frame': the scripts'
 * invokers and times, and how long the rendering took).
 */
export const watchLongTasks = (page) =>
  page.evaluate(() => {
    const t0 = performance.now();
    window.__long = [];
    window.__loaf = [];
    // (The last watch's observers stop: each would report every task again, from its own start.)
    (window.__watching ?? []).forEach((o) => {
      o.disconnect();
    });
    const tasks = new PerformanceObserver((l) =>
      l.getEntries().forEach((e) => {
        window.__long.push({ atMs: Math.round(e.startTime - t0), ms: Math.round(e.duration) });
      }),
    );
    tasks.observe({ type: 'longtask' });
    const frames = new PerformanceObserver((l) =>
      l.getEntries().forEach((e) => {
        if (e.blockingDuration > 0)
          window.__loaf.push({
            atMs: Math.round(e.startTime - t0),
            ms: Math.round(e.duration),
            blockingMs: Math.round(e.blockingDuration),
            renderMs: e.renderStart ? Math.round(e.startTime + e.duration - e.renderStart) : 0,
            scripts: e.scripts.map((x) => `${x.invoker} ${Math.round(x.duration)} ms`),
          });
      }),
    );
    frames.observe({ type: 'long-animation-frame' });
    window.__watching = [tasks, frames];
  });

/** The long tasks and blocking frames recorded since watchLongTasks. */
export const longTasks = (page) => page.evaluate(() => ({ tasks: window.__long, frames: window.__loaf }));

/** The far plane's handle in the view-space view (found by its colour, #1e3a8a), in page coordinates; the view is hovered so that it shows. */
export async function farHandle(page, waitMs) {
  const v = page.locator('.view[data-space="view"] .view-surface');
  const box = await v.boundingBox();
  await page.mouse.move(box.x + 8, box.y + box.height - 8); // the handles show while the view is hovered
  await page.waitForTimeout(waitMs);
  const png = await v.screenshot();
  const at = await page.evaluate(async (b64) => {
    const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
    const bmp = await createImageBitmap(new Blob([bytes], { type: 'image/png' }));
    const g = new OffscreenCanvas(bmp.width, bmp.height).getContext('2d');
    g.drawImage(bmp, 0, 0);
    const d = g.getImageData(0, 0, bmp.width, bmp.height).data;
    let sx = 0,
      sy = 0,
      n = 0;
    for (let i = 0; i < d.length; i += 4)
      if (Math.abs(d[i] - 0x1e) + Math.abs(d[i + 1] - 0x3a) + Math.abs(d[i + 2] - 0x8a) <= 40) {
        sx += (i / 4) % bmp.width;
        sy += Math.floor(i / 4 / bmp.width);
        n++;
      }
    return n > 20 ? { x: sx / n, y: sy / n } : null;
  }, png.toString('base64'));
  if (!at) throw new Error('bench: the far-plane handle is not drawn in the view-space view');
  return { x: box.x + at.x, y: box.y + at.y };
}

/**
 * When the first frame's pixels are drawn: at the page's 'first-frame' mark (its draw calls made), one pixel of the
 * canvas is read back, which waits for the GPU to finish them, and marked 'first-pixels'. Installed in cold loads
 * of their own, so that the wait delays nothing that is measured in the others (the panels ready).
 */
export function markFirstPixels() {
  let gl = null;
  const getContext = HTMLCanvasElement.prototype.getContext;
  HTMLCanvasElement.prototype.getContext = function (...args) {
    const c = getContext.apply(this, args);
    if (args[0] === 'webgl2' && !gl) gl = c;
    return c;
  };
  const mark = performance.mark.bind(performance);
  performance.mark = (name, options) => {
    const m = mark(name, options);
    if (name === 'first-frame' && gl) {
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
      mark('first-pixels');
    }
    return m;
  };
}
