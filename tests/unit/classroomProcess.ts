/**
 * A classroom server as a process of its own (`node server/start.mjs`), for
 * the tests that must see what a real process does: stay up under hostile
 * input, keep its classes over a restart.
 */
import { spawn, type ChildProcess } from 'node:child_process';
import { mkdirSync, mkdtempSync, writeFileSync } from 'node:fs';
import { createServer } from 'node:net';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

export const freePort = () =>
  new Promise<number>((done) => {
    const s = createServer().listen(0, '127.0.0.1', () => {
      const p = (s.address() as { port: number }).port;
      s.close(() => done(p));
    });
  });

/** A folder of its own for a classroom's kept classes. */
export const freshDir = () => mkdtempSync(join(tmpdir(), 'classroom-'));

/** What the files beside the served site hold, so that a test can tell one of them was served. */
export const SENTINEL = 'SENTINEL-outside-the-site';

/**
 * A site of its own for a classroom server to serve (the tests need no build of the app): a page and a script,
 * in `<tmp>/one/site`. Beside it lie the files a path that climbs out would reach, each holding SENTINEL: the
 * project's folders as they are beside `dist/` (`one/dist-single/index.html`, `one/package.json`,
 * `one/server/start.mjs`), and `package.json` one level further up.
 */
export function siteDir(): string {
  const top = mkdtempSync(join(tmpdir(), 'classroom-site-'));
  const dir = join(top, 'one', 'site');
  mkdirSync(join(dir, 'assets'), { recursive: true });
  writeFileSync(
    join(dir, 'index.html'),
    '<!doctype html><html><head><title>site</title></head><body>the page</body></html>\n',
  );
  writeFileSync(join(dir, 'assets', 'app.js'), 'export {};\n');
  mkdirSync(join(top, 'one', 'dist-single'));
  mkdirSync(join(top, 'one', 'server'));
  writeFileSync(join(top, 'one', 'dist-single', 'index.html'), `<!doctype html><p>${SENTINEL}</p>\n`);
  writeFileSync(join(top, 'one', 'package.json'), JSON.stringify({ name: SENTINEL }));
  writeFileSync(join(top, 'one', 'server', 'start.mjs'), `export const sentinel = '${SENTINEL}';\n`);
  writeFileSync(join(top, 'package.json'), JSON.stringify({ name: SENTINEL }));
  return dir;
}

export interface ServerProcess {
  url: string;
  port: number;
  child: ChildProcess;
  /** What the process wrote to stderr so far. */
  stderr(): string;
  /** What it wrote to stdout so far (the addresses it printed). */
  stdout(): string;
  /** Ends the process (SIGTERM: it keeps its documents first; SIGKILL: at once) and resolves when it has. */
  stop(signal?: NodeJS.Signals): Promise<void>;
}

/**
 * Start `node server/start.mjs` with `env` on `port` (a free one by default) and `args`; resolves once it answers
 * its health check. It listens on 127.0.0.1 unless `env` says otherwise (`HOST: ''`: the command's own default).
 */
export async function startProcess(
  env: Record<string, string> = {},
  port?: number,
  args: string[] = [],
): Promise<ServerProcess> {
  const p = port ?? (await freePort());
  const child = spawn(process.execPath, ['server/start.mjs', ...args], {
    env: { ...process.env, HOST: '127.0.0.1', PORT: String(p), ...env },
    stdio: ['ignore', 'pipe', 'pipe'],
  });
  let err = '';
  let out = '';
  child.stderr!.on('data', (d: Buffer) => (err += d.toString()));
  child.stdout!.on('data', (d: Buffer) => (out += d.toString()));
  const url = `http://127.0.0.1:${p}`;
  for (let i = 0; ; i++) {
    try {
      if ((await fetch(`${url}/classroom/health`)).ok) break;
    } catch {
      if (i > 200 || child.exitCode !== null) throw new Error(`the classroom process did not start: ${err}`);
      await new Promise((r) => setTimeout(r, 50));
    }
  }
  return {
    url,
    port: p,
    child,
    stderr: () => err,
    stdout: () => out,
    stop: (signal = 'SIGTERM') =>
      new Promise<void>((done) => {
        if (child.exitCode !== null) return done();
        child.once('exit', () => done());
        child.kill(signal);
      }),
  };
}
