// What the browser scripts share: a static server for the web build and
// Debian's Chromium driven through playwright-core.
//
// Environment: CHROMIUM (default /usr/bin/chromium); CAFVI_WEBGPU=1 tries the
// WebGPU path on SwiftShader instead of the default WebGL2 fallback;
// CAFVI_ISOLATE=0 keeps isolateMainThread from pinning anything;
// CAFVI_JS_FLAGS passes V8 flags (Chromium's --js-flags), e.g.
// "--no-wasm-dynamic-tiering --no-wasm-lazy-compilation" to compile all of
// the lab's wasm in V8's optimising tier at start-up.

import { execFileSync } from "node:child_process";
import { createServer } from "node:http";
import { mkdtempSync, readdirSync, readFileSync } from "node:fs";
import { availableParallelism, tmpdir } from "node:os";
import { extname, join, normalize, sep } from "node:path";
import { chromium } from "playwright-core";

const MIME = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript; charset=utf-8",
  ".wasm": "application/wasm",
  ".css": "text/css; charset=utf-8",
  ".svg": "image/svg+xml",
  ".png": "image/png",
  ".json": "application/json",
};

/** A page of the lab's origin without the lab, to edit its storage while no lab runs. */
export const BLANK = "/__blank";

/** A static file server for `root` on 127.0.0.1, on a port the OS picks. */
export function serve(root) {
  const server = createServer((request, response) => {
    const path = decodeURIComponent(new URL(request.url, "http://x").pathname);
    if (path === BLANK) {
      response.writeHead(200, { "content-type": MIME[".html"] }).end('<!DOCTYPE html><title>blank</title><link rel="icon" href="data:,">');
      return;
    }
    const file = normalize(join(root, path.endsWith("/") ? path + "index.html" : path));
    if (!file.startsWith(root + sep)) {
      response.writeHead(403).end();
      return;
    }
    try {
      const body = readFileSync(file);
      response.writeHead(200, { "content-type": MIME[extname(file)] ?? "application/octet-stream" });
      response.end(body);
    } catch {
      response.writeHead(404).end("not found");
    }
  });
  return new Promise((done) => server.listen(0, "127.0.0.1", () => done(server)));
}

/** Chromium's command line for these scripts. */
export function chromiumArgs() {
  return [
    "--headless",
    "--no-sandbox",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    ...(process.env.CAFVI_WEBGPU === "1"
      ? [
          "--enable-unsafe-webgpu",
          "--enable-features=Vulkan",
          "--use-vulkan=swiftshader",
          "--use-angle=swiftshader",
        ]
      : ["--disable-gpu"]),
    ...(process.env.CAFVI_JS_FLAGS ? [`--js-flags=${process.env.CAFVI_JS_FLAGS}`] : []),
  ];
}

/**
 * A headless Chromium with a fresh profile directory, at device scale
 * factor 1: `{ context, profile }` (remove `profile` when done).
 */
export async function launch(viewport, args = chromiumArgs()) {
  const profile = mkdtempSync(join(tmpdir(), "cafvi-chromium-"));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
    headless: true,
    args,
    viewport,
    deviceScaleFactor: 1,
  });
  return { context, profile };
}

/** The ids of the processes under `root` (itself included), from /proc. */
function processTree(root) {
  const children = new Map();
  for (const name of readdirSync("/proc")) {
    if (!/^[0-9]+$/.test(name)) continue;
    try {
      // The parent is the 2nd field after the command's closing parenthesis.
      const stat = readFileSync(`/proc/${name}/stat`, "utf8");
      const parent = Number(stat.slice(stat.lastIndexOf(")") + 2).split(" ")[1]);
      children.set(parent, [...(children.get(parent) ?? []), Number(name)]);
    } catch {
      // The process ended meanwhile.
    }
  }
  const tree = [];
  const queue = [root];
  while (queue.length > 0) {
    const pid = queue.pop();
    tree.push(pid);
    queue.push(...(children.get(pid) ?? []));
  }
  return tree;
}

/** Whether `pid` is a Chromium renderer. */
function isRenderer(pid) {
  try {
    return readFileSync(`/proc/${pid}/cmdline`, "utf8").includes("--type=renderer");
  } catch {
    return false;
  }
}

/**
 * Gives the page's main thread a CPU of its own, as it has on a machine
 * whose GPU draws: every renderer's main thread on CPU 0, and every other
 * thread of this script's process tree (node, the browser, the GPU process
 * with SwiftShader's software rasteriser, the renderers' other threads) on
 * the other CPUs. Rechecks every second for new threads. Returns what it
 * did (`what`, `isolated`) and `stop()`; on a machine where it cannot (not Linux,
 * one CPU, no `taskset`, or CAFVI_ISOLATE=0) it pins nothing and says so.
 */
export function isolateMainThread() {
  const cpus = availableParallelism();
  const off = (why) => ({ what: `not isolated (${why})`, isolated: false, stop() {} });
  if (process.env.CAFVI_ISOLATE === "0") return off("CAFVI_ISOLATE=0");
  if (process.platform !== "linux" || cpus < 2) return off(`${cpus} CPU(s) on ${process.platform}`);
  const rest = `1-${cpus - 1}`;
  const taskset = (...args) => execFileSync("taskset", args, { stdio: "ignore" });
  try {
    taskset("-a", "-p", "-c", rest, String(process.pid));
  } catch {
    return off("no taskset");
  }
  /** Moves one thread to the other CPUs (one that ended meanwhile is skipped). */
  const toRest = (tid) => {
    try {
      taskset("-p", "-c", rest, tid);
    } catch {
      // The thread ended meanwhile.
    }
  };
  const seen = new Map();
  const pin = () => {
    for (const pid of processTree(process.pid)) {
      let threads;
      try {
        threads = readdirSync(`/proc/${pid}/task`).join(" ");
      } catch {
        continue;
      }
      if (seen.get(pid) === threads) continue;
      try {
        if (isRenderer(pid)) {
          // Thread by thread: `taskset -a` would move the main thread off
          // CPU 0 too, among all the other threads until the next call.
          taskset("-p", "-c", "0", String(pid));
          for (const tid of threads.split(" ")) {
            if (tid !== String(pid)) toRest(tid);
          }
        } else {
          taskset("-a", "-p", "-c", rest, String(pid));
        }
        seen.set(pid, threads);
      } catch {
        // The process ended meanwhile.
      }
    }
  };
  pin();
  const timer = setInterval(pin, 1000);
  return {
    what: `each renderer's main thread alone on CPU 0, all else on CPUs ${rest}`,
    isolated: true,
    /** Stops, and lets every thread run on every CPU again. */
    stop() {
      clearInterval(timer);
      for (const pid of processTree(process.pid)) {
        try {
          taskset("-a", "-p", "-c", `0-${cpus - 1}`, String(pid));
        } catch {
          // The process ended meanwhile.
        }
      }
    },
  };
}
