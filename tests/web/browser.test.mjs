// The web build (dist/, from scripts/web-build) in Debian's Chromium, headless: the page draws
// the app, a link opens a prepared setup, shortcuts work, and a background measurement finishes
// while frames keep coming. Run by scripts/test-web.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { readFile } from "node:fs/promises";
import { join } from "node:path";
import { deflateRawSync } from "node:zlib";
import {
  serve,
  launch,
  open,
  hear,
  pixels,
  distinctColours,
  regions,
  link,
  solidPng,
  dropFile,
  framesWhile,
  pressMeasure,
  settle,
  act,
  tap,
  click,
  DIST,
} from "./harness.mjs";

const LINES_STEP_3 = link("v1/lines/from=0,0/to=8,3/tie=diagonal/step=3/theme=dark");
const ACCURACY_LINES = link("v1/accuracy/topic=lines/theme=dark");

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

/** The dark theme's Lines canvas colours (src/canvas/palette.rs): a lit pixel, the current one. */
const LIT = [0x5a, 0x8f, 0xd6];
const CURRENT = [0xf5, 0xa6, 0x23];

/** The bounding box of every region of `rgb` larger than `min` pixels (the ideal line and the
 *  grid cut a pixel's square into pieces; their union is the square). */
function union(shot, rgb, min = 150) {
  const parts = regions(shot, rgb).filter((b) => b.n >= min);
  assert.ok(parts.length > 0, `no region of colour ${rgb}`);
  return parts.reduce((u, b) => ({
    x0: Math.min(u.x0, b.x0),
    y0: Math.min(u.y0, b.y0),
    x1: Math.max(u.x1, b.x1),
    y1: Math.max(u.y1, b.y1),
  }));
}

/** Asserts that `shot` shows step 3 of (0,0)→(8,3): the current pixel at (3,1). */
function assertStep3(shot) {
  // Steps 0–2 lit (0,0), (1,0), (2,1); step 3's pixel, (3,1), is the current one. Pixels are
  // squares of side s, a pitch p apart (the grid's lines between them), y up on the screen.
  const current = union(shot, CURRENT);
  const lit = union(shot, LIT);
  const s = current.x1 - current.x0 + 1;
  assert.ok(s >= 8, `the current pixel is only ${s} px wide`);
  assert.ok(Math.abs(current.y1 - current.y0 + 1 - s) <= 2, "the current pixel is not square");
  // Three lit columns span 2p + s.
  const p = (lit.x1 - lit.x0 + 1 - s) / 2;
  assert.ok(p >= s && p <= s + 4, `pitch ${p} for pixels of ${s}`);
  const near = (a, b) => Math.abs(a - b) <= 2;
  assert.ok(near(current.x0, lit.x0 + 3 * p), `current pixel at x ${current.x0}, expected ${lit.x0 + 3 * p}`);
  assert.ok(near(current.y1, lit.y1 - p), `current pixel bottom at y ${current.y1}, expected ${lit.y1 - p}`);
}

test("a link to step 3 of (0,0)→(8,3) shows the current pixel at (3,1)", async () => {
  const { page, errors } = await open(browser, server.base + LINES_STEP_3);
  assertStep3(await pixels(browser, page));
  assert.deepEqual(errors, []);
  await page.close();
});

const PHONE = { width: 390, height: 844 };

const TABLET = { width: 820, height: 1180 };

for (const [device, viewport] of [["phone", PHONE], ["tablet held upright", TABLET]]) {
  test(`on a ${device}, three taps of Step show the current pixel at (3,1), as on the desktop`, async () => {
    const start = link("v1/lines/from=0,0/to=8,3/tie=diagonal/step=0/theme=dark");
    const { page, errors } = await open(browser, server.base + start, viewport, true);
    // No tap first: a device whose main pointer is a finger is laid out for one from the start
    // (src/app/widgets/hint.rs), so even the first tap lands where it was aimed.
    // Step is the last of the four large buttons across the bottom (src/app/widgets/stepper.rs).
    for (let i = 0; i < 3; i++) {
      await tap(page, viewport.width * 7 / 8, viewport.height - 42);
    }
    assertStep3(await pixels(browser, page));
    assert.deepEqual(errors, []);
    await page.close();
  });
}

