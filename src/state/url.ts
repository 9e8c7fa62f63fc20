/**
 * The document state in the URL's query, readable and writable by hand:
 *   ?v=1&model=cube&fovy=60&near=1&far=10&eye=3,2,5
 * Only what differs from the defaults is written. `v` is the link format's
 * version (old links keep working: a version is migrated, never guessed).
 * Each parameter is read on its own; one that is unknown or invalid is
 * reported by name and the default stands for it. See docs/url.md.
 */
import type { Problem } from '../core/pipeline/validate';
import type { Rows } from '../core/math/mat4';
import type { ModelingStep } from '../core/pipeline/modeling';
import { defaultDocument, LONE_PART_NAME, type DocumentState } from './document';
import { createStore } from './store';
import { GRAPHICS_APIS } from '../core/pipeline/conventions';
import { BUILT_IN_MODELS } from '../core/models/models';

export const URL_VERSION = 1;

type Doc = DocumentState;
type Patch = Record<string, unknown>;

interface Param {
  /** Write the parameter's value, or null when it is the default's. */
  write(d: Doc, def: Doc): string | null;
  /** Read the text into a patch, or a problem in words. */
  read(text: string): Patch | string;
}

export const num = (s: string): number | null => {
  const t = s.trim();
  if (!/^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i.test(t)) return null;
  return Number(t);
};
/** n comma-separated numbers, or a message. */
const nums = (s: string, n: number): number[] | string => {
  const parts = s.split(',');
  if (parts.length !== n) return `needs ${n} numbers separated by commas, got ${parts.length}`;
  const v = parts.map(num);
  const bad = v.indexOf(null);
  return bad >= 0 ? `“${parts[bad]}” is not a number` : (v as number[]);
};
/** The shortest text that reads back as the same number (JS’s own), so links round-trip exactly. */
const show = (v: number) => (Object.is(v, -0) ? '0' : String(v));
const list = (v: readonly number[]) => v.map(show).join(',');
const same = (a: unknown, b: unknown) => JSON.stringify(a) === JSON.stringify(b);
const rows = (v: number[]) => [v.slice(0, 4), v.slice(4, 8), v.slice(8, 12), v.slice(12, 16)];

/** A parameter holding a list of numbers at one place of the document. */
function vector(n: number, get: (d: Doc) => readonly number[], set: (v: number[]) => Patch): Param {
  return {
    write: (d, def) => (same(get(d), get(def)) ? null : list(get(d))),
    read: (t) => {
      const v = nums(t, n);
      return typeof v === 'string' ? v : set(v);
    },
  };
}
/** A parameter holding one number. */
function scalar(get: (d: Doc) => number, set: (v: number) => Patch): Param {
  return vector(
    1,
    (d) => [get(d)],
    (v) => set(v[0]!),
  );
}
/** A typed matrix, 16 numbers row by row, or absent. */
function matrix(get: (d: Doc) => number[][] | null, set: (v: number[][] | null) => Patch): Param {
  return {
    write: (d) => (get(d) ? list(get(d)!.flat()) : null),
    read: (t) => {
      const v = nums(t, 16);
      return typeof v === 'string' ? v : set(rows(v));
    },
  };
}
function choice<T extends string>(options: readonly T[], get: (d: Doc) => T, set: (v: T) => Patch): Param {
  return {
    write: (d, def) => (get(d) === get(def) ? null : get(d)),
    read: (t) => ((options as readonly string[]).includes(t) ? set(t as T) : `must be one of ${options.join(', ')}`),
  };
}
function flag(get: (d: Doc) => boolean, set: (v: boolean) => Patch): Param {
  return {
    write: (d, def) => (get(d) === get(def) ? null : get(d) ? '1' : '0'),
    read: (t) => (t === '1' || t === 'true' ? set(true) : t === '0' || t === 'false' ? set(false) : 'must be 1 or 0'),
  };
}
const bounds = (key: 'orthographic' | 'frustum'): Param =>
  vector(
    6,
    (d) => {
      const b = d.projection[key];
      return [b.left, b.right, b.bottom, b.top, b.near, b.far];
    },
    ([left, right, bottom, top, near, far]) => ({ projection: { [key]: { left, right, bottom, top, near, far } } }),
  );

/** A parameter that is read, never written: the steps say it now. */
function legacy(n: number, set: (v: number[]) => Patch): Param {
  return {
    write: () => null,
    read: (t) => {
      const v = nums(t, n);
      return typeof v === 'string' ? v : set(v);
    },
  };
}

