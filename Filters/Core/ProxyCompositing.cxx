#include "ProxyCompositing.h"

#include <algorithm>

namespace proxyimages
{

void PixelProxy::Reset(int intervals, int isoValues)
{
  this->Attenuation.assign(intervals, 0.0);
  this->Opacity = 0.0;
  std::fill(this->Reference, this->Reference + 4, 0.0);
  this->Depth.assign(isoValues, -1.0);
  this->Distortion.assign(isoValues, -1.0);
}

void CompositeBehind(PixelProxy& front, const PixelProxy& back)
{
  const double t = 1.0 - front.Opacity;
  const std::size_t L = std::min(front.Attenuation.size(), back.Attenuation.size());
  for (std::size_t k = 0; k < L; ++k)
  {
    front.Attenuation[k] += t * back.Attenuation[k];
  }
  front.Opacity = 1.0 - t * (1.0 - back.Opacity);
  const double tr = 1.0 - front.Reference[3];
  for (int c = 0; c < 4; ++c)
  {
    front.Reference[c] += tr * back.Reference[c];
  }
  const std::size_t n = std::min(front.Depth.size(), back.Depth.size());
  for (std::size_t l = 0; l < n; ++l)
  {
    const double df = front.Depth[l];
    const double db = back.Depth[l];
    if (db >= 0.0 && (df < 0.0 || db < df))
    {
      front.Depth[l] = db;
      if (l < front.Distortion.size() && l < back.Distortion.size())
      {
        front.Distortion[l] = back.Distortion[l];
      }
    }
  }
}

PixelProxy CompositeFrontToBack(const PixelProxy& front, const PixelProxy& back)
{
  PixelProxy out = front;
  CompositeBehind(out, back);
  return out;
}

} // namespace proxyimages
