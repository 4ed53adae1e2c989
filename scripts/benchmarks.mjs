// Writes BENCHMARKS.md from what scripts/benchmarks.sh measured: criterion's
// estimates (target/criterion), the native and browser core timings
// (target/bench/{native,wasm}.json), Table 3's wall time and the machine's
// facts (target/bench/run.json). Every number in the file comes from those
// files; the goals are the issues' (4, 5, 7) and are judged here.
//
//   node scripts/benchmarks.mjs        (run by scripts/benchmarks.sh)

import { existsSync, readdirSync, readFileSync, statSync, writeFileSync } from "node:fs";
import { join, resolve } from "node:path";
import { fileURLToPath } from "node:url";

const REPO = resolve(fileURLToPath(new URL("..", import.meta.url)));
const CRITERION = join(REPO, "target", "criterion");
const BENCH = join(REPO, "target", "bench");

/** Every criterion benchmark's median: full id -> { ns, low, high }. */
function criterionMedians() {
  const out = new Map();
  const walk = (dir) => {
    for (const name of readdirSync(dir)) {
      const path = join(dir, name);
      if (!statSync(path).isDirectory()) continue;
      const estimates = join(path, "new", "estimates.json");
      const meta = join(path, "new", "benchmark.json");
      if (existsSync(estimates) && existsSync(meta)) {
        const m = JSON.parse(readFileSync(estimates, "utf8")).median;
        const id = JSON.parse(readFileSync(meta, "utf8")).full_id;
        out.set(id, {
          ns: m.point_estimate,
          low: m.confidence_interval.lower_bound,
          high: m.confidence_interval.upper_bound,
        });
      }
      walk(path);
    }
  };
  if (existsSync(CRITERION)) walk(CRITERION);
  return out;
}

const readJson = (name) => {
  const path = join(BENCH, name);
  return existsSync(path) ? JSON.parse(readFileSync(path, "utf8")) : null;
};

/** A time in ns for a person: 3 significant digits and a unit. */
function time(ns) {
  if (ns === undefined || ns === null || !Number.isFinite(ns)) return "n/a";
  const units = [
    [1e9, "s"],
    [1e6, "ms"],
    [1e3, "us"],
    [1, "ns"],
  ];
  const [scale, unit] = units.find(([s]) => ns >= s) ?? [1, "ns"];
  return `${(ns / scale).toPrecision(3)} ${unit}`;
}

const ratio = (a, b) => (a && b ? `${(a / b).toPrecision(3)}x` : "n/a");
const verdict = (ok) => (ok ? "met" : "not met");

const POLICIES = [
  ["convex_sum", "Convex Sum", (d) => 2 * d + 2],
  ["manhattan", "Manhattan", (d) => 3 * d + 1],
  ["axial_sum", "Axial Sum", (d) => 2 * d + 3],
  ["discrete", "Discrete", (d) => 13 ** d],
  ["hoot", "HOOT", (d) => 3 * 11 ** d],
  ["hoo", "HOO", (d) => 3 * 11 ** d],
];

