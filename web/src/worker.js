// Segmentation worker: owns one wasm PrimsegSession and answers requests from the page.
//
// Protocol (every request carries an `id`; every answer echoes it):
//   page → worker
//     {type: 'init', id, wasmUrl}                       load the wasm module (absolute URL of the .js)
//     {type: 'load', id, fileName, bytes, options}      parse + weld, then segment (bytes transferred)
//     {type: 'segment', id, options}                    re-cluster the loaded mesh
//     {type: 'cut', id, clusterCount}                   re-cut the merge tree (no re-clustering)
//     {type: 'countFor', id, options}                   cluster count a stop rule picks on the tree
//     {type: 'export', id, format: 'json'|'ply'}
//   worker → page
//     {type: 'ready', id, version}
//     {type: 'mesh', id, mesh}                          welded mesh (positions/indices transferred)
//     {type: 'progress', id, fraction}
//     {type: 'result', id, result}                      segmentation (typed arrays transferred)
//     {type: 'count', id, clusterCount}
//     {type: 'exported', id, format, data}
//     {type: 'error', id, code, message}
// Cancelling: the wasm call runs synchronously, so a 'cancel' message could not be read until it
// returned. The page cancels by terminating this worker and starting a fresh one.
import { loadPrimseg, PrimsegError } from './primseg/primseg.js';

let primseg = null;
let session = null;
let queue = Promise.resolve();

function transferablesOf(object) {
  const buffers = [];
  const visit = (value) => {
    if (!value || typeof value !== 'object') return;
    if (ArrayBuffer.isView(value)) {
      buffers.push(value.buffer);
      return;
    }
    for (const key of Object.keys(value)) visit(value[key]);
  };
  visit(object);
  return [...new Set(buffers)];
}

function send(message) {
  self.postMessage(message, transferablesOf(message));
}

function progressReporter(id) {
  let lastSent = -1;
  let lastTime = 0;
  return (fraction) => {
    const now = performance.now();
    // Throttled: a message every ~1 % or 50 ms is plenty for a progress bar.
    if (fraction >= 1 || fraction - lastSent >= 0.01 || now - lastTime > 50) {
      lastSent = fraction;
      lastTime = now;
      self.postMessage({ type: 'progress', id, fraction });
    }
    return true;
  };
}

async function handle(message) {
  const { type, id } = message;
  switch (type) {
    case 'init': {
      const module = await import(/* @vite-ignore */ message.wasmUrl);
      const wasmBinaryUrl = new URL('primseg_wasm.wasm', message.wasmUrl).href;
      const response = await fetch(wasmBinaryUrl);
      if (!response.ok)
        throw new PrimsegError(
          'wasm_unavailable',
          `cannot load ${wasmBinaryUrl} (HTTP ${response.status})`,
        );
      const wasmBinary = await response.arrayBuffer();
      primseg = await loadPrimseg(module.default, { wasmBinary });
      session = primseg.createSession();
      send({ type: 'ready', id, version: primseg.version });
      return;
    }
    case 'load': {
      const mesh = session.loadMesh(new Uint8Array(message.bytes), message.fileName, {
        weldTolerance: message.weldTolerance || 0,
      });
      send({ type: 'mesh', id, mesh });
      const result = session.segment(message.options || {}, progressReporter(id));
      send({ type: 'result', id, result });
      return;
    }
    case 'segment': {
      const result = session.segment(message.options || {}, progressReporter(id));
      send({ type: 'result', id, result });
      return;
    }
    case 'cut': {
      send({ type: 'result', id, result: session.cutAt(message.clusterCount) });
      return;
    }
    case 'countFor': {
      send({ type: 'count', id, clusterCount: session.clusterCountForOptions(message.options) });
      return;
    }
    case 'export': {
      const data = message.format === 'ply' ? session.coloredPly() : session.resultJson();
      send({ type: 'exported', id, format: message.format, data });
      return;
    }
    default:
      throw new PrimsegError('invalid_request', `unknown request type '${type}'`);
  }
}

self.onmessage = (event) => {
  const message = event.data;
  // One request at a time, in order: a request waits for the wasm module to be ready.
  queue = queue.then(async () => {
    try {
      if (message.type !== 'init' && !session) {
        throw new PrimsegError('wasm_unavailable', 'the segmentation module is not loaded');
      }
      await handle(message);
    } catch (error) {
      const code = error instanceof PrimsegError ? error.code : 'internal_error';
      const text = error && error.message ? error.message : String(error);
      self.postMessage({ type: 'error', id: message.id, code, message: text });
    }
  });
};
