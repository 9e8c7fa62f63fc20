/**
 * A question to a live class: the class's answers to one practice
 * exercise, judged as a student's own page judges them (`checkAnswer`), and
 * what the teacher's screen shows of them: the pixels clicked as dots, the
 * numbers computed as a histogram, the choices (which matrix, which plane)
 * as bars, and the answers by verdict and mistake (mistakeBars). Until
 * the teacher reveals the answer no picture marks which value or choice is
 * right: the projector is in front of the class. The bars by mistake say
 * how many are right and which mistakes the class makes, without names.
 */
import { matrixLetter, PLANE_NAMES, type Exercise, type PlaneName } from './exercise';
import type { NamedMistake } from './verdict';
import { answerParts, checkAnswer, type Answer } from './check';
import type { MistakeId } from './mistakeRules';

/** The kinds a class may be asked (a set-up's answer is the student's whole scene; a shader's output is not sent). */
export const CLASS_KINDS = [
  'pixel',
  'compute',
  'depth',
  'clipped',
  'matrix',
  'repair',
  'setup',
  'after-step',
  'order',
  'stack',
] as const;

/** One student's latest answer, as the server passed it on, with the first (server/classroom.mjs). */
export interface ClassAnswer {
  /** The student (the same student answering again replaces the latest answer; the first stays). */
  from: string;
  nickname: string;
  answer: Answer;
  /** ms since the epoch, when the server kept it. */
  at: number;
  /** The student's first answer to the question (the latest, when not told). */
  first?: Answer;
  /** How many answers the student sent (1, when not told). */
  tries?: number;
}

/** An answer's verdict: right or not, and the mistake it matches (its id and few words; null: none named). */
export interface Judged {
  answer: Answer;
  correct: boolean;
  message: string;
  mistake: NamedMistake | null;
}

export interface JudgedAnswer extends ClassAnswer, Judged {
  attempts: number;
  /** The first answer, judged as the latest is. */
  firstJudged: Judged;
}

/** One answer judged as the student's own page judged it (checkAnswer, with the library of mistakes). */
const judged = (ex: Exercise, answer: Answer): Judged => {
  const v = checkAnswer(ex, answer);
  return { answer, correct: v.correct, message: v.message, mistake: v.mistake };
};

/** Each answer with its verdict, the first's too. */
export function judgeAnswers(ex: Exercise, answers: readonly ClassAnswer[]): JudgedAnswer[] {
  return answers.map((a) => ({
    ...a,
    ...judged(ex, a.answer),
    attempts: a.tries ?? 1,
    firstJudged: judged(ex, a.first ?? a.answer),
  }));
}

/** The answers as the projector shows them: each student's latest, or each one's first in its place. */
export function shownAnswers(all: readonly JudgedAnswer[], which: 'latest' | 'first'): JudgedAnswer[] {
  return which === 'latest' ? [...all] : all.map((a) => ({ ...a, ...a.firstJudged }));
}

/**
 * The class's answers by verdict and mistake, without names: how many are
 * right, how many make each named mistake (most first), how many are wrong
 * in another way. "12 right · 7 division by w missing · 4 other".
 */
export function mistakeBars(
  all: readonly Judged[],
): { label: string; count: number; mistake: MistakeId | null; right: boolean }[] {
  const right = all.filter((a) => a.correct).length;
  const named = new Map<MistakeId, { label: string; count: number }>();
  let other = 0;
  for (const a of all) {
    if (a.correct) continue;
    if (!a.mistake) {
      other++;
      continue;
    }
    const m = named.get(a.mistake.id) ?? { label: a.mistake.name, count: 0 };
    m.count++;
    named.set(a.mistake.id, m);
  }
  const bars = [...named]
    .sort((x, y) => y[1].count - x[1].count)
    .map(([mistake, m]) => ({ label: m.label, count: m.count, mistake, right: false }));
  return [
    { label: 'right', count: right, mistake: null, right: true },
    ...bars,
    ...(other ? [{ label: 'other', count: other, mistake: null, right: false }] : []),
  ];
}

/** A bin of a histogram: the values from `from` (included) to `to`, and how many answers gave one. */
export interface Bin {
  from: number;
  to: number;
  count: number;
}

export type AnswerPicture =
  /** pixel: where each student put the vertex (window x, y), and, revealed, whether it is right and the right pixel. */
  | { kind: 'dots'; dots: { at: [number, number]; correct: boolean | null }[]; right: [number, number] | null }
  /** compute, depth: per number asked, a histogram of the answers; revealed, the right value (and the bins within its tolerance). */
  | { kind: 'histograms'; parts: { name: string; bins: Bin[]; right: number | null }[] }
  /** clipped, matrix, repair: how many chose each; revealed, which are right. */
  | { kind: 'bars'; bars: { label: string; count: number; right: boolean | null }[] };

/** A dot in the screen view: a pixel a student gave (its verdict once revealed), or the right pixel. */
export interface AnswerDot {
  at: readonly [number, number];
  /** `shown`: the one answer the teacher shows the class (a ring of its own, drawn on top). */
  mark: 'given' | 'right' | 'wrong' | 'answer' | 'shown';
}

