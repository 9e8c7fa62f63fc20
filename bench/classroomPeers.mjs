/**
 * What the classroom benches share (bench/classroom-load.mjs, its soak
 * mode in bench/classroom-soak.mjs): a Node client of a class speaking the
 * server's protocol, a classroom server as a process of its own, and
 * Debian's redis-server on a port of its own.
 */
import { spawn, spawnSync } from 'node:child_process';
import { mkdtempSync } from 'node:fs';
import { createServer } from 'node:net';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import WebSocket from 'ws';
import * as Y from 'yjs';
import { HocuspocusProvider, HocuspocusProviderWebsocket } from '@hocuspocus/provider';

export const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
export const freePort = () =>
  new Promise((done) => {
    const s = createServer().listen(0, '127.0.0.1', () => {
      const p = s.address().port;
      s.close(() => done(p));
    });
  });
export const pct = (xs, p) =>
  xs.length ? [...xs].sort((a, b) => a - b)[Math.min(xs.length - 1, Math.floor((p / 100) * xs.length))] : NaN;

/** A client: one socket, one provider; `onScene` hears each new scene text, `onStateless` each message. */
export function client(url, id, token, onScene = () => {}, onStateless = () => {}) {
  const socket = new HocuspocusProviderWebsocket({
    url: `${url.replace('http', 'ws')}/classroom/ws`,
    WebSocketPolyfill: WebSocket,
  });
  let provider;
  const synced = new Promise((done, fail) => {
    provider = new HocuspocusProvider({
      websocketProvider: socket,
      name: `class/${id}`,
      token,
      document: new Y.Doc(),
      onSynced: () => done(),
      onStateless: ({ payload }) => onStateless(payload),
      onAuthenticationFailed: ({ reason }) => fail(new Error(reason)),
    });
    provider.attach();
  });
  const state = provider.document.getMap('state');
  state.observe(() => onScene(state.get('scene')));
  return {
    provider,
    synced,
    state,
    close: () => {
      provider.destroy();
      return socket.destroy();
    },
  };
}

/**
 * A classroom server, a process of its own, on `port` (a free one by default), its classes in `dir`
 * (a fresh folder by default) or in Redis; ready once it answers. `restart()` stops it (SIGTERM) and starts it again there.
 */
export async function spawnServer(
  redis,
  { port, dir = mkdtempSync(join(tmpdir(), 'classroom-bench-')), env = {} } = {},
) {
  const p = port ?? (await freePort());
  const url = `http://127.0.0.1:${p}`;
  let child;
  const start = async () => {
    child = spawn(process.execPath, ['--expose-gc', 'server/start.mjs'], {
      env: {
        ...process.env,
        HOST: '127.0.0.1',
        PORT: String(p),
        CLASSROOM_DATA: dir,
        ...(redis ? { REDIS: `${redis.host}:${redis.port}` } : {}),
        ...env,
      },
      stdio: 'ignore',
    });
    for (let i = 0; i < 200; i++) {
      try {
        if ((await fetch(`${url}/classroom/health`)).ok) return;
      } catch {
        await sleep(50);
      }
    }
    throw new Error(`the classroom server on ${url} did not start`);
  };
  const stop = () =>
    new Promise((done) => {
      if (child.exitCode !== null) return done();
      child.once('exit', () => done());
      child.kill();
    });
  await start();
  return {
    url,
    stop,
    restart: async () => {
      await stop();
      return await start();
    },
    health: async () => (await fetch(`${url}/classroom/health`)).json(),
  };
}

/** Debian's redis-server on a free port (null when it is not installed). */
export async function startRedis() {
  if (spawnSync('redis-server', ['--version']).status !== 0) return null;
  const port = await freePort();
  const child = spawn(
    'redis-server',
    ['--port', String(port), '--bind', '127.0.0.1', '--save', '', '--appendonly', 'no'],
    { stdio: 'ignore' },
  );
  for (
    let i = 0;
    i < 100 &&
    spawnSync('redis-cli', ['-p', String(port), 'ping'])
      .stdout?.toString()
      .trim() !== 'PONG';
    i++
  )
    await sleep(50);
  return { host: '127.0.0.1', port, stop: () => child.kill() };
}
