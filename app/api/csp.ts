// The Content-Security-Policy of the app (docs/decisions/embedding-policy.md). Build: a <meta> in every page, and the
// same policy as a header from `vite preview` (what a host should send; the one place frame-ancestors could go). Dev:
// a header that also lets the React refresh preamble (an inline script) and the HMR socket through. vite.config.ts only.
import type { Plugin } from 'vite';

/** Directives a <meta> tag can carry (frame-ancestors cannot be set by a meta tag: it is header-only). */
const BASE: Record<string, string[]> = {
  'default-src': ["'self'"],
  // 'wasm-unsafe-eval' lets WebAssembly compile (the XR panel's yoga layout, @react-three/uikit); JS eval stays refused.
  'script-src': ["'self'", "'wasm-unsafe-eval'"],
  // leva (stitches) and the XR emulator's panel (styled-components) inject <style> elements at run time.
  'style-src': ["'self'", "'unsafe-inline'"],
  // Textures and controller models decode from data: and blob: URLs; export downloads are blob: URLs.
  'img-src': ["'self'", 'data:', 'blob:'],
  'font-src': ["'self'", 'data:'],
  'media-src': ["'self'", 'blob:'],
  // three's loaders fetch data: and blob: URIs (embedded glTF buffers and images).
  'connect-src': ["'self'", 'data:', 'blob:'],
  // The solver worker is a same-origin module; blob: workers can only come from same-origin script.
  'worker-src': ["'self'", 'blob:'],
  'object-src': ["'none'"],
  'base-uri': ["'self'"],
  'form-action': ["'none'"],
};

/**
 * frame-ancestors, deliberately unset: any page may frame the app. The embed protocol (load-only messages from the
 * framing page) is meant for any page, and the methods that read the user's work answer only allowed origins
 * whoever frames the app. `frame-ancestors *` would not say the same: Chromium then refuses parents with an opaque
 * origin (about:blank, data:, sandboxed frames) and file: pages. A deployment that restricts framing lists its
 * sources here (or in its host's header), e.g. ["'self'", 'https://tools.example'].
 */
const FRAME_ANCESTORS: string[] | null = null;

function serialize(d: Record<string, string[]>): string {
  return Object.entries(d)
    .map(([k, v]) => `${k} ${v.join(' ')}`)
    .join('; ');
}

/** The policy as a <meta http-equiv> can carry it. */
export function metaPolicy(): string {
  return serialize(BASE);
}

/** The full policy for a response header: the meta's directives plus frame-ancestors when one is chosen. */
export function headerPolicy(): string {
  return serialize(FRAME_ANCESTORS ? { ...BASE, 'frame-ancestors': FRAME_ANCESTORS } : BASE);
}

/** Dev server only: the React refresh preamble is an inline module script and HMR talks over a WebSocket. */
export function devPolicy(): string {
  return serialize({
    ...BASE,
    'script-src': ["'self'", "'unsafe-inline'", "'wasm-unsafe-eval'"],
    'connect-src': [...BASE['connect-src'], 'ws:', 'wss:'],
    ...(FRAME_ANCESTORS ? { 'frame-ancestors': FRAME_ANCESTORS } : {}),
  });
}

/** Vite plugin: the meta tag in every built page; the header on the preview and dev servers. */
export function cspPlugin(): Plugin {
  return {
    name: 'origami-csp',
    config() {
      return {
        preview: { headers: { 'Content-Security-Policy': headerPolicy() } },
        server: { headers: { 'Content-Security-Policy': devPolicy() } },
      };
    },
    transformIndexHtml: {
      order: 'post',
      handler(html, ctx) {
        // Only the built pages: in dev the header (with the refresh preamble allowed) is the policy.
        if (ctx.server) return html;
        // Right after the charset (which must come first), before every script and style it governs.
        const meta = `<meta http-equiv="Content-Security-Policy" content="${metaPolicy()}" />`;
        const charset = /<meta charset="[^"]*"\s*\/?>/i;
        return charset.test(html) ? html.replace(charset, (m) => `${m}\n    ${meta}`) : html.replace(/<head>/i, `<head>\n    ${meta}`);
      },
    },
  };
}