/**
 * The steps of M_object→world, in written order, separated by ";":
 *   t1,2,3 translate · rx30, ry-30, rz5 rotate about an axis of the object ·
 *   ra1,1,0,45 rotate 45° about (1, 1, 0) · s2 or s1,2,3 scale ·
 *   m followed by the 12 numbers of rows 1 to 3 (row 4 is 0 0 0 1) a typed matrix;
 *   a "!" before a step switches it off; "none" is no step at all (M = I).
 */
export function writeSteps(steps: readonly ModelingStep[]): string {
  if (steps.length === 0) return 'none';
  return steps
    .map((st) => {
      const off = st.on === false ? '!' : '';
      switch (st.kind) {
        case 'translate':
          return `${off}t${list(st.by)}`;
        case 'scale':
          return `${off}s${st.by[0] === st.by[1] && st.by[1] === st.by[2] ? show(st.by[0]) : list(st.by)}`;
        case 'rotate':
          return typeof st.axis === 'string'
            ? `${off}r${st.axis}${show(st.deg)}`
            : `${off}ra${list([...st.axis, st.deg])}`;
        default:
          return `${off}m${list(st.rows.slice(0, 3).flat())}`;
      }
    })
    .join(';');
}

/** `writeSteps` read back, or what is wrong in words (naming the step). */
export function readSteps(text: string): ModelingStep[] | string {
  const t = text.trim();
  if (t === '' || t === 'none') return [];
  const out: ModelingStep[] = [];
  const parts = t.split(';');
  for (const [i, raw] of parts.entries()) {
    const part = raw.trim();
    const off = part.startsWith('!');
    const body = off ? part.slice(1) : part;
    const on = off ? { on: false } : {};
    const what = `step ${i + 1} (“${part}”)`;
    const hit = /^(t|s|rx|ry|rz|ra|m)(.*)$/.exec(body);
    if (!hit) return `${what} must start with t, rx, ry, rz, ra, s or m`;
    const [, kind, rest] = hit as unknown as [string, string, string];
    const count = kind === 't' ? [3] : kind === 's' ? [1, 3] : kind === 'ra' ? [4] : kind === 'm' ? [12] : [1];
    const n = rest.split(',').length;
    const v = nums(rest, count.includes(n) ? n : count[count.length - 1]!);
    if (typeof v === 'string') return `${what} ${v}`;
    if (kind === 't') out.push({ kind: 'translate', by: [v[0]!, v[1]!, v[2]!], ...on });
    else if (kind === 's')
      out.push({ kind: 'scale', by: v.length === 1 ? [v[0]!, v[0]!, v[0]!] : [v[0]!, v[1]!, v[2]!], ...on });
    else if (kind === 'ra') out.push({ kind: 'rotate', axis: [v[0]!, v[1]!, v[2]!], deg: v[3]!, ...on });
    else if (kind === 'm') out.push({ kind: 'matrix', rows: rows([...v, 0, 0, 0, 1]) as Rows, ...on });
    else out.push({ kind: 'rotate', axis: kind[1] as 'x' | 'y' | 'z', deg: v[0]!, ...on });
  }
  return out;
}

/** A model read from a file cannot travel in a link: the link keeps the default model for it. */
export const linkModel = (model: string) => (model === 'file' ? 'letter-f' : model);
/** The link's `parts` (state/partsLink.ts), once the scenes of parts have loaded (state/partsSupport.ts). */
let partsLink: { write(parts: Doc['parts']): string; read(text: string): Doc['parts'] | string } | null = null;
/** Read and write the link's `parts` with `codec` from now on. */
export function usePartsLink(codec: NonNullable<typeof partsLink>): void {
  partsLink = codec;
}

/** Whether a scene is the one part that scenes have always been: its link needs no `parts`. */
const lonePart = (d: Doc) => d.parts.length === 1 && d.parts[0]!.name === LONE_PART_NAME;

