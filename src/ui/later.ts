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
