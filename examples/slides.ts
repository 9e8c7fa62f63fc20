/**
 * The example deck's driver: reveal.js steps the slides, and each stage
 * slide's data-pipeline is sent to the embedded visualizer through its
 * postMessage bridge (docs/api.md). A self-check slide poses a practice
 * exercise there and shows the verdict the visualizer sends for each
 * answer. The visualizer says `ready` whenever it (re)loads; the deck then
 * sends the current slide again, so it is right after reveal.js unloads and
 * reloads the iframe.
 */
import Reveal from 'reveal.js';
import 'reveal.js/reveal.css';
import 'reveal.js/theme/white.css';
import './slides.css';

interface StageSpec {
  views?: string[];
  state?: Record<string, unknown>;
  session?: Record<string, unknown>;
  /** A self-check slide: the practice link it poses (`pixel:42:2`), with the panels it shows (the practice card). */
  practice?: string;
  panels?: string[];
}
interface Reply {
  result?: unknown;
  error?: { message: string };
}
/** An answer checked in the visualizer (its `practice` event): the verdict, which never gives the answer away. */
interface Checked {
  correct: boolean;
  message: string;
  attempt: number;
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
const waiting = new Map<number, (reply: Reply) => void>();

/** Send a request to the visualizer's window.pipeline; resolves with its reply (a result or an error). */
function send(method: string, ...args: unknown[]): Promise<Reply> {
  const id = nextId++;
  return new Promise((resolve, reject) => {
    const win = frame.contentWindow;
    if (!win || !ready) return reject(new Error('the visualizer is not loaded'));
    waiting.set(id, resolve);
    win.postMessage({ pipeline: 1, id, method, args }, target);
  });
}
/** Call a method of the visualizer's window.pipeline; resolves with its result. */
async function call(method: string, ...args: unknown[]): Promise<unknown> {
  const reply = await send(method, ...args);
  if (reply.error) console.warn('The visualizer refused a request:', reply.error.message);
  return reply.result;
}

/** Whether the visualizer has a set posed by a self-check slide (it is left when the deck moves on). */
let practising = false;
/** Pose a self-check slide's exercise. Practice comes with the visualizer's teaching panels, right after its first frame: until then it is asked again. */
async function pose(link: string): Promise<void> {
  for (let tries = 0; tries < 50; tries++) {
    const reply = await send('practice', 'start', link);
    if (!reply.error) {
      practising = true;
      return;
    }
    await new Promise((r) => setTimeout(r, 100));
  }
  console.warn('The visualizer did not pose the exercise', link);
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
  if (spec.practice) {
    // Only the practice card beside the views asked for; the exercise's scene is its own.
    await call('setView', { views: spec.views ?? ['screen'], panels: spec.panels ?? ['practice'] });
    const out = slide?.querySelector<HTMLElement>('.verdict');
    if (out) out.textContent = '';
    await pose(spec.practice);
    return;
  }
  if (practising) {
    // (Leaving the set gives the scene from before it back; the slide then sets its own.)
    await call('practice', 'leave');
    practising = false;
  }
  if (base) await call('setState', base);
  if (spec.state) await call('setState', spec.state);
  await call('setView', { ...(spec.views ? { views: spec.views } : {}), panels: spec.panels ?? ['controls'] });
  await call('setSession', { morph: 0, ...spec.session });
  await updateReadout();
}

/** A self-check slide says what the visualizer said of the answer: right, or what went wrong (never the answer). */
function showVerdict(c: Checked): void {
  const out = Reveal.getCurrentSlide()?.querySelector<HTMLElement>('.verdict');
  if (!out) return;
  out.textContent = `Try ${c.attempt}: ${c.message}`;
  out.dataset.correct = String(c.correct);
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
    practice?: Checked;
    result?: unknown;
    error?: { message: string };
  };
  if (d?.pipeline !== 1) return;
  if (d.event === 'ready') {
    ready = true;
    practising = false;
    base ??= d.state ?? null;
    void call('subscribe', 'change')
      .then(() => call('subscribe', 'practice'))
      .then(showSlide);
  } else if (d.event === 'change') {
    void updateReadout();
  } else if (d.event === 'practice' && d.practice) {
    showVerdict(d.practice);
  } else if (typeof d.id === 'number' && waiting.has(d.id)) {
    waiting.get(d.id)!({ result: d.result, error: d.error });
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
