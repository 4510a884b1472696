// Stepwise's service worker: cache-first, so the app opens offline after one visit.
// `cargo xtask web` replaces the build id below, so each build gets a fresh cache.
const CACHE = "stepwise-__BUILD_ID__";
const FILES = [
  "./",
  "./index.html",
  "./stepwise_app.js",
  "./stepwise_app_bg.wasm",
  "./manifest.json",
  "./icon-192.png",
  "./icon-512.png",
];

self.addEventListener("install", (event) => {
  event.waitUntil(caches.open(CACHE).then((cache) => cache.addAll(FILES)).then(() => self.skipWaiting()));
});

self.addEventListener("activate", (event) => {
  event.waitUntil(
    caches.keys()
      .then((keys) => Promise.all(keys.filter((key) => key !== CACHE).map((key) => caches.delete(key))))
      .then(() => self.clients.claim()),
  );
});

self.addEventListener("fetch", (event) => {
  const request = event.request;
  const url = new URL(request.url);
  if (request.method !== "GET" || url.origin !== self.location.origin) return;
  // The page asks the server which build it has, and a crash asks for the symbol map: never cached.
  if (url.pathname.endsWith("/version.txt") || url.pathname.endsWith(".symbols")) return;
  event.respondWith(
    caches.match(request, { ignoreSearch: true }).then((cached) => cached || fetch(request).then((response) => {
      if (response.ok) {
        const copy = response.clone();
        caches.open(CACHE).then((cache) => cache.put(request, copy));
      }
      return response;
    })),
  );
});
