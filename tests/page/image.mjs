// Drives the image task's page in Chromium as a student would: for each image file, opens
// the page afresh from its file:// URL, gives the file to the page's file input, waits for
// the comparison, and reads back what the page found.
//
// Input (stdin, JSON): { "page": "/abs/path.html", "images": ["/abs/a.ppm", …],
//                        "screenshot": "/abs/path.png" (optional, after the first image) }
// Output (stdout, JSON): { "results": [{ "differing", "named", "error", "text" }],
//                          "requests": [urls], "errors": [page errors] }
import { chromium } from "playwright-core";
import { readFileSync } from "node:fs";
import { pathToFileURL } from "node:url";

const input = JSON.parse(readFileSync(0, "utf8"));
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
  args: ["--no-sandbox", "--disable-gpu"],
});
const context = await browser.newContext({ viewport: { width: 1100, height: 1000 } });
const page = await context.newPage();
const requests = [];
page.on("request", (r) => requests.push(r.url()));
const errors = [];
page.on("pageerror", (e) => errors.push(String(e)));
page.on("console", (m) => {
  if (m.type() === "error") errors.push(m.text());
});
const url = pathToFileURL(input.page).href;
const results = [];
for (const [k, image] of input.images.entries()) {
  await page.goto(url);
  await page.setInputFiles("#image", image);
  await page.waitForSelector("#result[data-done]", { timeout: 20000 });
  results.push(
    await page.evaluate(() => {
      const r = document.getElementById("result");
      return {
        differing: r.dataset.differing === undefined ? null : Number(r.dataset.differing),
        named: r.dataset.named === undefined ? null : r.dataset.named,
        error: r.dataset.error || null,
        text: r.textContent,
      };
    }),
  );
  if (k === 0 && input.screenshot) {
    await page.screenshot({ path: input.screenshot, fullPage: true });
  }
}
await browser.close();
process.stdout.write(JSON.stringify({ results, requests, errors }));
