/**
 * The classroom server in a room (server/addresses.mjs, server/classCode.mjs,
 * server/start.mjs): where it listens and what it prints, the addresses it
 * tells a teacher's page on this computer (and no other device), the join
 * page's path, and a code read as a student types it. Expected values are
 * written out by hand; the interfaces are made up, so nothing depends on
 * this machine's.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { networkInterfaces } from 'node:os';
import { request } from 'node:http';
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { freshDir, siteDir, startProcess } from './classroomProcess';
// @ts-expect-error (a JavaScript module: the server runs on Node without a build)
import { addressLines, isLoopback, networkAddresses } from '../../server/addresses.mjs';
// @ts-expect-error (as above)
import { canonicalCode, CODE_LETTERS, newCode } from '../../server/classCode.mjs';
// @ts-expect-error (as above)
import { startClassroom } from '../../server/start.mjs';
// @ts-expect-error (as above)
import { CSP } from '../../server/headers.mjs';
import { newClass } from './classClient';

/** An interface as os.networkInterfaces gives one. */
const nic = (address: string, family: 'IPv4' | 'IPv6', internal = false) => ({
  address,
  family,
  internal,
  netmask: '',
  mac: '',
  cidr: null,
});
const INTERFACES = {
  lo: [nic('127.0.0.1', 'IPv4', true), nic('::1', 'IPv6', true)],
  docker0: [nic('172.17.0.1', 'IPv4')],
  eth0: [nic('203.0.113.7', 'IPv4'), nic('fe80::1', 'IPv6'), nic('2001:db8::7', 'IPv6')],
  wlan0: [nic('192.168.1.23', 'IPv4'), nic('fe80::2', 'IPv6')],
};

describe('where students reach the server', () => {
  it('loopback is 127.0.0.0/8, localhost and ::1, with or without brackets', () => {
    for (const h of ['127.0.0.1', '127.1.2.3', 'localhost', 'app.localhost', '::1', '[::1]', 'LOCALHOST'])
      expect(isLoopback(h), h).toBe(true);
    for (const h of ['0.0.0.0', '::', '192.168.1.23', '10.0.0.1', 'class.example.org', '128.0.0.1'])
      expect(isLoopback(h), h).toBe(false);
  });

  it('listening on 0.0.0.0: every interface’s IPv4 address but loopback, private ones first, a container’s bridge last', () => {
    expect(networkAddresses('0.0.0.0', 8787, INTERFACES)).toEqual([
      { url: 'http://192.168.1.23:8787', address: '192.168.1.23', interface: 'wlan0' },
      { url: 'http://203.0.113.7:8787', address: '203.0.113.7', interface: 'eth0' },
      { url: 'http://172.17.0.1:8787', address: '172.17.0.1', interface: 'docker0' },
    ]);
  });

  it('listening on ::, IPv6 too (in brackets), less link-local addresses, which need a zone to be opened', () => {
    expect(networkAddresses('::', 80, INTERFACES).map((a: { url: string }) => a.url)).toEqual([
      'http://192.168.1.23:80',
      'http://203.0.113.7:80',
      'http://[2001:db8::7]:80',
      'http://172.17.0.1:80',
    ]);
  });

  it('listening on one address: that one; on loopback: none', () => {
    expect(networkAddresses('192.168.1.23', 8787, INTERFACES)).toEqual([
      { url: 'http://192.168.1.23:8787', address: '192.168.1.23', interface: 'wlan0' },
    ]);
    expect(networkAddresses('127.0.0.1', 8787, INTERFACES)).toEqual([]);
    expect(networkAddresses('0.0.0.0', 8787, { lo: INTERFACES.lo })).toEqual([]);
  });

  it('prints a Local line and a Network line per address, or why there is none, as Vite does', () => {
    const two = networkAddresses('0.0.0.0', 8787, { wlan0: INTERFACES.wlan0, eth0: INTERFACES.eth0 });
    expect(addressLines('0.0.0.0', 8787, two)).toEqual([
      '  Local:   http://127.0.0.1:8787/',
      '  Network: http://192.168.1.23:8787/  (wlan0)',
      '  Network: http://203.0.113.7:8787/  (eth0)',
      "Students join at http://192.168.1.23:8787/join with the class's code, or by its QR code or link.",
    ]);
    expect(addressLines('127.0.0.1', 8787, []).join('\n')).toMatch(
      /Network: none: this server listens on this computer only, so students' devices cannot join\.\n.*without --local/,
    );
    expect(addressLines('0.0.0.0', 8787, []).join('\n')).toContain('Network: none yet: this computer is on no network');
  });
});

describe('a class code as a student types it', () => {
  it('is 6 characters of Crockford’s base 32: no I, L, O or U', () => {
    expect(CODE_LETTERS).toBe('0123456789ABCDEFGHJKMNPQRSTVWXYZ');
    const codes = Array.from({ length: 500 }, () => newCode());
    for (const c of codes) expect(c).toMatch(/^[0-9A-HJKMNP-TV-Z]{6}$/);
    // (500 draws of 32 letters: every letter comes up, so none is left out by mistake.)
    expect(new Set(codes.join('')).size).toBe(32);
  });

  it('reads any case, spaces and dashes, full-width letters, O as 0 and I or L as 1', () => {
    const cases: [string, string | null][] = [
      ['K7P2QX', 'K7P2QX'],
      ['k7p 2qx', 'K7P2QX'],
      ['  k7p-2qx  ', 'K7P2QX'],
      ['K7P.2Q_X', 'K7P2QX'],
      ['ＫＴＰ２ＱＸ', 'KTP2QX'],
      ['1O1O1O', '101010'],
      ['IlLiOo', '111100'],
      // A code made before the alphabet left out L and U: L reads as 1 (as it was kept), U stays.
      ['ABLU23', 'AB1U23'],
      ['K7P2Q', null],
      ['K7P2QXY', null],
      ['K7P2Q!', null],
      ['', null],
      ['x'.repeat(40), null],
    ];
    for (const [typed, code] of cases) expect(canonicalCode(typed), typed).toBe(code);
  });
});

