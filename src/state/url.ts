/**
 * The document state in the URL's query, readable and writable by hand:
 *   ?v=1&model=cube&fovy=60&near=1&far=10&eye=3,2,5
 * Only what differs from the defaults is written. `v` is the link format's
 * version (old links keep working: a version is migrated, never guessed).
 * Each parameter is read on its own; one that is unknown or invalid is
 * reported by name and the default stands for it. See docs/url.md.
 */
import type { Problem } from '../core/validate';
import { defaultDocument, type DocumentState } from './document';
import { GRAPHICS_APIS } from '../core/conventions';
import { BUILT_IN_MODELS } from '../core/models';

export const URL_VERSION = 1;

type Doc = DocumentState;
type Patch = Record<string, unknown>;

interface Param {
  /** Write the parameter's value, or null when it is the default's. */
  write(d: Doc, def: Doc): string | null;
  /** Read the text into a patch, or a problem in words. */
  read(text: string): Patch | string;
}

const num = (s: string): number | null => {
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

/** Every parameter of the link, in the order it is written. */
export const PARAMS: Readonly<Record<string, Param>> = {
  // A model read from a file cannot travel in a link: the link keeps the default model for it.
  model: choice(
    BUILT_IN_MODELS,
    (d) => (d.model === 'file' ? 'letter-f' : d.model),
    (model) => ({ model }),
  ),
  t: vector(
    3,
    (d) => d.modeling.translation,
    (translation) => ({ modeling: { translation } }),
  ),
  rot: vector(
    3,
    (d) => d.modeling.rotationDeg,
    (rotationDeg) => ({ modeling: { rotationDeg } }),
  ),
  scale: vector(
    3,
    (d) => d.modeling.scale,
    (scale) => ({ modeling: { scale } }),
  ),
  M: matrix(
    (d) => d.modeling.matrix,
    (m) => ({ modeling: { matrix: m } }),
  ),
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
  // Readable by hand: keep the commas.
  return `?${q.toString().replace(/%2C/g, ',')}`;
}

export interface DecodedLink {
  /** One patch per parameter read, in order. */
  patches: { param: string; patch: Patch }[];
  /** Parameters that were unknown or could not be read, each with why. */
  problems: Problem[];
}

/** Read a query string; nothing is applied here. Parameters that are not the link's own (`embed`, `views`, … of later versions) are reported. */
export function decodeQuery(search: string, known: readonly string[] = []): DecodedLink {
  const q = new URLSearchParams(search);
  const patches: DecodedLink['patches'] = [];
  const problems: Problem[] = [];
  const v = q.get('v');
  if (v !== null && v !== String(URL_VERSION))
    problems.push({
      path: 'v',
      message: `v=${v}: this link is from a version of the tool that this one does not know (it knows v=${URL_VERSION}); its settings are read as v=${URL_VERSION}.`,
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

/** The parameters whose values differ between two queries (sorted): what a step changed. */
export function changedParams(a: string, b: string): string[] {
  const pa = new URLSearchParams(a),
    pb = new URLSearchParams(b);
  const keys = new Set([...pa.keys(), ...pb.keys()]);
  return [...keys].filter((k) => pa.getAll(k).join('&') !== pb.getAll(k).join('&')).sort();
}
