import { existsSync } from 'node:fs';
import { resolve } from 'node:path';
import { defineConfig } from 'vite';
import react from '@vitejs/plugin-react';
import { cspPlugin } from './app/api/csp.ts';
import { xrProfilesPlugin } from './app/xr/profilesPlugin.ts';

// Pages: the app (index.html) and a bare solver lab (bench.html) that the benchmark and GPU tests drive.
const pages = ['index.html', 'bench.html'].filter((p) => existsSync(resolve(__dirname, p)));

export default defineConfig({
  // cspPlugin: the Content-Security-Policy (meta in the built pages, header on preview/dev; app/api/csp.ts).
  plugins: [react(), xrProfilesPlugin(), cspPlugin()],
  base: './',
  build: {
    outDir: 'dist',
    sourcemap: true,
    chunkSizeWarningLimit: 4000,
    rollupOptions: { input: Object.fromEntries(pages.map((p) => [p.replace('.html', ''), resolve(__dirname, p)])) },
  },
  optimizeDeps: { include: ['react', 'react-dom', 'three', '@react-three/fiber'] },
});
