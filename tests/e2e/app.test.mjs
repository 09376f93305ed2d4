// End-to-end: the built web app in Debian's Chromium. Run `scripts/build-web.sh` first
// (`npm run test:e2e` does).
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { after, before, test } from 'node:test';

import { appDir, canvasStatistics, launchBrowser, repoRoot, serveStatic } from './harness.mjs';

const samples = path.join(repoRoot, 'web', 'public', 'samples');
const screenshots = path.join(repoRoot, 'test-results', 'e2e');
const TIMEOUT = 90_000;

let server;
let browser;
let page;
const pageErrors = [];

async function waitForReady(predicateText) {
  await page.waitForFunction(
    (text) =>
      document.body.dataset.state === 'ready' &&
      document.querySelector('#status').textContent.includes(text),
    predicateText,
    { timeout: TIMEOUT },
  );
}

async function clusterCount() {
  return Number(await page.locator('[data-testid=cluster-count]').textContent());
}

async function screenshot(name) {
  fs.mkdirSync(screenshots, { recursive: true });
  await page.screenshot({ path: path.join(screenshots, `${name}.png`) });
  return canvasStatistics(page);
}

before(async () => {
  assert.ok(
    fs.existsSync(path.join(appDir, 'index.html')),
    `no built app in ${appDir}: run scripts/build-web.sh`,
  );
  assert.ok(
    fs.existsSync(path.join(appDir, 'wasm', 'primseg_wasm.wasm')),
    'the built app has no wasm module',
  );
  server = await serveStatic(appDir);
  browser = await launchBrowser();
  page = await browser.context.newPage();
  page.on('pageerror', (error) => pageErrors.push(error.message));
  await page.goto(`${server.url}index.html?sample=samples/cgal/joint.off`);
});

after(async () => {
  if (browser) await browser.close();
  if (server) await server.close();
});

test('the page opens with the sample segmented, clusters listed and drawn', async () => {
  await waitForReady('joint.off');
  const count = await clusterCount();
  assert.ok(count >= 2, `cluster count ${count}`);
  assert.equal(await page.locator('[data-testid=cluster-list] tbody tr').count(), count);
  const stats = await screenshot('01-joint');
  assert.ok(stats.nonBackgroundFraction > 0.05, `canvas looks blank: ${JSON.stringify(stats)}`);
  assert.ok(stats.distinctColours > 20, `too few colours: ${JSON.stringify(stats)}`);
});

test('a file given to the file input is segmented, with progress shown', async () => {
  await page.setInputFiles('[data-testid=file-input]', path.join(samples, 'cgal', 'fandisk.off'));
  await page.waitForFunction(() => document.body.dataset.state === 'busy', null, {
    timeout: TIMEOUT,
  });
  await waitForReady('fandisk.off');
  assert.ok(await page.locator('[data-testid=progress]').isHidden());
  const count = await clusterCount();
  assert.ok(count >= 10, `fandisk gave ${count} clusters`);
  assert.equal(await page.locator('[data-testid=cluster-list] tbody tr').count(), count);
  const types = await page.locator('[data-testid=cluster-list] tbody td.type').allTextContents();
  assert.ok(types.includes('plane'), `types ${[...new Set(types)]}`);
  const stats = await screenshot('02-fandisk');
  assert.ok(stats.nonBackgroundFraction > 0.05, JSON.stringify(stats));
});

test('a synthetic drop of an STL file is segmented', async () => {
  const bytes = fs
    .readFileSync(path.join(samples, 'trimesh', 'featuretype.STL'))
    .toString('base64');
  await page.evaluate((base64) => {
    const binary = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
    const transfer = new DataTransfer();
    transfer.items.add(new File([binary], 'featuretype.STL', { type: 'model/stl' }));
    for (const type of ['dragenter', 'dragover', 'drop']) {
      document.body.dispatchEvent(
        new DragEvent(type, { dataTransfer: transfer, bubbles: true, cancelable: true }),
      );
    }
  }, bytes);
  await waitForReady('featuretype.STL');
  assert.ok((await clusterCount()) >= 5);
  assert.ok(await page.locator('#drop-overlay').isHidden());
});

