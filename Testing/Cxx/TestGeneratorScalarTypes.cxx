// The same analytic field stored as uint8, int16, uint16, int32, float, double and as a
// structure-of-arrays (vtkSOADataArrayTemplate) float array gives the same proxies:
// - the integer types hold the same rounded values, so their proxies are identical;
// - float, double and SOA float hold the same float values, so theirs are identical;
// - integer against float differ only by the rounding (|delta f| <= 0.5): depth by at most
//   0.5 / (|grad f| cos) and opacity by at most path length * opacity slope * 0.5.
#include "GeneratorCaseHelpers.h"

#include "vtkAOSDataArrayTemplate.h"
#include "vtkColorTransferFunction.h"
#include "vtkDoubleArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkSOADataArrayTemplate.h"
#include "vtkShortArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedShortArray.h"

#include <cmath>
#include <string>
#include <vector>

using testing::CheckInvariants;
using testing::MessageObserver;
using testing::PointArray;
using testing::Run;

namespace
{
const int N = 32;
const double C = 15.5;   // sphere centre on every axis
const double Gain = 8.0; // f = 3 + Gain * r: |grad f| = Gain
const double Slope = 0.2 / 255.0; // opacity per scalar unit (per unit distance)

double Analytic(int i, int j, int k)
{
  return 3.0 + Gain * std::sqrt((i - C) * (i - C) + (j - C) * (j - C) + (k - C) * (k - C));
}

/// A volume whose point scalars are `arr`, filled with the field (rounded when integral).
vtkSmartPointer<vtkImageData> Volume(vtkDataArray* arr, bool round)
{
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetDimensions(N, N, N);
  arr->SetName("Scalars");
  arr->SetNumberOfComponents(1);
  arr->SetNumberOfTuples(static_cast<vtkIdType>(N) * N * N);
  vtkIdType id = 0;
  for (int k = 0; k < N; ++k)
  {
    for (int j = 0; j < N; ++j)
    {
      for (int i = 0; i < N; ++i)
      {
        const double v = Analytic(i, j, k);
        arr->SetComponent(id++, 0, round ? std::floor(v + 0.5) : v);
      }
    }
  }
  img->GetPointData()->SetScalars(arr);
  return img;
}

const double Eye[3] = { C + 0.3, C - 0.2, C + 80.0 };

vtkSmartPointer<vtkImageData> Generate(vtkImageData* vol, const std::string& name)
{
  vtkNew<vtkProxyImageGenerator> gen;
  vtkNew<MessageObserver> obs;
  obs->Watch(gen);
  gen->SetInputData(vol);
  gen->SetCameraPosition(Eye[0], Eye[1], Eye[2]);
  gen->SetCameraFocalPoint(C, C, C);
  gen->SetCameraViewAngle(30);
  gen->SetImageSize(48, 48);
  gen->SetNumberOfIsoValues(2);
  gen->SetIsoValue(0, 3.0 + Gain * 10.0 + 0.25);
  gen->SetIsoValue(1, 3.0 + Gain * 14.0 + 0.25);
  gen->SetNumberOfIntervals(16);
  gen->SetIntervalRange(0.0, 256.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(255.0, 0.2);
  gen->SetScalarOpacityFunction(opacity);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.1, 0.2, 0.9);
  color->AddRGBPoint(255.0, 0.9, 0.6, 0.1);
  gen->SetColorTransferFunction(color);
  CHECK(Run(gen));
  CHECK(obs->Errors == 0 && obs->Warnings == 0);
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->ShallowCopy(gen->GetOutput());
  CheckInvariants(out, name.c_str());
  return out;
}

/// Largest |a - b| over every point array (infinity if the arrays differ in shape).
double MaxDiff(vtkImageData* a, vtkImageData* b)
{
  double worst = 0.0;
  if (a->GetPointData()->GetNumberOfArrays() != b->GetPointData()->GetNumberOfArrays())
  {
    return HUGE_VAL;
  }
  for (int k = 0; k < a->GetPointData()->GetNumberOfArrays(); ++k)
  {
    vtkDataArray* x = a->GetPointData()->GetArray(k);
    vtkDataArray* y = b->GetPointData()->GetArray(x->GetName());
    if (!y || y->GetNumberOfValues() != x->GetNumberOfValues())
    {
      return HUGE_VAL;
    }
    const int nc = x->GetNumberOfComponents();
    for (vtkIdType v = 0; v < x->GetNumberOfValues(); ++v)
    {
      const double dx = x->GetComponent(v / nc, static_cast<int>(v % nc));
      const double dy = y->GetComponent(v / nc, static_cast<int>(v % nc));
      worst = std::max(worst, std::fabs(dx - dy));
    }
  }
  return worst;
}
}

