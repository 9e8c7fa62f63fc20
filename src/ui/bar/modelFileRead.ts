/**
 * What is done with a model file once one is chosen or dropped: it is read
 * (off the page), shown, and what was read or what is wrong is said under
 * the Open button (src/render/modelFile/read.ts), until it is dismissed, or for good news
 * for a while. A chunk of its own: the first frame has no file to read.
 */
import type { ReadResult } from '../../render/modelFile/read';
import type { Store } from '../../state/store';
import { setText } from '../dom';
import { placeUnder } from './menu';
import { newsOf } from './modelFileNews';

/** How long a file's good news stays under the button, ms. */
const NEWS_MS = 12_000;

export interface FileParts {
  store: Store;
  read: (file: File) => Promise<ReadResult>;
  input: HTMLInputElement;
  open: HTMLElement;
  text: HTMLElement;
  dismiss: HTMLElement;
  status: HTMLElement;
}

/** The function that takes a file (one at a time: another while one is read is ignored). */
export function fileReader({ store, read, input, open, text, dismiss, status }: FileParts) {
  let hideLater = 0;
  const hide = () => {
    clearTimeout(hideLater);
    if (status.matches(':popover-open')) status.hidePopover();
  };
  dismiss.addEventListener('click', hide);
  /** Say something under the button: a problem stays until dismissed, news goes after a while. */
  const say = (message: string, problem: boolean, stays = problem) => {
    text.classList.toggle('problem', problem);
    setText(text, message);
    if (!status.matches(':popover-open')) status.showPopover();
    placeUnder(status, open);
    clearTimeout(hideLater);
    if (!stays) hideLater = window.setTimeout(hide, NEWS_MS);
  };

  let busy = false;
  async function take(file: File | undefined): Promise<void> {
    if (!file || busy) return;
    busy = true;
    say(`Reading “${file.name}”…`, false, true);
    try {
      const r = await read(file);
      if (!r.ok) return say(`${r.message} The current model stays.`, true);
      const set = store.openFile(r.fitted.model);
      if (!set.ok) return say(`“${file.name}” could not be shown: ${set.errors.map((e) => e.message).join(' ')}`, true);
      say(newsOf(file.name, r), false);
    } finally {
      busy = false;
      input.value = '';
    }
  }
  return take;
}
