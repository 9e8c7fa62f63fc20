// @ts-check
/**
 * Where students' devices can reach this server: the addresses of this
 * machine's network interfaces that the server listens on, as Vite's
 * `--host` prints them. Nothing here sends a packet: the interfaces are read
 * from the operating system (os.networkInterfaces), never probed.
 */
import { networkInterfaces } from 'node:os';

/** The host a server listens on when the class is for this machine only (`--local`). */
export const LOCAL_HOST = '127.0.0.1';
/** The host it listens on by default: every IPv4 interface, so that the room's devices reach it. */
export const NETWORK_HOST = '0.0.0.0';

/** Whether `host` (a host name or address, IPv6 with or without brackets) is this machine's loopback. */
export function isLoopback(host) {
  const h = String(host)
    .replace(/^\[|\]$/g, '')
    .toLowerCase();
  return (
    h === 'localhost' ||
    h.endsWith('.localhost') ||
    h === '::1' ||
    /^127(\.\d{1,3}){3}$/.test(h) ||
    h === '::ffff:127.0.0.1'
  );
}

/** Interfaces of containers, virtual machines and tunnels, which no device in the room can reach: offered last. */
const VIRTUAL = /^(docker|br-|veth|virbr|vboxnet|vmnet|lxc|lxd|cni|flannel|podman|tun|tap|utun|zt|tailscale|wg)/i;

/** A private IPv4 address (RFC 1918): a school's or a home's network. */
const isPrivate = (a) => /^(10\.|192\.168\.|172\.(1[6-9]|2\d|3[01])\.)/.test(a);

/**
 * The addresses a server listening on `host` can be reached at from other
 * devices, each `{ url, address, interface }` with `url` its `http://` base
 * for `port`: every non-internal interface's for a wildcard host (`0.0.0.0`:
 * IPv4; `::` IPv6 too, less link-local addresses, which need a zone to be
 * opened), the host itself for a specific address, none for loopback.
 * Private IPv4 addresses come first, then the other IPv4, then IPv6; the
 * interfaces of containers, virtual machines and tunnels after all of them.
 */
export function networkAddresses(host, port, interfaces = networkInterfaces()) {
  const wildcard = host === '0.0.0.0' || host === '::' || host === '';
  if (isLoopback(host)) return [];
  const found = [];
  for (const [name, list] of Object.entries(interfaces)) {
    for (const i of list ?? []) {
      if (i.internal) continue;
      const v6 = i.family === 'IPv6' || /** @type {unknown} */ (i.family) === 6;
      if (wildcard ? v6 && (host !== '::' || /^fe80:/i.test(i.address)) : i.address !== host) continue;
      found.push({ url: `http://${v6 ? `[${i.address}]` : i.address}:${port}`, address: i.address, interface: name });
    }
  }
  if (!wildcard && found.length === 0)
    found.push({ url: `http://${host.includes(':') ? `[${host}]` : host}:${port}`, address: host, interface: '' });
  const rank = (a) =>
    (VIRTUAL.test(a.interface) ? 3 : 0) + (a.address.includes(':') ? 2 : isPrivate(a.address) ? 0 : 1);
  return found.sort((a, b) => rank(a) - rank(b));
}

/**
 * What the server prints when it starts, as Vite does: the Local address,
 * and a Network line per address students can use, or why there is none.
 */
export function addressLines(host, port, addresses) {
  const local = `http://${isLoopback(host) || host === '0.0.0.0' || host === '::' ? LOCAL_HOST : host}:${port}/`;
  const lines = [`  Local:   ${local}`];
  if (isLoopback(host))
    lines.push(
      "  Network: none: this server listens on this computer only, so students' devices cannot join.",
      '           Start it without --local (and without HOST=127.0.0.1) for a class in a room.',
    );
  else if (addresses.length === 0)
    lines.push(
      "  Network: none yet: this computer is on no network. Join the room's Wi-Fi; the page then offers its address.",
    );
  else {
    for (const a of addresses) lines.push(`  Network: ${a.url}/${a.interface ? `  (${a.interface})` : ''}`);
    lines.push(`Students join at ${addresses[0].url}/join with the class's code, or by its QR code or link.`);
  }
  return lines;
}
