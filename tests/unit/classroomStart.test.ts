/**
 * What the classroom process says when it cannot start, or loses Redis: one
 * sentence that says what to do, never a stack; and a Redis outage said once,
 * its end once, however many connections the process holds.
 */
import { describe, expect, it } from 'vitest';
import { spawn, spawnSync } from 'node:child_process';
import { createServer } from 'node:net';
import { freePort, freshDir, startProcess } from './classroomProcess';

/** Runs `node server/start.mjs` with `env` until it exits (at most 15 s); its exit code and what it wrote. */
function runToExit(env: Record<string, string>): Promise<{ code: number | null; stderr: string; stdout: string }> {
  return new Promise((done) => {
    const child = spawn(process.execPath, ['server/start.mjs'], {
      env: { ...process.env, HOST: '127.0.0.1', CLASSROOM_DATA: freshDir(), ...env },
      stdio: ['ignore', 'pipe', 'pipe'],
    });
    let stderr = '';
    let stdout = '';
    child.stderr!.on('data', (d: Buffer) => (stderr += d.toString()));
    child.stdout!.on('data', (d: Buffer) => (stdout += d.toString()));
    const timer = setTimeout(() => child.kill('SIGKILL'), 15_000);
    child.on('exit', (code) => {
      clearTimeout(timer);
      done({ code, stderr, stdout });
    });
  });
}

/** One line, beginning with "classroom:", with no stack frame in it. */
const oneSentence = (text: string) => {
  const lines = text.trim().split('\n');
  expect(lines, text).toHaveLength(1);
  expect(lines[0]).toMatch(/^classroom: /);
  expect(text).not.toMatch(/\n\s+at |node:internal|Unhandled/);
  return lines[0]!;
};

describe('the classroom process cannot start', () => {
  it('on a port in use: it says so and how to choose another, and exits 1', async () => {
    const holder = createServer();
    const port = await new Promise<number>((done) =>
      holder.listen(0, '127.0.0.1', () => done((holder.address() as { port: number }).port)),
    );
    try {
      const r = await runToExit({ PORT: String(port) });
      expect(r.code).toBe(1);
      expect(oneSentence(r.stderr)).toBe(
        `classroom: Port ${port} on 127.0.0.1 is in use: another program (perhaps another classroom server) listens there. Stop it, or start this one on another port (PORT=${port + 1}).`,
      );
      expect(r.stdout).not.toMatch(/Ctrl\+C stops it/);
    } finally {
      holder.close();
    }
  });

  it('on an address the computer does not have (HOST)', async () => {
    // 192.0.2.1 is TEST-NET-1 (RFC 5737): no computer has it.
    const r = await runToExit({ HOST: '192.0.2.1', PORT: String(await freePort()) });
    expect(r.code).toBe(1);
    expect(oneSentence(r.stderr)).toMatch(/^classroom: This computer has no address 192\.0\.2\.1 \(HOST\)/);
  });

  it('with REDIS where nothing answers: it names the address and says what to do', async () => {
    const redisPort = await freePort();
    const r = await runToExit({ PORT: String(await freePort()), REDIS: `127.0.0.1:${redisPort}` });
    expect(r.code).toBe(1);
    expect(oneSentence(r.stderr)).toBe(
      `classroom: Redis at 127.0.0.1:${redisPort} does not answer (ECONNREFUSED). Start redis-server there, or leave REDIS unset to keep the classes in a folder.`,
    );
  });
});

const hasRedis = spawnSync('redis-server', ['--version']).status === 0;
const startRedis = (port: number) =>
  spawn('redis-server', ['--port', String(port), '--bind', '127.0.0.1', '--save', '', '--appendonly', 'no'], {
    stdio: 'ignore',
  });
const answers = (port: number) =>
  spawnSync('redis-cli', ['-p', String(port), 'ping'])
    .stdout?.toString()
    .trim() === 'PONG';
const until = async (what: () => boolean, ms = 10_000) => {
  for (const end = Date.now() + ms; !what(); ) {
    if (Date.now() > end) throw new Error('timed out');
    await new Promise((r) => setTimeout(r, 50));
  }
};

// Without redis-server the test is skipped on a developer's machine; in CI, which installs it, it runs.
describe.skipIf(!hasRedis && !process.env.CI)('a classroom process that loses its Redis', () => {
  it('says so once, goes on, and says once that it answers again', async () => {
    const redisPort = await freePort();
    let redis = startRedis(redisPort);
    await until(() => answers(redisPort));
    const server = await startProcess({ REDIS: `127.0.0.1:${redisPort}`, CLASSROOM_DATA: freshDir() });
    try {
      const down = `classroom: Redis at 127.0.0.1:${redisPort} does not answer`;
      const back = `classroom: Redis at 127.0.0.1:${redisPort} answers again.`;
      redis.kill('SIGKILL');
      await until(() => server.stderr().includes(down));
      // A class asked for meanwhile needs Redis: refused once its connection has tried again and failed (ioredis's
      // retries, each an error the process hears), while the process goes on answering.
      expect((await fetch(`${server.url}/classroom/new`, { method: 'POST' })).status).toBe(503);
      expect((await fetch(`${server.url}/classroom/health`)).ok).toBe(true);
      redis = startRedis(redisPort);
      await until(() => server.stderr().includes(back));
      // (A class made now goes through every connection back: what they would say of it is said before the answer.)
      expect((await fetch(`${server.url}/classroom/new`, { method: 'POST' })).status).toBe(200);
      const lines = server.stderr().trim().split('\n');
      expect(lines.filter((l) => l.startsWith(down))).toHaveLength(1);
      expect(lines.filter((l) => l === back)).toHaveLength(1);
      expect(server.stderr()).not.toMatch(/Unhandled error event/);
    } finally {
      await server.stop();
      redis.kill();
    }
  }, 30_000);
});
