// Shared by the browser test and the web budget: serves dist/ on localhost, starts Debian's
// Chromium headless through playwright-core, opens the app, and reads the page's pixels.
import { createServer } from "node:http";
import { readFile } from "node:fs/promises";
import { extname, join, normalize, resolve } from "node:path";
import { crc32, deflateSync } from "node:zlib";
import { chromium } from "playwright-core";

export const DIST = resolve(
  process.env.RASTERLAB_DIST ?? new URL("../../dist", import.meta.url).pathname,
);
const CHROMIUM = process.env.CHROMIUM ?? "/usr/bin/chromium";
const TYPES = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript",
  ".wasm": "application/wasm",
  ".svg": "image/svg+xml",
  ".webmanifest": "application/manifest+json",
};

/**
 * The fragment of a link to a setup (src/link): `v1/<lesson>/<fields…>` and its check, 24 bits
 * of FNV-1a over the text before it.
 */
export function link(body) {
  let h = 0x811c9dc5;
  for (const b of new TextEncoder().encode(body)) h = Math.imul(h ^ b, 0x01000193) >>> 0;
  return `#${body}/check=${(h & 0xffffff).toString(16).padStart(6, "0")}`;
}

/**
 * Serves dist/ on an ephemeral localhost port; resolves to {base, close, replace}.
 * `replace(name, text)` serves `text` for dist/`name` from then on (a later build's file).
 */
export async function serve() {
  const replaced = new Map();
  const server = createServer(async (req, res) => {
    const path = normalize(decodeURIComponent(new URL(req.url, "http://x").pathname));
    const file = join(DIST, path === "/" ? "index.html" : path);
    if (!file.startsWith(DIST)) {
      res.writeHead(403).end();
      return;
    }
    try {
      const body = replaced.get(file) ?? await readFile(file);
      res.writeHead(200, { "content-type": TYPES[extname(file)] ?? "application/octet-stream" });
      res.end(body);
    } catch {
      res.writeHead(404).end();
    }
  });
  await new Promise((ok) => server.listen(0, "127.0.0.1", ok));
  return {
    base: `http://127.0.0.1:${server.address().port}/`,
    close: () => new Promise((ok) => server.close(ok)),
    replace: (name, text) => replaced.set(join(DIST, name), Buffer.from(text)),
  };
}

/** Debian's Chromium, headless, with no network of its own and WebGL in software. */
export function launch() {
  return chromium.launch({
    executablePath: CHROMIUM,
    headless: true,
    args: [
      "--no-sandbox",
      "--disable-background-networking",
      "--disable-component-update",
      "--no-first-run",
      "--enable-unsafe-swiftshader",
      "--use-angle=swiftshader",
    ],
  });
}

/**
 * Opens the app at `url`, collecting console errors and timing every frame the app draws (in a
 * requestAnimationFrame callback). Resolves once the app drew and went idle; `loadedMs` is the
 * time from navigation to the first frame the app drew, `messages` every console message so far
 * and after. With `touch`, the page is a touch screen's.
 */
export async function open(
  browser,
  url,
  viewport = { width: 1280, height: 800 },
  touch = false,
  init = null,
) {
  // A touch screen (a phone, a tablet) at a device scale of 1: this Chromium, emulating more,
  // reports ResizeObserver's devicePixelContentBoxSize in CSS pixels and eframe would draw
  // everything that many times too large.
  const page = await browser.newPage(
    touch ? { viewport, hasTouch: true, isMobile: true, deviceScaleFactor: 1 } : { viewport },
  );
  const errors = [], messages = [];
  page.on("console", (m) => {
    messages.push(m.text());
    if (m.type() === "error") errors.push(m.text());
  });
  page.on("pageerror", (e) => errors.push(String(e)));
  await hear(page, messages);
  await page.addInitScript(() => {
    // eframe asks for an animation frame every frame and paints only when egui needs it: a
    // frame counts as drawn when it issued a WebGL draw call.
    window.__frames = [];
    window.__drew = false;
    for (const gl of [window.WebGL2RenderingContext, window.WebGLRenderingContext]) {
      if (!gl) continue;
      const draw = gl.prototype.drawElements;
      gl.prototype.drawElements = function (...args) {
        window.__drew = true;
        return draw.apply(this, args);
      };
    }
    const raf = window.requestAnimationFrame.bind(window);
    window.requestAnimationFrame = (cb) =>
      raf((t) => {
        window.__drew = false;
        const start = performance.now();
        cb(t);
        if (window.__drew) window.__frames.push({ at: start, ms: performance.now() - start });
      });
  });
  // A script of the test's, run before the page's own (for example one that refuses storage).
  if (init) await page.addInitScript(init);
  await page.goto(url);
  await page.waitForFunction(() => !document.getElementById("rasterlab_status"), null, {
    timeout: 120_000,
  });
  await settle(page);
  const loadedMs = await page.evaluate(() => window.__frames[0].at);
  return { page, errors, messages, loadedMs };
}

