/**
 * The `allow` link parameter: who may drive the page by message (bridge.ts).
 * Apart from the bridge, which loads after the first frame, so that the link
 * is read at once.
 */
import type { Problem } from '../core/pipeline/validate';

/**
 * Read `allow`: a comma-separated list of origins (scheme://host[:port]).
 * Entries that are not an origin are reported and left out.
 */
export function parseAllow(text: string | null): { origins: string[]; problems: Problem[] } {
  if (text === null) return { origins: [], problems: [] };
  const origins: string[] = [];
  const problems: Problem[] = [];
  for (const raw of text
    .split(',')
    .map((s) => s.trim())
    .filter(Boolean)) {
    let origin: string | null = null;
    try {
      const u = new URL(raw);
      if ((u.protocol === 'https:' || u.protocol === 'http:') && u.origin === raw.replace(/\/$/, '')) origin = u.origin;
    } catch {
      origin = null;
    }
    if (origin) origins.push(origin);
    else
      problems.push({
        path: 'allow',
        message: `allow: “${raw}” is not an origin such as https://slides.example.org; it was left out.`,
      });
  }
  return { origins, problems };
}
