// The design explorer in a real browser (Debian's headless Chromium) against
// the release binary: it loads offline, its analysis shows what the API
// answers, errors land beside their fields, sweeps stream, and a 503 is
// retried. Run by scripts/browser-test.sh.
import { after, before, test } from "node:test";
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import { displayed, openExplorer, startBrowser, startService } from "./lib.mjs";

let service;
let browser;

before(async () => {
  service = await startService();
  browser = await startBrowser();
});

after(async () => {
  await browser?.close();
  await service?.stop();
});

async function post(path, body) {
  const res = await fetch(service.base + path, {
    method: "POST",
    headers: { "content-type": "application/json" },
    body: JSON.stringify(body),
  });
  return { status: res.status, body: await res.json() };
}

async function reference() {
  return (await fetch(service.base + "/v1/examples/reference")).json();
}

/** Errors other than the browser's own note of an HTTP status the test asked for. */
function unexpected(errors, statuses = []) {
  return errors.filter((e) => !statuses.some((s) => e.includes(`status of ${s}`)));
}

/** Clicks Analyze and waits until the page has drawn the answer. */
async function analyze(page) {
  const answered = page.waitForResponse((r) => r.url().endsWith("/v1/analyze"));
  await page.click("#analyze");
  await answered;
  await page.waitForFunction(() => !document.getElementById("busy").classList.contains("on"));
}

function assertShown(text, expected, what) {
  const d = displayed(text);
  assert.ok(
    Math.abs(d.value - expected) <= d.halfUlp * (1 + 1e-9),
    `${what}: the page shows ${text}, the API answers ${expected}`,
  );
}

test("the page loads with the network blocked and analyses the reference at once", async () => {
  const { context, page, offsite, errors } = await openExplorer(browser, service.base);
  try {
    const force = await page.textContent("#out-guidance-force .num");
    assert.match(force, /\d/);
    assert.equal(await page.locator("#tbl-solver").getByText("yes").count(), 1);
    assert.equal(await page.locator("#chart-tether-cross svg").count(), 1);
    assert.equal(await page.locator("#chart-attitude svg").count(), 1);
    const spanShown = await page.locator("#chart-span svg").count();
    const spanNote = await page.locator("#span-note").isVisible();
    assert.ok(spanShown === 2 || spanNote, "the span loading is drawn, or a note says why not");
    assert.deepEqual(offsite, [], "no request left the service");
    assert.deepEqual(errors, [], "no console errors");
  } finally {
    await context.close();
  }
});