/**
 * Collects the app's diagnostic lines (src/app/trace.rs: "render …", "notice …", "answer …")
 * into `lines`: the app hands them to the page's `rasterlabTrace` where there is one.
 */
export const hear = (page, lines) => page.exposeFunction("rasterlabTrace", (line) => lines.push(line));

/** Waits until the app drew nothing for `quietMs` (it idles when nothing moves). */
export async function settle(page, quietMs = 500, timeout = 60_000) {
  await page.waitForFunction(
    (quiet) => {
      const f = window.__frames;
      return f.length > 0 && performance.now() - (f[f.length - 1].at + f[f.length - 1].ms) > quiet;
    },
    quietMs,
    { timeout, polling: 100 },
  );
}

/**
 * Does `action` (a tap, a click, keys typed), waits for the frame that handles it and then
 * until the app idles for `quietMs`. Waiting for quiet alone returns before that frame on an
 * idle page (the last frame is long past), and the next action then lands in the same frame as
 * this one: a tap on a menu entry before the menu has opened.
 */
export async function act(page, action, quietMs = 500) {
  const before = await page.evaluate(() => window.__frames.length);
  await action();
  await page.waitForFunction((n) => window.__frames.length > n, before, {
    timeout: 30_000,
    polling: 20,
  });
  await settle(page, quietMs);
}

/** A tap at (x, y), as {@link act}. */
export const tap = (page, x, y, quietMs) => act(page, () => page.touchscreen.tap(x, y), quietMs);

/** A click at (x, y), as {@link act}. */
export const click = (page, x, y, quietMs) => act(page, () => page.mouse.click(x, y), quietMs);

/**
 * Does `act` (a key press, a drop), waits until the app draws because of it and then idles
 * again (at most `timeout` ms), and returns the frames drawn meanwhile, as {@link frames}.
 */
export async function framesWhile(page, act, timeout = 120_000) {
  const before = (await frames(page)).total;
  await act();
  await page.waitForFunction((n) => window.__frames.length > n + 2, before, { timeout: 30_000 });
  await settle(page, 1000, timeout);
  return frames(page, before);
}

/** Starts the Cost of accuracy lesson's measurement (Space, with the canvas focused). */
export async function pressMeasure(page) {
  await page.focus("#rasterlab_canvas");
  await page.keyboard.press("Space");
}

/** The frames drawn since index `from`: {count, maxMs, spanMs, gapMs}, gapMs the longest time
 *  from the end of one frame to the start of the next. */
export async function frames(page, from = 0) {
  return page.evaluate((from) => {
    const f = window.__frames.slice(from);
    const maxMs = f.reduce((m, x) => Math.max(m, x.ms), 0);
    const spanMs = f.length ? f[f.length - 1].at + f[f.length - 1].ms - f[0].at : 0;
    const gapMs = f.slice(1).reduce((m, x, i) => Math.max(m, x.at - (f[i].at + f[i].ms)), 0);
    return { count: f.length, maxMs, spanMs, gapMs, total: window.__frames.length };
  }, from);
}