/** Every parameter of the link, in the order it is written. */
export const PARAMS: Readonly<Record<string, Param>> = {
  // (A scene of parts writes its models and steps in `parts`.)
  model: {
    write: (d, def) => (!lonePart(d) || linkModel(d.model) === def.model ? null : linkModel(d.model)),
    read: choice(
      BUILT_IN_MODELS,
      (d) => d.model,
      (model) => ({ model }),
    ).read,
  },
  // M_object→world as its steps, e.g. steps=t1.9,0.7,0.6;ry-30 (see `writeSteps`).
  steps: {
    write: (d, def) =>
      !lonePart(d) || same(d.modeling.steps, def.modeling.steps) ? null : writeSteps(d.modeling.steps),
    read: (t) => {
      const steps = readSteps(t);
      return typeof steps === 'string' ? steps : { modeling: { steps } };
    },
  },
  // A scene of parts (see `writeParts`), and the part in hand when it is not the first.
  parts: {
    // (A scene of parts is not taken before its chunk has come: setState refuses it, and the page loads the chunk
    // before it reads a link that names `parts`.)
    write: (d) => (lonePart(d) || !partsLink ? null : partsLink.write(d.parts)),
    read: (t) => {
      const parts = partsLink ? partsLink.read(t) : 'the scene of parts is still loading';
      return typeof parts === 'string' ? parts : { parts };
    },
  },
  part: scalar(
    (d) => d.part,
    (part) => ({ part }),
  ),
  // The fields of links from before the steps: read as T · Rx · Ry · Rz · S, or M as one typed step (state/modelingPatch.ts).
  t: legacy(3, (translation) => ({ modeling: { translation } })),
  rot: legacy(3, (rotationDeg) => ({ modeling: { rotationDeg } })),
  scale: legacy(3, (scale) => ({ modeling: { scale } })),
  M: legacy(16, (m) => ({ modeling: { matrix: rows(m) } })),
  eye: vector(
    3,
    (d) => d.viewing.eye,
    (eye) => ({ viewing: { eye } }),
  ),
  target: vector(
    3,
    (d) => d.viewing.target,
    (target) => ({ viewing: { target } }),
  ),
  up: vector(
    3,
    (d) => d.viewing.up,
    (up) => ({ viewing: { up } }),
  ),
  V: matrix(
    (d) => d.viewing.matrix,
    (m) => ({ viewing: { matrix: m } }),
  ),
  proj: choice(
    ['perspective', 'orthographic', 'frustum'] as const,
    (d) => d.projection.kind,
    (kind) => ({ projection: { kind } }),
  ),
  fovy: scalar(
    (d) => d.projection.perspective.fovyDeg,
    (fovyDeg) => ({ projection: { perspective: { fovyDeg } } }),
  ),
  aspect: scalar(
    (d) => d.projection.perspective.aspect,
    (aspect) => ({ projection: { perspective: { aspect }, aspectLinked: false } }),
  ),
  near: scalar(
    (d) => d.projection.perspective.near,
    (near) => ({ projection: { perspective: { near } } }),
  ),
  far: scalar(
    (d) => d.projection.perspective.far,
    (far) => ({ projection: { perspective: { far } } }),
  ),
  ortho: bounds('orthographic'),
  frustum: bounds('frustum'),
  P: matrix(
    (d) => d.projection.matrix,
    (m) => ({ projection: { matrix: m } }),
  ),
  api: choice(
    GRAPHICS_APIS,
    (d) => d.api,
    (api) => ({ api }),
  ),
  depth: choice(
    ['NO', 'ZO'] as const,
    (d) => d.depth.range,
    (range) => ({ depth: { range } }),
  ),
  reversed: flag(
    (d) => d.depth.reversed,
    (reversed) => ({ depth: { reversed } }),
  ),
  inf: flag(
    (d) => d.projection.infiniteFar,
    (infiniteFar) => ({ projection: { infiniteFar } }),
  ),
  vp: vector(
    4,
    (d) => [d.viewport.x, d.viewport.y, d.viewport.width, d.viewport.height],
    ([x, y, width, height]) => ({ viewport: { x, y, width, height } }),
  ),
  vpdepth: vector(
    2,
    (d) => [d.viewport.near, d.viewport.far],
    ([near, far]) => ({ viewport: { near, far } }),
  ),
  probe: scalar(
    (d) => d.probe,
    (probe) => ({ probe }),
  ),
  // The vertex shader's source as it is (null, the default, is not written); the document compiles it before it is taken.
  shader: {
    write: (d) => d.shader,
    read: (t) => ({ shader: t }),
  },
};

/** The query string for a document: `v` and every parameter that differs from the defaults. */
export function encodeQuery(d: Doc): string {
  const def = defaultDocument();
  const q = new URLSearchParams({ v: String(URL_VERSION) });
  for (const [k, p] of Object.entries(PARAMS)) {
    // The aspect is written only when it is not linked to the viewport (a linked a follows vp).
    if (k === 'aspect' && d.projection.aspectLinked) continue;
    const s = p.write(d, def);
    if (s !== null) q.set(k, s);
  }
  // Readable by hand: keep the commas, the steps' ";" and "!", and the parts' "|" and "~".
  return `?${q.toString().replace(/%2C/g, ',').replace(/%3B/g, ';').replace(/%21/g, '!').replace(/%7C/g, '|').replace(/%7E/g, '~')}`;
}

