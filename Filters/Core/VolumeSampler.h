/**
 * @struct  VolumeSampler
 * @brief   Trilinear sampling of a scalar volume read in its own scalar type (no float copy of
 *          the volume). Plain C++, no VTK.
 *
 * Every voxel is read as VoxelValue(x) = float(double(x)): exactly the value a float copy of the
 * volume would hold, so the samples (and with them the proxies) are the same for every scalar
 * type as for that copy, bit for bit, and a double too large for a float counts as infinite,
 * as it did in the copy. The stencil works on those floats (weights in double) for every type.
 *
 * Non-finite voxels (NaN, Inf) are left out of the stencil and the remaining weights
 * renormalised; a point with no finite corner cannot be sampled (Sample returns false).
 *
 * PROXYIMAGES_FOR_EACH_SCALAR_TYPE lists the C++ types the core is instantiated for: those of
 * vtkTemplateMacro (every numeric VTK scalar type).
 */
#ifndef VolumeSampler_h
#define VolumeSampler_h

#include "GridGeometry.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>

#define PROXYIMAGES_FOR_EACH_SCALAR_TYPE(X)                                                        \
  X(char)                                                                                          \
  X(signed char)                                                                                   \
  X(unsigned char)                                                                                 \
  X(short)                                                                                         \
  X(unsigned short)                                                                                \
  X(int)                                                                                           \
  X(unsigned int)                                                                                  \
  X(long)                                                                                          \
  X(unsigned long)                                                                                 \
  X(long long)                                                                                     \
  X(unsigned long long)                                                                            \
  X(float)                                                                                         \
  X(double)

namespace proxyimages
{

/// The value the generator works with for a voxel holding x: float(double(x)). For floats and
/// integers of up to 32 bits the double is exact, so that is float(x) (one rounding); 64-bit
/// integers are rounded to double first, as the float copy did.
template <typename T>
inline float VoxelValue(T x)
{
  if constexpr (std::is_integral<T>::value && sizeof(T) > 4)
  {
    return static_cast<float>(static_cast<double>(x));
  }
  else
  {
    return static_cast<float>(x);
  }
}

/// Renormalised trilinear interpolation of the finite corners (v: the 8 corners, x fastest);
/// false when no corner is finite.
bool SampleSkippingNonFinite(const float v[8], const double f[3], float& value);

template <typename T>
struct VolumeSampler : GridGeometry
{
  using ScalarType = T;
  /// The point values, x fastest, Dims[0] * Dims[1] * Dims[2] of them.
  const T* Values = nullptr;

  /// Trilinear value at a continuous index position (clamped to the grid). Returns false when
  /// no corner is finite.
  bool Sample(const glm::dvec3& p, float& value) const
  {
    double c[3];
    int i0[3];
    double f[3];
    for (int a = 0; a < 3; ++a)
    {
      const double maxIndex = this->Dims[a] - 1;
      c[a] = p[a] < 0.0 ? 0.0 : (p[a] > maxIndex ? maxIndex : p[a]);
      int i = static_cast<int>(c[a]);
      if (i >= this->Dims[a] - 1)
      {
        i = this->Dims[a] - 2;
      }
      i0[a] = i;
      f[a] = c[a] - i;
    }
    const long long sx = 1, sy = this->Dims[0];
    const long long sz = static_cast<long long>(this->Dims[0]) * this->Dims[1];
    const T* v = this->Values + i0[0] * sx + i0[1] * sy + i0[2] * sz;
    const float v000 = VoxelValue(v[0]), v100 = VoxelValue(v[sx]);
    const float v010 = VoxelValue(v[sy]), v110 = VoxelValue(v[sx + sy]);
    const float v001 = VoxelValue(v[sz]), v101 = VoxelValue(v[sx + sz]);
    const float v011 = VoxelValue(v[sy + sz]), v111 = VoxelValue(v[sx + sy + sz]);
    if (!this->HasNonFinite)
    {
      const double x00 = v000 + f[0] * (v100 - v000);
      const double x10 = v010 + f[0] * (v110 - v010);
      const double x01 = v001 + f[0] * (v101 - v001);
      const double x11 = v011 + f[0] * (v111 - v011);
      const double y0 = x00 + f[1] * (x10 - x00);
      const double y1 = x01 + f[1] * (x11 - x01);
      value = static_cast<float>(y0 + f[2] * (y1 - y0));
      return true;
    }
    const float corners[8] = { v000, v100, v010, v110, v001, v101, v011, v111 };
    return SampleSkippingNonFinite(corners, f, value);
  }
};

/// The float volume (tests, and volumes whose array is not one contiguous block).
using VolumeGrid = VolumeSampler<float>;

/// Non-finite count and range of the finite values of n voxels, read as VoxelValue.
struct ScalarStatistics
{
  long long NonFinite = 0;
  double Range[2] = { std::numeric_limits<double>::max(), -std::numeric_limits<double>::max() };

  template <typename T>
  void Add(const T* values, std::size_t n)
  {
    long long bad = 0;
    double lo = this->Range[0], hi = this->Range[1];
    for (std::size_t i = 0; i < n; ++i)
    {
      const float v = VoxelValue(values[i]);
      if (!std::isfinite(v))
      {
        ++bad;
        continue;
      }
      lo = std::min(lo, static_cast<double>(v));
      hi = std::max(hi, static_cast<double>(v));
    }
    this->NonFinite += bad;
    this->Range[0] = lo;
    this->Range[1] = hi;
  }
};

} // namespace proxyimages

#endif
