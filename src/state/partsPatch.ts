/**
 * The document's parts and its `model` and `modeling`, kept in step. The
 * parts (core/parts/parts.ts) are the truth; `model` and `modeling` are those of
 * the part the probe and the editors are on, `parts[part]`, so that a scene
 * of one part reads as it always has and `setState({ model })` or
 * `setState({ modeling: { steps } })` edits the part in hand.
 */
import type { DocumentState } from './document';
import { isPlainObject } from './merge';

type Doc = DocumentState;
type PartOf = Doc['parts'][number];

/**
 * The merged document `next` of a patch, with its parts and its mirrors in
 * step: a patch that names `model` or `modeling` changes `parts[part]`; then
 * `model` and `modeling` are read from `parts[part]`. A new list of parts
 * that does not name `part` keeps the part in hand where it still exists.
 * Values of the wrong shape are left for the schema to name.
 */
export function withPartsInStep(next: Doc, patch: Record<string, unknown>, current: Doc): Doc {
  const parts = next.parts as unknown;
  if (!Array.isArray(parts)) return next;
  let part = next.part;
  if ('parts' in patch && !('part' in patch)) part = current.part < parts.length ? current.part : 0;
  const own = parts[part] as unknown;
  if (!Number.isInteger(part) || !isPlainObject(own)) return next;
  const named = 'model' in patch || 'modeling' in patch;
  const inHand = (named ? { ...own, model: next.model, modeling: next.modeling } : own) as unknown as PartOf;
  const list = named ? parts.map((p, i) => (i === part ? inHand : p)) : (parts as PartOf[]);
  return { ...next, parts: list, part, model: inHand.model, modeling: inHand.modeling };
}
