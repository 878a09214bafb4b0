// The exercise page as a screen-reader and phone user meets it: at a 390 px wide viewport,
// types the answers, checks, opens the correction, and reports what assistive technology
// reads (live regions, each box's description and aria-invalid), where the keyboard's
// focus is after "show the correction", and whether each vector's boxes share one line.
//
// Input (stdin, JSON): { "page": "/abs/path.html", "inputs": { "t": "4,26" } }
// Output (stdout, JSON): { "live": n, "invalid": [names], "described": [names whose
//   aria-describedby names a feedback], "focused": id, "lines": [tops per vector],
//   "scroll_width": px }
import { chromium } from "playwright-core";
import { readFileSync } from "node:fs";
import { pathToFileURL } from "node:url";

const input = JSON.parse(readFileSync(0, "utf8"));
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
  args: ["--no-sandbox", "--disable-gpu"],
});
const page = await (await browser.newContext({ viewport: { width: 390, height: 800 } })).newPage();
await page.goto(pathToFileURL(input.page).href);
for (const [name, value] of Object.entries(input.inputs)) {
  await page.fill(`input[name="${name}"]`, value);
}
await page.click("#check");
const state = await page.evaluate(() => {
  const inputs = [...document.querySelectorAll("#answers input")];
  return {
    live: document.querySelectorAll("[aria-live]").length,
    invalid: inputs.filter((i) => i.getAttribute("aria-invalid") === "true").map((i) => i.name),
    described: inputs
      .filter((i) => {
        const id = i.getAttribute("aria-describedby");
        const target = id && document.getElementById(id);
        return target !== null && target.hasAttribute("data-feedback-for");
      })
      .map((i) => i.name),
    lines: [...document.querySelectorAll(".values")]
      .map((v) => [...v.querySelectorAll("input")].map((i) => i.getBoundingClientRect().top))
      .filter((tops) => tops.length === 3),
    scroll_width: document.documentElement.scrollWidth,
    inputs: inputs.map((i) => i.name),
  };
});
let focused = null;
if (await page.isVisible("#show-correction")) {
  await page.click("#show-correction");
  focused = await page.evaluate(() => document.activeElement && document.activeElement.id);
}
process.stdout.write(JSON.stringify({ ...state, focused }));
await browser.close();
