// The TypeScript client (types from openapi-typescript, calls through
// openapi-fetch) against a live sailtrim. Run by .ci/contract, after tsc has
// type-checked it against the types generated from the served contract:
// `node smoke.js BASE_URL EXPECTED.json`, where EXPECTED.json is
// `sailtrim analyze` (JSON) of the same binary. The reference analysis, a
// short sweep, simulate, and a refused request read as an RFC 9457 problem.
import { readFileSync } from "node:fs";
import createClient from "openapi-fetch";
import type { components, paths } from "./api.js";

type Schemas = components["schemas"];

function check(condition: boolean, what: string): asserts condition {
  if (!condition) {
    console.error(`typescript client: ${what}`);
    process.exit(1);
  }
}

const close = (a: number, b: number, rel: number) => Math.abs(a - b) <= rel * Math.abs(b);

async function main(): Promise<void> {
  const [baseUrl, expectedPath] = process.argv.slice(2);
  check(baseUrl !== undefined && expectedPath !== undefined, "usage: smoke.js BASE_URL EXPECTED.json");
  const expected = JSON.parse(readFileSync(expectedPath, "utf-8")) as Schemas["AnalysisResponse"];
  const client = createClient<paths>({ baseUrl });

  // The reference analysis: the same equilibrium as the CLI's.
  const reference = await client.GET("/v1/examples/reference");
  check(reference.data !== undefined, `reference: ${reference.response.status}`);
  const request: Schemas["AnalysisRequest"] = reference.data;
  const analysed = await client.POST("/v1/analyze", { body: request });
  check(analysed.data !== undefined, `analyze: ${JSON.stringify(analysed.error)}`);
  const force = analysed.data.guidance.cross_wind_force_n;
  const want = expected.guidance.cross_wind_force_n;
  check(close(force, want, 1e-12), `cross-wind force ${force} N, the CLI's ${want} N`);
  console.log(`analyze: cross-wind force ${force.toFixed(3)} N, tension ${analysed.data.guidance.tether_tension_n.toFixed(1)} N`);

  // A short sweep: the commanded CL at three values, one summary each.
  const swept = await client.POST("/v1/sweep", {
    body: {
      base: request,
      grid: [{ pointer: "/control/value", values: [0.4, 0.6, 0.8] }],
      output: "summary",
    },
  });
  check(swept.data !== undefined, `sweep: ${JSON.stringify(swept.error)}`);
  // The 200 is JSON (SweepResponse) or NDJSON lines; without `Accept` it is JSON.
  const sweep = swept.data as Schemas["SweepResponse"];
  check(sweep.points === 3 && sweep.succeeded === 3, `sweep: ${sweep.succeeded}/${sweep.points}`);
  const forces = sweep.results.map((r) => r.summary?.cross_wind_force_n ?? NaN);
  check(close(forces[2], want, 1e-9), `the sweep's CL = 0.8 point (${forces[2]} N) is not the reference (${want} N)`);
  console.log(`sweep: cross-wind force at CL 0.4, 0.6, 0.8: ${forces.map((f) => f.toFixed(3)).join(", ")} N`);

  // Simulate: a small push along the first mode, two seconds.
  const simulated = await client.POST("/v1/simulate", {
    params: { query: { format: "json" } },
    body: {
      analysis: request,
      perturbation: { mode: 0, amplitude_deg: 0.1 },
      duration_s: 2.0,
      time_step_s: 0.01,
      output_interval_s: 0.5,
    },
  });
  check(simulated.data !== undefined && typeof simulated.data !== "string", `simulate: ${JSON.stringify(simulated.error)}`);
  const samples = simulated.data.samples;
  check(samples[0].time_s === 0 && close(samples[samples.length - 1].time_s, 2.0, 1e-12), "sample times");
  check(samples.every((s) => Number.isFinite(s.tension_n)), "a non-finite tension");
  console.log(`simulate: ${samples.length} samples, ${simulated.data.steps} steps, states ${simulated.data.state_names.length}`);

  // A refusal read as a problem: a negative tether length.
  const refused = await client.POST("/v1/analyze", {
    body: { ...request, tether: { ...request.tether, length_m: -1 } },
  });
  check(refused.response.status === 422, `status ${refused.response.status}`);
  check(refused.error !== undefined, "no problem body");
  const problem: Schemas["Problem"] = refused.error;
  check(problem.status === 422 && problem.type.endsWith("/invalid-request"), `problem ${JSON.stringify(problem)}`);
  const pointers = (problem.errors ?? []).map((e) => e.pointer);
  check(pointers.includes("/tether/length_m"), `pointers ${pointers}`);
  console.log(`422: ${problem.title}: ${problem.errors?.[0].pointer}: ${problem.errors?.[0].message}`);
}

await main();
