// Mutation testing of the core's math (npm run test:mutation; tests/README.md): each mutant of these files must make
// a unit test fail. Outside `npm test`: it takes minutes, not seconds.
/** @type {import('@stryker-mutator/api/core').PartialStrykerOptions} */
export default {
  testRunner: 'vitest',
  vitest: { configFile: 'vitest.mutation.config.ts' },
  mutate: [
    'src/core/math/mat4.ts',
    'src/core/pipeline/{modeling,viewing,projection,viewport,division,conventions}.ts',
    'src/core/volume/{depth,clipping,clipMesh,volume}.ts',
  ],
  coverageAnalysis: 'perTest',
  reporters: ['clear-text', 'progress', 'json'],
  jsonReporter: { fileName: 'reports/mutation.json' },
  thresholds: { high: 95, low: 90, break: 95 },
  concurrency: 2,
  tempDirName: '.stryker-tmp',
};
