/**
 * A second device for a test, as a student's phone on the room's Wi-Fi: a
 * network namespace of the test's own (`ip netns`), joined to this machine
 * by a veth pair with one private address on each side, and a Chromium that
 * runs inside it. That browser has only its loopback and the link: it
 * reaches the classroom server across the link, as a phone does, and
 * nothing else. Needs root (CAP_NET_ADMIN), as CI has.
 */
import { execFileSync } from 'node:child_process';
import { randomBytes } from 'node:crypto';
import { chmodSync, mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

export interface SecondDevice {
  /** This machine's end of the link: the address the device reaches the server at. */
  hostAddress: string;
  /** The device's own address. */
  deviceAddress: string;
  /** A Chromium that runs in the device's namespace (for `chromium.launch({ executablePath })`). */
  chromium: string;
  remove(): void;
}

const ip = (...args: string[]) => execFileSync('ip', args, { stdio: ['ignore', 'ignore', 'pipe'] });

/** Make the namespace, the link and the browser's launcher; `remove()` takes them away again. */
export function makeSecondDevice(): SecondDevice {
  const tag = randomBytes(3).toString('hex');
  const [ns, hostEnd, deviceEnd] = [`pv-phone-${tag}`, `pvh${tag}`, `pvd${tag}`];
  // A /30 of 10.240.0.0/12 picked at random: two addresses, this machine's and the device's.
  const [a, b] = [240 + (randomBytes(1)[0]! % 16), randomBytes(1)[0]!];
  const c = (randomBytes(1)[0]! % 64) * 4;
  const [hostAddress, deviceAddress] = [`10.${a}.${b}.${c + 1}`, `10.${a}.${b}.${c + 2}`];
  const remove = () => {
    for (const args of [
      ['netns', 'del', ns],
      ['link', 'del', hostEnd],
    ])
      try {
        ip(...args);
      } catch {
        // (already gone: deleting the namespace takes the link's ends with it)
      }
  };
  try {
    ip('netns', 'add', ns);
    ip('link', 'add', hostEnd, 'type', 'veth', 'peer', 'name', deviceEnd);
    ip('link', 'set', deviceEnd, 'netns', ns);
    ip('addr', 'add', `${hostAddress}/30`, 'dev', hostEnd);
    ip('link', 'set', hostEnd, 'up');
    ip('netns', 'exec', ns, 'ip', 'addr', 'add', `${deviceAddress}/30`, 'dev', deviceEnd);
    ip('netns', 'exec', ns, 'ip', 'link', 'set', deviceEnd, 'up');
    ip('netns', 'exec', ns, 'ip', 'link', 'set', 'lo', 'up');
  } catch (e) {
    remove();
    const why = e instanceof Error && 'stderr' in e ? String((e as { stderr: Buffer }).stderr) : String(e);
    throw new Error(`a second device needs a network namespace (ip netns, as root): ${why}`);
  }
  const dir = mkdtempSync(join(tmpdir(), 'second-device-'));
  const chromium = join(dir, 'chromium');
  writeFileSync(
    chromium,
    `#!/bin/sh\nexec ip netns exec ${ns} ${process.env.CHROMIUM_PATH ?? '/usr/bin/chromium'} "$@"\n`,
  );
  chmodSync(chromium, 0o755);
  return { hostAddress, deviceAddress, chromium, remove };
}