/** The dots of a pixel question's picture. */
export function dotsOf(p: AnswerPicture): AnswerDot[] {
  if (p.kind !== 'dots') return [];
  const given: AnswerDot[] = p.dots.map((d) => ({
    at: d.at,
    mark: d.correct === null ? 'given' : d.correct ? 'right' : 'wrong',
  }));
  return p.right ? [...given, { at: p.right, mark: 'answer' }] : given;
}

/**
 * An answer's id as `pipeline.classroom.answers()` gives it, for `show(id)`:
 * opaque (a 53-bit hash of the student's key, cyrb53, in base 36), so that
 * the key, which the server files a student's answers under, stays the page's.
 */
export function answerId(from: string): string {
  let h1 = 0xdeadbeef,
    h2 = 0x41c6ce57;
  for (let i = 0; i < from.length; i++) {
    const c = from.charCodeAt(i);
    h1 = Math.imul(h1 ^ c, 2654435761);
    h2 = Math.imul(h2 ^ c, 1597334677);
  }
  h1 = Math.imul(h1 ^ (h1 >>> 16), 2246822507) ^ Math.imul(h2 ^ (h2 >>> 13), 3266489909);
  h2 = Math.imul(h2 ^ (h2 >>> 16), 2246822507) ^ Math.imul(h1 ^ (h1 >>> 13), 3266489909);
  return `a${(4294967296 * (2097151 & h2) + (h1 >>> 0)).toString(36)}`;
}

/** The one answer the teacher shows the class, as a dot when it is a pixel (none otherwise). */
export const shownDots = (ex: Pick<Exercise, 'kind'>, a: Answer): AnswerDot[] =>
  ex.kind === 'pixel' && 'numbers' in a && a.numbers.length === 2 && a.numbers.every(Number.isFinite)
    ? [{ at: [a.numbers[0]!, a.numbers[1]!], mark: 'shown' }]
    : [];

/**
 * One answer as the class reads it when the teacher shows it: each number
 * with its name and unit (`x = 412 px, y = 230 px`), the choice in words.
 * `num` writes a number.
 */
export function answerInWords(ex: Pick<Exercise, 'kind' | 'space'>, a: Answer, num: (x: number) => string): string {
  if ('numbers' in a) {
    const parts = answerParts(ex);
    return a.numbers
      .map((x, i) => `${parts[i] ? `${parts[i].name} = ` : ''}${num(x)}${parts[i]?.unit ? ` ${parts[i].unit}` : ''}`)
      .join(', ');
  }
  if ('kept' in a) return 'kept: inside the view volume';
  if ('plane' in a)
    return a.plane === 'behind the eye' ? 'clipped: behind the eye' : `clipped: outside the ${a.plane} plane`;
  if ('params' in a) return 'a scene: the views show it';
  return answerText(ex.kind, a, num);
}

/** How many bins a histogram has. */
export const BINS = 10;

/**
 * What the teacher's screen shows of the answers. A histogram spans the
 * answers given (and, revealed, the right value), in BINS equal bins; an
 * answer far out of the others gets a bin of its own (see histogram).
 */
export function pictureOf(
  ex: Exercise,
  judged: readonly JudgedAnswer[],
  revealed: boolean,
  partNames: readonly string[],
): AnswerPicture {
  if (ex.kind === 'pixel') {
    const dots = judged.flatMap((j) =>
      'numbers' in j.answer && j.answer.numbers.length >= 2
        ? [
            {
              at: [j.answer.numbers[0]!, j.answer.numbers[1]!] as [number, number],
              correct: revealed ? j.correct : null,
            },
          ]
        : [],
    );
    return { kind: 'dots', dots, right: revealed ? [ex.expected![0]!, ex.expected![1]!] : null };
  }
  if (ex.kind === 'compute' || ex.kind === 'depth' || ex.kind === 'after-step' || ex.kind === 'stack') {
    const parts = ex.expected!.map((right, k) => {
      const values = judged.flatMap((j) =>
        'numbers' in j.answer && Number.isFinite(j.answer.numbers[k]) ? [j.answer.numbers[k]!] : [],
      );
      return {
        name: partNames[k] ?? `#${k + 1}`,
        bins: histogram(values, revealed ? [right] : []),
        right: revealed ? right : null,
      };
    });
    return { kind: 'histograms', parts };
  }
  const count = (pick: (a: Answer) => boolean) => judged.filter((j) => pick(j.answer)).length;
  if (ex.kind === 'clipped') {
    const planes: (PlaneName | 'kept')[] = ['kept', ...PLANE_NAMES];
    const right = (p: PlaneName | 'kept') => (p === 'kept' ? ex.planes!.length === 0 : ex.planes!.includes(p));
    return {
      kind: 'bars',
      bars: planes.map((p) => ({
        label: p === 'kept' ? 'kept' : `outside ${p}`,
        count: count((a) => (p === 'kept' ? 'kept' in a : 'plane' in a && a.plane === p)),
        right: revealed ? right(p) : null,
      })),
    };
  }
  if (ex.kind === 'matrix' || ex.kind === 'order') {
    // (As the student's page names them, A to D: a matrix's own label says what is wrong with it, so it shows only once revealed.)
    return {
      kind: 'bars',
      bars: ex.options!.map((o, i) => ({
        label:
          ex.kind === 'order'
            ? `order ${matrixLetter(i)}: ${o.label}`
            : `matrix ${matrixLetter(i)}${revealed ? ` (${o.label})` : ''}`,
        count: count((a) => 'option' in a && a.option === i),
        right: revealed ? i === ex.answerIndex : null,
      })),
    };
  }
  // repair, setup: right or not (the bars say how many found it; which are right shows once revealed).
  const right = judged.filter((j) => j.correct).length;
  const [done, undone] = ex.kind === 'setup' ? ['set up', 'not set up'] : ['repaired', 'not repaired'];
  return {
    kind: 'bars',
    bars: [
      {
        label: revealed ? done : 'answered',
        count: revealed ? right : judged.length,
        right: revealed ? true : null,
      },
      ...(revealed ? [{ label: undone, count: judged.length - right, right: false }] : []),
    ],
  };
}

