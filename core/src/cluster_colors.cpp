#include "primseg/cluster_colors.h"

#include <cmath>
#include <cstdio>

namespace primseg {

namespace {

constexpr double kHueOffset = 0.0833;  // start at orange rather than pure red
constexpr double kGoldenRatioConjugate = 0.6180339887498949;
constexpr double kSaturations[2] = {0.72, 0.58};
constexpr double kLightnesses[3] = {0.52, 0.38, 0.66};

uint8_t toByte(double channel) {
  const double scaled = std::floor(255.0 * channel + 0.5);  // halves round up, as Math.round
  if (scaled <= 0.0) return 0;
  if (scaled >= 255.0) return 255;
  return static_cast<uint8_t>(scaled);
}

}  // namespace

Rgb8 clusterColor(uint32_t clusterId) {
  const double turns = kHueOffset + static_cast<double>(clusterId) * kGoldenRatioConjugate;
  const double hue = turns - std::floor(turns);
  const double saturation = kSaturations[clusterId % 2];
  const double lightness = kLightnesses[(clusterId / 2) % 3];

  const double chroma = (1.0 - std::fabs(2.0 * lightness - 1.0)) * saturation;
  const double hue6 = hue * 6.0;
  const double second = chroma * (1.0 - std::fabs(std::fmod(hue6, 2.0) - 1.0));
  int sector = static_cast<int>(std::floor(hue6));
  if (sector > 5) sector = 5;  // hue < 1, but guard the rounding edge
  double r = 0.0, g = 0.0, b = 0.0;
  switch (sector) {
    case 0:
      r = chroma;
      g = second;
      break;
    case 1:
      r = second;
      g = chroma;
      break;
    case 2:
      g = chroma;
      b = second;
      break;
    case 3:
      g = second;
      b = chroma;
      break;
    case 4:
      r = second;
      b = chroma;
      break;
    default:
      r = chroma;
      b = second;
      break;
  }
  const double offset = lightness - chroma / 2.0;
  return {toByte(r + offset), toByte(g + offset), toByte(b + offset)};
}

std::string clusterColorHex(uint32_t clusterId) {
  const Rgb8 rgb = clusterColor(clusterId);
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", static_cast<unsigned>(rgb[0]),
                static_cast<unsigned>(rgb[1]), static_cast<unsigned>(rgb[2]));
  return buffer;
}

}  // namespace primseg
