// PrimsegViewer: a reusable three.js viewer of a segmented mesh, independent of any page's DOM
// beyond the container it renders into. The segmentation runs in a worker (SegmentationClient).
//
//   const viewer = new PrimsegViewer(container, { wasmUrl });
//   viewer.addEventListener('result', (e) => ...);      // also: loaded, progress, error, cancelled, select, busy
//   await viewer.loadFile(file);                        // or loadUrl(url) / loadBytes(name, arrayBuffer)
//   await viewer.cutAt(12);                             // re-cut the merge tree, no re-clustering
//   viewer.setView({ mode: 'error', wireframe: true, overlays: { plane: false }, axes: true });
//   viewer.select(3); viewer.fitView(); await viewer.exportJson();
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

import { PrimsegError } from '../primseg/primseg.js';
import { fillColors, maxFinite } from './colors.js';
import { buildOverlays, disposeObject, OVERLAY_TYPES } from './overlays.js';
import { SegmentationClient } from './segmentation-client.js';

const DEFAULT_VIEW = {
  mode: 'clusters',
  wireframe: false,
  overlays: { plane: true, cylinder: true, sphere: true, cone: true },
  axes: true,
};

export class PrimsegViewer extends EventTarget {
  /**
   * @param {HTMLElement} container the viewer fills it (a canvas is appended)
   * @param {{wasmUrl: string, client?: SegmentationClient, background?: number}} options
   */
  constructor(container, { wasmUrl, client, background = 0xf3f4f7 } = {}) {
    super();
    this.container = container;
    this.client = client || new SegmentationClient({ wasmUrl });
    this.view = structuredClone(DEFAULT_VIEW);
    this.selected = null;
    /** What is on screen: {fileName, bytes, mesh, options} and its segmentation (or null). */
    this.model = null;
    this.result = null;
    this.generation = 0;

    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(globalThis.devicePixelRatio || 1, 2));
    this.renderer.domElement.classList.add('primseg-canvas');
    container.appendChild(this.renderer.domElement);

    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(background);
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.01, 1000);
    this.camera.position.set(1, 1, 1);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8f99, 1.6));
    const keyLight = new THREE.DirectionalLight(0xffffff, 1.6);
    keyLight.position.set(1, 2, 3);
    this.camera.add(keyLight);
    this.scene.add(this.camera);

    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.enableDamping = true;
    this.controls.addEventListener('change', () => this.requestRender());

    this.meshObject = null;
    this.wireframeObject = null;
    this.overlays = null;
    this._installPicking();

    this._resizeObserver = new ResizeObserver(() => this._resize());
    this._resizeObserver.observe(container);
    this._resize();
    this._renderPending = false;
    this._animate = this._animate.bind(this);
    this._running = true;
    requestAnimationFrame(this._animate);
  }

  // ---- loading and segmentation -------------------------------------------------------------

  /** Loads and segments a File (from a picker or a drop). */
  async loadFile(file, options) {
    return this.loadBytes(file.name, await file.arrayBuffer(), options);
  }

  /** Fetches and segments a URL; the file name for format detection is the URL's last part. */
  async loadUrl(url, options) {
    const response = await fetch(url);
    if (!response.ok) {
      const error = new PrimsegError(
        'file_not_found',
        `cannot fetch ${url} (HTTP ${response.status})`,
      );
      this._emit('error', { code: error.code, message: error.message });
      throw error;
    }
    const name = decodeURIComponent(
      new URL(url, location.href).pathname.split('/').pop() || 'mesh',
    );
    return this.loadBytes(name, await response.arrayBuffer(), options);
  }

  /**
   * Parses, shows and segments a mesh. A run already in progress is cancelled. When the file
   * cannot be read, the error event fires and the previous model stays on screen.
   * @param {string} fileName
   * @param {ArrayBuffer} bytes
   * @param {object} [options] segmentation options (stop, clusterCount, maxError, types, smoothness)
   * @returns {Promise<object|null>} the result, or null when superseded or cancelled
   */
  async loadBytes(fileName, bytes, options = {}) {
    const generation = ++this.generation;
    const candidate = { fileName, bytes, mesh: null, options };
    this._emit('busy', { busy: true, stage: 'loading', fileName });
    try {
      const result = await this.client.load(fileName, bytes, options, {
        onMesh: (mesh) => {
          if (generation !== this.generation) return;
          candidate.mesh = mesh;
          this._showModel(candidate);
          this._emit('loaded', { fileName, mesh });
        },
        onProgress: (fraction) => {
          if (generation === this.generation) this._emit('progress', { fraction, fileName });
        },
      });
      if (generation !== this.generation) return null;
      this._showResult(result);
      return result;
    } catch (error) {
      if (generation === this.generation) this._reportFailure(error, fileName);
      return null;
    } finally {
      if (generation === this.generation) this._emit('busy', { busy: false });
    }
  }

  /** Re-clusters the shown model with new options (cancels a run in progress). */
  async segment(options = {}) {
    if (!this.model) throw new PrimsegError('no_mesh', 'load a mesh first');
    const generation = ++this.generation;
    const model = this.model;
    this._emit('busy', { busy: true, stage: 'segmenting', fileName: model.fileName });
    try {
      let result;
      if (this.client.heldFile && this.client.heldFile.bytes === model.bytes) {
        result = await this.client.segment(options, {
          onProgress: (f) => this._progress(generation, f, model),
        });
      } else {
        // The worker was restarted (cancel) and no longer holds this model: send it again.
        result = await this.client.load(model.fileName, model.bytes, options, {
          onProgress: (f) => this._progress(generation, f, model),
        });
      }
      if (generation !== this.generation) return null;
      model.options = options;
      this._showResult(result);
      return result;
    } catch (error) {
      if (generation === this.generation) this._reportFailure(error, model.fileName);
      return null;
    } finally {
      if (generation === this.generation) this._emit('busy', { busy: false });
    }
  }

  /** Re-cuts the merge tree at `clusterCount` clusters (no re-clustering). */
  async cutAt(clusterCount) {
    if (!this.model || !this.result) throw new PrimsegError('no_result', 'segment a mesh first');
    const model = this.model;
    if (!this.client.heldFile || this.client.heldFile.bytes !== model.bytes) {
      // The worker lost the tree (a cancelled run restarted it): rebuild it once, quietly.
      await this.client.load(model.fileName, model.bytes, model.options);
    }
    const generation = this.generation;
    const result = await this.client.cut(clusterCount);
    if (generation !== this.generation || model !== this.model) return null;
    this._showResult(result, { keepTree: true });
    return result;
  }

  /** Cluster count that an error bound (relative to the diagonal) picks on the current tree. */
  async clusterCountForError(maxError) {
    return this.client.countFor({ stop: 'error', maxError });
  }

  /** Cancels a running segmentation; the model stays shown (unsegmented if it had no result). */
  cancel() {
    if (!this.client.busy) return;
    this.generation++;
    this.client.cancel();
    this._emit('busy', { busy: false });
    this._emit('cancelled', {});
  }

  async exportJson() {
    await this._ensureWorkerHoldsModel();
    return this.client.export('json');
  }

  async exportPly() {
    await this._ensureWorkerHoldsModel();
    return this.client.export('ply');
  }

  async _ensureWorkerHoldsModel() {
    if (!this.model || !this.result) throw new PrimsegError('no_result', 'segment a mesh first');
    if (!this.client.heldFile || this.client.heldFile.bytes !== this.model.bytes) {
      await this.client.load(this.model.fileName, this.model.bytes, this.model.options);
      await this.client.cut(this.result.clusterCount);
    }
  }

  _progress(generation, fraction, model) {
    if (generation === this.generation)
      this._emit('progress', { fraction, fileName: model.fileName });
  }

  _reportFailure(error, fileName) {
    const code = error && error.code ? error.code : 'internal_error';
    if (code === 'cancelled') {
      this._emit('cancelled', { fileName });
      return;
    }
    const message = error && error.message ? error.message : String(error);
    this._emit('error', { code, message, fileName });
  }

  // ---- view ---------------------------------------------------------------------------------

  /**
   * Changes what is drawn. Any subset of:
   * {mode: 'clusters'|'error', wireframe: bool, overlays: {plane, cylinder, sphere, cone: bool}, axes: bool}
   */
  setView(changes = {}) {
    const next = {
      ...this.view,
      ...changes,
      overlays: { ...this.view.overlays, ...(changes.overlays || {}) },
    };
    const recolor = next.mode !== this.view.mode;
    this.view = next;
    if (recolor) this._updateColors();
    this._applyVisibility();
    this.requestRender();
    this._emit('view', { view: structuredClone(this.view) });
  }

  /** Highlights one cluster (null clears). */
  select(clusterId) {
    const id = clusterId === null || clusterId === undefined ? null : Number(clusterId);
    if (id !== null && (!this.result || !(id >= 0 && id < this.result.clusters.length))) return;
    this.selected = id;
    this._updateColors();
    this._applyVisibility();
    this.requestRender();
    this._emit('select', { clusterId: id, cluster: id === null ? null : this.result.clusters[id] });
  }

  /** Frames the whole model. */
  fitView() {
    if (!this.meshObject) return;
    const sphere = this.meshObject.geometry.boundingSphere;
    const radius = sphere.radius || 1;
    const fov = THREE.MathUtils.degToRad(this.camera.fov);
    const distance = (radius / Math.sin(fov / 2)) * 1.05;
    const direction = new THREE.Vector3(1, 0.8, 1.2).normalize();
    this.controls.target.copy(sphere.center);
    this.camera.position.copy(sphere.center).addScaledVector(direction, distance);
    this.camera.near = distance / 100;
    this.camera.far = distance * 10;
    this.camera.updateProjectionMatrix();
    this.controls.update();
    this.requestRender();
  }

  /** Largest per-vertex error of the current result (model units), for the legend. */
  get errorMax() {
    return this.result ? this._errorMax : 0;
  }

  dispose() {
    this._running = false;
    this.client.dispose();
    this._resizeObserver.disconnect();
    this._clearScene();
    this.controls.dispose();
    this.renderer.dispose();
    this.renderer.domElement.remove();
  }

  // ---- scene --------------------------------------------------------------------------------

  _showModel(model) {
    this._clearScene();
    this.model = model;
    this.result = null;
    this.selected = null;
    const { positions, indices } = model.mesh;
    const faceCount = indices.length / 3;
    // Non-indexed so that every face has its own colour and a flat normal.
    const corners = new Float32Array(faceCount * 9);
    for (let c = 0; c < faceCount * 3; c++) {
      const v = indices[c];
      corners[c * 3] = positions[v * 3];
      corners[c * 3 + 1] = positions[v * 3 + 1];
      corners[c * 3 + 2] = positions[v * 3 + 2];
    }
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(corners, 3));
    geometry.setAttribute('color', new THREE.BufferAttribute(new Float32Array(faceCount * 9), 3));
    geometry.computeVertexNormals();
    geometry.computeBoundingSphere();
    const material = new THREE.MeshStandardMaterial({
      vertexColors: true,
      roughness: 0.75,
      metalness: 0.05,
      side: THREE.DoubleSide,
      polygonOffset: true,
      polygonOffsetFactor: 1,
      polygonOffsetUnits: 1,
    });
    this.meshObject = new THREE.Mesh(geometry, material);
    this.meshObject.name = 'primseg-mesh';
    this.scene.add(this.meshObject);

    const indexed = new THREE.BufferGeometry();
    indexed.setAttribute('position', new THREE.BufferAttribute(positions, 3));
    indexed.setIndex(new THREE.BufferAttribute(indices, 1));
    this.wireframeObject = new THREE.LineSegments(
      new THREE.WireframeGeometry(indexed),
      new THREE.LineBasicMaterial({ color: 0x20242c, transparent: true, opacity: 0.35 }),
    );
    indexed.dispose();
    this.scene.add(this.wireframeObject);
    this._updateColors();
    this._applyVisibility();
    this.fitView();
  }

  _showResult(result, { keepTree = false } = {}) {
    if (!this.model || !this.model.mesh) return;
    if (keepTree && this.result && this.result.tree) result.tree = this.result.tree;
    this.result = result;
    this._errorMax = maxFinite(result.vertexError);
    if (this.selected !== null && this.selected >= result.clusters.length) this.selected = null;
    if (this.overlays) {
      this.scene.remove(this.overlays.group);
      disposeObject(this.overlays.group);
    }
    this.overlays = buildOverlays(this.model.mesh, result);
    this.scene.add(this.overlays.group);
    this._updateColors();
    this._applyVisibility();
    this.requestRender();
    this._emit('result', { result, fileName: this.model.fileName, mesh: this.model.mesh });
  }

  _updateColors() {
    if (!this.meshObject) return;
    const attribute = this.meshObject.geometry.getAttribute('color');
    fillColors(attribute.array, this.model.mesh.indices, this.result, {
      mode: this.view.mode,
      selected: this.selected,
      errorMax: this._errorMax || 0,
    });
    attribute.needsUpdate = true;
  }

  _applyVisibility() {
    if (this.wireframeObject) this.wireframeObject.visible = this.view.wireframe;
    if (!this.overlays) return;
    const showOverlays = this.view.mode === 'clusters';
    for (const type of OVERLAY_TYPES) {
      const group = this.overlays.byType[type];
      group.visible = showOverlays && this.view.overlays[type];
      for (const child of group.children) {
        child.visible = this.selected === null || child.userData.clusterId === this.selected;
      }
    }
    this.overlays.axes.visible = this.view.axes;
    for (const line of this.overlays.axes.children) {
      line.visible = this.selected === null || line.userData.clusterId === this.selected;
    }
  }

  _clearScene() {
    for (const key of ['meshObject', 'wireframeObject']) {
      if (this[key]) {
        this.scene.remove(this[key]);
        disposeObject(this[key]);
        this[key] = null;
      }
    }
    if (this.overlays) {
      this.scene.remove(this.overlays.group);
      disposeObject(this.overlays.group);
      this.overlays = null;
    }
  }

  _installPicking() {
    const canvas = this.renderer.domElement;
    const raycaster = new THREE.Raycaster();
    let down = null;
    canvas.addEventListener('pointerdown', (event) => {
      down = { x: event.clientX, y: event.clientY };
    });
    canvas.addEventListener('pointerup', (event) => {
      if (!down || !this.meshObject || !this.result) return;
      const moved = Math.hypot(event.clientX - down.x, event.clientY - down.y);
      down = null;
      if (moved > 4) return; // that was an orbit drag, not a click
      const rect = canvas.getBoundingClientRect();
      const pointer = new THREE.Vector2(
        ((event.clientX - rect.left) / rect.width) * 2 - 1,
        -((event.clientY - rect.top) / rect.height) * 2 + 1,
      );
      raycaster.setFromCamera(pointer, this.camera);
      const hit = raycaster.intersectObject(this.meshObject, false)[0];
      if (!hit) {
        this.select(null);
        return;
      }
      const label = this.result.faceLabels[hit.faceIndex];
      this.select(label === this.selected ? null : label);
    });
  }

  _resize() {
    const width = Math.max(1, this.container.clientWidth);
    const height = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.requestRender();
  }

  requestRender() {
    this._renderPending = true;
  }

  _animate() {
    if (!this._running) return;
    requestAnimationFrame(this._animate);
    const moved = this.controls.update();
    if (moved || this._renderPending) {
      this._renderPending = false;
      this.renderer.render(this.scene, this.camera);
    }
  }

  _emit(type, detail) {
    this.dispatchEvent(new CustomEvent(type, { detail }));
  }
}
