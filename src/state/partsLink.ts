/**
 * A scene of parts in the link's `parts`, a chunk that comes with the scenes
 * of parts (state/partsSupport.ts installs it with url.ts's `usePartsLink`).
 */
import { BUILT_IN_MODELS } from '../core/models/models';
import type { DocumentState } from './document';
import { linkModel, num, readSteps, writeSteps } from './url';

type Doc = DocumentState;

/** A name in a list of parts, with the list's separators escaped. */
const escapeName = (name: string) => name.replace(/[%~|]/g, (c) => `%${c.charCodeAt(0).toString(16).toUpperCase()}`);

/**
 * The parts of a scene, "|" between them, each name~model~parent~steps:
 *   base~cube~-~s2,0.2,2|arm~cube~0~t0,1,0;rz30
 * The parent is the number of an earlier part (from 0), "-" for none; the
 * steps are `writeSteps`'s. A name's own "~", "|" and "%" are written %7E, %7C, %25.
 */
export function writeParts(parts: Doc['parts']): string {
  return parts
    .map(
      (p) =>
        `${escapeName(p.name)}~${linkModel(p.model)}~${p.parent === null ? '-' : p.parent}~${writeSteps(p.modeling.steps)}`,
    )
    .join('|');
}

/** `writeParts` read back, or what is wrong in words (naming the part). */
export function readParts(text: string): Doc['parts'] | string {
  const out: Doc['parts'] = [];
  for (const [i, raw] of text.split('|').entries()) {
    const fields = raw.split('~');
    const what = `part ${i + 1} (“${raw}”)`;
    if (fields.length !== 4) return `${what} must be name~model~parent~steps`;
    const [name, model, parent, steps] = fields as [string, string, string, string];
    if (!(BUILT_IN_MODELS as readonly string[]).includes(model))
      return `${what}: the model must be one of ${BUILT_IN_MODELS.join(', ')}`;
    const from = parent === '-' ? null : num(parent);
    if (parent !== '-' && from === null) return `${what}: the parent must be a part's number or "-"`;
    const read = readSteps(steps);
    if (typeof read === 'string') return `${what}: ${read}`;
    out.push({
      name: name.replace(/%(7E|7C|25)/gi, (c) => decodeURIComponent(c)),
      model: model as Doc['model'],
      parent: from,
      modeling: { steps: read },
    });
  }
  return out;
}
