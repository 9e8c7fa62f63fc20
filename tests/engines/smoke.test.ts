/**
 * The smoke test of every engine a class brings besides Chromium: Firefox ESR and WebKitGTK (Safari's engine), on
 * the built app (see harness.ts). In each, the page starts with no script error; an edit typed into a field changes
 * the matrix (by hand: d = 1/tan 30° = √3) and the picture (pixels compared); a click probes a vertex; a practice
 * link poses its exercise and checks an answer (the reference: gl-matrix); a bad link is named; a phone's bar has
 * its More menu; embed mode draws; a student joins a live class by its code on the join page (a classroom server
 * process; the teacher a Node client) and a pause holds the page.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { modelById, vertexOf, type ModelId } from '../../src/core/models/models';
import { askedIn, referenceTrace, type StateLike } from '../browser/reference';
import { type Engine, firefox, serveDist, webkit } from './harness';
import { freshDir, startProcess, type ServerProcess } from '../unit/classroomProcess';
import { joinClass } from '../unit/classClient';

const ENGINES: [string, () => Promise<Engine>][] = [
  ['Firefox', firefox],
  ['WebKit', webkit],
];

/** Poll `check` until it is true (or throw after `ms`, saying what was waited for and, from `why`, what the page said). */
async function until(
  what: string,
  check: () => Promise<boolean>,
  ms = 30_000,
  why: () => Promise<unknown> = async () => '',
): Promise<void> {
  const end = Date.now() + ms;
  while (!(await check().catch(() => false))) {
    if (Date.now() > end) throw new Error(`waited ${ms} ms for ${what} ${JSON.stringify(await why().catch(String))}`);
    await new Promise((r) => setTimeout(r, 100));
  }
}

/** The page is drawn and its panels are in (the marks the page makes itself). */
const ready = (e: Engine) =>
  until(
    'the page to be ready',
    () => e.run(() => typeof window.pipeline === 'object' && performance.getEntriesByName('panels-ready').length > 0),
    30_000,
    () =>
      e.run(() => ({
        url: location.href,
        api: typeof window.pipeline,
        marks: performance.getEntriesByType('mark').map((m) => m.name),
        errors: (window as unknown as { __errors?: string[] }).__errors,
      })),
  );

/** Two animation frames in the page: what an edit changed is drawn by then. */
const drawn = (e: Engine) =>
  e.run(() => new Promise<boolean>((r) => requestAnimationFrame(() => requestAnimationFrame(() => r(true)))));

/** What went wrong in the page so far (harness.ts keeps it). */
const errors = (e: Engine) => e.run(() => (window as unknown as { __errors: string[] }).__errors);

/** Keep the views' canvas pixels in the page, to compare with later (`changedPixels`). */
const keepPixels = (e: Engine) =>
  e.run(() => {
    const c = document.querySelector<HTMLCanvasElement>('.views-canvas')!;
    const g = new OffscreenCanvas(c.width, c.height).getContext('2d')!;
    g.drawImage(c, 0, 0);
    (window as unknown as { __kept: Uint8ClampedArray }).__kept = g.getImageData(0, 0, c.width, c.height).data;
    return c.width * c.height;
  });

/** How many of the canvas's pixels differ from those kept (by more than 30 over r, g, b). */
const changedPixels = (e: Engine) =>
  e.run(() => {
    const c = document.querySelector<HTMLCanvasElement>('.views-canvas')!;
    const g = new OffscreenCanvas(c.width, c.height).getContext('2d')!;
    g.drawImage(c, 0, 0);
    const now = g.getImageData(0, 0, c.width, c.height).data;
    const kept = (window as unknown as { __kept: Uint8ClampedArray }).__kept;
    let n = 0;
    for (let i = 0; i < now.length; i += 4)
      if (
        Math.abs(now[i]! - kept[i]!) + Math.abs(now[i + 1]! - kept[i + 1]!) + Math.abs(now[i + 2]! - kept[i + 2]!) >
        30
      )
        n++;
    return n;
  });

