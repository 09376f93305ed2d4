// The page: wires the DOM controls to the reusable PrimsegViewer. All geometry and segmentation
// lives in the viewer and its worker; this file only reads controls and writes text.
import { PrimsegViewer } from './viewer/viewer.js';
import { errorLegendGradient } from './viewer/colors.js';

const $ = (selector) => document.querySelector(selector);
const $$ = (selector) => [...document.querySelectorAll(selector)];

const wasmUrl = new URL(`${import.meta.env.BASE_URL}wasm/primseg_wasm.js`, location.href).href;
const viewer = new PrimsegViewer($('#stage'), { wasmUrl });
// For the end-to-end tests and for poking around in the console.
window.primsegViewer = viewer;

const ui = {
  status: $('#status'),
  progress: $('#progress'),
  progressBar: $('#progress-bar'),
  slider: $('#cluster-slider'),
  count: $('#cluster-count'),
  sliderRange: $('#slider-range'),
  autoButton: $('#auto-button'),
  errorBanner: $('#error-banner'),
  legend: $('#legend'),
  rows: $('#cluster-rows'),
  selection: $('#selection'),
  exportJson: $('#export-json'),
  exportPly: $('#export-ply'),
};

function setState(state) {
  document.body.dataset.state = state;
}
setState('idle');

// ---- options ------------------------------------------------------------------------------

function currentOptions() {
  const stop = $('input[name=stop]:checked').value;
  const options = {
    stop,
    types: $$('input[name=type]:checked').map((input) => input.value),
    smoothness: $('#smoothness').checked,
  };
  if (stop === 'clusters')
    options.clusterCount = Math.max(1, Math.round(Number($('#target-count').value) || 1));
  if (stop === 'error') options.maxError = Number($('#error-bound').value) || 0;
  return options;
}

// ---- formatting ---------------------------------------------------------------------------

const fmt = (x) =>
  Number.isFinite(x)
    ? Math.abs(x) >= 1e4 || (Math.abs(x) < 1e-3 && x !== 0)
      ? x.toExponential(2)
      : x.toPrecision(3)
    : '–';
// Distances below 1e-9 of the model's size are round-off of an exact fit: show them as 0.
const fmtLength = (x) => {
  const diagonal = viewer.model && viewer.model.mesh ? viewer.model.mesh.bboxDiagonal : 1;
  return Number.isFinite(x) && Math.abs(x) < 1e-9 * diagonal ? '0' : fmt(x);
};
const fmtVec = (v) => (v ? `(${v.map((c) => fmt(c)).join(', ')})` : '');
const degrees = (radians) => `${((radians * 180) / Math.PI).toFixed(2)}°`;

function primitiveDescription(primitive) {
  switch (primitive.type) {
    case 'plane':
      return `normal ${fmtVec(primitive.normal)}, point ${fmtVec(primitive.point)}`;
    case 'cylinder':
      return `radius ${fmt(primitive.radius)}, axis ${fmtVec(primitive.axis)}, through ${fmtVec(primitive.point)}`;
    case 'sphere':
      return `radius ${fmt(primitive.radius)}, centre ${fmtVec(primitive.center)}`;
    case 'cone':
      return `half-angle ${degrees(primitive.halfAngle)}, axis ${fmtVec(primitive.axis)}, apex ${fmtVec(primitive.apex)}`;
    default:
      return '';
  }
}

function showError(message) {
  ui.errorBanner.textContent = message;
  ui.errorBanner.hidden = false;
}

function clearError() {
  ui.errorBanner.hidden = true;
  ui.errorBanner.textContent = '';
}

// ---- result display -----------------------------------------------------------------------

function renderClusterList(result) {
  const rows = result.clusters.map((cluster) => {
    const row = document.createElement('tr');
    row.dataset.clusterId = String(cluster.id);
    row.title = primitiveDescription(cluster.primitive);
    const rgb = [0, 1, 2].map((k) => result.clusterColors[cluster.id * 3 + k]).join(',');
    row.innerHTML = `<td><span class="swatch" style="background: rgb(${rgb})"></span></td>
      <td>${cluster.id}</td><td class="type type-${cluster.type}">${cluster.type}</td>
      <td>${cluster.faces}</td><td>${fmt(cluster.area)}</td><td>${fmtLength(cluster.rms)}</td>`;
    return row;
  });
  ui.rows.replaceChildren(...rows);
  renderSelection(viewer.selected);
}

