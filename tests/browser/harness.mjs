// What the browser scripts share: a static server for the web build and
// Debian's Chromium driven through playwright-core.
//
// Environment: CHROMIUM (default /usr/bin/chromium); CAFVI_WEBGPU=1 tries the
// WebGPU path on SwiftShader instead of the default WebGL2 fallback.

import { createServer } from "node:http";
import { mkdtempSync, readFileSync } from "node:fs";
import { tmpdir } from "node:os";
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
