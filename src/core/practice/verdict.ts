/** What a check of a practice answer says, and the mistake of the library it names (src/core/practice/mistakes.ts). */
import type { MistakeId } from './mistakeRules';
import type { Stage } from '../pipeline/spaces';

/** A mistake as a verdict names it (src/core/practice/mistakes.ts): its id, its few words, the stage where it happens. */
export interface NamedMistake {
  id: MistakeId;
  name: string;
  stage: Stage;
}

/**
 * What a check says: right or not, in a sentence that names what went wrong
 * and where, never a number from which the answer follows; the mistake the
 * answer matches (the first, and all of them), or none.
 */
export interface Verdict {
  correct: boolean;
  /** A sentence for the student. */
  message: string;
  /** Per component: whether it is within the tolerance, and if not, which way it is off. */
  parts?: { name: string; ok: boolean; direction: 'too large' | 'too small' | 'right' }[];
  mistake?: NamedMistake | null;
  mistakes?: NamedMistake[];
}
