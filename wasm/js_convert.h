// Conversion of core values into JS values for the embind layer: flat typed arrays for bulk data
// (one copy out of the wasm heap), small plain objects for everything else.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <emscripten/val.h>

#include "primseg/mesh.h"
#include "primseg/segment.h"
#include "primseg/status.h"

namespace primseg::wasm {

/// A fresh JS typed array holding a copy of `values` (never a view into the heap, which a later
/// memory growth would detach).
emscripten::val toUint32Array(const std::vector<uint32_t>& values);
emscripten::val toFloat32Array(const std::vector<float>& values);
emscripten::val toUint8Array(const std::vector<uint8_t>& values);

/// Copy of a JS Uint8Array / ArrayBuffer view into the heap.
std::vector<uint8_t> bytesFromJs(const emscripten::val& bytes);

/// `{error: {code, message}}`: what every binding returns instead of throwing.
emscripten::val errorToJs(const Error& error);
emscripten::val errorToJs(ErrorCode code, const std::string& message);

/// `{faces, vertices, components, bboxMin, bboxMax, bboxDiagonal, repairs, positions, indices}`;
/// positions are the welded vertices (Float32Array, xyz), indices the faces in input order.
emscripten::val meshToJs(const Mesh& mesh);

/// Primitive in the CLI JSON's shape (plane: point+normal; sphere: center+radius; cylinder:
/// point+axis+radius; cone: apex+axis+halfAngle) plus axialMin/axialMax for cylinder and cone.
emscripten::val primitiveToJs(const Primitive& primitive);

/// `{faceLabels, clusterColors (Uint8Array rgb per cluster), vertexError, clusters, clusterCount,
/// boundaryLength, bdRate}`.
emscripten::val segmentationToJs(const Segmentation& segmentation);

/// `{faceCount, componentCount, minClusterCount, automaticClusterCount, left, right, cost,
/// relativeRms, type}`; the per-step arrays are typed arrays in merge order.
emscripten::val mergeTreeToJs(const MergeTree& tree);

/// Reads `{stop: 'automatic'|'clusters'|'error', clusterCount, maxError, types: [names],
/// smoothness, refineBoundaries}`; missing keys keep the core's defaults. Unknown type names or
/// stop rules become kInvalidOption errors.
Expected<SegmentOptions> optionsFromJs(const emscripten::val& options);

/// The inverse of optionsFromJs, for echoing the options in effect.
emscripten::val optionsToJs(const SegmentOptions& options);

}  // namespace primseg::wasm
