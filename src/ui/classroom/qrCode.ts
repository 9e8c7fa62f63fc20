/**
 * The join link as a QR code, for a room to scan from the projected card
 * (uqr, loaded with the class): an SVG of its dark modules, with the quiet
 * zone of four modules around them.
 */
export async function qrCode(text: string): Promise<SVGSVGElement> {
  const { encode } = await import('uqr');
  const { data, size } = encode(text, { ecc: 'M' });
  const ns = 'http://www.w3.org/2000/svg';
  const svg = document.createElementNS(ns, 'svg');
  svg.setAttribute('viewBox', `-4 -4 ${size + 8} ${size + 8}`);
  svg.setAttribute('role', 'img');
  svg.setAttribute('aria-label', 'QR code of the join link');
  const bg = document.createElementNS(ns, 'rect');
  for (const [k, v] of [
    ['x', -4],
    ['y', -4],
    ['width', size + 8],
    ['height', size + 8],
    ['fill', '#fff'],
  ] as const)
    bg.setAttribute(k, String(v));
  const path = document.createElementNS(ns, 'path');
  path.setAttribute('d', data.flatMap((row, y) => row.map((dark, x) => (dark ? `M${x} ${y}h1v1h-1z` : ''))).join(''));
  path.setAttribute('fill', '#000');
  // A module is rarely a whole number of pixels (11rem over the modules): without this its edges blur into greys that
  // shift with the card's sub-pixel place, and a camera (or a decoder) may misread a module.
  svg.setAttribute('shape-rendering', 'crispEdges');
  svg.append(bg, path);
  return svg;
}
