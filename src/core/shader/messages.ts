/**
 * What is wrong with a vertex shader, in a student's words: the checks made
 * before the driver sees a source (its size, its text, loops), and the
 * driver's compile and link log told message by message, each on the
 * student's own line.
 */
import { MAX_SHADER_BYTES, shaderMessageText, type ShaderMessage } from './source';

/** Why a source cannot be run, before the driver sees it (null: it may be compiled). */
export function shaderSourceProblem(source: unknown): string | null {
  if (typeof source !== 'string') return 'The shader must be text.';
  const bytes = new TextEncoder().encode(source).length;
  if (bytes > MAX_SHADER_BYTES) return `The shader is ${bytes} bytes; it may have ${MAX_SHADER_BYTES} at most (16 kB).`;
  // (Control characters other than tab and line breaks are never GLSL; a link could carry them.)
  for (const ch of source) {
    const code = ch.charCodeAt(0);
    if ((code < 32 && ch !== '\t' && ch !== '\n' && ch !== '\r') || code === 127)
      return `The shader holds a control character (code ${code}), which GLSL does not allow.`;
  }
  return null;
}

/**
 * What stops a source before the driver sees it, each on its line: its size
 * or text (shaderSourceProblem), and loops. A loop is refused because one
 * that runs too long stalls the GPU, and with it every view of the page; a
 * vertex shader for gl_Position needs none, and without loops the work per
 * vertex is bounded by the source's length.
 *
 * The rule holds for what the compiler reads, whatever its preprocessor
 * does: see `loopTokens`.
 */
export function sourceMessages(source: unknown): ShaderMessage[] {
  const problem = shaderSourceProblem(source);
  if (problem !== null) return [{ line: null, driver: problem, explanation: null }];
  const text = source as string;
  const lineOf = (at: number) => text.slice(0, at).split('\n').length;
  return loopTokens(text).map(({ token, at }) =>
    token === '##'
      ? {
          line: lineOf(at),
          driver: "'##' : pasting tokens together is not run on this page",
          explanation:
            'A pasted token can spell a loop that the text does not show, so this page runs shaders without ##; gl_Position needs none.',
        }
      : {
          line: lineOf(at),
          driver: `'${token}' : loops are not run on this page`,
          explanation:
            'A loop that runs too long would stall the GPU, and every view with it, so this page runs shaders without ' +
            'loops; gl_Position needs none.',
        },
  );
}

/** The keywords that begin a loop in GLSL ES 3.00. */
const LOOP_WORDS = new Set(['for', 'while', 'do']);

/**
 * Where the source holds a loop's keyword, or `##`, in any way a compiler may
 * read it (`at`: the index in the source). Macros only copy tokens, so every
 * token of the shader the compiler compiles is a token of the source's own
 * text once its line continuations are joined and its comments are removed,
 * in a #define's body or an #if's branch as much as in main(): those are
 * read as code too, all of them, whether or not the preprocessor keeps them.
 * The one way to make a token the text does not hold, pasting (##), is
 * refused. The spec joins continuations before it removes comments; a
 * driver that did it the other way round would read another text, so both
 * orders are read, and a keyword in either is refused.
 */
export function loopTokens(source: string): { token: string; at: number }[] {
  const found = new Map<number, string>();
  for (const reading of [withoutComments(joined(source)), joined(withoutComments(source))])
    for (const m of reading.text.matchAll(/##|[A-Za-z0-9_]+/g)) {
      const token = m[0];
      if (token === '##' || LOOP_WORDS.has(token)) found.set(reading.from[m.index]!, token);
    }
  return [...found].sort((x, y) => x[0] - y[0]).map(([at, token]) => ({ token, at }));
}

/** A text read from the source, with the source's index of each of its characters. */
interface Reading {
  text: string;
  from: number[];
}

const readingOf = (r: string | Reading): Reading =>
  typeof r === 'string' ? { text: r, from: Array.from({ length: r.length }, (_, i) => i) } : r;

/** The text with its line continuations joined: each backslash right before a line break goes, with the break. */
function joined(r: string | Reading): Reading {
  const { text, from } = readingOf(r);
  const keep: number[] = [];
  for (let i = 0; i < text.length; i++) {
    if (text[i] === '\\') {
      // (A line break is \n, \r\n or a lone \r: a driver may take either of the last two.)
      const end = text[i + 1] === '\n' ? 1 : text[i + 1] === '\r' ? (text[i + 2] === '\n' ? 2 : 1) : 0;
      if (end) {
        i += end;
        continue;
      }
    }
    keep.push(i);
  }
  return { text: keep.map((i) => text[i]).join(''), from: keep.map((i) => from[i]!) };
}

/** The text with each comment's characters made spaces, its line breaks kept (so that lines keep their numbers). */
function withoutComments(r: string | Reading): Reading {
  const { text, from } = readingOf(r);
  // (A // comment ends at \r too: where a driver takes \r for a line break, the next line is code.)
  return { text: text.replace(/\/\*[\s\S]*?(\*\/|$)|\/\/[^\n\r]*/g, (c) => c.replace(/[^\n]/g, ' ')), from };
}

/** Whether the source assigns to gl_Position anywhere (comments left out). */
export const writesGlPosition = (source: string): boolean =>
  /\bgl_Position\s*(?:\.\s*[xyzw]+\s*)?(?:[-+*/]?=)(?!=)/.test(withoutComments(source).text);

/**
 * The driver's compile or link log, message by message, each with what it
 * means where that is known. The drivers the page meets (ANGLE's translator
 * behind Chromium, Firefox and WebKit) write `ERROR: 0:<line>: '<token>' : <message>`.
 * A shader that never writes gl_Position compiles; its link fails (the page
 * captures gl_Position), and that is told on the line of main().
 */
export function explainShaderLog(log: string, source: string): ShaderMessage[] {
  const out: ShaderMessage[] = [];
  for (const raw of log.split('\n')) {
    const text = raw.trim();
    if (!text) continue;
    const m = /^(?:ERROR|WARNING):\s*(-?\d+):(-?\d+):\s*(.*)$/.exec(text);
    const line = m && Number(m[2]) > 0 ? Number(m[2]) : null;
    const driver = m ? m[3]! : text;
    out.push({ line, driver, explanation: null });
  }
  // Each line told once, by the most telling rule any of its messages matches.
  const byLine = new Map<number | null, ShaderMessage[]>();
  for (const msg of out) byLine.set(msg.line, [...(byLine.get(msg.line) ?? []), msg]);
  for (const [line, msgs] of byLine) {
    for (const rule of RULES) {
      const hit = msgs.find((msg) => rule.test.test(msg.driver));
      if (!hit) continue;
      hit.explanation = rule.say(/^'([^']*)'/.exec(hit.driver)?.[1] ?? '', line);
      break;
    }
  }
  // A link message has no line: one about gl_Position is put on the line of main().
  for (const msg of out) if (msg.line === null && /gl_Position/.test(msg.driver)) msg.line = mainLine(source);
  return out;
}

