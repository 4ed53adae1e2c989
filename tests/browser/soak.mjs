// The soak test (issue 7), run on demand: live learning and animation in
// headless Chromium for CAFVI_SOAK_MINUTES (default 30), sampling the JS heap
// once a minute. Fails on any console error or page error, or when the heap
// grew by 10 % or more from the first sample (after a minute of warm-up) to
// the last. The wasm memory (which only grows) is reported beside it.
//
//   node tests/browser/soak.mjs [DIST_DIR]      (default: dist)
//
// The Learner panel runs Algorithm 1 with an iteration cap no run reaches
// (Space starts it); every third minute the Cargo delivery panel is shown and
// its playback restarted (R, Space) for a minute. Samples go to
// target/browser/soak.json.

import { mkdirSync, rmSync, writeFileSync } from "node:fs";
import { join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { BLANK, launch, serve } from "./harness.mjs";

const REPO = resolve(fileURLToPath(new URL("../..", import.meta.url)));
const DIST = resolve(process.argv[2] ?? join(REPO, "dist"));
const OUT = join(REPO, "target", "browser");
const MINUTES = Number(process.env.CAFVI_SOAK_MINUTES ?? 30);
const GROWTH_LIMIT = 0.1;

function fail(message) {
  console.error(`soak: ${message}`);
  process.exit(1);
}

async function main() {
  if (!(MINUTES >= 2)) fail(`CAFVI_SOAK_MINUTES must be at least 2, got ${process.env.CAFVI_SOAK_MINUTES}`);
  mkdirSync(OUT, { recursive: true });
  const server = await serve(DIST);
  const base = `http://127.0.0.1:${server.address().port}/`;
  const { context, profile } = await launch({ width: 1280, height: 800 });
  const errors = [];
  const samples = [];
  try {
    const page = context.pages()[0] ?? (await context.newPage());
    page.on("console", (m) => m.type() === "error" && errors.push(m.text()));
    page.on("pageerror", (e) => errors.push(`page error: ${e.message}`));
    // trunk's loader announces the wasm instance; keep it to read its memory.
    await page.addInitScript(() =>
      addEventListener("TrunkApplicationStarted", (e) => (window.__cafviWasm = e.detail.wasm)),
    );
    const wasmBytes = () => page.evaluate(() => window.__cafviWasm?.memory?.buffer?.byteLength ?? null);
    const cdp = await context.newCDPSession(page);
    await cdp.send("Performance.enable");
    const heapBytes = async () => {
      await cdp.send("HeapProfiler.collectGarbage");
      const { metrics } = await cdp.send("Performance.getMetrics");
      return metrics.find((m) => m.name === "JSHeapUsedSize").value;
    };
    await page.goto(`${base}${BLANK.slice(1)}`);
    await page.evaluate((state) => localStorage.setItem("cafvi-lab", state), JSON.stringify({
      version: 1,
      panel: "learner",
      panels: { learner: { learn: { max_iterations: 1000000 } } },
    }));
    await page.goto(`${base}#learner`);
    await page.waitForTimeout(5000);
    await page.keyboard.press("Space");
    for (let minute = 1; minute <= MINUTES; minute++) {
      const cargo = minute % 3 === 0;
      if (cargo) {
        await page.evaluate(() => (location.hash = "#cargo"));
        await page.waitForTimeout(1000);
        await page.keyboard.press("r");
        await page.keyboard.press("Space");
      }
      await page.waitForTimeout(cargo ? 59_000 : 60_000);
      if (cargo) await page.evaluate(() => (location.hash = "#learner"));
      const bytes = await heapBytes();
      const wasm = await wasmBytes();
      samples.push({ minute, js_heap_bytes: bytes, wasm_memory_bytes: wasm });
      console.log(`soak: minute ${minute}: JS heap ${(bytes / 1e6).toFixed(2)} MB, wasm memory ${wasm === null ? "n/a" : (wasm / 1e6).toFixed(1) + " MB"}`);
      if (errors.length > 0) break;
    }
    await page.screenshot({ path: join(OUT, "soak-end.png") });
  } finally {
    writeFileSync(join(OUT, "soak.json"), JSON.stringify({ minutes: MINUTES, samples, errors }, null, 1));
    await context.close();
    server.close();
    rmSync(profile, { recursive: true, force: true });
  }
  if (errors.length > 0) fail(`console errors:\n  ${errors.join("\n  ")}`);
  const first = samples[0].js_heap_bytes;
  const last = samples[samples.length - 1].js_heap_bytes;
  const growth = (last - first) / first;
  const line = `JS heap ${(first / 1e6).toFixed(2)} MB after minute 1, ${(last / 1e6).toFixed(2)} MB after minute ${MINUTES}: ${(100 * growth).toFixed(1)} % growth`;
  if (growth >= GROWTH_LIMIT) fail(`${line}, over ${100 * GROWTH_LIMIT} %`);
  console.log(`soak: ${line}; no console error`);
}

main().catch((e) => fail(e.stack ?? String(e)));
