// Shared by the browser test and the screenshot script: start the release
// binary on an ephemeral port, start Debian's Chromium through playwright-core,
// and open the explorer with every request that does not go to the service
// refused (and recorded), so the page is shown to work offline.
import { spawn } from "node:child_process";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";

export const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../..");

/** The binary under test: $SAILTRIM_BIN, else the release build of this checkout. */
export function binaryPath() {
  if (process.env.SAILTRIM_BIN) return process.env.SAILTRIM_BIN;
  const target = process.env.CARGO_TARGET_DIR || path.join(ROOT, "target");
  return path.join(target, "release", "sailtrim");
}

/** Starts `sailtrim serve` on 127.0.0.1:0 and reads the bound address from its log. */
export async function startService() {
  const bin = binaryPath();
  if (!fs.existsSync(bin)) throw new Error(`no binary at ${bin}: run cargo build --release first`);
  const child = spawn(bin, ["serve", "--bind", "127.0.0.1:0", "--workers", "2", "--queue", "4"], {
    stdio: ["ignore", "pipe", "pipe"],
    env: { ...process.env, RUST_LOG: "warn,sailtrim=info" },
  });
  let log = "";
  const base = await new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`the service did not start in 30 s:\n${log}`)), 30_000);
    const onData = (chunk) => {
      log += chunk;
      const m = /"addr":"(127\.0\.0\.1:\d+)"/.exec(log);
      if (m) { clearTimeout(timer); resolve(`http://${m[1]}`); }
    };
    child.stdout.on("data", onData);
    child.stderr.on("data", onData);
    child.on("exit", (code) => { clearTimeout(timer); reject(new Error(`the service exited (${code}):\n${log}`)); });
  });
  const health = await fetch(`${base}/healthz`);
  if (!health.ok) throw new Error(`/healthz answered ${health.status}`);
  return {
    base,
    async stop() {
      if (child.exitCode !== null) return;
      const exited = new Promise((resolve) => child.once("exit", resolve));
      child.kill("SIGTERM");
      const timer = setTimeout(() => child.kill("SIGKILL"), 10_000);
      await exited;
      clearTimeout(timer);
    },
  };
}

/** Debian's Chromium, headless, with the flags known to work on a closed network. */
export async function startBrowser() {
  const executablePath = process.env.CHROMIUM || "/usr/bin/chromium";
  // playwright-core launches with a fresh temporary profile (user data dir) of its own.
  return chromium.launch({
    executablePath,
    headless: true,
    args: [
      "--no-sandbox",
      "--disable-gpu",
      "--disable-quic",
      "--no-first-run",
      "--disable-background-networking",
      "--disable-component-update",
      "--disable-sync",
      "--disable-dev-shm-usage",
    ],
  });
}

/**
 * A page on the explorer. Requests to anywhere but the service are aborted
 * and listed in `offsite`; console errors and uncaught exceptions in `errors`.
 */
export async function openExplorer(browser, base, { width = 1280, height = 800, scale = 1, colorScheme = "light" } = {}) {
  const context = await browser.newContext({
    viewport: { width, height },
    deviceScaleFactor: scale,
    colorScheme,
    acceptDownloads: true,
    serviceWorkers: "block",
  });
  const offsite = [];
  const errors = [];
  await context.route("**/*", (route) => {
    const url = route.request().url();
    if (url.startsWith(base + "/") || url === base) return route.continue();
    offsite.push(url);
    return route.abort("internetdisconnected");
  });
  const page = await context.newPage();
  page.on("console", (m) => { if (m.type() === "error") errors.push(`console: ${m.text()}`); });
  page.on("pageerror", (e) => errors.push(`page error: ${e.message}`));
  await page.goto(base + "/");
  await page.waitForSelector("body[data-ready='1']", { timeout: 60_000 });
  return { context, page, offsite, errors };
}

/** The number a result shows, as written (true minus, thin-space groups). */
export function displayed(text) {
  const s = text.replace(/\u2212/g, "-").replace(/[\u202f\s]/g, "");
  const v = Number(s);
  if (!Number.isFinite(v)) throw new Error(`not a displayed number: ${JSON.stringify(text)}`);
  // "2.723" is good to ±0.0005; "12350" (four significant digits) to ±5.
  const [whole, fraction] = s.replace(/^-/, "").split(".");
  const place = fraction !== undefined ? -fraction.length : whole.length - whole.replace(/0+$/, "").length;
  return { value: v, halfUlp: 0.5 * Math.pow(10, place) };
}

export function tempDir(prefix) {
  return fs.mkdtempSync(path.join(os.tmpdir(), prefix));
}
