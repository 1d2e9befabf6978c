/**
 * @brief   Helpers of the proxy bundle tests (TestBundle*): proxies of an analytic volume with
 *          extra field data, writing and reading bundles, comparing data sets, and rewriting a
 *          bundle with OpenEXR to craft damaged files.
 */
#ifndef BundleTestHelpers_h
#define BundleTestHelpers_h

#include "TestHelpers.h"
#include "VtkTestHelpers.h"

#include "vtkColorTransferFunction.h"
#include "vtkExecutive.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkProxyAnalyticVolume.h"
#include "vtkProxyImageBundleReader.h"
#include "vtkProxyImageBundleWriter.h"
#include "vtkProxyImageGenerator.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputPart.h>
#include <ImfMultiPartInputFile.h>
#include <ImfMultiPartOutputFile.h>
#include <ImfOutputPart.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

namespace testing
{
inline std::string OutputPath(const std::string& name)
{
  const char* dir = std::getenv("PROXYIMAGES_TEST_OUTPUT");
  return std::string(dir ? dir : ".") + "/" + name;
}

inline std::vector<char> FileBytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::vector<char>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

inline void WriteBytes(const std::string& path, const std::vector<char>& bytes)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

/**
 * Proxies of the nested-shells phantom (every proxy kind, two depth layers, 16 intervals) with
 * the given camera model, plus extra field data of every storable type, as a later colour model
 * will add.
 */
inline vtkSmartPointer<vtkImageData> MakeProxies(
  int cameraModel, int w = 48, int h = 40, int depthSegments = 0, int maximumSegments = 16)
{
  vtkNew<vtkProxyAnalyticVolume> vol;
  vol->SetShape(vtkProxyAnalyticVolume::NESTED_SHELLS);
  vol->SetDimensions(40, 40, 40);
  vtkNew<vtkPiecewiseFunction> op;
  op->AddPoint(0.0, 0.0);
  op->AddPoint(0.3, 0.02);
  op->AddPoint(0.75, 0.4);
  op->AddPoint(1.0, 0.1);
  vtkNew<vtkColorTransferFunction> ctf;
  ctf->AddRGBPoint(0.0, 0.1, 0.1, 0.3);
  ctf->AddRGBPoint(0.4, 0.3, 0.55, 0.9);
  ctf->AddRGBPoint(1.0, 1.0, 0.9, 0.8);
  vtkNew<vtkProxyImageGenerator> gen;
  gen->SetInputConnection(vol->GetOutputPort());
  gen->SetCameraModel(cameraModel);
  gen->SetImageSize(w, h);
  gen->SetNumberOfIsoValues(2);
  gen->SetIsoValue(0, 0.6);
  gen->SetIsoValue(1, 0.85);
  gen->SetNumberOfIntervals(16);
  gen->SetScalarOpacityFunction(op);
  gen->SetColorTransferFunction(ctf);
  gen->SetDepthSegments(depthSegments);
  gen->SetMaximumSegments(maximumSegments);
  gen->Update();
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->DeepCopy(gen->GetOutput());

  vtkFieldData* fd = img->GetFieldData();
  vtkNew<vtkIntArray> ints;
  ints->SetName("ColorModelClusterSizes");
  for (int v : { 3, -7, 2147483647, 0, 12 })
  {
    ints->InsertNextValue(v);
  }
  fd->AddArray(ints);
  vtkNew<vtkDoubleArray> coeffs;
  coeffs->SetName("ColorModelCoefficients");
  coeffs->SetNumberOfComponents(3);
  coeffs->SetNumberOfTuples(4);
  for (int i = 0; i < 12; ++i)
  {
    coeffs->SetValue(i, std::sqrt(2.0) * (i - 5) * 1e-3 + (i == 7 ? 1e300 : 0.0));
  }
  fd->AddArray(coeffs);
  vtkNew<vtkFloatArray> one;
  one->SetName("ColorModelScale");
  one->InsertNextValue(0.1f);
  fd->AddArray(one);
  vtkNew<vtkStringArray> labels;
  labels->SetName("ColorModelLabels");
  labels->InsertNextValue("skin");
  labels->InsertNextValue("");
  labels->InsertNextValue("bone, dense");
  fd->AddArray(labels);
  vtkNew<vtkUnsignedCharArray> flags;
  flags->SetName("ColorModelFlags");
  flags->SetNumberOfComponents(2);
  flags->InsertNextTuple2(0, 255);
  flags->InsertNextTuple2(7, 1);
  fd->AddArray(flags);
  vtkNew<vtkDoubleArray> empty;
  empty->SetName("EmptyList");
  fd->AddArray(empty);
  return img;
}

inline bool WriteBundle(vtkImageData* img, const std::string& path, int precision,
  int compression, MessageObserver* obs = nullptr)
{
  vtkNew<vtkProxyImageBundleWriter> w;
  if (obs)
  {
    obs->Watch(w);
  }
  w->SetInputData(img);
  w->SetFileName(path.c_str());
  w->SetPrecision(precision);
  w->SetCompression(compression);
  return w->Write() == 1 && w->GetErrorCode() == 0;
}

/// Reads a bundle; `ok` is the pipeline's success flag.
inline vtkSmartPointer<vtkImageData> ReadBundle(
  const std::string& path, bool& ok, MessageObserver* obs = nullptr)
{
  vtkNew<vtkProxyImageBundleReader> r;
  if (obs)
  {
    obs->Watch(r);
    obs->Watch(r->GetExecutive());
  }
  r->SetFileName(path.c_str());
  ok = r->GetExecutive()->Update() != 0;
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->ShallowCopy(r->GetOutput());
  return out;
}

/// True when the data set is empty: no points and no arrays (what a failed read must give).
inline bool IsEmpty(vtkImageData* img)
{
  return img->GetNumberOfPoints() == 0 && img->GetPointData()->GetNumberOfArrays() == 0 &&
    (!img->GetFieldData() || img->GetFieldData()->GetNumberOfArrays() == 0);
}

/// One part of a bundle decoded as float planes (bottom-up as EXR stores them: top row first).
struct ExrPart
{
  Imf::Header Header;
  std::vector<std::string> Channels;
  std::vector<std::vector<float>> Planes;
};

inline std::vector<ExrPart> ReadExrParts(const std::string& path)
{
  std::vector<ExrPart> parts;
  Imf::MultiPartInputFile file(path.c_str());
  for (int p = 0; p < file.parts(); ++p)
  {
    ExrPart part;
    part.Header = file.header(p);
    const Imath::Box2i dw = part.Header.dataWindow();
    const int w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;
    Imf::InputPart in(file, p);
    Imf::FrameBuffer fb;
    for (auto c = part.Header.channels().begin(); c != part.Header.channels().end(); ++c)
    {
      part.Channels.push_back(c.name());
    }
    part.Planes.resize(part.Channels.size());
    for (std::size_t c = 0; c < part.Channels.size(); ++c)
    {
      part.Planes[c].assign(static_cast<std::size_t>(w) * h, 0.0f);
      char* base = reinterpret_cast<char*>(part.Planes[c].data()) -
        (static_cast<std::ptrdiff_t>(dw.min.x) + static_cast<std::ptrdiff_t>(dw.min.y) * w) * 4;
      fb.insert(part.Channels[c], Imf::Slice(Imf::FLOAT, base, 4, 4 * static_cast<std::size_t>(w)));
    }
    in.setFrameBuffer(fb);
    in.readPixels(dw.min.y, dw.max.y);
    parts.push_back(part);
  }
  return parts;
}

/// Writes parts (float channels; each part's planes must match its header's data window).
inline void WriteExrParts(const std::string& path, std::vector<ExrPart>& parts)
{
  std::vector<Imf::Header> headers;
  for (auto& p : parts)
  {
    Imf::Header h = p.Header;
    Imf::ChannelList cl;
    for (auto c = h.channels().begin(); c != h.channels().end(); ++c)
    {
      Imf::Channel ch = c.channel();
      ch.type = Imf::FLOAT;
      cl.insert(c.name(), ch);
    }
    h.channels() = cl;
    headers.push_back(h);
  }
  Imf::MultiPartOutputFile file(path.c_str(), headers.data(), static_cast<int>(headers.size()));
  for (std::size_t p = 0; p < parts.size(); ++p)
  {
    const Imath::Box2i dw = headers[p].dataWindow();
    const int w = dw.max.x - dw.min.x + 1;
    Imf::OutputPart out(file, static_cast<int>(p));
    Imf::FrameBuffer fb;
    std::size_t c = 0;
    for (auto it = headers[p].channels().begin(); it != headers[p].channels().end(); ++it, ++c)
    {
      const Imf::Channel& ch = it.channel();
      const std::size_t rowPixels = static_cast<std::size_t>(w / ch.xSampling);
      char* base = reinterpret_cast<char*>(parts[p].Planes[c].data()) -
        (static_cast<std::ptrdiff_t>(dw.min.x / ch.xSampling) +
          static_cast<std::ptrdiff_t>(dw.min.y / ch.ySampling) * rowPixels) * 4;
      fb.insert(it.name(), Imf::Slice(Imf::FLOAT, base, 4, 4 * rowPixels, ch.xSampling, ch.ySampling));
    }
    out.setFrameBuffer(fb);
    out.writePixels(dw.max.y - dw.min.y + 1);
  }
}
}

#endif