function renderSelection(clusterId) {
  for (const row of ui.rows.children)
    row.classList.toggle('selected', Number(row.dataset.clusterId) === clusterId);
  const result = viewer.result;
  if (clusterId === null || !result) {
    ui.selection.innerHTML =
      '<span class="hint">Click a cluster in the list or on the mesh.</span>';
    return;
  }
  const cluster = result.clusters[clusterId];
  ui.selection.innerHTML = `<strong>#${cluster.id} ${cluster.type}</strong> — ${cluster.faces} faces, area ${fmt(cluster.area)}<br>
    RMS ${fmtLength(cluster.rms)}, max ${fmtLength(cluster.maxError)}<br>${primitiveDescription(cluster.primitive)}`;
  const row = ui.rows.querySelector(`tr[data-cluster-id="${clusterId}"]`);
  if (row) row.scrollIntoView({ block: 'nearest' });
}

function updateSlider(result) {
  const tree = result.tree;
  if (!tree) return;
  const min = Math.max(1, tree.minClusterCount);
  const max = Math.max(
    min,
    Math.min(tree.faceCount, Math.max(60, 4 * tree.automaticClusterCount, result.clusterCount)),
  );
  ui.slider.min = String(min);
  ui.slider.max = String(max);
  ui.slider.value = String(result.clusterCount);
  ui.slider.disabled = max <= min;
  ui.sliderRange.textContent = `${min} – ${max}, automatic ${tree.automaticClusterCount}`;
  ui.autoButton.disabled = false;
}

function updateLegend() {
  const show = viewer.view.mode === 'error' && viewer.result;
  ui.legend.hidden = !show;
  if (show) {
    const diagonal = viewer.model.mesh.bboxDiagonal;
    const max = viewer.errorMax;
    $('#legend-max').textContent = `${fmt(max)} (${fmt((100 * max) / diagonal)} % of diagonal)`;
  }
}

ui.legend.querySelector('.legend-bar').style.background = errorLegendGradient();

// ---- viewer events ------------------------------------------------------------------------

viewer.addEventListener('busy', (event) => {
  const { busy, fileName } = event.detail;
  ui.progress.hidden = !busy;
  if (busy) {
    ui.progressBar.value = 0;
    ui.status.textContent = `Reading ${fileName}…`;
    setState('busy');
  } else if (document.body.dataset.state === 'busy') {
    setState(viewer.result ? 'ready' : 'idle');
  }
});

viewer.addEventListener('loaded', (event) => {
  const { fileName, mesh } = event.detail;
  clearError();
  ui.rows.replaceChildren();
  ui.count.textContent = '–';
  ui.slider.disabled = true;
  ui.exportJson.disabled = ui.exportPly.disabled = true;
  ui.status.textContent = `${fileName}: ${mesh.faces} faces, ${mesh.vertices} vertices — segmenting…`;
});

viewer.addEventListener('progress', (event) => {
  ui.progressBar.value = event.detail.fraction;
  ui.status.textContent = `${event.detail.fileName}: segmenting… ${Math.round(event.detail.fraction * 100)} %`;
});

viewer.addEventListener('result', (event) => {
  const { result, fileName, mesh } = event.detail;
  ui.count.textContent = String(result.clusterCount);
  updateSlider(result);
  renderClusterList(result);
  updateLegend();
  const byType = {};
  for (const cluster of result.clusters) byType[cluster.type] = (byType[cluster.type] || 0) + 1;
  const summary = Object.entries(byType)
    .map(([type, n]) => `${n} ${type}${n > 1 ? 's' : ''}`)
    .join(', ');
  const timing =
    result.cutSeconds !== undefined
      ? `re-cut in ${(result.cutSeconds * 1000).toFixed(1)} ms`
      : `${result.segmentSeconds.toFixed(2)} s`;
  ui.status.textContent = `${fileName}: ${mesh.faces} faces → ${result.clusterCount} clusters (${summary}), ${timing}`;
  ui.exportJson.disabled = ui.exportPly.disabled = false;
  document.body.dataset.clusterCount = String(result.clusterCount);
  setState('ready');
});

viewer.addEventListener('error', (event) => {
  showError(event.detail.message);
  setState(viewer.result ? 'ready' : 'idle');
  document.body.dataset.lastError = event.detail.code;
  const failed = event.detail.fileName ? `Could not open ${event.detail.fileName}. ` : '';
  ui.status.textContent = viewer.model
    ? `${failed}${viewer.model.fileName} is still shown.`
    : failed;
});

viewer.addEventListener('cancelled', () => {
  ui.status.textContent = viewer.model
    ? `Cancelled. ${viewer.model.fileName} is shown${viewer.result ? '' : ' unsegmented'}.`
    : 'Cancelled.';
  ui.progress.hidden = true;
});

viewer.addEventListener('select', (event) => renderSelection(event.detail.clusterId));

// ---- controls -----------------------------------------------------------------------------

function loadFile(file) {
  if (!file) return;
  clearError();
  viewer.loadFile(file, currentOptions());
}

