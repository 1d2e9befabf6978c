/**
 * Makes the small bundles the proxyimages-render tests read, into the directory argv[1]:
 * - perspective.pxi.exr: Nested Shells 32^3, 48x40 pixels, two depth layers, Reference,
 *   no colour model;
 * - orthographic.pxi.exr, distortion.pxi.exr: the same with the other camera models;
 * - model.pxi.exr: perspective proxies (L = 8) with a colour model fitted on two maps;
 * - set.pxi.exr: a camera set (Ring of 4, Overscan 0.1) of perspective proxies with two depth
 *   layers and depth segments (Interval Runs, at most 8), a bundle of format 2;
 * - truncated.pxi.exr (the first bundle cut in half) and notabundle.pxi.exr (text);
 * - maps.json: a ParaView preset file with two opacity presets, and bad.json (not JSON).
 */
#include "vtkColorTransferFunction.h"
#include "vtkImageData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkProxyAnalyticVolume.h"
#include "vtkProxyColorModel.h"
#include "vtkProxyImageBundleWriter.h"
#include "vtkProxyImageGenerator.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

namespace
{
vtkSmartPointer<vtkPiecewiseFunction> Map(double outer, double inner)
{
  auto f = vtkSmartPointer<vtkPiecewiseFunction>::New();
  for (int i = 0; i <= 32; ++i)
  {
    const double x = i / 32.0;
    const double y = 0.004 + outer * std::exp(-std::pow((x - 0.9) / 0.06, 2)) +
      inner * std::exp(-std::pow((x - 0.75) / 0.06, 2));
    f->AddPoint(x, y);
  }
  return f;
}

// The proxies of `vol` (Single: an image; with `set`, a Ring of 4 views with depth segments).
vtkSmartPointer<vtkDataObject> GenerateAny(
  vtkProxyAnalyticVolume* vol, vtkPiecewiseFunction* map, int model, int intervals, bool set)
{
  vtkNew<vtkColorTransferFunction> lut;
  lut->AddRGBPoint(0.0, 0.2, 0.3, 0.8);
  lut->AddRGBPoint(0.5, 0.9, 0.9, 0.3);
  lut->AddRGBPoint(1.0, 0.8, 0.1, 0.1);
  vtkNew<vtkProxyImageGenerator> gen;
  gen->SetInputConnection(vol->GetOutputPort());
  gen->SetCameraModel(model);
  gen->SetImageSize(48, 40);
  gen->SetNumberOfIsoValues(2);
  gen->SetIsoValue(0, 0.6);
  gen->SetIsoValue(1, 0.85);
  gen->SetNumberOfIntervals(intervals);
  gen->SetIntervalRange(0.0, 1.0);
  gen->SetScalarOpacityFunction(map);
  gen->SetColorTransferFunction(lut);
  gen->SetCameraPosition(15.5 + 20.0, -60.0, 30.0);
  gen->SetCameraFocalPoint(15.5, 15.5, 15.5);
  gen->SetCameraViewUp(0, 0, 1);
  gen->SetCameraParallelScale(22.0);
  if (set)
  {
    gen->SetCameraSet(vtkProxyImageGenerator::RING);
    gen->SetNumberOfViews(4);
    gen->SetOverscan(0.1);
    gen->SetDepthSegments(vtkProxyImageGenerator::INTERVAL_RUNS);
    gen->SetMaximumSegments(8);
  }
  gen->Update();
  vtkSmartPointer<vtkDataObject> out;
  out.TakeReference(gen->GetOutputDataObject(0)->NewInstance());
  out->DeepCopy(gen->GetOutputDataObject(0));
  return out;
}

vtkSmartPointer<vtkImageData> Generate(
  vtkProxyAnalyticVolume* vol, vtkPiecewiseFunction* map, int model, int intervals)
{
  return vtkImageData::SafeDownCast(GenerateAny(vol, map, model, intervals, false));
}

bool Write(vtkDataObject* img, const std::string& path)
{
  vtkNew<vtkProxyImageBundleWriter> w;
  w->SetInputData(img);
  w->SetFileName(path.c_str());
  w->SetPrecision(vtkProxyImageBundleWriter::PRECISION_FLOAT);
  if (w->Write() != 1 || w->GetErrorCode() != 0)
  {
    std::cerr << "could not write " << path << std::endl;
    return false;
  }
  return true;
}

bool WriteText(const std::string& path, const std::string& text)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  return static_cast<bool>(out);
}
} // namespace

