// Times the default flight in the WebAssembly core under Node.
// Prints `name: value unit` lines. Usage: node bench/wasm_bench.mjs [runs]
import { readFile } from 'node:fs/promises';
import { performance } from 'node:perf_hooks';

const generated = new URL('../web/src/generated/', import.meta.url);
// V8 tiers the module up over its first 15 to 25 calls (18 to 33 ms each,
// against 3 once optimised); the first load is timed by bench/web_bench.mjs.
const warmups = 30;
const runs = Number(process.argv[2] ?? 100);

const { default: createAscent } = await import(new URL('ascent.mjs', generated).href);
const ascent = await createAscent({ wasmBinary: await readFile(new URL('ascent.wasm', generated)) });
const scenario = JSON.stringify(ascent.defaultScenario());
const options = { until_s: 10800 };

function flight() {
  const started = performance.now();
  const result = ascent.simulate(scenario, options);
  const elapsed = performance.now() - started;
  if (!result.ok) throw new Error(`the default flight failed: ${result.error.message}`);
  return { elapsed, rows: result.columns.time_s.length, steps: result.summary.integration.steps };
}

for (let i = 0; i < warmups; ++i) flight();
const samples = [];
let last;
for (let i = 0; i < runs; ++i) {
  last = flight();
  samples.push(last.elapsed);
}
samples.sort((a, b) => a - b);
const quantile = (q) => samples[Math.min(samples.length - 1, Math.ceil(q * samples.length) - 1)];

console.log(`simulate_default_flight_ms: ${quantile(0.5).toFixed(2)} ms`);
console.log(`simulate_default_flight_p95_ms: ${quantile(0.95).toFixed(2)} ms`);
console.log(`simulate_default_flight_runs: ${runs} runs`);
console.log(`simulate_default_flight_rows: ${last.rows} rows`);
console.log(`simulate_default_flight_steps: ${last.steps} steps`);

// Issue 3's diagnosis case in WebAssembly: a measured 3-hour flight of 300
// points (every 36 s, 10 m Gaussian noise from a fixed seed) made by the
// default scenario with a Froude-number drag it lacks, fitted with the whole
// catalog (the same case as the native benchmark's diagnose_3h_300_points).
function seededGaussian(seed) {
  let state = seed >>> 0;
  const uniform = () => {
    state = (Math.imul(state, 1664525) + 1013904223) >>> 0;
    return (state + 0.5) / 4294967296;
  };
  return () => Math.sqrt(-2 * Math.log(uniform())) * Math.cos(2 * Math.PI * uniform());
}

const nominal = JSON.parse(scenario);
nominal.integration.stop_time_s = 10800;
const truth = ascent.applyEffect(nominal, { id: 'drag.froude', params: { froude_exponent: 0.3 } });
if (!truth.ok) throw new Error(`applyEffect failed: ${truth.error.message}`);
const times = Array.from({ length: 300 }, (_, i) => 36 * i);
const record = ascent.simulate(truth.scenario, { sample_times_s: times, diagnostics: false });
if (!record.ok) throw new Error(`the hidden-effect flight failed: ${record.error.message}`);
const gaussian = seededGaussian(1985);
const measured = { time_s: times, altitude_m: Array.from(record.columns.altitude_m, (z) => z + 10 * gaussian()) };
const diagnoseRuns = 3;
const diagnoseSamples = [];
let diagnosis;
for (let i = 0; i < diagnoseRuns; ++i) {
  const started = performance.now();
  diagnosis = ascent.diagnose(nominal, measured);
  diagnoseSamples.push(performance.now() - started);
  if (!diagnosis.ok) throw new Error(`diagnose failed: ${diagnosis.error.message}`);
}
diagnoseSamples.sort((a, b) => a - b);
const top = diagnosis.result.effects[0];
console.log(`diagnose_3h_300_points_ms: ${diagnoseSamples[1].toFixed(0)} ms`);
console.log(`diagnose_3h_300_points_simulations: ${diagnosis.result.simulations} simulations`);
console.log(
  `diagnose_3h_300_points_top_effect: ${top.id} (rmse ${top.rmse_before_m.toFixed(1)} m -> ${top.rmse_after_m.toFixed(1)} m)`,
);
