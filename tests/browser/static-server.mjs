/**
 * More origins for the browser tests.
 *   node tests/browser/static-server.mjs 4174          dist/ at / and under the sub-path
 *        /course/graphics/visualizer/, every response with a strict Content-Security-Policy
 *        (no inline script, no eval, no inline style elements);
 *   node tests/browser/static-server.mjs 4175 hosts    the host pages of tests/browser/hosts
 *        (stand-ins for a slide deck around the visualizer), without a policy.
 */
import { createServer } from 'node:http';
import { readFile } from 'node:fs/promises';
import { extname, join, normalize, resolve } from 'node:path';
import { SECURITY_HEADERS } from '../../server/headers.mjs';

const port = Number(process.argv[2] ?? 4174);
const hosts = process.argv[3] === 'hosts';
const root = resolve(hosts ? 'tests/browser/hosts' : 'dist');
export const SUB_PATH = '/course/graphics/visualizer/';
const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript',
  '.css': 'text/css',
  '.woff2': 'font/woff2',
  '.woff': 'font/woff',
  '.ttf': 'font/ttf',
  '.png': 'image/png',
  '.svg': 'image/svg+xml',
  '.json': 'application/json',
};

createServer(async (req, res) => {
  let path = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname);
  if (path.startsWith(SUB_PATH)) path = `/${path.slice(SUB_PATH.length)}`;
  if (path.endsWith('/')) path += 'index.html';
  const file = normalize(join(root, path));
  if (!file.startsWith(root)) {
    res.writeHead(403).end();
    return;
  }
  try {
    const body = await readFile(file);
    res.writeHead(200, {
      'content-type': TYPES[extname(file)] ?? 'application/octet-stream',
      'cache-control': 'no-store',
      ...(hosts ? {} : SECURITY_HEADERS),
    });
    res.end(body);
  } catch {
    res.writeHead(404, { 'content-type': 'text/plain', ...SECURITY_HEADERS }).end('not found');
  }
}).listen(port, '127.0.0.1', () =>
  console.log(`${hosts ? 'host pages' : 'dist with a strict CSP'} on http://127.0.0.1:${port}/`),
);
