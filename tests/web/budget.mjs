// The web build's budgets, measured (a benchmark, not a test; run by scripts/web-budget): the
// compressed size of what a student downloads, the time to the first drawn frame, and the
// Illumination lesson's first picture and frame times in headless Chromium.
import { readFileSync, readdirSync } from "node:fs";
import { join } from "node:path";
import { gzipSync, brotliCompressSync, constants } from "node:zlib";
import { DIST, serve, launch, open, frames, link } from "./harness.mjs";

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
const first = [], picture = [], worst = [];
for (let i = 0; i < runs; i++) {
  const { page, loadedMs } = await open(browser, server.base);
  first.push(loadedMs);
  await page.close();
  // The Illumination lesson opened from its link: time from navigation until its first picture is
  // on screen and the app idles, and the longest frame meanwhile.
  const lit = await open(browser, server.base + link("v1/illumination/scene=phong_sphere"));
  const f = await frames(lit.page);
  picture.push(
    await lit.page.evaluate(() => {
      const last = window.__frames[window.__frames.length - 1];
      return last.at + last.ms;
    }),
  );
  worst.push(f.maxMs);
  await lit.page.close();
}
await browser.close();
await server.close();
console.log(`first drawn frame after navigation (min / median / max of ${runs}): ${spread(first)}`);
console.log(`Illumination, navigation to its first picture: ${spread(picture)}`);
console.log(`Illumination, longest frame meanwhile: ${spread(worst)} (budget 50 ms)`);
