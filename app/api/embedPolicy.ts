// Who may drive the app over postMessage (app/api/README.md, "Embedding policy"; docs/decisions/embedding-policy.md).
// Pure functions, DOM-free, so the rules are unit-tested in node and reused by any other message protocol.

/**
 * Methods any origin may call from the window that framed or opened the app: they push a pattern or change how
 * the pushed pattern is shown, and answer nothing about the user's own work. Every other method (reads, `step`,
 * solver settings, pins, anything added later) answers only the app's origin and the origins the deployment allows.
 */
export const OPEN_METHODS: ReadonlySet<string> = new Set([
  'ready',
  'load',
  'loadExample',
  'setFoldPercent',
  'pause',
  'resume',
  'reset',
  'setStrain',
]);

/** The most text one `load` message may carry: 16 MiB of characters (UTF-16 code units), well above any real pattern. */
export const MAX_MESSAGE_TEXT = 16 * 1024 * 1024;
/** A message's `step(n)` runs at most this many steps between yields to the event loop (fewer if they are slow). */
export const MESSAGE_STEP_CHUNK = 1000;
/** The most steps one `step` message may ask for; later messages wait behind a running step, so it is bounded. */
export const MESSAGE_STEP_MAX = 1_000_000;

/** The name of the deployment's optional `<meta name=… content="https://a.example https://b.example">` allow-list. */
export const ALLOW_META_NAME = 'origami-allowed-origins';
/** The URL parameter that narrows the allow-list (it can never widen it: the framing page chooses the URL). */
export const ALLOW_URL_PARAM = 'allowOrigin';

export interface OriginList {
  /** Normalised origins (`scheme://host[:port]`), or '*' for every origin. */
  origins: Set<string> | '*';
  /** Entries that are not origins, for a console warning. */
  invalid: string[];
}

/** Parses a comma- or space-separated list of origins; '*' (deployment lists only) means every origin. */
export function parseOriginList(text: string | null | undefined, allowStar: boolean): OriginList {
  const origins = new Set<string>();
  const invalid: string[] = [];
  for (const raw of (text ?? '').split(/[\s,]+/)) {
    const entry = raw.trim();
    if (!entry) continue;
    if (entry === '*') {
      if (allowStar) return { origins: '*', invalid };
      invalid.push(entry);
      continue;
    }
    let origin = 'null';
    try {
      origin = new URL(entry).origin;
    } catch {
      // not a URL: reported below
    }
    // An opaque origin ('null': file:, data:, sandboxed frames) names no one in particular, so it is never listed.
    if (origin === 'null' || origin !== entry.replace(/\/+$/, '')) invalid.push(entry);
    else origins.add(origin);
  }
  return { origins, invalid };
}

export interface OriginPolicy {
  /** The app's own origin: always allowed. */
  readonly self: string;
  /** Origins besides self that may call every method; '*' for all. */
  readonly allowed: ReadonlySet<string> | '*';
  /** Entries ignored while resolving (bad syntax, or '*' in the URL), for one console warning. */
  readonly ignored: string[];
}

/**
 * The deployment decides who may read: the build-time list (VITE_ORIGAMI_ALLOWED_ORIGINS) and the served page's
 * meta tag, joined. The URL's list only intersects that: a page that frames or opens the app writes the URL, so
 * naming itself there grants nothing.
 */
export function resolveOriginPolicy(opts: { self: string; build?: string | null; meta?: string | null; url?: string | null }): OriginPolicy {
  const build = parseOriginList(opts.build, true);
  const meta = parseOriginList(opts.meta, true);
  const ignored = [...build.invalid, ...meta.invalid];
  let allowed: Set<string> | '*' =
    build.origins === '*' || meta.origins === '*' ? '*' : new Set([...build.origins, ...meta.origins]);
  if (opts.url != null) {
    const url = parseOriginList(opts.url, false);
    for (const o of url.invalid) ignored.push(o);
    const narrow = url.origins as Set<string>;
    allowed = allowed === '*' ? narrow : new Set([...allowed].filter((o) => narrow.has(o)));
  }
  return { self: opts.self, allowed, ignored };
}

/** Whether a message from `origin` may call every method (not only the open ones). */
export function mayCallAll(policy: OriginPolicy, origin: string): boolean {
  if (origin === 'null' || !origin) return policy.allowed === '*';
  return origin === policy.self || policy.allowed === '*' || policy.allowed.has(origin);
}

/** The error a refused call answers with: names the method and the caller's origin. */
export function refusal(method: string, origin: string, self: string): string {
  return (
    `${method}: refused for origin ${origin || 'null'}: methods that read the model or run long answer only the app's ` +
    `own origin (${self}) and the origins its deployment allows; any origin may call ${[...OPEN_METHODS].join(', ')} ` +
    '(app/api/README.md, "Embedding policy")'
  );
}
