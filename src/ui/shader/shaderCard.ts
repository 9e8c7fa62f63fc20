/**
 * The vertex-shader card: the GLSL the page runs for each vertex, editable.
 * Its gl_Position is the pipeline from clip space on (src/state/store.ts,
 * shaderClip). Typing runs each version that compiles at once (a preview: a
 * pause or leaving the editor makes it one undo step); one that does not
 * compile shows the driver's message and ours on its line, in the editor and
 * in a live region, and the last shader that worked keeps running. The
 * classic mistakes are one click each, with a line of explanation.
 */
import { computed } from '@preact/signals-core';
import { panelEffect } from '../../state/deferred';
import type { Store } from '../../state/store';
import { shaderEngine, shaderMessages } from '../../state/shaderEngine';
import { DEFAULT_VERTEX_SHADER, shaderMessageText, type ShaderMessage } from '../../core/shader/source';
import { SHADER_PRESETS } from '../../core/shader/presets';
import { vertexCount } from '../../core/models/models';
import { h, setFlag, setText } from '../dom';
import type { ShaderEditor } from './shaderEditor';

/** Above this many vertices every run reads a large buffer back from the GPU: the card says so. */
const LARGE_MODEL = 200_000;
/** A pause in typing this long (ms) makes what was typed one undo step, and the live region speaks. */
const PAUSE_MS = 800;

/** How the card names a preset's kind. */
const PRESET_KINDS = { right: 'Right', mistake: 'A classic mistake', effect: 'Beyond a matrix' } as const;

/** A message as one line of text: where, what it means, and the driver's own words. */
const messageText = (m: ShaderMessage): string => `${m.line !== null ? `Line ${m.line}: ` : ''}${shaderMessageText(m)}`;

/** The card's elements: the presets, the editor's place, what is wrong, the verdict and the notes. */
function shaderCardLayout(presets: HTMLElement) {
  // What a screen reader hears after a pause; the eye reads the list and the verdict.
  const status = h('p', { class: 'shader-status visually-hidden', role: 'status', 'aria-live': 'polite' });
  const errorList = h('ul', { 'aria-label': 'What is wrong with the shader' });
  const errors = h(
    'div',
    { class: 'shader-errors', hidden: true },
    errorList,
    h('p', {}, 'The last shader that worked keeps running.'),
  );
  const verdict = h('p', { class: 'shader-verdict note' });
  const large = h('p', { class: 'note shader-large', hidden: true });
  // (After a lost context no shader runs until the student says so: the same shader could make the GPU give up again.)
  const again = h('button', { type: 'button', class: 'shader-run-again' }, 'Run the shader again');
  again.addEventListener('click', () => shaderEngine()?.resume());
  const stoppedText = h('span', {});
  const stopped = h('p', { class: 'shader-stopped', role: 'alert', hidden: true }, stoppedText, ' ', again);
  const presetNote = h('p', { class: 'note shader-preset-note', hidden: true });
  const slot = h('div', { class: 'shader-editor' }, h('p', { class: 'note' }, 'Loading the editor…'));
  const card = h(
    'details',
    { class: 'shader-card' },
    h('summary', {}, 'Vertex shader: the GLSL that makes gl_Position'),
    h(
      'p',
      { class: 'note' },
      'The GPU runs this for every vertex. modelMatrix, viewMatrix and projectionMatrix are M_object→world, ' +
        'M_world→view and M_projection, live (in a scene of parts, each part runs it with its own M_object→world); ' +
        'position is the vertex in object space. What it writes to gl_Position is what the clip view shows, and ' +
        'clipping, the division and the viewport act on it.',
    ),
    presets,
    presetNote,
    slot,
    h('p', { class: 'note' }, 'Tab indents; press Escape, then Tab, to leave the editor.'),
    errors,
    status,
    verdict,
    large,
    stopped,
  );
  return { card, status, errorList, errors, verdict, large, stoppedText, stopped, presetNote, slot };
}
type ShaderCardLayout = ReturnType<typeof shaderCardLayout>;

/** The presets, one button each; `choose` runs one. */
function presetButtons(choose: (preset: (typeof SHADER_PRESETS)[number]) => void): HTMLElement {
  return h(
    'div',
    { class: 'shader-presets', role: 'group', 'aria-label': 'Try a shader' },
    ...SHADER_PRESETS.map((p) => {
      const b = h('button', { type: 'button', 'data-preset': p.id, title: p.explanation }, p.title);
      b.addEventListener('click', () => choose(p));
      return b;
    }),
  );
}

/**
 * The pauses in typing: after PAUSE_MS what was typed becomes one undo step
 * (`commitSoon`; `commitNow` at once, when the editor is left or a preset
 * chosen), and the live region speaks (`speak`).
 */
