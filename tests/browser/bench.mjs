// The core timings in the browser against native (issue 7): opens the web
// build with the hash #bench, which runs `experiment::timing` in wasm and
// shows the results as JSON, and holds them against the native run of the
// same cases (target/bench/native.json, written by
// `cargo bench --no-default-features --bench wasm_native`).
//
//   node tests/browser/bench.mjs [DIST_DIR]      (default: dist)
//
// Prints one row per case with the wasm/native ratio and writes
// target/bench/wasm.json and target/bench/wasm_native.json. Exits 1 when a
// run fails; the ratios are reported, not judged (a loaded machine moves them).

import { mkdirSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { launch, serve } from "./harness.mjs";

const REPO = resolve(fileURLToPath(new URL("../..", import.meta.url)));
const DIST = resolve(process.argv[2] ?? join(REPO, "dist"));
const OUT = join(REPO, "target", "bench");
const TIMEOUT_MS = 600_000;

function fail(message) {
  console.error(`bench: ${message}`);
  process.exit(1);
}

async function main() {
  let native;
  try {
    native = JSON.parse(readFileSync(join(OUT, "native.json"), "utf8"));
  } catch (e) {
    fail(`no native timings (${e.message}): run cargo bench --no-default-features --bench wasm_native first`);
  }
  const server = await serve(DIST);
  const { context, profile } = await launch({ width: 800, height: 600 });
  let wasm;
  try {
    const page = context.pages()[0] ?? (await context.newPage());
    const errors = [];
    page.on("pageerror", (error) => errors.push(error.message));
    page.on("console", (m) => m.type() === "error" && errors.push(m.text()));
    await page.goto(`http://127.0.0.1:${server.address().port}/#bench`);
    const pre = await page.waitForSelector("#bench-results", { timeout: TIMEOUT_MS });
    wasm = JSON.parse(await pre.textContent());
    if (errors.length > 0) fail(`errors in the page:\n${errors.join("\n")}`);
  } finally {
    await context.close();
    server.close();
    rmSync(profile, { recursive: true, force: true });
  }
  // The fastest batch of each: the runs are minutes apart, and other work
  // only ever slows a batch.
  const byName = new Map(native.timings.map((t) => [t.name, t.fastest_ns]));
  const rows = wasm.timings.map((t) => ({
    name: t.name,
    wasm_ns: t.fastest_ns,
    native_ns: byName.get(t.name) ?? null,
    ratio: byName.has(t.name) ? t.fastest_ns / byName.get(t.name) : null,
  }));
  mkdirSync(OUT, { recursive: true });
  writeFileSync(join(OUT, "wasm.json"), JSON.stringify(wasm));
  writeFileSync(join(OUT, "wasm_native.json"), JSON.stringify({ rows }, null, 1));
  console.log(`fastest batch of each, ns`);
  console.log(`${"case".padEnd(36)} ${"native ns".padStart(14)} ${"wasm ns".padStart(14)}  wasm/native`);
  for (const r of rows) {
    const ratio = r.ratio === null ? "n/a" : r.ratio.toFixed(2);
    console.log(`${r.name.padEnd(36)} ${(r.native_ns ?? NaN).toFixed(1).padStart(14)} ${r.wasm_ns.toFixed(1).padStart(14)}  ${ratio}`);
  }
}

main().catch((e) => fail(e.stack ?? String(e)));
