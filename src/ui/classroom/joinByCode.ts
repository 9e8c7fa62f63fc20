/**
 * Join a live class by its code: one field, for the join page (`/join/`,
 * joinPage.ts) and for the live class's card on the app's own page. The
 * server reads what was typed forgivingly (server/classCode.mjs: any case,
 * spaces, O for 0, I or L for 1) and answers the class's id; what it refuses
 * is said beside the field, in a student's words. Plain DOM with no import
 * of the app's, so that the join page loads this and nothing more
 * (vite.config.ts keeps it out of the app's shared chunk).
 */
import { serverHere } from './classServer';

/** The class's id for the code as typed, or the sentence that says why there is none. */
export async function classOfCode(typed: string): Promise<{ id: string } | { problem: string }> {
  const text = typed.trim();
  if (!text) return { problem: 'Type the class code from the teacher’s screen: 6 letters and digits.' };
  let res: Response;
  try {
    res = await fetch(`/classroom/code/${encodeURIComponent(text)}`);
  } catch {
    return {
      problem:
        'The classroom server did not answer. Is this device on the same Wi-Fi as the teacher’s computer? Then try again.',
    };
  }
  if (res.status === 400)
    return { problem: 'A class code has 6 letters and digits. Check it against the teacher’s screen.' };
  if (res.status === 404)
    return { problem: 'No class has this code. Check it against the teacher’s screen: the class may have ended.' };
  if (res.status === 429) {
    const wait = Number(res.headers.get('retry-after'));
    return {
      problem: `Too many codes were tried from this network just now. Try again in ${Number.isFinite(wait) && wait > 0 ? wait : 60} s.`,
    };
  }
  const body = res.ok ? ((await res.json().catch(() => null)) as { id?: unknown } | null) : null;
  return typeof body?.id === 'string' && /^[\w-]{22}$/.test(body.id)
    ? { id: body.id }
    : { problem: `The classroom server could not look the code up (it answered ${res.status}). Try again.` };
}

/** An element with a class name and text. */
function el<K extends keyof HTMLElementTagNameMap>(tag: K, className: string, text = ''): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  e.className = className;
  e.textContent = text;
  return e;
}

/**
 * The field: a label, the field for the code, Join, and a message beside them
 * (the field is described by it, and marked invalid while it says what is
 * wrong). `joined(id)` hears the class found. `idPrefix` makes its ids unique on a page.
 */
export function codeField(joined: (id: string) => void, idPrefix: string, label = 'Class code'): HTMLFormElement {
  const form = el('form', 'join-code');
  form.noValidate = true;
  const name = el('label', 'join-code-label', label);
  const input = el('input', 'join-code-input');
  const button = el('button', 'join-code-button', 'Join');
  const said = el('p', 'join-code-said');
  Object.assign(input, { id: `${idPrefix}-code`, type: 'text', autocomplete: 'off', spellcheck: false, maxLength: 32 });
  // A phone offers capitals, and Go on its keyboard's Enter.
  input.setAttribute('autocapitalize', 'characters');
  input.setAttribute('enterkeyhint', 'go');
  input.setAttribute('aria-describedby', `${idPrefix}-said`);
  said.id = `${idPrefix}-said`;
  said.setAttribute('role', 'status');
  name.htmlFor = input.id;
  button.type = 'submit';
  form.append(name, el('span', 'join-code-row'), said);
  form.children[1]!.append(input, button);
  const say = (text: string, wrong: boolean) => {
    said.textContent = text;
    said.classList.toggle('wrong', wrong);
    input.toggleAttribute('aria-invalid', wrong);
  };
  if (!serverHere()) {
    input.disabled = button.disabled = true;
    say('A live class needs the classroom server: open the address your teacher gives you.', true);
  }
  form.addEventListener('submit', (e) => {
    e.preventDefault();
    if (button.disabled) return;
    button.disabled = true;
    say('Looking for the class…', false);
    void classOfCode(input.value).then((r) => {
      button.disabled = false;
      if ('problem' in r) {
        say(r.problem, true);
        input.focus();
        return;
      }
      say('Joining the class…', false);
      joined(r.id);
    });
  });
  return form;
}