/** The value at fraction p of the sorted values (0: the least, 1: the greatest), between neighbours linearly. */
function quantile(sorted: readonly number[], p: number): number {
  const i = p * (sorted.length - 1),
    k = Math.floor(i);
  return k + 1 < sorted.length ? sorted[k]! + (i - k) * (sorted[k + 1]! - sorted[k]!) : sorted[k]!;
}

/**
 * BINS equal bins over the span of the answers `values` and of `keep` (the
 * right value, once revealed; one unit wide around a single value), with the
 * answers counted in them. From four answers on, one far out
 * does not squeeze the rest into one bin: an answer beyond Tukey's outer
 * fences (q1 − 3·IQR, q3 + 3·IQR of the answers) leaves the span and is
 * counted in a bin of its own, below (`from` −∞) or above (`to` +∞).
 */
export function histogram(values: readonly number[], keep: readonly number[] = []): Bin[] {
  let low = -Infinity,
    high = Infinity;
  if (values.length >= 4) {
    const sorted = [...values].sort((a, b) => a - b);
    const q1 = quantile(sorted, 0.25),
      q3 = quantile(sorted, 0.75);
    low = q1 - 3 * (q3 - q1);
    high = q3 + 3 * (q3 - q1);
  }
  const inside = [...values.filter((x) => x >= low && x <= high), ...keep];
  if (inside.length === 0) return [];
  let lo = Math.min(...inside),
    hi = Math.max(...inside);
  if (hi - lo < 1e-9) {
    lo -= 0.5;
    hi += 0.5;
  }
  const w = (hi - lo) / BINS;
  const bins = Array.from({ length: BINS }, (_, i) => ({ from: lo + i * w, to: lo + (i + 1) * w, count: 0 }));
  const below = { from: -Infinity, to: lo, count: 0 },
    above = { from: hi, to: Infinity, count: 0 };
  for (const x of values) {
    // (Outside the span is beyond a fence: the span holds every answer within them.)
    if (x < lo) below.count++;
    else if (x > hi) above.count++;
    else bins[Math.min(BINS - 1, Math.max(0, Math.floor((x - lo) / w)))]!.count++;
  }
  return [...(below.count ? [below] : []), ...bins, ...(above.count ? [above] : [])];
}

/**
 * The answers to the exercise `question` (its id, `kind:seed:level`) as CSV (RFC 4180: fields with a comma, a quote
 * or a line break are quoted): one row per student, the latest answer and the first.
 */
export function answersCsv(question: string, judged: readonly JudgedAnswer[]): string {
  const kind = question.split(':')[0] as Exercise['kind'];
  const field = (s: string) => (/[",\r\n]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s);
  const verdict = (j: Judged) => (j.correct ? 'right' : 'wrong');
  const rows = judged.map((j) =>
    [
      question,
      j.nickname,
      answerText(kind, j.answer),
      verdict(j),
      new Date(j.at).toISOString(),
      j.mistake?.id ?? '',
      String(j.attempts),
      answerText(kind, j.firstJudged.answer),
      verdict(j.firstJudged),
    ]
      .map(field)
      .join(','),
  );
  return `${['question,nickname,answer,verdict,time,mistake,attempts,first answer,first verdict', ...rows].join('\r\n')}\r\n`;
}

/**
 * An answer to an exercise of `kind` in words and numbers, as the CSV
 * (numbers in full) and the names list (`num` rounds them) show it.
 */
export function answerText(kind: Exercise['kind'], a: Answer, num: (x: number) => string = String): string {
  if ('numbers' in a) return a.numbers.map(num).join(' ');
  if ('kept' in a) return 'kept';
  if ('plane' in a) return `outside ${a.plane}`;
  if ('option' in a) return `${kind === 'order' ? 'order' : 'matrix'} ${matrixLetter(a.option)}`;
  if ('matrix' in a) return a.matrix.map((r) => r.join(' ')).join(' / ');
  return 'a scene';
}
