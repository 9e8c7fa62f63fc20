/**
 * A Node client of a live class for the tests (tests/unit/classroom*.test.ts):
 * Hocuspocus over a WebSocket, as the page's own client speaks it.
 */
import WebSocket from 'ws';
import * as encoding from 'lib0/encoding';
import * as Y from 'yjs';
import { HocuspocusProvider, HocuspocusProviderWebsocket } from '@hocuspocus/provider';

/**
 * A client of the class: its document, what it was told (stateless messages), and whether it got in. `headers` go
 * with its WebSocket's upgrade request (what a client says of itself, such as X-Forwarded-For).
 */
/** A class made on the server (`POST /classroom/new`): its id, its code for students and the teacher's token. */
export async function newClass(serverUrl: string): Promise<{ id: string; code: string; teacherToken: string }> {
  return (await (await fetch(`${serverUrl}/classroom/new`, { method: 'POST' })).json()) as {
    id: string;
    code: string;
    teacherToken: string;
  };
}

export function joinClass(serverUrl: string, id: string, token: string, headers: Record<string, string> = {}) {
  const socket = new HocuspocusProviderWebsocket({
    url: `${serverUrl.replace('http', 'ws')}/classroom/ws`,
    WebSocketPolyfill: class extends WebSocket {
      constructor(url: string, protocols?: string | string[]) {
        super(url, protocols, { headers });
      }
    },
  });
  const heard: string[] = [];
  let failed = '';
  const client = {
    provider: null as unknown as HocuspocusProvider,
    synced: null as unknown as Promise<void>,
    heard,
    failed: () => failed,
    state: () => client.provider.document.getMap('state'),
    close() {
      client.provider.destroy();
      socket.destroy();
    },
  };
  client.synced = new Promise<void>((done) => {
    const p = new HocuspocusProvider({
      websocketProvider: socket,
      name: `class/${id}`,
      token,
      document: new Y.Doc(),
      onSynced: () => done(),
      onStateless: ({ payload }) => heard.push(payload),
      onAuthenticationFailed: ({ reason }) => {
        failed = reason || 'refused';
        return done();
      },
    });
    client.provider = p;
    p.attach();
  });
  return client;
}
/**
 * Whether `ok()` holds, polled every 20 ms. It waits as long as it takes: the test's own timeout is the limit, not a
 * guess of how slow a busy machine may be.
 */
export const until = async (ok: () => boolean) => {
  await eventually(ok);
  return ok();
};

/** A Hocuspocus frame for document `name`: its type, then `write`'s body, lib0's encoding. */
export const frame = (name: string, type: number, write: (e: encoding.Encoder) => void) => {
  const e = encoding.createEncoder();
  encoding.writeVarString(e, name);
  encoding.writeVarUint(e, type);
  write(e);
  return encoding.toUint8Array(e);
};

/** Resolves once `ok()` holds (polled every 20 ms): the test's own timeout is its limit. */
export const eventually = async (ok: () => boolean): Promise<void> => {
  while (!ok()) await new Promise((r) => setTimeout(r, 20));
};

/**
 * Send a marker from `from` that the server relays to the teacher (an answer to a question of that name), and
 * resolve once `teacher` has heard it. The server reads one connection's messages in order: whatever `from` sent
 * before the marker, the server has handled, and whatever it relayed of that reached the teacher first.
 */
export async function behind(from: ReturnType<typeof joinClass>, teacher: ReturnType<typeof joinClass>, name: string) {
  from.provider.sendStateless(JSON.stringify({ type: 'answer', question: name, answer: { kept: true } }));
  await eventually(() =>
    teacher.heard.some((m) => {
      const x = JSON.parse(m) as { type?: string; question?: string };
      return x.type === 'answer' && x.question === name;
    }),
  );
}
