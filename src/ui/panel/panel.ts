/**
 * The panel beside the views (below them on a portrait screen, after them
 * on a phone) that holds the teaching panels: it opens and closes (the bar's
 * Panel button, its own ✕), is resized by dragging or with the arrow keys
 * on its edge, and can show one stage alone (its row of stage buttons, a
 * view's title strip, `stage=` in the link). Open or closed and its size
 * are this browser's (kept in localStorage, never in a link); the stage shown
 * is the display's (src/state/display.ts).
 */
import { effect, signal, type Signal } from '@preact/signals-core';
import { STAGES, STAGE_INFO, type Stage } from '../../core/pipeline/spaces';
import type { Display } from '../../state/display';
import { h, setValue } from '../dom';

/** Smallest and largest sizes of the panel, CSS px (the largest also at most 60 % of the page). */
export const PANEL_MIN = 260;
export const PANEL_MAX = 900;
/** How far one arrow key press resizes it, CSS px. */
const KEY_STEP = 24;
const STORE_KEY = 'pipeline.panel';

/**
 * Whether the panel opens by default: where the views keep most of the
 * window with it (a wide screen); not on a 1024-wide projector, a tablet or
 * a phone, where the views take the window and the panel is a button away.
 */
export function panelOpensByDefault(width: number, height: number): boolean {
  return width >= height ? width >= 1200 : height >= 1300;
}

interface Kept {
  open: boolean;
  size: number | null;
}

function readKept(storage: Storage | null): Partial<Kept> {
  try {
    const v = JSON.parse(storage?.getItem(STORE_KEY) ?? 'null') as unknown;
    if (!v || typeof v !== 'object') return {};
    const o = v as Record<string, unknown>;
    // (A size from another screen, or from someone's hand, is held to the panel's limits.)
    const size =
      typeof o.size === 'number' && Number.isFinite(o.size) ? Math.min(Math.max(o.size, PANEL_MIN), PANEL_MAX) : null;
    return { open: typeof o.open === 'boolean' ? o.open : undefined, size };
  } catch {
    return {};
  }
}

export interface Panel {
  /** The panel (`aside#panel`) and its scrolling body, where the teaching panels go. */
  readonly element: HTMLElement;
  readonly body: HTMLElement;
  /** Its edge towards the views: drag it, or focus it and use the arrow keys. */
  readonly resizer: HTMLElement;
  /** The bar's button that opens and closes it. */
  readonly toggle: HTMLButtonElement;
  /** The "Show" choice of one stage or all five, at the panel's head (shown with the stage cards). */
  readonly stages: HTMLElement;
  readonly open: Signal<boolean>;
  /** Open the panel on one stage (null: all of them). */
  openStage(stage: Stage | null): void;
}

