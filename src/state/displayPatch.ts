/**
 * The display changed by a patch (`setView`, the live class's view) or read
 * from a link's parameters: checked by a valibot schema, each wrong field
 * named. A chunk of its own: a page whose link names no display parameter
 * draws its first frame without it (`displayOfLink`).
 */
import * as v from 'valibot';
import { SPACES, STAGES } from '../core/pipeline/spaces';
import type { Problem } from '../core/pipeline/validate';
import { type DISPLAY_KEYS, LAYOUTS, ORDERS, PANELS, THEMES, defaultDisplay, type Display } from './display';

const names = <T extends string>(all: readonly T[], what: string) =>
  v.pipe(
    v.array(
      v.picklist(all, (i) => `“${String(i.input)}” is not one of ${all.join(', ')}`),
      `must be a list of ${what}`,
    ),
    v.check((xs) => new Set(xs).size === xs.length, `lists a ${what.replace(/s$/, '')} twice`),
  );

/** What `setView` (window.pipeline and the message bridge) may change; every field optional. */
export const DisplayPatchSchema = v.strictObject(
  {
    views: v.optional(v.pipe(names(SPACES, 'views'), v.minLength(1, 'must list at least one view'))),
    layout: v.optional(v.picklist(LAYOUTS, `must be one of ${LAYOUTS.join(', ')}`)),
    panels: v.optional(names(PANELS, 'panels')),
    theme: v.optional(v.picklist(THEMES, `must be one of ${THEMES.join(', ')}`)),
    order: v.optional(v.picklist(ORDERS, `must be math or memory`)),
    stage: v.optional(v.nullable(v.picklist(STAGES, `must be one of ${STAGES.join(', ')} (or null: all of them)`))),
  },
  (i) =>
    i.expected === 'never'
      ? `“${String(i.input)}” is not a display setting (views, layout, panels, theme, order, stage)`
      : 'must be an object',
);

/** A display changed by a patch, or the problems (and nothing changes); each message reads after its field's name. */
export function patchDisplay(
  d: Display,
  patch: unknown,
): { ok: true; display: Display } | { ok: false; errors: Problem[] } {
  const r = v.safeParse(DisplayPatchSchema, patch);
  if (!r.success)
    return { ok: false, errors: r.issues.map((i) => ({ path: v.getDotPath(i) ?? '', message: i.message })) };
  const out: Display = { ...d, views: [...d.views], panels: [...d.panels] };
  if (r.output.views) out.views = [...r.output.views];
  if (r.output.layout) out.layout = r.output.layout;
  if (r.output.panels) out.panels = [...r.output.panels];
  if (r.output.theme) out.theme = r.output.theme;
  if (r.output.order) out.order = r.output.order;
  if (r.output.stage !== undefined) out.stage = r.output.stage;
  return { ok: true, display: out };
}

const listOf = (text: string) => (text.trim() === '' ? [] : text.split(',').map((s) => s.trim()));

/** Read the display parameters of a query; each bad one is named and its default stands. */
export function decodeDisplay(search: string): { display: Display; problems: Problem[] } {
  const q = new URLSearchParams(search);
  const problems: Problem[] = [];
  const e = q.get('embed');
  let embed = false;
  if (e !== null) {
    if (e === '1' || e === 'true' || e === '') embed = true;
    else if (e !== '0' && e !== 'false')
      problems.push({ path: 'embed', message: `embed=${e}: must be 1 or 0; the page is shown whole.` });
  }
  let display = defaultDisplay(embed);
  const read = (key: (typeof DISPLAY_KEYS)[number], patch: (text: string) => unknown) => {
    const text = q.get(key);
    if (text === null) return;
    const r = patchDisplay(display, patch(text));
    if (r.ok) display = r.display;
    else
      problems.push({
        path: key,
        message: `${key}=${text}: ${r.errors.map((x) => x.message).join('; ')}; the default stands.`,
      });
  };
  read('views', (t) => ({ views: listOf(t) }));
  read('layout', (t) => ({ layout: t }));
  read('panels', (t) => ({ panels: listOf(t) }));
  read('theme', (t) => ({ theme: t }));
  read('order', (t) => ({ order: t }));
  read('stage', (t) => ({ stage: t === 'all' ? null : t }));
  return { display, problems };
}
