/**
 * The generator's adaptive intervals on the analytic Asymmetric Blobs (48^3, unit spacing, values in [0, 1])
 * with the report's semi-transparent map family at t = 0.5 (a floor of 0.002 and two bumps, at
 * 0.25 and 0.75) and its quickly changing colour map (colour_model_testing.py):
 * - the colour rebuilt from Attenuation with interval-centre colours (sum over intervals of the
 *   stored attenuation times the colour map at each interval's centre) beats uniform intervals
 *   with 'Equal Attenuation' at L = 8, by a floor from measurement;
 * - Equal Count counts only the voxels the map makes visible: with a map transparent over the
 *   lower half, no edge falls inside it (pure Equal Count), and the uniform share puts edges back;
 * - an all-transparent map falls back to uniform intervals with a warning; a map opaque
 *   everywhere and NaN voxels give valid edges; bad UniformIntervalShare / AttenuationExponent
 *   values are refused with an error.
 */
#include "vtkProxyAnalyticVolume.h"
#include "vtkProxyImageGenerator.h"

#include "GeneratorCaseHelpers.h"
#include "ImageMetrics.h"
#include "TestHelpers.h"
#include "VtkTestHelpers.h"

#include <vtkColorTransferFunction.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <vector>

using testing::PointArray;
using testing::Run;

namespace
{
const int Size = 96;

/// The report's Asymmetric Blobs map family at t = 0.5 over [0, 1] (colour_model_testing.py).
vtkSmartPointer<vtkPiecewiseFunction> FamilyMap()
{
  auto f = vtkSmartPointer<vtkPiecewiseFunction>::New();
  for (int i = 0; i < 33; ++i)
  {
    const double x = i / 32.0;
    const double outer = (x - 0.25) / 0.1, inner = (x - 0.75) / 0.1;
    const double bump = std::exp(-outer * outer) + std::exp(-inner * inner);
    f->AddPoint(x, std::min(1.0, 0.002 + 0.1 * 0.5 * bump));
  }
  return f;
}

vtkSmartPointer<vtkColorTransferFunction> QuickColours()
{
  auto c = vtkSmartPointer<vtkColorTransferFunction>::New();
  c->AddRGBPoint(0.00, 0.23, 0.30, 0.75);
  c->AddRGBPoint(0.25, 0.25, 0.70, 0.80);
  c->AddRGBPoint(0.50, 0.85, 0.85, 0.35);
  c->AddRGBPoint(0.75, 0.95, 0.45, 0.15);
  c->AddRGBPoint(1.00, 0.70, 0.02, 0.15);
  return c;
}

vtkSmartPointer<vtkProxyImageGenerator> MakeGenerator(vtkImageData* volume, vtkPiecewiseFunction* map,
  vtkColorTransferFunction* colours, int spacing, int L)
{
  auto gen = vtkSmartPointer<vtkProxyImageGenerator>::New();
  gen->SetInputData(volume);
  gen->SetCameraModel(vtkProxyImageGenerator::PERSPECTIVE);
  const double c = 23.5; // the volume's centre; the report's view direction (0.45, -0.8, 0.4)
  gen->SetCameraPosition(c + 0.45 * 130.0, c - 0.8 * 130.0, c + 0.4 * 130.0);
  gen->SetCameraFocalPoint(c, c, c);
  gen->SetCameraViewUp(0, 0, 1);
  gen->SetCameraViewAngle(30.0);
  gen->SetImageSize(Size, Size);
  gen->SetGenerateDepth(false);
  gen->SetNumberOfIntervals(L);
  gen->SetIntervalSpacing(spacing);
  gen->SetScalarOpacityFunction(map);
  gen->SetColorTransferFunction(colours);
  gen->SetScalarOpacityUnitDistance(1.0); // one voxel, as in the report
  return gen;
}

std::vector<double> Edges(vtkImageData* out)
{
  std::vector<double> e;
  vtkDataArray* a = out->GetFieldData()->GetArray("IntervalEdges");
  for (vtkIdType k = 0; a && k < a->GetNumberOfTuples(); ++k)
  {
    e.push_back(a->GetTuple1(k));
  }
  return e;
}

bool ValidEdges(const std::vector<double>& e, int L)
{
  if (static_cast<int>(e.size()) != L + 1)
  {
    return false;
  }
  for (std::size_t k = 0; k < e.size(); ++k)
  {
    if (!std::isfinite(e[k]) || (k > 0 && !(e[k] > e[k - 1])))
    {
      return false;
    }
  }
  return true;
}

/// PSNR of the interval-centre rebuild against the Reference.
double RebuildPsnr(vtkImageData* out, vtkColorTransferFunction* colours)
{
  const std::vector<double> e = Edges(out);
  const int L = static_cast<int>(e.size()) - 1;
  vtkFloatArray* att = PointArray(out, "Attenuation");
  vtkFloatArray* ref = PointArray(out, "Reference");
  if (!att || !ref || L < 1)
  {
    return -1.0;
  }
  std::vector<double> rgb(3 * L);
  for (int k = 0; k < L; ++k)
  {
    colours->GetColor(0.5 * (e[k] + e[k + 1]), &rgb[3 * k]);
  }
  vtkNew<vtkFloatArray> rebuilt;
  rebuilt->SetNumberOfComponents(3);
  rebuilt->SetNumberOfTuples(att->GetNumberOfTuples());
  for (vtkIdType p = 0; p < att->GetNumberOfTuples(); ++p)
  {
    double c[3] = { 0, 0, 0 };
    for (int k = 0; k < L; ++k)
    {
      const double a = att->GetComponent(p, k);
      for (int j = 0; j < 3; ++j)
      {
        c[j] += a * rgb[3 * k + j];
      }
    }
    rebuilt->SetTuple(p, c);
  }
  return testing::Psnr(rebuilt, ref, 3);
}
} // namespace

