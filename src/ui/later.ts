/**
 * Work that may lag the edit a little: the URL and the stored scene are
 * written at most once per `ms` while a gesture goes on (history.replaceState
 * and localStorage.setItem each cost milliseconds, and a slider sends an
 * input event per pixel), with the last value, and at once when the page is
 * hidden or left so nothing is lost.
 */
export function trailing(fn: () => void, ms: number): { schedule(): void; flush(): void } {
  let timer: ReturnType<typeof setTimeout> | null = null;
  const flush = () => {
    if (timer === null) return;
    clearTimeout(timer);
    timer = null;
    fn();
  };
  const schedule = () => {
    if (timer === null) timer = setTimeout(flush, ms);
  };
  addEventListener('pagehide', flush);
  addEventListener('visibilitychange', () => document.visibilityState === 'hidden' && flush());
  return { schedule, flush };
}

/**
 * How long (ms) the page's first script may take to come before the network counts as slow. What the page loads
 * right after its first frame is about half that script's size: on a network this slow it would take a good part
 * of that time again to come after the first frame.
 */
export const SLOW_SCRIPT_MS = 250;

/**
 * On a slow network (the page's first script took over SLOW_SCRIPT_MS to come, by Resource Timing), the preloads of
 * what the page loads right after its first frame (the build's <template id="after-first-frame">, vite.config.ts)
 * made live: they come over the otherwise idle network while the first frame is built and drawn. On a fast one they
 * stay inert, and that chunk is asked for after the first frame: its compile would share the machine with the first
 * frame's making (docs/performance.md) for no gain in the panels. Called once the opening scene has what it needs,
 * so that they do not share a slow network with it. A build without chunks (the single file, the dev server) has no
 * template.
 */
export function preloadOnSlowNetwork(): void {
  const links = document.getElementById('after-first-frame');
  const script = document.querySelector<HTMLScriptElement>('script[type="module"][src]');
  const came = script ? (performance.getEntriesByName(script.src)[0] as PerformanceResourceTiming | undefined) : null;
  if (links instanceof HTMLTemplateElement && came && came.responseEnd - came.startTime > SLOW_SCRIPT_MS)
    document.head.append(links.content);
}
