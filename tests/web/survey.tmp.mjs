import { launch, link, open, serve, settle, frames } from "/work/main/tests/web/harness.mjs";
const LESSONS = ["lines", "circles", "transforms", "viewing", "achromatic", "colour", "illumination", "shading", "accuracy"];
const server = await serve();
const browser = await launch();
for (const lesson of LESSONS) {
  const logs = [];
  const { page } = await open(browser, server.base + link(`v1/${lesson}`));
  page.on("console", (m) => logs.push(m.text()));
  await settle(page, 1000);
  const all = await page.evaluate(() => window.__frames.map((f) => Math.round(f.ms)));
  const rest = all.slice(1);
  console.log(lesson, "frames", all.length, "first", all[0], "longest after first", Math.max(0, ...rest), "top", [...rest].sort((a,b)=>b-a).slice(0,5).join(","));
  if (lesson === "accuracy") {
    const before = (await frames(page)).total;
    await page.focus("#rasterlab_canvas");
    await page.keyboard.press("Space");
    await page.waitForFunction((n) => window.__frames.length > n + 2, before, { timeout: 30_000 });
    await settle(page, 1000, 120_000);
    const d = await page.evaluate((n) => window.__frames.slice(n).map((f) => Math.round(f.ms)), before);
    console.log("  measuring: frames", d.length, "longest", Math.max(...d), "top", [...d].sort((a,b)=>b-a).slice(0,8).join(","));
  }
  await page.close();
}
await browser.close();
await server.close();