test('the slider re-cuts the merge tree and the list follows', async () => {
  const before = await clusterCount();
  const slider = page.locator('[data-testid=cluster-slider]');
  const min = Number(await slider.getAttribute('min'));
  const target = Math.max(min, Math.floor(before / 2));
  assert.notEqual(target, before, 'the slider has no room to move');
  await slider.evaluate((input, value) => {
    input.value = String(value);
    input.dispatchEvent(new Event('input', { bubbles: true }));
  }, target);
  await page.waitForFunction(
    (value) => document.body.dataset.clusterCount === String(value),
    target,
    { timeout: TIMEOUT },
  );
  assert.equal(await clusterCount(), target);
  assert.equal(await page.locator('[data-testid=cluster-list] tbody tr').count(), target);
  assert.match(await page.locator('#status').textContent(), /re-cut in/);
});

test('clicking a cluster in the list selects it', async () => {
  await page.locator('[data-testid=cluster-list] tbody tr').nth(1).click();
  await page.waitForSelector('[data-testid=cluster-list] tbody tr.selected');
  assert.match(await page.locator('[data-testid=selection]').textContent(), /#1 /);
  await page.locator('[data-testid=cluster-list] tbody tr').nth(1).click();
  assert.equal(await page.locator('[data-testid=cluster-list] tbody tr.selected').count(), 0);
});

test('clicking on the mesh selects the cluster under the pointer', async () => {
  const box = await page.locator('canvas.primseg-canvas').boundingBox();
  // Try a few points around the centre until one hits the mesh.
  let selected = null;
  for (const [fx, fy] of [
    [0.5, 0.5],
    [0.45, 0.55],
    [0.55, 0.45],
    [0.5, 0.4],
    [0.4, 0.5],
  ]) {
    await page.mouse.click(box.x + box.width * fx, box.y + box.height * fy);
    selected = await page.evaluate(() => window.primsegViewer.selected);
    if (selected !== null) break;
  }
  assert.notEqual(selected, null, 'no click on the canvas hit the mesh');
  assert.equal(
    await page
      .locator('[data-testid=cluster-list] tbody tr.selected')
      .getAttribute('data-cluster-id'),
    String(selected),
  );
  await page.locator('[data-testid=cluster-list] tbody tr.selected').click();
  assert.equal(await page.evaluate(() => window.primsegViewer.selected), null);
});

test('the error view colours the mesh blue to red and shows a legend', async () => {
  const clusterStats = await canvasStatistics(page);
  await page.locator('[data-testid=view-error]').check();
  await page.waitForSelector('[data-testid=legend]:not([hidden])');
  await page.waitForTimeout(300);
  const stats = await screenshot('03-error-view');
  assert.ok(stats.nonBackgroundFraction > 0.05, JSON.stringify(stats));
  assert.ok(stats.bluishFraction > 0.01, `no blue in the error view: ${JSON.stringify(stats)}`);
  assert.notDeepEqual(stats, clusterStats);
  assert.match(await page.locator('[data-testid=legend]').textContent(), /% of diagonal/);
  await page.locator('[data-testid=view-clusters]').check();
  assert.ok(await page.locator('[data-testid=legend]').isHidden());
});

test('JSON export has the CLI schema and matches the page', async () => {
  const [download] = await Promise.all([
    page.waitForEvent('download'),
    page.locator('[data-testid=export-json]').click(),
  ]);
  const result = JSON.parse(fs.readFileSync(await download.path(), 'utf8'));
  assert.equal(result.input.file, 'featuretype.STL');
  assert.equal(result.face_labels.length, result.input.faces);
  assert.equal(result.clusters.length, await clusterCount());
  for (const key of ['version', 'bbox_diagonal', 'options', 'stats', 'timing'])
    assert.ok(key in result, key);
  const max = Math.max(...result.face_labels);
  assert.equal(max, result.clusters.length - 1);

  const [plyDownload] = await Promise.all([
    page.waitForEvent('download'),
    page.locator('[data-testid=export-ply]').click(),
  ]);
  const ply = fs.readFileSync(await plyDownload.path());
  assert.equal(ply.subarray(0, 4).toString(), 'ply\n');
  assert.match(
    ply.subarray(0, 400).toString('latin1'),
    new RegExp(`element face ${result.input.faces}`),
  );
});

test('a broken file shows the core error and keeps the previous model', async () => {
  const countBefore = await clusterCount();
  const statsBefore = await canvasStatistics(page);
  // A binary STL whose header promises 1000 triangles but holds none.
  const header = Buffer.alloc(84);
  header.writeUInt32LE(1000, 80);
  await page.setInputFiles('[data-testid=file-input]', {
    name: 'broken.stl',
    mimeType: 'model/stl',
    buffer: header,
  });
  await page.waitForSelector('[data-testid=error-message]:not([hidden])', { timeout: TIMEOUT });
  const message = await page.locator('[data-testid=error-message]').textContent();
  assert.match(message, /broken\.stl/);
  assert.equal(await clusterCount(), countBefore);
  assert.match(await page.locator('#status').textContent(), /featuretype\.STL is still shown/);
  const stats = await screenshot('04-broken-file');
  assert.ok(
    stats.nonBackgroundFraction > 0.05,
    `the previous model vanished: ${JSON.stringify(stats)}`,
  );
  assert.ok(Math.abs(stats.nonBackgroundFraction - statsBefore.nonBackgroundFraction) < 0.02);
  // The tree of the previous model still answers the slider.
  const slider = page.locator('[data-testid=cluster-slider]');
  const target = countBefore + 1;
  await slider.evaluate((input, value) => {
    input.value = String(value);
    input.dispatchEvent(new Event('input', { bubbles: true }));
  }, target);
  await page.waitForFunction(
    (value) => document.body.dataset.clusterCount === String(value),
    target,
    { timeout: TIMEOUT },
  );
});

test('a second file mid-run cancels the first; the cancel button stops a run', async () => {
  await page.setInputFiles('[data-testid=file-input]', path.join(samples, 'cgal', 'fandisk.off'));
  await page.waitForFunction(() => document.body.dataset.state === 'busy', null, {
    timeout: TIMEOUT,
  });
  await page.setInputFiles('[data-testid=file-input]', path.join(samples, 'cgal', 'joint.off'));
  await waitForReady('joint.off');
  await page.waitForTimeout(2500);
  assert.match(
    await page.locator('#status').textContent(),
    /joint\.off/,
    'the first run came back after all',
  );

  await page.setInputFiles('[data-testid=file-input]', path.join(samples, 'cgal', 'fandisk.off'));
  // The run takes about a second: click the moment it starts, without waiting for animations.
  await page.waitForFunction(
    () => {
      const progress = document.querySelector('[data-testid=progress]');
      if (progress.hidden) return false;
      document.querySelector('[data-testid=cancel-button]').click();
      return true;
    },
    null,
    { timeout: TIMEOUT, polling: 10 },
  );
  await page.waitForFunction(
    () => /Cancelled/.test(document.querySelector('#status').textContent),
    null,
    { timeout: TIMEOUT },
  );
  assert.ok(await page.locator('[data-testid=progress]').isHidden());
  // Whether the cancel came before or after fandisk's mesh was read decides which model is shown;
  // either way the page still works: segmenting again succeeds in a fresh worker.
  const shown = await page.evaluate(() => window.primsegViewer.model.fileName);
  await page.locator('[data-testid=segment-button]').click();
  await waitForReady(`${shown}:`);
  assert.ok((await clusterCount()) >= 2);
});

test('the embedding page shows <primseg-viewer> with the requested cluster count', async () => {
  const embed = await browser.context.newPage();
  embed.on('pageerror', (error) => pageErrors.push(`embed: ${error.message}`));
  await embed.goto(`${server.url}embed.html`);
  const count = await embed.evaluate(
    () =>
      new Promise((resolve) => {
        const element = document.querySelector('primseg-viewer');
        if (element.viewer && element.viewer.result) resolve(element.viewer.result.clusterCount);
        element.addEventListener('primseg-result', (event) =>
          resolve(event.detail.result.clusterCount),
        );
      }),
  );
  assert.equal(count, 12);
  await embed.waitForTimeout(300);
  const stats = await embed.evaluate(() => {
    const canvas = document.querySelector('primseg-viewer').shadowRoot.querySelector('canvas');
    const copy = document.createElement('canvas');
    copy.width = 160;
    copy.height = 80;
    const context = copy.getContext('2d');
    context.drawImage(canvas, 0, 0, copy.width, copy.height);
    const { data } = context.getImageData(0, 0, copy.width, copy.height);
    const colours = new Set();
    for (let i = 0; i < data.length; i += 4)
      colours.add((data[i] << 16) | (data[i + 1] << 8) | data[i + 2]);
    return colours.size;
  });
  assert.ok(stats > 20, `the embedded canvas looks blank (${stats} colours)`);
  fs.mkdirSync(screenshots, { recursive: true });
  await embed.screenshot({ path: path.join(screenshots, '05-embed.png') });
  await embed.close();
});

test('no uncaught errors on the page', () => {
  assert.deepEqual(pageErrors, []);
});
