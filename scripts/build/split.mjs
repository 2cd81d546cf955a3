// The page's wasm, finished: `finishWasm(dist)`, called by scripts/postbuild.mjs first.
//
// Trunk builds the page (www/index.html) with wasm-opt off. A build with the `split`
// feature (scripts/serve.sh, scripts/test.sh: `trunk build --release --features split`)
// marks the parts loaded when first shown (src/ui/lazy.rs); Trunk's wasm-bindgen has
// then left them unlinked (the page would not start), so here, from cargo's own output
// (linked with --emit-relocs, build.rs), as cargo-leptos does for `--split`:
//   1. wasm-split-cli (crate wasm_split_cli_support, scripts/tools.sh) cuts it into the
//      main module, one module per part (`split_<part>.wasm`) and modules of code several
//      parts share (`chunk_<n>.wasm`), and writes `__wasm_split.js`, which fetches and
//      instantiates them, beside the page's module (URLs relative to it: any sub-path);
//   2. wasm-bindgen makes the main module's JS, keeping the linker's exports the parts
//      need (`--keep-lld-exports`: the memory, the function table, the stack pointer);
//   3. wasm-opt -Oz --enable-simd (www/index.html's former flags; SIMD128, see
//      .cargo/config.toml) on every module.
// Without the feature only step 3, on Trunk's module. Either way the files get names
// with their content's hash (as Trunk's: the service worker keeps them cache-first),
// and index.html names them with their SRI hashes.
import { execFileSync } from 'node:child_process';
import { createHash } from 'node:crypto';
import { copyFileSync, existsSync, mkdirSync, mkdtempSync, readdirSync, readFileSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const WASM_OPT = ['-Oz', '--enable-simd'];
const LOADER = '__wasm_split.js';

function fail(message) {
  console.error(`postbuild.mjs: ${message}`);
  process.exit(1);
}

const hash16 = (data) => createHash('sha256').update(data).digest('hex').slice(0, 16);
const sri = (data) => `sha384-${createHash('sha384').update(data).digest('base64')}`;

function run(tool, args) {
  try {
    execFileSync(tool, args, { stdio: ['ignore', 'inherit', 'inherit'] });
  } catch (error) {
    fail(`${tool} ${args.join(' ')} failed (${error.message}); scripts/tools.sh installs it`);
  }
}

function optimize(file) {
  const started = Date.now();
  run('wasm-opt', [...WASM_OPT, file, '-o', file]);
  console.log(`postbuild.mjs: wasm-opt ${WASM_OPT.join(' ')} ${file.split('/').pop()}: ${statSync(file).size} B (${((Date.now() - started) / 1000).toFixed(0)} s)`);
}

/**
 * The loader, made to take the modules index.html's body script compiled early
 * (`window.__chainlabEarly`, by file name) for `files`, instead of fetching them; a
 * module that did not come is fetched as before.
 */
function loaderTakingEarly(loader, files) {
  const helpers = `
// Modules www/index.html fetched and compiled while the page's module came (an
// exercise's reader): each taken once; one that failed is fetched again.
function takeEarly(file) {
    const early = globalThis.__chainlabEarly;
    const compiled = early && early[file];
    if (compiled) delete early[file];
    return compiled;
}
async function instantiateEarly(compiled, url, imports) {
    let module;
    try {
        module = await compiled;
    } catch {
        return WebAssembly.instantiateStreaming(fetch(url), imports);
    }
    return { module, instance: await WebAssembly.instantiate(module, imports) };
}
`;
  const anchor = 'function makeLoad(';
  if (!loader.includes(anchor)) fail(`${LOADER} has no ${anchor}`);
  let patched = loader.replace(anchor, `${helpers.trimStart()}${anchor}`);
  for (const file of files) {
    const url = `new URL("./${file}", import.meta.url)`;
    const fetcher = `    const src = fetch(${url});
    src.catch(() => {});
    return async (imports) => (WebAssembly.instantiateStreaming(src, imports));`;
    if (!patched.includes(fetcher)) fail(`${LOADER} does not fetch ${file} as expected`);
    patched = patched.replace(
      fetcher,
      `    const early = takeEarly("${file}");
    const src = early ? undefined : fetch(${url});
    src?.catch(() => {});
    return async (imports) => (early ? instantiateEarly(early, ${url}, imports) : WebAssembly.instantiateStreaming(src, imports));`,
    );
  }
  return patched;
}

/**
 * The files the loader (`__wasm_split.js`) fetches to load `part`: its own and, at any
 * depth, those of the chunks it needs.
 */
export function partFiles(loader, part) {
  const loads = new Map();
  const load = /(?:const (__chunk_\d+)|export const __wasm_split_load_(\w+)) = (?:wrapAsyncCb\()?makeLoad\(\(\) => \{[\s\S]*?new URL\("\.\/([^"]+)"[\s\S]*?\n, \[([^\]]*)\]\)/g;
  for (const m of loader.matchAll(load)) {
    const deps = m[4].split(',').map((d) => d.trim()).filter(Boolean);
    loads.set(m[1] ?? m[2], { file: m[3], deps });
  }
  const files = [];
  const visit = (name) => {
    const found = loads.get(name);
    if (!found) fail(`${LOADER} has no load of ${name}`);
    if (files.includes(found.file)) return;
    files.push(found.file);
    found.deps.forEach(visit);
  };
  visit(part);
  return files;
}

/** The page's wasm finished in `dist`; returns the modules' new names. */
export function finishWasm(dist) {
  const index = join(dist, 'index.html');
  let html = readFileSync(index, 'utf8');
  const named = html.match(/import init, \* as bindings from '\.\/(chainlab-web-[0-9a-f]+)\.js'/);
  if (!named || !html.includes(`'./${named[1]}_bg.wasm'`)) {
    fail(`${index}: Trunk's loader does not name chainlab-web-<hash>.js and its wasm`);
  }
  const old = named[1];
  const oldJs = readFileSync(join(dist, `${old}.js`), 'utf8');
  const split = oldJs.includes('__wasm_split_placeholder__');
  const work = mkdtempSync(join(tmpdir(), 'chainlab-split-'));
  try {
    let js;
    let wasm;
    const parts = [];
    let loader;
    // The exercise reader's files (none without parts).
    let readerFiles = [];
    if (split) {
      const target = process.env.CARGO_TARGET_DIR || join(root, 'target');
      const raw = join(target, 'wasm32-unknown-unknown', 'wasm-release', 'chainlab-web.wasm');
      if (!existsSync(raw)) fail(`no ${raw}: build with \`trunk build --release --features split\``);
      if (statSync(raw).mtimeMs > statSync(join(dist, `${old}_bg.wasm`)).mtimeMs) {
        fail(`${raw} is newer than ${dist}'s wasm: build the page again`);
      }
      const cut = join(work, 'cut');
      run('wasm-split-cli', [raw, cut, '--out-name', 'chainlab-web']);
      run('wasm-bindgen', ['--target=web', '--no-typescript', '--keep-lld-exports', `--out-dir=${join(work, 'bg')}`, '--out-name=chainlab-web', join(cut, 'chainlab-web.wasm')]);
      js = readFileSync(join(work, 'bg', 'chainlab-web.js'), 'utf8');
      wasm = join(work, 'bg', 'chainlab-web_bg.wasm');
      // wasm-bindgen's snippets are Trunk's (the same crate, the same inline JS).
      for (const name of readdirSync(cut).filter((n) => n.endsWith('.wasm') && n !== 'chainlab-web.wasm').sort()) {
        parts.push({ name: name.slice(0, -5), file: join(cut, name) });
      }
      loader = readFileSync(join(cut, LOADER), 'utf8');
      // Kept with their names, before wasm-opt, for scripts/bench-size.mjs: what a first
      // visit fetches (the main module) and each part.
      const names = join(target, 'split-names');
      rmSync(names, { recursive: true, force: true });
      mkdirSync(names, { recursive: true });
      copyFileSync(wasm, join(names, 'chainlab-web_bg.wasm'));
      for (const part of parts) copyFileSync(part.file, join(names, `${part.name}.wasm`));
    } else {
      js = oldJs;
      wasm = join(work, 'chainlab-web_bg.wasm');
      copyFileSync(join(dist, `${old}_bg.wasm`), wasm);
    }
    optimize(wasm);
    for (const part of parts) optimize(part.file);

    // Names with the content's hash. The loader imports the page's module and the
    // module the loader: the loader's name hashes its text without the module's name,
    // and the module's text, so that either changing renames both.
    const names = {};
    for (const part of parts) {
      const bytes = readFileSync(part.file);
      part.hashed = `${part.name}-${hash16(bytes)}.wasm`;
      names[part.name] = part.hashed;
    }
    const wasmBytes = readFileSync(wasm);
    const base = (text) => `chainlab-web-${hash16(text + hash16(wasmBytes))}`;
    let loaderName;
    if (split) {
      for (const part of parts) {
        const quoted = `"./${part.name}.wasm"`;
        if (!loader.includes(quoted)) fail(`${LOADER} does not fetch ${quoted}`);
        loader = loader.replaceAll(quoted, `"./${part.hashed}"`);
      }
      readerFiles = partFiles(loader, 'reader_part');
      loader = loaderTakingEarly(loader, readerFiles);
      const mainImport = 'from "./chainlab-web.js"';
      if (!loader.includes(mainImport)) fail(`${LOADER} does not import ./chainlab-web.js`);
      loaderName = `__wasm_split-${hash16(loader + js)}.js`;
      // The module's import of the loader (the wasm's import module stays "./__wasm_split.js").
      // (once per part: `import * as importN from "./__wasm_split.js"`).
      const imports = /from ['"]\.\/__wasm_split\.js['"]/g;
      if (!imports.test(js)) fail(`the page's module does not import ${LOADER}`);
      js = js.replace(imports, `from './${loaderName}'`);
      const name = base(js);
      loader = loader.replace(mainImport, `from "./${name}.js"`);
      js = { name, text: js };
    } else {
      js = { name: base(js), text: js };
    }

    // Into dist, in place of Trunk's files.
    rmSync(join(dist, `${old}.js`));
    rmSync(join(dist, `${old}_bg.wasm`));
    writeFileSync(join(dist, `${js.name}.js`), js.text);
    copyFileSync(wasm, join(dist, `${js.name}_bg.wasm`));
    for (const part of parts) copyFileSync(part.file, join(dist, part.hashed));
    if (split) writeFileSync(join(dist, loaderName), loader);

    // index.html: the new names, their SRI hashes, and the loader preloaded with the
    // module (it imports it at once; the parts are fetched when shown, never here).
    html = html.replaceAll(`./${old}.js`, `./${js.name}.js`).replaceAll(`./${old}_bg.wasm`, `./${js.name}_bg.wasm`);
    const integrity = (href, bytes) => {
      const link = new RegExp(`(<link [^>]*href="\\./${href.replace(/[.]/g, '\\.')}"[^>]*integrity=")[^"]*(")`);
      if (!link.test(html)) fail(`${index} has no preload link with an integrity for ${href}`);
      html = html.replace(link, `$1${sri(bytes)}$2`);
    };
    integrity(`${js.name}.js`, Buffer.from(js.text));
    integrity(`${js.name}_bg.wasm`, wasmBytes);
    if (split) {
      const modulePreload = new RegExp(`<link rel="modulepreload" href="\\./${js.name}\\.js"[^>]*>`);
      html = html.replace(
        modulePreload,
        (m) => `${m}<link rel="modulepreload" href="./${loaderName}" crossorigin="anonymous" integrity="${sri(Buffer.from(loader))}">`,
      );
    }
    // The exercise reader's files, fetched and compiled by index.html's body script on
    // an exercise's address (the page waits for the reader before it mounts).
    const marker = "[/* the reader part's files */]";
    if (!html.includes(marker)) fail(`${index} has no ${marker} to fill`);
    html = html.replace(marker, JSON.stringify(readerFiles));
    writeFileSync(index, html);
    const sizes = [`${js.name}_bg.wasm ${wasmBytes.length} B`, ...parts.map((p) => `${p.hashed} ${statSync(p.file).size} B`)];
    console.log(`postbuild.mjs: the page's wasm${split ? `, split by ${loaderName}` : ''}: ${sizes.join(', ')}`);
    return { module: `${js.name}.js`, wasm: `${js.name}_bg.wasm`, loader: loaderName, parts: parts.map((p) => p.hashed) };
  } finally {
    rmSync(work, { recursive: true, force: true });
  }
}
