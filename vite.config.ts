import { defineConfig } from 'vite';
import react from '@vitejs/plugin-react';

export default defineConfig({
  plugins: [react()],
  base: './',
  build: { outDir: 'dist', sourcemap: true, chunkSizeWarningLimit: 4000 },
  optimizeDeps: { include: ['react', 'react-dom', 'three', '@react-three/fiber'] },
});
