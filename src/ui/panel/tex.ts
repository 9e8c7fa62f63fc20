/**
 * Formulas typeset by KaTeX, loaded after the first frame (its own chunk, so
 * the first frame does not wait for it). Until it is there — or if it fails
 * to load, or its fonts do — each formula shows as readable plain text.
 */
import { whenIdle } from '../../state/deferred';

type Katex = typeof import('katex').default;

let katex: Promise<Katex | null> | null = null;

function load(): Promise<Katex | null> {
  katex ??= new Promise<void>((resolve) => whenIdle(resolve, 800, 200))
    .then(() => Promise.all([import('katex'), import('katex/dist/katex.min.css')]))
    .then(async ([m]) => ((await fontsLoad()) ? m.default : null))
    .catch(() => null);
  return katex;
}

/**
 * Whether KaTeX's main font loads. Without it KaTeX's layout (sized for its
 * own glyphs) would show clipped, overlapping symbols: plain text reads better.
 */
function fontsLoad(): Promise<boolean> {
  if (typeof document === 'undefined' || !document.fonts) return Promise.resolve(true);
  return document.fonts
    .load('1em KaTeX_Main', 'x')
    .then((faces) => faces.length > 0 && faces.every((f) => f.status === 'loaded'))
    .catch(() => false);
}

/**
 * Show `tex` in `el`, typeset when KaTeX is loaded; `plain` meanwhile and as
 * the fallback (class `plain` once that is final). The formula it already
 * shows, or is about to, is not typeset again.
 */
export function renderTex(el: HTMLElement, tex: string, plain: string): void {
  if (el.dataset.tex === tex && el.getAttribute('aria-label') === plain) return;
  el.dataset.tex = tex;
  el.textContent = plain;
  el.setAttribute('aria-label', plain);
  void load().then((k) => {
    el.classList.toggle('plain', !k);
    if (!k || el.dataset.tex !== tex) return;
    try {
      k.render(tex, el, { throwOnError: true, displayMode: true, output: 'htmlAndMathml' });
      el.classList.add('typeset');
    } catch {
      el.textContent = plain;
    }
  });
}