test("Analyze on the reference shows the guidance and drift of POST /v1/analyze to the displayed digits", async () => {
  const { context, page, errors } = await openExplorer(browser, service.base);
  try {
    await analyze(page);
    const { status, body: r } = await post("/v1/analyze", await reference());
    assert.equal(status, 200);
    assertShown(await page.textContent("#out-guidance-force .num"), r.guidance.cross_wind_force_n, "guidance");
    assert.equal(await page.textContent("#out-side"), r.guidance.side);
    assertShown(await page.textContent("#out-drift-cross .num"), r.drift.cross_wind_mps, "cross-wind drift");
    assertShown(await page.textContent("#out-drift-along .num"), r.drift.along_wind_mps, "along-wind drift");
    assertShown(await page.textContent("#out-ground-east .num"), r.drift.ground_velocity_east_mps, "ground velocity east");
    assertShown(await page.textContent("#out-ground-north .num"), r.drift.ground_velocity_north_mps, "ground velocity north");
    assertShown(await page.textContent("#out-alpha .num"), r.trim.alpha_deg, "angle of attack");
    assertShown(await page.textContent("#out-margin .num"), r.stability.static_margin, "static margin");
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test("an invalid field shows the service's message beside that field", async () => {
  const { context, page, errors } = await openExplorer(browser, service.base);
  try {
    const bad = await reference();
    bad.sail.mass_kg = -5;
    const { status, body: problem } = await post("/v1/analyze", bad);
    assert.equal(status, 422);
    const expected = problem.errors.find((e) => e.pointer === "/sail/mass_kg");
    assert.ok(expected, "the API names /sail/mass_kg");

    const input = page.locator('input[data-pointer="/sail/mass_kg"]');
    await input.fill("-5");
    await analyze(page);
    const message = page.locator('[data-field="/sail/mass_kg"] .field-error');
    await message.waitFor();
    assert.equal(await message.textContent(), expected.message);
    assert.equal(await input.getAttribute("aria-invalid"), "true");
    const id = await message.getAttribute("id");
    assert.ok((await input.getAttribute("aria-describedby")).split(" ").includes(id), "the input is described by its error");
    // Beside the field: just below the input, not elsewhere on the page.
    const a = await input.boundingBox();
    const b = await message.boundingBox();
    assert.ok(b.y >= a.y + a.height - 1 && b.y - (a.y + a.height) < 40 && Math.abs(b.x - a.x) < 60);
    // Fixing the field clears its message.
    await input.fill("50");
    assert.equal(await message.count(), 0);
    assert.deepEqual(unexpected(errors, [422]), []);
  } finally {
    await context.close();
  }
});

test("a 4-point sweep draws 4 points as they stream in and downloads them as CSV", async () => {
  const { context, page, errors } = await openExplorer(browser, service.base);
  try {
    await page.click("#tab-sweep");
    await page.selectOption("#sw-field-0", "/control/value");
    await page.fill("#sw-from-0", "0.4");
    await page.fill("#sw-to-0", "1");
    await page.fill("#sw-count-0", "4");
    const ndjson = page.waitForRequest((r) => r.url().endsWith("/v1/sweep"));
    await page.click("#sw-run");
    const request = await ndjson;
    assert.equal(request.headers()["accept"], "application/x-ndjson");
    const sent = request.postDataJSON();
    assert.equal(sent.output, "summary");
    assert.deepEqual(sent.grid, [{ pointer: "/control/value", values: [0.4, 0.6, 0.8, 1] }]);
    await page.waitForFunction(() => /^Done/.test(document.getElementById("sw-status").textContent), null, { timeout: 60_000 });
    assert.equal(await page.locator("#sweep-chart circle.pt").count(), 4);
    assert.equal(await page.locator("#sweep-chart circle.pt.failed").count(), 0);
    assert.equal(await page.getAttribute("#sw-progress", "value"), "4");

    const download = page.waitForEvent("download");
    await page.click("#sw-csv");
    const csv = fs.readFileSync(await (await download).path(), "utf8").trim().split("\n");
    assert.equal(csv.length, 5, "a header and 4 rows");
    const header = csv[0].split(",");
    const drift = header.indexOf("cross_wind_drift_mps");
    assert.ok(drift > 0);

    // The same sweep straight from the API gives the same numbers.
    const direct = await (await fetch(service.base + "/v1/sweep", {
      method: "POST",
      headers: { "content-type": "application/json" },
      body: JSON.stringify(sent),
    })).json();
    direct.results.forEach((r, i) => {
      assert.equal(Number(csv[i + 1].split(",")[drift]), r.summary.cross_wind_drift_mps);
    });
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test("cancelling a sweep stops it with the points received so far", async () => {
  const { context, page, errors } = await openExplorer(browser, service.base);
  try {
    await page.click("#tab-sweep");
    // A new lattice at every point, so the sweep lasts long enough to cancel.
    await page.selectOption("#sw-field-0", "/sail/geometry/parametric/wing/spanwise_panels");
    await page.fill("#sw-from-0", "60");
    await page.fill("#sw-to-0", "139");
    await page.fill("#sw-count-0", "80");
    await page.click("#sw-run");
    await page.waitForFunction(() => document.getElementById("sw-progress").value >= 1, null, { timeout: 60_000 });
    await page.click("#sw-cancel");
    await page.waitForFunction(() => /^Cancelled/.test(document.getElementById("sw-status").textContent));
    const got = await page.evaluate(() => document.getElementById("sw-progress").value);
    assert.ok(got >= 1 && got < 80, `cancelled after ${got} points`);
    assert.equal(await page.locator("#sweep-chart circle.pt").count(), got, "the points received are drawn");
    assert.equal(await page.isEnabled("#sw-run"), true);
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test("no equilibrium is explained in words, from a request edited as JSON", async () => {
  const { context, page, errors } = await openExplorer(browser, service.base);
  try {
    const r = await reference();
    r.wind.profile = [{ altitude_m: 0, east_mps: 10, north_mps: 0 }, { altitude_m: 40000, east_mps: 10, north_mps: 0 }];
    await page.click("#tab-json");
    await page.fill("#json-text", JSON.stringify(r, null, 2));
    await analyze(page);
    const box = page.locator("#problem");
    await box.waitFor();
    assert.match(await box.textContent(), /No equilibrium/);
    assert.match(await box.textContent(), /no relative wind/);
    // Back on the form, the wind table shows the edited rows.
    await page.click("#tab-form");
    assert.equal(await page.inputValue('input[data-pointer="/wind/profile/1/altitude_m"]'), "40000");
    assert.deepEqual(unexpected(errors, [422]), []);
  } finally {
    await context.close();
  }
});

test("an AVL file pasted in the JSON tab becomes the sail's geometry and is analysed", async () => {
  const { context, page, errors } = await openExplorer(browser, service.base);
  try {
    const avl = fs.readFileSync(new URL("../../crates/sailtrim-physics/tests/data/avl/sail_reference.avl", import.meta.url), "utf8");
    await page.click("#tab-json");
    await page.click("details.avl summary");
    await page.fill("#avl-text", avl);
    await page.click("#avl-apply");
    const sent = page.waitForRequest((r) => r.url().endsWith("/v1/analyze"));
    await analyze(page);
    const request = (await sent).postDataJSON();
    assert.deepEqual(request.sail.geometry, { avl });
    assert.equal(await page.isVisible("#problem"), false, await page.textContent("#problem"));
    const { body: r } = await post("/v1/analyze", request);
    assertShown(await page.textContent("#out-guidance-force .num"), r.guidance.cross_wind_force_n, "guidance");
    // The form says where the geometry is now edited.
    await page.click("#tab-form");
    assert.match(await page.textContent("#form"), /given as an AVL file/);
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test("a 503 is retried after its Retry-After", async () => {
  const { context, page, errors } = await openExplorer(browser, service.base);
  try {
    const times = [];
    let refused = false;
    await page.route("**/v1/analyze", (route) => {
      times.push(Date.now());
      if (refused) return route.continue();
      refused = true;
      return route.fulfill({
        status: 503,
        headers: { "content-type": "application/problem+json", "retry-after": "1" },
        body: JSON.stringify({ type: "/problems/overloaded", title: "Overloaded", status: 503, detail: "busy" }),
      });
    });
    await page.click("#analyze");
    await page.waitForFunction(() => /retrying/.test(document.getElementById("busy").textContent));
    await page.waitForFunction(() => !document.getElementById("busy").classList.contains("on"), null, { timeout: 30_000 });
    assert.equal(times.length, 2);
    assert.ok(times[1] - times[0] >= 900, `retried after ${times[1] - times[0]} ms`);
    assert.equal(await page.isVisible("#problem"), false);
    assert.deepEqual(unexpected(errors, [503]), []);
  } finally {
    await context.close();
  }
});

test("copy as curl gives a command that answers like the page", async () => {
  const { context, page, errors } = await openExplorer(browser, service.base);
  try {
    await context.grantPermissions(["clipboard-read", "clipboard-write"], { origin: service.base });
    await page.click("#copy-curl");
    await page.waitForSelector("#toast:not([hidden])");
    const command = await page.evaluate(() => navigator.clipboard.readText());
    assert.match(command, /^curl -s -X POST '.*\/v1\/analyze'/);
    const out = JSON.parse(execFileSync("bash", ["-c", command], { encoding: "utf8" }));
    assertShown(await page.textContent("#out-guidance-force .num"), out.guidance.cross_wind_force_n, "guidance from curl");
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test("a narrow window stacks the editor over the results with nothing cut off sideways", async () => {
  const { context, page, errors } = await openExplorer(browser, service.base, { width: 390, height: 844 });
  try {
    const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
    assert.ok(overflow <= 0, `the page is ${overflow} px wider than the window`);
    const editor = await page.locator(".editor").boundingBox();
    const results = await page.locator(".results").boundingBox();
    assert.ok(results.y >= editor.y + editor.height - 1, "results below the editor");
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});
