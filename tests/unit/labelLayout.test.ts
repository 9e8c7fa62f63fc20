import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { real } from './arbitraries';
import {
  LABEL_GAP,
  TICK_GAP,
  crosses,
  layoutLabels,
  overlaps,
  type Box,
  type LabelItem,
} from '../../src/core/math/labelLayout';

const BOUNDS: Box = { left: 0, top: 0, right: 300, bottom: 200 };
const item = (x: number, y: number, priority = 1, more: Partial<LabelItem> = {}): LabelItem => ({
  x,
  y,
  width: 40,
  height: 16,
  cx: 0.5,
  cy: 0.5,
  priority,
  ...more,
});
const boxOf = (it: LabelItem, p: { left: number; top: number }): Box => ({
  left: p.left,
  top: p.top,
  right: p.left + it.width,
  bottom: p.top + it.height,
});

describe('label layout', () => {
  it('leaves a label that collides with nothing at its preferred place (hand calculation)', () => {
    // Centred on (100, 50): the box from (80, 42) to (120, 58).
    const [p] = layoutLabels([item(100, 50)], [], BOUNDS);
    expect(p).toEqual({ visible: true, left: 80, top: 42 });
  });

  it('honours the preferred side: center (0, 0.5) puts the box right of the anchor', () => {
    const [p] = layoutLabels([item(100, 50, 1, { cx: 0, cy: 0.5 })], [], BOUNDS);
    expect(p).toEqual({ visible: true, left: 100, top: 42 });
  });

  it('moves the lesser of two labels on one anchor beside the other (hand calculation)', () => {
    // The first keeps (80, 42)–(120, 58); the second's first free candidate is right of the anchor: left = 100 + 4, top = 50 − 8.
    // That box (104…144) overlaps the first (…120), so it goes to the left: 100 − 40 − 4 = 56 … 96, which overlaps too;
    // above: (80, 50 − 16 − 4 = 30) … 46 is within the gap of 42; below: (80, 54) overlaps. Above right: (104, 30)–(144, 46):
    // 46 + gap 2 > 42, overlaps. Then the second ring: right at 100 + 4 + 20 = 124: clear.
    const [a, b] = layoutLabels([item(100, 50, 2), item(100, 50, 1)], [], BOUNDS);
    expect(a).toEqual({ visible: true, left: 80, top: 42 });
    expect(b).toEqual({ visible: true, left: 124, top: 42 });
  });

  it('the higher priority wins, whatever the order of the items', () => {
    const [low, high] = layoutLabels([item(100, 50, 1), item(100, 50, 5)], [], BOUNDS);
    expect(high).toEqual({ visible: true, left: 80, top: 42 });
    expect(low!.left).not.toBe(80);
  });

  it("ticks' numbers crowded along an axis: every other one gives way; spaced, all stay (hand calculation)", () => {
    // Three numbers 40 × 16 centred at x = 50, 94, 138: boxes 30–70, 74–114, 118–158, 4 px apart, less than
    // TICK_GAP · 16 = 8: the second gives way; the third is 48 px from the first. At 60 px apart (20 px gaps) all three stay.
    const tick = (x: number) => item(x, 100, 55, { stay: true });
    expect(TICK_GAP * 16).toBe(8);
    expect(layoutLabels([tick(50), tick(94), tick(138)], [], BOUNDS).map((p) => p.visible)).toEqual([
      true,
      false,
      true,
    ]);
    expect(layoutLabels([tick(50), tick(110), tick(170)], [], BOUNDS).map((p) => p.visible)).toEqual([
      true,
      true,
      true,
    ]);
    // Other labels keep the ordinary gap from a number: a point's name 4 px from it stays.
    const [n, name] = layoutLabels([tick(50), item(94, 100, 10, { stay: false })], [], BOUNDS);
    expect(n!.visible).toBe(true);
    expect(name).toEqual({ visible: true, left: 74, top: 92 });
  });

  it('pushes a label at the edge inside the bounds', () => {
    const [p] = layoutLabels([item(299, 199)], [], BOUNDS);
    expect(p).toEqual({ visible: true, left: 300 - LABEL_GAP - 40, top: 200 - LABEL_GAP - 16 });
  });

  it('hides a label whose anchor is outside the drawing, or that has nowhere to go', () => {
    expect(layoutLabels([item(400, 50)], [], BOUNDS)[0]!.visible).toBe(false);
    expect(layoutLabels([item(100, 50)], [], BOUNDS, 8)[0]!.visible).toBe(true);
    // A drawing just large enough for one label: the second gives way.
    const tiny: Box = { left: 0, top: 0, right: 46, bottom: 22 };
    const [a, b] = layoutLabels([item(23, 11, 2), item(23, 11, 1)], [], tiny);
    expect([a!.visible, b!.visible]).toEqual([true, false]);
  });

  it('keeps a fixed marker where it is and keeps the others off it', () => {
    const marker = item(100, 50, 0, { width: 16, height: 16, fixed: true });
    const [m, l] = layoutLabels([marker, item(100, 50, 9)], [], BOUNDS);
    expect(m).toEqual({ visible: true, left: 92, top: 42 });
    expect(overlaps(boxOf(marker, m!), boxOf(item(100, 50), l!))).toBe(false);
  });

  it('keeps off obstacles (a title, a control)', () => {
    const title: Box = { left: 0, top: 0, right: 200, bottom: 30 };
    const [p] = layoutLabels([item(100, 20)], [title], BOUNDS);
    expect(p!.visible).toBe(true);
    expect(p!.top).toBeGreaterThanOrEqual(30 + LABEL_GAP);
  });

  it('property: no two shown labels overlap, none overlaps an obstacle, all lie inside the bounds', () => {
    const anItem = fc.record({
      x: real(-20, 320),
      y: real(-20, 220),
      width: real(4, 120),
      height: real(8, 30),
      cx: real(-0.5, 1.5),
      cy: real(-0.5, 1.5),
      priority: fc.integer({ min: 0, max: 5 }),
    });
    const obstacle = fc
      .record({ left: real(0, 250), top: real(0, 150) })
      .map((o) => ({ ...o, right: o.left + 50, bottom: o.top + 20 }));
    fc.assert(
      fc.property(fc.array(anItem, { maxLength: 30 }), fc.array(obstacle, { maxLength: 3 }), (items, obstacles) => {
        const out = layoutLabels(items, obstacles, BOUNDS);
        const shown = out.flatMap((p, i) => (p.visible ? [boxOf(items[i]!, p)] : []));
        for (const b of shown) {
          expect(b.left).toBeGreaterThanOrEqual(BOUNDS.left);
          expect(b.top).toBeGreaterThanOrEqual(BOUNDS.top);
          expect(b.right).toBeLessThanOrEqual(BOUNDS.right);
          expect(b.bottom).toBeLessThanOrEqual(BOUNDS.bottom);
          for (const o of obstacles) expect(overlaps(b, o)).toBe(false);
        }
        for (let i = 0; i < shown.length; i++)
          for (let j = i + 1; j < shown.length; j++) expect(overlaps(shown[i]!, shown[j]!)).toBe(false);
      }),
      { numRuns: 300 },
    );
  });

  it('property: the first label of the highest priority whose anchor is inside is always shown', () => {
    fc.assert(
      fc.property(fc.array(fc.tuple(real(10, 290), real(10, 190)), { minLength: 1, maxLength: 20 }), (pts) => {
        const items = pts.map(([x, y], i) => item(x, y, i === 0 ? 10 : 1));
        expect(layoutLabels(items, [], BOUNDS)[0]!.visible).toBe(true);
      }),
    );
  });
});

