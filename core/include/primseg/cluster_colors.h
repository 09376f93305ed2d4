// One stable, well separated display colour per cluster id, shared by the coloured PLY export
// and the web viewer (which calls this through wasm or uses the JS port of the same formula).
//
// Formula, for cluster id i (all arithmetic in IEEE doubles, so a JS port gives the same bytes):
//   hue        h = frac(0.0833 + i * 0.6180339887498949)          golden-ratio stepping, in turns
//   saturation s = [0.72, 0.58][i mod 2]
//   lightness  l = [0.52, 0.38, 0.66][(i / 2) mod 3]              integer division
//   (r, g, b)  = HSL(h, s, l) -> RGB in [0, 1], the usual hexcone conversion:
//                c = (1 - |2l - 1|) * s,  h6 = 6h,  x = c * (1 - |(h6 mod 2) - 1|),
//                (r1,g1,b1) by the sector floor(h6) in 0..5:
//                  0:(c,x,0) 1:(x,c,0) 2:(0,c,x) 3:(0,x,c) 4:(x,0,c) 5:(c,0,x),
//                m = l - c/2,  channel = round(255 * (channel1 + m))  (halves round up)
// Golden-ratio steps put each new hue in the largest gap left by the previous ones, so
// neighbouring ids (which the clustering often gives to neighbouring clusters) never get close
// hues; the saturation/lightness cycles (period 2 and 6) separate ids whose hues come close
// again after many steps (i and i+21, i+34, ...).
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace primseg {

using Rgb8 = std::array<uint8_t, 3>;

/// Display colour of cluster `clusterId` (any value; the palette never runs out).
Rgb8 clusterColor(uint32_t clusterId);

/// The same colour as "#rrggbb" (lower-case hex).
std::string clusterColorHex(uint32_t clusterId);

}  // namespace primseg
