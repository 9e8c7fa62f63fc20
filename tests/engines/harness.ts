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
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import puppeteer, { type Browser, type Page } from 'puppeteer-core';
import { Builder, Key, Origin, type WebDriver } from 'selenium-webdriver';
import { DriverService } from 'selenium-webdriver/remote';
// @ts-expect-error (a JavaScript module: the browser tests' server runs on Node without a build)
import { serveStatic } from '../browser/static-server.mjs';

const DIST = 'dist';
/** Kept in the page before the app runs: what went wrong, in order. */
const ERRORS_JS = `window.__errors = [];
addEventListener('error', (e) => window.__errors.push('uncaught: ' + e.message));
addEventListener('unhandledrejection', (e) => window.__errors.push('unhandled: ' + String(e.reason)));
const original = console.error.bind(console);
console.error = (...a) => { window.__errors.push('console: ' + a.map(String).join(' ')); original(...a); };`;

/** Serve dist/ at 127.0.0.1 on a free port, each HTML page with /__errors.js first. */
export function serveDist(): Promise<{ url: string; close(): Promise<void> }> {
  if (!existsSync(join(DIST, 'index.html'))) throw new Error('build the app first (npm run build)');
  return serveStatic({
    root: DIST,
    extra: (path: string) => (path === '/__errors.js' ? { type: 'text/javascript', body: ERRORS_JS } : null),
    html: (text: string) => text.replace('<head>', '<head><script src="/__errors.js"></script>'),
  });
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
