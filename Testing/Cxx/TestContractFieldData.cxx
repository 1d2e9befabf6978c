/**
 * The proxy data contract (ProxyImages::Contract):
 * 1. the camera-model enum, its names and ProxyCameraModels.glsl agree (the file holds exactly the
 *    three #defines), and the generator's CameraModels take the same values;
 * 2. for each camera model, the field-data readers read back what the generator wrote, and the
 *    writers, given what the readers read, rebuild the generator's field data exactly: the
 *    same names in the same order, the same array types, components and values;
 * 3. the readers refuse missing entries with a message naming them;
 * 4. the colour-model writer and reader round-trip; vtkProxyThreading names a backend.
 */
#include "ColorModel.h"
#include "ProxyContract.h"
#include "ProxyFieldData.h"
#include "TestHelpers.h"
#include "vtkProxyImageGenerator.h"
#include "vtkProxyThreading.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkProxyAnalyticVolume.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace proxyimages;
namespace fields = proxyimages::contract::fields;

namespace
{
static_assert(vtkProxyImageGenerator::PERSPECTIVE == static_cast<int>(CameraModelType::Perspective), "");
static_assert(vtkProxyImageGenerator::ORTHOGRAPHIC == static_cast<int>(CameraModelType::Orthographic), "");
static_assert(vtkProxyImageGenerator::VOLUME_DISTORTION ==
    static_cast<int>(CameraModelType::VolumeDistortion), "");

void CheckEnumAndGlsl()
{
  for (int m = 0; m < CameraModelCount; ++m)
  {
    const auto model = static_cast<CameraModelType>(m);
    CHECK(std::strcmp(CameraModelString(model), CameraModelName(model)) == 0);
    CameraModelType back = CameraModelType::Perspective;
    CHECK(CameraModelFromString(CameraModelNames[m], back) && back == model);
  }
  CameraModelType unchanged = CameraModelType::Orthographic;
  CHECK(!CameraModelFromString("Fisheye", unchanged) && unchanged == CameraModelType::Orthographic);
  CHECK(!CameraModelFromString(nullptr, unchanged));
  CHECK(std::strcmp(CameraModelString(static_cast<CameraModelType>(7)), "Unknown") == 0);

  std::ifstream in(PROXYIMAGES_CONTRACT_DIR "/ProxyCameraModels.glsl");
  CHECK(in.good());
  std::vector<std::string> defines;
  std::string line;
  while (std::getline(in, line))
  {
    if (line.rfind("#", 0) == 0)
    {
      defines.push_back(line);
    }
    else
    {
      CHECK(line.empty() || line.rfind("//", 0) == 0); // comments only, besides the defines
    }
  }
  const std::vector<std::string> expected = { "#define PROXY_CAMERA_PERSPECTIVE 0",
    "#define PROXY_CAMERA_ORTHOGRAPHIC 1", "#define PROXY_CAMERA_VOLUME_DISTORTION 2" };
  CHECK(defines == expected);
}

vtkSmartPointer<vtkImageData> Generate(int model)
{
  vtkNew<vtkProxyAnalyticVolume> vol;
  vol->SetShape(vtkProxyAnalyticVolume::NESTED_SHELLS);
  vol->SetDimensions(24, 24, 24);
  vtkNew<vtkPiecewiseFunction> op;
  op->AddPoint(0.0, 0.0);
  op->AddPoint(0.75, 0.4);
  op->AddPoint(1.0, 0.1);
  vtkNew<vtkColorTransferFunction> ctf;
  ctf->AddRGBPoint(0.0, 0.1, 0.1, 0.3);
  ctf->AddRGBPoint(1.0, 1.0, 0.9, 0.8);
  vtkNew<vtkProxyImageGenerator> gen;
  gen->SetInputConnection(vol->GetOutputPort());
  gen->SetCameraModel(model);
  gen->SetImageSize(20, 16);
  gen->SetNumberOfIsoValues(2);
  gen->SetIsoValue(0, 0.6);
  gen->SetIsoValue(1, 0.85);
  gen->SetNumberOfIntervals(6);
  gen->SetScalarOpacityFunction(op);
  gen->SetColorTransferFunction(ctf);
  gen->Update();
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->DeepCopy(gen->GetOutput());
  return img;
}

/// Same names in the same order, same classes, components and values (bit for bit).
void CheckSameFieldData(vtkFieldData* a, vtkFieldData* b, const std::string& where)
{
  CHECK(a->GetNumberOfArrays() == b->GetNumberOfArrays());
  for (int i = 0; i < a->GetNumberOfArrays() && i < b->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* x = a->GetAbstractArray(i);
    vtkAbstractArray* y = b->GetAbstractArray(i);
    const bool same = std::strcmp(x->GetName(), y->GetName()) == 0 &&
      std::strcmp(x->GetClassName(), y->GetClassName()) == 0 &&
      x->GetNumberOfComponents() == y->GetNumberOfComponents() &&
      x->GetNumberOfValues() == y->GetNumberOfValues();
    bool values = same;
    for (vtkIdType v = 0; values && v < x->GetNumberOfValues(); ++v)
    {
      values = x->GetVariantValue(v) == y->GetVariantValue(v);
    }
    if (!values)
    {
      std::cerr << where << ": entry " << i << " " << x->GetName() << " (" << x->GetClassName()
                << ") vs " << y->GetName() << " (" << y->GetClassName() << ") differ\n";
    }
    CHECK(values);
  }
}

void CheckGeneratorFields(int model)
{
  const std::string where = std::string("camera ") + CameraModelNames[model];
  vtkSmartPointer<vtkImageData> img = Generate(model);
  fielddata::GeneratorFields f;
  std::string error;
  CHECK(fielddata::ReadGeneratorFields(img, f, error));
  CHECK(error.empty());
  CHECK(static_cast<int>(f.Camera.Model) == model);
  CHECK(f.Camera.Width == 20 && f.Camera.Height == 16);
  CHECK(f.IntervalEdges.size() == 7);
  CHECK(f.IsoValues.size() == 2 && f.IsoValues[0] == 0.6 && f.IsoValues[1] == 0.85);
  CHECK(f.Maps.Opacity.size() == contract::GenerationTableSize);
  CHECK(f.Maps.Color.size() == 3 * contract::GenerationTableSize);
  CHECK(f.Maps.Edges == f.IntervalEdges);
  CHECK(!f.ScalarArrayName.empty());
  CHECK(f.ScalarRange[0] <= f.ScalarRange[1]);
  CHECK(f.VolumeBounds[1] > f.VolumeBounds[0]);

  vtkNew<vtkFieldData> rebuilt;
  fielddata::WriteGeneratorFields(rebuilt, f);
  CheckSameFieldData(img->GetFieldData(), rebuilt, where);

  // Writers replace: writing again keeps the count and the order.
  fielddata::WriteGeneratorFields(rebuilt, f);
  CheckSameFieldData(img->GetFieldData(), rebuilt, where + " (written twice)");

  // Missing entries are named.
  for (const char* name : { fields::IntervalEdges, fields::ScalarRange, fields::VolumeBounds,
         fields::SampleDistance, fields::GenerationOpacityTable })
  {
    vtkNew<vtkImageData> damaged;
    damaged->DeepCopy(img);
    damaged->GetFieldData()->RemoveArray(name);
    error.clear();
    CHECK(!fielddata::ReadGeneratorFields(damaged, f, error));
    CHECK(error.find(name) != std::string::npos);
  }
  vtkNew<vtkImageData> noCamera;
  noCamera->DeepCopy(img);
  noCamera->GetFieldData()->RemoveArray(fields::CameraPosition);
  CameraSpec spec;
  CHECK(!fielddata::ReadCamera(noCamera, spec, error));
}

void CheckModelRoundTrip()
{
  const int L = 3, K = 2;
  std::vector<float> packed(static_cast<std::size_t>(K) * (4 * L + 3));
  for (std::size_t i = 0; i < packed.size(); ++i)
  {
    packed[i] = 0.01f * static_cast<float>(i % 17);
  }
  ColorModel model;
  std::string error;
  CHECK(model.SetPacked(L, K, packed, &error));
  const std::vector<double> edges = { 0.0, 0.25, 0.5, 1.0 };
  vtkNew<vtkFieldData> fd;
  fielddata::WriteModel(fd, model, edges, 2, 1, 2, 0.5, { 10, 20 });
  ColorModel back;
  std::vector<double> backEdges;
  CHECK(fielddata::ReadModel(fd, back, backEdges, error));
  CHECK(back.Packed() == packed && backEdges == edges);
  CHECK(fd->GetArray(fields::ColorModelClusterSizes) != nullptr);
  fd->RemoveArray(fields::ColorModelShape);
  CHECK(!fielddata::ReadModel(fd, back, backEdges, error));
}
}