test("on a phone, one tap opens the controls over the lower half", async () => {
  const { page, errors } = await open(browser, server.base + LINES_STEP_3, PHONE, true);
  await tap(page, PHONE.width / 2, PHONE.height / 3);
  const row = (shot, y) => shot.data.slice(y * shot.width * 4, (y + 1) * shot.width * 4);
  const y = Math.round(PHONE.height * 0.6);
  const before = await pixels(browser, page);
  assertStep3(before);
  // The bar above the step buttons (src/app/lessons/mod.rs, show_narrow).
  await tap(page, PHONE.width / 2, PHONE.height - 102);
  const after = await pixels(browser, page);
  assert.notDeepEqual(row(after, y), row(before, y), "the sheet covers the row at 60 %");
  assert.deepEqual(errors, []);
  await page.close();
});

test("on a tablet held sideways, an exercise is started and answered by touch", async () => {
  const { page, errors, messages } = await open(
    browser,
    server.base + link("v1/lines/from=0,0/to=8,3"),
    { width: 1180, height: 820 },
    true,
  );
  // A first touch away from the canvas sizes the controls for a finger.
  await tap(page, 980, 110);
  // ✍ Your turn under the stepper, then the name field and Start (src/app/widgets/exercise.rs).
  await tap(page, 850, 363, 300);
  await tap(page, 950, 420, 300);
  await act(page, () => page.keyboard.type("ada"), 300);
  await tap(page, 842, 570, 300);
  // Seed 1 for "ada" deals (1, 1) → (7, 4): d = 0 at step 0, a tie the notes take NE; then E.
  // NE in the next-pixel grid answers the first question, the typed NE the second, wrongly.
  await tap(page, 916, 672, 300);
  await act(page, () => page.keyboard.type("NE"), 300);
  await act(page, () => page.keyboard.press("Enter"), 300);
  const answers = messages.filter((m) => m.startsWith("answer "));
  assert.deepEqual(answers, ["answer 1 right", "answer 2 wrong"]);
  assert.equal(await page.title(), "rasterlab — Lines");
  assert.deepEqual(errors, []);
  await page.close();
});

test("on a phone, the ☰ menu switches lessons by touch", async () => {
  const { page, errors } = await open(browser, server.base + LINES_STEP_3, PHONE, true);
  await tap(page, PHONE.width / 2, PHONE.height / 3);
  assert.equal(await page.title(), "rasterlab — Lines");
  // ☰ opens first in the menu bar (src/app/menu.rs); §2 is the second entry.
  await tap(page, 20, 24);
  await tap(page, 60, 125);
  assert.equal(await page.title(), "rasterlab — Circles");
  assert.deepEqual(errors, []);
  await page.close();
});

test("embed=on shows no menu bar", async () => {
  // Where the menu bar's File is, a click opens its menu; embedded, the lesson list's heading
  // is there, and nothing opens.
  const changed = async (body) => {
    const { page, errors } = await open(browser, server.base + link(body));
    const before = await pixels(browser, page);
    await click(page, 24, 12);
    const after = await pixels(browser, page);
    assert.deepEqual(errors, []);
    await page.close();
    return before.data.some((v, i) => v !== after.data[i]);
  };
  assert.ok(await changed("v1/lines/theme=dark"), "File opens its menu");
  assert.ok(
    !(await changed("v1/lines/theme=dark/embed=on/lessons=lines,circles")),
    "embedded: nothing to open",
  );
});

test("on a phone, every lesson draws with no error in the console", async () => {
  for (const lesson of ["lines", "circles", "transforms", "viewing", "achromatic", "colour",
    "illumination", "shading", "accuracy"]) {
    const { page, errors } = await open(browser, server.base + link(`v1/${lesson}`), PHONE, true);
    // A tap, so that the app has seen a touch screen and sized its controls for it.
    await tap(page, PHONE.width / 2, PHONE.height / 3);
    const shot = await pixels(browser, page);
    assert.ok(distinctColours(shot) >= 16, `${lesson}: ${distinctColours(shot)} colours`);
    assert.deepEqual(errors, [], lesson);
    await page.close();
  }
});

