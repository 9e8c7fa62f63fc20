// @ts-check
/**
 * `npm run classroom`: the built app (dist/) and the live classroom
 * (server/classroom.mjs) from one process, on HOST:PORT. From the command
 * line it listens on the network by default (0.0.0.0:8787), since a class
 * is students' devices joining a teacher's computer; `--local` (or
 * HOST=127.0.0.1) keeps it on this computer. It prints every address a
 * device can open (addresses.mjs). WebSocket connections at /classroom/ws
 * go to Hocuspocus.
 *
 * No request or frame ends the process (docs/classroom.md, "Hostile input"):
 * every handler answers what it cannot take with a status and a short
 * reason (400, 404, 405, 413, 429, 503), logged in one line without a
 * student's name; only files under `root` are served; every response
 * carries the app's Content-Security-Policy (headers.mjs).
 */
import { createServer } from 'node:http';
import { readFile, stat } from 'node:fs/promises';
import { basename, extname, isAbsolute, join, relative, resolve, sep } from 'node:path';
import { WebSocketServer } from 'ws';
import { Hocuspocus } from '@hocuspocus/server';
import { Redis } from '@hocuspocus/extension-redis';
import { Database } from '@hocuspocus/extension-database';
import { Throttle } from '@hocuspocus/extension-throttle';
import { createClassroom, LIMITS, MAX_MESSAGE } from './classroom.mjs';
import { SECURITY_HEADERS } from './headers.mjs';
import { connectionGuard } from './guards.mjs';
import { addressLines, isLoopback, LOCAL_HOST, NETWORK_HOST, networkAddresses } from './addresses.mjs';
import { checkRedis, redisClient } from './redisClient.mjs';

const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript',
  '.css': 'text/css',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.json': 'application/json',
  '.woff2': 'font/woff2',
  '.woff': 'font/woff',
  '.ttf': 'font/ttf',
  '.wasm': 'application/wasm',
};
/**
 * New WebSocket connections one client address may open a minute (Hocuspocus's throttle; a school behind one address
 * has every student on it).
 */
export const CONNECTS_PER_MINUTE = 1000;
/** WebSocket connections one process holds at once (a new one is answered 503). */
export const SOCKETS = 5000;
/** Bytes one connection may send a second, in a bucket of twice as many (the teacher's scene, some kB, ten times a second). */
export const BYTES_PER_SECOND = 1024 * 1024;

/** A path as a log line may show it: at most 80 characters, nothing that is not printable. */
const shown = (text) => JSON.stringify(String(text).slice(0, 80));

/**
 * Start the classroom server; resolves to its address and a stop function.
 * - `dir`: where the classes are kept (classStore.mjs);
 * - `redis` ({ host, port }): kept in Redis instead, shared with every other
 *   process there (docs/classroom.md: two processes behind one address);
 * - `limits`: classroom.mjs's LIMITS, and `connectsPerMinute`, `sockets`, `bytesPerSecond` (above);
 * - `trustProxy`: the client's address is the one a proxy in front says (X-Forwarded-For).
 */
