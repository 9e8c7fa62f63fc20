import { defineConfig } from 'vitest/config';

// The unit tests for the mutation run (stryker.config.mjs), less those of the class's server and its processes,
// which have nothing to say about the core's math and start servers of their own.
export default defineConfig({
  test: {
    include: ['tests/unit/**/*.test.ts'],
    exclude: ['tests/unit/classroom*.test.ts', 'tests/unit/classStore.test.ts', 'tests/unit/joinAndShow.test.ts'],
    environment: 'node',
  },
});
