#include "ProxySet.h"

#include <algorithm>
#include <cmath>

namespace proxyimages
{
namespace render
{
void DefaultLayerAppearance(const ProxySet& set, int layer, float rgb[3], float& opacity)
{
  double c[3] = { 1.0, 1.0, 1.0 };
  const bool hasIso = layer < static_cast<int>(set.IsoValues.size());
  if (set.GenerationColors.size() >= 3 * 256 && hasIso)
  {
    const double span = set.GenerationRange[1] - set.GenerationRange[0];
    const double x = span > 0.0 ? (set.IsoValues[layer] - set.GenerationRange[0]) / span : 0.0;
    const int idx = std::min(255, std::max(0, static_cast<int>(std::lround(x * 255.0))));
    std::copy(set.GenerationColors.begin() + 3 * idx, set.GenerationColors.begin() + 3 * idx + 3, c);
  }
  for (int k = 0; k < 3; ++k)
  {
    rgb[k] = static_cast<float>(std::min(1.0, std::max(0.0, c[k])));
  }
  opacity = set.NumLayers > 1 ? 0.5f : 1.0f;
}
} // namespace render
} // namespace proxyimages
