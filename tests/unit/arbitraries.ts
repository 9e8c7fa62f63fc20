import fc from 'fast-check';

/**
 * A number in [min, max] for a property test, nine draws in ten spread evenly over the range. fast-check's
 * `fc.double` draws evenly over the doubles themselves, and most doubles are tiny: nine in ten of its draws in
 * [−5, 5] are under 10⁻⁶ in size, so a property over them checks the near-zero case and little else (a sign flipped
 * in a product of two such numbers stays hidden). The tenth draw is fc.double's, with its edge cases (0, −0, the
 * ends, the tiny numbers).
 */
export function real(min: number, max: number): fc.Arbitrary<number> {
  const STEPS = 2 ** 30;
  const even = fc.integer({ min: 0, max: STEPS }).map((n) => (n === STEPS ? max : min + ((max - min) * n) / STEPS));
  return fc.oneof({ arbitrary: even, weight: 9 }, { arbitrary: fc.double({ min, max, noNaN: true }), weight: 1 });
}
