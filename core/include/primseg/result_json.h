// The JSON result of a segmentation: one schema shared by the CLI (`--json`) and the browser's
// export (through wasm), so both write the same bytes for the same run.
//
// Schema (keys always present; a number that is not finite is written as null):
// {
//   "version": PRIMSEG_VERSION,
//   "input": {"file": name, "faces": F, "vertices": V, "components": C,
//             "bbox": {"min": [x,y,z], "max": [x,y,z]},
//             "repairs": {"input_vertices", "welded_vertices", "unused_vertices",
//                         "degenerate_faces", "duplicate_faces", "non_manifold_edges",
//                         "boundary_edges", "flipped_faces"}},
//   "bbox_diagonal": D,
//   "options": {"stop": "automatic"|"cluster_count"|"error_bound",
//               "cluster_count": K or null, "max_error": E or null (relative to D),
//               "types": ["plane", ...], "smoothness": bool, "refine": bool,
//               "weld_tolerance": T (relative to D)},
//   "cluster_count": N, "requested_cluster_count": K or null,
//   "automatic_cluster_count": A or null, "min_cluster_count": M or null,
//   "face_labels": [F integers in input face order, values 0..N-1],
//   "clusters": [{"id": i, "type": t, "faces": n, "area": a, "rms": r, "max_error": m,
//                 "color": "#rrggbb", "primitive": {...}}],
//   "stats": {"bd_rate": B/D, "boundary_length": B, "max_rms": r, "max_error": m},
//   "timing": {"load_s": t, "segment_s": t, "total_s": t}
// }
// Primitive forms (model units, unit axes and normals):
//   plane    {"type":"plane","point":[...],"normal":[...]}
//   sphere   {"type":"sphere","center":[...],"radius":r}
//   cylinder {"type":"cylinder","point":[...on the axis],"axis":[...],"radius":r,
//             "axial_extent":[min,max]}
//   cone     {"type":"cone","apex":[...],"axis":[...from the apex into the cone],
//             "half_angle":radians,"axial_extent":[min,max]}
// `axial_extent` is the cluster's extent along the axis measured from `point`/`apex`.
#pragma once

#include <optional>
#include <string>

#include "primseg/mesh.h"
#include "primseg/segment.h"

namespace primseg {

/// Everything the JSON result describes. `mesh`, `options` and `segmentation` are required
/// (non-null); `tree` is optional (the cluster counts it knows are then null).
struct ResultJsonInput {
  std::string fileName;  // as the user named it; written as given (escaped)
  const Mesh* mesh = nullptr;
  WeldOptions weld;
  const SegmentOptions* options = nullptr;
  const Segmentation* segmentation = nullptr;
  const MergeTree* tree = nullptr;
  std::optional<uint32_t> requestedClusterCount;  // what the stop rule asked for, if known
  double loadSeconds = 0.0;                       // read + build
  double segmentSeconds = 0.0;                    // clustering + cut + refine + refit
  double totalSeconds = 0.0;                      // from the start until the result is complete
};

/// The result as compact JSON (one line, no trailing newline). Pure: no I/O.
/// Returns "null" when a required pointer is missing.
std::string segmentationToJson(const ResultJsonInput& input);

/// Stable lower-case name of a stop rule as used in the JSON ("automatic", "cluster_count",
/// "error_bound").
const char* stopRuleName(StopRule rule);

}  // namespace primseg