function typingPauses(store: Store, status: HTMLElement) {
  let speakTimer: ReturnType<typeof setTimeout> | null = null;
  let commitTimer: ReturnType<typeof setTimeout> | null = null;
  return {
    speak(text: string): void {
      if (speakTimer !== null) clearTimeout(speakTimer);
      speakTimer = setTimeout(() => setText(status, text), PAUSE_MS);
    },
    commitSoon(): void {
      if (commitTimer !== null) clearTimeout(commitTimer);
      commitTimer = setTimeout(() => {
        commitTimer = null;
        store.commit();
      }, PAUSE_MS);
    },
    commitNow(): void {
      if (commitTimer === null) return;
      clearTimeout(commitTimer);
      commitTimer = null;
      store.commit();
    },
    /** Typing not yet made an undo step. */
    pending: (): boolean => commitTimer !== null,
  };
}

/** The verdict on the shader that runs, the note on a large model, and why no shader runs, as the store says. */
function showVerdict(store: Store, ui: ShaderCardLayout): void {
  panelEffect(() => {
    const same = store.shaderSameAsMatrices.value;
    const custom = store.doc.value.shader !== null;
    setText(
      ui.verdict,
      !custom
        ? 'This is the default shader: gl_Position = P · V · M · (p, 1).'
        : same === null
          ? 'Your shader cannot run in this browser (no WebGL 2 here): the matrices draw the picture.'
          : same
            ? 'Your shader gives P · V · M · (p, 1) at every vertex, written its own way: the picture is the matrices’.'
            : 'Your shader’s gl_Position is not P · V · M · (p, 1): from clip space on, the views show what your shader does.',
    );
    const n = vertexCount(store.model.value);
    setFlag(ui.large, 'hidden', !custom || n <= LARGE_MODEL);
    setText(
      ui.large,
      `This model has ${n.toLocaleString('en')} vertices: each change runs your shader over all of them and reads ` +
        `every gl_Position back from the GPU, so the views answer more slowly than for a smaller model.`,
    );
    const why = shaderEngine()?.stopped.value ?? null;
    setFlag(ui.stopped, 'hidden', why === null);
    if (why) setText(ui.stoppedText, why);
  });
}

export function createShaderCard(store: Store): HTMLElement {
  const source = computed(() => store.doc.value.shader ?? DEFAULT_VERTEX_SHADER);
  const ui = shaderCardLayout(
    presetButtons((p) => {
      pauses.commitNow();
      editor?.set(p.source);
      apply(p.source, false);
      setText(ui.presetNote, `${PRESET_KINDS[p.kind]}: ${p.explanation}`);
      setFlag(ui.presetNote, 'hidden', false);
    }),
  );
  const pauses = typingPauses(store, ui.status);
  let editor: ShaderEditor | null = null;
  /** What the editor holds that the document does not (a shader that does not compile): its messages. */
  let failing: ShaderMessage[] = [];

  const showErrors = (messages: ShaderMessage[]) => {
    failing = messages;
    ui.errorList.replaceChildren(...messages.map((m) => h('li', { 'data-line': m.line ?? '' }, messageText(m))));
    setFlag(ui.errors, 'hidden', messages.length === 0);
    editor?.showErrors(messages);
  };

  /** Run `text` if it compiles (a preview while typing; a committed step for a preset), else show why not. */
  function apply(text: string, typing: boolean): void {
    const messages = shaderMessages(text);
    showErrors(messages);
    if (messages.length) {
      pauses.speak(
        `${messages.length === 1 ? 'One error' : `${messages.length} errors`}: ${messages.map(messageText).join(' ')} ` +
          `The last shader that worked keeps running.`,
      );
      return;
    }
    const r = store.setState({ shader: text }, { preview: typing });
    if (!r.ok) {
      showErrors(r.errors.map((e) => ({ line: null, driver: e.message, explanation: null })));
      return;
    }
    if (typing) pauses.commitSoon();
    pauses.speak('Your shader compiled and runs.');
  }

  // The editor comes with the card's first opening (a chunk of its own).
  let loading: Promise<void> | null = null;
  const load = () =>
    (loading ??= import('./shaderEditor').then(({ createShaderEditor }) => {
      editor = createShaderEditor(source.peek(), 'Vertex shader source (GLSL ES 3.00)', (text) => apply(text, true));
      editor.element.addEventListener('focusout', pauses.commitNow);
      ui.slot.replaceChildren(editor.element);
      editor.showErrors(failing);
    }));
  ui.card.addEventListener('toggle', () => {
    if (ui.card.open) void load();
  });

  // The document's shader changed from elsewhere (undo, a link, the API, the class): the editor shows it.
  let shown = source.peek();
  panelEffect(() => {
    const s = source.value;
    if (s === shown) return;
    shown = s;
    if (editor && editor.text() !== s && !pauses.pending()) {
      editor.set(s);
      showErrors([]);
    }
  });
  showVerdict(store, ui);
  return ui.card;
}
