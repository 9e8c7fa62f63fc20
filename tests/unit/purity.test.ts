import { describe, expect, it } from 'vitest';
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';

/** The layers of docs/architecture.md: the core is pure math, three.js lives only in src/render. */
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

/** Each file's relative imports (static: `import type`, `export … from` and `import './x'` included), as paths of files under src/. */
function importsOf(file: string): string[] {
  const src = readFileSync(file, 'utf8');
  const out: string[] = [];
  for (const m of src.matchAll(/(?:^|\n)\s*(?:import|export)\s(?:[^;'"]*?from\s+)?['"](\.[^'"]+)['"]/g)) {
    const p = resolve(dirname(file), m[1]!);
    const hit = [`${p}.ts`, p].find((x) => x.endsWith('.ts') && existsSync(x));
    if (hit) out.push(relative('.', hit));
  }
  return out;
}

/** The layer of a file: its folder under src/, or `main` for src/main.ts. */
const layerOf = (f: string) => (relative('src', f).includes('/') ? relative('src', f).split('/')[0]! : 'main');

describe('imports', () => {
  const all = files('src');
  const graph = new Map(all.map((f) => [f, importsOf(f)]));

  it('follow the layers of docs/architecture.md: none goes up', () => {
    const may: Record<string, string[]> = {
      core: [],
      state: ['core'],
      render: ['core', 'state'],
      ui: ['core', 'state', 'render', 'classroom'],
      api: ['core', 'state', 'ui'],
      classroom: [],
      main: ['core', 'state', 'render', 'ui', 'api', 'classroom'],
    };
    const up: string[] = [];
    for (const [f, to] of graph)
      for (const t of to) {
        const a = layerOf(f),
          b = layerOf(t);
        if (a !== b && !may[a]!.includes(b)) up.push(`${f} → ${t}`);
      }
    expect(up).toEqual([]);
  });

  it('make no circle: no file reaches itself through its imports', () => {
    // Depth-first search; a file met again while still on the path closes a circle.
    const circles: string[] = [];
    const state = new Map<string, 'on' | 'done'>();
    const visit = (f: string, path: string[]) => {
      state.set(f, 'on');
      for (const t of graph.get(f) ?? []) {
        if (state.get(t) === 'on') circles.push([...path.slice(path.indexOf(t)), t].join(' → '));
        else if (!state.has(t)) visit(t, [...path, t]);
      }
      state.set(f, 'done');
    };
    for (const f of all) if (!state.has(f)) visit(f, [f]);
    expect(circles).toEqual([]);
  });

  it('find the files they name (the check above sees every import)', () => {
    const named = [...graph.values()].reduce((n, to) => n + to.length, 0);
    expect(named).toBeGreaterThan(all.length);
  });
});
