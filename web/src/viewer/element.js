// <primseg-viewer>: the viewer as a custom element for documentation pages.
//   <primseg-viewer src="part.stl" clusters="12" view="clusters" wireframe wasm-url="..."></primseg-viewer>
// Attributes: src (mesh URL), clusters (a count, or "auto"), types ("plane,cylinder"),
// view ("clusters" | "error"), wireframe, no-overlays, wasm-url (primseg_wasm.js; by default
// ./wasm/primseg_wasm.js next to this bundle). The PrimsegViewer is `element.viewer`.
import { PrimsegViewer } from './viewer.js';

const TEMPLATE = `
<style>
  :host { display: block; position: relative; width: 100%; height: 360px; font: 13px system-ui, sans-serif; }
  .stage { position: absolute; inset: 0; }
  .stage canvas { width: 100%; height: 100%; display: block; }
  .status { position: absolute; left: 8px; bottom: 8px; padding: 3px 8px; border-radius: 4px;
            background: rgba(255,255,255,.85); color: #222; pointer-events: none; }
  .status.error { color: #a11; }
  .status:empty { display: none; }
</style>
<div class="stage"></div>
<div class="status" role="status"></div>`;

function optionsFromAttributes(element) {
  const options = {};
  const clusters = element.getAttribute('clusters');
  if (clusters && clusters !== 'auto') {
    const count = Number.parseInt(clusters, 10);
    if (count >= 1) Object.assign(options, { stop: 'clusters', clusterCount: count });
  }
  const types = element.getAttribute('types');
  if (types)
    options.types = types
      .split(',')
      .map((t) => t.trim())
      .filter(Boolean);
  return options;
}

export class PrimsegViewerElement extends HTMLElement {
  static get observedAttributes() {
    return ['src', 'clusters', 'types', 'view', 'wireframe', 'no-overlays'];
  }

  constructor() {
    super();
    this.attachShadow({ mode: 'open' }).innerHTML = TEMPLATE;
    this.viewer = null;
  }

  connectedCallback() {
    if (this.viewer) return;
    const wasmUrl =
      this.getAttribute('wasm-url') ||
      new URL(/* @vite-ignore */ './wasm/primseg_wasm.js', import.meta.url).href;
    const stage = this.shadowRoot.querySelector('.stage');
    const status = this.shadowRoot.querySelector('.status');
    this.viewer = new PrimsegViewer(stage, { wasmUrl });
    const show = (text, isError = false) => {
      status.textContent = text;
      status.classList.toggle('error', isError);
    };
    this.viewer.addEventListener('progress', (e) =>
      show(`segmenting… ${Math.round(e.detail.fraction * 100)} %`),
    );
    this.viewer.addEventListener('result', (e) => {
      show(`${e.detail.result.clusterCount} clusters`);
      this.dispatchEvent(new CustomEvent('primseg-result', { detail: e.detail }));
    });
    this.viewer.addEventListener('error', (e) => show(e.detail.message, true));
    this._applyView();
    this._load();
  }

  disconnectedCallback() {
    if (this.viewer) this.viewer.dispose();
    this.viewer = null;
  }

  attributeChangedCallback(name, oldValue, newValue) {
    if (!this.viewer || oldValue === newValue) return;
    if (name === 'src' || name === 'types') this._load();
    else if (name === 'clusters' && this.viewer.result) {
      const options = optionsFromAttributes(this);
      if (options.clusterCount) this.viewer.cutAt(options.clusterCount);
      else this.viewer.cutAt(this.viewer.result.tree.automaticClusterCount);
    } else this._applyView();
  }

  _applyView() {
    const overlays = !this.hasAttribute('no-overlays');
    this.viewer.setView({
      mode: this.getAttribute('view') === 'error' ? 'error' : 'clusters',
      wireframe: this.hasAttribute('wireframe'),
      overlays: { plane: overlays, cylinder: overlays, sphere: overlays, cone: overlays },
      axes: overlays,
    });
  }

  _load() {
    const src = this.getAttribute('src');
    if (src)
      this.viewer
        .loadUrl(new URL(src, document.baseURI).href, optionsFromAttributes(this))
        .catch(() => {});
  }
}

if (!customElements.get('primseg-viewer'))
  customElements.define('primseg-viewer', PrimsegViewerElement);
