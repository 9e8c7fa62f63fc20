/**
 * Where a view's labels go, so that no two overlap: pure geometry, in CSS
 * pixels of the view's drawing (x right, y down).
 *
 * Each label has an anchor (the projected 3D point it names), a size, and a
 * preferred place given as the fraction of its box left of and above the
 * anchor (three.js's CSS2DObject.center: (0.5, 0.5) centres it on the point).
 * Labels are placed in order of priority. Each takes the first of its
 * candidate places — the preferred one, then the eight places around the
 * anchor, then the same a step further out — whose box lies inside the
 * bounds and clears every box placed before it and every obstacle, with a
 * gap. A label that finds no such place is hidden: the lesser one gives way.
 * A fixed label (a marker) keeps its preferred place and is never hidden; a
 * label that stays (a tick's number) has only its preferred place, and keeps
 * a wider gap from the other numbers (TICK_GAP). A label that keeps clear of
 * lines (a plane's name beside the volume's edges) takes the first of those
 * places that no line of the view crosses either, and only where there is
 * none, the first that clears the labels.
 */

export interface Box {
  left: number;
  top: number;
  right: number;
  bottom: number;
}

export interface LabelItem {
  /** The anchor, CSS px of the drawing. */
  x: number;
  y: number;
  width: number;
  height: number;
  /** The fraction of the box left of and above the anchor at its preferred place. */
  cx: number;
  cy: number;
  /** Higher goes first and wins. */
  priority: number;
  /** Stays where it is, always shown; the others keep clear of it. */
  fixed?: boolean;
  /** Only at its preferred place, or hidden (a tick's number means nothing away from its tick). */
  stay?: boolean;
  /** Not across a line of the view where a place clear of them is free (see `crosses`). */
  clearOfLines?: boolean;
}

/** A line drawn in the view, from (x1, y1) to (x2, y2), CSS px of the drawing. */
export interface Segment {
  x1: number;
  y1: number;
  x2: number;
  y2: number;
}

export interface Placement {
  visible: boolean;
  /** The box's top-left corner, CSS px of the drawing. */
  left: number;
  top: number;
}

/** Space kept between two labels, and between a label and the bounds, in CSS px. */
export const LABEL_GAP = 2;
/**
 * Space kept between two labels that stay (ticks' numbers), as a fraction of
 * the later one's height: "200 400 600" 2 px apart reads as one number from
 * the back of a lecture hall, so where the numbers crowd every other one
 * gives way ("200 · 600", its tick still drawn).
 */
export const TICK_GAP = 0.5;

export function overlaps(a: Box, b: Box, gap = 0): boolean {
  return a.left < b.right + gap && b.left < a.right + gap && a.top < b.bottom + gap && b.top < a.bottom + gap;
}

/**
 * Whether the segment passes through the box (or lies in it): the segment P(t) = P₁ + t·(P₂ − P₁), 0 ≤ t ≤ 1, cut
 * to each of the box's four half-planes in turn (Liang–Barsky); it crosses when some t is left.
 */
export function crosses(s: Segment, b: Box): boolean {
  const dx = s.x2 - s.x1,
    dy = s.y2 - s.y1;
  // Each side as p·t ≤ q: left (−dx·t ≤ x₁ − left), right, top, bottom.
  const sides: [number, number][] = [
    [-dx, s.x1 - b.left],
    [dx, b.right - s.x1],
    [-dy, s.y1 - b.top],
    [dy, b.bottom - s.y1],
  ];
  let t0 = 0,
    t1 = 1;
  for (const [p, q] of sides) {
    if (p === 0) {
      if (q < 0) return false; // parallel to this side, and outside it
      continue;
    }
    const t = q / p;
    if (p < 0) t0 = Math.max(t0, t);
    else t1 = Math.min(t1, t);
    if (t0 > t1) return false;
  }
  return true;
}

