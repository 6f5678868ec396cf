import { existsSync } from 'node:fs';
import { resolve } from 'node:path';
import { defineConfig } from 'vite';
import react from '@vitejs/plugin-react';
import { xrProfilesPlugin } from './app/xr/profilesPlugin';

// Pages: the app (index.html) and a bare solver lab (bench.html) that the benchmark and GPU tests drive.
const pages = ['index.html', 'bench.html'].filter((p) => existsSync(resolve(__dirname, p)));

export default defineConfig({
  plugins: [react(), xrProfilesPlugin()],
  base: './',
  build: {
    outDir: 'dist',
    sourcemap: true,
    chunkSizeWarningLimit: 4000,
    rollupOptions: { input: Object.fromEntries(pages.map((p) => [p.replace('.html', ''), resolve(__dirname, p)])) },
  },
  optimizeDeps: { include: ['react', 'react-dom', 'three', '@react-three/fiber'] },
});
