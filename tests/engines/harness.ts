/**
 * The built app in Firefox ESR and in WebKitGTK (Safari's engine), both from Debian, each under Xvfb (headless
 * Firefox has no WebGL here; under a virtual display both draw with Mesa). Firefox is driven by puppeteer-core over
 * WebDriver BiDi, WebKit by selenium-webdriver through WebKitWebDriver and its MiniBrowser. One `Engine` face for
 * both, so that the smoke test reads the same in each.
 *
 * The pages come from a small static server of dist/ that adds one script before the app's own
 * (`/__errors.js`, allowed by the page's Content-Security-Policy as a script of its own origin): it keeps every
 * uncaught error, refused promise and console error in `window.__errors`, which WebKitWebDriver has no other way to
 * report.
 */
import { createReadStream, existsSync, readFileSync, statSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import { extname, join, normalize } from 'node:path';
import puppeteer, { type Browser, type Page } from 'puppeteer-core';
import { Builder, Key, Origin, type WebDriver } from 'selenium-webdriver';
import { DriverService } from 'selenium-webdriver/remote';

const DIST = 'dist';
const TYPES: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript',
  '.css': 'text/css',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.woff2': 'font/woff2',
  '.woff': 'font/woff',
  '.ttf': 'font/ttf',
  '.json': 'application/json',
  '.obj': 'text/plain',
};
/** Kept in the page before the app runs: what went wrong, in order. */
const ERRORS_JS = `window.__errors = [];
addEventListener('error', (e) => window.__errors.push('uncaught: ' + e.message));
addEventListener('unhandledrejection', (e) => window.__errors.push('unhandled: ' + String(e.reason)));
const original = console.error.bind(console);
console.error = (...a) => { window.__errors.push('console: ' + a.map(String).join(' ')); original(...a); };`;

/** Serve dist/ at 127.0.0.1 on a free port, each HTML page with /__errors.js first. */
export async function serveDist(): Promise<{ url: string; close(): Promise<void> }> {
  if (!existsSync(join(DIST, 'index.html'))) throw new Error('build the app first (npm run build)');
  const server: Server = createServer((req, res) => {
    const path = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname);
    if (path === '/__errors.js') return void res.writeHead(200, { 'content-type': TYPES['.js']! }).end(ERRORS_JS);
    let file = normalize(join(DIST, path.endsWith('/') ? `${path}index.html` : path));
    if (!file.startsWith(DIST) || !existsSync(file) || statSync(file).isDirectory()) file = '';
    if (!file) return void res.writeHead(404).end('not found');
    const type = TYPES[extname(file)] ?? 'application/octet-stream';
    if (extname(file) !== '.html')
      return void createReadStream(file).pipe(res.writeHead(200, { 'content-type': type }));
    const html = readFileSync(file, 'utf8').replace('<head>', '<head><script src="/__errors.js"></script>');
    res.writeHead(200, { 'content-type': type }).end(html);
  });
  await new Promise<void>((done) => server.listen(0, '127.0.0.1', done));
  const { port } = server.address() as { port: number };
  return { url: `http://127.0.0.1:${port}`, close: () => new Promise((done) => server.close(() => done())) };
}

/** What the smoke test does in a browser, the same in each engine. */
export interface Engine {
  readonly name: string;
  goto(url: string): Promise<void>;
  /** Run `fn(arg)` in the page and resolve to its (awaited, JSON) result. */
  run<T, A = undefined>(fn: (arg: A) => T | Promise<T>, arg?: A): Promise<T>;
  /** A click at a point of the window, in CSS pixels. */
  click(x: number, y: number): Promise<void>;
  /** Focus the element, select all it holds and type `text` over it as keys (then Enter, when asked). */
  type(selector: string, text: string, enter?: boolean): Promise<void>;
  close(): Promise<void>;
}

export const WINDOW = { width: 1280, height: 800 };

/** Firefox ESR through puppeteer-core, over WebDriver BiDi. */
export async function firefox(): Promise<Engine> {
  const browser: Browser = await puppeteer.launch({
    browser: 'firefox',
    executablePath: process.env.FIREFOX_PATH ?? '/usr/bin/firefox-esr',
    headless: false,
    protocol: 'webDriverBiDi',
  });
  const page: Page = await browser.newPage();
  await page.setViewport(WINDOW);
  return {
    name: 'Firefox',
    async goto(url) {
      await page.goto(url);
    },
    run: (fn, arg) => page.evaluate(fn as (a: unknown) => unknown, arg) as never,
    click: (x, y) => page.mouse.click(x, y),
    async type(selector, text, enter) {
      await page.focus(selector);
      await page.keyboard.down('Control');
      await page.keyboard.press('a');
      await page.keyboard.up('Control');
      await page.keyboard.type(text);
      if (enter) await page.keyboard.press('Enter');
    },
    close: () => browser.close(),
  };
}

/** WebKitGTK's MiniBrowser through WebKitWebDriver, with selenium-webdriver. */
export async function webkit(): Promise<Engine> {
  // (On a free port: selenium finds one.)
  const service = new DriverService.Builder(process.env.WEBKIT_DRIVER_PATH ?? '/usr/bin/WebKitWebDriver')
    .setHostname('127.0.0.1')
    .addArguments('--host=127.0.0.1')
    .build();
  const binary = process.env.MINIBROWSER_PATH ?? '/usr/lib/x86_64-linux-gnu/webkit2gtk-4.1/MiniBrowser';
  const driver: WebDriver = await new Builder()
    .usingServer(await service.start())
    .withCapabilities({ browserName: 'MiniBrowser', 'webkitgtk:browserOptions': { binary, args: ['--automation'] } })
    .build();
  await driver.manage().window().setRect(WINDOW);
  // The window's outer size is set; its viewport is what is left inside it.
  return {
    name: 'WebKit',
    async goto(url) {
      await driver.get(url);
    },
    async run(fn, arg) {
      const r = (await driver.executeAsyncScript(
        `const done = arguments[arguments.length - 1];
         Promise.resolve().then(() => (${fn.toString()})(arguments[0])).then((v) => done({ v }), (e) => done({ e: String(e) }));`,
        arg ?? null,
      )) as { v?: unknown; e?: string };
      if (r.e !== undefined) throw new Error(r.e);
      return r.v as never;
    },
    async click(x, y) {
      await driver
        .actions()
        .move({ x: Math.round(x), y: Math.round(y), origin: Origin.VIEWPORT })
        .click()
        .perform();
    },
    async type(selector, text, enter) {
      // As a person does: into the field, all it holds selected, typed over. (WebDriver's clear() would blur it,
      // and WebKitWebDriver's Control+A selects nothing.)
      const el = await driver.findElement({ css: selector });
      await driver.executeScript('arguments[0].focus(); arguments[0].select();', el);
      await el.sendKeys(text, ...(enter ? [Key.ENTER] : []));
    },
    async close() {
      await driver.quit();
      await service.kill();
    },
  };
}
