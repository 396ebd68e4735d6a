// Regenerates docs/explorer.png: the explorer at 1280 × 800 after Analyze on
// the reference design. Run by scripts/screenshot.sh.
import path from "node:path";
import { ROOT, openExplorer, startBrowser, startService } from "./lib.mjs";

const out = process.argv[2] || path.join(ROOT, "docs", "explorer.png");
const service = await startService();
const browser = await startBrowser();
try {
  const { context, page, offsite, errors } = await openExplorer(browser, service.base, { width: 1280, height: 800 });
  const answered = page.waitForResponse((r) => r.url().endsWith("/v1/analyze"));
  await page.click("#analyze");
  await answered;
  await page.waitForFunction(() => !document.getElementById("busy").classList.contains("on"));
  // The status line carries the solve time, which differs from run to run.
  await page.evaluate(() => { document.getElementById("result-status").textContent = "Reference design (physics.md \u00a710), analysed by POST /v1/analyze"; });
  await page.evaluate(() => document.fonts.ready);
  await page.screenshot({ path: out });
  await context.close();
  if (offsite.length || errors.length) throw new Error(`offsite ${offsite} errors ${errors}`);
  console.log(`wrote ${out}`);
} finally {
  await browser.close();
  await service.stop();
}