function main() {
  const c = criterionMedians();
  const get = (id) => c.get(id)?.ns;
  const run = readJson("run.json") ?? {};
  const native = readJson("native.json");
  const wasm = readJson("wasm.json");
  const lines = [];
  const p = (s = "") => lines.push(s);
  const table = (header, rows) => {
    p(`| ${header.join(" | ")} |`);
    p(`|${header.map(() => "---").join("|")}|`);
    for (const r of rows) p(`| ${r.join(" | ")} |`);
    p();
  };

  p("# Benchmarks");
  p();
  p("Written by `scripts/benchmarks.sh` (which runs every command below, then");
  p("`node scripts/benchmarks.mjs`); do not edit by hand. Medians from criterion");
  p("0.8 (release, one thread) unless said; the baselines ran in the same run as");
  p("the policies they are held against, so the ratios hold better than the");
  p("absolute times on a shared machine.");
  p();
  p(`Machine: ${run.cpus ?? "?"} CPUs (${run.cpu_model ?? "?"}), ${run.rustc ?? "rustc ?"}; ` +
    `load average ${run.load_before ?? "?"} before and ${run.load_after ?? "?"} after; ${run.date ?? ""}.`);
  p();

  // Policies on a known quadratic.
  p("## One decision on a d_u = 3 concave quadratic");
  p();
  p("`cargo bench --no-default-features --bench policies` (`decision_d3`: a random");
  p("concave quadratic, box [-3, 3]^3; each policy is fixed to the box once, `Policy::plan`,");
  p("as a learner fixes it for its system, and then decides).");
  p();
  const convex3 = get("decision_d3/convex_sum");
  table(
    ["policy", "median", "95% interval", "samples of Q", "vs Convex Sum"],
    POLICIES.map(([key, label, n]) => {
      const e = c.get(`decision_d3/${key}`);
      return [label, time(e?.ns), e ? `${time(e.low)} - ${time(e.high)}` : "n/a", n(3), ratio(e?.ns, convex3)];
    }),
  );
  const dRatio = get("decision_d3/discrete") / convex3;
  const hRatio = get("decision_d3/hoot") / convex3;
  p(`Goals (issue 3): Discrete / Convex Sum >= 100x: ${ratio(get("decision_d3/discrete"), convex3)}, ${verdict(dRatio >= 100)};`);
  p(`HOOT / Convex Sum >= 20x: ${ratio(get("decision_d3/hoot"), convex3)}, ${verdict(hRatio >= 20)}.`);
  p();
  const grid = get("fig3_grid/201x181_three_policies");
  p(`The Fig. 3 grid (201 x 181 cells, the exact optimum and three policies per elliptic cell): ${time(grid)}; goal <= 5 ms: ${verdict(grid <= 5e6)}.`);
  p();

  p("### The axial policies against d_u");
  p();
  p("`axial_decision_by_d_u`: per decision, and per sample and input dimension (each");
  p("sample of this black-box Q reads a d_u-vector, so flat means linear in the samples).");
  p();
  const dims = [1, 8, 64, 512];
  table(
    ["d_u", ...POLICIES.slice(0, 3).map(([, l]) => l), "Convex Sum ns / (sample x d_u)"],
    dims.map((d) => {
      const cells = POLICIES.slice(0, 3).map(([k]) => time(get(`axial_decision_by_d_u/${k}/${d}`)));
      const cs = get(`axial_decision_by_d_u/convex_sum/${d}`);
      return [d, ...cells, cs ? (cs / ((2 * d + 2) * d)).toFixed(2) : "n/a"];
    }),
  );

  // Cargo.
  p("## Cargo delivery");
  p();
  p("`cargo bench --no-default-features --bench cargo`.");
  p();
  // experiment::timing::MODEL_STEP_BATCH samples per iteration, back to back.
  const batch = 16;
  const stepBatch = get(`cargo_model_step/step_and_value_x${batch}`);
  const step = stepBatch === undefined ? undefined : stepBatch / batch;
  const gridPoints = 13;
  const gridBatch = get(`cargo_model_grid/discrete_${gridPoints}^3`);
  const gridSample = gridBatch === undefined ? undefined : gridBatch / gridPoints ** 3;
  // Discrete's and HOOT's samples are grids from one state, which the model answers at once.
  const sampleCost = (key) => (key === "discrete" || key === "hoot" ? gridSample : step);
  p(`One sample of Q (a model step from a prepared state and theta^T F of the next state), ${batch} back to back`);
  p(`as a decision takes them: ${time(step)} a sample. Discrete and HOOT ask for a whole grid of inputs from one`);
  p("state, which the cargo model answers at once, computing what depends on one input axis alone once per axis value");
  p("(`ControlAffine::diagonal_value_on_grid`, the same values bit for bit, a proptest checks): " +
    `${time(gridSample)} a sample over Discrete's ${gridPoints}^3 grid.`);
  p("A decision below prepares a new state and decides at a fixed theta (`task::Decider`, made once, as the");
  p("learner and the planner make it). Its physical limit is its samples times the time a sample; the rest is");
  p("the policy's own work.");
  p();
  const convexCargo = get("cargo_decision/convex_sum");
  table(
    ["policy", "median", "samples", "limit (samples x a sample)", "median / limit", "vs Convex Sum"],
    POLICIES.slice(0, 5).map(([key, label, n]) => {
      const ns = get(`cargo_decision/${key}`);
      const limit = n(3) * sampleCost(key);
      return [label, time(ns), n(3), time(limit), ratio(ns, limit), ratio(ns, convexCargo)];
    }),
  );
  p(`Goal (issue 4): Convex Sum <= 0.5 us: ${verdict(convexCargo <= 500)}. The paper's planning-time ratios are`);
  p("5.8x (Discrete) and 3.4x (HOOT) against Convex Sum: its Matlab timings carry a large fixed");
  p("cost per decision, ours are the model samples.");
  p();
  const learnRun = get("cargo_learning_run/convex_sum_resampled_300");
  // Line 9's transition is the decision's last sample, Q at its choice: 8 samples a state.
  const learnLimit = 300 * 1000 * 8 * step;
  table(
    ["learning run (Convex Sum, n_s = 1000)", "median", "limit (samples x step)", "median / limit"],
    [
      ["300 iterations, a fresh state set each (default)", time(learnRun), time(learnLimit), ratio(learnRun, learnLimit)],
      ["one fixed state set (to the eps rule)", time(get("cargo_learning_run/convex_sum_fixed_set")), "", ""],
    ],
  );
  p(`Goal (issue 4): a learning run <= 100 ms on one core: ${verdict(learnRun <= 100e6)}.`);
  p();
  table(
    ["one Table 3 trial (learn + plan from 3 m)", "median"],
    [
      ...POLICIES.slice(0, 3).map(([k, l]) => [l, time(get(`cargo_table3_trial/${k}`))]),
      ["the three, learned together on shared state sets (as `cafvi table3` runs them)",
        time(get("cargo_table3_trial/axial_together"))],
    ],
  );
  // Table 3 is learning, mostly: 100 trials x 300 iterations x n_s = 1000 states x a decision's
  // samples (line 9's transition among them), spread over the cores.
  const table3LimitS = (keys) => keys.reduce((sum, k) => {
    const samples = POLICIES.find(([key]) => key === k)[2](3);
    return sum + 100 * 300 * 1000 * samples * (sampleCost(k) ?? NaN);
  }, 0) / 1e9 / (run.cpus || 1);
  const axialLimitS = table3LimitS(["manhattan", "axial_sum", "convex_sum"]);
  const baselinesLimitS = table3LimitS(["discrete", "hoot"]);
  p(`The physical limit of Table 3 (100 trials, learning only: samples x one sample, over ${run.cpus ?? "?"} cores):`);
  p(`${axialLimitS.toFixed(1)} s for the three axial policies, ${(baselinesLimitS / 60).toFixed(1)} min for Discrete and HOOT` +
    `${baselinesLimitS > 300 ? " (over the 5 min goal: no implementation of these policies can meet it here)" : ""}.`);
  p();
  if (run.table3_all_s !== undefined) {
    p(`Table 3 with all five policies, Discrete and HOOT among them, 100 trials (\`${run.table3_all_command}\`): ` +
      `${run.table3_all_s.toFixed(0)} s wall (${(run.table3_all_s / 60).toFixed(1)} min) on ${run.cpus} cores; goal <= 5 min: ${verdict(run.table3_all_s <= 300)}.`);
  }
  p();
  if (run.table3_axial_s !== undefined) {
    p(`Table 3 for the three axial policies, 100 trials (\`${run.table3_axial_command}\`): ` +
      `${run.table3_axial_s.toFixed(1)} s wall on ${run.cpus} cores` +
      `${run.table3_axial_runs_s ? `, the median of ${run.table3_axial_runs_s.length} runs (${run.table3_axial_runs_s.map((t) => t.toFixed(1)).join(", ")} s)` : ""}` +
      `; goal <= 10 s: ${verdict(run.table3_axial_s <= 10)}.`);
    p();
  }
  // Rendezvous.
  const rdv = [...c.keys()].filter((k) => k.startsWith("rendezvous_decision/"));
  if (rdv.length > 0) {
    p("## Rendezvous: one decision against d_u = 3 N + 2 M");
    p();
    p("`cargo bench --no-default-features --bench rendezvous` (from the start state; Discrete and");
    p("HOOT only where their grids stay within a million samples).");
    p();
    const sizes = [...new Set(rdv.map((k) => Number(k.split("/")[2])))].sort((a, b) => a - b);
    const present = POLICIES.filter(([k]) => rdv.some((id) => id.startsWith(`rendezvous_decision/${k}/`)));
    table(
      ["d_u", ...present.map(([, l]) => l), "Convex Sum ns / sample"],
      sizes.map((d) => {
        const cs = get(`rendezvous_decision/convex_sum/${d}`);
        return [d, ...present.map(([k]) => time(get(`rendezvous_decision/${k}/${d}`))), cs ? (cs / (2 * d + 2)).toFixed(1) : "n/a"];
      }),
    );
    p("Each sample steps every vehicle and robot (10 N + 6 M states), so the cost of one sample");
    p("grows with the family's size as well as the number of samples.");
    p();
  }

  // wasm against native.
  if (native && wasm) {
    p("## The browser against native");
    p();
    p("The same cases (`experiment::timing`: 11 batches of >= 20 ms each) natively");
    p("(`cargo bench --no-default-features --bench wasm_native`) and in headless Chromium");
    p("on the release web build (`node tests/browser/bench.mjs dist`, the page `#bench`),");
    p("one after the other on this machine. The two runs are minutes apart and this machine's");
    p("speed drifts between them, so the goal is judged on the fastest batch of each (other work");
    p("only ever slows a batch); the medians' ratio is beside it. Goal (issue 7): wasm / native <= 1.5x.");
    p();
    const byName = new Map(native.timings.map((t) => [t.name, t]));
    table(
      ["case", "native fastest", "wasm fastest", "wasm / native", "goal", "medians' ratio"],
      wasm.timings.map((t) => {
        const n = byName.get(t.name);
        const nf = n?.fastest_ns;
        return [
          t.name, time(nf), time(t.fastest_ns), ratio(t.fastest_ns, nf),
          nf ? verdict(t.fastest_ns / nf <= 1.5) : "n/a", ratio(t.median_ns, n?.median_ns),
        ];
      }),
    );
    // The learning run less the same run on one state set: its 299 other draws of line 5.
    const fastest = (timings, name) => timings.find((t) => t.name === name)?.fastest_ns;
    const draws = (timings) =>
      fastest(timings, "cargo_learning_run/convex_sum") - fastest(timings, "cargo_learning_run/convex_sum_one_set");
    const [drawsNative, drawsWasm] = [draws(native.timings), draws(wasm.timings)];
    if (drawsNative > 0 && drawsWasm > 0) {
      p();
      p("`cargo_learning_run/convex_sum_one_set` is the same 300 iterations on one state set, so the");
      p(`difference is the other 299 draws of Algorithm 1's line 5 (random numbers, sin/cos, features): ${time(drawsNative)}`);
      p(`natively, ${time(drawsWasm)} in wasm (${ratio(drawsWasm, drawsNative)}), against ${ratio(fastest(wasm.timings, "cargo_learning_run/convex_sum_one_set"), fastest(native.timings, "cargo_learning_run/convex_sum_one_set"))} for the rest of the run.`);
    }
  }

  if (run.frame_logic) {
    p("## The frame budget");
    p();
    p(`The lab's own work per frame in headless Chromium (\`node tests/browser/run.mjs dist\`, ${run.frame_logic.what}):`);
    const { frames, over_goal: over, goal_ms: goal } = run.frame_logic;
    p(`${run.frame_logic.line}.`);
    p(`Goal (issue 7): p99 <= ${goal} ms, that is at most 1 % of the frames over it: ${over} of ${frames} (${((100 * over) / frames).toFixed(1)} %), ${verdict(over <= 0.01 * frames)}.`);
    p();
    p("V8 runs wasm first in its baseline tier (Liftoff) and optimises (tiers up) each function once it is");
    p("hot, in the background, while the page runs. The same test with all of the lab's wasm compiled");
    p("optimised at start-up, so that nothing tiers up while the lab runs:");
    p('`CAFVI_JS_FLAGS="--no-wasm-dynamic-tiering --no-wasm-lazy-compilation" node tests/browser/run.mjs dist`.');
    if (run.frame_logic_optimised) {
      const o = run.frame_logic_optimised;
      p(`So run by this script, beside the run above: ${o.line}.`);
    }
    p();
  }

  writeFileSync(join(REPO, "BENCHMARKS.md"), lines.join("\n"));
  console.log(`benchmarks: wrote BENCHMARKS.md (${c.size} criterion medians)`);
}

main();
