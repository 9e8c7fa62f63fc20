import fc from 'fast-check';
/**
 * The vertex shader's source and the teaching of its errors. The logs are
 * the driver's own, as ANGLE's translator (Chromium with SwiftShader here)
 * wrote them for these sources: captured once, kept as written.
 */
import { describe, expect, it } from 'vitest';
import { DEFAULT_VERTEX_SHADER, MAX_SHADER_BYTES, shaderWithBody } from '../../src/core/shader/source';
import {
  explainShaderLog,
  shaderSourceProblem,
  sourceMessages,
  writesGlPosition,
} from '../../src/core/shader/messages';
import { SHADER_PRESETS } from '../../src/core/shader/presets';

/** Lines 1–4 of every shader here: #version, the uniforms, position, a blank line; main() is line 5, its body line 6. */
const HEAD_LINES = 5;

/** What each preset's explanation must say of it. */
const EXPLAINS: Record<string, RegExp> = {
  default: /model matrix acts first, the projection last/,
  regrouped: /grouped any way \(it is associative\)/,
  'wrong-order': /wrong order: the projection acts first/,
  'w-zero': /w = 0 makes the position a direction/,
  'transposed-projection': /transposed: its −1 moves from the bottom row/,
  'no-projection': /projection left out: view coordinates are taken as clip coordinates/,
  'projection-only': /Only the projection/,
  wave: /lifted by 0\.2 · sin\(4x\)/,
  fisheye: /fisheye/,
};