export async function startClassroom({
  host = LOCAL_HOST,
  port = 8787,
  root = 'dist',
  quiet = false,
  redis = null,
  dir = 'classroom-data',
  limits = {},
  trustProxy = false,
  log = (m) => console.warn(m),
} = {}) {
  const limit = {
    ...LIMITS,
    connectsPerMinute: CONNECTS_PER_MINUTE,
    sockets: SOCKETS,
    bytesPerSecond: BYTES_PER_SECOND,
    ...limits,
  };
  if (redis) await checkRedis(redis);
  const classroom = await createClassroom({ redis, dir, limits: limit, log });
  const hocuspocus = new Hocuspocus({
    quiet: true,
    ...classroom.hooks,
    extensions: [
      new Throttle({ throttle: limit.connectsPerMinute, consideredSeconds: 60, banTime: 1 }),
      { connected: async ({ request }) => void authenticated.add(request) },
      new Database(classroom.documents),
      ...(redis ? [new Redis({ prefix: 'pipeline:doc', createClient: () => redisClient(redis, log) })] : []),
    ],
  });
  const top = resolve(root);
  /** The upgrade requests of connections that have been let into a class (their connection to it is set up). */
  const authenticated = new WeakSet();
  const addressOf = (req) =>
    (trustProxy
      ? String(req.headers['x-forwarded-for'] ?? '')
          .split(',')
          .at(-1)
          ?.trim()
      : '') ||
    req.socket.remoteAddress ||
    '?';

  /** The port it listens on, once it does. */
  let listening = port;
  /**
   * `GET /classroom/addresses`: where students' devices can reach this server (`{ network, addresses: [{ url,
   * address, interface }] }`; `network` false when it listens on loopback only). Only for a page on this computer
   * (a teacher's on 127.0.0.1 builds the join link from it): another device is answered 404.
   */
  function addresses(req, res, refuse) {
    if (!isLoopback(addressOf(req))) return refuse(404, 'not found');
    if (req.method !== 'GET' && req.method !== 'HEAD')
      return refuse(405, 'the addresses are read with GET', { allow: 'GET, HEAD' });
    res
      .writeHead(200, { 'content-type': 'application/json', 'cache-control': 'no-store', ...SECURITY_HEADERS })
      .end(JSON.stringify({ network: !isLoopback(host), addresses: networkAddresses(host, listening) }));
  }

  /** One request: the classroom's routes, or a file under `top`. Throws nothing it could have answered. */
  async function handle(req, res) {
    const refuse = (status, why, headers = {}) => {
      log(`classroom: refused ${shown(req.method)} ${shown(req.url)}: ${status} ${why}`);
      if (res.headersSent) return void res.destroy();
      res
        .writeHead(status, {
          'content-type': 'text/plain; charset=utf-8',
          'cache-control': 'no-store',
          ...SECURITY_HEADERS,
          ...headers,
        })
        .end(`${why}\n`);
    };
    // No route takes a body: one that comes is refused whole, and the connection closed (a body that never ends holds nothing).
    const length = Number(req.headers['content-length'] ?? 0);
    if (req.headers['transfer-encoding'] || !(length >= 0) || length > 0)
      return refuse(413, 'this server takes no request body', { connection: 'close' });
    let pathname;
    try {
      pathname = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname);
    } catch {
      return refuse(400, 'the path is not a valid address');
    }
    if (pathname === '/classroom/addresses') return addresses(req, res, refuse);
    if (await classroom.route(req, res, addressOf(req), refuse)) return;
    if (req.method !== 'GET' && req.method !== 'HEAD')
      return refuse(405, 'only GET and HEAD are served here', { allow: 'GET, HEAD' });
    return serveFile(top, pathname, res, refuse);
  }
  const server = httpServer(handle, log);

  const wss = new WebSocketServer({ noServer: true, maxPayload: MAX_MESSAGE });
  server.on('upgrade', upgradeHandler({ wss, limit, log, authenticated, addressOf, hocuspocus }));
  const sweep = () => void classroom.sweep().catch((e) => log(`classroom: ${e.message}`));
  sweep();
  const sweeper = setInterval(sweep, 60_000);
  try {
    await listenOn(server, port, host);
  } catch (e) {
    // (Nothing is left running: the store and Hocuspocus's extensions, its Redis connections among them, close.)
    clearInterval(sweeper);
    await classroom.close();
    await hocuspocus.hooks('onDestroy', { instance: hocuspocus });
    throw e;
  }
  const address = server.address();
  listening = typeof address === 'object' && address ? address.port : port;
  const url = `http://${isLoopback(host) || host === NETWORK_HOST || host === '::' ? LOCAL_HOST : host}:${listening}`;
  if (!quiet)
    console.log(
      [
        'The app and its classroom server (Ctrl+C stops it):',
        ...addressLines(host, listening, networkAddresses(host, listening)),
        `Classes are kept ${redis ? `in Redis at ${redis.host}:${redis.port}, shared with the other processes there` : `in ${resolve(dir)}`}.`,
      ].join('\n'),
    );
  return {
    url,
    /** Where other devices reach it (addresses.mjs), read now. */
    addresses: () => networkAddresses(host, listening),
    classroom,
    /** Stop: every class's document is kept first, then the connections close. */
    async stop() {
      clearInterval(sweeper);
      await storeEveryDocument(hocuspocus, log);
      hocuspocus.closeConnections();
      // (The documents unload once their connections are gone; the extensions close after them.)
      for (let i = 0; i < 60 && hocuspocus.documents.size > 0; i++) await new Promise((r) => setTimeout(r, 50));
      for (const ws of wss.clients) ws.terminate();
      wss.close();
      server.closeAllConnections();
      await new Promise((done) => server.close(() => done(undefined)));
      await hocuspocus.hooks('onDestroy', { instance: hocuspocus });
      await classroom.close();
    },
  };
}

/**
 * The HTTP server: `handle` answers each request (a failure it throws is a
 * 500); heads of at most 16 kB and 100 headers; a request that does not
 * parse is answered 400 or 431 by Node, and logged.
 */
