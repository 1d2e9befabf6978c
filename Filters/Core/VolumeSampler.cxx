#include "VolumeSampler.h"

namespace proxyimages
{

bool SampleSkippingNonFinite(const float v[8], const double f[3], float& value)
{
  double sum = 0.0, weight = 0.0;
  for (int k = 0; k < 8; ++k)
  {
    if (!std::isfinite(v[k]))
    {
      continue;
    }
    const double wx = (k & 1) ? f[0] : 1.0 - f[0];
    const double wy = (k & 2) ? f[1] : 1.0 - f[1];
    const double wz = (k & 4) ? f[2] : 1.0 - f[2];
    const double w = wx * wy * wz;
    sum += w * v[k];
    weight += w;
  }
  if (weight > 1e-12)
  {
    value = static_cast<float>(sum / weight);
    return true;
  }
  // The finite corners have zero weight here: take their plain mean if there are any.
  int n = 0;
  sum = 0.0;
  for (int k = 0; k < 8; ++k)
  {
    if (std::isfinite(v[k]))
    {
      sum += v[k];
      ++n;
    }
  }
  if (n == 0)
  {
    return false;
  }
  value = static_cast<float>(sum / n);
  return true;
}

} // namespace proxyimages
