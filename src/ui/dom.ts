/** Building DOM from data: elements and text nodes only, never HTML strings. */
export function h<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  attrs: Record<string, string | number | boolean | undefined> = {},
  ...children: (Node | string | null | undefined)[]
): HTMLElementTagNameMap[K] {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === false) continue;
    if (k === 'class') el.className = String(v);
    else el.setAttribute(k, v === true ? '' : String(v));
  }
  for (const c of children) if (c !== null && c !== undefined) el.append(c);
  return el;
}

/** Set an element's text only when it changed (keeps screen readers and layout calm). */
export function setText(el: Element, text: string): void {
  if (el.textContent !== text) el.textContent = text;
}

/** Set an attribute only when it changed (writing the same value still costs style and accessibility work). */
export function setAttr(el: Element, name: string, value: string): void {
  if (el.getAttribute(name) !== value) el.setAttribute(name, value);
}

/** Set a boolean attribute (hidden, disabled) only when it changed: writing the same one still queues style and accessibility work. */
export function setFlag(el: HTMLElement, name: 'hidden' | 'disabled', on: boolean): void {
  if (el.hasAttribute(name) !== on) el.toggleAttribute(name, on);
}

/**
 * Set a control's value only when it changed: a slider lays itself out again
 * on every write, and any write to a select, even of the value it has, makes
 * Chrome's autofill look at every form control of the page (about 450
 * forced layouts here).
 */
export function setValue(el: HTMLInputElement | HTMLSelectElement, value: string): void {
  if (el.value !== value) el.value = value;
}

/**
 * Make `parent`'s children look like `next`, freshly built: where the trees
 * have the same shape (the same tags in the same places), only the text and
 * attributes that differ are written; elsewhere the new nodes replace the
 * old. A panel rebuilt on every edit then costs the page a few changed
 * texts, not a new subtree to style, lay out and paint.
 */
export function patchChildren(parent: Element, next: readonly Node[]): void {
  const old = parent.childNodes;
  if (old.length !== next.length || next.some((n, i) => !sameShape(old[i]!, n))) {
    parent.replaceChildren(...next);
    return;
  }
  next.forEach((n, i) => {
    const o = old[i]!;
    if (o instanceof Element && n instanceof Element) {
      for (const a of [...o.attributes]) if (!n.hasAttribute(a.name)) o.removeAttribute(a.name);
      for (const a of n.attributes) setAttr(o, a.name, a.value);
      patchChildren(o, [...n.childNodes]);
    } else if (o.nodeValue !== n.nodeValue) o.nodeValue = n.nodeValue;
  });
}

const sameShape = (a: Node, b: Node): boolean => a.nodeType === b.nodeType && a.nodeName === b.nodeName;

/**
 * The element a key event was typed in, inside a shadow root too (the
 * shader's editor lives in one, and there the event's target is its host),
 * and whether it takes text: a field, a choice, or editable content.
 */
export function typedIn(e: Event): { element: HTMLElement | null; text: boolean } {
  const t = (e.composedPath()[0] ?? e.target) as HTMLElement | null;
  const text =
    !!t &&
    (t.tagName === 'INPUT' || t.tagName === 'SELECT' || t.tagName === 'TEXTAREA' || t.isContentEditable === true);
  return { element: t, text };
}
