import { describe, expect, it } from 'vitest';
import { applyLink, decodeQuery, encodeQuery } from '../../src/state/url';
import { createStore } from '../../src/state/store';
import { asksPartsSupport, loadPartsSupport } from '../../src/state/partModels';

// The scenes of parts' own code is a chunk of its own (state/partsSupport.ts): a scene of one part never needs it.
// This file's tests run in order: before the chunk has come, then after.
const TREE = 'parts=sun~sphere~-~none|earth~sphere~0~ry40;t3.5,0,0;s0.4';

describe('a scene of parts before and after its code has come', () => {
  it('before: a scene of one part is set, linked and written as always', () => {
    const store = createStore();
    expect(store.setState({ model: 'cube', modeling: { steps: [{ kind: 'translate', by: [1, 2, 3] }] } })).toEqual({
      ok: true,
    });
    expect(encodeQuery(store.doc.value)).toBe('?v=1&model=cube&steps=t1,2,3');
    const other = createStore();
    expect(applyLink(other.setState, decodeQuery('?model=sphere&steps=rz30'))).toEqual([]);
    expect(other.doc.value.parts).toEqual([
      { name: 'model', model: 'sphere', parent: null, modeling: { steps: [{ kind: 'rotate', axis: 'z', deg: 30 }] } },
    ]);
  });

  it('before: a scene of two parts is refused with a message, and changes nothing', () => {
    const store = createStore();
    const before = store.doc.value;
    const r = store.setState({
      parts: [
        { name: 'a', model: 'cube', parent: null, modeling: { steps: [] } },
        { name: 'b', model: 'cube', parent: 0, modeling: { steps: [] } },
      ],
    });
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.errors[0]!.message).toMatch(/still loading/);
    expect(store.doc.value).toBe(before);
    // A link that names parts is one the page waits for the chunk to read.
    expect(asksPartsSupport(`?${TREE}`)).toBe(true);
    expect(asksPartsSupport('?part=1')).toBe(true);
    expect(asksPartsSupport('?model=wheel')).toBe(true);
    expect(asksPartsSupport('?model=cube&steps=t1,0,0')).toBe(false);
  });

  it('after: the same scene is taken, linked and read back', async () => {
    await loadPartsSupport();
    const store = createStore();
    expect(applyLink(store.setState, decodeQuery(`?${TREE}`))).toEqual([]);
    expect(store.doc.value.parts.map((p) => [p.name, p.parent])).toEqual([
      ['sun', null],
      ['earth', 0],
    ]);
    expect(new URLSearchParams(encodeQuery(store.doc.value)).get('parts')).toBe(TREE.slice('parts='.length));
  });
});