export interface DecodedLink {
  /** One patch per parameter read, in order. */
  patches: { param: string; patch: Patch }[];
  /** Parameters that were unknown or could not be read, each with why. */
  problems: Problem[];
}

/**
 * Read a query string; nothing is applied here. Parameters that are not the link's own (`embed`, `views`, … of later
 * versions) are reported.
 */
export function decodeQuery(search: string, known: readonly string[] = []): DecodedLink {
  const q = new URLSearchParams(search);
  const patches: DecodedLink['patches'] = [];
  const problems: Problem[] = [];
  const v = q.get('v');
  if (v !== null && v !== String(URL_VERSION))
    problems.push({
      path: 'v',
      message:
        `v=${v}: this link is from a version of the tool that this one does not know (it knows ` +
        `v=${URL_VERSION}); its settings are read as v=${URL_VERSION}.`,
    });
  for (const [key, value] of q) {
    if (key === 'v' || known.includes(key)) continue;
    const p = Object.hasOwn(PARAMS, key) ? PARAMS[key] : undefined;
    if (!p) {
      problems.push({ path: key, message: `“${key}” is not a setting of this tool; it was ignored.` });
      continue;
    }
    const r = p.read(value);
    if (typeof r === 'string') problems.push({ path: key, message: `${key}=${value}: ${r}; the default stands.` });
    else patches.push({ param: key, patch: r });
  }
  return { patches, problems };
}

/** Two patches as one (later wins; lists are replaced whole). */
function combine(a: Patch, b: Patch): Patch {
  const out: Patch = { ...a };
  for (const [k, v] of Object.entries(b)) {
    const cur = out[k];
    out[k] =
      v && cur && typeof v === 'object' && typeof cur === 'object' && !Array.isArray(v) && !Array.isArray(cur)
        ? combine(cur as Patch, v as Patch)
        : v;
  }
  return out;
}

/** The dotted paths of a patch's leaves. */
function leaves(p: Patch, base = ''): string[] {
  return Object.entries(p).flatMap(([k, v]) => {
    const path = base ? `${base}.${k}` : k;
    return v && typeof v === 'object' && !Array.isArray(v) ? leaves(v as Patch, path) : [path];
  });
}

/**
 * Apply a decoded link through `setState`: everything valid is applied; a
 * parameter whose value the document refuses (n ≥ f, say) is dropped with the
 * document's own message, and the defaults stand for it.
 */
export function applyLink(
  setState: (patch: Patch) => { ok: true } | { ok: false; errors: Problem[] },
  link: DecodedLink,
): Problem[] {
  const problems = [...link.problems];
  let kept = [...link.patches];
  for (let round = 0; round <= link.patches.length; round++) {
    if (kept.length === 0) break;
    const r = setState(kept.reduce((acc, p) => combine(acc, p.patch), {} as Patch));
    if (r.ok) break;
    // Drop the parameters the errors point at: those writing the error's field, or failing that its group.
    const blamed = new Set<string>();
    for (const e of r.errors) {
      const group = e.path.split('.').slice(0, -1).join('.');
      const exact = kept.filter((p) => leaves(p.patch).some((l) => e.path === l || e.path.startsWith(`${l}.`)));
      const near = exact.length ? exact : kept.filter((p) => leaves(p.patch).some((l) => group && l.startsWith(group)));
      const culprits = near.length ? near : kept;
      for (const c of culprits) {
        if (!blamed.has(c.param))
          problems.push({ path: c.param, message: `${c.param}: ${e.message} The default stands.` });
        blamed.add(c.param);
      }
    }
    kept = kept.filter((p) => !blamed.has(p.param));
  }
  return problems;
}

/**
 * The document a URL describes: the defaults, with every valid parameter applied, each checked whole (its shape too:
 * the caller has loaded the schema first, `loadDocumentSchema`). `known` are the link's other parameters (display,
 * allow).
 */
export function documentFromUrl(
  search: string,
  known: readonly string[] = [],
): { doc: DocumentState; problems: Problem[] } {
  const s = createStore();
  const problems = applyLink(s.setState, decodeQuery(search, known));
  return { doc: s.doc.value, problems };
}

/** The parameters whose values differ between two queries (sorted): what a step changed. */
export function changedParams(a: string, b: string): string[] {
  const pa = new URLSearchParams(a),
    pb = new URLSearchParams(b);
  const keys = new Set([...pa.keys(), ...pb.keys()]);
  return [...keys].filter((k) => pa.getAll(k).join('&') !== pb.getAll(k).join('&')).sort();
}
