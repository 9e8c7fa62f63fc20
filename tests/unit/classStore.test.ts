/**
 * The class store on disk (server/classStore.mjs), and a classroom process
 * over it: what a class did is on disk before the server says it is kept,
 * survives the process, and is deleted when the class ends. A file half
 * written by a process that died, or one that does not read, harms nothing.
 */
import { describe, expect, it } from 'vitest';
import { readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { joinClass, newClass, until } from './classClient';
import { freshDir, startProcess } from './classroomProcess';
// @ts-expect-error (a JavaScript module: the server runs on Node without a build)
import { fileStore } from '../../server/classStore.mjs';

const record = { id: 'A'.repeat(22), code: 'ABCDEF', token: 't'.repeat(43), lastActive: 1000 };

describe('the class store on disk', () => {
  it('keeps a student’s first answer, the latest and the tries, on disk once the write resolves; a second store over the folder reads them back', async () => {
    const dir = freshDir();
    const store = await fileStore(dir);
    await store.save(record);
    const first = await store.answer(record.id, 'compute:7:2', 'k1', 'Ada', { numbers: [1] }, 10);
    expect(first).toEqual({
      nickname: 'Ada',
      first: { answer: { numbers: [1] }, at: 10 },
      latest: { answer: { numbers: [1] }, at: 10 },
      tries: 1,
    });
    await store.answer(record.id, 'compute:7:2', 'k1', 'Ada', { numbers: [2] }, 20);
    // (A question whose name is an object's own key is a question like any other.)
    await store.answer(record.id, '__proto__', 'k2', '', { kept: true }, 30);
    const onDisk = JSON.parse(readFileSync(join(dir, `${record.id}.json`), 'utf8'));
    expect(onDisk.answers['compute:7:2'].k1).toEqual({
      nickname: 'Ada',
      first: { answer: { numbers: [1] }, at: 10 },
      latest: { answer: { numbers: [2] }, at: 20 },
      tries: 2,
    });
    const again = await fileStore(dir);
    expect(await again.find(record.id)).toEqual(record);
    expect(await again.idOfCode('ABCDEF')).toBe(record.id);
    expect(await again.answers(record.id, 'compute:7:2')).toEqual([['k1', onDisk.answers['compute:7:2'].k1]]);
    expect(await again.answers(record.id, '__proto__')).toEqual([
      [
        'k2',
        {
          nickname: '',
          first: { answer: { kept: true }, at: 30 },
          latest: { answer: { kept: true }, at: 30 },
          tries: 1,
        },
      ],
    ]);
    expect(await again.answers(record.id, 'other')).toEqual([]);
    // The document, kept as one update.
    await again.storeDoc(record.id, Uint8Array.of(1, 2, 3));
    expect([...((await (await fileStore(dir)).fetchDoc(record.id)) ?? [])]).toEqual([1, 2, 3]);
    // The class ends: nothing of it is left.
    await again.remove(record);
    expect(readdirSync(dir)).toEqual([]);
    await again.storeDoc(record.id, Uint8Array.of(4));
    expect(readdirSync(dir)).toEqual([]);
  });

  it('300 answers given at once are all kept', async () => {
    const dir = freshDir();
    const store = await fileStore(dir);
    await store.save(record);
    await Promise.all(
      Array.from({ length: 300 }, (_, i) => store.answer(record.id, 'pixel:1:2', `s${i}`, '', { numbers: [i, i] }, i)),
    );
    expect((await (await fileStore(dir)).answers(record.id, 'pixel:1:2')).length).toBe(300);
  });

  it('a file half written (a process that died mid-write) is cleared; a record that does not read is logged and left alone', async () => {
    const dir = freshDir();
    writeFileSync(join(dir, `${record.id}.json.abc123.tmp`), '{"id":');
    writeFileSync(join(dir, `${'B'.repeat(22)}.json`), 'not json');
    const said: string[] = [];
    const store = await fileStore(dir, (m: string) => said.push(m));
    expect(await store.all()).toEqual([]);
    expect(readdirSync(dir)).toEqual([`${'B'.repeat(22)}.json`]);
    expect(said.join()).toMatch(/does not read/);
  });
});

describe('a classroom process over the store', () => {
  it('stopped (SIGTERM) and started again: the class, the teacher’s scene and every answer are there; ended, they are gone from disk', async () => {
    const dir = freshDir();
    let server = await startProcess({ CLASSROOM_DATA: dir });
    const c = await newClass(server.url);
    const teacher = joinClass(server.url, c.id, c.teacherToken);
    const student = joinClass(server.url, c.id, `student/${'s'.repeat(22)}:Ada`);
    await Promise.all([teacher.synced, student.synced]);
    teacher.state().set('scene', '{"question":{"id":"compute:7:2","revealed":false}}');
    expect(await until(() => student.state().get('scene') !== undefined)).toBe(true);
    student.provider.sendStateless(
      JSON.stringify({ type: 'answer', question: 'compute:7:2', answer: { numbers: [1, 2, 3, 4] } }),
    );
    expect(await until(() => student.heard.includes(JSON.stringify({ type: 'kept', question: 'compute:7:2' })))).toBe(
      true,
    );
    teacher.close();
    student.close();
    await server.stop('SIGTERM');

    server = await startProcess({ CLASSROOM_DATA: dir }, server.port);
    expect(await (await fetch(`${server.url}/classroom/code/${c.code}`)).json()).toEqual({ id: c.id });
    const back = joinClass(server.url, c.id, c.teacherToken);
    await back.synced;
    expect(back.state().get('scene')).toBe('{"question":{"id":"compute:7:2","revealed":false}}');
    back.provider.sendStateless(JSON.stringify({ type: 'recall', question: 'compute:7:2' }));
    expect(await until(() => back.heard.some((m) => JSON.parse(m).type === 'answers'))).toBe(true);
    const all = JSON.parse(back.heard.find((m) => JSON.parse(m).type === 'answers')!);
    expect(all).toEqual({
      type: 'answers',
      question: 'compute:7:2',
      answers: [
        {
          from: 's'.repeat(22),
          nickname: 'Ada',
          answer: { numbers: [1, 2, 3, 4] },
          first: { numbers: [1, 2, 3, 4] },
          tries: 1,
          at: expect.any(Number),
        },
      ],
    });
    // The same student, reconnected, answers again: the first answer stays, the tries count on.
    const again = joinClass(server.url, c.id, `student/${'s'.repeat(22)}:Ada`);
    await again.synced;
    again.provider.sendStateless(
      JSON.stringify({ type: 'answer', question: 'compute:7:2', answer: { numbers: [5, 6, 7, 8] } }),
    );
    expect(await until(() => back.heard.some((m) => JSON.parse(m).type === 'answer'))).toBe(true);
    expect(JSON.parse(back.heard.find((m) => JSON.parse(m).type === 'answer')!)).toMatchObject({
      from: 's'.repeat(22),
      answer: { numbers: [5, 6, 7, 8] },
      first: { numbers: [1, 2, 3, 4] },
      tries: 2,
    });
    // The teacher ends the class: its files are deleted.
    back.provider.sendStateless(JSON.stringify({ type: 'end' }));
    expect(await until(() => readdirSync(dir).length === 0)).toBe(true);
    back.close();
    again.close();
    await server.stop();
  }, 30_000);
});