describe('the server process', () => {
  it('from the command line, listens on the network by default and prints every address; --local and HOST keep it on this computer', async () => {
    const ours = Object.values(networkInterfaces())
      .flat()
      .filter((i) => i && !i.internal && i.family === 'IPv4')
      .map((i) => i!.address);
    const open = await startProcess({ HOST: '', CLASSROOM_DATA: freshDir() });
    const local = await startProcess({ HOST: '', CLASSROOM_DATA: freshDir() }, undefined, ['--local']);
    const pinned = await startProcess({ HOST: '127.0.0.1', CLASSROOM_DATA: freshDir() });
    try {
      expect(open.stdout()).toContain(`Local:   http://127.0.0.1:${open.port}/`);
      for (const a of ours) expect(open.stdout()).toContain(`Network: http://${a}:${open.port}/`);
      // A page on this computer hears the same addresses, read now.
      const heard = await (await fetch(`${open.url}/classroom/addresses`)).json();
      expect(heard).toEqual({ network: true, addresses: expect.any(Array) });
      expect(heard.addresses.map((a: { address: string }) => a.address).sort()).toEqual([...ours].sort());
      for (const p of [local, pinned]) {
        expect(p.stdout()).toContain(
          "Network: none: this server listens on this computer only, so students' devices cannot join.",
        );
        expect(await (await fetch(`${p.url}/classroom/addresses`)).json()).toEqual({ network: false, addresses: [] });
      }
    } finally {
      await Promise.all([open, local, pinned].map((p) => p.stop()));
    }
  });
});

describe('the server in a room', () => {
  type Server = { url: string; stop(): Promise<void> };
  let server: Server;
  beforeAll(async () => {
    const root = siteDir();
    mkdirSync(join(root, 'join'));
    writeFileSync(join(root, 'join', 'index.html'), '<!doctype html><title>join</title>\n');
    mkdirSync(join(root, 'empty'));
    server = await startClassroom({
      port: 0,
      quiet: true,
      root,
      dir: freshDir(),
      trustProxy: true,
      limits: { codesPerMinute: 8 },
      log: () => {},
    });
  });
  afterAll(() => server.stop());

  /** A request as it is written, with these headers. */
  const get = (path: string, headers: Record<string, string> = {}) =>
    new Promise<{ status: number; headers: Record<string, unknown>; body: string }>((done, fail) => {
      const r = request({ host: '127.0.0.1', port: new URL(server.url).port, path, headers }, (res) => {
        let body = '';
        res.on('data', (d) => (body += d));
        res.on('end', () => done({ status: res.statusCode!, headers: res.headers, body }));
      });
      r.on('error', fail);
      r.end();
    });

  it('tells its addresses to a page on this computer only: another device, as a proxy says, is answered 404', async () => {
    expect((await get('/classroom/addresses')).status).toBe(200);
    expect((await get('/classroom/addresses', { 'x-forwarded-for': '192.168.1.50' })).status).toBe(404);
  });

  it('serves a folder’s page at its path with a slash: /join is sent to join/, a folder without a page is 404', async () => {
    const r = await get('/join');
    expect(r.status).toBe(301);
    expect(r.headers.location).toBe('join/');
    expect(r.headers['content-security-policy']).toBe(CSP);
    expect((await get('/join/')).body).toContain('<title>join</title>');
    expect((await get('/empty')).status).toBe(404);
    // (A path that the URL parser turns into //join stays on this host: the redirect names the folder alone.)
    const odd = await get('/.//join');
    expect(odd.headers.location).toBe('join/');
  });

  it('finds a class by its code as typed, says 400 for what cannot be a code, 404 for no class, and 429 past codesPerMinute', async () => {
    const c = await newClass(server.url);
    const typed = `${c.code.slice(0, 3).toLowerCase()} ${c.code.slice(3)}`.replace(/0/g, 'o').replace(/1/g, 'I');
    const found = await get(`/classroom/code/${encodeURIComponent(typed)}`);
    expect(found.status).toBe(200);
    expect(JSON.parse(found.body)).toEqual({ id: c.id });
    const other = c.code === 'ZZZZZZ' ? 'YYYYYY' : 'ZZZZZZ';
    expect((await get(`/classroom/code/${other}`)).status).toBe(404);
    expect((await get('/classroom/code/AB%20C')).status).toBe(400);
    expect((await get('/classroom/code/%E0%A4%A')).status).toBe(400);
    // Eight a minute from this address (as the proxy says), then Retry-After; another address is not held up.
    const from = { 'x-forwarded-for': '10.9.9.9' };
    const statuses = [];
    for (let i = 0; i < 9; i++) statuses.push((await get(`/classroom/code/${other}`, from)).status);
    expect(statuses).toEqual([404, 404, 404, 404, 404, 404, 404, 404, 429]);
    expect((await get(`/classroom/code/${c.code}`, { 'x-forwarded-for': '10.9.9.8' })).status).toBe(200);
  });
});
