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
 * (STUDENTS, CHANGES to change the load); with SOAK=1 (or --soak), the soak
 * of bench/classroom-soak.mjs instead.
 */
import { writeFileSync } from 'node:fs';
import { client, pct, sleep, spawnServer, startRedis } from './classroomPeers.mjs';

if (process.env.SOAK || process.argv.includes('--soak')) {
  await import('./classroom-soak.mjs');
  process.exit(0);
}

const STUDENTS = Number(process.env.STUDENTS ?? 300);
const CHANGES = Number(process.env.CHANGES ?? 20);
const TARGET_P95_MS = 250;

/** One run: the teacher on servers[0], the students spread over all the servers. */
async function run(servers, label) {
  const c = await (await fetch(`${servers[0].url}/classroom/new`, { method: 'POST' })).json();
  const answers = [];
  let students = 0;
  const teacher = client(
    servers[0].url,
    c.id,
    c.teacherToken,
    () => {},
    (text) => {
      const m = JSON.parse(text);
      if (m.type === 'answer') answers.push(performance.now());
      if (m.type === 'count') students = m.students;
    },
  );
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
  for (const s of clients)
    s.provider.sendStateless(
      JSON.stringify({ type: 'answer', question: 'pixel:1:2', answer: { numbers: [100, 200] } }),
    );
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
    fanOut: {
      changes: CHANGES,
      received: latencies.length,
      expected: CHANGES * STUDENTS,
      medianMs: +pct(latencies, 50).toFixed(1),
      p95Ms: +pct(latencies, 95).toFixed(1),
      maxMs: +Math.max(...latencies).toFixed(1),
    },
    answers: {
      sent: STUDENTS,
      received: answers.length,
      perSecond: +(answers.length / Math.max(answersS, 1e-3)).toFixed(0),
    },
  };
  result.pass =
    result.fanOut.received === result.fanOut.expected &&
    result.fanOut.p95Ms <= TARGET_P95_MS &&
    result.answers.received === STUDENTS;
  console.log(
    `${label}: ${STUDENTS} students joined in ${result.joinedInS} s (the teacher counted ${students}); a change reached them in ${result.fanOut.medianMs} ms median, ${result.fanOut.p95Ms} ms p95 (target ≤ ${TARGET_P95_MS}), ${latencies.length} of ${CHANGES * STUDENTS} copies; ${answers.length} answers at ${result.answers.perSecond} a second`,
  );
  return result;
}

const results = [];
const one = await spawnServer(null);
results.push(await run([one], 'one process'));
await one.stop();

const redis = await startRedis();
if (!redis) {
  console.log('two processes: skipped (no redis-server; Debian: apt-get install redis-server)');
} else {
  const two = [await spawnServer(redis), await spawnServer(redis)];
  results.push(await run(two, 'two processes (Redis)'));
  for (const s of two) await s.stop();
  redis.stop();
}
writeFileSync(
  'bench/classroom-load.json',
  `${JSON.stringify({ date: new Date().toISOString(), targetP95Ms: TARGET_P95_MS, results }, null, 2)}\n`,
);
console.log(results.every((r) => r.pass) ? 'ALL TARGETS MET' : 'TARGET MISSED');
console.log('written: bench/classroom-load.json');
process.exit(0);
