import { defineConfig } from 'vitest/config';

// Three projects: `unit` runs the pure modules in node; `browser` drives the production build
// (dist/, served by `vite preview`) from node through playwright-core and Debian's Chromium; `experiments` checks the
// float32 emulations of bench/experiments/ (not part of `npm test`: it tests lab code, not the app).
export default defineConfig({
  test: {
    projects: [
      {
        test: {
          name: 'unit',
          environment: 'node',
          include: ['tests/unit/**/*.test.ts'],
          testTimeout: 60_000,
        },
      },
      {
        test: {
          name: 'experiments',
          environment: 'node',
          include: ['bench/experiments/**/*.test.ts'],
          testTimeout: 120_000,
        },
      },
      {
        test: {
          name: 'browser',
          environment: 'node',
          include: ['tests/browser/**/*.test.ts'],
          testTimeout: 180_000,
          hookTimeout: 120_000,
          fileParallelism: false,
        },
      },
    ],
  },
});