/// Claims one more segment than the arrays hold.
void WriteDepthSegmentsMismatch(vtkImageData* proxies)
{
  int mode = 0, maximum = 0;
  std::string error;
  fielddata::ReadDepthSegments(proxies->GetFieldData(), mode, maximum, error);
  fielddata::WriteDepthSegments(proxies->GetFieldData(), mode, maximum + 1);
}

/// DepthSegments / MaximumSegments: absent reads as Off, both modes round-trip, the generator's
/// enum matches the names, bad entries are refused with a message.
void CheckDepthSegments()
{
  static_assert(vtkProxyImageGenerator::INTERVAL_RUNS == 1 && vtkProxyImageGenerator::EQUAL_OPACITY == 2,
    "DepthSegments values and contract::DepthSegmentNames disagree");
  CHECK(std::strcmp(contract::DepthSegmentNames[1], "Interval Runs") == 0);
  CHECK(std::strcmp(contract::DepthSegmentNames[2], "Equal Opacity") == 0);
  vtkNew<vtkFieldData> fd;
  int mode = -1, maximum = -1;
  std::string error;
  CHECK(fielddata::ReadDepthSegments(fd, mode, maximum, error) && mode == 0 && maximum == 0);
  fielddata::WriteDepthSegments(fd, 0, 16);
  CHECK(fd->GetNumberOfArrays() == 0); // Off writes nothing
  for (int m : { 1, 2 })
  {
    fielddata::WriteDepthSegments(fd, m, 8);
    CHECK(fielddata::ReadDepthSegments(fd, mode, maximum, error) && mode == m && maximum == 8);
  }
  CHECK(fd->GetNumberOfArrays() == 2); // replaced, not appended
  fd->RemoveArray(fields::MaximumSegments);
  CHECK(!fielddata::ReadDepthSegments(fd, mode, maximum, error));
  CHECK(error.find(fields::MaximumSegments) != std::string::npos);
  vtkNew<vtkStringArray> unknown;
  unknown->SetName(fields::DepthSegments);
  unknown->InsertNextValue("Sometimes");
  fd->RemoveArray(fields::DepthSegments);
  fd->AddArray(unknown);
  CHECK(!fielddata::ReadDepthSegments(fd, mode, maximum, error));
  CHECK(error.find(fields::DepthSegments) != std::string::npos);

  // The generator's segment arrays agree with its field data; a mismatch is refused.
  vtkNew<vtkProxyAnalyticVolume> vol;
  vol->SetDimensions(20, 20, 20);
  vtkNew<vtkProxyImageGenerator> gen;
  gen->SetInputConnection(vol->GetOutputPort());
  gen->SetImageSize(12, 10);
  gen->SetDepthSegments(vtkProxyImageGenerator::EQUAL_OPACITY);
  gen->SetMaximumSegments(5);
  gen->Update();
  vtkImageData* out = gen->GetOutput();
  const float *color = nullptr, *depth = nullptr, *count = nullptr;
  CHECK(fielddata::ReadSegmentArrays(out, mode, maximum, color, depth, count, error));
  CHECK(mode == 2 && maximum == 5 && color && depth && count);
  vtkNew<vtkImageData> copy;
  copy->DeepCopy(out);
  WriteDepthSegmentsMismatch(copy);
  CHECK(!fielddata::ReadSegmentArrays(copy, mode, maximum, color, depth, count, error));
  CHECK(error.find("SegmentColor") != std::string::npos && !color);
  gen->SetDepthSegments(vtkProxyImageGenerator::SEGMENTS_OFF);
  gen->Update();
  CHECK(fielddata::ReadSegmentArrays(gen->GetOutput(), mode, maximum, color, depth, count, error));
  CHECK(mode == 0 && !color && !depth && !count);
}

int main()
{
  CheckEnumAndGlsl();
  CheckDepthSegments();
  for (int m = 0; m < CameraModelCount; ++m)
  {
    CheckGeneratorFields(m);
  }
  CheckModelRoundTrip();
  const char* backend = vtkProxyThreading::GetParallelBackend();
  CHECK(backend && *backend);
  return testing::Finish("TestContractFieldData");
}
