/** Number formatting for matrices and readouts: fixed decimals, a true minus sign (U+2212), no "−0". */
export function formatNumber(v: number, decimals = 4): string {
  if (!Number.isFinite(v)) return String(v);
  const r = Number(v.toFixed(decimals));
  if (r === 0) return '0';
  const s = Number.isInteger(r) ? String(r) : r.toFixed(decimals).replace(/0+$/, '').replace(/\.$/, '');
  return s.replace('-', '−');
}
