/**
 * A PNG of some of the views as they are on screen: the WebGL pixels of
 * their rectangles (with the labels, once they are drawn there: see
 * labelSprites.ts), and the titles (and the labels, until then: they are the
 * page's elements) painted over them in their own fonts and colours.
 */
import { paintLabel } from './labelSprites';
import { palette } from './theme';

export { LabelSprites } from './labelSprites';

/** Draw a frame now, then copy the views' rectangles (in canvas pixels) into a new 2D canvas (the labels still on the page, if any, painted as they look). */
export function snapshotViews(glCanvas: HTMLCanvasElement, frameNow: () => void, views: readonly HTMLElement[]): HTMLCanvasElement {
  const shown = views.filter((v) => v.getBoundingClientRect().width >= 2);
  if (shown.length === 0) throw new Error('no view is shown');
  // The drawing buffer is only valid right after drawing, in the same task.
  frameNow();
  const cr = glCanvas.getBoundingClientRect();
  const scale = glCanvas.width / Math.max(1, cr.width);
  const rects = shown.map((v) => v.getBoundingClientRect());
  const left = Math.min(...rects.map((r) => r.left)), top = Math.min(...rects.map((r) => r.top));
  const right = Math.max(...rects.map((r) => r.right)), bottom = Math.max(...rects.map((r) => r.bottom));
  const out = document.createElement('canvas');
  out.width = Math.round((right - left) * scale);
  out.height = Math.round((bottom - top) * scale);
  const g = out.getContext('2d');
  if (!g) throw new Error('this browser cannot draw a picture');
  g.fillStyle = palette.background;
  g.fillRect(0, 0, out.width, out.height);
  shown.forEach((v, i) => {
    const r = rects[i]!;
    const sx = (r.left - cr.left) * scale, sy = (r.top - cr.top) * scale;
    g.drawImage(glCanvas, sx, sy, r.width * scale, r.height * scale, (r.left - left) * scale, (r.top - top) * scale, r.width * scale, r.height * scale);
  });
  g.scale(scale, scale);
  g.translate(-left, -top);
  for (const v of shown) paintText(g, v);
  return out;
}

/** The view's title and labels, where the page shows them. */
function paintText(g: CanvasRenderingContext2D, view: HTMLElement): void {
  const box = view.getBoundingClientRect();
  g.save();
  g.beginPath();
  g.rect(box.left, box.top, box.width, box.height);
  g.clip();
  g.textBaseline = 'middle';
  for (const el of view.querySelectorAll<HTMLElement>('.view-labels:not(.in-canvas) .label, .view-title')) {
    const r = el.getBoundingClientRect();
    const cs = getComputedStyle(el);
    if (r.width < 1 || cs.display === 'none' || cs.visibility === 'hidden') continue;
    if (!el.classList.contains('view-title')) {
      g.save();
      g.translate(r.left, r.top);
      paintLabel(g, el, r.width, r.height, g.getTransform().a);
      g.restore();
      continue;
    }
    const text = el.textContent?.trim() ?? '';
    if (!text) continue;
    g.font = `${cs.fontWeight} ${cs.fontSize} ${cs.fontFamily}`;
    // A title reads from the left, as on the page; a halo in the background colour keeps it readable over lines.
    const x = r.left + parseFloat(cs.paddingLeft), y = r.top + r.height / 2;
    g.lineWidth = 3;
    g.strokeStyle = palette.background;
    g.strokeText(text, x, y);
    g.fillStyle = cs.color;
    g.fillText(text, x, y);
  }
  g.restore();
}

/** Download a picture as a PNG file named `fileName`. */
export function savePng(canvas: HTMLCanvasElement, fileName: string): Promise<void> {
  return new Promise((resolve, reject) =>
    canvas.toBlob((blob) => {
      if (!blob) return reject(new Error('the browser made no PNG'));
      const a = document.createElement('a');
      a.href = URL.createObjectURL(blob);
      a.download = fileName;
      a.click();
      setTimeout(() => URL.revokeObjectURL(a.href), 10_000);
      resolve();
    }, 'image/png'),
  );
}
