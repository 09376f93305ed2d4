// Thin JS wrapper over the embind module (wasm/bindings.cpp): validates what goes in, turns the
// `{error: {code, message}}` values that the bindings return into a typed PrimsegError, and frees
// the C++ session when asked. Works the same in a page, a worker and node.

/** An error reported by the primseg core; `code` is the core's stable code name. */
export class PrimsegError extends Error {
  constructor(code, message) {
    super(message);
    this.name = 'PrimsegError';
    this.code = code;
  }
}

const STOP_RULES = ['automatic', 'clusters', 'error'];
const PRIMITIVE_TYPES = ['plane', 'cylinder', 'sphere', 'cone'];

function unwrap(result) {
  if (result && typeof result === 'object' && result.error && !ArrayBuffer.isView(result)) {
    throw new PrimsegError(result.error.code, result.error.message);
  }
  return result;
}

function asBytes(bytes) {
  if (bytes instanceof Uint8Array) return bytes;
  if (bytes instanceof ArrayBuffer) return new Uint8Array(bytes);
  if (ArrayBuffer.isView(bytes)) {
    return new Uint8Array(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  }
  throw new PrimsegError('invalid_option', 'mesh bytes must be a Uint8Array or an ArrayBuffer');
}

/**
 * Checks and normalises segmentation options before they cross into wasm, so that a wrong type
 * becomes a PrimsegError here rather than an embind binding error.
 * @param {{stop?: string, clusterCount?: number, maxError?: number, types?: string[],
 *          smoothness?: boolean, refineBoundaries?: boolean}} [options]
 */
export function normalizeOptions(options = {}) {
  const result = {};
  const fail = (message) => {
    throw new PrimsegError('invalid_option', message);
  };
  if (options.stop !== undefined) {
    if (!STOP_RULES.includes(options.stop))
      fail(`option stop: '${options.stop}' is not one of ${STOP_RULES.join(', ')}`);
    result.stop = options.stop;
  }
  if (options.clusterCount !== undefined) {
    if (!Number.isInteger(options.clusterCount) || options.clusterCount < 1)
      fail('option clusterCount: must be a whole number >= 1');
    result.clusterCount = options.clusterCount;
  }
  if (options.maxError !== undefined) {
    if (typeof options.maxError !== 'number' || !Number.isFinite(options.maxError))
      fail('option maxError: must be a finite number');
    result.maxError = options.maxError;
  }
  if (options.types !== undefined) {
    if (!Array.isArray(options.types)) fail('option types: must be an array of type names');
    for (const type of options.types) {
      if (!PRIMITIVE_TYPES.includes(type))
        fail(`option types: '${type}' is not one of ${PRIMITIVE_TYPES.join(', ')}`);
    }
    result.types = [...options.types];
  }
  for (const key of ['smoothness', 'refineBoundaries']) {
    if (options[key] !== undefined) {
      if (typeof options[key] !== 'boolean') fail(`option ${key}: must be true or false`);
      result[key] = options[key];
    }
  }
  return result;
}

/** One mesh and its merge tree inside the wasm heap. Call `delete()` when done. */
export class PrimsegSession {
  constructor(module) {
    this._session = new module.Session();
  }

  /**
   * Parses and welds a mesh file. On failure the previously loaded mesh stays.
   * @param {Uint8Array|ArrayBuffer} bytes file contents
   * @param {string} fileName its extension (.stl/.obj/.off) picks the format
   * @returns mesh info with `positions` (Float32Array) and `indices` (Uint32Array)
   */
  loadMesh(bytes, fileName, { weldTolerance = 0 } = {}) {
    if (typeof fileName !== 'string')
      throw new PrimsegError('invalid_option', 'fileName must be a string');
    return unwrap(this._session.loadMesh(asBytes(bytes), fileName, Number(weldTolerance) || 0));
  }

  /**
   * Clusters the loaded mesh. `onProgress(fraction)` may return false to cancel (code 'cancelled').
   * @returns segmentation (faceLabels Uint32Array, vertexError Float32Array, clusters) + tree
   */
  segment(options = {}, onProgress = undefined) {
    if (onProgress !== undefined && typeof onProgress !== 'function') {
      throw new PrimsegError('invalid_option', 'onProgress must be a function');
    }
    return unwrap(this._session.segment(normalizeOptions(options), onProgress));
  }

  /** Re-cuts the merge tree at `clusterCount` clusters without re-clustering. */
  cutAt(clusterCount) {
    if (!Number.isInteger(clusterCount) || clusterCount < 1) {
      throw new PrimsegError('invalid_option', 'cutAt: cluster count must be a whole number >= 1');
    }
    return unwrap(this._session.cutAt(clusterCount));
  }

  /** Cluster count the stop rule in `options` picks on the current tree. */
  clusterCountForOptions(options) {
    return unwrap(this._session.clusterCountForOptions(normalizeOptions(options)));
  }

  /** The current result in the CLI's JSON schema, as a string. */
  resultJson() {
    return unwrap(this._session.resultJson());
  }

  /** The mesh coloured by cluster as binary PLY bytes. */
  coloredPly() {
    return unwrap(this._session.coloredPly());
  }

  delete() {
    if (this._session) {
      this._session.delete();
      this._session = null;
    }
  }
}

/**
 * Instantiates the wasm module.
 * @param {Function} createModule the default export of primseg_wasm.js
 * @param {{wasmBinary?: ArrayBuffer|Uint8Array, locateFile?: Function}} [moduleOptions]
 *   node must pass `wasmBinary`; a page may pass `locateFile` to say where the .wasm is served
 */
export async function loadPrimseg(createModule, moduleOptions = {}) {
  const module = await createModule(moduleOptions);
  return {
    module,
    version: module.version(),
    createSession: () => new PrimsegSession(module),
  };
}
