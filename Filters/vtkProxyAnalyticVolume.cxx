#include "vtkProxyAnalyticVolume.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkProxyAnalyticVolume);

namespace
{
double SmoothStep(double e0, double e1, double x)
{
  const double t = std::min(1.0, std::max(0.0, (x - e0) / (e1 - e0)));
  return t * t * (3.0 - 2.0 * t);
}

double Gaussian(double u, double v, double w, const double c[3], const double s[3])
{
  const double x = (u - c[0]) / s[0], y = (v - c[1]) / s[1], z = (w - c[2]) / s[2];
  return std::exp(-0.5 * (x * x + y * y + z * z));
}
}

vtkProxyAnalyticVolume::vtkProxyAnalyticVolume()
{
  this->SetNumberOfInputPorts(0);
}

double vtkProxyAnalyticVolume::Evaluate(
  int shape, double u, double v, double w, const double halfSize[3])
{
  switch (shape)
  {
    case SPHERE_DISTANCE:
    {
      const double x = u * halfSize[0], y = v * halfSize[1], z = w * halfSize[2];
      return std::sqrt(x * x + y * y + z * z);
    }
    case ASYMMETRIC_BLOBS:
    {
      static const double centres[4][3] = { { -0.35, 0.2, 0.1 }, { 0.3, -0.25, -0.2 },
        { 0.1, 0.45, -0.35 }, { 0.05, -0.05, 0.45 } };
      static const double sigmas[4][3] = { { 0.22, 0.12, 0.18 }, { 0.15, 0.25, 0.12 },
        { 0.1, 0.1, 0.2 }, { 0.3, 0.08, 0.1 } };
      static const double weights[4] = { 1.0, 0.8, 0.6, 0.45 };
      double s = 0.0;
      for (int b = 0; b < 4; ++b)
      {
        s += weights[b] * Gaussian(u, v, w, centres[b], sigmas[b]);
      }
      return std::min(1.0, s);
    }
    case NESTED_SHELLS:
    default:
    {
      // Ellipsoidal radius, slightly elongated like a head.
      const double r = std::sqrt(u * u / (0.8 * 0.8) + v * v / (0.9 * 0.9) + w * w / (0.75 * 0.75));
      const double shell = SmoothStep(0.78, 0.84, r) * (1.0 - SmoothStep(0.92, 0.97, r));
      const double interior = 1.0 - SmoothStep(0.76, 0.8, r);
      const double texture = 0.05 * std::sin(9.0 * u) * std::cos(7.0 * v) * std::sin(5.0 * w + 1.0);
      const double cu = u - 0.18, cv = v + 0.1, cw = w - 0.05;
      const double core = 1.0 - SmoothStep(0.2, 0.28, std::sqrt(cu * cu + cv * cv + cw * cw));
      double s = 0.9 * shell + interior * (0.4 + texture);
      s = s * (1.0 - core) + 0.75 * core;
      return std::min(1.0, std::max(0.0, s));
    }
  }
}

int vtkProxyAnalyticVolume::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int d[3];
  for (int a = 0; a < 3; ++a)
  {
    d[a] = std::min(1024, std::max(2, this->Dimensions[a]));
  }
  int extent[6] = { 0, d[0] - 1, 0, d[1] - 1, 0, d[2] - 1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  // Pieces of a distributed pipeline (pvbatch, pvserver) are made on their own.
  outInfo->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  outInfo->Set(vtkDataObject::SPACING(), this->Spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), this->Origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, 1);
  return 1;
}

int vtkProxyAnalyticVolume::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkImageData* out = vtkImageData::GetData(outputVector);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int d[3];
  for (int a = 0; a < 3; ++a)
  {
    if (this->Dimensions[a] < 2 || this->Dimensions[a] > 1024)
    {
      vtkErrorMacro("Dimensions must be between 2 and 1024 on each axis.");
      return 0;
    }
    d[a] = this->Dimensions[a];
  }
  // The requested piece (the whole volume unless the pipeline asks for less).
  int ext[6] = { 0, d[0] - 1, 0, d[1] - 1, 0, d[2] - 1 };
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()))
  {
    int u[6];
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), u);
    for (int a = 0; a < 3; ++a)
    {
      ext[2 * a] = std::max(ext[2 * a], u[2 * a]);
      ext[2 * a + 1] = std::min(ext[2 * a + 1], u[2 * a + 1]);
    }
  }
  if (ext[1] < ext[0] || ext[3] < ext[2] || ext[5] < ext[4])
  {
    out->Initialize();
    return 1;
  }
  out->SetExtent(ext);
  const int n[3] = { ext[1] - ext[0] + 1, ext[3] - ext[2] + 1, ext[5] - ext[4] + 1 };
  out->SetSpacing(this->Spacing);
  out->SetOrigin(this->Origin);
  vtkNew<vtkFloatArray> values;
  values->SetName("Scalars");
  values->SetNumberOfTuples(static_cast<vtkIdType>(n[0]) * n[1] * n[2]);
  float* v = values->GetPointer(0);
  const double half[3] = { 0.5 * (d[0] - 1) * this->Spacing[0], 0.5 * (d[1] - 1) * this->Spacing[1],
    0.5 * (d[2] - 1) * this->Spacing[2] };
  const int shape = this->Shape;
  vtkSMPTools::For(ext[4], ext[5] + 1, [&](vtkIdType k0, vtkIdType k1) {
    for (vtkIdType k = k0; k < k1; ++k)
    {
      for (int j = ext[2]; j <= ext[3]; ++j)
      {
        for (int i = ext[0]; i <= ext[1]; ++i)
        {
          const double u = 2.0 * i / (d[0] - 1) - 1.0;
          const double w2 = 2.0 * j / (d[1] - 1) - 1.0;
          const double w3 = 2.0 * k / (d[2] - 1) - 1.0;
          v[((k - ext[4]) * n[1] + (j - ext[2])) * n[0] + (i - ext[0])] =
            static_cast<float>(Evaluate(shape, u, w2, w3, half));
        }
      }
    }
  });
  out->GetPointData()->SetScalars(values);
  return 1;
}

void vtkProxyAnalyticVolume::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Shape: " << this->Shape << "\n";
  os << indent << "Dimensions: " << this->Dimensions[0] << " " << this->Dimensions[1] << " "
     << this->Dimensions[2] << "\n";
  os << indent << "Spacing: " << this->Spacing[0] << " " << this->Spacing[1] << " "
     << this->Spacing[2] << "\n";
  os << indent << "Origin: " << this->Origin[0] << " " << this->Origin[1] << " " << this->Origin[2]
     << "\n";
}