/** Candidate top-left corners for a label: its preferred place, then around the anchor, nearest first. */
function candidates(it: LabelItem): [number, number][] {
  const { x, y, width: w, height: h } = it;
  const out: [number, number][] = [[x - it.cx * w, y - it.cy * h]];
  const g = 4;
  for (const k of [0, 1, 2]) {
    const dx = g + k * (h + g),
      dy = g + k * (h + g);
    out.push(
      [x + dx, y - h / 2], // right
      [x - w - dx, y - h / 2], // left
      [x - w / 2, y - h - dy], // above
      [x - w / 2, y + dy], // below
      [x + dx, y - h - dy], // above right
      [x - w - dx, y - h - dy], // above left
      [x + dx, y + dy], // below right
      [x - w - dx, y + dy], // below left
    );
  }
  return out;
}

/**
 * Place the labels (see the module's comment). `bounds` is the drawing's
 * box; an anchor more than `slack` px outside it hides its label; `lines`
 * are the view's lines that labels keeping clear of lines avoid. Returns
 * one placement per item, in the items' order.
 */
export function layoutLabels(
  items: readonly LabelItem[],
  obstacles: readonly Box[],
  bounds: Box,
  slack = 8,
  lines: readonly Segment[] = [],
): Placement[] {
  const out: Placement[] = items.map(() => ({ visible: false, left: 0, top: 0 }));
  const placed: Box[] = [...obstacles];
  const stayed: Box[] = [];
  const order = items
    .map((_, i) => i)
    .sort(
      (a, b) =>
        Number(!!items[b]!.fixed) - Number(!!items[a]!.fixed) || items[b]!.priority - items[a]!.priority || a - b,
    );
  const inner: Box = {
    left: bounds.left + LABEL_GAP,
    top: bounds.top + LABEL_GAP,
    right: bounds.right - LABEL_GAP,
    bottom: bounds.bottom - LABEL_GAP,
  };
  for (const i of order) {
    const it = items[i]!;
    if (!(Number.isFinite(it.x) && Number.isFinite(it.y))) continue;
    if (
      it.x < bounds.left - slack ||
      it.x > bounds.right + slack ||
      it.y < bounds.top - slack ||
      it.y > bounds.bottom + slack
    )
      continue;
    if (it.fixed) {
      const left = it.x - it.cx * it.width,
        top = it.y - it.cy * it.height;
      out[i] = { visible: true, left, top };
      placed.push({ left, top, right: left + it.width, bottom: top + it.height });
      continue;
    }
    if (it.width > inner.right - inner.left || it.height > inner.bottom - inner.top) continue;
    const places = it.stay ? candidates(it).slice(0, 1) : candidates(it);
    /** The first place, pushed inside the bounds (a label near the edge stays readable), that `ok` takes. */
    const first = (ok: (box: Box) => boolean): Box | undefined => {
      for (const [l, t] of places) {
        const left = Math.min(Math.max(l, inner.left), inner.right - it.width);
        const top = Math.min(Math.max(t, inner.top), inner.bottom - it.height);
        const box = { left, top, right: left + it.width, bottom: top + it.height };
        if (ok(box)) return box;
      }
      return undefined;
    };
    const free = (box: Box) =>
      !placed.some((p) => overlaps(box, p, LABEL_GAP)) &&
      !(it.stay && stayed.some((p) => overlaps(box, p, TICK_GAP * it.height)));
    const clear = (box: Box) => {
      const around = {
        left: box.left - LABEL_GAP,
        top: box.top - LABEL_GAP,
        right: box.right + LABEL_GAP,
        bottom: box.bottom + LABEL_GAP,
      };
      return !lines.some((s) => crosses(s, around));
    };
    const box = (it.clearOfLines && lines.length > 0 ? first((b) => free(b) && clear(b)) : undefined) ?? first(free);
    if (!box) continue;
    out[i] = { visible: true, left: box.left, top: box.top };
    placed.push(box);
    if (it.stay) stayed.push(box);
  }
  return out;
}