/** The line of `void main`, for a message about the whole of main(). */
const mainLine = (source: string): number | null => {
  const i = withoutComments(source).text.search(/\bvoid\s+main\s*\(/);
  return i < 0 ? null : source.slice(0, i).split('\n').length;
};

/**
 * What a driver's message means, most telling first: where one line has
 * several messages (a vec3 given to gl_Position is a "dimension mismatch"
 * and a "cannot convert"), the line is told by the first rule any of them matches.
 */
const RULES: readonly { test: RegExp; say(quoted: string, line: number | null): string }[] = [
  {
    test: /undeclared identifier/,
    say: (q) =>
      `“${q}” is not declared: check its spelling. The shader has modelMatrix, viewMatrix, projectionMatrix and ` +
      `position; a name of your own needs a declaration first, such as vec4 ${q || 'p'} = …;`,
  },
  {
    // (Chromium's ANGLE names gl_Position's type 'out highp …', Firefox's and WebKit's 'Position highp …'.)
    test: /from '[^']*3-component vector of float' to '[^']*4-component vector of float'/,
    say: () =>
      'gl_Position is a vec4 (x, y, z, w), and this is a vec3: give it its w, vec4(position, 1.0) for a point.',
  },
  {
    test: /wrong operand types.*3-component/,
    say: () => 'A mat4 multiplies a vec4, not a vec3: make the point four long first, vec4(position, 1.0).',
  },
  {
    test: /wrong operand types.*'(?:const )?int'/,
    say: () => 'GLSL does not mix whole numbers and floats: write 2.0, not 2.',
  },
  {
    test: /Transform feedback varying gl_Position does not exist/,
    say: () =>
      'gl_Position is never written: main() must set it (gl_Position = …;), or the GPU has no position for the vertex.',
  },
  {
    test: /Missing main/,
    say: () => 'There is no main(): a vertex shader runs its void main() { … } for each vertex.',
  },
  {
    test: /'(?:attribute|varying)' : Illegal use of reserved word/,
    say: (q) => `GLSL ES 3.00 has no ${q}: an input of the vertex is “in”, an output to the fragment shader “out”.`,
  },
  {
    test: /no matching overloaded function found/,
    say: (q) =>
      `${q}() does not take these arguments here (or does not exist in GLSL ES 3.00): check its name and its arguments' types.`,
  },
  {
    test: /dimension mismatch|cannot convert from/,
    say: () => 'The two sides have different types: a mat4 times a vec4 is a vec4, and gl_Position takes a vec4.',
  },
  {
    test: /syntax error/,
    say: (_q, line) =>
      line && line > 1
        ? `GLSL could not read this line: often a ; missing at the end of the line before (line ${line - 1}), or a bracket left open.`
        : 'GLSL could not read this line: a ; or a bracket may be missing.',
  },
];

/** Everything wrong with a source: the checks before the driver, then what `compile` (the driver's log, '' when it links) says. */
export function messagesOf(source: unknown, compile: (source: string) => string): ShaderMessage[] {
  const before = sourceMessages(source);
  if (before.length) return before;
  const log = compile(source as string);
  return log ? explainShaderLog(log, source as string) : [];
}

/**
 * A shader's messages as one text (null: none), as a link's notice or a
 * problem of the document gives it: each line's, ours first where we have
 * words for it, then the driver's.
 */
export function messagesText(messages: readonly ShaderMessage[]): string | null {
  if (messages.length === 0) return null;
  const told = [...messages].sort(
    (a, b) => (a.line ?? 0) - (b.line ?? 0) || Number(!a.explanation) - Number(!b.explanation),
  );
  const text = told.map((m) => `${m.line !== null ? `line ${m.line}: ` : ''}${shaderMessageText(m)}`);
  return `The vertex shader cannot run: ${text.join('; ')}.`;
}
