/**
 * A static server of the built app (or of any folder) for the tests.
 *   node tests/browser/static-server.mjs 4174          dist/ at / and under the sub-path
 *        /course/graphics/visualizer/, every response with a strict Content-Security-Policy
 *        (no inline script, no eval, no inline style elements);
 *   node tests/browser/static-server.mjs 4175 hosts    the host pages of tests/browser/hosts
 *        (stand-ins for a slide deck around the visualizer), without a policy.
 * `serveStatic` is the same server for a test that starts its own (tests/engines/harness.ts).
 */
import { createServer } from 'node:http';
import { readFile } from 'node:fs/promises';
import { extname, join, normalize, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { SECURITY_HEADERS } from '../../server/headers.mjs';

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
  '.obj': 'text/plain',
};

/**
 * Serve the files under `root` at 127.0.0.1:`port` (0: a free one), also under `SUB_PATH`, each with `headers`.
 * `extra(path)` may answer a path itself (`{ type, body }`); `html(text)` rewrites each HTML page.
 * Resolves to the server's address and a way to stop it.
 * @param {{ root: string, port?: number, headers?: Record<string, string>,
 *   extra?: (path: string) => { type: string, body: string } | null, html?: (text: string) => string }} options
 * @returns {Promise<{ url: string, close(): Promise<void> }>}
 */
export async function serveStatic({ root, port = 0, headers = {}, extra = () => null, html = (t) => t }) {
  const top = resolve(root);
  const server = createServer(async (req, res) => {
    let path = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname);
    const own = extra(path);
    if (own) return void res.writeHead(200, { 'content-type': own.type, ...headers }).end(own.body);
    if (path.startsWith(SUB_PATH)) path = `/${path.slice(SUB_PATH.length)}`;
    if (path.endsWith('/')) path += 'index.html';
    const file = normalize(join(top, path));
    if (!file.startsWith(top)) return void res.writeHead(403).end();
    try {
      const body = await readFile(file);
      const type = TYPES[extname(file)] ?? 'application/octet-stream';
      res.writeHead(200, { 'content-type': type, 'cache-control': 'no-store', ...headers });
      res.end(extname(file) === '.html' ? html(body.toString('utf8')) : body);
    } catch {
      res.writeHead(404, { 'content-type': 'text/plain', ...SECURITY_HEADERS }).end('not found');
    }
  });
  await new Promise((done) => server.listen(port, '127.0.0.1', () => done(undefined)));
  return {
    url: `http://127.0.0.1:${server.address().port}`,
    close: () => new Promise((done) => server.close(() => done(undefined))),
  };
}

if (process.argv[1] && import.meta.url === pathToFileURL(process.argv[1]).href) {
  const hosts = process.argv[3] === 'hosts';
  const { url } = await serveStatic({
    root: hosts ? 'tests/browser/hosts' : 'dist',
    port: Number(process.argv[2] ?? 4174),
    headers: hosts ? {} : SECURITY_HEADERS,
  });
  console.log(`${hosts ? 'host pages' : 'dist with a strict CSP'} on ${url}/`);
}
