// Main-thread side of the worker protocol (see ../worker.js): request ids, transferred buffers,
// progress routing, and cancel by terminating the worker (the wasm call is synchronous, so the
// worker could not read a cancel message while it runs).
import { PrimsegError } from '../primseg/primseg.js';

function defaultCreateWorker() {
  return new Worker(new URL('../worker.js', import.meta.url), { type: 'module' });
}

export class SegmentationClient {
  /**
   * @param {{wasmUrl: string, createWorker?: () => Worker}} options
   *   wasmUrl: absolute URL of primseg_wasm.js (its .wasm sits next to it)
   */
  constructor({ wasmUrl, createWorker = defaultCreateWorker }) {
    this.wasmUrl = new URL(
      wasmUrl,
      globalThis.location ? globalThis.location.href : undefined,
    ).href;
    this.createWorker = createWorker;
    this.worker = null;
    this.ready = null;
    this.nextId = 1;
    this.pending = new Map();
    /** What the worker's session holds a finished result for: {fileName, bytes, options} or null. */
    this.heldFile = null;
    this.runningClustering = 0;
  }

  get busy() {
    return this.runningClustering > 0;
  }

  _spawn() {
    const worker = this.createWorker();
    this.worker = worker;
    worker.onmessage = (event) => this._receive(event.data);
    worker.onerror = (event) => {
      event.preventDefault();
      this._failAll(
        new PrimsegError('worker_error', event.message || 'the segmentation worker failed'),
      );
      this._discardWorker();
    };
    this.ready = this._send({ type: 'init', wasmUrl: this.wasmUrl });
    return this.ready;
  }

  _discardWorker() {
    if (this.worker) this.worker.terminate();
    this.worker = null;
    this.ready = null;
    this.heldFile = null;
  }

  _failAll(error) {
    const pending = [...this.pending.values()];
    this.pending.clear();
    this.runningClustering = 0;
    for (const request of pending) request.reject(error);
  }

  _receive(message) {
    const request = this.pending.get(message.id);
    if (!request) return;
    switch (message.type) {
      case 'progress':
        if (request.onProgress) request.onProgress(message.fraction);
        return;
      case 'mesh':
        if (request.onMesh) request.onMesh(message.mesh);
        return;
      case 'error':
        this.pending.delete(message.id);
        request.reject(new PrimsegError(message.code, message.message));
        return;
      default:
        this.pending.delete(message.id);
        request.resolve(message);
    }
  }

  _send(message, transfer = [], handlers = {}) {
    const id = this.nextId++;
    return new Promise((resolve, reject) => {
      this.pending.set(id, { resolve, reject, ...handlers });
      this.worker.postMessage({ ...message, id }, transfer);
    });
  }

  async _request(message, transfer, handlers) {
    if (!this.worker) this._spawn();
    const worker = this.worker;
    await this.ready;
    if (worker !== this.worker) throw new PrimsegError('cancelled', 'cancelled');
    return this._send(message, transfer, handlers);
  }

  async _cluster(message, transfer, handlers) {
    this.runningClustering++;
    try {
      return await this._request(message, transfer, handlers);
    } finally {
      this.runningClustering = Math.max(0, this.runningClustering - 1);
    }
  }

  /**
   * Loads a file into a worker and segments it. A clustering already running is cancelled first.
   * @param {string} fileName
   * @param {ArrayBuffer} bytes kept by the caller: a copy is transferred
   * @param {object} options segmentation options (see primseg.js normalizeOptions)
   * @param {{onMesh?: Function, onProgress?: Function}} handlers
   */
  async load(fileName, bytes, options, { onMesh, onProgress } = {}) {
    if (this.busy) this.cancel();
    const copy = bytes.slice(0);
    const file = { fileName, bytes, options };
    const answer = await this._cluster({ type: 'load', fileName, bytes: copy, options }, [copy], {
      onMesh: (mesh) => {
        // The session's old mesh and result are gone from here on.
        this.heldFile = null;
        if (onMesh) onMesh(mesh);
      },
      onProgress,
    });
    this.heldFile = file;
    return answer.result;
  }

  /** Re-clusters the file the worker holds with new options. */
  async segment(options, { onProgress } = {}) {
    if (this.busy) this.cancel();
    const held = this.heldFile;
    if (!held) throw new PrimsegError('no_mesh', 'no mesh is loaded in the worker');
    this.heldFile = null;
    const answer = await this._cluster({ type: 'segment', options }, [], { onProgress });
    this.heldFile = { ...held, options };
    return answer.result;
  }

  /** Re-cuts the held merge tree at `clusterCount` clusters. */
  async cut(clusterCount) {
    return (await this._request({ type: 'cut', clusterCount })).result;
  }

  /** Cluster count that a stop rule picks on the held tree. */
  async countFor(options) {
    return (await this._request({ type: 'countFor', options })).clusterCount;
  }

  /** 'json' → string in the CLI's schema; 'ply' → Uint8Array. */
  async export(format) {
    return (await this._request({ type: 'export', format })).data;
  }

  /** Stops whatever runs: terminates the worker; pending requests reject with code 'cancelled'. */
  cancel() {
    if (!this.worker) return;
    this._discardWorker();
    this._failAll(new PrimsegError('cancelled', 'segmentation cancelled'));
  }

  dispose() {
    this.cancel();
  }
}
