/**
 * A drag of a step's grip (mouse, pen or touch: pointer events, the grip's
 * touch-action none): the item under the pointer's height is marked as the
 * place, and `move(from, to)` is called where it is let go.
 */
export function dragStep(
  e: PointerEvent,
  list: HTMLElement,
  from: number,
  move: (from: number, to: number) => void,
): void {
  e.preventDefault();
  const grip = e.currentTarget as HTMLElement;
  grip.setPointerCapture(e.pointerId);
  const items = [...list.children] as HTMLElement[];
  items[from]?.classList.add('is-dragged');
  let to = from;
  const over = (y: number) => {
    let k = 0;
    for (const [j, el] of items.entries()) {
      if (j === from) continue;
      const r = el.getBoundingClientRect();
      if (y > r.top + r.height / 2) k = j < from ? j + 1 : j;
      else if (j < from) break;
    }
    return Math.max(
      0,
      Math.min(
        items.length - 1,
        y > (items[items.length - 1]?.getBoundingClientRect().bottom ?? 0) ? items.length - 1 : k,
      ),
    );
  };
  const moveTo = (ev: PointerEvent) => {
    to = over(ev.clientY);
    for (const [j, el] of items.entries()) el.classList.toggle('is-drop-target', j === to && j !== from);
  };
  const end = () => {
    grip.removeEventListener('pointermove', moveTo);
    for (const el of items) el.classList.remove('is-dragged', 'is-drop-target');
    move(from, to);
  };
  grip.addEventListener('pointermove', moveTo);
  grip.addEventListener('pointerup', end, { once: true });
  grip.addEventListener(
    'pointercancel',
    () => {
      grip.removeEventListener('pointermove', moveTo);
      for (const el of items) el.classList.remove('is-dragged', 'is-drop-target');
    },
    { once: true },
  );
}
