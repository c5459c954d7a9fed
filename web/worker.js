// The render worker (src/app/render_worker.rs): a second instance of the app's wasm. Its first
// message is the page's compiled module; started from it, main() serves render orders. Orders
// that come while it starts wait, and are served in turn once it has; if it cannot start, the
// page hears so and renders on its own thread.
import init from "./rasterlab.js";

const waiting = [];
self.onmessage = (event) => {
  self.onmessage = (later) => waiting.push(later);
  init({ module_or_path: event.data }).then(
    () => {
      for (const order of waiting) self.onmessage(order);
    },
    // Thrown again from a task of its own, it reaches the page as the worker's error event.
    (e) => setTimeout(() => { throw e; }),
  );
};
