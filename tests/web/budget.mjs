// The web build's budgets, measured (a benchmark, not a test; run by scripts/web-budget): the
// compressed size of what a student downloads, the time to the first drawn frame, and the
// Illumination lesson's first picture and frame times in headless Chromium.
import { readFileSync, readdirSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import { gzipSync, brotliCompressSync, constants } from "node:zlib";
import {
  DIST,
  serve,
  launch,
  open,
  link,
  framesWhile,
  pressMeasure,
  settle,
} from "./harness.mjs";

const runs = Number(process.env.RUNS ?? 5);
const kib = (n) => (n / 1024).toFixed(0) + " KiB";
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const spread = (xs) =>
  `${Math.min(...xs).toFixed(0)} / ${median(xs).toFixed(0)} / ${Math.max(...xs).toFixed(0)} ms`;

console.log("download (dist/):");
let raw = 0, gz = 0, br = 0;
for (const name of readdirSync(DIST)) {
  const bytes = readFileSync(join(DIST, name));
  const g = gzipSync(bytes, { level: 9 }).length;
  const b = brotliCompressSync(bytes, {
    params: { [constants.BROTLI_PARAM_QUALITY]: 11 },
  }).length;
  raw += bytes.length;
  gz += g;
  br += b;
  console.log(`  ${name.padEnd(20)} ${kib(bytes.length).padStart(9)}  gzip ${kib(g).padStart(9)}  brotli ${kib(b).padStart(9)}`);
}
console.log(`  ${"all".padEnd(20)} ${kib(raw).padStart(9)}  gzip ${kib(gz).padStart(9)}  brotli ${kib(br).padStart(9)}`);

const server = await serve();
const browser = await launch();
const first = [], startup = [], picture = [], worst = [], renders = [];
let renderSize = "";
for (let i = 0; i < runs; i++) {
  const { page, loadedMs } = await open(browser, server.base);
  first.push(loadedMs);
  await page.close();
  // The Illumination lesson opened from its link: time from navigation until its first picture is
  // on screen and the app idles, and the longest frame meanwhile.
  const lit = await open(browser, server.base + link("v1/illumination/scene=phong_sphere"));
  // The app hands each finished render to the harness (src/app/trace.rs, harness.mjs's hear):
  // "render illumination 689x718 full 103.200".
  const lines = lit.messages.filter((m) => m.startsWith("render illumination "));
  for (const line of lines) {
    const [, , size, kind, ms] = line.split(" ");
    if (kind === "full") {
      renders.push(Number(ms));
      renderSize = size;
    }
  }
  // The first frame starts the app (fonts, the first layout); the ones after it are where
  // background work shares the frame.
  const [head, ...rest] = await lit.page.evaluate(() => window.__frames.map((f) => f.ms));
  startup.push(head);
  picture.push(
    await lit.page.evaluate(() => {
      const last = window.__frames[window.__frames.length - 1];
      return last.at + last.ms;
    }),
  );
  worst.push(Math.max(0, ...rest));
  await lit.page.close();
}
// Every lesson opened from its bare link, and a quick Cost of accuracy measurement: the longest
// frame after the first (the app starting) while each draws and its background work runs.
const lessons = ["lines", "circles", "transforms", "viewing", "achromatic", "colour",
  "illumination", "shading", "accuracy"];
const longest = (ms) => Math.max(0, ...ms).toFixed(0);
const perLesson = [];
for (const lesson of lessons) {
  const { page } = await open(browser, server.base + link(`v1/${lesson}`));
  const [, ...rest] = await page.evaluate(() => window.__frames.map((f) => f.ms));
  perLesson.push(`${lesson} ${longest(rest)}`);
  if (lesson === "accuracy") {
    const during = await framesWhile(page, () => pressMeasure(page));
    perLesson.push(
      `accuracy measuring (quick, lines) ${during.maxMs.toFixed(0)} in ${during.count} frames`,
    );
  }
  await page.close();
}
// A phone-class CPU: Chromium's CPU throttled 4× (Emulation.setCPUThrottlingRate), every
// lesson stepped with → and dragged on its canvas; the longest frame of each, and in
// Illumination, whose drag turns the camera, the pictures finished per second of dragging.
// Chromium throttles the page's thread only: the render worker refuses the setting
// ("Operation is only supported for pages, not workers") and renders at full speed.
const throttled = [];
let dragPictures = "";
for (const lesson of lessons) {
  const { page, messages } = await open(browser, server.base + link(`v1/${lesson}`));
  const cdp = await page.context().newCDPSession(page);
  await cdp.send("Emulation.setCPUThrottlingRate", { rate: 4 });
  await settle(page);
  const stepping = await framesWhile(page, async () => {
    await page.focus("#rasterlab_canvas");
    for (let i = 0; i < 8; i++) {
      await page.keyboard.press("ArrowRight");
      await page.waitForTimeout(150);
    }
  });
  // The middle of the canvas area at 1280 × 800, beside the lesson list and the controls.
  const [x, y] = [540, 360];
  const rendersBefore = messages.filter((m) => m.startsWith("render ")).length;
  let dragMs = 0;
  const dragging = await framesWhile(page, async () => {
    const start = Date.now();
    await page.mouse.move(x, y);
    await page.mouse.down();
    for (let i = 1; i <= 30; i++) {
      await page.mouse.move(x + 4 * i, y + 2 * i);
      await page.waitForTimeout(50);
    }
    await page.mouse.up();
    dragMs = Date.now() - start;
  });
  throttled.push(`${lesson} ${stepping.maxMs.toFixed(0)} / ${dragging.maxMs.toFixed(0)}`);
  if (lesson === "illumination") {
    const pictures = messages.filter((m) => m.startsWith("render ")).length - rendersBefore;
    // The page takes the moves as fast as it can: 30 of them bound the pictures there can be.
    dragPictures = `${pictures} pictures in ${(dragMs / 1000).toFixed(1)} s of dragging and the settling after it, ${(pictures / (dragMs / 1000)).toFixed(1)} a second, for 30 moves (${(30 / (dragMs / 1000)).toFixed(1)} a second)`;
  }
  await cdp.send("Emulation.setCPUThrottlingRate", { rate: 1 });
  await page.close();
}
await browser.close();
await server.close();
console.log(`CPU throttled 4×, longest frame while stepping / while dragging (ms): ${throttled.join(", ")}`);
console.log(`CPU throttled 4×, Illumination: ${dragPictures}`);
console.log(`first drawn frame after navigation (min / median / max of ${runs}): ${spread(first)}`);
console.log(`Illumination, navigation to its first picture: ${spread(picture)}`);
console.log(`Illumination, its first frame (the app starting): ${spread(startup)}`);
console.log(`Illumination, longest frame after it while the picture renders: ${spread(worst)} (budget 50 ms)`);
console.log(`Illumination, its first render (${renderSize}, in the render worker): ${spread(renders)}`);
console.log(`longest frame after the first, per lesson (ms): ${perLesson.join(", ")}`);
// For scripts/web-budget, which renders the same preview in the desktop app beside it.
if (process.env.BUDGET_RENDERS) {
  writeFileSync(process.env.BUDGET_RENDERS, `${renderSize} ${renders.join(" ")}\n`);
}
