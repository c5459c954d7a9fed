// Keeps the app for offline use (a school network that fails mid-lesson). scripts/web-build
// writes a hash of the build into BUILD, so each build's worker is a new file to the browser:
// it installs, caches that build's files and, once active, deletes every older build's cache.
// Requests go to the network first, so a reachable server always gives the newest files, and
// the cache answers only when the network does not.
const BUILD = "__RASTERLAB_BUILD__";
const CACHE = `rasterlab-${BUILD}`;
const FILES = ["./", "index.html", "rasterlab.js", "rasterlab_bg.wasm", "worker.js", "favicon.svg",
  "manifest.webmanifest"];

self.addEventListener("install", (event) => {
  event.waitUntil(caches.open(CACHE).then((c) => c.addAll(FILES)).then(() => self.skipWaiting()));
});

self.addEventListener("activate", (event) => {
  event.waitUntil(
    caches.keys()
      .then((keys) => Promise.all(keys
        .filter((k) => k.startsWith("rasterlab-") && k !== CACHE)
        .map((k) => caches.delete(k))))
      .then(() => self.clients.claim()),
  );
});

self.addEventListener("fetch", (event) => {
  const request = event.request;
  if (request.method !== "GET" || new URL(request.url).origin !== self.location.origin) return;
  event.respondWith(
    fetch(request)
      .then((response) => {
        if (response.ok) {
          const copy = response.clone();
          event.waitUntil(caches.open(CACHE).then((c) => c.put(request, copy)));
        }
        return response;
      })
      .catch(() => caches.open(CACHE)
        .then((c) => c.match(request, { ignoreSearch: true }))
        .then((hit) => hit ?? Response.error())),
  );
});
