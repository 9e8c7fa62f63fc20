/**
 * The page follows the display state: the theme and embed mode on <html>,
 * the panels shown or hidden, the views shown in their order and laid out in
 * the grid that fits them (src/state/display.ts `gridFor`; one column on a
 * phone, where the page scrolls), and the panel shown on one stage. A
 * presenter's "one view full size" (`focus`) overrides the views for a moment.
 */
import { effect, signal, type Signal } from '@preact/signals-core';
import type { Space } from '../core/pipeline/spaces';
import { gridFor, SIDE_PANELS, type Display, type Panel } from '../state/display';

/** Below this width the views stack in one column and the page scrolls, and the bar has its More menu (a phone). */
export const PHONE = '(max-width: 600px)';

export interface DisplayParts {
  grid: HTMLElement;
  views: Record<Space, HTMLElement>;
  /** Each panel's elements (the controls under the views are several). */
  panels: Record<Panel, readonly HTMLElement[]>;
  /**
   * The element whose grid holds the views and the panel (the probe, the stages, the arithmetic, the depth plot,
   * practice, the live class): `no-panel` when none is shown.
   */
  layout: HTMLElement;
}

/** Returns `addPanels`, for panels that arrive later (src/ui/panel/panels.ts), and `stop`. */
export function applyDisplay(
  display: Signal<Display>,
  focus: Signal<Space | null>,
  parts: DisplayParts,
): { addPanels(more: Partial<DisplayParts['panels']>): void; stop(): void } {
  const panels = signal(parts.panels);
  const size = signal({ w: parts.grid.clientWidth, h: parts.grid.clientHeight });
  const phone = matchMedia(PHONE);
  const narrow = signal(phone.matches);
  phone.addEventListener('change', () => (narrow.value = phone.matches));
  const observer = new ResizeObserver(() => {
    const w = parts.grid.clientWidth,
      hh = parts.grid.clientHeight;
    if (w !== size.peek().w || hh !== size.peek().h) size.value = { w, h: hh };
  });
  observer.observe(parts.grid);
  const root = document.documentElement;
  const stop = effect(() => {
    const d = display.value;
    root.dataset.theme = d.theme;
    root.classList.toggle('embed', d.embed);
    // (An attribute of its own, not `hidden`: a card such as practice's hides and shows itself too.)
    for (const [panel, els] of Object.entries(panels.value) as [Panel, readonly HTMLElement[]][])
      for (const el of els) el.toggleAttribute('data-not-asked', !d.panels.includes(panel));
    // A class, not .layout:has(> .panel[hidden]): :has() made the page restyle the layout on every change inside it.
    parts.layout.classList.toggle('no-panel', !SIDE_PANELS.some((p) => d.panels.includes(p)));
  });
  const stopViews = effect(() => {
    const d = display.value;
    const f = focus.value;
    const shown = f ? [f] : d.views;
    for (const [space, el] of Object.entries(parts.views) as [Space, HTMLElement][]) {
      const i = shown.indexOf(space);
      el.hidden = i < 0;
      el.style.order = String(i < 0 ? 99 : i);
    }
    if (narrow.value && !d.embed) {
      // A phone: one view under another, each as tall as three quarters of its width; the page scrolls.
      parts.grid.style.gridTemplateColumns = 'minmax(0, 1fr)';
      parts.grid.style.gridTemplateRows = `repeat(${shown.length}, 75vw)`;
    } else {
      const { w, h: hh } = size.value;
      const g = gridFor(shown.length, w || 1, hh || 1, f ? 'auto' : d.layout);
      parts.grid.style.gridTemplateColumns = `repeat(${g.columns}, minmax(0, 1fr))`;
      parts.grid.style.gridTemplateRows = `repeat(${g.rows}, minmax(0, 1fr))`;
    }
    parts.grid.dataset.focus = f ?? '';
  });
  return {
    addPanels: (more) => (panels.value = { ...panels.peek(), ...more }),
    stop() {
      stop();
      stopViews();
      observer.disconnect();
    },
  };
}
