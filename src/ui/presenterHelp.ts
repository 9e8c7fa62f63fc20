/** The presenter keys' list (src/ui/presenter.ts), loaded when it is first shown. */
import { h } from './dom';

const KEYS: [string, string][] = [
  ['1 – 6', 'show one view full size (object, world, view, clip, NDC, screen); again or Esc to go back'],
  ['Space', 'play or pause the perspective division'],
  ['← →', 'previous / next step of the guided tour'],
  ['v', 'the views alone: no bar, no panel (again or Esc to go back)'],
  ['p', 'open or close the panel'],
  ['f', 'full screen on or off'],
  ['Ctrl+Z, Ctrl+Shift+Z', 'undo, redo'],
  ['W E R', 'move, rotate, scale the model (world view focused)'],
  ['?', 'this list'],
];

/** Put the list of keys under the help's title. */
export function fillHelp(help: HTMLElement): void {
  help.append(
    h('table', {}, ...KEYS.map(([k, what]) => h('tr', {}, h('th', {}, k), h('td', {}, what)))),
    h('p', { class: 'note' }, 'Press ? or Esc to close.'),
  );
}
