// @ts-check
/**
 * `npm run classroom`: the built app (dist/) and the live classroom
 * (server/classroom.mjs) from one process, on HOST:PORT (127.0.0.1:8787 by
 * default). WebSocket connections at /classroom/ws go to Hocuspocus; frames
 * over MAX_MESSAGE bytes close the connection.
 */
import { createServer } from 'node:http';
import { readFile, stat } from 'node:fs/promises';
import { extname, join, normalize, resolve } from 'node:path';
import { WebSocketServer } from 'ws';
import { Hocuspocus } from '@hocuspocus/server';
import { Redis } from '@hocuspocus/extension-redis';
import { createClassroom, MAX_MESSAGE } from './classroom.mjs';

const TYPES = { '.html': 'text/html; charset=utf-8', '.js': 'text/javascript', '.css': 'text/css', '.svg': 'image/svg+xml', '.png': 'image/png', '.json': 'application/json', '.woff2': 'font/woff2', '.woff': 'font/woff', '.ttf': 'font/ttf', '.wasm': 'application/wasm' };

/**
 * Start the classroom server; resolves to its address and a stop function.
 * With `redis` ({ host, port }) it shares its classes with every other
 * process on that Redis (docs/classroom.md: two processes behind one address).
 */
export async function startClassroom({ host = '127.0.0.1', port = 8787, root = 'dist', quiet = false, redis = null } = {}) {
  const classroom = createClassroom({ redis });
  const hocuspocus = new Hocuspocus({ quiet: true, ...classroom.hooks, extensions: redis ? [new Redis({ ...redis, prefix: 'pipeline:doc' })] : [] });
  const top = resolve(root);
  const server = createServer(async (req, res) => {
    if (classroom.route(req, res)) return;
    const path = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname);
    let file = normalize(join(top, path));
    if (!file.startsWith(top)) return res.writeHead(403).end();
    try {
      if ((await stat(file)).isDirectory()) file = join(file, 'index.html');
      let body = await readFile(file);
      // The page says it has a classroom server behind it (src/ui/panel/classCard.ts): a static host's page does not.
      if (extname(file) === '.html') body = Buffer.from(body.toString('utf8').replace('</head>', '<meta name="pipeline-classroom" content="/classroom">\n</head>'));
      res.writeHead(200, { 'content-type': TYPES[extname(file)] ?? 'application/octet-stream' }).end(body);
    } catch {
      res.writeHead(404).end('not found');
    }
  });
  const wss = new WebSocketServer({ noServer: true, maxPayload: MAX_MESSAGE });
  server.on('upgrade', (req, socket, head) => {
    if (new URL(req.url ?? '/', 'http://x').pathname !== '/classroom/ws') return socket.destroy();
    wss.handleUpgrade(req, socket, head, (ws) => {
      // (A frame over MAX_MESSAGE, say: ws closes the connection with 1009 and says why here.)
      ws.on('error', (e) => console.warn(`classroom: a connection was closed: ${e.message}`));
      hocuspocus.handleConnection(ws, req);
    });
  });
  const sweeper = setInterval(() => classroom.sweep(), 60_000);
  await new Promise((done) => server.listen(port, host, () => done(undefined)));
  const address = server.address();
  const url = `http://${host}:${typeof address === 'object' && address ? address.port : port}`;
  if (!quiet) console.log(`The app and its classroom server: ${url}/ (Ctrl+C stops it)${redis ? `; classes shared through Redis at ${redis.host}:${redis.port}` : ''}.`);
  return {
    url,
    classroom,
    async stop() {
      clearInterval(sweeper);
      hocuspocus.closeConnections();
      for (const ws of wss.clients) ws.terminate();
      wss.close();
      server.closeAllConnections();
      await new Promise((done) => server.close(() => done(undefined)));
      await classroom.close();
      if (redis) await hocuspocus.hooks('onDestroy', { instance: hocuspocus });
    },
  };
}

if (import.meta.url === `file://${process.argv[1]}`) {
  // REDIS=host:port shares the classes with the other processes on that Redis.
  const [redisHost, redisPort] = (process.env.REDIS ?? '').split(':');
  await startClassroom({ host: process.env.HOST ?? '127.0.0.1', port: Number(process.env.PORT ?? 8787), redis: process.env.REDIS ? { host: redisHost || '127.0.0.1', port: Number(redisPort || 6379) } : null });
}