describe('the vertex shader', () => {
  it('runs P · V · M · (p, 1) with three.js’s names unless the student writes another', () => {
    expect(DEFAULT_VERTEX_SHADER).toBe(
      '#version 300 es\n' +
        'uniform mat4 modelMatrix, viewMatrix, projectionMatrix;\n' +
        'in vec3 position;\n' +
        '\n' +
        'void main() {\n' +
        '  gl_Position = projectionMatrix * viewMatrix * modelMatrix * vec4(position, 1.0);\n' +
        '}\n',
    );
    expect(SHADER_PRESETS.find((p) => p.id === 'default')!.source).toBe(DEFAULT_VERTEX_SHADER);
  });

  it('has the classic mistakes one click away, each said in a line, and one that is right though it looks different', () => {
    const body = (id: string) =>
      SHADER_PRESETS.find((p) => p.id === id)!
        .source.split('\n')
        [HEAD_LINES]!.trim();
    expect(body('wrong-order')).toBe(
      'gl_Position = modelMatrix * viewMatrix * projectionMatrix * vec4(position, 1.0);',
    );
    expect(body('w-zero')).toContain('vec4(position, 0.0)');
    expect(body('transposed-projection')).toContain('transpose(projectionMatrix)');
    expect(body('no-projection')).toBe('gl_Position = viewMatrix * modelMatrix * vec4(position, 1.0);');
    expect(body('projection-only')).toBe('gl_Position = projectionMatrix * vec4(position, 1.0);');
    expect(body('regrouped')).toBe(
      'gl_Position = (projectionMatrix * viewMatrix) * (modelMatrix * vec4(position, 1.0));',
    );
    expect(SHADER_PRESETS.filter((p) => p.kind === 'right').map((p) => p.id)).toEqual(['default', 'regrouped']);
    expect(SHADER_PRESETS.filter((p) => p.kind === 'effect').map((p) => p.id)).toEqual(['wave', 'fisheye']);
    for (const p of SHADER_PRESETS) {
      // Each explanation says what its shader does, in the words that matter (written by hand).
      expect(p.explanation, p.id).toMatch(EXPLAINS[p.id]!);
      expect(shaderSourceProblem(p.source), p.id).toBeNull();
      expect(writesGlPosition(p.source), p.id).toBe(true);
    }
  });

  it('refuses a source over 16 kB, one that is not text, and one with a control character, before the driver sees it', () => {
    expect(shaderSourceProblem(DEFAULT_VERTEX_SHADER)).toBeNull();
    const long = shaderWithBody(`// ${'x'.repeat(MAX_SHADER_BYTES)}\ngl_Position = vec4(position, 1.0);`);
    expect(shaderSourceProblem(long)).toMatch(/bytes; it may have 16384 at most/);
    // 16 kB of UTF-8 bytes, not of characters: 6,000 θ are 12,000 bytes, 9,000 are over.
    expect(shaderSourceProblem(shaderWithBody(`// ${'θ'.repeat(6000)}`))).toBeNull();
    expect(shaderSourceProblem(shaderWithBody(`// ${'θ'.repeat(9000)}`))).toMatch(/at most/);
    expect(shaderSourceProblem(42)).toBe('The shader must be text.');
    expect(shaderSourceProblem(`${DEFAULT_VERTEX_SHADER}\u0000`)).toMatch(/control character \(code 0\)/);
    expect(shaderSourceProblem(`${DEFAULT_VERTEX_SHADER}\t\r\n`)).toBeNull();
  });

  it('knows whether main() writes gl_Position, comments left out', () => {
    expect(writesGlPosition(DEFAULT_VERTEX_SHADER)).toBe(true);
    expect(
      writesGlPosition(shaderWithBody('// gl_Position = vec4(position, 1.0);\nvec4 p = vec4(position, 1.0);')),
    ).toBe(false);
    expect(writesGlPosition(shaderWithBody('/* gl_Position =\n vec4(1.0); */'))).toBe(false);
    expect(writesGlPosition(shaderWithBody('gl_Position.xy *= 2.0;'))).toBe(true);
    expect(writesGlPosition(shaderWithBody('bool same = gl_Position == vec4(0.0);'))).toBe(false);
  });

  it('a vec3 given to gl_Position: the driver’s words on the student’s line, and a sentence that says what to do', () => {
    const source = shaderWithBody('gl_Position = position;');
    const log =
      "ERROR: 0:6: '=' : dimension mismatch\nERROR: 0:6: 'assign' : cannot convert from 'in highp 3-component vector of float' to 'out highp 4-component vector of float'\n";
    const m = explainShaderLog(log, source);
    expect(m.map((x) => x.line)).toEqual([6, 6]);
    expect(m[0]!.driver).toBe("'=' : dimension mismatch");
    // One sentence for the line (the second message says the same thing): the vec3 and its w.
    const said = m.map((x) => x.explanation).filter(Boolean);
    expect(said).toHaveLength(1);
    expect(said[0]).toMatch(/gl_Position is a vec4 \(x, y, z, w\), and this is a vec3.*vec4\(position, 1\.0\)/);
    // Firefox's and WebKit's translator (captured in Firefox ESR and WebKitGTK here) names gl_Position's type otherwise.
    const other = explainShaderLog(
      "ERROR: 0:6: '=' : dimension mismatch\nERROR: 0:6: 'assign' : cannot convert from 'in highp 3-component vector of float' to 'Position highp 4-component vector of float'\n",
      source,
    );
    expect(other.map((x) => x.explanation).filter(Boolean)).toEqual([said[0]]);
  });

  it('an undeclared name, a missing semicolon, GLSL 1.00’s attribute, and no main()', () => {
    const undeclared = explainShaderLog(
      "ERROR: 0:6: 'projection' : undeclared identifier\n",
      shaderWithBody('gl_Position = projection * vec4(position, 1.0);'),
    );
    expect(undeclared).toEqual([
      {
        line: 6,
        driver: "'projection' : undeclared identifier",
        explanation: expect.stringMatching(
          /^“projection” is not declared: check its spelling\. The shader has modelMatrix/,
        ),
      },
    ]);
    const semicolon = explainShaderLog(
      "ERROR: 0:7: '}' : syntax error\n",
      shaderWithBody('gl_Position = vec4(position, 1.0)'),
    );
    expect(semicolon[0]).toMatchObject({
      line: 7,
      explanation: expect.stringMatching(/; missing at the end of the line before \(line 6\)/),
    });
    const attribute = explainShaderLog("ERROR: 0:4: 'attribute' : Illegal use of reserved word\n", '');
    expect(attribute[0]).toMatchObject({
      line: 4,
      explanation: expect.stringMatching(/no attribute: an input of the vertex is “in”/),
    });
    const noMain = explainShaderLog("ERROR: -1:-1: '' : Missing main()\n", shaderWithBody('').replace('main', 'mian'));
    expect(noMain[0]).toMatchObject({ line: null, explanation: expect.stringMatching(/There is no main\(\)/) });
  });

  it('gl_Position never written: the link fails (the page captures gl_Position), told on the line of main()', () => {
    const source = shaderWithBody('vec4 p = vec4(position, 1.0);');
    const m = explainShaderLog('Transform feedback varying gl_Position does not exist in the vertex shader.\n', source);
    expect(m).toEqual([
      {
        line: 5,
        driver: 'Transform feedback varying gl_Position does not exist in the vertex shader.',
        explanation: expect.stringMatching(/^gl_Position is never written: main\(\) must set it/),
      },
    ]);
  });

  it('a message it does not know keeps the driver’s words alone; an empty log says nothing', () => {
    expect(explainShaderLog("ERROR: 0:6: 'x' : something new\n", DEFAULT_VERTEX_SHADER)).toEqual([
      { line: 6, driver: "'x' : something new", explanation: null },
    ]);
    expect(explainShaderLog('', DEFAULT_VERTEX_SHADER)).toEqual([]);
    expect(explainShaderLog('\n \n', DEFAULT_VERTEX_SHADER)).toEqual([]);
  });

  it('refuses loops on their lines before the driver sees them (a runaway loop would stall every view), and not a word in a comment', () => {
    const src = shaderWithBody(
      '// for each vertex, do this:\nfloat s = 0.0;\nfor (int i = 0; i < 3; i++) s += 1.0;\nwhile (s > 0.0) s -= 1.0;\ngl_Position = vec4(position, s);',
    );
    const m = sourceMessages(src);
    expect(m.map((x) => [x.line, x.driver])).toEqual([
      [HEAD_LINES + 3, "'for' : loops are not run on this page"],
      [HEAD_LINES + 4, "'while' : loops are not run on this page"],
    ]);
    expect(m[0]!.explanation).toMatch(/stall the GPU/);
    expect(sourceMessages(DEFAULT_VERTEX_SHADER)).toEqual([]);
    expect(sourceMessages(7)[0]!.driver).toBe('The shader must be text.');
    // A name that only holds the word is no loop.
    expect(
      sourceMessages(shaderWithBody('float format = 1.0; float done = 2.0;\ngl_Position = vec4(position, format);')),
    ).toEqual([]);
  });
});