/** `layout` is the element whose grid holds the views, the edge and the panel: it gets the size and the closed state. */
export function createPanel(display: Signal<Display>, layout: HTMLElement, storage: Storage | null): Panel {
  const kept = readKept(storage);
  const portrait = matchMedia('(orientation: portrait)');
  const open = signal(kept.open ?? (display.peek().embed || panelOpensByDefault(innerWidth, innerHeight)));
  const size = signal<number | null>(kept.size ?? null);
  const keep = () => {
    try {
      storage?.setItem(STORE_KEY, JSON.stringify({ open: open.peek(), size: size.peek() }));
    } catch {
      // (storage full or refused: the panel still works, it is not kept)
    }
  };

  const toggle = h(
    'button',
    {
      type: 'button',
      class: 'panel-toggle',
      'aria-controls': 'panel',
      'aria-keyshortcuts': 'p',
      title: 'Show or hide the teaching panel (P)',
    },
    'Panel',
  );
  toggle.addEventListener('click', () => {
    open.value = !open.peek();
    keep();
  });
  const close = h(
    'button',
    { type: 'button', class: 'panel-close', 'aria-label': 'Close the panel', title: 'Close the panel (P)' },
    '✕',
  );
  close.addEventListener('click', () => {
    open.value = false;
    keep();
    toggle.focus();
  });

  const choose = h(
    'select',
    { id: 'panel-stage', title: 'All five stages, or one of them alone' },
    h('option', { value: '' }, 'All five stages'),
    ...STAGES.map((s, k) => h('option', { value: s }, `Stage ${k + 1}: ${STAGE_INFO[s].title}`)),
  );
  choose.addEventListener(
    'change',
    () => (display.value = { ...display.peek(), stage: (choose.value || null) as Stage | null }),
  );
  const nav = h('label', { class: 'panel-stages' }, 'Show ', choose);
  const body = h('div', { class: 'panel-body' });
  const element = h(
    'aside',
    { class: 'panel', id: 'panel', 'aria-label': 'Teaching panel: the probe, the stages and their arithmetic' },
    h('div', { class: 'panel-head' }, nav, close),
    body,
  );

  const resizer = h('div', {
    class: 'panel-resizer',
    role: 'separator',
    tabindex: 0,
    'aria-controls': 'panel',
    'aria-valuemin': PANEL_MIN,
    'aria-label': 'Resize the panel (drag, or the arrow keys)',
  });
  const bottom = () => portrait.matches;
  const limit = (v: number) => {
    const r = layout.getBoundingClientRect();
    const max = Math.min(PANEL_MAX, 0.6 * (bottom() ? r.height : r.width));
    return Math.round(Math.min(Math.max(v, PANEL_MIN), Math.max(PANEL_MIN, max)));
  };
  const current = () => size.peek() ?? (bottom() ? element.offsetHeight : element.offsetWidth);
  resizer.addEventListener('pointerdown', (e) => {
    e.preventDefault();
    resizer.setPointerCapture(e.pointerId);
    const r = layout.getBoundingClientRect();
    const at = (p: PointerEvent) => (bottom() ? r.bottom - p.clientY : r.right - p.clientX);
    // (From where the edge was taken hold of: the panel does not jump to the pointer.)
    const offset = current() - at(e);
    const move = (m: PointerEvent) => (size.value = limit(at(m) + offset));
    const up = () => {
      resizer.removeEventListener('pointermove', move);
      resizer.removeEventListener('pointerup', up);
      resizer.removeEventListener('pointercancel', up);
      keep();
    };
    resizer.addEventListener('pointermove', move);
    resizer.addEventListener('pointerup', up);
    resizer.addEventListener('pointercancel', up);
  });
  resizer.addEventListener('keydown', (e) => {
    // Towards the views makes the panel larger: left beside them, up below them.
    const grow: Record<string, number> = bottom() ? { ArrowUp: 1, ArrowDown: -1 } : { ArrowLeft: 1, ArrowRight: -1 };
    const d = grow[e.key];
    if (d !== undefined) size.value = limit(current() + d * KEY_STEP);
    else if (e.key === 'Home') size.value = limit(PANEL_MIN);
    else if (e.key === 'End') size.value = limit(PANEL_MAX);
    else return;
    e.preventDefault();
    keep();
  });

  effect(() => {
    const s = size.value;
    if (s === null) layout.style.removeProperty('--panel-size');
    else layout.style.setProperty('--panel-size', `${s}px`);
    resizer.setAttribute('aria-orientation', bottom() ? 'horizontal' : 'vertical');
  });
  // The separator says the panel's size as it is, whatever set it (a drag, the keys, the window).
  new ResizeObserver(() => {
    const now = Math.round(bottom() ? element.offsetHeight : element.offsetWidth);
    if (now > 0) resizer.setAttribute('aria-valuenow', String(now));
  }).observe(element);
  resizer.setAttribute('aria-valuenow', String(PANEL_MIN));
  resizer.setAttribute('aria-valuemax', String(PANEL_MAX));
  portrait.addEventListener('change', () => (size.value = null));
  effect(() => {
    const o = open.value;
    layout.classList.toggle('panel-closed', !o);
    toggle.setAttribute('aria-expanded', String(o));
    toggle.title = o ? 'Hide the teaching panel (P)' : 'Show the teaching panel (P)';
  });
  // A stage asked for (a link's stage=, the API's setView, a view's button) opens the panel on it.
  let shownStage: Stage | null = null;
  effect(() => {
    const st = display.value.stage;
    setValue(choose, st ?? '');
    element.dataset.stage = st ?? '';
    if (st !== null && st !== shownStage && !open.peek()) open.value = true;
    shownStage = st;
  });

  return {
    element,
    body,
    resizer,
    toggle,
    stages: nav,
    open,
    openStage(stage) {
      display.value = { ...display.peek(), stage };
      if (!open.peek()) {
        open.value = true;
        keep();
      }
      body.scrollTop = 0;
    },
  };
}