test("where the page may keep nothing (an iframe refused storage), the app works without saving", async () => {
  // As in a third-party iframe whose storage the browser refuses: every use of localStorage
  // and of a service worker throws a SecurityError.
  const refuse = () => {
    const denied = () => {
      throw new DOMException("The operation is insecure.", "SecurityError");
    };
    Object.defineProperty(window, "localStorage", { get: denied });
    Object.defineProperty(window, "sessionStorage", { get: denied });
    Object.defineProperty(navigator, "serviceWorker", { get: denied });
  };
  const start = link("v1/lines/from=0,0/to=8,3/tie=diagonal/step=0/theme=dark");
  const { page, errors } = await open(browser, server.base + start, PHONE, true, refuse);
  for (let i = 0; i < 3; i++) {
    await tap(page, PHONE.width * 7 / 8, PHONE.height - 42);
  }
  assertStep3(await pixels(browser, page));
  // eframe saves every 30 s and when the page is hidden: hiding it must not break it either.
  await page.evaluate(() => document.dispatchEvent(new Event("visibilitychange")));
  await settle(page);
  assertStep3(await pixels(browser, page));
  assert.deepEqual(errors, []);
  await page.close();
});

/** Polls `page` until `probe` (run in the page) gives a value other than null. */
async function until(page, probe, arg, what, timeoutMs = 60_000) {
  const end = Date.now() + timeoutMs;
  for (;;) {
    const value = await page.evaluate(probe, arg);
    if (value !== null) return value;
    assert.ok(Date.now() < end, `timed out waiting for ${what}`);
    await new Promise((ok) => setTimeout(ok, 200));
  }
}

/** Run in the page: its caches once the offline worker controls it and they are `want` (or, for
 *  null, any one cache); else null. */
const cachesOnce = async (want) => {
  if (!navigator.serviceWorker.controller) return null;
  const keys = await caches.keys();
  if (want === null ? keys.length !== 1 : keys.join() !== want) return null;
  return keys;
};

test("after one visit the app opens offline, and the next build's worker replaces its cache", async () => {
  const { page, errors } = await open(browser, server.base);
  const [first] = await until(page, cachesOnce, null, "the offline worker's cache");
  const sw = await readFile(join(DIST, "sw.js"), "utf8");
  const build = first.replace("rasterlab-", "");
  assert.ok(sw.includes(`"${build}"`), `the cache ${first} is not this build's (${build})`);

  await page.context().setOffline(true);
  await page.reload();
  await page.waitForFunction(() => !document.getElementById("rasterlab_status"), null, {
    timeout: 60_000,
  });
  await settle(page);
  const shot = await pixels(browser, page);
  assert.ok(distinctColours(shot) >= 16, `offline: only ${distinctColours(shot)} colours`);

  // A new build: its worker, a different file, installs and deletes the old build's cache.
  await page.context().setOffline(false);
  const next = "0123456789abcdef";
  server.replace("sw.js", sw.replace(`"${build}"`, `"${next}"`));
  await page.reload();
  await until(page, cachesOnce, `rasterlab-${next}`, "the next build's cache alone");
  assert.deepEqual(errors, []);
  await page.close();
});

test("a deck link opens at its first slide, and Page Down and Page Up go through the slides", async () => {
  const deck = {
    title: "Two slides",
    slides: [
      ["Figure 1 at the tie", "", "lines/from=0,0/to=8,3/tie=diagonal/step=3"],
      ["The circle", "", "circles"],
    ],
  };
  const packed = deflateRawSync(Buffer.from(JSON.stringify(deck))).toString("base64url");
  const { page, errors } = await open(browser, server.base + link(`v1/deck/${packed}`));
  const titled = (lesson) =>
    page.waitForFunction((l) => document.title.includes(l), lesson, { timeout: 10_000 });
  await titled("Lines");
  await page.focus("#rasterlab_canvas");
  await page.keyboard.press("PageDown");
  await titled("Circles");
  await page.keyboard.press("PageUp");
  await titled("Lines");
  assert.deepEqual(errors, []);
  await page.close();
});

