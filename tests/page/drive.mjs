// Drives an exercise page in Chromium as a student would: for each case, opens the page
// afresh from its file:// URL, types the answers into the named inputs, clicks "check",
// and reads back every step's data-verdict and data-mistake. Also records every request
// the page makes, and whether the correction shows after a check.
//
// Input (stdin, JSON): { "page": "/abs/path.html", "cases": [{ "inputs": { "t": "1,735" } }],
//                        "screenshot": "/abs/path.png" (optional, after the first case) }
//        a case may give "repeat": N, to click "check" N times on the same page (tries)
// Output (stdout, JSON): { "cases": [{ "steps": { "t": { "verdict", "mistake", "text" } },
//                                     "rounds": [steps of each check], "opened": steps of a
//                                     check once the correction is open, or null }],
//                          "requests": [urls], "correction": { "before", "after" } }
// Many pages at once, in one browser: { "pages": [input, …] } → { "pages": [output, …] }.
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
// One page's cases, its requests and errors counted from an empty list.
async function drivePage(input) {
requests.length = 0;
errors.length = 0;
const url = pathToFileURL(input.page).href;
const out = { cases: [] };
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
  const read = () =>
    page.evaluate(() => {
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
  // Each check's feedback, in order: the tries of the same answers.
  const rounds = [];
  for (let n = 0; n < (c.repeat || 1); n++) {
    await page.click("#check");
    rounds.push(await read());
  }
  const steps = rounds[rounds.length - 1];
  const summary = await page.evaluate(() => document.getElementById("summary").textContent);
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
  // With the correction open, a check says every expected value.
  let opened = null;
  if (correction) {
    await page.click("#check");
    opened = await read();
  }
  out.cases.push({ steps, rounds, opened, summary, reveal: { before, after, correction } });
}
out.requests = [...requests];
out.errors = [...errors];
return out;
}

// Many pages in one browser ({ "pages": [request, …] } → { "pages": [result, …] }): a
// browser's start costs more than a page's checks.
let result;
if (Array.isArray(input.pages)) {
  result = { pages: [] };
  for (const one of input.pages) result.pages.push(await drivePage(one));
} else {
  result = await drivePage(input);
}
await browser.close();
process.stdout.write(JSON.stringify(result));
