/**
 * The colours and line widths of the views. They are the page's own CSS
 * custom properties (src/tokens.css), per theme: `usePalette` reads them into
 * `palette`, which the views read whenever they draw their furniture (the
 * views are then updated, see visualizer.ts).
 * The projector theme is high contrast with wide lines (three.js's
 * LineSegments2, drawn as screen-space quads, since WebGL lines are 1 px).
 */
import { Color } from 'three';
import type { Theme } from '../state/display';

export interface Palette {
  background: string;
  /** The camera's image in the screen view. */
  image: string;
  line: string;
  gridLine: string;
  gridAxis: string;
  /** The line of sight and other faint guides. */
  guide: string;
  /** x, y, z */
  axes: readonly [string, string, string];
  /** The viewport rectangle in the screen view. */
  viewport: string;
  /** The modeling steps' ghosts in the world view. */
  step: string;
  /** Line width in CSS pixels. */
  lineWidth: number;
  /** The size of the dots clipping makes, CSS pixels. */
  dotSize: number;
  /** How much larger than the light theme's the views' text is (room kept for labels grows with it). */
  textScale: number;
}

/** The CSS custom property (src/tokens.css, per theme) each colour and size comes from: one design language for the page and the views. */
const FROM_CSS: Readonly<Record<Exclude<keyof Palette, 'axes'>, string>> = {
  background: '--view-bg',
  image: '--view-image',
  line: '--view-line',
  gridLine: '--view-grid',
  gridAxis: '--view-grid-axis',
  guide: '--view-guide',
  viewport: '--view-viewport',
  step: '--view-step',
  lineWidth: '--view-line-width',
  dotSize: '--view-dot',
  textScale: '--view-text-scale',
};
const AXES_FROM_CSS = ['--x', '--y', '--z'] as const;

/** Device pixels per CSS pixel the views are drawn at (capped at 2: sharper costs more than it shows). */
export const pixelRatio = (): number => Math.min(window.devicePixelRatio || 1, 2);

/** The palette in use (mutated in place by `usePalette`; these values only until the page's style is read). */
export const palette: Palette = {
  background: '#ffffff',
  image: '#eeeeee',
  line: '#000000',
  gridLine: '#cccccc',
  gridAxis: '#888888',
  guide: '#888888',
  axes: ['#cc0000', '#008800', '#0000cc'],
  viewport: '#0000cc',
  step: '#b4540a',
  lineWidth: 1,
  dotSize: 9,
  textScale: 1,
};
/** The views' background, as a three.js colour (mutated in place). */
export const BACKGROUND = new Color(palette.background);
export const IMAGE_BACKGROUND = new Color(palette.image);

let current: Theme | null = null;

/** Read the views' palette for `theme` off the page's style (<html data-theme> is set before the views update); once per theme change. */
export function usePalette(theme: Theme): void {
  if (theme === current) return;
  current = theme;
  const css = getComputedStyle(document.documentElement);
  const read = (name: string) => css.getPropertyValue(name).trim();
  for (const [key, name] of Object.entries(FROM_CSS) as [keyof typeof FROM_CSS, string][]) {
    const v = read(name);
    if (!v) continue;
    if (key === 'lineWidth' || key === 'dotSize' || key === 'textScale')
      palette[key] = Number.parseFloat(v) || palette[key];
    else palette[key] = v;
  }
  const axes = AXES_FROM_CSS.map(read);
  if (axes.every(Boolean)) palette.axes = axes as [string, string, string];
  BACKGROUND.set(palette.background);
  IMAGE_BACKGROUND.set(palette.image);
}
