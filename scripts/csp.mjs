// Gives a built page its Content-Security-Policy: `node scripts/csp.mjs <dist>` adds to
// <dist>/index.html a <meta http-equiv="Content-Security-Policy"> that lets run only the
// page's own scripts and wasm, and Trunk's one inline script (the wasm loader) by its
// SHA-256 (a hash, unlike a nonce, stays valid on a static server). Run after every
// `trunk build` (scripts/serve.sh, scripts/test.sh); `trunk serve --dev` pages have none.
import { createHash } from 'node:crypto';
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';

const dist = process.argv[2];
if (!dist) {
  console.error('usage: node scripts/csp.mjs <dist directory>');
  process.exit(2);
}
const file = join(dist, 'index.html');
const html = readFileSync(file, 'utf8');
if (html.includes('http-equiv="Content-Security-Policy"')) {
  console.error(`${file} has a Content-Security-Policy already`);
  process.exit(1);
}
const hashes = [...html.matchAll(/<script(?![^>]*\bsrc=)[^>]*>([\s\S]*?)<\/script>/g)].map(
  (m) => `'sha256-${createHash('sha256').update(m[1], 'utf8').digest('base64')}'`,
);
const policy = [
  "default-src 'none'",
  `script-src 'self' 'wasm-unsafe-eval' ${hashes.join(' ')}`.trim(),
  // the wasm itself and ?exercise= files beside the page
  "connect-src 'self'",
  "style-src 'self'",
  // style attributes only (no <style> elements): plotters measures text with a styled span
  "style-src-attr 'unsafe-inline'",
  // PNG exports are data: URLs, CSV and SVG exports blob: URLs
  "img-src 'self' data: blob:",
  "base-uri 'none'",
  "form-action 'none'",
  "object-src 'none'",
].join('; ');
const charset = /<meta charset="utf-8"\s*\/?>/i;
if (!charset.test(html)) {
  console.error(`${file} has no <meta charset="utf-8"> to put the policy after`);
  process.exit(1);
}
writeFileSync(
  file,
  html.replace(charset, (m) => `${m}\n    <meta http-equiv="Content-Security-Policy" content="${policy}" />`),
);
console.log(`csp.mjs: ${file}: Content-Security-Policy with ${hashes.length} inline script hash(es)`);
