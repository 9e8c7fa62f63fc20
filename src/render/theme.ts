/**
 * The colours and line widths of the views for each theme. `palette` is the
 * current one, read by the views whenever they draw their furniture;
 * `usePalette` switches it (the views are then updated, see visualizer.ts).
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
  /** Line width in CSS pixels. */
  lineWidth: number;
  /** The size of the dots clipping makes, CSS pixels. */
  dotSize: number;
}

export const PALETTES: Readonly<Record<Theme, Palette>> = {
  light: { background: '#fbfbfd', image: '#e9ebf0', line: '#3b3f4a', gridLine: '#d5d9e2', gridAxis: '#9aa3b5', guide: '#8a8f9c', axes: ['#d62828', '#1f9d3a', '#1f4fd6'], viewport: '#1f4fd6', lineWidth: 1, dotSize: 9 },
  dark: { background: '#15171d', image: '#23262e', line: '#c9cfdb', gridLine: '#2c313c', gridAxis: '#566075', guide: '#7c8496', axes: ['#ff6b6b', '#4cd26b', '#6f9bff'], viewport: '#6f9bff', lineWidth: 1, dotSize: 9 },
  projector: { background: '#ffffff', image: '#e4e6eb', line: '#000000', gridLine: '#b4b9c4', gridAxis: '#4a5060', guide: '#3a3d45', axes: ['#c00000', '#007a1f', '#0033cc'], viewport: '#0033cc', lineWidth: 3, dotSize: 14 },
};

/** Device pixels per CSS pixel the views are drawn at (capped at 2: sharper costs more than it shows). */
export const pixelRatio = (): number => Math.min(window.devicePixelRatio || 1, 2);

/** The palette in use (mutated in place by `usePalette`). */
export const palette: Palette = { ...PALETTES.light };
/** The views' background, as a three.js colour (mutated in place). */
export const BACKGROUND = new Color(palette.background);
export const IMAGE_BACKGROUND = new Color(palette.image);

export function usePalette(theme: Theme): void {
  Object.assign(palette, PALETTES[theme]);
  BACKGROUND.set(palette.background);
  IMAGE_BACKGROUND.set(palette.image);
}
