import { describe, expect, it, vi } from 'vitest';

/** A store made from modules loaded afresh: the document's schema not loaded, as on the page before its first frame. */
async function freshModules() {
  vi.resetModules();
  const document = await import('../../src/state/document');
  const { createStore } = await import('../../src/state/store');
  return { ...document, createStore };
}

describe('the document schema, a chunk that comes after the first frame', () => {
  it('before it has come, an edit is still checked for its meaning, and a right one applies', async () => {
    const { createStore } = await freshModules();
    const s = createStore();
    const zero = s.setState({ projection: { perspective: { near: 0 } } });
    expect(zero.ok).toBe(false);
    expect(!zero.ok && zero.errors.map((e) => e.path)).toContain('projection.perspective.near');
    expect(s.doc.value.projection.perspective.near).toBe(1.5);
    expect(s.setState({ projection: { perspective: { fovyDeg: 55 } } })).toEqual({ ok: true });
    expect(s.doc.value.projection.perspective.fovyDeg).toBe(55);
  });

  it('once it has come, the shape is checked too: a field of the wrong type or an unknown one changes nothing', async () => {
    const { createStore, loadDocumentSchema } = await freshModules();
    const s = createStore();
    await loadDocumentSchema();
    const text = s.setState({ projection: { perspective: { near: 'one' } } });
    expect(text).toEqual({
      ok: false,
      errors: [
        {
          path: 'projection.perspective.near',
          message: 'projection.perspective.near must be a number, not the text "one".',
        },
      ],
    });
    const unknown = s.setState({ viewing: { eyes: [1, 2, 3] } });
    expect(unknown.ok).toBe(false);
    expect(!unknown.ok && unknown.errors[0]!.message).toMatch(/viewing\.eyes is not a field of the state/);
    expect(s.doc.value.projection.perspective.near).toBe(1.5);
    expect(s.doc.value.viewing.eye).toEqual([2.5, 2, 4.5]);
  });

  it('is loaded once, however many ask for it', async () => {
    const { loadDocumentSchema } = await freshModules();
    expect(loadDocumentSchema()).toBe(loadDocumentSchema());
  });
});
