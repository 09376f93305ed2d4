// Public entry of the reusable viewer (also the library bundle's entry).
export { PrimsegViewer } from './viewer.js';
export { SegmentationClient } from './segmentation-client.js';
export { PrimsegViewerElement } from './element.js';
export { PrimsegError } from '../primseg/primseg.js';
export { errorLegendGradient } from './colors.js';
