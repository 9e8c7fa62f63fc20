/**
 * A PNG of some of the views as they are on screen: the WebGL pixels of
 * their rectangles, with the titles and the labels (which are HTML, drawn by
 * CSS2DRenderer) painted over them in their own fonts and colours.
 */
import { palette } from './theme';

/** Draw a frame now, then copy the views' rectangles (in canvas pixels) into a new 2D canvas. */
export function snapshotViews(
  glCanvas: HTMLCanvasElement,
  frameNow: () => void,
  views: readonly HTMLElement[],
): HTMLCanvasElement {
  const shown = views.filter((v) => v.getBoundingClientRect().width >= 2);
  if (shown.length === 0) throw new Error('no view is shown');
  // The drawing buffer is only valid right after drawing, in the same task.
  frameNow();
  const cr = glCanvas.getBoundingClientRect();
  const scale = glCanvas.width / Math.max(1, cr.width);
  const rects = shown.map((v) => v.getBoundingClientRect());
  const left = Math.min(...rects.map((r) => r.left)),
    top = Math.min(...rects.map((r) => r.top));
  const right = Math.max(...rects.map((r) => r.right)),
    bottom = Math.max(...rects.map((r) => r.bottom));
  const out = document.createElement('canvas');
  out.width = Math.round((right - left) * scale);
  out.height = Math.round((bottom - top) * scale);
  const g = out.getContext('2d');
  if (!g) throw new Error('this browser cannot draw a picture');
  g.fillStyle = palette.background;
  g.fillRect(0, 0, out.width, out.height);
  for (const r of rects) {
    const sx = (r.left - cr.left) * scale,
      sy = (r.top - cr.top) * scale;
    g.drawImage(
      glCanvas,
      sx,
      sy,
      r.width * scale,
      r.height * scale,
      (r.left - left) * scale,
      (r.top - top) * scale,
      r.width * scale,
      r.height * scale,
    );
  }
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
  for (const el of view.querySelectorAll<HTMLElement>('.view-labels .label, .view-title')) {
    const r = el.getBoundingClientRect();
    const cs = getComputedStyle(el);
    if (r.width < 1 || cs.display === 'none' || cs.visibility === 'hidden') continue;
    if (el.classList.contains('probe-marker')) {
      g.beginPath();
      g.arc(r.left + r.width / 2, r.top + r.height / 2, r.width / 2 - 1.5, 0, 2 * Math.PI);
      g.lineWidth = 3;
      g.strokeStyle = cs.borderTopColor;
      g.stroke();
      continue;
    }
    const text = el.textContent?.trim() ?? '';
    if (!text) continue;
    g.font = `${cs.fontWeight} ${cs.fontSize} ${cs.fontFamily}`;
    // Titles read from the left, as on the page; labels are centred on their point.
    const title = el.classList.contains('view-title');
    g.textAlign = title ? 'left' : 'center';
    const x = title ? r.left + parseFloat(cs.paddingLeft) : r.left + r.width / 2,
      y = r.top + r.height / 2;
    // A halo in the background colour keeps the text readable over lines, as on the page.
    g.lineWidth = 3;
    g.strokeStyle = palette.background;
    g.strokeText(text, x, y);
    g.fillStyle = cs.color;
    g.fillText(text, x, y);
  }
  g.restore();
}