function httpServer(handle, log) {
  const server = createServer(
    { maxHeaderSize: 16 * 1024, requestTimeout: 15_000, headersTimeout: 10_000 },
    (req, res) => {
      handle(req, res).catch((e) => {
        log(`classroom: a request failed: ${e instanceof Error ? e.message : e}`);
        if (!res.headersSent)
          res
            .writeHead(500, { 'content-type': 'text/plain', ...SECURITY_HEADERS })
            .end('the server could not answer\n');
        else res.destroy();
      });
    },
  );
  server.maxHeadersCount = 100;
  // A request that does not parse (a bad header, too large a head): Node answers it and closes; it is logged here.
  server.on('clientError', (e, socket) => {
    log(`classroom: refused a request that does not parse (${e.code ?? e.message})`);
    if (socket.writable && !socket.writableEnded)
      socket.end(
        `HTTP/1.1 ${e.code === 'HPE_HEADER_OVERFLOW' ? '431 Request Header Fields Too Large' : '400 Bad Request'}\r\nconnection: close\r\n\r\n`,
      );
    else socket.destroy();
  });
  return server;
}

/** A file under `top` (the built site), for GET or HEAD of `pathname`; what is outside it, or missing, is 404. */
async function serveFile(top, pathname, res, refuse) {
  if (pathname.includes('\0')) return refuse(400, 'the path has a NUL character');
  // Only what lies under `top`: its relative path neither climbs out (`..`) nor starts anew (absolute).
  let file = resolve(top, `.${pathname}`);
  const inside = relative(top, file);
  if (inside === '..' || inside.startsWith(`..${sep}`) || isAbsolute(inside)) return refuse(404, 'not found');
  try {
    if ((await stat(file)).isDirectory()) {
      file = join(file, 'index.html');
      // A folder's page is at its path with a slash (/join/), so that its relative addresses (../assets/…) read the
      // same however it was typed. (The redirect is relative, to the folder's own name: it cannot lead off this host.)
      if (!pathname.endsWith('/') && (await stat(file).catch(() => null))?.isFile())
        return void res
          .writeHead(301, {
            location: `${encodeURIComponent(basename(pathname))}/`,
            'cache-control': 'no-store',
            ...SECURITY_HEADERS,
          })
          .end();
    }
    let body = await readFile(file);
    // The page says it has a classroom server behind it (src/ui/classroom/classCard.ts): a static host's page does not.
    if (extname(file) === '.html')
      body = Buffer.from(
        body.toString('utf8').replace('</head>', '<meta name="pipeline-classroom" content="/classroom">\n</head>'),
      );
    res
      .writeHead(200, { 'content-type': TYPES[extname(file)] ?? 'application/octet-stream', ...SECURITY_HEADERS })
      .end(body);
  } catch {
    refuse(404, 'not found');
  }
}

/**
 * The WebSocket upgrades: only at /classroom/ws, at most `limit.sockets` at
 * once; each connection's frames held to its guard (guards.mjs), and its
 * address the server's to say, before Hocuspocus takes it.
 */
function upgradeHandler({ wss, limit, log, authenticated, addressOf, hocuspocus }) {
  return (req, socket, head) => {
    socket.on('error', () => socket.destroy());
    let pathname = '';
    try {
      pathname = new URL(req.url ?? '/', 'http://x').pathname;
    } catch {
      // (answered below)
    }
    if (pathname !== '/classroom/ws') {
      log(`classroom: refused a WebSocket at ${shown(req.url)}: 404 not found`);
      return void socket.end('HTTP/1.1 404 Not Found\r\nconnection: close\r\n\r\n');
    }
    if (wss.clients.size >= limit.sockets) {
      log(`classroom: refused a WebSocket: 503 this server has ${limit.sockets} connections`);
      return void socket.end('HTTP/1.1 503 Service Unavailable\r\nretry-after: 10\r\nconnection: close\r\n\r\n');
    }
    wss.handleUpgrade(req, socket, head, (ws) => {
      // (A frame over MAX_MESSAGE, say: ws closes the connection with 1009 and says why here.)
      ws.on('error', (e) => log(`classroom: a connection was closed: ${e.message}`));
      const guard = connectionGuard(limit, () => authenticated.has(req));
      // Hocuspocus holds the frames that come while a class's document is being opened, then emits them on the
      // socket again: each frame is counted once, when it comes from the network.
      const counted = new WeakSet();
      ws.on('message', (data) => {
        if (counted.has(/** @type {Buffer} */ (data))) return;
        counted.add(/** @type {Buffer} */ (data));
        const why = guard(/** @type {Buffer} */ (data));
        if (!why || ws.readyState !== ws.OPEN) return;
        log(`classroom: closed a connection: ${why}`);
        ws.close(1008, why);
      });
      // The client's address is this server's to say (or a trusted proxy's), never the client's: Hocuspocus's
      // throttle reads X-Real-IP first, and a made-up one would get past it, or bar the address it names.
      req.headers['x-real-ip'] = addressOf(req);
      delete req.headers['x-forwarded-for'];
      hocuspocus.handleConnection(ws, req);
    });
  };
}

