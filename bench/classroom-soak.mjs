/**
 * The classroom's soak (`SOAK=1 npm run bench:classroom`; a benchmark, not a
 * test): STUDENTS students (300) for SOAK_MINUTES (10) on two server
 * processes sharing the class through Redis (one process when Debian's
 * redis-server is missing). Meanwhile the teacher's page reloads every
 * minute (its connection closed, a new one made, the open question's
 * answers asked for again, as the page does), the second process is
 * stopped and started again twice, and a question is asked every 30 s,
 * which every student answers once, sending again until the server says it
 * has kept the answer (a page whose server went away does that by hand).
 *
 * It reports the answers given (one per student and question, each kept by
 * the server's word) against the answers the teacher holds at the end
 * (every question's, asked for by a fresh teacher connection; goal: equal),
 * the follow latency (a teacher's change to each student's copy, every 2 s:
 * median and p95; the copies that came within 20 s of a restart apart) and
 * the first process's memory each minute, after a garbage collection, from
 * the first minute to the end (goal: within 10 %).
 * Results go to bench/classroom-soak.json.
 */
import { writeFileSync } from 'node:fs';
import { client, pct, sleep, spawnServer, startRedis } from './classroomPeers.mjs';

const STUDENTS = Number(process.env.STUDENTS ?? 300);
const MINUTES = Number(process.env.SOAK_MINUTES ?? 10);
const MS = MINUTES * 60_000;

const redis = await startRedis();
const servers = redis ? [await spawnServer(redis), await spawnServer(redis)] : [await spawnServer(null)];
const c = await (await fetch(`${servers[0].url}/classroom/new`, { method: 'POST' })).json();

/** The teacher's scene: a question (or none) and the time it was written, for the follow latency. */
let question = null;
const asked = [];
let teacher = null;
let heldNow = 0;
const connectTeacher = async () => {
  teacher?.close();
  const held = new Map();
  teacher = client(
    servers[0].url,
    c.id,
    c.teacherToken,
    () => {},
    (text) => {
      const m = JSON.parse(text);
      if (m.type === 'answer' && m.question === question) held.set(m.from, m);
      if (m.type === 'answers' && m.question === question) for (const a of m.answers) held.set(a.from, a);
      heldNow = held.size;
    },
  );
  await teacher.synced;
  if (question) teacher.provider.sendStateless(JSON.stringify({ type: 'recall', question }));
};
await connectTeacher();
const publish = () =>
  teacher.state.set('scene', JSON.stringify({ question, sentAt: performance.now(), pad: 'x'.repeat(2000) }));

const latencies = [];
const afterRestart = [];
const restartedAt = [];
const given = new Set();
const kept = new Set();
let sends = 0;
const students = [];
for (let i = 0; i < STUDENTS; i++) {
  const key = `soak${String(i).padStart(18, '0')}`;
  let answering = null;
  const s = client(
    servers[i % servers.length].url,
    c.id,
    `student/${key}:s${i}`,
    (text) => {
      const scene = JSON.parse(text);
      const t = performance.now();
      // (A copy that comes with a reconnection after a restart is late by the outage: counted apart.)
      (restartedAt.some((r) => t - r >= 0 && t - r < 20_000) ? afterRestart : latencies).push(t - scene.sentAt);
      const q = scene.question;
      if (!q || given.has(`${q} ${key}`) || answering === q) return;
      answering = q;
      // Each student answers within 5 s of the question, and sends again every 3 s until the server has kept it.
      const send = () => {
        if (kept.has(`${q} ${key}`)) return;
        sends++;
        given.add(`${q} ${key}`);
        s.provider.sendStateless(JSON.stringify({ type: 'answer', question: q, answer: { numbers: [i, i % 7] } }));
        setTimeout(send, 3000);
      };
      setTimeout(send, Math.random() * 5000);
    },
    (text) => {
      const m = JSON.parse(text);
      if (m.type === 'kept') kept.add(`${m.question} ${key}`);
    },
  );
  students.push(s);
  if (i % 25 === 24) await Promise.all(students.slice(-25).map((x) => x.synced));
}
await Promise.all(students.map((x) => x.synced));
await sleep(2000);
const memoryAtStart = (await servers[0].health()).memory;
console.log(
  `soak: ${STUDENTS} students on ${servers.length} process${servers.length > 1 ? 'es' : ''} for ${MINUTES} min; memory after joining ${(memoryAtStart.heapUsed / 1e6).toFixed(1)} MB heap, ${(memoryAtStart.rss / 1e6).toFixed(1)} MB resident`,
);

