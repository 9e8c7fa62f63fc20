import { defineConfig } from '@playwright/test';

/** Browser tests: the built app (vite preview) in real headless Chromium, WebGL through SwiftShader. */
export default defineConfig({
  testDir: 'tests/browser',
  outputDir: 'test-results',
  timeout: 60_000,
  expect: { timeout: 10_000 },
  fullyParallel: true,
  workers: 2,
  retries: 0,
  reporter: [['list'], ['json', { outputFile: 'reports/browser.json' }]],
  use: {
    baseURL: 'http://127.0.0.1:4173/',
    viewport: { width: 1280, height: 800 },
    launchOptions: {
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
    },
  },
  // The long runs (the 1,000-edit soak, the 10,000-input fuzz) are queued first, so that the other
  // worker takes the rest beside them and the whole run stays short.
  projects: [
    { name: 'long', testMatch: /(soak|fuzz)\.spec\.ts$/ },
    { name: 'main', testIgnore: /(soak|fuzz)\.spec\.ts$/ },
  ],
  webServer: [
    {
      command: 'npx vite preview --host 127.0.0.1 --port 4173 --strictPort',
      url: 'http://127.0.0.1:4173/',
      reuseExistingServer: !process.env.CI,
      timeout: 60_000,
    },
    {
      // A second origin, with a strict Content-Security-Policy and a sub-path (tests/browser/static-server.mjs).
      command: 'node tests/browser/static-server.mjs 4174',
      url: 'http://127.0.0.1:4174/',
      reuseExistingServer: !process.env.CI,
      timeout: 30_000,
    },
    {
      // A third origin: the pages that embed the visualizer (tests/browser/hosts), as a slide deck would.
      command: 'node tests/browser/static-server.mjs 4175 hosts',
      url: 'http://127.0.0.1:4175/host.html',
      reuseExistingServer: !process.env.CI,
      timeout: 30_000,
    },
    {
      // A fourth: the app served by the classroom server (server/start.mjs), on loopback: the class in a room, on the
      // network, is tests/browser/room.spec.ts's own server.
      // Its classes are kept in a folder of the run's own; the tests make more classes a minute than a teacher would.
      command: 'node server/start.mjs',
      env: {
        HOST: '127.0.0.1',
        PORT: '4176',
        CLASSROOM_DATA: 'reports/classroom-4176',
        CLASSROOM_CLASSES_PER_MINUTE: '1000',
      },
      url: 'http://127.0.0.1:4176/classroom/health',
      reuseExistingServer: !process.env.CI,
      timeout: 30_000,
    },
  ],
});
