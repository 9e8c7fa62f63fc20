/**
 * The class's answers to a question (src/core/practice/classAnswers.ts): judged as a
 * student's own page judges them, and shown without giving the answer away
 * until it is revealed. Expected values are worked by hand.
 */
import { describe, expect, it } from 'vitest';
import {
  BINS,
  answersCsv,
  dotsOf,
  histogram,
  judgeAnswers,
  mistakeBars,
  pictureOf,
  shownAnswers,
  type ClassAnswer,
} from '../../src/core/practice/classAnswers';
import { makeExercise } from '../../src/core/practice/exercise';

const at = Date.UTC(2026, 11, 17, 10, 0, 0);
const answer = (from: string, nickname: string, a: ClassAnswer['answer']): ClassAnswer => ({
  from,
  nickname,
  answer: a,
  at,
});

describe('a question to the class', () => {
  it('a pixel question: dots where the students put the vertex, coloured and with the right pixel only once revealed', () => {
    const ex = makeExercise('pixel', 7, 2);
    const [x, y] = ex.expected!;
    const judged = judgeAnswers(ex, [
      answer('a', 'Ada', { numbers: [x!, y!] }),
      answer('b', '', { numbers: [x! + 40, y!] }),
    ]);
    expect(judged.map((j) => j.correct)).toEqual([true, false]);
    const hidden = pictureOf(ex, judged, false, []);
    expect(hidden).toEqual({
      kind: 'dots',
      dots: [
        { at: [x, y], correct: null },
        { at: [x! + 40, y], correct: null },
      ],
      right: null,
    });
    expect(dotsOf(hidden).map((d) => d.mark)).toEqual(['given', 'given']);
    expect(dotsOf(pictureOf(ex, judged, true, [])).map((d) => d.mark)).toEqual(['right', 'wrong', 'answer']);
  });

  it('a histogram spans the answers (and, revealed, the right value) in equal bins', () => {
    // Answers 1, 2, 2, 11 over [1, 11]: bins of 1; 11 falls in the last bin. (Sorted, q1 = 1.75 and
    // q3 = 4.25 at a quarter and three quarters of the way, IQR 2.5: the outer fences, −5.75 and 11.75, keep 11 in.)
    const bins = histogram([1, 2, 2, 11]);
    expect(bins).toHaveLength(BINS);
    expect(bins[0]).toEqual({ from: 1, to: 2, count: 1 });
    expect(bins[1]!.count).toBe(2);
    expect(bins[9]).toEqual({ from: 10, to: 11, count: 1 });
    // The right value, revealed, widens the span: 1 … 21 in bins of 2.
    expect(histogram([1, 2, 2, 11], [21])[9]).toEqual({ from: 19, to: 21, count: 0 });
    // One value alone gets a bin one unit wide around it.
    expect(histogram([3]).reduce((n, b) => n + b.count, 0)).toBe(1);
    expect(histogram([3])[0]!.from).toBeCloseTo(2.5, 12);
    expect(histogram([])).toEqual([]);
  });

  it('one answer far out of the others gets a bin of its own, and the rest keep their bins', () => {
    // 1, 2, 2, 3, 1000: q1 = 2, q3 = 3, IQR 1, outer fences −1 and 6. The span is 1 … 3 in bins of 0.2:
    // 1 in the first, the two 2s in the sixth (from 2), 3 in the last; 1000 above 3.
    const bins = histogram([1, 2, 2, 3, 1000]);
    expect(bins).toHaveLength(BINS + 1);
    expect(bins.map((b) => b.count)).toEqual([1, 0, 0, 0, 0, 2, 0, 0, 0, 1, 1]);
    expect(bins[5]!.from).toBeCloseTo(2, 12);
    expect(bins[10]).toEqual({ from: 3, to: Infinity, count: 1 });
    // And below: −500 among 10, 11, 11, 12.
    const low = histogram([-500, 10, 11, 11, 12]);
    expect(low[0]).toEqual({ from: -Infinity, to: 10, count: 1 });
    expect(low.slice(1).reduce((n, b) => n + b.count, 0)).toBe(4);
    // The same answers all but one: that one is out (IQR 0), the rest one bin one unit wide.
    const same = histogram([2, 2, 2, 2, 100]);
    expect(same.at(-1)).toEqual({ from: 2.5, to: Infinity, count: 1 });
    expect(same[0]!.from).toBeCloseTo(1.5, 12);
    // The right value stays in the span even far from every answer (the class may all be wrong).
    const allWrong = histogram([5, 5, 6, 6], [500]);
    expect(allWrong).toHaveLength(BINS);
    expect(allWrong[9]!.to).toBe(500);
  });

  it('a computed vertex: one histogram per number; the right value marked only once revealed', () => {
    const ex = makeExercise('compute', 11, 2);
    const right = ex.expected!;
    const judged = judgeAnswers(ex, [
      answer('a', 'Ada', { numbers: right }),
      answer('b', 'Bo', { numbers: right.map((v) => v + 1) }),
    ]);
    const hidden = pictureOf(ex, judged, false, ['x', 'y', 'z', 'w']);
    if (hidden.kind !== 'histograms') throw new Error('a histogram');
    expect(hidden.parts).toHaveLength(right.length);
    expect(hidden.parts.every((p) => p.right === null && p.bins.reduce((n, b) => n + b.count, 0) === 2)).toBe(true);
    const shown = pictureOf(ex, judged, true, ['x', 'y', 'z', 'w']);
    if (shown.kind !== 'histograms') throw new Error('a histogram');
    expect(shown.parts.map((p) => p.right)).toEqual(right);
  });

  it('which matrix: a bar per matrix offered, the right one marked once revealed', () => {
    const ex = makeExercise('matrix', 5, 2);
    const wrong = (ex.answerIndex! + 1) % ex.options!.length;
    const judged = judgeAnswers(ex, [
      answer('a', '', { option: ex.answerIndex! }),
      answer('b', '', { option: wrong }),
      answer('c', '', { option: wrong }),
    ]);
    const p = pictureOf(ex, judged, true, []);
    if (p.kind !== 'bars') throw new Error('bars');
    expect(p.bars.map((b) => b.count)).toEqual(
      ex.options!.map((_, i) => (i === ex.answerIndex ? 1 : i === wrong ? 2 : 0)),
    );
    expect(p.bars.map((b) => b.right)).toEqual(ex.options!.map((_, i) => i === ex.answerIndex));
    const hidden = pictureOf(ex, judged, false, []);
    expect(hidden.kind === 'bars' && hidden.bars.every((b) => b.right === null)).toBe(true);
    // Before the reveal the bars are named as the student's page names the matrices, which says nothing of which is right.
    expect(hidden.kind === 'bars' && hidden.bars.map((b) => b.label)).toEqual(
      ['matrix A', 'matrix B', 'matrix C', 'matrix D'].slice(0, ex.options!.length),
    );
  });

  it('kept or clipped: a bar for kept and one per plane', () => {
    const ex = makeExercise('clipped', 3, 2);
    const judged = judgeAnswers(ex, [answer('a', '', { kept: true }), answer('b', '', { plane: 'near' })]);
    const p = pictureOf(ex, judged, false, []);
    if (p.kind !== 'bars') throw new Error('bars');
    expect(p.bars.map((b) => b.label)).toEqual([
      'kept',
      'outside left',
      'outside right',
      'outside bottom',
      'outside top',
      'outside near',
      'outside far',
      'outside behind the eye',
    ]);
    expect(p.bars.map((b) => b.count)).toEqual([1, 0, 0, 0, 0, 1, 0, 0]);
  });

  it('the CSV: a header, a row per student with the latest answer and the first, the mistake and the count, fields with commas or quotes quoted', () => {
    const ex = makeExercise('pixel', 7, 2);
    const right = ex.expected!;
    const judged = judgeAnswers(ex, [
      answer('a', 'Ada', { numbers: [1.5, 2] }),
      answer('b', 'Bo "B", Jr', { kept: true }),
      { ...answer('c', 'Cy', { numbers: right }), first: { numbers: [1.5, 2] }, tries: 3 },
    ]);
    expect(answersCsv('pixel:7:2', judged)).toBe(
      'question,nickname,answer,verdict,time,mistake,attempts,first answer,first verdict\r\n' +
        'pixel:7:2,Ada,1.5 2,wrong,2026-12-17T10:00:00.000Z,,1,1.5 2,wrong\r\n' +
        'pixel:7:2,"Bo ""B"", Jr",kept,wrong,2026-12-17T10:00:00.000Z,,1,kept,wrong\r\n' +
        `pixel:7:2,Cy,${right.join(' ')},right,2026-12-17T10:00:00.000Z,,3,1.5 2,wrong\r\n`,
    );
  });
  it('the CSV names an answer to an order question as an order, and one to a matrix question as a matrix', () => {
    const order = makeExercise('order', 3, 1);
    const matrix = makeExercise('matrix', 3, 1);
    const row = (ex: typeof order) =>
      answersCsv(`${ex.kind}:3:1`, judgeAnswers(ex, [answer('a', 'Ada', { option: 1 })])).split('\r\n')[1]!;
    expect(row(order).split(',')[2]).toBe('order B');
    expect(row(matrix).split(',')[2]).toBe('matrix B');
  });
});

