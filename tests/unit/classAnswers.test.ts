/**
 * The class's answers to a question (src/core/classAnswers.ts): judged as a
 * student's own page judges them, and shown without giving the answer away
 * until it is revealed. Expected values are worked by hand.
 */
import { describe, expect, it } from 'vitest';
import { BINS, answersCsv, dotsOf, histogram, judgeAnswers, pictureOf, type ClassAnswer } from '../../src/core/classAnswers';
import { makeExercise } from '../../src/core/practice';

const at = Date.UTC(2026, 11, 17, 10, 0, 0);
const answer = (from: string, nickname: string, a: ClassAnswer['answer']): ClassAnswer => ({ from, nickname, answer: a, at });

describe('a question to the class', () => {
  it('a pixel question: dots where the students put the vertex, coloured and with the right pixel only once revealed', () => {
    const ex = makeExercise('pixel', 7, 2);
    const [x, y] = ex.expected!;
    const judged = judgeAnswers(ex, [answer('a', 'Ada', { numbers: [x!, y!] }), answer('b', '', { numbers: [x! + 40, y!] })]);
    expect(judged.map((j) => j.correct)).toEqual([true, false]);
    const hidden = pictureOf(ex, judged, false, []);
    expect(hidden).toEqual({ kind: 'dots', dots: [{ at: [x, y], correct: null }, { at: [x! + 40, y], correct: null }], right: null });
    expect(dotsOf(hidden).map((d) => d.mark)).toEqual(['given', 'given']);
    expect(dotsOf(pictureOf(ex, judged, true, [])).map((d) => d.mark)).toEqual(['right', 'wrong', 'answer']);
  });

  it('a histogram spans the answers (and, revealed, the right value) in equal bins', () => {
    // Answers 1, 2, 2, 11 over [1, 11]: bins of 1; 11 falls in the last bin.
    const bins = histogram([1, 2, 2, 11], [1, 2, 2, 11]);
    expect(bins).toHaveLength(BINS);
    expect(bins[0]).toEqual({ from: 1, to: 2, count: 1 });
    expect(bins[1]!.count).toBe(2);
    expect(bins[9]).toEqual({ from: 10, to: 11, count: 1 });
    // One value alone gets a bin one unit wide around it.
    expect(histogram([3], [3]).reduce((n, b) => n + b.count, 0)).toBe(1);
    expect(histogram([3], [3])[0]!.from).toBeCloseTo(2.5, 12);
    expect(histogram([], [])).toEqual([]);
  });

  it('a computed vertex: one histogram per number; the right value marked only once revealed', () => {
    const ex = makeExercise('compute', 11, 2);
    const right = ex.expected!;
    const judged = judgeAnswers(ex, [answer('a', 'Ada', { numbers: right }), answer('b', 'Bo', { numbers: right.map((v) => v + 1) })]);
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
    const judged = judgeAnswers(ex, [answer('a', '', { option: ex.answerIndex! }), answer('b', '', { option: wrong }), answer('c', '', { option: wrong })]);
    const p = pictureOf(ex, judged, true, []);
    if (p.kind !== 'bars') throw new Error('bars');
    expect(p.bars.map((b) => b.count)).toEqual(ex.options!.map((_, i) => (i === ex.answerIndex ? 1 : i === wrong ? 2 : 0)));
    expect(p.bars.map((b) => b.right)).toEqual(ex.options!.map((_, i) => i === ex.answerIndex));
    const hidden = pictureOf(ex, judged, false, []);
    expect(hidden.kind === 'bars' && hidden.bars.every((b) => b.right === null)).toBe(true);
    // Before the reveal the bars are named as the student's page names the matrices, which says nothing of which is right.
    expect(hidden.kind === 'bars' && hidden.bars.map((b) => b.label)).toEqual(['matrix A', 'matrix B', 'matrix C', 'matrix D'].slice(0, ex.options!.length));
  });

  it('kept or clipped: a bar for kept and one per plane', () => {
    const ex = makeExercise('clipped', 3, 2);
    const judged = judgeAnswers(ex, [answer('a', '', { kept: true }), answer('b', '', { plane: 'near' })]);
    const p = pictureOf(ex, judged, false, []);
    if (p.kind !== 'bars') throw new Error('bars');
    expect(p.bars.map((b) => b.label)).toEqual(['kept', 'outside left', 'outside right', 'outside bottom', 'outside top', 'outside near', 'outside far', 'outside behind the eye']);
    expect(p.bars.map((b) => b.count)).toEqual([1, 0, 0, 0, 0, 1, 0, 0]);
  });

  it('the CSV: a header, a row per student, fields with commas or quotes quoted', () => {
    const ex = makeExercise('pixel', 7, 2);
    const judged = judgeAnswers(ex, [answer('a', 'Ada', { numbers: [1.5, 2] }), answer('b', 'Bo "B", Jr', { kept: true })]);
    expect(answersCsv('pixel:7:2', judged)).toBe(
      'question,nickname,answer,verdict,time\r\n' + 'pixel:7:2,Ada,1.5 2,wrong,2026-12-17T10:00:00.000Z\r\n' + 'pixel:7:2,"Bo ""B"", Jr",kept,wrong,2026-12-17T10:00:00.000Z\r\n',
    );
  });
});
