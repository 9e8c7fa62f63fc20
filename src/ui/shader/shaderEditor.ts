/**
 * The code editor of the vertex-shader card: CodeMirror 6 with GLSL's
 * highlighting (the legacy `shader` mode of clike), line numbers, its own
 * undo history, bracket matching, Tab to indent, and the shader's errors on
 * their lines (lint diagnostics, with a gutter mark). A chunk of its own,
 * loaded when the card first opens.
 *
 * It lives in a shadow root: CodeMirror writes its styles as a <style>
 * element into a document's head, which the page's Content-Security-Policy
 * refuses (style-src 'self'), but into a shadow root as a constructed
 * stylesheet, which it allows. Its look is set here from the page's colours
 * (CSS custom properties, which reach into the shadow root).
 */
import { EditorState } from '@codemirror/state';
import { EditorView, drawSelection, highlightActiveLine, keymap, lineNumbers } from '@codemirror/view';
import { defaultKeymap, history, historyKeymap, indentWithTab } from '@codemirror/commands';
import { HighlightStyle, StreamLanguage, bracketMatching, syntaxHighlighting } from '@codemirror/language';
import { tags } from '@lezer/highlight';
import { shader } from '@codemirror/legacy-modes/mode/clike';
import { lintGutter, setDiagnostics, type Diagnostic } from '@codemirror/lint';
import { shaderMessageText, type ShaderMessage } from '../../core/shader/source';

/** GLSL's colours from the page's theme (CSS custom properties), so that every theme reads: words, types, numbers, comments. */
const GLSL_COLOURS = HighlightStyle.define([
  { tag: [tags.keyword, tags.modifier, tags.controlKeyword], color: 'var(--accent)', fontWeight: '600' },
  { tag: [tags.typeName, tags.standard(tags.name)], color: 'var(--syntax-type)' },
  { tag: [tags.number, tags.bool], color: 'var(--syntax-number)' },
  { tag: [tags.comment, tags.meta], color: 'var(--muted)', fontStyle: 'italic' },
]);

/** The editor in the page's colours and type (every theme: the custom properties of style.css). */
const LOOK = EditorView.theme({
  '&': { color: 'var(--ink)', backgroundColor: 'var(--field)', fontSize: '0.875rem', maxHeight: '22rem' },
  '&.cm-focused': { outline: '2px solid var(--accent)', outlineOffset: '1px' },
  '.cm-scroller': { fontFamily: 'var(--font-mono)', lineHeight: '1.45' },
  '.cm-content': { caretColor: 'var(--ink)' },
  '.cm-cursor': { borderLeftColor: 'var(--ink)' },
  '.cm-gutters': { backgroundColor: 'var(--panel)', color: 'var(--muted)', borderRight: '1px solid var(--line)' },
  '.cm-activeLine': { backgroundColor: 'var(--accent-soft)' },
  '.cm-activeLineGutter': { backgroundColor: 'var(--accent-soft)' },
  '&.cm-focused .cm-selectionBackground, .cm-selectionBackground': { backgroundColor: 'var(--chip)' },
  '.cm-lintRange-error': { backgroundColor: 'var(--error-bg)' },
  '.cm-tooltip': { backgroundColor: 'var(--panel)', color: 'var(--ink)', border: '1px solid var(--line)' },
});

export interface ShaderEditor {
  /** The editor's element, a shadow host (its content is the textbox a screen reader speaks). */
  readonly element: HTMLElement;
  /** The text being edited. */
  text(): string;
  /** Replace the text (a preset, an undo of the page, a link): no change is reported back. */
  set(text: string): void;
  /** Show these messages on their lines (none: clear them). */
  showErrors(messages: readonly ShaderMessage[]): void;
  focus(): void;
}

/** `onEdit` hears each change the student types. */
export function createShaderEditor(text: string, label: string, onEdit: (text: string) => void): ShaderEditor {
  let quiet = false;
  const host = document.createElement('div');
  host.className = 'shader-editor-host';
  const root = host.attachShadow({ mode: 'open' });
  const view = new EditorView({
    root,
    parent: root,
    state: EditorState.create({
      doc: text,
      extensions: [
        lineNumbers(),
        history(),
        drawSelection(),
        highlightActiveLine(),
        bracketMatching(),
        StreamLanguage.define(shader),
        syntaxHighlighting(GLSL_COLOURS),
        lintGutter(),
        LOOK,
        // A narrow panel shows whole lines, wrapped, rather than hiding their ends.
        EditorView.lineWrapping,
        keymap.of([...defaultKeymap, ...historyKeymap, indentWithTab]),
        EditorView.contentAttributes.of({ 'aria-label': label }),
        EditorView.updateListener.of((u) => {
          if (u.docChanged && !quiet) onEdit(u.state.doc.toString());
        }),
      ],
    }),
  });
  return {
    element: host,
    text: () => view.state.doc.toString(),
    set(next) {
      if (next === view.state.doc.toString()) return;
      quiet = true;
      view.dispatch({ changes: { from: 0, to: view.state.doc.length, insert: next } });
      quiet = false;
    },
    showErrors(messages) {
      const doc = view.state.doc;
      const diagnostics: Diagnostic[] = messages.map((m) => {
        const line = doc.line(Math.min(Math.max(m.line ?? 1, 1), doc.lines));
        return {
          from: line.from,
          to: line.to,
          severity: 'error',
          message: shaderMessageText(m),
        };
      });
      view.dispatch(setDiagnostics(view.state, diagnostics));
    },
    focus: () => view.focus(),
  };
}