test("View → Read aloud speaks a control through the browser's speech synthesis", async () => {
  // The page's speech synthesis, recorded instead of heard.
  const init = () => {
    window.__spoken = [];
    window.speechSynthesis.speak = (u) => window.__spoken.push(u.text);
  };
  const { page, errors } = await open(browser, server.base + LINES_STEP_3, undefined, false, init);
  // View, then its Read aloud (src/app/menu.rs), then the lesson's Play button.
  await click(page, 96, 12);
  await click(page, 140, 108);
  await act(page, () => page.keyboard.press("Escape"));
  assert.deepEqual(await page.evaluate(() => window.__spoken), [], "nothing before a control");
  await click(page, 1046, 141);
  const spoken = await page.evaluate(() => window.__spoken);
  assert.ok(spoken.some((t) => t.startsWith("Play")), JSON.stringify(spoken));
  assert.deepEqual(errors, []);
  await page.close();
});

test("Ctrl+2 switches to Circles", async () => {
  const { page, errors } = await open(browser, server.base);
  // Keys reach the app when its canvas has the focus, as after a student's first click.
  await page.focus("#rasterlab_canvas");
  await page.keyboard.press("Control+2");
  await page.waitForFunction(() => document.title.includes("Circles"), null, { timeout: 10_000 });
  assert.deepEqual(errors, []);
  await page.close();
});

test("a quick Cost of accuracy measurement finishes while frames keep coming", async () => {
  const { page, errors } = await open(browser, server.base + ACCURACY_LINES);
  // The plot's points, one colour per variant (src/app/lessons/accuracy.rs, Okabe–Ito), are drawn
  // only once there are measurements.
  const variantColours = [
    [0x00, 0x72, 0xb2],
    [0xe6, 0x9f, 0x00],
    [0x00, 0x9e, 0x73],
    [0xcc, 0x79, 0xa7],
    [0x56, 0xb4, 0xe9],
    [0xd5, 0x5e, 0x00],
  ];
  const plotted = (shot) =>
    variantColours.filter((c) => regions(shot, c, 8).reduce((n, b) => n + b.n, 0) >= 20).length;
  assert.equal(plotted(await pixels(browser, page)), 0, "variants plotted before measuring");
  const during = await framesWhile(page, () => pressMeasure(page));
  // The measurement runs in ticks between frames (src/app/job.rs), each 8 ms of steps plus
  // one step (one batch, about 10 ms), and asks for a frame ten times a second to show its
  // progress: frames keep coming while it runs, however long it takes. Work done in one go
  // would leave one gap as long as the measurement. (The longest frame and wait are printed:
  // benchmark figures, not asserted.)
  assert.ok(during.spanMs > 1000, `the measurement took only ${during.spanMs} ms`);
  assert.ok(
    during.gapMs < during.spanMs / 4,
    `${during.gapMs.toFixed(0)} ms without a frame in ${during.spanMs.toFixed(0)} ms of measuring`,
  );
  console.log(
    `measuring: ${during.count} frames in ${during.spanMs.toFixed(0)} ms, the longest ` +
      `${during.maxMs.toFixed(0)} ms, the longest wait for one ${during.gapMs.toFixed(0)} ms`,
  );
  const shown = plotted(await pixels(browser, page));
  assert.ok(shown >= 4, `only ${shown} of the six line variants plotted after measuring`);
  assert.deepEqual(errors, []);
  await page.close();
});

test("a picture dropped on the Colour lesson is decoded by the browser and shown", async () => {
  const { page, errors } = await open(browser, server.base + link("v1/colour"));
  // A 900 × 600 picture of one green the built-in test card does not have.
  const green = [0x12, 0xa0, 0x3c];
  const area = (shot) => regions(shot, green, 2).reduce((n, b) => Math.max(n, b.n), 0);
  assert.ok(area(await pixels(browser, page)) < 100, "the green is on the page before the drop");
  const during = await framesWhile(page, () =>
    dropFile(page, "green.png", solidPng(900, 600, green), "image/png"),
  );
  // The colour view is at least 120 points wide, in the picture's 3:2.
  const shown = area(await pixels(browser, page));
  assert.ok(shown >= 120 * 80, `the dropped picture covers ${shown} pixels`);
  console.log(`decoding and splitting: ${during.count} frames, the longest ${during.maxMs.toFixed(0)} ms`);
  assert.deepEqual(errors, []);
  await page.close();
});

