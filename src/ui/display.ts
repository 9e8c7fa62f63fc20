/**
 * The page follows the display state: the theme and embed mode on <html>,
 * the panels shown or hidden, the views shown in their order and laid out in
 * the grid that fits them (src/state/display.ts `gridFor`). A presenter's
 * "one view full size" (`focus`) overrides the views for a moment.
 */
import { effect, signal, type Signal } from '@preact/signals-core';
import type { Space } from '../core/spaces';
import { THEMES, gridFor, type Display, type Panel } from '../state/display';
import { h } from './dom';

export interface DisplayParts {
  grid: HTMLElement;
  views: Record<Space, HTMLElement>;
  /** Each panel's elements (the controls inside the views are several). */
  panels: Record<Panel, readonly HTMLElement[]>;
  /** The column that holds the probe, the worked arithmetic and the depth plot: hidden when all three are. */
  side: HTMLElement;
}

/** Returns `addPanels`, for panels that arrive later (src/ui/panel/panels.ts), and `stop`. */
export function applyDisplay(display: Signal<Display>, focus: Signal<Space | null>, parts: DisplayParts): { addPanels(more: Partial<DisplayParts['panels']>): void; stop(): void } {
  const panels = signal(parts.panels);
  const size = signal({ w: parts.grid.clientWidth, h: parts.grid.clientHeight });
  const observer = new ResizeObserver(() => {
    const w = parts.grid.clientWidth, hh = parts.grid.clientHeight;
    if (w !== size.peek().w || hh !== size.peek().h) size.value = { w, h: hh };
  });
  observer.observe(parts.grid);
  const root = document.documentElement;
  const stop = effect(() => {
    const d = display.value;
    root.dataset.theme = d.theme;
    root.classList.toggle('embed', d.embed);
    for (const [panel, els] of Object.entries(panels.value) as [Panel, readonly HTMLElement[]][]) for (const el of els) el.hidden = !d.panels.includes(panel);
    parts.side.hidden = !['probe', 'worked', 'depth'].some((p) => d.panels.includes(p as Panel));
    // A class, not .layout:has(> .side[hidden]): :has() made the page restyle the layout on every change inside it.
    parts.side.parentElement?.classList.toggle('no-side', parts.side.hidden);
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
    const { w, h: hh } = size.value;
    const g = gridFor(shown.length, w || 1, hh || 1, f ? 'auto' : d.layout);
    parts.grid.style.gridTemplateColumns = `repeat(${g.columns}, minmax(0, 1fr))`;
    parts.grid.style.gridTemplateRows = `repeat(${g.rows}, minmax(0, 1fr))`;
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

/** The theme chooser of the toolbar. */
export function themePicker(display: Signal<Display>): HTMLElement {
  const select = h('select', { id: 'theme-select' }, ...THEMES.map((t) => h('option', { value: t }, t === 'projector' ? 'projector (high contrast)' : t)));
  select.addEventListener('change', () => (display.value = { ...display.peek(), theme: select.value as Display['theme'] }));
  effect(() => {
    select.value = display.value.theme;
  });
  return h('label', { class: 'theme-picker' }, 'Theme ', select);
}