int main(int argc, char** argv)
{
  if (argc != 2)
  {
    std::cerr << "usage: MakeHeadlessBundles DIRECTORY" << std::endl;
    return 2;
  }
  const std::string dir = argv[1];
  vtkNew<vtkProxyAnalyticVolume> vol;
  vol->SetShape(vtkProxyAnalyticVolume::NESTED_SHELLS);
  vol->SetDimensions(32, 32, 32);
  auto m0 = Map(0.25, 0.0);
  auto m1 = Map(0.0, 0.25);

  bool ok = Write(Generate(vol, m0, 0, 16), dir + "/perspective.pxi.exr") &&
    Write(Generate(vol, m0, 1, 16), dir + "/orthographic.pxi.exr") &&
    Write(Generate(vol, m0, 2, 16), dir + "/distortion.pxi.exr") &&
    Write(GenerateAny(vol, m0, 0, 16, true), dir + "/set.pxi.exr");

  vtkNew<vtkProxyColorModel> cm;
  cm->AddInputData(Generate(vol, m0, 0, 8));
  cm->AddInputData(Generate(vol, m1, 0, 8));
  cm->SetNumberOfClusters(8);
  cm->Update();
  ok = ok && cm->GetOutput()->GetNumberOfPoints() > 0 && Write(cm->GetOutput(), dir + "/model.pxi.exr");

  // A truncated bundle: the first half of a good one.
  std::ifstream in(dir + "/perspective.pxi.exr", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ok = ok && bytes.size() > 100 &&
    WriteText(dir + "/truncated.pxi.exr", bytes.substr(0, bytes.size() / 2)) &&
    WriteText(dir + "/notabundle.pxi.exr", "this is not an OpenEXR file\n");

  // ParaView preset files (as "Save preset" writes them): opacity Points are x, y, mid, sharp.
  ok = ok &&
    WriteText(dir + "/maps.json",
      "[\n"
      "  {\n"
      "    \"ColorSpace\" : \"RGB\",\n"
      "    \"Name\" : \"inner shell\",\n"
      "    \"RGBPoints\" : [0.0, 0.2, 0.3, 0.8, 1.0, 0.8, 0.1, 0.1],\n"
      "    \"Points\" : [0.0, 0.004, 0.5, 0.0, 0.7, 0.004, 0.5, 0.0, 0.75, 0.25, 0.5, 0.0,\n"
      "                  0.8, 0.004, 0.5, 0.0, 1.0, 0.004, 0.5, 0.0]\n"
      "  },\n"
      "  {\n"
      "    \"Name\" : \"outer shell\",\n"
      "    \"RGBPoints\" : [0.0, 0.2, 0.3, 0.8, 1.0, 0.8, 0.1, 0.1],\n"
      "    \"Points\" : [0.0, 0.004, 0.5, 0.0, 0.85, 0.004, 0.5, 0.0, 0.9, 0.25, 0.5, 0.0,\n"
      "                  0.95, 0.004, 0.5, 0.0, 1.0, 0.004, 0.5, 0.0]\n"
      "  }\n"
      "]\n") &&
    WriteText(dir + "/bad.json", "[ { \"Name\": \"x\", \"Points\": [0, 0.5, 0.5, 0,] } ]\n");
  if (!ok)
  {
    std::cerr << "MakeHeadlessBundles: failed" << std::endl;
    return 1;
  }
  std::cout << "bundles written to " << dir << std::endl;
  return 0;
}
