// Shared by the end-to-end tests: a tiny static server for the built app on 127.0.0.1 and
// Debian's Chromium driven by playwright-core (never a downloaded browser).
import fs from 'node:fs';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

import { chromium } from 'playwright-core';

export const repoRoot = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
export const appDir = path.join(repoRoot, 'web', 'dist', 'app');

const MIME = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json',
  '.wasm': 'application/wasm',
  '.md': 'text/markdown; charset=utf-8',
};

/** Serves `root` on 127.0.0.1 at a free port. Returns {url, close}. */
export async function serveStatic(root) {
  const server = http.createServer((request, response) => {
    const pathname = decodeURIComponent(new URL(request.url, 'http://127.0.0.1').pathname);
    const file = path.normalize(path.join(root, pathname === '/' ? 'index.html' : pathname));
    if (!file.startsWith(root) || !fs.existsSync(file) || !fs.statSync(file).isFile()) {
      response.writeHead(404).end('not found');
      return;
    }
    response.writeHead(200, {
      'content-type': MIME[path.extname(file).toLowerCase()] || 'application/octet-stream',
    });
    fs.createReadStream(file).pipe(response);
  });
  await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
  const { port } = server.address();
  return {
    url: `http://127.0.0.1:${port}/`,
    close: () => new Promise((resolve) => server.close(resolve)),
  };
}

const CHROMIUM = process.env.PRIMSEG_CHROMIUM || '/usr/bin/chromium';

/** Headless Chromium with a fresh profile. Returns {browser, close}. */
export async function launchBrowser() {
  if (!fs.existsSync(CHROMIUM)) {
    throw new Error(`${CHROMIUM} not found: install Debian's chromium (scripts/setup.sh does)`);
  }
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'primseg-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM,
    headless: true,
    acceptDownloads: true,
    viewport: { width: 1280, height: 800 },
    args: [
      '--headless',
      '--no-sandbox',
      '--disable-gpu',
      '--disable-quic',
      '--disable-background-networking',
      '--disable-component-update',
      '--disable-sync',
      '--no-first-run',
      // WebGL through SwiftShader, since there is no GPU.
      '--use-gl=angle',
      '--use-angle=swiftshader',
      '--enable-unsafe-swiftshader',
    ],
  });
  return {
    context,
    close: async () => {
      await context.close();
      fs.rmSync(profile, { recursive: true, force: true });
    },
  };
}

/** Pixel statistics of the viewer's canvas: how many distinct colours and how far from the background. */
export async function canvasStatistics(page) {
  return page.evaluate(() => {
    const canvas = document.querySelector('canvas.primseg-canvas');
    const copy = document.createElement('canvas');
    copy.width = 200;
    copy.height = Math.max(1, Math.round((200 * canvas.height) / canvas.width));
    const context = copy.getContext('2d');
    context.drawImage(canvas, 0, 0, copy.width, copy.height);
    const { data } = context.getImageData(0, 0, copy.width, copy.height);
    const background = [data[0], data[1], data[2]];
    const colours = new Set();
    let differing = 0;
    let bluish = 0;
    let reddish = 0;
    for (let i = 0; i < data.length; i += 4) {
      const [r, g, b] = [data[i], data[i + 1], data[i + 2]];
      colours.add(((r >> 3) << 10) | ((g >> 3) << 5) | (b >> 3));
      const d =
        Math.abs(r - background[0]) + Math.abs(g - background[1]) + Math.abs(b - background[2]);
      if (d > 30) differing++;
      if (b > r + 60 && b > g) bluish++;
      if (r > b + 60 && r > g + 30) reddish++;
    }
    const pixels = data.length / 4;
    return {
      distinctColours: colours.size,
      nonBackgroundFraction: differing / pixels,
      bluishFraction: bluish / pixels,
      reddishFraction: reddish / pixels,
    };
  });
}
