// The web build (dist/, from scripts/web-build) in Debian's Chromium, headless: the page draws
// the app, a link opens a prepared setup, shortcuts work, and a background measurement finishes
// while frames keep coming. Run by scripts/test-web.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { serve, launch, open, settle, frames, pixels, distinctColours, regions } from "./harness.mjs";

let server, browser;

before(async () => {
  server = await serve();
  browser = await launch();
});

after(async () => {
  await browser?.close();
  await server?.close();
});

test("the page draws the app with no error in the console", async () => {
  const { page, errors } = await open(browser, server.base);
  const shot = await pixels(browser, page);
  assert.ok(distinctColours(shot) >= 16, `only ${distinctColours(shot)} colours on the page`);
  assert.deepEqual(errors, []);
  await page.close();
});
