/** Reading a number typed by a student, with a message when it is not one. */
export type Parsed = { ok: true; value: number } | { ok: false; message: string };

/**
 * Accepts what people type: "−1.5" with a true minus, "1e-3", spaces around.
 * "NaN" and "Infinity" are passed through as numbers, so that the parameter's
 * own check can explain why they do not work there.
 */
export function parseNumber(text: string): Parsed {
  const t = text.trim().replace(/\u2212/g, '-');
  if (t === '') return { ok: false, message: 'Type a number here.' };
  if (/^[+-]?(nan|infinity|inf)$/i.test(t))
    return { ok: true, value: /nan/i.test(t) ? NaN : t.startsWith('-') ? -Infinity : Infinity };
  if (!/^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i.test(t)) {
    const shown = text.length > 24 ? `${text.slice(0, 24)}…` : text;
    return {
      ok: false,
      message: `“${shown}” is not a number. Use digits, a point for decimals, and − for negative numbers.`,
    };
  }
  return { ok: true, value: Number(t) };
}
