// Library bundle of the embeddable viewer: web/dist/lib/primseg-viewer.js defines
// <primseg-viewer> and exports PrimsegViewer. The wasm module is copied next to it
// (dist/lib/wasm/) by scripts/build-web.sh, where the element looks for it by default.
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';

export default defineConfig({
  root: fileURLToPath(new URL('.', import.meta.url)),
  publicDir: false,
  build: {
    outDir: 'dist/lib',
    emptyOutDir: true,
    chunkSizeWarningLimit: 1200,
    target: 'es2022',
    lib: {
      entry: fileURLToPath(new URL('src/viewer/index.js', import.meta.url)),
      formats: ['es'],
      fileName: () => 'primseg-viewer.js',
    },
  },
  worker: { format: 'es' },
});
