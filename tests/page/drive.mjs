// Drives an exercise page in Chromium as a student would: for each case, opens the page
// afresh from its file:// URL, types the answers into the named inputs, clicks "check",
// and reads back every step's data-verdict and data-mistake. Also records every request
// the page makes, and whether the correction shows after a check.
//
// Input (stdin, JSON): { "page": "/abs/path.html", "cases": [{ "inputs": { "t": "1,735" } }],
//                        "screenshot": "/abs/path.png" (optional, after the first case) }
// Output (stdout, JSON): { "cases": [{ "steps": { "t": { "verdict", "mistake", "text" } } }],
//                          "requests": [urls], "correction": { "before", "after" } }
import { chromium } from "playwright-core";
import { readFileSync } from "node:fs";
import { pathToFileURL } from "node:url";

const input = JSON.parse(readFileSync(0, "utf8"));
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
  args: ["--no-sandbox", "--disable-gpu"],
});
const context = await browser.newContext({ viewport: { width: 1000, height: 900 } });
const page = await context.newPage();
const requests = [];
page.on("request", (r) => requests.push(r.url()));
const errors = [];
page.on("pageerror", (e) => errors.push(String(e)));
page.on("console", (m) => {
  if (m.type() === "error") errors.push(m.text());
});
const url = pathToFileURL(input.page).href;
const out = { cases: [], requests, errors };
for (const [k, c] of input.cases.entries()) {
  await page.goto(url);
  const visible = async (sel) =>
    page.evaluate((s) => {
      const e = document.querySelector(s);
      return e !== null && !e.hidden && e.offsetParent !== null;
    }, sel);
  const before = await visible("#show-correction");
  for (const [name, value] of Object.entries(c.inputs)) {
    await page.fill(`input[name="${name}"]`, value);
  }
  await page.click("#check");
  const steps = await page.evaluate(() => {
    const r = {};
    for (const e of document.querySelectorAll("[data-feedback-for]")) {
      r[e.getAttribute("data-feedback-for")] = {
        verdict: e.getAttribute("data-verdict"),
        mistake: e.getAttribute("data-mistake"),
        text: e.textContent,
      };
    }
    return r;
  });
  const after = await visible("#show-correction");
  let correction = null;
  if (after) {
    await page.click("#show-correction");
    correction = await visible("#correction");
  }
  if (k === 0 && input.screenshot) {
    await page.goto(url);
    for (const [name, value] of Object.entries(c.inputs)) {
      await page.fill(`input[name="${name}"]`, value);
    }
    await page.click("#check");
    await page.screenshot({ path: input.screenshot, fullPage: true });
  }
  out.cases.push({ steps, reveal: { before, after, correction } });
}
await browser.close();
process.stdout.write(JSON.stringify(out));