test("a file that is not a picture gets the desktop's message and nothing breaks", async () => {
  const { page, errors } = await open(browser, server.base + link("v1/colour"));
  const before = await pixels(browser, page);
  await framesWhile(page, () =>
    dropFile(page, "notes.png", new TextEncoder().encode("not a picture at all"), "image/png"),
  );
  // The message is drawn in the theme's error colour (egui's light theme: #ff0000 text, a
  // little antialiased), which the page did not have as much of before; the test card is still
  // shown.
  const after = await pixels(browser, page);
  const red = (shot) => regions(shot, [0xff, 0x00, 0x00], 40).reduce((n, b) => n + b.n, 0);
  assert.ok(red(after) >= red(before) + 30, `no error text (${red(before)} → ${red(after)} red pixels)`);
  assert.ok(distinctColours(after) >= distinctColours(before) * 0.5, "the page lost its pictures");
  assert.deepEqual(errors, []);
  await page.close();
});

/** A link to the Illumination lesson whose scene is `count` spheres at the largest
 *  tessellation: every field in its range, the whole far past the work budget. The scene is a
 *  patch of the shipped phong_sphere (src/link/scene.rs): deflated JSON in base64url. */
function heavyLink(count) {
  const sphere = { shape: { Sphere: { stacks: 1024, slices: 1024 } } };
  const patch = JSON.stringify({ objects: [Array(count).fill(sphere)] });
  const packed = deflateRawSync(Buffer.from(patch)).toString("base64url");
  return link(`v1/illumination/scene=phong_sphere~${packed}`);
}

test("the Illumination picture is rendered in the render worker, and on the page where there is none", async () => {
  // The trace line of a finished render ends with where it was made (src/app/trace.rs).
  const rendered = (messages) => messages.filter((m) => m.startsWith("render illumination "));
  const firstPicture = async (page, messages) => {
    const end = Date.now() + 60_000;
    while (rendered(messages).length === 0 && Date.now() < end) await page.waitForTimeout(200);
    assert.ok(rendered(messages).length > 0, "no picture within a minute");
  };
  const SPHERE = link("v1/illumination/scene=phong_sphere");
  const { page, errors, messages } = await open(browser, server.base + SPHERE);
  await firstPicture(page, messages);
  assert.ok(rendered(messages).every((m) => m.endsWith(" worker")), rendered(messages).join("\n"));
  assert.deepEqual(errors, []);
  await page.close();

  // A host that does not serve worker.js (nor a cache that would): the page renders alone.
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, serviceWorkers: "block" });
  const alone = await context.newPage();
  const said = [], failed = [];
  alone.on("console", (m) => {
    said.push(m.text());
    if (m.type() === "error") failed.push(m.text());
  });
  alone.on("pageerror", (e) => failed.push(String(e)));
  await hear(alone, said);
  await alone.route("**/worker.js", (r) => r.fulfill({ status: 404, body: "" }));
  await alone.goto(server.base + SPHERE);
  await alone.waitForFunction(() => !document.getElementById("rasterlab_status"), null, {
    timeout: 120_000,
  });
  await firstPicture(alone, said);
  assert.ok(rendered(said).every((m) => m.endsWith(" page")), rendered(said).join("\n"));
  assert.ok(said.some((m) => m.includes("the render worker stopped")), "the fallback is not said");
  assert.deepEqual(failed, []);
  await context.close();
});

test("a link to a scene far past the work budget is refused, the tab lives and reloads", async () => {
  const heavy = heavyLink(200);
  assert.ok(heavy.length < 600, `${heavy.length} characters`);
  const { page, errors, messages } = await open(browser, server.base + heavy);
  const notice = messages.find((m) => m.startsWith("notice "));
  assert.ok(notice, `no notice among ${messages.length} messages`);
  assert.match(notice, /the scene has 419,020,800 triangles; at most 1,000,000/);
  // The tab still answers: a shortcut switches the lesson at once.
  await page.focus("#rasterlab_canvas");
  await page.keyboard.press("Control+2");
  await page.waitForFunction(() => document.title.includes("Circles"), null, { timeout: 10_000 });
  // Nothing of the refused scene was kept: the page without the fragment starts as usual.
  await page.goto(server.base);
  await page.waitForFunction(() => !document.getElementById("rasterlab_status"), null, {
    timeout: 120_000,
  });
  const shot = await pixels(browser, page);
  assert.ok(distinctColours(shot) >= 16, "the reloaded page draws the app");
  assert.deepEqual(errors, []);
  await page.close();
});
