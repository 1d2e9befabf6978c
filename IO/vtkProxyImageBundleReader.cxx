#include "vtkProxyImageBundleReader.h"

#include "ProxyBundleFormat.h"

#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <vtksys/SystemTools.hxx>

#include <ImfChannelList.h>
#include <ImfDoubleAttribute.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputPart.h>
#include <ImfIntAttribute.h>
#include <ImfMultiPartInputFile.h>
#include <ImfPartType.h>
#include <ImfStdIO.h>
#include <ImfThreading.h>
#include <ImfStringAttribute.h>
#include <ImfStringVectorAttribute.h>
#include <ImfVecAttribute.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <set>
#include <sstream>
#include <vector>

namespace bundle = proxyimages::bundle;

vtkStandardNewMacro(vtkProxyImageBundleReader);

namespace
{
std::string Join(const std::vector<std::string>& v)
{
  std::string s;
  for (const std::string& x : v)
  {
    s += (s.empty() ? "" : ", ") + x;
  }
  return s;
}

/// What the headers say about one point array.
struct PartInfo
{
  int Part = -1;
  std::string Array;
  std::vector<std::string> Channels;
  double Scale = 1.0;
};
}

//------------------------------------------------------------------------------
vtkProxyImageBundleReader::vtkProxyImageBundleReader()
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(1);
}

//------------------------------------------------------------------------------
vtkProxyImageBundleReader::~vtkProxyImageBundleReader()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
void vtkProxyImageBundleReader::SetMemoryBuffer(const void* buffer)
{
  if (this->MemoryBuffer != buffer)
  {
    this->MemoryBuffer = buffer;
    this->Modified();
  }
}