/** The page as pixels {width, height, data} (RGBA), decoded by the browser from a screenshot. */
export async function pixels(browser, page) {
  const png = (await page.screenshot()).toString("base64");
  const decoder = await browser.newPage();
  const result = await decoder.evaluate(async (b64) => {
    const img = new Image();
    img.src = "data:image/png;base64," + b64;
    await img.decode();
    const c = new OffscreenCanvas(img.width, img.height);
    const g = c.getContext("2d");
    g.drawImage(img, 0, 0);
    const d = g.getImageData(0, 0, img.width, img.height);
    return { width: d.width, height: d.height, data: Array.from(d.data) };
  }, png);
  await decoder.close();
  return result;
}

/** How many distinct RGB colours the picture has. */
export function distinctColours({ data }) {
  const seen = new Set();
  for (let i = 0; i < data.length; i += 4) seen.add((data[i] << 16) | (data[i + 1] << 8) | data[i + 2]);
  return seen.size;
}

/** Bounding boxes {x0, y0, x1, y1, n} of the 4-connected regions within `tol` of colour `rgb`. */
export function regions({ width, height, data }, rgb, tol = 6) {
  const near = (i) =>
    Math.abs(data[i] - rgb[0]) <= tol &&
    Math.abs(data[i + 1] - rgb[1]) <= tol &&
    Math.abs(data[i + 2] - rgb[2]) <= tol;
  const seen = new Uint8Array(width * height);
  const boxes = [];
  for (let p = 0; p < width * height; p++) {
    if (seen[p] || !near(p * 4)) continue;
    const box = { x0: width, y0: height, x1: 0, y1: 0, n: 0 };
    const stack = [p];
    seen[p] = 1;
    while (stack.length) {
      const q = stack.pop();
      const x = q % width;
      const y = (q - x) / width;
      box.x0 = Math.min(box.x0, x);
      box.x1 = Math.max(box.x1, x);
      box.y0 = Math.min(box.y0, y);
      box.y1 = Math.max(box.y1, y);
      box.n++;
      for (const [nx, ny] of [[x + 1, y], [x - 1, y], [x, y + 1], [x, y - 1]]) {
        if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
        const r = ny * width + nx;
        if (!seen[r] && near(r * 4)) {
          seen[r] = 1;
          stack.push(r);
        }
      }
    }
    boxes.push(box);
  }
  return boxes;
}

/** A PNG of `width` × `height` pixels all of colour `rgb`, 8-bit RGB. */
export function solidPng(width, height, rgb) {
  const chunk = (type, data) => {
    const body = Buffer.concat([Buffer.from(type, "ascii"), data]);
    const out = Buffer.alloc(body.length + 8);
    out.writeUInt32BE(data.length, 0);
    body.copy(out, 4);
    out.writeUInt32BE(crc32(body) >>> 0, body.length + 4);
    return out;
  };
  const header = Buffer.alloc(13);
  header.writeUInt32BE(width, 0);
  header.writeUInt32BE(height, 4);
  header.set([8, 2, 0, 0, 0], 8);
  const row = Buffer.alloc(1 + 3 * width);
  for (let x = 0; x < width; x++) row.set(rgb, 1 + 3 * x);
  const rows = Buffer.concat(Array.from({ length: height }, () => row));
  return Buffer.concat([
    Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]),
    chunk("IHDR", header),
    chunk("IDAT", deflateSync(rows)),
    chunk("IEND", Buffer.alloc(0)),
  ]);
}

/** Drops a file `name` with `bytes` on the app's canvas, as a student dragging it there. */
export async function dropFile(page, name, bytes, type) {
  await page.evaluate(
    ([name, b64, type]) => {
      const data = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
      const transfer = new DataTransfer();
      transfer.items.add(new File([data], name, { type }));
      const canvas = document.getElementById("rasterlab_canvas");
      for (const kind of ["dragenter", "dragover", "drop"]) {
        canvas.dispatchEvent(
          new DragEvent(kind, { dataTransfer: transfer, bubbles: true, cancelable: true }),
        );
      }
    },
    [name, Buffer.from(bytes).toString("base64"), type],
  );
}
