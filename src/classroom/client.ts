/**
 * The page's end of a live class (server/classroom.mjs, docs/classroom.md):
 * a Hocuspocus connection to the class's document. The teacher's page
 * publishes what the class follows (one JSON text in the document's `state`
 * map); a student's page hears it. Loaded only when a class is started or
 * joined (its own chunk, with Yjs): the static site never needs it.
 */
import { HocuspocusProvider } from '@hocuspocus/provider';

export type ClassStatus = 'connecting' | 'connected' | 'refused' | 'disconnected';

export interface ClassConnection {
  /** The teacher's page: what the class follows now. */
  publish(state: string): void;
  /** The teacher's page: end the class for everyone. */
  end(): void;
  /** A student's page: send a message to the teacher (an answer: server/classroom.mjs checks it). */
  send(message: unknown): void;
  close(): void;
}

export interface ClassHandlers {
  /** What the class follows, whenever it changes (a student's page). */
  onState?: (state: string) => void;
  /** The page is in step with the class, after each (re)connection: what the class follows then (undefined: nothing yet). */
  onSynced?: (state: string | undefined) => void;
  onStatus: (s: ClassStatus, why?: string) => void;
  /** A stateless message from the server (JSON). */
  onMessage?: (m: unknown) => void;
}

/** Connect to class `id` with `token` (the teacher's, or a student's: server/classroom.mjs). */
export function connectClass(
  id: string,
  token: string,
  { onState = () => {}, onSynced = () => {}, onStatus, onMessage = () => {} }: ClassHandlers,
): ClassConnection {
  const provider = new HocuspocusProvider({
    url: `${location.origin.replace(/^http/, 'ws')}/classroom/ws`,
    name: `class/${id}`,
    token,
    onStatus: ({ status }) =>
      onStatus(status === 'connected' ? 'connected' : status === 'connecting' ? 'connecting' : 'disconnected'),
    onAuthenticationFailed: ({ reason }) => onStatus('refused', reason),
    onStateless: ({ payload }) => {
      try {
        onMessage(JSON.parse(payload));
      } catch {
        // (not JSON: nothing the page knows)
      }
    },
  });
  const state = provider.document.getMap<string>('state');
  const scene = () => {
    const s = state.get('scene');
    return typeof s === 'string' ? s : undefined;
  };
  const heard = () => {
    const s = scene();
    if (s !== undefined) onState(s);
  };
  state.observe(heard);
  provider.on('synced', () => {
    heard();
    onSynced(scene());
  });
  return {
    publish: (s) => {
      if (state.get('scene') !== s) state.set('scene', s);
    },
    end: () => {
      provider.sendStateless(JSON.stringify({ type: 'end' }));
      setTimeout(() => provider.destroy(), 200);
    },
    send: (m) => provider.sendStateless(JSON.stringify(m)),
    close: () => provider.destroy(),
  };
}
