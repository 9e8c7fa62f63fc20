/**
 * The bench's statistics (bench/feel.mjs): the median of a ratio over rounds and the 95 % interval of that median,
 * checked against order statistics worked out by hand from the binomial distribution.
 */
import { describe, expect, it } from 'vitest';
// @ts-expect-error (a JavaScript module: the bench runs on Node without a build)
import { medianInterval, roundRatio } from '../../bench/feel.mjs';

/** 1, 2, …, n in a shuffled order (the interval must not depend on it). */
const shuffled = (n: number) => Array.from({ length: n }, (_, i) => ((i * 11) % n) + 1);

describe('the 95 % interval of a median', () => {
  // P(B ≤ k − 1) ≤ 2.5 % < P(B ≤ k) for B ~ Binomial(n, ½): n = 6, k = 1 (1/64 = 1.6 %, 7/64 = 10.9 %);
  // n = 9, k = 2 (10/512 = 2.0 %, 46/512 = 9.0 %); n = 15, k = 4 (576/32768 = 1.8 %, 1941/32768 = 5.9 %);
  // n = 21, k = 6 (1.3 %, 3.9 %). The interval is the k-th value from each end.
  it.each([
    [6, [1, 6]],
    [9, [2, 8]],
    [15, [4, 12]],
    [21, [6, 16]],
  ])('of %i rounds is the k-th value from each end', (n, interval) => {
    expect(medianInterval(shuffled(n))).toEqual(interval);
  });

  it('of fewer than six rounds is the whole range (no narrower interval reaches 95 %)', () => {
    expect(medianInterval([3, 1, 2, 5, 4])).toEqual([1, 5]);
  });
});

describe('a ratio over rounds', () => {
  it('is the median of the rounds’ own ratios, with their quartiles, the interval and the count', () => {
    // Ours against the bare page round by round: ratios 1.1, 1.3, 1.2, 1.0, 1.4, 1.25, 1.15, 1.35, 1.05.
    const bare = [10, 10, 20, 20, 10, 20, 20, 10, 20];
    const ours = [11, 13, 24, 20, 14, 25, 23, 13.5, 21];
    const r: { ratio: number; quartiles: number[]; interval: number[]; rounds: number } = roundRatio(ours, bare);
    expect(r.ratio).toBe(1.2);
    expect(r.quartiles).toEqual([1.1, 1.3]);
    expect(r.interval).toEqual([1.05, 1.35]);
    expect(r.rounds).toBe(9);
  });
});
