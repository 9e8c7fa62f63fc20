/**
 * What the benchmarks share: a static server of built pages, each under its
 * own path (`{ '/app/': 'dist', '/baseline/': 'bench/dist' }`), and the
 * headless Chromium they run in (WebGL through SwiftShader).
 */
import { createServer } from 'node:http';
import { readFileSync, existsSync, statSync } from 'node:fs';
import { extname, join, normalize } from 'node:path';
import { gzipSync } from 'node:zlib';
import { chromium } from '@playwright/test';

const types = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css', '.svg': 'image/svg+xml' };

/** Serve each folder of `roots` under its path prefix, on a free port; resolves to the server and its base URL. */
export async function serveRoots(roots) {
  const gzipped = {};
  const server = createServer((req, res) => {
    const url = new URL(req.url ?? '/', 'http://x');
    const prefix = Object.keys(roots).find((p) => url.pathname.startsWith(p));
    if (!prefix) return res.writeHead(404).end();
    let file = normalize(join(roots[prefix], url.pathname.slice(prefix.length) || 'index.html'));
    if (existsSync(file) && statSync(file).isDirectory()) file = join(file, 'index.html');
    if (!existsSync(file)) return res.writeHead(404).end();
    const type = types[extname(file)] ?? 'application/octet-stream';
    // Compressed as a static host compresses text, so that a slow network (the low-end profile) carries what it would.
    if (type !== 'application/octet-stream' && /\bgzip\b/.test(req.headers['accept-encoding'] ?? '')) {
      gzipped[file] ??= gzipSync(readFileSync(file));
      return res.writeHead(200, { 'content-type': type, 'content-encoding': 'gzip' }).end(gzipped[file]);
    }
    res.writeHead(200, { 'content-type': type }).end(readFileSync(file));
  });
  await new Promise((r) => server.listen(0, '127.0.0.1', r));
  return { server, base: `http://127.0.0.1:${server.address().port}` };
}

/** The benchmarks' browser. */
export const launchBrowser = () =>
  chromium.launch({
    executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
    args: [
      '--use-angle=swiftshader',
      '--enable-unsafe-swiftshader',
      '--no-sandbox',
      '--disable-background-networking',
      '--disable-component-update',
      '--disable-sync',
      '--no-first-run',
    ],
  });
