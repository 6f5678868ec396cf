// The origin rules of the postMessage bridge (app/api/embedPolicy.ts) and the CSP strings (app/api/csp.ts).
import { describe, expect, test } from 'vitest';
import { devPolicy, headerPolicy, metaPolicy } from '../../../app/api/csp.ts';
import { OPEN_METHODS, mayCallAll, parseOriginList, refusal, resolveOriginPolicy } from '../../../app/api/embedPolicy.ts';

const SELF = 'https://app.example';

describe('embedPolicy', () => {
  test('origin lists: origins normalised, paths, opaque origins and junk reported, * only where allowed', () => {
    const l = parseOriginList('https://a.example, https://b.example:8443/  http://c.example/path nope file:///x null', false);
    expect([...(l.origins as Set<string>)]).toEqual(['https://a.example', 'https://b.example:8443']);
    expect(l.invalid).toEqual(['http://c.example/path', 'nope', 'file:///x', 'null']);
    expect(parseOriginList('*', true).origins).toBe('*');
    expect(parseOriginList('*', false).invalid).toEqual(['*']);
    expect((parseOriginList(undefined, true).origins as Set<string>).size).toBe(0);
  });

  test('only the app origin by default; the build list and the meta join; the URL only narrows', () => {
    const none = resolveOriginPolicy({ self: SELF });
    expect(mayCallAll(none, SELF)).toBe(true);
    expect(mayCallAll(none, 'https://evil.example')).toBe(false);
    expect(mayCallAll(none, 'null')).toBe(false);

    const both = resolveOriginPolicy({ self: SELF, build: 'https://a.example', meta: 'https://b.example' });
    expect(mayCallAll(both, 'https://a.example')).toBe(true);
    expect(mayCallAll(both, 'https://b.example')).toBe(true);

    // The framing page writes the URL: naming itself there grants nothing, naming an allowed origin narrows to it.
    const selfGrant = resolveOriginPolicy({ self: SELF, build: 'https://a.example', url: 'https://evil.example' });
    expect(mayCallAll(selfGrant, 'https://evil.example')).toBe(false);
    expect(mayCallAll(selfGrant, 'https://a.example')).toBe(false);
    expect(mayCallAll(selfGrant, SELF)).toBe(true);
    const narrowed = resolveOriginPolicy({ self: SELF, build: 'https://a.example https://b.example', url: 'https://b.example' });
    expect(mayCallAll(narrowed, 'https://a.example')).toBe(false);
    expect(mayCallAll(narrowed, 'https://b.example')).toBe(true);
    // '*' in the URL widens nothing (and is reported); in the deployment's list it allows every origin, opaque too.
    const urlStar = resolveOriginPolicy({ self: SELF, url: '*' });
    expect(mayCallAll(urlStar, 'https://evil.example')).toBe(false);
    expect(urlStar.ignored).toEqual(['*']);
    const star = resolveOriginPolicy({ self: SELF, build: '*' });
    expect(mayCallAll(star, 'https://any.example')).toBe(true);
    expect(mayCallAll(star, 'null')).toBe(true);
    expect(mayCallAll(resolveOriginPolicy({ self: SELF, build: '*', url: 'https://b.example' }), 'https://any.example')).toBe(false);
  });

  test('open methods push or view; reads and long runs are not among them; a refusal names method and origin', () => {
    for (const m of ['load', 'loadExample', 'ready', 'setFoldPercent']) expect(OPEN_METHODS.has(m)).toBe(true);
    for (const m of ['positions', 'faces', 'setImportSettings', 'stats', 'screenPoint', 'worldMatrix', 'step', 'setParams', 'setStepsPerFrame', 'pin', 'pull', 'unpin', 'setSolver']) {
      expect(OPEN_METHODS.has(m)).toBe(false);
    }
    expect(refusal('stats', 'https://evil.example', SELF)).toMatch(/^stats: refused for origin https:\/\/evil\.example:/);
  });

  test('CSP: no inline or eval script in the built pages; the meta carries no header-only directive', () => {
    for (const p of [metaPolicy(), headerPolicy()]) {
      expect(p).toMatch(/(^|; )script-src 'self' 'wasm-unsafe-eval'(;|$)/);
      expect(p).toMatch(/(^|; )object-src 'none'(;|$)/);
      expect(p).not.toMatch(/'unsafe-eval'/); // only 'wasm-unsafe-eval': WebAssembly compiles, JS eval does not
    }
    expect(metaPolicy()).not.toMatch(/frame-ancestors/);
    expect(headerPolicy().startsWith(metaPolicy())).toBe(true);
    expect(devPolicy()).toMatch(/script-src 'self' 'unsafe-inline'/);
  });
});
