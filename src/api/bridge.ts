/**
 * The postMessage bridge: window.pipeline for a page that embeds the
 * visualizer in a (cross-origin) iframe, such as a slide deck. See docs/api.md.
 *
 *   request  { pipeline: 1, id, method, args }      → reply { pipeline: 1, id, result } or { pipeline: 1, id, error }
 *   events   { pipeline: 1, event: 'ready' | 'change' | 'view' | 'session', … }
 *
 * Who may talk to it: without `allow`, the parent window only (whatever its
 * origin: the page that embeds it); with `allow=https://a.example,…`, only
 * windows of those origins. Everyone else is ignored, without a reply.
 * Every request is validated against the schema below before anything runs.
 */
import * as v from 'valibot';
import { SPACES } from '../core/pipeline/spaces';
import { API_EVENTS, type ApiEvent, type PipelineApi } from './pipelineApi';

export const BRIDGE_VERSION = 1;
export { parseAllow } from './allow';

/** An argument that is there (a missing one is not `undefined` passed on). */
const arg = v.custom<unknown>((x) => x !== undefined, 'an argument is missing');
const none = v.strictTuple([]);
/** A part's or a vertex's number. */
const index = (what: string) =>
  v.optional(v.pipe(v.number(`${what} must be a number`), v.integer(`${what} must be a whole number`)));
/** Which part (matrices) or which part and vertex (probe); none: the part in hand, the probed vertex. */
const ofPart = v.strictObject({ part: index('part') }, 'the argument is { part }, or none for the part in hand');
const ofVertex = v.strictObject(
  { part: index('part'), vertex: index('vertex') },
  'the argument is { part, vertex }, or none for the probed vertex',
);
/** The methods of window.pipeline that a message may call, with their arguments. */
const METHODS = {
  getState: none,
  setState: v.strictTuple([arg]),
  matrices: v.strictTuple([v.optional(ofPart)]),
  probe: v.strictTuple([v.optional(ofVertex)]),
  undo: none,
  redo: none,
  getView: none,
  setView: v.strictTuple([arg]),
  getSession: none,
  setSession: v.strictTuple([arg]),
  /** A PNG data URL of one view (its name) or of all the views shown (no argument). */
  png: v.strictTuple([v.optional(v.picklist(SPACES, `the view must be one of ${SPACES.join(', ')}`))]),
  /** A practice set: an action of pipeline.practice (start, state, answer, next, summary, leave) and its argument. */
  practice: v.strictTuple([v.pipe(v.string(), v.maxLength(20)), v.optional(v.unknown())]),
  /** The vertex shader: set (its source), get, reset. */
  shader: v.strictTuple([
    v.picklist(['set', 'get', 'reset'], 'shader takes set, get or reset'),
    v.optional(v.unknown()),
  ]),
  /** Send the events of that kind to the sender from now on. */
  subscribe: v.strictTuple([v.picklist(API_EVENTS, `the event must be one of ${API_EVENTS.join(', ')}`)]),
  unsubscribe: v.strictTuple([v.picklist(API_EVENTS, `the event must be one of ${API_EVENTS.join(', ')}`)]),
} as const;
/** The issues whose messages are the bridge's own words (the rest are valibot's), said after "takes …". */
const SAID = ['picklist', 'strict_object', 'number', 'integer'];
export type BridgeMethod = keyof typeof METHODS;
export const BRIDGE_METHODS = Object.keys(METHODS) as BridgeMethod[];

const RequestSchema = v.strictObject(
  {
    pipeline: v.literal(BRIDGE_VERSION, `pipeline must be ${BRIDGE_VERSION}, the version of this bridge`),
    id: v.optional(
      v.union(
        [v.pipe(v.string(), v.maxLength(200)), v.pipe(v.number(), v.finite())],
        'id must be a string or a number',
      ),
    ),
    method: v.picklist(BRIDGE_METHODS, `method must be one of ${BRIDGE_METHODS.join(', ')}`),
    args: v.optional(v.array(v.unknown(), 'args must be a list'), []),
  },
  (i) =>
    i.expected === 'never'
      ? `“${String(i.input)}” is not a field of a request (pipeline, id, method, args)`
      : 'a request must be an object',
);

export type Reply =
  | { pipeline: 1; id: string | number | null; result: unknown }
  | { pipeline: 1; id: string | number | null; error: { message: string } };

const has = (data: object, key: string) => Object.hasOwn(data, key);
/**
 * Whether a message is meant for the bridge at all: other libraries post
 * messages too, and a bridge's own replies and events (result, error, event)
 * are never answered, or two bridges that hear each other (or one page that
 * allows its own origin) would answer each other's answers for ever.
 */
export const isForBridge = (data: unknown): boolean =>
  typeof data === 'object' &&
  data !== null &&
  has(data, 'pipeline') &&
  !has(data, 'result') &&
  !has(data, 'error') &&
  !has(data, 'event');

