/**
 * What is shown, as opposed to the scene: embed mode, which views in which
 * layout, which panels, and the theme. It lives in the link next to the
 * document (`?embed=1&views=clip,ndc&theme=projector`, see docs/url.md) but
 * is never undone and never kept in storage. Pure data; the DOM follows it
 * in src/ui/display.ts.
 */
import { SPACES, type Space, type Stage } from '../core/pipeline/spaces';
import type { Problem } from '../core/pipeline/validate';

/**
 * Panels that can be shown or hidden. `controls` are the controls drawn inside the views (the morph, the clipping
 * note, the floor, the gizmo buttons); `practice` the practice card and its launcher; `class` the live class's card.
 */
export const PANELS = [
  'toolbar',
  'probe',
  'worked',
  'depth',
  'strip',
  'controls',
  'practice',
  'class',
  'shader',
] as const;
export type Panel = (typeof PANELS)[number];
/** The panels that live in the panel beside the views: with none of them shown, there is no panel. */
export const SIDE_PANELS: readonly Panel[] = ['probe', 'worked', 'depth', 'strip', 'practice', 'class', 'shader'];
export const THEMES = ['light', 'dark', 'projector'] as const;
export type Theme = (typeof THEMES)[number];
/**
 * Matrices on screen: as written in math (row i as row i), or as stored in memory (column-major: each line one
 * column, as gl-matrix, three.js and GLSL store them).
 */
export const ORDERS = ['math', 'memory'] as const;
export type MatrixOrder = (typeof ORDERS)[number];
/** `auto` picks the grid that makes the views largest for the space they have. */
export const LAYOUTS = ['auto', 'row', 'column', 'grid'] as const;
export type Layout = (typeof LAYOUTS)[number];

export interface Display {
  /** No page chrome: only the views and the panels asked for (for an iframe in a slide). */
  embed: boolean;
  /** The views shown, in this order. */
  views: Space[];
  layout: Layout;
  panels: Panel[];
  theme: Theme;
  order: MatrixOrder;
  /** The one stage the panel shows (null: all five). */
  stage: Stage | null;
}

/** The link parameters that belong to the display, not to the document. */
export const DISPLAY_KEYS = ['embed', 'views', 'layout', 'panels', 'theme', 'order', 'stage'] as const;

/** All six views; in embed mode only the in-view controls, otherwise every panel. */
export function defaultDisplay(embed = false): Display {
  return {
    embed,
    views: [...SPACES],
    layout: 'auto',
    panels: embed ? ['controls'] : [...PANELS],
    theme: 'light',
    order: 'math',
    stage: null,
  };
}

/**
 * The display a link asks for. A link that names none of the display's
 * parameters shows the defaults at once; one that does waits for the chunk
 * that reads them (displayPatch.ts, with its schema).
 */
export async function displayOfLink(search: string): Promise<{ display: Display; problems: Problem[] }> {
  const q = new URLSearchParams(search);
  if (!DISPLAY_KEYS.some((k) => q.has(k))) return { display: defaultDisplay(), problems: [] };
  return (await import('./displayPatch')).decodeDisplay(search);
}

/** The display's parameters for a link: only what differs from the defaults of its mode. */
export function encodeDisplay(d: Display): [string, string][] {
  const def = defaultDisplay(d.embed);
  const out: [string, string][] = [];
  if (d.embed) out.push(['embed', '1']);
  if (d.views.join() !== def.views.join()) out.push(['views', d.views.join(',')]);
  if (d.layout !== def.layout) out.push(['layout', d.layout]);
  if (d.panels.join() !== def.panels.join()) out.push(['panels', d.panels.join(',')]);
  if (d.theme !== def.theme) out.push(['theme', d.theme]);
  if (d.order !== def.order) out.push(['order', d.order]);
  if (d.stage !== def.stage) out.push(['stage', d.stage ?? 'all']);
  return out;
}

/**
 * Columns and rows for n views in a w × h box. `row` and `column` put them in
 * one line; `grid` is the squarest grid; `auto` the grid whose cells come
 * closest to a 4 : 3 view of the largest area.
 */
export function gridFor(n: number, w: number, h: number, layout: Layout): { columns: number; rows: number } {
  const count = Math.max(1, n);
  if (layout === 'row') return { columns: count, rows: 1 };
  if (layout === 'column') return { columns: 1, rows: count };
  if (layout === 'grid') {
    const columns = Math.ceil(Math.sqrt(count));
    return { columns, rows: Math.ceil(count / columns) };
  }
  let best = { columns: count, rows: 1 },
    bestArea = -1;
  for (let columns = 1; columns <= count; columns++) {
    const rows = Math.ceil(count / columns);
    const cw = w / columns,
      ch = h / rows;
    // The largest 4 : 3 rectangle that fits in a cell.
    const fit = Math.min(cw, (ch * 4) / 3);
    const area = fit * fit * 0.75;
    if (area > bestArea * 1.0001) {
      best = { columns, rows };
      bestArea = area;
    }
  }
  return best;
}
