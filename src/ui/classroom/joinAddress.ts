/**
 * Where students join: the address the join link, its QR code and the join
 * page's short address are built from. A teacher's page on a real host name
 * keeps it. A page on this computer's loopback (127.0.0.1, localhost, [::1])
 * cannot be opened from a student's device: it asks the classroom server
 * for the network addresses it listens on (server/addresses.mjs, read from
 * the interfaces, never probed) and offers them, the first chosen; when the
 * server listens on loopback only, or the computer is on no network, it
 * says so and how to fix it.
 */
import { h, setFlag } from '../dom';

/** An address of the server's, as `GET /classroom/addresses` gives it. */
export interface ServerAddress {
  url: string;
  address: string;
  interface: string;
}

/** Whether a page's host name is this computer's loopback (`location.hostname`: IPv6 in brackets). */
export const onLoopback = (hostname: string): boolean =>
  /^(localhost|.*\.localhost|127(\.\d{1,3}){3}|\[::1\]|::1)$/i.test(hostname);

/** The addresses the server says it can be reached at, or null when its answer does not read. */
export function addressesOf(body: unknown): { network: boolean; addresses: ServerAddress[] } | null {
  if (typeof body !== 'object' || body === null) return null;
  const { network, addresses } = body as { network?: unknown; addresses?: unknown };
  if (typeof network !== 'boolean' || !Array.isArray(addresses)) return null;
  const ok = addresses.filter(
    (a): a is ServerAddress =>
      typeof a?.url === 'string' &&
      /^https?:\/\/[^/]+$/.test(a.url) &&
      typeof a.address === 'string' &&
      typeof a.interface === 'string',
  );
  return { network, addresses: ok };
}

/** The app's join link for class `id` at `origin`, the app's own path kept (`pathname`, as the page has it). */
export const joinLink = (origin: string, pathname: string, id: string): string => `${origin}${pathname}#class=${id}`;

/** The join page's address at `origin`: `join` beside the app (`/join`). */
export const joinPageOf = (origin: string, pathname: string): string =>
  `${origin}${pathname.replace(/[^/]*$/, '')}join`;

/** The address the teacher chose, kept in the tab. */
const CHOSEN = 'pipeline.class.address';

export interface JoinAddress {
  element: HTMLElement;
  /** The origin students' devices open (the page's own until the server has said more). */
  origin(): string;
  /** Ask the server again (a laptop that has just joined the Wi-Fi); `changed` hears the result. */
  refresh(): Promise<void>;
}

/** The chooser of the address students join at; `changed()` hears when the origin changes. */
export function createJoinAddress(changed: () => void): JoinAddress {
  const select = h('select', { class: 'class-address' });
  const chooser = h('label', { class: 'class-address-choice', hidden: true }, 'Students join at ', select);
  const warning = h('p', { class: 'class-warning', role: 'status', hidden: true });
  const again = h('button', { type: 'button', hidden: true }, 'Look again');
  const element = h('div', { class: 'class-where' }, chooser, warning, again);
  let origin = location.origin;
  /** Say why students cannot join (nothing: they can); a command in it is code, kept on one line. */
  const warn = (parts: (string | { code: string })[], lookAgain: boolean) => {
    warning.replaceChildren(...parts.map((p) => (typeof p === 'string' ? p : h('code', {}, p.code))));
    setFlag(warning, 'hidden', parts.length === 0);
    setFlag(again, 'hidden', !lookAgain);
  };
  const take = (url: string) => {
    if (url === origin) return;
    origin = url;
    changed();
  };
  select.addEventListener('change', () => {
    // (Kept in the tab: a reload keeps the projector's QR code on the address the teacher chose.)
    try {
      sessionStorage.setItem(CHOSEN, select.value);
    } catch {
      // (no storage here: the choice lasts as long as the page)
    }
    take(select.value);
  });
  again.addEventListener('click', () => void refresh());

  async function refresh(): Promise<void> {
    if (!onLoopback(location.hostname)) return;
    let heard: ReturnType<typeof addressesOf> = null;
    try {
      const res = await fetch('/classroom/addresses');
      heard = res.ok ? addressesOf(await res.json()) : null;
    } catch {
      heard = null;
    }
    const list = heard?.addresses ?? [];
    select.replaceChildren(
      ...list.map((a) =>
        h('option', { value: a.url }, `${a.url.replace(/^https?:\/\//, '')}${a.interface ? ` (${a.interface})` : ''}`),
      ),
    );
    setFlag(chooser, 'hidden', list.length < 2);
    if (!heard)
      warn(
        [
          'This page is on this computer’s own address, which students’ devices cannot open, and the classroom server ' +
            'did not say its network address. Open the page at this computer’s network address instead.',
        ],
        true,
      );
    else if (!heard.network)
      warn(
        [
          'Students’ devices cannot join: the classroom server listens on this computer only (it was started with ',
          { code: '--local' },
          ' or ',
          { code: 'HOST=127.0.0.1' },
          '). Stop it and start it again with ',
          { code: 'npm run classroom' },
          '.',
        ],
        false,
      );
    else if (list.length === 0)
      warn(
        ['Students’ devices cannot join yet: this computer is on no network. Join the room’s Wi-Fi, then look again.'],
        true,
      );
    else warn([], false);
    let chosen: string | null = null;
    try {
      chosen = sessionStorage.getItem(CHOSEN);
    } catch {
      // (no storage here)
    }
    const kept = list.find((a) => a.url === origin) ?? list.find((a) => a.url === chosen) ?? list[0];
    if (kept) select.value = kept.url;
    take(kept?.url ?? location.origin);
  }
  return { element, origin: () => origin, refresh };
}