/** Answer one request through the API. Never rejects: a bad request gets an error reply. */
export async function handleRequest(
  api: PipelineApi,
  data: unknown,
  subscribe: (event: ApiEvent, on: boolean) => void,
): Promise<Reply> {
  const parsed = v.safeParse(RequestSchema, data);
  const rawId = (data as { id?: unknown }).id;
  const id = typeof rawId === 'string' || (typeof rawId === 'number' && Number.isFinite(rawId)) ? rawId : null;
  if (!parsed.success) return { pipeline: 1, id, error: { message: parsed.issues.map((i) => i.message).join('; ') } };
  const { method, args } = parsed.output;
  const a = v.safeParse(METHODS[method], args);
  if (!a.success) {
    const want = METHODS[method].items.length;
    return {
      pipeline: 1,
      id,
      error: {
        message: `${method} takes ${want === 0 ? 'no arguments' : want === 1 ? 'one argument' : `${want} arguments`}${a.issues[0] && SAID.includes(a.issues[0].type) ? `: ${a.issues[0].message}` : ''}`,
      },
    };
  }
  try {
    let result: unknown;
    if (method === 'subscribe' || method === 'unsubscribe') {
      subscribe(a.output[0] as ApiEvent, method === 'subscribe');
      result = { ok: true };
    } else if (method === 'practice') {
      if (!api.practice)
        throw new Error('Practice comes with the teaching panels, which are still loading; try again in a moment.');
      const [action, value] = a.output as [string, unknown];
      const actions = Object.keys(api.practice);
      if (!actions.includes(action)) throw new Error(`practice takes one of ${actions.join(', ')}`);
      result = (api.practice[action as keyof typeof api.practice] as (x?: unknown) => unknown)(value);
    } else if (method === 'shader') {
      const [action, source] = a.output as ['set' | 'get' | 'reset', unknown];
      result = await (action === 'set' ? api.shader.set(source) : api.shader[action]());
    } else {
      result = await (api[method] as (...x: unknown[]) => unknown)(
        ...(a.output as unknown[]).filter((x) => x !== undefined),
      );
    }
    return { pipeline: 1, id, result };
  } catch (e) {
    return { pipeline: 1, id, error: { message: e instanceof Error ? e.message : String(e) } };
  }
}

interface Peer {
  source: MessageEventSource;
  origin: string;
  events: Set<ApiEvent>;
}

/** Start answering messages; tells the parent it is ready. Returns a function that stops it. */
export function startBridge(api: PipelineApi, allow: readonly string[], win: Window = window): () => void {
  const peers: Peer[] = [];
  const mayTalk = (e: MessageEvent) =>
    allow.length ? allow.includes(e.origin) : win.parent !== win && e.source === win.parent;
  const post = (to: { source: MessageEventSource; origin: string }, message: unknown) => {
    try {
      (to.source as Window).postMessage(message, to.origin === 'null' ? '*' : to.origin);
    } catch {
      // The peer went away (a reloaded deck): it will ask again.
    }
  };
  // Each event is listened to only while a peer has subscribed to it (a listener copies the state on every change).
  const offs = new Map<ApiEvent, () => void>();
  const listen = (event: ApiEvent) => {
    const wanted = peers.some((p) => p.events.has(event));
    if (wanted && !offs.has(event))
      offs.set(
        event,
        api.on(event, (value: unknown) => {
          const key = event === 'change' ? 'state' : event;
          for (const p of peers) if (p.events.has(event)) post(p, { pipeline: 1, event, [key]: value });
        }),
      );
    if (!wanted && offs.has(event)) {
      offs.get(event)!();
      offs.delete(event);
    }
  };
  const onMessage = (e: MessageEvent) => {
    if (!isForBridge(e.data) || !e.source || !mayTalk(e)) return;
    let peer = peers.find((p) => p.source === e.source && p.origin === e.origin);
    const subscribe = (event: ApiEvent, on: boolean) => {
      if (!peer) {
        peer = { source: e.source!, origin: e.origin, events: new Set() };
        peers.push(peer);
      }
      if (on) peer.events.add(event);
      else peer.events.delete(event);
      listen(event);
    };
    const to = { source: e.source, origin: e.origin };
    void handleRequest(api, e.data, subscribe).then((reply) => post(to, reply));
  };
  win.addEventListener('message', onMessage);
  // Ready: the parent learns that the visualizer (re)loaded and can send the state it wants.
  if (win.parent !== win) {
    const ready = { pipeline: 1, event: 'ready', version: api.version, spaces: [...api.spaces], state: api.getState() };
    for (const origin of allow.length ? allow : ['*']) {
      try {
        win.parent.postMessage(ready, origin);
      } catch {
        // No parent to tell.
      }
    }
  }
  return () => {
    win.removeEventListener('message', onMessage);
    offs.forEach((off) => {
      off();
    });
    offs.clear();
  };
}