describe('no loop runs, in any spelling the compiler reads', () => {
  const LOOPS = [
    ['for', (kw: string) => `${kw} (int i = 0; i < 3; i++) s += 1.0;`],
    ['while', (kw: string) => `${kw} (s < 3.0) s += 1.0;`],
    ['do', (kw: string) => `${kw} { s += 1.0; } while (s < 3.0);`],
  ] as const;
  /** A keyword cut by a line continuation after its k-th letter (\n, \r\n or a lone \r). */
  const cut = (kw: string, k: number, br: string) => `${kw.slice(0, k)}\\${br}${kw.slice(k)}`;
  /** Ways of spelling a statement that begins with a keyword: each gives the lines before main() and the statement. */
  const spellings = fc.oneof(
    fc.constant((kw: string, rest: (k: string) => string) => ({ before: '', body: rest(kw) })),
    fc
      .tuple(fc.integer({ min: 1, max: 4 }), fc.constantFrom('\n', '\r\n', '\r'))
      .map(([k, br]) => (kw: string, rest: (k: string) => string) => ({
        before: '',
        body: rest(cut(kw, Math.min(k, kw.length - 1), br)),
      })),
    fc.constantFrom('/* */', '/* a\nb */', '//\n').map((c) => (kw: string, rest: (k: string) => string) => ({
      before: '',
      body: `${c}${rest(kw)}`,
    })),
    // An object-like macro, its body cut or not; a function-like one that passes the keyword through.
    fc.boolean().map((split) => (kw: string, rest: (k: string) => string) => ({
      before: `#define L_ ${split ? cut(kw, 1, '\n') : kw}\n`,
      body: rest('L_'),
    })),
    fc.constant((kw: string, rest: (k: string) => string) => ({
      before: '#define ID_(x) x\n',
      body: rest(`ID_(${kw})`),
    })),
    // The macro defined in a branch the preprocessor may or may not take.
    fc
      .constantFrom('#if __VERSION__ >= 300', '#ifdef GL_ES', '#if 0', '#ifndef NOTHING')
      .map((cond) => (kw: string, rest: (k: string) => string) => ({
        before: `${cond}\n#define L_ ${kw}\n#else\n#define L_ ${kw}\n#endif\n`,
        body: rest('L_'),
      })),
  );
  const shaderOf = ({ before, body }: { before: string; body: string }) =>
    `#version 300 es\nuniform mat4 modelMatrix, viewMatrix, projectionMatrix;\nin vec3 position;\n${before}void main() {\n  float s = 0.0;\n  ${body}\n  gl_Position = vec4(position, s);\n}\n`;

  it('property: every spelling of for, while and do is refused, on a line of the source', () => {
    fc.assert(
      fc.property(fc.constantFrom(...LOOPS), spellings, ([kw, rest], spell) => {
        const src = shaderOf(spell(kw, rest));
        const m = sourceMessages(src);
        expect(m.length, src).toBeGreaterThan(0);
        expect(m.every((x) => x.line !== null && x.line >= 1 && x.line <= src.split('\n').length)).toBe(true);
        expect(m.some((x) => /loops are not run on this page/.test(x.driver))).toBe(true);
      }),
      { numRuns: 500 },
    );
  });

  it('pasting tokens, which could spell a loop the text does not show, is refused', () => {
    const m = sourceMessages(
      shaderOf({ before: '#define CAT(a, b) a##b\n', body: 'CAT(f, or) (int i = 0; i < 3; i++) s += 1.0;' }),
    );
    expect(m.map((x) => [x.line, x.driver])).toEqual([[4, "'##' : pasting tokens together is not run on this page"]]);
  });

  it('a comment, a name that holds the word, or a word cut by a comment is no loop', () => {
    for (const body of [
      '// for each vertex, do this; while it lasts',
      '/* for (;;) */ float format = 1.0, done = 2.0, whilst = 3.0, do_ = 4.0, for1 = 5.0; s = format + done;',
      'float f = 1.0, or = 2.0; s = f/**/+or;',
    ])
      expect(sourceMessages(shaderOf({ before: '', body })), body).toEqual([]);
    // A continuation that ends a // comment: one reading makes the next line comment, another code; code wins.
    const m = sourceMessages(shaderOf({ before: '', body: '// note \\\nfor (int i = 0; i < 3; i++) s += 1.0;' }));
    expect(m.map((x) => x.driver)).toEqual(["'for' : loops are not run on this page"]);
  });
});