const t0 = performance.now();
const elapsed = () => performance.now() - t0;
let reloads = 0;
let restarts = 0;
const restartAt = [MS / 3, (2 * MS) / 3];
let nextQuestion = 0;
let nextReload = 60_000;
let k = 0;
/** The first process's memory each minute (after a garbage collection). */
const samples = [];
let nextSample = 60_000;
while (elapsed() < MS) {
  if (elapsed() >= nextSample) {
    samples.push({ minute: Math.round(elapsed() / 60_000), ...(await servers[0].health()).memory });
    nextSample += 60_000;
  }
  if (elapsed() >= nextQuestion) {
    question = `compute:${1000 + k++}:2`;
    asked.push(question);
    nextQuestion += 30_000;
  }
  if (elapsed() >= nextReload) {
    await connectTeacher();
    reloads++;
    nextReload += 60_000;
  }
  if (servers[1] && restarts < restartAt.length && elapsed() >= restartAt[restarts]) {
    restartedAt.push(performance.now());
    await servers[1].restart();
    restarts++;
    console.log(`soak: ${(elapsed() / 60_000).toFixed(1)} min: the second process restarted`);
  }
  publish();
  await sleep(2000);
}
// The last question's answers: the students have 5 s, and 3 s more to send again.
await sleep(10_000);
const memoryAtEnd = (await servers[0].health()).memory;

// A fresh teacher connection asks for every question's answers: what the class holds at the end.
const tally = new Map();
const last = client(
  servers[0].url,
  c.id,
  c.teacherToken,
  () => {},
  (text) => {
    const m = JSON.parse(text);
    if (m.type === 'answers') tally.set(m.question, m.answers.length);
  },
);
await last.synced;
for (const q of asked) last.provider.sendStateless(JSON.stringify({ type: 'recall', question: q }));
for (let i = 0; i < 200 && tally.size < asked.length; i++) await sleep(50);
const held = [...tally.values()].reduce((a, b) => a + b, 0);
last.close();
teacher.close();
for (const s of students) s.close();
for (const s of servers) await s.stop();
redis?.stop();

// The soak's start: the first minute's sample, once the class has answered its first questions and the teacher has reloaded
// (the memory two seconds after joining is also reported).
const start = samples[0] ?? memoryAtStart;
const change = (memoryAtEnd.heapUsed - start.heapUsed) / start.heapUsed;
const result = {
  date: new Date().toISOString(),
  students: STUDENTS,
  minutes: MINUTES,
  processes: servers.length,
  questions: asked.length,
  teacherReloads: reloads,
  processRestarts: restarts,
  answers: {
    given: given.size,
    keptByTheServersWord: kept.size,
    heldByTheTeacherAtTheEnd: held,
    sends,
    heldByTheTeacherPageAtTheEnd: heldNow,
  },
  follow: {
    copies: latencies.length,
    medianMs: +pct(latencies, 50).toFixed(1),
    p95Ms: +pct(latencies, 95).toFixed(1),
    withinTwentySecondsOfARestart: {
      copies: afterRestart.length,
      medianMs: +pct(afterRestart, 50).toFixed(1),
      p95Ms: +pct(afterRestart, 95).toFixed(1),
    },
  },
  memory: {
    afterJoining: memoryAtStart,
    start,
    end: memoryAtEnd,
    heapChange: +change.toFixed(3),
    everyMinute: samples,
  },
};
result.pass = held === given.size && kept.size === given.size && Math.abs(change) <= 0.1;
writeFileSync('bench/classroom-soak.json', `${JSON.stringify(result, null, 2)}\n`);
console.log(
  `soak: ${asked.length} questions, ${given.size} answers given, ${kept.size} kept by the server's word, ${held} held by the teacher at the end (${sends} sends); ${reloads} teacher reloads, ${restarts} restarts; follow ${result.follow.medianMs} ms median, ${result.follow.p95Ms} ms p95 (within 20 s of a restart: ${result.follow.withinTwentySecondsOfARestart.p95Ms} ms p95); heap ${(start.heapUsed / 1e6).toFixed(1)} → ${(memoryAtEnd.heapUsed / 1e6).toFixed(1)} MB from the first minute on (${(100 * change).toFixed(1)} %)`,
);
console.log(result.pass ? 'SOAK TARGETS MET' : 'SOAK TARGET MISSED');
console.log('written: bench/classroom-soak.json');