$('#file-input').addEventListener('change', (event) => {
  loadFile(event.target.files[0]);
  event.target.value = '';
});

// Drag and drop anywhere on the page.
const dropOverlay = $('#drop-overlay');
let dragDepth = 0;
window.addEventListener('dragenter', (event) => {
  event.preventDefault();
  dragDepth++;
  dropOverlay.hidden = false;
});
window.addEventListener('dragover', (event) => event.preventDefault());
window.addEventListener('dragleave', () => {
  dragDepth = Math.max(0, dragDepth - 1);
  if (dragDepth === 0) dropOverlay.hidden = true;
});
window.addEventListener('drop', (event) => {
  event.preventDefault();
  dragDepth = 0;
  dropOverlay.hidden = true;
  const files = event.dataTransfer ? [...event.dataTransfer.files] : [];
  if (files.length === 0) {
    showError('Nothing to open: drop an STL, OBJ or OFF file.');
    return;
  }
  loadFile(files[0]);
});

$('#segment-button').addEventListener('click', () => {
  if (!viewer.model) {
    showError('Open a mesh file first.');
    return;
  }
  clearError();
  viewer.segment(currentOptions());
});

$('#cancel-button').addEventListener('click', () => viewer.cancel());

// The slider re-cuts the merge tree in the worker; while one cut runs, only the latest position
// is kept, so dragging never queues up stale cuts.
let cutRunning = false;
let cutWanted = null;
async function cutTo(count) {
  cutWanted = count;
  if (cutRunning) return;
  cutRunning = true;
  try {
    while (cutWanted !== null) {
      const next = cutWanted;
      cutWanted = null;
      try {
        await viewer.cutAt(next);
      } catch (error) {
        showError(error.message);
      }
    }
  } finally {
    cutRunning = false;
  }
}
ui.slider.addEventListener('input', () => {
  ui.count.textContent = ui.slider.value;
  cutTo(Number(ui.slider.value));
});
ui.autoButton.addEventListener('click', () => {
  if (viewer.result && viewer.result.tree) cutTo(viewer.result.tree.automaticClusterCount);
});

for (const input of $$('input[name=view]')) {
  input.addEventListener('change', () => {
    viewer.setView({ mode: input.value });
    updateLegend();
  });
}
$('#wireframe').addEventListener('change', (event) =>
  viewer.setView({ wireframe: event.target.checked }),
);
for (const input of $$('input[name=overlay]')) {
  input.addEventListener('change', () =>
    viewer.setView({ overlays: { [input.value]: input.checked } }),
  );
}
$('#axes').addEventListener('change', (event) => viewer.setView({ axes: event.target.checked }));
$('#fit-button').addEventListener('click', () => viewer.fitView());

ui.rows.addEventListener('click', (event) => {
  const row = event.target.closest('tr');
  if (!row) return;
  const id = Number(row.dataset.clusterId);
  viewer.select(viewer.selected === id ? null : id);
});

function download(data, fileName, type) {
  const url = URL.createObjectURL(new Blob([data], { type }));
  const link = document.createElement('a');
  link.href = url;
  link.download = fileName;
  document.body.appendChild(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10000);
}

const baseName = () => (viewer.model ? viewer.model.fileName.replace(/\.[^.]+$/, '') : 'mesh');
ui.exportJson.addEventListener('click', async () => {
  try {
    download(await viewer.exportJson(), `${baseName()}.segmentation.json`, 'application/json');
  } catch (error) {
    showError(error.message);
  }
});
ui.exportPly.addEventListener('click', async () => {
  try {
    download(await viewer.exportPly(), `${baseName()}.clusters.ply`, 'application/octet-stream');
  } catch (error) {
    showError(error.message);
  }
});

// ---- samples ------------------------------------------------------------------------------

async function initSamples() {
  const select = $('#sample-select');
  let samples = [];
  try {
    samples = await (await fetch(`${import.meta.env.BASE_URL}samples/samples.json`)).json();
  } catch {
    samples = [];
  }
  select.replaceChildren(
    new Option('choose…', ''),
    ...samples.map((sample) => new Option(sample.name, sample.url)),
  );
  select.addEventListener('change', () => {
    if (!select.value) return;
    clearError();
    viewer.loadUrl(new URL(select.value, location.href).href, currentOptions()).catch(() => {});
  });
  // ?sample=URL picks the first model; ?sample= (empty) starts with none.
  const params = new URLSearchParams(location.search);
  const initial = params.has('sample')
    ? params.get('sample')
    : samples.length
      ? samples[0].url
      : '';
  if (initial) {
    select.value = samples.some((s) => s.url === initial) ? initial : '';
    viewer.loadUrl(new URL(initial, location.href).href, currentOptions()).catch(() => {});
  }
}

renderSelection(null);
initSamples();