int TestGeneratorScalarTypes(int, char*[])
{
  struct Typed
  {
    std::string Name;
    vtkSmartPointer<vtkDataArray> Array;
    bool Integral;
  };
  std::vector<Typed> types = {
    { "uint8", vtkSmartPointer<vtkUnsignedCharArray>::New(), true },
    { "int16", vtkSmartPointer<vtkShortArray>::New(), true },
    { "uint16", vtkSmartPointer<vtkUnsignedShortArray>::New(), true },
    { "int32", vtkSmartPointer<vtkIntArray>::New(), true },
    { "float", vtkSmartPointer<vtkFloatArray>::New(), false },
    { "double", vtkSmartPointer<vtkDoubleArray>::New(), false },
    { "SOA float", vtkSmartPointer<vtkSOADataArrayTemplate<float>>::New(), false },
  };
  std::vector<vtkSmartPointer<vtkImageData>> outs;
  for (Typed& t : types)
  {
    auto vol = Volume(t.Array, t.Integral);
    CHECK(vol->GetPointData()->GetScalars()->GetDataType() == t.Array->GetDataType());
    outs.push_back(Generate(vol, t.Name));
    // ScalarRange is the range of the stored values.
    double r[2];
    t.Array->GetRange(r);
    CHECK_NEAR(testing::Field(outs.back(), "ScalarRange", 0), r[0], 1e-4 * r[0]);
    CHECK_NEAR(testing::Field(outs.back(), "ScalarRange", 1), r[1], 1e-4 * r[1]);
  }
  CHECK(types[0].Array->GetRange()[1] > 200.0); // uint8 values above 127 are read unsigned
  const std::size_t u8 = 0, f32 = 4;
  for (std::size_t t = 1; t < types.size(); ++t)
  {
    const std::size_t ref = types[t].Integral ? u8 : f32;
    if (t == ref)
    {
      continue;
    }
    const double d = MaxDiff(outs[t], outs[ref]);
    std::cout << types[t].Name << " vs " << types[ref].Name << ": max |diff| " << d << std::endl;
    CHECK(d == 0.0);
  }

  // Integer (rounded) against float (exact): within the rounding.
  vtkFloatArray* dI = PointArray(outs[u8], "Depth");
  vtkFloatArray* dF = PointArray(outs[f32], "Depth");
  vtkFloatArray* oI = PointArray(outs[u8], "Opacity");
  vtkFloatArray* oF = PointArray(outs[f32], "Opacity");
  CHECK(dI && dF && oI && oF);
  const int W = 48, H = 48;
  const double ppu = H / (2.0 * std::tan(15.0 * 3.14159265358979323846 / 180.0));
  const double diagonal = std::sqrt(3.0) * (N - 1);
  int compared = 0;
  double worstDepth = 0.0, worstOpacity = 0.0;
  for (int j = 0; dI && dF && oI && oF && j < H; ++j)
  {
    for (int i = 0; i < W; ++i)
    {
      const vtkIdType id = j * W + i;
      // Opacity: |d alpha| <= ds * Slope * 0.5 per sample (ds <= unit), summed along the ray.
      const double dOp = std::fabs(oI->GetValue(id) - oF->GetValue(id));
      worstOpacity = std::max(worstOpacity, dOp);
      CHECK(dOp <= diagonal * Slope * 0.5 + 1e-6);
      // Depth: the pixel's ray (vtkCamera frame: right = F x up, up' = right x F), and the
      // sphere normal at the hit.
      const double qx = (i + 0.5 - 0.5 * W) / ppu, qy = (j + 0.5 - 0.5 * H) / ppu;
      double F[3] = { C - Eye[0], C - Eye[1], C - Eye[2] };
      const double fl = std::sqrt(F[0] * F[0] + F[1] * F[1] + F[2] * F[2]);
      for (double& v : F)
      {
        v /= fl;
      }
      double Rt[3] = { -F[2], 0.0, F[0] }; // F x (0, 1, 0)
      const double rl = std::sqrt(Rt[0] * Rt[0] + Rt[2] * Rt[2]);
      Rt[0] /= rl;
      Rt[2] /= rl;
      const double U[3] = { Rt[1] * F[2] - Rt[2] * F[1], Rt[2] * F[0] - Rt[0] * F[2],
        Rt[0] * F[1] - Rt[1] * F[0] };
      double d[3];
      for (int c = 0; c < 3; ++c)
      {
        d[c] = F[c] + qx * Rt[c] + qy * U[c];
      }
      const double dl = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      for (double& v : d)
      {
        v /= dl;
      }
      for (int l = 0; l < 2; ++l)
      {
        const double a = dI->GetComponent(id, l), b = dF->GetComponent(id, l);
        if (b < 0.0)
        {
          continue;
        }
        const double R = l == 0 ? 10.03125 : 14.03125;
        double n[3], nl = 0.0;
        for (int c = 0; c < 3; ++c)
        {
          n[c] = Eye[c] + b * d[c] - C;
          nl += n[c] * n[c];
        }
        const double cosine = -(n[0] * d[0] + n[1] * d[1] + n[2] * d[2]) / std::sqrt(nl);
        if (cosine < 0.5)
        {
          continue;
        }
        CHECK(a >= 0.0);
        ++compared;
        worstDepth = std::max(worstDepth, std::fabs(a - b));
        // The float proxy also sits on the analytic sphere (trilinear error 3 / (8 (R - 1))).
        CHECK_NEAR(std::sqrt(nl), R, 3.0 / (8.0 * (R - 1.0)) / cosine + 1e-3);
        CHECK_NEAR(a, b, 0.5 / (Gain * cosine) + 1e-3);
      }
    }
  }
  std::cout << "integer vs float: " << compared << " depths compared, max |diff| " << worstDepth
            << " (bound >= " << 0.5 / Gain << "), max opacity |diff| " << worstOpacity
            << " (bound " << diagonal * Slope * 0.5 << ")" << std::endl;
  CHECK(compared > 500);
  CHECK(worstDepth > 0.0); // the rounding is visible: the integer volumes really are rounded
  return testing::Finish("TestGeneratorScalarTypes");
}

int main(int argc, char* argv[])
{
  return TestGeneratorScalarTypes(argc, argv);
}
