// Makes a built page work offline and installable: `writeOffline(dist)`, called by
// scripts/postbuild.mjs before the compressed copies are made.
//
// - <dist>/sw.js, a service worker that keeps this build's files in a cache named for
//   the build (a hash of every file it keeps): Trunk's hashed files cache-first, the
//   page itself and exercises/ network-first with the cache when the network fails. A
//   new build is a new sw.js, installed beside the old one and taking over at once; it
//   deletes the old build's cache, so two builds are never mixed.
// - <dist>/manifest.webmanifest with the icons (www/icon-192.png, www/icon-512.png).
// - index.html names both: <link rel="manifest"> and <meta name="chainlab-offline">,
//   which the page reads to register the worker (src/ui/offline.rs).
import { createHash } from 'node:crypto';
import { copyFileSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, extname, join, relative, sep } from 'node:path';
import { fileURLToPath } from 'node:url';

import { files } from './compress.mjs';

const www = join(dirname(fileURLToPath(import.meta.url)), '..', '..', 'www');
const ICONS = ['icon-192.png', 'icon-512.png'];
const NOT_KEPT = new Set(['.br', '.gz', '.map']);

function worker(version, kept) {
  return `// Chainlab's service worker for one build, written by scripts/build/offline.mjs.
const CACHE = 'chainlab-${version}';
const KEPT = ${JSON.stringify(kept, null, 2)};
// Trunk's files carry their content's hash in their name: they never change.
const HASHED = /-[0-9a-f]{12,16}(_bg)?\\.(js|wasm|css|svg)$/;

self.addEventListener('install', (event) => {
  event.waitUntil(
    caches
      .open(CACHE)
      .then((cache) => cache.addAll(KEPT.map((p) => new URL(p, self.registration.scope))))
      .then(() => self.skipWaiting()),
  );
});

self.addEventListener('activate', (event) => {
  event.waitUntil(
    caches
      .keys()
      .then((keys) => Promise.all(keys.filter((k) => k.startsWith('chainlab-') && k !== CACHE).map((k) => caches.delete(k))))
      .then(() => self.clients.claim()),
  );
});

/**
 * The kept copy of \`url\` (the page for its folder and any query). Looked up in every
 * cache of the site, not only this worker's: while a new build takes over, the old
 * worker may still answer a request, and the new build's cache is then the only one
 * left (before that, the old one, which is looked up first, is complete).
 */
async function kept(url) {
  const bare = new URL(url);
  bare.search = '';
  bare.hash = '';
  if (bare.pathname.endsWith('/')) bare.pathname += 'index.html';
  return caches.match(bare.href);
}

async function networkFirst(request, keep) {
  try {
    const response = await fetch(request);
    if (keep && response.ok) {
      const cache = await caches.open(CACHE);
      await cache.put(request.url.split('?')[0], response.clone());
    }
    return response;
  } catch (error) {
    const copy = await kept(request.url);
    if (copy) return copy;
    throw error;
  }
}

self.addEventListener('fetch', (event) => {
  const request = event.request;
  const url = new URL(request.url);
  if (request.method !== 'GET' || !url.href.startsWith(self.registration.scope)) return;
  const path = url.pathname.slice(new URL(self.registration.scope).pathname.length);
  if (request.mode === 'navigate') {
    // The page: the network's copy when there is one (a new build shows at once), else
    // this build's own, never stored from the network (it could be another build's).
    event.respondWith(networkFirst(request, false));
  } else if (HASHED.test(path)) {
    event.respondWith(kept(request.url).then((copy) => copy || fetch(request)));
  } else if (path.startsWith('exercises/') && path.endsWith('.toml')) {
    event.respondWith(networkFirst(request, true));
  } else if (KEPT.includes(path)) {
    event.respondWith(networkFirst(request, false));
  }
});
`;
}

/** Writes sw.js and manifest.webmanifest into `dist` and names them in its index.html. */
export function writeOffline(dist) {
  for (const icon of ICONS) copyFileSync(join(www, icon), join(dist, icon));
  writeFileSync(
    join(dist, 'manifest.webmanifest'),
    JSON.stringify(
      {
        name: 'Chainlab',
        short_name: 'Chainlab',
        description: "Kinematics of robot arms by Brát's matrix method",
        start_url: './',
        scope: './',
        display: 'standalone',
        background_color: '#ffffff',
        theme_color: '#1f4e79',
        icons: ICONS.map((src) => ({ src, sizes: src.match(/(\d+)/)[1] + 'x' + src.match(/(\d+)/)[1], type: 'image/png' })),
      },
      null,
      2,
    ) + '\n',
  );
  const index = join(dist, 'index.html');
  let html = readFileSync(index, 'utf8');
  if (!html.includes('name="chainlab-offline"')) {
    html = html.replace(
      '</head>',
      '  <link rel="manifest" href="manifest.webmanifest" />\n' +
        '    <meta name="theme-color" content="#1f4e79" />\n' +
        '    <meta name="chainlab-offline" content="sw.js" />\n  </head>',
    );
    writeFileSync(index, html);
  }
  const kept = files(dist)
    .map((f) => relative(dist, f).split(sep).join('/'))
    .filter((p) => p !== 'sw.js' && !NOT_KEPT.has(extname(p)))
    .sort();
  const hash = createHash('sha256');
  for (const p of kept) hash.update(p).update('\0').update(readFileSync(join(dist, p))).update('\0');
  const version = hash.digest('hex').slice(0, 16);
  writeFileSync(join(dist, 'sw.js'), worker(version, kept));
  console.log(`postbuild.mjs: sw.js keeps ${kept.length} files for offline use (build ${version})`);
  return version;
}
