/**
 * The live classroom under a lecture hall's load (a benchmark, not a test):
 * STUDENTS simulated students (Node clients in this process speaking the
 * server's protocol, Hocuspocus over WebSockets on loopback) and one
 * teacher, first on one server process (`node server/start.mjs`, a process
 * of its own), then on two sharing the class through Redis (Debian's
 * redis-server, started here), the students spread over both.
 *
 * It reports the fan-out latency of a teacher's change (from the teacher's
 * write to each student's copy having it: median and 95th percentile over
 * CHANGES changes, target p95 ≤ 250 ms) and how many answers a second reach
 * the teacher when every student answers at once. Results go to
 * bench/classroom-load.json. Usage: node bench/classroom-load.mjs
 * (STUDENTS, CHANGES to change the load).
 */
import { spawn, spawnSync } from 'node:child_process';
import { writeFileSync } from 'node:fs';
import { createServer } from 'node:net';
import WebSocket from 'ws';
import * as Y from 'yjs';
import { HocuspocusProvider, HocuspocusProviderWebsocket } from '@hocuspocus/provider';

const STUDENTS = Number(process.env.STUDENTS ?? 300);
const CHANGES = Number(process.env.CHANGES ?? 20);
const TARGET_P95_MS = 250;

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const freePort = () => new Promise((done) => { const s = createServer().listen(0, '127.0.0.1', () => { const p = s.address().port; s.close(() => done(p)); }); });
const pct = (xs, p) => [...xs].sort((a, b) => a - b)[Math.min(xs.length - 1, Math.floor((p / 100) * xs.length))];

/** A client: one socket, one provider; `onScene` hears each new scene text. */
function client(url, id, token, onScene = () => {}, onStateless = () => {}) {
  const socket = new HocuspocusProviderWebsocket({ url: url.replace('http', 'ws') + '/classroom/ws', WebSocketPolyfill: WebSocket });
  let provider;
  const synced = new Promise((done, fail) => {
    provider = new HocuspocusProvider({ websocketProvider: socket, name: `class/${id}`, token, document: new Y.Doc(), onSynced: () => done(), onStateless: ({ payload }) => onStateless(payload), onAuthenticationFailed: ({ reason }) => fail(new Error(reason)) });
    provider.attach();
  });
  const state = provider.document.getMap('state');
  state.observe(() => onScene(state.get('scene')));
  return { provider, synced, state, close: () => (provider.destroy(), socket.destroy()) };
}

/** One run: the teacher on servers[0], the students spread over all the servers. */
async function run(servers, label) {
  const c = await (await fetch(`${servers[0].url}/classroom/new`, { method: 'POST' })).json();
  const answers = [];
  let students = 0;
  const teacher = client(servers[0].url, c.id, c.teacherToken, () => {}, (text) => {
    const m = JSON.parse(text);
    if (m.type === 'answer') answers.push(performance.now());
    if (m.type === 'count') students = m.students;
  });
  await teacher.synced;
  const sentAt = new Map();
  const latencies = [];
  const clients = [];
  const t0 = performance.now();
  for (let i = 0; i < STUDENTS; i++) {
    const s = client(servers[i % servers.length].url, c.id, `student:s${i}`, (scene) => {
      const at = sentAt.get(scene);
      if (at !== undefined) latencies.push(performance.now() - at);
    });
    clients.push(s);
    if (i % 25 === 24) await Promise.all(clients.slice(-25).map((x) => x.synced));
  }
  await Promise.all(clients.map((x) => x.synced));
  const joinedS = (performance.now() - t0) / 1000;
  for (let k = 0; k < 100 && students < STUDENTS; k++) await sleep(50);
  // The teacher's changes, 300 ms apart: each to every student (3 kB each, more than the page's state: scene, views, session).
  for (let k = 0; k < CHANGES; k++) {
    const scene = JSON.stringify({ doc: { probe: k % 8 }, k, pad: 'x'.repeat(3000) });
    sentAt.set(scene, performance.now());
    teacher.state.set('scene', scene);
    await sleep(300);
  }
  for (let k = 0; k < 100 && latencies.length < CHANGES * STUDENTS; k++) await sleep(50);
  // Every student answers at once.
  const a0 = performance.now();
  for (const s of clients) s.provider.sendStateless(JSON.stringify({ type: 'answer', question: 'pixel:1:2', answer: { numbers: [100, 200] } }));
  for (let k = 0; k < 200 && answers.length < STUDENTS; k++) await sleep(25);
  const answersS = ((answers.at(-1) ?? a0) - a0) / 1000;
  for (const s of clients) s.close();
  teacher.close();
  const result = {
    label,
    processes: servers.length,
    students: STUDENTS,
    counted: students,
    joinedInS: +joinedS.toFixed(2),
    fanOut: { changes: CHANGES, received: latencies.length, expected: CHANGES * STUDENTS, medianMs: +pct(latencies, 50).toFixed(1), p95Ms: +pct(latencies, 95).toFixed(1), maxMs: +Math.max(...latencies).toFixed(1) },
    answers: { sent: STUDENTS, received: answers.length, perSecond: +(answers.length / Math.max(answersS, 1e-3)).toFixed(0) },
  };
  result.pass = result.fanOut.received === result.fanOut.expected && result.fanOut.p95Ms <= TARGET_P95_MS && result.answers.received === STUDENTS;
  console.log(`${label}: ${STUDENTS} students joined in ${result.joinedInS} s (the teacher counted ${students}); a change reached them in ${result.fanOut.medianMs} ms median, ${result.fanOut.p95Ms} ms p95 (target ≤ ${TARGET_P95_MS}), ${latencies.length} of ${CHANGES * STUDENTS} copies; ${answers.length} answers at ${result.answers.perSecond} a second`);
  return result;
}

/** A classroom server, a process of its own, on a free port; ready once it answers. */
async function spawnServer(redis) {
  const port = await freePort();
  const child = spawn(process.execPath, ['server/start.mjs'], { env: { ...process.env, HOST: '127.0.0.1', PORT: String(port), ...(redis ? { REDIS: `${redis.host}:${redis.port}` } : {}) }, stdio: 'ignore' });
  const url = `http://127.0.0.1:${port}`;
  for (let i = 0; i < 200; i++) {
    try {
      if ((await fetch(`${url}/classroom/health`)).ok) break;
    } catch {
      await sleep(50);
    }
  }
  return { url, stop: () => child.kill() };
}

const results = [];
const one = await spawnServer(null);
results.push(await run([one], 'one process'));
one.stop();

if (spawnSync('redis-server', ['--version']).status !== 0) {
  console.log('two processes: skipped (no redis-server; Debian: apt-get install redis-server)');
} else {
  const port = await freePort();
  const redisServer = spawn('redis-server', ['--port', String(port), '--bind', '127.0.0.1', '--save', '', '--appendonly', 'no'], { stdio: 'ignore' });
  for (let i = 0; i < 100 && spawnSync('redis-cli', ['-p', String(port), 'ping']).stdout?.toString().trim() !== 'PONG'; i++) await sleep(50);
  const redis = { host: '127.0.0.1', port };
  const two = [await spawnServer(redis), await spawnServer(redis)];
  results.push(await run(two, 'two processes (Redis)'));
  for (const s of two) s.stop();
  redisServer.kill();
}
writeFileSync('bench/classroom-load.json', JSON.stringify({ date: new Date().toISOString(), targetP95Ms: TARGET_P95_MS, results }, null, 2) + '\n');
console.log(results.every((r) => r.pass) ? 'ALL TARGETS MET' : 'TARGET MISSED');
console.log('written: bench/classroom-load.json');
process.exit(0);
