// The automatic stop: the natural cluster count of a part, read off the merge tree.
#pragma once

#include <cstdint>

#include "primseg/segment.h"

namespace primseg {

/// The cluster count just before the merges start to cross surfaces: the knee where the RMS of
/// the merged clusters leaves the level of the tessellation (or noise) and climbs.
uint32_t automaticClusterCount(const MergeTree& tree);

}  // namespace primseg