int main()
{
  vtkNew<vtkProxyAnalyticVolume> blobs;
  blobs->SetShape(vtkProxyAnalyticVolume::ASYMMETRIC_BLOBS);
  blobs->SetDimensions(48, 48, 48);
  blobs->Update();
  vtkImageData* volume = blobs->GetOutput();
  auto map = FamilyMap();
  auto colours = QuickColours();

  // ---- Equal Attenuation beats uniform intervals at L = 8 -----------------------------------
  {
    const int L = 8;
    double psnr[3] = { 0, 0, 0 };
    for (int spacing : { vtkProxyImageGenerator::UNIFORM, vtkProxyImageGenerator::EQUAL_COUNT,
           vtkProxyImageGenerator::EQUAL_ATTENUATION })
    {
      auto gen = MakeGenerator(volume, map, colours, spacing, L);
      vtkNew<testing::MessageObserver> obs;
      obs->Watch(gen);
      CHECK(Run(gen));
      CHECK(obs->Errors == 0 && obs->Warnings == 0);
      CHECK(ValidEdges(Edges(gen->GetOutput()), L));
      psnr[spacing] = RebuildPsnr(gen->GetOutput(), colours);
    }
    std::cout << "interval-centre rebuild at L = 8: uniform " << psnr[0] << " dB, Equal Count "
              << psnr[1] << " dB, Equal Attenuation " << psnr[2] << " dB" << std::endl;
    // Measured here: uniform 49.9 dB, Equal Count 47.7 dB, Equal Attenuation 53.9 dB (+4.0 dB);
    // floor +3 dB (the target), a 1 dB margin under the measured gain.
    CHECK(psnr[2] - psnr[0] >= 3.0);
  }

  // ---- Equal Count: only the visible voxels count ------------------------------------------
  {
    const int L = 8;
    auto upper = vtkSmartPointer<vtkPiecewiseFunction>::New();
    upper->AddPoint(0.0, 0.0);
    upper->AddPoint(0.5, 0.0);
    upper->AddPoint(0.5001, 0.05);
    upper->AddPoint(1.0, 0.05);
    for (double share : { 0.0, 0.4 })
    {
      auto gen = MakeGenerator(volume, upper, colours, vtkProxyImageGenerator::EQUAL_COUNT, L);
      gen->SetUniformIntervalShare(share);
      CHECK(Run(gen));
      const std::vector<double> e = Edges(gen->GetOutput());
      CHECK(ValidEdges(e, L));
      int below = 0;
      for (int k = 1; k < L; ++k)
      {
        below += e[k] < 0.5 ? 1 : 0;
      }
      std::cout << "Equal Count, map transparent below 0.5, share " << share << ": " << below
                << " inner edge(s) below 0.5" << std::endl;
      CHECK(share == 0.0 ? below == 0 : below >= 1);
    }
  }

  // ---- hard cases --------------------------------------------------------------------------
  {
    const int L = 8;
    // All transparent: uniform intervals, with a warning.
    auto zero = testing::ConstantOpacity(0.0, 0.0, 1.0);
    for (int spacing : { vtkProxyImageGenerator::EQUAL_COUNT, vtkProxyImageGenerator::EQUAL_ATTENUATION })
    {
      auto gen = MakeGenerator(volume, zero, colours, spacing, L);
      vtkNew<testing::MessageObserver> obs;
      obs->Watch(gen);
      CHECK(Run(gen));
      CHECK(obs->Errors == 0 && obs->Warnings == 1);
      const std::vector<double> e = Edges(gen->GetOutput());
      CHECK(ValidEdges(e, L));
      const double lo = e.front(), hi = e.back();
      for (int k = 0; k <= L && ValidEdges(e, L); ++k)
      {
        CHECK_NEAR(e[k], lo + (hi - lo) * k / L, 1e-9 * (hi - lo));
      }
    }
    // Opaque everywhere, and NaN voxels: valid edges, finite proxies.
    auto opaque = testing::ConstantOpacity(1.0, 0.0, 1.0);
    vtkNew<vtkImageData> dirty;
    dirty->DeepCopy(volume);
    vtkFloatArray* s = vtkFloatArray::SafeDownCast(dirty->GetPointData()->GetScalars());
    for (vtkIdType i = 0; s && i < s->GetNumberOfTuples(); i += 97)
    {
      s->SetValue(i, std::numeric_limits<float>::quiet_NaN());
    }
    for (vtkImageData* input : { volume, static_cast<vtkImageData*>(dirty) })
    {
      for (vtkPiecewiseFunction* f : { opaque.GetPointer(), map.GetPointer() })
      {
        auto gen = MakeGenerator(input, f, colours, vtkProxyImageGenerator::EQUAL_ATTENUATION, L);
        vtkNew<testing::MessageObserver> obs;
        obs->Watch(gen);
        CHECK(Run(gen));
        CHECK(obs->Errors == 0);
        CHECK(ValidEdges(Edges(gen->GetOutput()), L));
        CHECK(testing::CheckInvariants(gen->GetOutput(), "adaptive hard case") == 0);
      }
    }
    // Bad settings: refused.
    for (double share : { -0.1, 1.0, std::numeric_limits<double>::quiet_NaN() })
    {
      auto gen = MakeGenerator(volume, map, colours, vtkProxyImageGenerator::EQUAL_ATTENUATION, L);
      gen->SetUniformIntervalShare(share);
      vtkNew<testing::MessageObserver> obs;
      obs->Watch(gen);
      Run(gen);
      CHECK(obs->Errors >= 1 && obs->LastError.find("UniformIntervalShare") != std::string::npos);
    }
    for (double exponent : { 0.0, 1.5, std::numeric_limits<double>::infinity() })
    {
      auto gen = MakeGenerator(volume, map, colours, vtkProxyImageGenerator::EQUAL_ATTENUATION, L);
      gen->SetAttenuationExponent(exponent);
      vtkNew<testing::MessageObserver> obs;
      obs->Watch(gen);
      Run(gen);
      CHECK(obs->Errors >= 1 && obs->LastError.find("AttenuationExponent") != std::string::npos);
    }
    {
      auto gen = MakeGenerator(volume, map, colours, 3, L);
      vtkNew<testing::MessageObserver> obs;
      obs->Watch(gen);
      Run(gen);
      CHECK(obs->Errors >= 1 && obs->LastError.find("IntervalSpacing") != std::string::npos);
    }
  }
  return testing::Finish("TestGeneratorAdaptiveIntervals");
}
