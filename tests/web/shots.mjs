// Screenshots of every lesson in headless Chromium, opened by link, for looking at:
//   node shots.mjs OUTDIR [WIDTHxHEIGHT] [present|touch]
// `touch` opens each as a touch screen and taps it once first, as a student's finger would.
import { mkdir } from "node:fs/promises";
import { launch, link, open, serve, tap } from "./harness.mjs";

const [out = "/tmp/webshots", size = "1280x800", mode] = process.argv.slice(2);
const [present, touch] = [mode === "present", mode === "touch"];
const [width, height] = size.split("x").map(Number);
const LESSONS = ["lines", "circles", "transforms", "viewing", "achromatic", "colour",
  "illumination", "shading", "accuracy"];
await mkdir(out, { recursive: true });
const server = await serve();
const browser = await launch();
for (const lesson of LESSONS) {
  const body = `v1/${lesson}${present ? "/present=on" : ""}`;
  const { page } = await open(browser, server.base + link(body), { width, height }, touch);
  if (touch) {
    // Under the menu bar, at the left edge: nothing there reacts to a tap.
    await tap(page, 2, 40);
  }
  await page.screenshot({ path: `${out}/${lesson}.png` });
  await page.close();
}
await browser.close();
await server.close();
