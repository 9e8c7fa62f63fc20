/**
 * The example deck's driver: reveal.js steps the slides, and each stage
 * slide's data-pipeline is sent to the embedded visualizer through its
 * postMessage bridge (docs/api.md). The visualizer says `ready` whenever it
 * (re)loads; the deck then sends the current slide again, so it is right
 * after reveal.js unloads and reloads the iframe.
 */
import Reveal from 'reveal.js';
import 'reveal.js/reveal.css';
import 'reveal.js/theme/white.css';
import './slides.css';

interface StageSpec {
  views?: string[];
  state?: Record<string, unknown>;
  session?: Record<string, unknown>;
}

const frame = document.getElementById('visualizer') as HTMLIFrameElement;
const params = new URLSearchParams(location.search);
const viz = new URL(params.get('visualizer') ?? '../index.html', location.href);
viz.searchParams.set('embed', '1');
viz.searchParams.set('panels', 'controls');
// Only this deck may drive it (file:// has no origin to name: then the parent-only rule protects it).
if (location.origin !== 'null') viz.searchParams.set('allow', location.origin);
frame.dataset.src = viz.href;
const target = viz.origin === 'null' ? '*' : viz.origin;

let ready = false;
let nextId = 1;
const waiting = new Map<number, (result: unknown) => void>();

/** Call a method of the visualizer's window.pipeline; resolves with its result. */
function call(method: string, ...args: unknown[]): Promise<unknown> {
  const id = nextId++;
  return new Promise((resolve, reject) => {
    const win = frame.contentWindow;
    if (!win || !ready) return reject(new Error('the visualizer is not loaded'));
    waiting.set(id, resolve);
    win.postMessage({ pipeline: 1, id, method, args }, target);
  });
}

const specOf = (slide: Element | undefined): StageSpec | null => {
  const text = slide instanceof HTMLElement ? slide.dataset.pipeline : undefined;
  return text ? (JSON.parse(text) as StageSpec) : null;
};

/** The scene the visualizer was loaded with: every slide's state is applied on top of it, so any path to a slide gives the same picture. */
let base: Record<string, unknown> | null = null;

async function showSlide(): Promise<void> {
  const slide = Reveal.getCurrentSlide();
  const spec = specOf(slide);
  if (!spec || !ready) return;
  if (base) await call('setState', base);
  if (spec.state) await call('setState', spec.state);
  if (spec.views) await call('setView', { views: spec.views });
  await call('setSession', { morph: 0, ...spec.session });
  await updateReadout();
}

/** The readout under each stage: the probed vertex in that stage's space, read from the visualizer. */
async function updateReadout(): Promise<void> {
  const slide = Reveal.getCurrentSlide();
  const out = slide?.querySelector<HTMLElement>('.readout');
  if (!out || !ready) return;
  const probe = (await call('probe')) as Record<string, number[] | null>;
  const v = probe[out.dataset.show ?? ''];
  out.querySelector('span')!.textContent = v ? `(${v.map((x) => x.toFixed(3)).join(', ')})` : 'behind the eye';
  out.dataset.ready = 'true';
}

window.addEventListener('message', (e) => {
  if (e.source !== frame.contentWindow || (target !== '*' && e.origin !== target)) return;
  const d = e.data as {
    pipeline?: number;
    id?: number;
    event?: string;
    state?: Record<string, unknown>;
    result?: unknown;
    error?: { message: string };
  };
  if (d?.pipeline !== 1) return;
  if (d.event === 'ready') {
    ready = true;
    base ??= d.state ?? null;
    void call('subscribe', 'change').then(showSlide);
  } else if (d.event === 'change') {
    void updateReadout();
  } else if (typeof d.id === 'number' && waiting.has(d.id)) {
    if (d.error) console.warn('The visualizer refused a request:', d.error.message);
    waiting.get(d.id)!(d.result);
    waiting.delete(d.id);
  }
});
// Unloaded by reveal.js: wait for the next `ready`.
new MutationObserver(() => {
  if (!frame.getAttribute('src')) ready = false;
}).observe(frame, { attributes: true, attributeFilter: ['src'] });

Reveal.on('slidechanged', () => void showSlide());
await Reveal.initialize({ hash: true, viewDistance: 2, center: false, width: 1280, height: 720 });
(window as unknown as { Reveal: typeof Reveal }).Reveal = Reveal;
