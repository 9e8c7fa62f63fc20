// @ts-check
/**
 * A class's code, for typing in a room: 6 characters of Crockford's base 32
 * (the digits and the letters less I, L, O and U), so that nothing on the
 * projector reads two ways. What a student types is read forgivingly: any
 * case, spaces and dashes anywhere, and the letters the code leaves out read
 * as what they look like (O as 0, I and L as 1). A code made before this
 * alphabet (it had L and U, not 0 and 1) reads the same way, so it is still
 * found.
 */
import { randomBytes } from 'node:crypto';

export const CODE_LETTERS = '0123456789ABCDEFGHJKMNPQRSTVWXYZ';
export const CODE_LENGTH = 6;

/** A new code (not yet checked against the classes there are). */
export const newCode = () =>
  Array.from(randomBytes(CODE_LENGTH), (b) => CODE_LETTERS[b % CODE_LETTERS.length]).join('');

/**
 * The code a student meant, in the form codes are kept in, or null when the
 * text cannot be one: at most 32 characters; Unicode's compatibility forms
 * (a full-width letter is the letter); case, white space, `-`, `.` and `_`
 * ignored; O read as 0, I and L as 1; then 6 characters of the alphabet (U
 * too, for the codes made before it was left out).
 */
export function canonicalCode(text) {
  const s = String(text);
  if (s.length > 32) return null;
  const code = s
    .normalize('NFKC')
    .toUpperCase()
    .replace(/[\s._-]/g, '')
    .replace(/O/g, '0')
    .replace(/[IL]/g, '1');
  return /^[0-9A-HJKMNP-Z]{6}$/.test(code) ? code : null;
}