/** In each view shown, the pixels of strong colour (the model's faces, the w ramp) in its drawing. */
const colourfulPixelsPerView = (e: Engine) =>
  e.run(() => {
    const c = document.querySelector<HTMLCanvasElement>('.views-canvas')!;
    const g = new OffscreenCanvas(c.width, c.height).getContext('2d')!;
    g.drawImage(c, 0, 0);
    const cr = c.getBoundingClientRect(),
      k = c.width / cr.width;
    return [...document.querySelectorAll<HTMLElement>('.view:not([hidden]) .view-surface')].map((s) => {
      const r = s.getBoundingClientRect();
      const x = Math.round((r.left - cr.left) * k),
        y = Math.round((r.top - cr.top) * k);
      const d = g.getImageData(x, y, Math.round(r.width * k), Math.round(r.height * k)).data;
      let n = 0;
      for (let i = 0; i < d.length; i += 4)
        if (Math.max(d[i]!, d[i + 1]!, d[i + 2]!) - Math.min(d[i]!, d[i + 1]!, d[i + 2]!) > 90) n++;
      return { space: s.closest<HTMLElement>('.view')!.dataset.space!, n };
    });
  });

for (const [name, launch] of ENGINES) {
  describe.sequential(name, () => {
    let e: Engine;
    let site: { url: string; close(): Promise<void> };
    beforeAll(async () => {
      site = await serveDist();
      e = await launch();
    }, 60_000);
    afterAll(async () => {
      await e?.close();
      await site?.close();
    });
    const open = async (path: string) => {
      // (A fresh load each time, even where only the hash differs.)
      await e.goto('about:blank');
      await e.goto(`${site.url}${path}`);
      await ready(e);
      await drawn(e);
    };

    it('a student joins a live class by typing its code on the join page, and a pause holds the page until the class goes on', async () => {
      const server: ServerProcess = await startProcess({ CLASSROOM_DATA: freshDir() });
      const teacher = { close() {} } as ReturnType<typeof joinClass>;
      try {
        const c = (await (await fetch(`${server.url}/classroom/new`, { method: 'POST' })).json()) as {
          id: string;
          code: string;
          teacherToken: string;
        };
        Object.assign(teacher, joinClass(server.url, c.id, c.teacherToken));
        await teacher.synced;
        const publish = (state: object) => teacher.state().set('scene', JSON.stringify(state));
        publish({ paused: false });
        await e.goto('about:blank');
        await e.goto(`${server.url}/join`);
        await until('the join page', () => e.run(() => document.activeElement?.id === 'join-code'));
        await e.type('#join-code', `${c.code.slice(0, 3).toLowerCase()} ${c.code.slice(3)}`, true);
        await until('the class joined', () =>
          e.run(() => document.querySelector('.class-status')?.textContent === 'In the class.'),
        );
        expect(await e.run(() => location.hash)).toBe(`#class=${c.id}`);
        // Where vertex 0 is drawn: a click there probes it, unless the page is held.
        await e.run(() => window.pipeline.setState({ probe: 0 }));
        await drawn(e);
        const at = await e.run(() => {
          const r = document.querySelector('.view[data-space="object"] .probe-marker')!.getBoundingClientRect();
          return { x: r.left + r.width / 2, y: r.top + r.height / 2 };
        });
        await e.run(() => window.pipeline.setState({ probe: 7 }));
        await drawn(e);
        // Paused: the sheet says so, the page beneath is inert, and a click there changes nothing.
        publish({ paused: true });
        await until('the pause', () => e.run(() => document.querySelector('[role="dialog"].class-paused') !== null));
        expect(await e.run(() => document.getElementById('app')!.inert)).toBe(true);
        const before = await e.run(() => JSON.stringify(window.pipeline.getState()));
        await e.click(at.x, at.y);
        await drawn(e);
        expect(await e.run(() => JSON.stringify(window.pipeline.getState()))).toBe(before);
        publish({ paused: false });
        await until('the class going on', () => e.run(() => document.querySelector('.class-paused') === null));
        expect(await e.run(() => document.getElementById('app')!.inert)).toBe(false);
        // (The same click, the class going on, probes vertex 0: the check above could fail.)
        await e.click(at.x, at.y);
        await until('the click to probe vertex 0', () => e.run(() => window.pipeline.getState().probe === 0));
      } finally {
        teacher.close();
        await server.stop();
      }
    });

    it('starts with no script error, in WebGL 2', async () => {
      await open('/');
      expect(await e.run(() => !!document.createElement('canvas').getContext('webgl2'))).toBe(true);
      expect(await e.run(() => window.pipeline.getState().model)).toBe('letter-f');
      expect(await errors(e)).toEqual([]);
    });

    it('an edit typed into θ_fovy changes M_projection and the picture', async () => {
      await keepPixels(e);
      await e.type('#projection-perspective-fovyDeg', '60', true);
      await until('θ_fovy = 60', () => e.run(() => window.pipeline.getState().projection.perspective.fovyDeg === 60));
      await drawn(e);
      // d = 1/tan(θ/2) = 1/tan 30° = √3 (by hand).
      expect((await e.run(() => window.pipeline.matrices().projection))[1]![1]).toBeCloseTo(Math.sqrt(3), 9);
      expect(await changedPixels(e)).toBeGreaterThan(1000);
      expect(await errors(e)).toEqual([]);
    });

    it('a click on a vertex in the object view probes it', async () => {
      await open('/?probe=0');
      const marker = () =>
        e.run(() => {
          const r = document.querySelector('.view[data-space="object"] .probe-marker')!.getBoundingClientRect();
          return { x: r.left + r.width / 2, y: r.top + r.height / 2 };
        });
      const at = await marker();
      await e.run(() => window.pipeline.setState({ probe: 7 }));
      await drawn(e);
      expect(await marker()).not.toEqual(at);
      await e.click(at.x, at.y);
      await until('the click to probe vertex 0', () => e.run(() => window.pipeline.getState().probe === 0));
      expect(await errors(e)).toEqual([]);
    });

    it('a practice link poses its exercise and checks an answer', async () => {
      await open('/#practice=compute:7:1');
      const prompt = await e.run(() => document.querySelector('.practice-prompt')?.textContent ?? '');
      const m = /[Vv]ertex (\d+)/.exec(prompt);
      expect(m, prompt).not.toBeNull();
      const st = (await e.run(() => window.pipeline.getState())) as unknown as StateLike & { model: ModelId };
      const want = askedIn(prompt, referenceTrace(st, [...vertexOf(modelById(st.model), Number(m![1]))]));
      const answer = async (values: number[]) => {
        for (const [i, v] of values.entries()) await e.type(`#practice-n${i}`, String(v), i === values.length - 1);
      };
      const verdict = () => e.run(() => document.querySelector('.practice-verdict')?.textContent ?? '');
      // Off in its first number: told so, and which way, with no number of the answer.
      await answer(want.map((v, i) => (i === 0 ? v + 1 : v)));
      await until('a verdict', async () => (await verdict()) !== '');
      expect(await verdict()).toMatch(/too large/);
      await answer(want.map((v) => Number(v.toFixed(4))));
      await until('the verdict “Right.”', async () => (await verdict()) === 'Right.');
      expect(await errors(e)).toEqual([]);
    });

    it('a vertex shader of the student’s runs (transform feedback), and its gl_Position is the probe’s clip row', async () => {
      await open('/?probe=7');
      // gl_Position = (p, 2): for vertex 7 of the F, (−0.2, 1, −0.1) by hand, w = 2.
      const r = await e.run(() =>
        window.pipeline.shader.set(
          '#version 300 es\nin vec3 position;\nvoid main() {\n  gl_Position = vec4(position, 2.0);\n}\n',
        ),
      );
      expect(r).toEqual({ ok: true });
      const clip = await e.run(() => window.pipeline.probe().clip);
      [-0.2, 1, -0.1, 2].forEach((x, i) => {
        expect(clip[i]).toBeCloseTo(x, 6);
      });
      // An error is told on its line, and nothing changes.
      const bad = await e.run(() =>
        window.pipeline.shader.set('#version 300 es\nin vec3 position;\nvoid main() {\n  gl_Position = position;\n}\n'),
      );
      expect(bad.ok).toBe(false);
      const told = bad.ok ? [] : bad.errors;
      expect(told.length).toBeGreaterThan(0);
      expect(told.every((m) => m.line === 4)).toBe(true);
      expect(told.map((m) => m.message).join(' ')).toContain('gl_Position is a vec4 (x, y, z, w), and this is a vec3');
      expect((await e.run(() => window.pipeline.probe().clip))[3]).toBeCloseTo(2, 6);
      // A loop cut by a line continuation, and one in a macro, are loops to the compiler: refused on their lines.
      const loops = await e.run(() =>
        Promise.all(
          [
            '#version 300 es\nin vec3 position;\nvoid main() {\n  float s = 0.0;\n  f\\\nor (int i = 0; i < 3; i++) s += 1.0;\n  gl_Position = vec4(position, s);\n}\n',
            '#version 300 es\nin vec3 position;\n#define L_ while\nvoid main() {\n  float s = 0.0;\n  L_ (s < 3.0) s += 1.0;\n  gl_Position = vec4(position, s);\n}\n',
          ].map((src) => window.pipeline.shader.set(src)),
        ),
      );
      expect(
        loops.map((r) => (r.ok ? [] : r.errors.map((m) => [m.line, /loops are not run/.test(m.message)]))),
      ).toEqual([[[5, true]], [[3, true]]]);
      expect((await e.run(() => window.pipeline.probe().clip))[3]).toBeCloseTo(2, 6);
      // A GPU that takes 300 ms to give back gl_Position for the shader that writes w = 7: its trial run is refused.
      const slow = await e.run(() => {
        const gl2 = WebGL2RenderingContext.prototype;
        const sources = new WeakMap<WebGLShader, string>();
        const shaderSource = gl2.shaderSource;
        gl2.shaderSource = function (this: WebGL2RenderingContext, sh: WebGLShader, src: string) {
          sources.set(sh, src);
          return shaderSource.call(this, sh, src);
        };
        const read = gl2.getBufferSubData;
        gl2.getBufferSubData = function (this: WebGL2RenderingContext, ...args: unknown[]) {
          const program = this.getParameter(this.CURRENT_PROGRAM) as WebGLProgram | null;
          const shaders = program ? (this.getAttachedShaders(program) ?? []) : [];
          if (shaders.some((sh) => /w7\b/.test(sources.get(sh) ?? ''))) {
            const until = performance.now() + 300;
            while (performance.now() < until);
          }
          return (read as (...a: unknown[]) => void).apply(this, args);
        } as typeof read;
        return window.pipeline.shader.set(
          '#version 300 es\nin vec3 position;\nvoid main() {\n  float w7 = 7.0;\n  gl_Position = vec4(position, w7);\n}\n',
        );
      });
      expect(slow.ok ? '' : slow.errors.map((m) => m.message).join(' ')).toMatch(/ms over 8 vertices \(at most 250\)/);
      expect((await e.run(() => window.pipeline.probe().clip))[3]).toBeCloseTo(2, 6);
      await drawn(e);
      expect(await errors(e)).toEqual([]);
    });

    it('a bad link is named beside what it did, and the rest applies', async () => {
      await open('/?fovy=abc&near=2');
      const said = await e.run(() => document.querySelector('.notice li[data-param="fovy"]')?.textContent ?? '');
      expect(said).toContain('“abc” is not a number');
      expect(await e.run(() => window.pipeline.getState().projection.perspective.near)).toBe(2);
      expect(await errors(e)).toEqual([]);
    });

    it('a phone’s bar (the page in a 390 px frame): More holds the rest of the bar, opens within the frame, and Share opens within it', async () => {
      await open('/');
      const phone = await e.run(async () => {
        const frame = document.createElement('iframe');
        frame.style.cssText = 'position: fixed; left: 0; top: 0; width: 390px; height: 844px; border: 0; z-index: 9';
        frame.src = '/?model=cube';
        const loaded = new Promise((r) => frame.addEventListener('load', r, { once: true }));
        document.body.append(frame);
        await loaded;
        const d = frame.contentDocument!;
        // (The bar's controls go into More once the bar is in the page.)
        for (let i = 0; i < 200 && !d.querySelector('#more-menu #api-select'); i++)
          await new Promise((r) => setTimeout(r, 50));
        const shown = (el: Element) => el.getClientRects().length > 0;
        const name = (el: Element) =>
          (
            el.closest('label')?.querySelector('.bar-label')?.textContent ??
            el.getAttribute('aria-label') ??
            el.textContent ??
            ''
          ).trim();
        const bar = d.querySelector<HTMLElement>('header.bar')!;
        const own = [...bar.querySelectorAll('button, select')]
          .filter((el) => shown(el) && !el.closest('[popover]'))
          .map(name);
        // (A menu is placed under its button when it has opened: its toggle event comes a task later.)
        const settled = () => new Promise((r) => requestAnimationFrame(() => setTimeout(r, 0)));
        d.querySelector<HTMLButtonElement>('button[popovertarget="more-menu"]')!.click();
        await settled();
        const more = d.querySelector<HTMLElement>('#more-menu')!;
        const inMore = [...more.querySelectorAll('button, select')].filter(
          (el) => shown(el) && el.parentElement!.closest('[popover]') === more,
        );
        const outside = inMore
          .map((el) => [name(el), el.getBoundingClientRect()] as const)
          .filter(([, r]) => !(r.left >= 0 && r.right <= 390 && r.top >= 0 && r.bottom <= 844))
          .map(
            ([n, r]) =>
              `${n} ${Math.round(r.left)}–${Math.round(r.right)} × ${Math.round(r.top)}–${Math.round(r.bottom)}`,
          );
        d.querySelector<HTMLButtonElement>('button[popovertarget="share-menu"]')!.click();
        await settled();
        return {
          scroll: bar.scrollWidth - bar.clientWidth,
          own,
          inMore: inMore.map(name),
          outside,
          shareOpen: d.querySelector('#share-menu')!.matches(':popover-open') && more.matches(':popover-open'),
          errors: (frame.contentWindow as unknown as { __errors: string[] }).__errors,
        };
      });
      expect(phone).toEqual({
        scroll: 0,
        own: ['Model', 'Open…', 'More ▾', 'Panel'],
        inMore: ['Conventions', 'Tour', 'Undo', 'Redo', 'Reset scene', 'Display ▾', 'Share ▾'],
        outside: [],
        shareOpen: true,
        errors: [],
      });
      expect(await errors(e)).toEqual([]);
    });

    it('embed mode draws the views asked for, and nothing of the page around them', async () => {
      await open('/?embed=1&views=clip,ndc');
      expect(await e.run(() => document.querySelector<HTMLElement>('header.bar')?.offsetParent ?? null)).toBeNull();
      const views = await colourfulPixelsPerView(e);
      expect(views.map((v) => v.space)).toEqual(['clip', 'ndc']);
      for (const v of views) expect(v.n, `${v.space}: the model's colours`).toBeGreaterThan(150);
      expect(await errors(e)).toEqual([]);
    });
  });
}
