/** What a model file held, said under the Open button once it is shown (src/ui/bar/modelFile.ts). */
import type { ReadResult } from '../../render/modelFile/read';
import { formatNumber } from '../format';

/** “name”: its vertices (and how they are numbered), its triangles, its bounds, and the factor it was scaled by. */
export function newsOf(name: string, r: Extract<ReadResult, { ok: true }>): string {
  const { min, max } = r.fitted.bounds;
  const b = [0, 1, 2].map((k) => `${'xyz'[k]} ${formatNumber(min[k]!, 4)} … ${formatNumber(max[k]!, 4)}`).join(', ');
  const numbered =
    r.numbering === 'file'
      ? r.fitted.model.objNumbering
        ? ' (numbered as the file’s v lines: vertex 0 is line v 1)'
        : ' (as the file lists them)'
      : ` (merged by position from the ${r.listed.toLocaleString('en-US')} corners listed)`;
  return (
    `“${name}”: ${r.vertices.toLocaleString('en-US')} vertices${numbered}, ` +
    `${r.triangles.toLocaleString('en-US')} triangles; bounds ${b}. Centred and scaled by ` +
    `${formatNumber(r.fitted.scale, 4)} to fit the object view.`
  );
}
