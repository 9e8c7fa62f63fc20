import { describe, expect, it } from 'vitest';
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';

/** The layers of DESIGN.md: the core is pure math, three.js lives only in src/render. */
function files(dir: string): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) =>
    e.isDirectory() ? files(join(dir, e.name)) : e.name.endsWith('.ts') ? [join(dir, e.name)] : [],
  );
}

describe('layer boundaries', () => {
  it('src/core imports neither three.js nor the DOM', () => {
    for (const f of files('src/core')) {
      const src = readFileSync(f, 'utf8');
      expect(src, f).not.toMatch(/from ['"]three/);
      expect(src, f).not.toMatch(/\b(document|window|navigator|localStorage)\s*\.|HTMLElement|requestAnimationFrame/);
    }
  });

  it('three.js is imported only under src/render', () => {
    for (const dir of ['src/core', 'src/state', 'src/ui', 'src/api']) {
      for (const f of files(dir)) expect(readFileSync(f, 'utf8'), f).not.toMatch(/from ['"]three/);
    }
  });

  it('no HTML is built from strings', () => {
    for (const f of files('src'))
      expect(readFileSync(f, 'utf8'), f).not.toMatch(/innerHTML|outerHTML|insertAdjacentHTML|eval\(|new Function\(/);
  });
});
