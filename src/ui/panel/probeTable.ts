/**
 * The vertex probe: the selected vertex's coordinates in each of the six
 * spaces. NDC and screen rows say "behind the eye" when w ≤ 0.
 */
import { panelEffect } from '../../state/deferred';
import { vertexCount } from '../../core/models/models';
import { SPACES, SPACE_INFO, type Space } from '../../core/pipeline/spaces';
import type { Store } from '../../state/store';
import { h, setAttr, setFlag, setText, setValue } from '../dom';
import { formatNumber } from '../format';

/** The coordinates each row shows: the space's three axes and its fourth coordinate, if any. */
const columns = (s: Space): string[] => {
  const { axes, fourth } = SPACE_INFO[s];
  return fourth ? [...axes, fourth] : [...axes];
};

/** Each row's name, short enough for the panel's width (the full name is its title). */
const SHORT: Record<Space, string> = {
  object: 'Object',
  world: 'World',
  view: 'View',
  clip: 'Clip',
  ndc: 'NDC',
  screen: 'Screen',
};

export function createProbeTable(store: Store): HTMLElement {
  const title = h('h2', { id: 'probe-title' }, 'Probed vertex');
  const which = h('span', { class: 'probe-count' });
  const said = h('span', { class: 'probe-which visually-hidden', 'aria-live': 'polite' });
  const prev = h('button', { type: 'button', 'aria-label': 'Previous vertex' }, '◀');
  const next = h('button', { type: 'button', 'aria-label': 'Next vertex' }, '▶');
  const step = (d: number) => {
    const n = vertexCount(store.model.value);
    store.setState({ probe: (store.doc.value.probe + d + n) % n });
  };
  prev.addEventListener('click', () => step(-1));
  next.addEventListener('click', () => step(1));
  // Or the vertex by its number (a list of half a million would not help anyone).
  const pick = h('input', {
    type: 'number',
    id: 'probe-vertex',
    class: 'probe-vertex',
    min: 0,
    step: 1,
    inputmode: 'numeric',
    'aria-describedby': 'probe-vertex-msg',
  });
  const pickMsg = h('span', { class: 'field-msg', id: 'probe-vertex-msg', role: 'status' });
  pick.addEventListener('change', () => {
    const n = vertexCount(store.model.peek());
    const k = Number(pick.value);
    if (pick.value.trim() === '' || !Number.isInteger(k) || k < 0 || k >= n) {
      setText(pickMsg, `Type a vertex number from 0 to ${n - 1}. It stays ${store.doc.peek().probe}.`);
      pick.setAttribute('aria-invalid', 'true');
      return;
    }
    setText(pickMsg, '');
    pick.removeAttribute('aria-invalid');
    store.setState({ probe: k });
  });

  const rows = new Map<Space, HTMLTableCellElement[]>();
  const notes = new Map<Space, HTMLTableCellElement>();
  const tbody = h('tbody');
  for (const s of SPACES) {
    const cells = [0, 1, 2, 3].map((j) => h('td', { 'data-col': j + 1 }));
    const note = h('td', { class: 'behind', colspan: 4, hidden: true });
    rows.set(s, cells);
    notes.set(s, note);
    tbody.append(
      h(
        'tr',
        { 'data-space': s },
        h(
          'th',
          { scope: 'row', title: SPACE_INFO[s].title },
          SHORT[s],
          h('span', { class: 'components' }, `(${columns(s).join(', ')})`),
        ),
        ...cells,
        note,
      ),
    );
  }
  const table = h('table', { class: 'probe', 'aria-labelledby': 'probe-title' }, tbody);

  panelEffect(() => {
    const t = store.probe.value;
    const n = vertexCount(store.model.value);
    // An OBJ's vertex k is the file's line v k + 1 (OBJ counts from 1): both numbers are shown.
    const line = store.model.value.objNumbering
      ? ` · line v ${(store.doc.value.probe + 1).toLocaleString('en-US')} of the file`
      : '';
    // In a scene of parts, the vertex is the part in hand's.
    const { parts, part } = store.doc.value;
    const of = parts.length > 1 ? ` of ${parts[part]!.name}` : '';
    setText(
      which,
      `of ${n.toLocaleString('en-US')} (0–${(n - 1).toLocaleString('en-US')})${of}${line} · or click a vertex in any view`,
    );
    setText(said, `vertex ${store.doc.value.probe} of ${n}${of} probed${line}`);
    if (document.activeElement !== pick) setValue(pick, String(store.doc.value.probe));
    setAttr(pick, 'max', String(n - 1));
    const values: Record<Space, readonly number[] | null> = {
      object: t.object,
      world: t.world,
      view: t.view,
      clip: t.clip,
      ndc: t.ndc,
      screen: t.screen,
    };
    for (const s of SPACES) {
      const v = values[s];
      const cells = rows.get(s)!;
      const note = notes.get(s)!;
      setFlag(note, 'hidden', v !== null);
      if (!v)
        setText(
          note,
          `behind the eye: w = ${formatNumber(t.clip[3])} ≤ 0, so there is no division and no ${s === 'ndc' ? 'NDC' : 'pixel'}`,
        );
      cells.forEach((c, j) => {
        const name = columns(s)[j];
        setFlag(c, 'hidden', !v || name === undefined);
        if (v && name !== undefined) {
          const text = formatNumber(v[j] as number, s === 'screen' && j < 2 ? 2 : 4);
          setText(c, text);
          setAttr(c, 'aria-label', `${SPACE_INFO[s].title} ${name} ${text}`);
          setAttr(c, 'title', `${name} = ${v[j]}`);
        }
      });
    }
  });

  return h(
    'section',
    { class: 'probe-panel', 'aria-labelledby': 'probe-title' },
    title,
    h(
      'div',
      { class: 'probe-nav' },
      prev,
      h('label', { for: 'probe-vertex' }, 'vertex '),
      pick,
      ' ',
      which,
      next,
      pickMsg,
      said,
    ),
    table,
  );
}
