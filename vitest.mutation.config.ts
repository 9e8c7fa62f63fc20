import { defineConfig } from 'vitest/config';

// The unit tests of the core's math, for the mutation run (stryker.config.mjs): the rest of the suite (the class's
// server and its processes, practice's property tests) says little about these files and would make a run of
// minutes one of hours.
export default defineConfig({
  test: {
    include: [
      'tests/unit/{clipMesh,modeling,pipeline,projection,clipping,depth,modeling-viewing-viewport,modelingSteps,conventions,decompose,worked,errata,fit,volume,mat4}.test.ts',
    ],
    environment: 'node',
  },
});
