/**
 * The house's shape, as docs/architecture.md states it: no function a reader
 * cannot hold (over 150 lines), and few lines past 140 characters.
 */
import { describe, expect, it } from 'vitest';
import { execSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import ts from 'typescript';

const sources = execSync('git ls-files src server', { encoding: 'utf8' })
  .split('\n')
  .filter((f) => /\.(ts|mjs)$/.test(f));

/** Every function of a file (declarations, expressions, arrows, methods, constructors) with its first line and length. */
function functionsOf(file: string): { name: string; line: number; lines: number }[] {
  const src = ts.createSourceFile(file, readFileSync(file, 'utf8'), ts.ScriptTarget.Latest, true);
  const out: { name: string; line: number; lines: number }[] = [];
  const visit = (n: ts.Node) => {
    if (ts.isFunctionLike(n) && 'body' in n && n.body) {
      const a = src.getLineAndCharacterOfPosition(n.getStart()).line;
      const b = src.getLineAndCharacterOfPosition(n.getEnd()).line;
      const name =
        (n.name && ts.isIdentifier(n.name) ? n.name.text : null) ??
        (ts.isVariableDeclaration(n.parent) && ts.isIdentifier(n.parent.name) ? n.parent.name.text : '(anonymous)');
      out.push({ name, line: a + 1, lines: b - a + 1 });
    }
    ts.forEachChild(n, visit);
  };
  visit(src);
  return out;
}

describe('the house', () => {
  it('reads every source file and finds its functions (the checks below see them all)', () => {
    expect(sources.length).toBeGreaterThan(150);
    expect(functionsOf('src/core/math/mat4.ts').length).toBeGreaterThan(5);
  });

  it('has no function over 150 lines', () => {
    const long = sources.flatMap((f) =>
      functionsOf(f)
        .filter((x) => x.lines > 150)
        .map((x) => `${f}:${x.line} ${x.name} (${x.lines} lines)`),
    );
    expect(long).toEqual([]);
  });

  it('has at most 40 lines over 140 characters', () => {
    const long = sources.flatMap((f) =>
      readFileSync(f, 'utf8')
        .split('\n')
        .flatMap((l, i) => (l.length > 140 ? [`${f}:${i + 1}`] : [])),
    );
    expect(long.length, long.join('\n')).toBeLessThanOrEqual(40);
  });
});