void vtkProxyImageBundleReader::SetMemoryBufferLength(vtkIdType length)
{
  if (this->MemoryBufferLength != length)
  {
    this->MemoryBufferLength = length < 0 ? 0 : length;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkProxyImageBundleReader::CanReadFile(const char* fname)
{
  if (!fname || !vtksys::SystemTools::FileExists(fname, true))
  {
    return 0;
  }
  std::ifstream in(fname, std::ios::binary);
  unsigned char magic[4] = { 0, 0, 0, 0 };
  in.read(reinterpret_cast<char*>(magic), 4);
  // OpenEXR magic number 20000630, little-endian.
  return (in.gcount() == 4 && magic[0] == 0x76 && magic[1] == 0x2f && magic[2] == 0x31 &&
           magic[3] == 0x01)
    ? 1
    : 0;
}

//------------------------------------------------------------------------------
bool vtkProxyImageBundleReader::Read(bool headerOnly, vtkImageData* out, std::string& error)
{
  bundle::RegisterAttributeTypes();
  std::unique_ptr<Imf::IStream> stream;
  std::string source;
  if (this->MemoryBuffer)
  {
    source = "the memory buffer";
    stream.reset(new bundle::MemoryIStream(static_cast<const char*>(this->MemoryBuffer),
      static_cast<std::size_t>(this->MemoryBufferLength)));
  }
  else
  {
    if (!this->FileName || !*this->FileName)
    {
      error = "no FileName set";
      return false;
    }
    source = this->FileName;
    if (!vtksys::SystemTools::FileExists(this->FileName, true))
    {
      error = "the file " + source + " does not exist";
      return false;
    }
    try
    {
      stream.reset(new Imf::StdIFStream(this->FileName));
    }
    catch (const std::exception& e)
    {
      error = "cannot open " + source + ": " + e.what();
      return false;
    }
  }
  const std::string where = " (" + source + ")";

  try
  {
    Imf::MultiPartInputFile file(*stream, Imf::globalThreadCount(), false);
    const int nparts = file.parts();
    if (nparts < 1 || nparts > bundle::MaxParts)
    {
      error = "the file has " + std::to_string(nparts) + " parts" + where;
      return false;
    }
    const Imf::Header& h0 = file.header(0);
    const auto* version = h0.findTypedAttribute<Imf::IntAttribute>("pxi.version");
    if (!version)
    {
      error = "not a proxy image bundle: the OpenEXR file has no pxi.version attribute (an "
              "ordinary picture?)" +
        where;
      return false;
    }
    if (version->value() > bundle::FormatVersion)
    {
      error = "the bundle has format version " + std::to_string(version->value()) +
        ", newer than this reader supports (" + std::to_string(bundle::FormatVersion) +
        "); update ProxyImages" + where;
      return false;
    }
    if (version->value() < 1)
    {
      error = "the bundle has an invalid format version " + std::to_string(version->value()) + where;
      return false;
    }
    const auto* arrays = h0.findTypedAttribute<Imf::StringVectorAttribute>("pxi.arrays");
    if (!arrays || arrays->value().empty())
    {
      error = "the bundle's first part has no pxi.arrays list" + where;
      return false;
    }
    if (static_cast<int>(arrays->value().size()) > bundle::MaxParts)
    {
      error = "the bundle lists too many arrays" + where;
      return false;
    }

    // ---- Every listed array must have exactly one well-formed part ------------------------
    const Imath::Box2i dw = h0.dataWindow();
    const long long W = static_cast<long long>(dw.max.x) - dw.min.x + 1;
    const long long H = static_cast<long long>(dw.max.y) - dw.min.y + 1;
    if (W < 1 || H < 1 || W > bundle::MaxImageSize || H > bundle::MaxImageSize)
    {
      error = "the data window is " + std::to_string(W) + " x " + std::to_string(H) +
        " pixels; a bundle has 1 to " + std::to_string(bundle::MaxImageSize) + where;
      return false;
    }
    std::vector<PartInfo> infos;
    std::set<std::string> seen;
    long long totalValues = 0;
    for (const std::string& name : arrays->value())
    {
      if (!seen.insert(name).second)
      {
        error = "the array '" + name + "' is listed twice" + where;
        return false;
      }
      PartInfo info;
      info.Array = name;
      for (int p = 0; p < nparts; ++p)
      {
        const auto* a = file.header(p).findTypedAttribute<Imf::StringAttribute>("pxi.array");
        if (a && a->value() == name)
        {
          info.Part = p;
          break;
        }
      }
      if (info.Part < 0)
      {
        error = "the part of array '" + name + "' is missing: the header lists " +
          std::to_string(arrays->value().size()) + " arrays (" + Join(arrays->value()) +
          ") but the file has " + std::to_string(nparts) + " part(s)" + where;
        return false;
      }
      const Imf::Header& h = file.header(info.Part);
      const std::string partName = h.hasName() ? h.name() : std::string();
      if (!h.hasType() || h.type() != Imf::SCANLINEIMAGE)
      {
        error = "the part of array '" + name + "' is not a flat scanline image" + where;
        return false;
      }
      const auto* pv = h.findTypedAttribute<Imf::IntAttribute>("pxi.version");
      if (!pv || pv->value() != version->value())
      {
        error = "the part of array '" + name + "' has no or another pxi.version" + where;
        return false;
      }
      const auto* comps = h.findTypedAttribute<Imf::IntAttribute>("pxi.components");
      if (!comps || comps->value() < 1 || comps->value() > bundle::MaxComponents)
      {
        error = "the part of array '" + name + "' has no valid pxi.components" + where;
        return false;
      }
      const auto* scale = h.findTypedAttribute<Imf::DoubleAttribute>("pxi.scale");
      if (!scale || !std::isfinite(scale->value()) || !(scale->value() > 0))
      {
        error = "the part of array '" + name + "' has no valid pxi.scale" + where;
        return false;
      }
      info.Scale = scale->value();
      if (h.dataWindow() != dw)
      {
        const Imath::Box2i& o = h.dataWindow();
        error = "channel sizes disagree: the part of array '" + name + "' is " +
          std::to_string(static_cast<long long>(o.max.x) - o.min.x + 1) + " x " +
          std::to_string(static_cast<long long>(o.max.y) - o.min.y + 1) + " pixels, the first part " +
          std::to_string(W) + " x " + std::to_string(H) + where;
        return false;
      }
      info.Channels = bundle::ChannelNames(partName, name, comps->value());
      std::vector<std::string> present;
      for (auto c = h.channels().begin(); c != h.channels().end(); ++c)
      {
        present.push_back(c.name());
        if (c.channel().xSampling != 1 || c.channel().ySampling != 1)
        {
          error = "channel sizes disagree: channel " + std::string(c.name()) +
            " is subsampled (" + std::to_string(c.channel().xSampling) + " x " +
            std::to_string(c.channel().ySampling) + ")" + where;
          return false;
        }
        if (c.channel().type != Imf::HALF && c.channel().type != Imf::FLOAT)
        {
          error = "channel " + std::string(c.name()) + " is not half or float" + where;
          return false;
        }
      }
      bool match = present.size() == info.Channels.size();
      for (const std::string& ch : info.Channels)
      {
        match = match && h.channels().findChannel(ch) != nullptr;
      }
      if (!match)
      {
        error = "the part of array '" + name + "' has channels {" + Join(present) +
          "}, but its " + std::to_string(comps->value()) + " components need {" +
          Join(info.Channels) + "}" + where;
        return false;
      }
      if (!file.partComplete(info.Part))
      {
        error = "the part of array '" + name + "' is incomplete: the file is truncated or "
                "damaged" + where;
        return false;
      }
      totalValues += W * H * comps->value();
      if (totalValues > this->MaximumNumberOfValues)
      {
        error = "the bundle holds more than MaximumNumberOfValues (" +
          std::to_string(this->MaximumNumberOfValues) + ") values" + where;
        return false;
      }
      infos.push_back(info);
    }
    const auto* active = h0.findTypedAttribute<Imf::StringAttribute>("pxi.activeScalars");
    if (active && !active->value().empty() && !seen.count(active->value()))
    {
      error = "the active scalars '" + active->value() + "' are not among the arrays" + where;
      return false;
    }
    double origin[3] = { 0, 0, 0 }, spacing[3] = { 1, 1, 1 };
    if (const auto* o = h0.findTypedAttribute<Imf::V3dAttribute>("pxi.origin"))
    {
      origin[0] = o->value().x;
      origin[1] = o->value().y;
      origin[2] = o->value().z;
    }
    if (const auto* s = h0.findTypedAttribute<Imf::V3dAttribute>("pxi.spacing"))
    {
      spacing[0] = s->value().x;
      spacing[1] = s->value().y;
      spacing[2] = s->value().z;
    }
    for (int a = 0; a < 3; ++a)
    {
      if (!std::isfinite(origin[a]) || !std::isfinite(spacing[a]))
      {
        error = "pxi.origin or pxi.spacing is not finite" + where;
        return false;
      }
    }
    vtkNew<vtkFieldData> fd;
    if (!bundle::ReadFieldData(h0, fd, error))
    {
      error += where;
      return false;
    }
    out->SetDimensions(static_cast<int>(W), static_cast<int>(H), 1);
    out->SetOrigin(origin);
    out->SetSpacing(spacing);
    if (headerOnly)
    {
      this->FormatVersion = version->value();
      return true;
    }

    // ---- Pixels: read every part into local buffers, check, then assemble -----------------
    const std::size_t npix = static_cast<std::size_t>(W * H);
    std::vector<vtkSmartPointer<vtkFloatArray>> result;
    for (std::size_t k = 0; k < infos.size(); ++k)
    {
      const PartInfo& info = infos[k];
      const int nc = static_cast<int>(info.Channels.size());
      std::vector<std::vector<float>> planes(static_cast<std::size_t>(nc));
      Imf::InputPart in(file, info.Part);
      Imf::FrameBuffer fb;
      for (int c = 0; c < nc; ++c)
      {
        planes[c].assign(npix, std::numeric_limits<float>::quiet_NaN());
        // Slice addresses are relative to the data window's origin.
        char* base = reinterpret_cast<char*>(planes[c].data()) -
          (static_cast<std::ptrdiff_t>(dw.min.x) + static_cast<std::ptrdiff_t>(dw.min.y) * W) *
            static_cast<std::ptrdiff_t>(sizeof(float));
        fb.insert(info.Channels[c],
          Imf::Slice(Imf::FLOAT, base, sizeof(float), sizeof(float) * static_cast<std::size_t>(W)));
      }
      in.setFrameBuffer(fb);
      in.readPixels(dw.min.y, dw.max.y);

      auto arr = vtkSmartPointer<vtkFloatArray>::New();
      arr->SetName(info.Array.c_str());
      arr->SetNumberOfComponents(nc);
      arr->SetNumberOfTuples(static_cast<vtkIdType>(npix));
      float* dst = arr->GetPointer(0);
      const double inv = 1.0 / info.Scale;
      for (long long j = 0; j < H; ++j)
      {
        const std::size_t row = static_cast<std::size_t>(H - 1 - j) * static_cast<std::size_t>(W);
        for (long long i = 0; i < W; ++i)
        {
          for (int c = 0; c < nc; ++c)
          {
            const float v = planes[c][row + static_cast<std::size_t>(i)];
            if (!std::isfinite(v))
            {
              error = "array '" + info.Array + "' has a non-finite value (" + std::to_string(v) +
                ") at pixel (" + std::to_string(i) + ", " + std::to_string(j) + "), channel " +
                info.Channels[c] + "; the bundle is damaged" + where;
              return false;
            }
            dst[(static_cast<std::size_t>(j) * W + i) * nc + c] =
              info.Scale == 1.0 ? v : static_cast<float>(v * inv);
          }
        }
      }
      result.push_back(arr);
      this->UpdateProgress(static_cast<double>(k + 1) / infos.size());
    }
    vtkPointData* pd = out->GetPointData();
    for (auto& a : result)
    {
      pd->AddArray(a);
    }
    if (active && !active->value().empty())
    {
      pd->SetActiveScalars(active->value().c_str());
    }
    out->SetFieldData(fd);
    this->FormatVersion = version->value();
    return true;
  }
  catch (const std::bad_alloc&)
  {
    error = "out of memory while reading" + where;
  }
  catch (const std::exception& e)
  {
    error = std::string("the file is damaged or truncated (OpenEXR: ") + e.what() + ")" + where;
  }
  catch (...)
  {
    error = "unknown failure while reading" + where;
  }
  return false;
}

//------------------------------------------------------------------------------
int vtkProxyImageBundleReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkNew<vtkImageData> probe;
  std::string error;
  this->FormatVersion = 0;
  if (!this->Read(true, probe, error))
  {
    vtkErrorMacro("Cannot read the proxy image bundle: " << error);
    if (vtkImageData* output = vtkImageData::GetData(outInfo))
    {
      output->Initialize();
    }
    return 0;
  }
  int extent[6];
  probe->GetExtent(extent);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::SPACING(), probe->GetSpacing(), 3);
  outInfo->Set(vtkDataObject::ORIGIN(), probe->GetOrigin(), 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, 4);
  return 1;
}

//------------------------------------------------------------------------------
int vtkProxyImageBundleReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  if (!output)
  {
    vtkErrorMacro("No vtkImageData output.");
    return 0;
  }
  vtkNew<vtkImageData> result;
  std::string error;
  if (!this->Read(false, result, error))
  {
    output->Initialize();
    this->FormatVersion = 0;
    vtkErrorMacro("Cannot read the proxy image bundle: " << error);
    return 0;
  }
  output->ShallowCopy(result);
  return 1;
}

//------------------------------------------------------------------------------
void vtkProxyImageBundleReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "MemoryBuffer: " << this->MemoryBuffer << " (" << this->MemoryBufferLength
     << " bytes)\n";
  os << indent << "MaximumNumberOfValues: " << this->MaximumNumberOfValues << "\n";
  os << indent << "FormatVersion: " << this->FormatVersion << "\n";
}