describe('labels that keep clear of lines', () => {
  const box: Box = { left: 10, top: 10, right: 20, bottom: 20 };
  it.each([
    ['through the middle', { x1: 0, y1: 15, x2: 30, y2: 15 }, true],
    ['ending inside', { x1: 0, y1: 0, x2: 15, y2: 15 }, true],
    ['lying inside', { x1: 12, y1: 12, x2: 18, y2: 18 }, true],
    ['along the top side', { x1: 0, y1: 10, x2: 30, y2: 10 }, true],
    ['above it', { x1: 0, y1: 5, x2: 30, y2: 5 }, false],
    ['stopping short of it', { x1: 0, y1: 15, x2: 9, y2: 15 }, false],
    // The line y = x − 15 passes (20, 5) and (25, 10): below and right of the corner (20, 10), never inside.
    ['past a corner', { x1: 15, y1: 0, x2: 35, y2: 20 }, false],
    ['vertical, beside it', { x1: 25, y1: 0, x2: 25, y2: 30 }, false],
  ])('a segment %s: crosses is %s', (_, segment, expected) => {
    expect(crosses(segment, box)).toBe(expected);
  });

  // A horizontal line through the anchor (100, 50) crosses the label's preferred box, (80, 42)–(120, 58).
  const line = [{ x1: 0, y1: 50, x2: 300, y2: 50 }];
  it('a label that keeps clear takes the first place the line does not cross: above the anchor', () => {
    const it1 = item(100, 50, 1, { clearOfLines: true });
    const [p] = layoutLabels([it1], [], BOUNDS, 8, line);
    // Right (104, 42) and left (56, 42) are centred on the line too; above is (80, 50 − 16 − 4) = (80, 30), whose box
    // ends at y = 46, 4 px above the line (more than LABEL_GAP).
    expect(p).toEqual({ visible: true, left: 80, top: 30 });
  });
  it('a label that does not keep clear stays at its preferred place across the line', () => {
    expect(layoutLabels([item(100, 50)], [], BOUNDS, 8, line)[0]).toEqual({ visible: true, left: 80, top: 42 });
  });
  it('with every place crossed, a label that keeps clear still shows, at its preferred place', () => {
    // Lines every 6 px from y = 0 to 200 cross every candidate box (each 16 px tall).
    const grid = Array.from({ length: 35 }, (_, k) => ({ x1: 0, y1: 6 * k, x2: 300, y2: 6 * k }));
    const [p] = layoutLabels([item(100, 50, 1, { clearOfLines: true })], [], BOUNDS, 8, grid);
    expect(p).toEqual({ visible: true, left: 80, top: 42 });
  });
  it('keeping clear of lines never puts a label on another', () => {
    // The higher label holds (80, 30)–(120, 46), the place above the anchor; the lower one, clear of the line, goes
    // below: (80, 54)–(120, 70).
    const high = item(100, 38, 5);
    const low = item(100, 50, 1, { clearOfLines: true });
    const [h, l] = layoutLabels([high, low], [], BOUNDS, 8, line);
    expect(h).toEqual({ visible: true, left: 80, top: 30 });
    expect(l).toEqual({ visible: true, left: 80, top: 54 });
    expect(overlaps(boxOf(high, h!), boxOf(low, l!), LABEL_GAP)).toBe(false);
  });
});