/** Keep every class's document now (a stop): each through Hocuspocus's store hooks, as its last change would. */
function storeEveryDocument(hocuspocus, log) {
  return Promise.all(
    [...hocuspocus.documents.values()].map((d) =>
      hocuspocus.storeDocumentHooks(
        d,
        {
          document: d,
          documentName: d.name,
          instance: hocuspocus,
          context: {},
          clientsCount: d.getConnectionsCount(),
          requestHeaders: {},
          requestParameters: new URLSearchParams(),
          socketId: 'server',
        },
        true,
      ),
    ),
  ).catch((e) => log(`classroom: ${e.message}`));
}

/** Listen on host:port; a port in use, or an address this computer does not have, is said in words. */
function listenOn(server, port, host) {
  return new Promise((done, fail) => {
    server.once('error', (e) =>
      fail(
        new Error(
          e.code === 'EADDRINUSE'
            ? `Port ${port} on ${host} is in use: another program (perhaps another classroom server) listens there. ` +
                `Stop it, or start this one on another port (PORT=${port + 1}).`
            : e.code === 'EADDRNOTAVAIL'
              ? `This computer has no address ${host} (HOST): leave HOST unset, or give one of its addresses.`
              : `The server could not listen on ${host}:${port}: ${e.message}.`,
        ),
      ),
    );
    server.listen(port, host, () => done(undefined));
  });
}

/** A whole number from the environment, or the default. */
const fromEnv = (name, fallback) =>
  process.env[name] && Number.isInteger(Number(process.env[name])) ? Number(process.env[name]) : fallback;

if (import.meta.url === `file://${process.argv[1]}`) {
  // A rejection nothing caught is logged, as a last line of defence: each handler answers its own failures.
  process.on('unhandledRejection', (e) =>
    console.error(
      `classroom: a failure nothing caught (the process goes on): ${e instanceof Error ? (e.stack ?? e.message) : e}`,
    ),
  );
  // REDIS=host:port keeps the classes in that Redis, shared with the other processes on it.
  const [redisHost, redisPort] = (process.env.REDIS ?? '').split(':');
  // A port in use, an address the computer lacks or Redis down is said in one sentence, and the process ends.
  const running = await startClassroom({
    // (On the network unless told otherwise: a class is other devices joining this one; docs/classroom.md.)
    host: process.env.HOST || (process.argv.includes('--local') ? LOCAL_HOST : NETWORK_HOST),
    port: fromEnv('PORT', 8787),
    root: process.env.CLASSROOM_ROOT ?? 'dist',
    dir: process.env.CLASSROOM_DATA ?? 'classroom-data',
    redis: process.env.REDIS ? { host: redisHost || '127.0.0.1', port: Number(redisPort || 6379) } : null,
    trustProxy: process.env.TRUST_PROXY === '1',
    limits: {
      classes: fromEnv('CLASSROOM_MAX_CLASSES', LIMITS.classes),
      classesPerMinute: fromEnv('CLASSROOM_CLASSES_PER_MINUTE', LIMITS.classesPerMinute),
      connectionsPerClass: fromEnv('CLASSROOM_CONNECTIONS_PER_CLASS', LIMITS.connectionsPerClass),
      framesPerSecond: fromEnv('CLASSROOM_FRAMES_PER_SECOND', LIMITS.framesPerSecond),
      codesPerMinute: fromEnv('CLASSROOM_CODES_PER_MINUTE', LIMITS.codesPerMinute),
      connectsPerMinute: fromEnv('CLASSROOM_CONNECTS_PER_MINUTE', CONNECTS_PER_MINUTE),
      sockets: fromEnv('CLASSROOM_SOCKETS', SOCKETS),
      bytesPerSecond: fromEnv('CLASSROOM_BYTES_PER_SECOND', BYTES_PER_SECOND),
    },
  }).catch((e) => {
    console.error(`classroom: ${e.message}`);
    process.exit(1);
  });
  // Ctrl+C or a service manager's stop: every class's document is kept before the process ends.
  for (const signal of ['SIGINT', 'SIGTERM'])
    process.once(signal, () => void running.stop().finally(() => process.exit(0)));
}
