// Loads the built wasm module (web/public/wasm/, made by scripts/build-wasm.sh) under node.
// Emscripten 3.1.6's ES-module output looks for CommonJS `require` and `__dirname` when it runs
// under node, and would `fetch` a file path for the .wasm: hand it both and the bytes.
import fs from 'node:fs';
import { createRequire } from 'node:module';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

export const repoRoot = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
export const wasmDir = path.join(repoRoot, 'web', 'public', 'wasm');

export async function loadWasm() {
  const jsPath = path.join(wasmDir, 'primseg_wasm.js');
  const wasmPath = path.join(wasmDir, 'primseg_wasm.wasm');
  if (!fs.existsSync(jsPath) || !fs.existsSync(wasmPath)) {
    throw new Error(`no wasm build in ${wasmDir}: run scripts/build-wasm.sh`);
  }
  globalThis.require ??= createRequire(import.meta.url);
  globalThis.__dirname ??= wasmDir;
  const { default: createModule } = await import(pathToFileURL(jsPath).href);
  const { loadPrimseg } = await import(
    pathToFileURL(path.join(repoRoot, 'web', 'src', 'primseg', 'primseg.js')).href
  );
  return loadPrimseg(createModule, { wasmBinary: fs.readFileSync(wasmPath) });
}
