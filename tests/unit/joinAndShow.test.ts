/**
 * The page's side of a class in a room: where students join when the
 * teacher's page is on this computer (src/ui/classroom/joinAddress.ts), and
 * the one answer the teacher shows (src/core/practice/classAnswers.ts: its words, its
 * dot, the entries' opaque ids). Expected values are written out by hand.
 */
import { describe, expect, it } from 'vitest';
import { addressesOf, joinLink, joinPageOf, onLoopback } from '../../src/ui/classroom/joinAddress';
import { answerId, answerInWords, judgeAnswers, pictureOf, shownDots } from '../../src/core/practice/classAnswers';
import { makeExercise } from '../../src/core/practice/exercise';

describe('where students join', () => {
  it('a page on 127.0.0.1, localhost or [::1] is on loopback; a real host name or a network address is not', () => {
    for (const h of ['127.0.0.1', '127.0.1.1', 'localhost', 'class.localhost', '[::1]'])
      expect(onLoopback(h), h).toBe(true);
    for (const h of ['192.168.1.23', 'class.example.org', '[2001:db8::7]', '10.0.0.127'])
      expect(onLoopback(h), h).toBe(false);
  });

  it('the join link and the join page keep the app’s own path', () => {
    expect(joinLink('http://192.168.1.23:8787', '/', 'abcdefghijklmnopqrstuv')).toBe(
      'http://192.168.1.23:8787/#class=abcdefghijklmnopqrstuv',
    );
    expect(joinPageOf('http://192.168.1.23:8787', '/')).toBe('http://192.168.1.23:8787/join');
    expect(joinPageOf('https://class.example.org', '/app/index.html')).toBe('https://class.example.org/app/join');
  });

  it('takes only what reads from the server’s answer', () => {
    expect(addressesOf(null)).toBeNull();
    expect(addressesOf({ network: 'yes', addresses: [] })).toBeNull();
    expect(
      addressesOf({
        network: true,
        addresses: [
          { url: 'http://192.168.1.23:8787', address: '192.168.1.23', interface: 'wlan0' },
          { url: 'javascript:alert(1)', address: 'x', interface: '' },
          { url: 'http://10.0.0.2:8787/path', address: '10.0.0.2', interface: 'eth0' },
          { url: 'http://10.0.0.3:8787', address: 3, interface: 'eth1' },
        ],
      }),
    ).toEqual({
      network: true,
      addresses: [{ url: 'http://192.168.1.23:8787', address: '192.168.1.23', interface: 'wlan0' }],
    });
  });
});

describe('the answer shown to the class', () => {
  it('is written with the names and units of what was asked', () => {
    const pixel = makeExercise('pixel', 1, 1);
    expect(answerInWords(pixel, { numbers: [412, 230.5] }, String)).toBe('x = 412 px, y = 230.5 px');
    const depth = makeExercise('depth', 1, 1);
    expect(answerInWords(depth, { numbers: [0.5] }, String)).toBe('depth = 0.5');
    const clipped = makeExercise('clipped', 1, 1);
    expect(answerInWords(clipped, { kept: true }, String)).toBe('kept: inside the view volume');
    expect(answerInWords(clipped, { plane: 'near' }, String)).toBe('clipped: outside the near plane');
    expect(answerInWords(clipped, { plane: 'behind the eye' }, String)).toBe('clipped: behind the eye');
    expect(answerInWords(makeExercise('matrix', 1, 1), { option: 1 }, String)).toBe('matrix B');
  });

  it('is a dot of its own when it is a pixel, and nothing otherwise', () => {
    expect(shownDots({ kind: 'pixel' }, { numbers: [412, 230] })).toEqual([{ at: [412, 230], mark: 'shown' }]);
    expect(shownDots({ kind: 'pixel' }, { numbers: [412, Number.NaN] })).toEqual([]);
    expect(shownDots({ kind: 'depth' }, { numbers: [0.5] })).toEqual([]);
  });

  it('is picked by an id that is the same for one student, differs between students and is not the student’s key', () => {
    const key = 'AbCdEfGhIjKlMnOpQrStUv';
    expect(answerId(key)).toBe(answerId(key));
    expect(answerId(key)).toMatch(/^a[0-9a-z]{1,11}$/);
    expect(answerId(key)).not.toContain(key);
    const ids = new Set(Array.from({ length: 2000 }, (_, i) => answerId(`student-${i}`)));
    expect(ids.size).toBe(2000);
  });
});

describe('a set-up question to the class', () => {
  it('is judged on each student’s scene, and pictured as how many answered, then how many set it up', () => {
    const ex = makeExercise('setup', 5150, 2);
    // The posed scene itself does not meet the goal (the exercise asks for a change); a scene is judged as a page judges it.
    const posed = { params: { ...ex.scene.params, model: ex.scene.model } } as never;
    const judged = judgeAnswers(ex, [
      { from: 'a', nickname: 'A', answer: posed, at: 1 },
      { from: 'b', nickname: 'B', answer: posed, at: 2 },
    ]);
    expect(judged.map((j) => j.correct)).toEqual([false, false]);
    expect(pictureOf(ex, judged, false, [])).toEqual({
      kind: 'bars',
      bars: [{ label: 'answered', count: 2, right: null }],
    });
    expect(pictureOf(ex, judged, true, [])).toEqual({
      kind: 'bars',
      bars: [
        { label: 'set up', count: 0, right: true },
        { label: 'not set up', count: 2, right: false },
      ],
    });
    expect(answerInWords(ex, posed, String)).toBe('a scene: the views show it');
  });
});
