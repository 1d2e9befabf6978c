/**
 * @brief   Image error metrics for the C++ tests through OpenImageIO's ImageBufAlgo::compare
 *          (the project measures images with OpenImageIO rather than hand-written loops).
 */
#ifndef ImageMetrics_h
#define ImageMetrics_h

#include "vtkFloatArray.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <limits>

namespace testing
{
/// PSNR (dB, peak 1) over the first `channels` components of two float arrays holding the same
/// number of tuples (an image of that many pixels); +inf when they are identical.
inline double Psnr(vtkFloatArray* a, vtkFloatArray* b, int channels = 3)
{
  const int ca = a->GetNumberOfComponents();
  const int cb = b->GetNumberOfComponents();
  const int n = static_cast<int>(a->GetNumberOfTuples());
  OIIO::ImageSpec specA(n, 1, ca, OIIO::TypeDesc::FLOAT);
  OIIO::ImageSpec specB(n, 1, cb, OIIO::TypeDesc::FLOAT);
  OIIO::ImageBuf bufA(specA, a->GetPointer(0));
  OIIO::ImageBuf bufB(specB, b->GetPointer(0));
  OIIO::ROI roi(0, n, 0, 1, 0, 1, 0, channels);
  const auto result = OIIO::ImageBufAlgo::compare(bufA, bufB, 1.0f, 1.0f, roi);
  if (result.rms_error == 0.0)
  {
    return std::numeric_limits<double>::infinity();
  }
  return result.PSNR;
}
}

#endif
