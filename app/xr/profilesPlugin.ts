// Vite plugin: the WebXR input-profile files (controller layouts; the Quest and hand models) served from the
// app itself, because @react-three/xr fetches them at runtime and the default CDN is unreachable offline (and
// a controller without its layout gets no state at all). Build: copied into dist/xr-profiles/. Dev server:
// served from node_modules under the same path. Only the JSON of every profile plus the models of the
// devices we target are copied (~2 MB, not the package's 98 MB).
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { extname, join, normalize, resolve, sep } from 'node:path';
import type { Plugin } from 'vite';

export { PROFILES_URL_DIR } from './profilesConstants.ts';
import { PROFILES_URL_DIR } from './profilesConstants.ts';
/** Profiles whose 3D models ship: generic hands, Quest 3 (touch plus) and Quest 2 (touch v3) controllers. */
const MODEL_PROFILES = new Set(['generic-hand', 'meta-quest-touch-plus', 'oculus-touch-v3']);

function profilesDir(root: string): string {
  return resolve(root, 'node_modules/@webxr-input-profiles/assets/dist/profiles');
}

/** Relative paths (posix) of the files to ship. */
export function listProfileFiles(dir: string): string[] {
  const out: string[] = [];
  if (existsSync(join(dir, 'profilesList.json'))) out.push('profilesList.json');
  for (const ent of readdirSync(dir, { withFileTypes: true })) {
    if (!ent.isDirectory()) continue;
    for (const f of readdirSync(join(dir, ent.name))) {
      const ext = extname(f);
      if (ext === '.json' || (ext === '.glb' && MODEL_PROFILES.has(ent.name))) out.push(`${ent.name}/${f}`);
    }
  }
  return out;
}

export function xrProfilesPlugin(): Plugin {
  let root = process.cwd();
  return {
    name: 'origami-xr-profiles',
    configResolved(config) {
      root = config.root;
    },
    configureServer(server) {
      server.middlewares.use((req, res, next) => {
        const url = (req.url ?? '').split('?')[0];
        const prefix = `/${PROFILES_URL_DIR}/`;
        if (!url.startsWith(prefix)) return next();
        const dir = profilesDir(root);
        const file = normalize(join(dir, decodeURIComponent(url.slice(prefix.length))));
        if (!file.startsWith(dir + sep) || !existsSync(file)) return next();
        res.setHeader('Content-Type', file.endsWith('.json') ? 'application/json' : 'model/gltf-binary');
        res.end(readFileSync(file));
      });
    },
    generateBundle() {
      const dir = profilesDir(root);
      if (!existsSync(dir)) {
        this.error(`@webxr-input-profiles/assets is not installed (${dir}); XR controllers need its profiles offline`);
      }
      for (const rel of listProfileFiles(dir)) {
        this.emitFile({ type: 'asset', fileName: `${PROFILES_URL_DIR}/${rel}`, source: readFileSync(join(dir, rel)) });
      }
    },
  };
}