describe('the class’s answers by mistake', () => {
  it('counts the right ones, each named mistake (most first) and the other wrong ones; the first answers in place of the latest on the toggle', () => {
    // An exercise that asks for NDC (found by seed): clip coordinates given there are the division left out.
    const ex = [...Array(200).keys()].map((seed) => makeExercise('compute', seed, 2)).find((e) => e.space === 'ndc')!;
    const right = ex.expected!;
    const clip = ex.trace.clip.slice(0, 3);
    const all = judgeAnswers(ex, [
      answer('a', '', { numbers: right }),
      { ...answer('b', '', { numbers: right }), first: { numbers: clip }, tries: 2 },
      answer('c', '', { numbers: clip }),
      answer('d', '', { numbers: clip }),
      answer('e', '', { numbers: [9, 9, 9] }),
    ]);
    expect(all.map((a) => a.mistake?.id ?? null)).toEqual([null, null, 'no-division', 'no-division', null]);
    expect(mistakeBars(all).map((b) => [b.label, b.count])).toEqual([
      ['right', 2],
      ['division by w missing', 2],
      ['other', 1],
    ]);
    expect(mistakeBars(shownAnswers(all, 'first')).map((b) => [b.label, b.count])).toEqual([
      ['right', 1],
      ['division by w missing', 3],
      ['other', 1],
    ]);
    expect(all[1]!.attempts).toBe(2);
  });
});
