#include "vtkProxyImageBundleReader.h"

#include "ExrHeaderScan.h"
#include "ProxyBundleFormat.h"

#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockDataSet.h"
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
#include <functional>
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
namespace
{
/// What the headers say about the whole bundle (checked before any pixel is read).
struct BundleLayout
{
  int View = -1;  ///< the view of a set bundle (-1: a single data set)
  int First = 0;  ///< its first part (the one that describes it)
  int Version = 0;
  Imath::Box2i DataWindow;
  long long W = 0, H = 0;
  std::vector<PartInfo> Parts;
  std::set<std::string> Names;
  std::string Active;
  double Origin[3] = { 0, 0, 0 };
  double Spacing[3] = { 1, 1, 1 };
};

/// OpenEXR allocates what a damaged header declares before reading it: walk the headers first.
bool ScanHeaders(Imf::IStream& stream, std::uint64_t size, const std::string& source, std::string& error)
{
  std::string why;
  if (bundle::ScanExrHeaders(stream, size, bundle::MaxSetParts, why))
  {
    return true;
  }
  error = source + " is not a proxy image bundle, or the file is damaged or truncated: " + why;
  return false;
}

/// Opens the memory buffer or the file (after ScanHeaders); `source` names it for messages.
bool OpenStream(const char* fileName, const void* buffer, vtkIdType length,
  std::unique_ptr<Imf::IStream>& stream, std::string& source, std::string& error)
{
  if (buffer)
  {
    source = "the memory buffer";
    stream.reset(new bundle::MemoryIStream(
      static_cast<const char*>(buffer), static_cast<std::size_t>(length)));
    return ScanHeaders(*stream, static_cast<std::uint64_t>(length), source, error);
  }
  if (!fileName || !*fileName)
  {
    error = "no FileName set";
    return false;
  }
  source = fileName;
  if (!vtksys::SystemTools::FileExists(fileName, true))
  {
    error = "the file " + source + " does not exist";
    return false;
  }
  try
  {
    stream.reset(new Imf::StdIFStream(fileName));
  }
  catch (const std::exception& e)
  {
    error = "cannot open " + source + ": " + e.what();
    return false;
  }
  return ScanHeaders(
    *stream, static_cast<std::uint64_t>(vtksys::SystemTools::FileLength(fileName)), source, error);
}

/// The part count, the format version and the pxi.arrays list of the first part of a data set
/// (part `first`; a set bundle's view: `maxParts` MaxSetParts).
bool ReadVersionAndArrays(Imf::MultiPartInputFile& file, int first, int maxParts,
  const std::string& where, int& version, std::vector<std::string>& arrays, std::string& error)
{
  const int nparts = file.parts();
  if (nparts < 1 || nparts > maxParts)
  {
    error = "the file has " + std::to_string(nparts) + " parts" + where;
    return false;
  }
  const Imf::Header& h0 = file.header(first);
  const auto* v = h0.findTypedAttribute<Imf::IntAttribute>("pxi.version");
  if (!v)
  {
    error = "not a proxy image bundle: the OpenEXR file has no pxi.version attribute (an "
            "ordinary picture?)" +
      where;
    return false;
  }
  version = v->value();
  if (version > bundle::SetFormatVersion)
  {
    error = "the bundle has format version " + std::to_string(version) +
      ", newer than this reader supports (" + std::to_string(bundle::SetFormatVersion) +
      "); update ProxyImages" + where;
    return false;
  }
  if (version < 1)
  {
    error = "the bundle has an invalid format version " + std::to_string(version) + where;
    return false;
  }
  const auto* list = h0.findTypedAttribute<Imf::StringVectorAttribute>("pxi.arrays");
  if (!list || list->value().empty())
  {
    error = "the bundle's first part has no pxi.arrays list" + where;
    return false;
  }
  if (static_cast<int>(list->value().size()) > bundle::MaxParts)
  {
    error = "the bundle lists " + std::to_string(list->value().size()) +
      " arrays; a bundle has at most " + std::to_string(bundle::MaxParts) + where;
    return false;
  }
  arrays = list->value();
  return true;
}

/// The channels of a part: full resolution, half or float, exactly the component channels.
bool CheckChannels(const Imf::Header& h, const std::string& name, int components,
  PartInfo& info, const std::string& where, std::string& error)
{
  const std::string partName = h.hasName() ? h.name() : std::string();
  info.Channels = bundle::ChannelNames(partName, name, components);
  std::vector<std::string> present;
  for (auto c = h.channels().begin(); c != h.channels().end(); ++c)
  {
    present.push_back(c.name());
    if (c.channel().xSampling != 1 || c.channel().ySampling != 1)
    {
      error = "channel sizes disagree: channel " + std::string(c.name()) + " is subsampled (" +
        std::to_string(c.channel().xSampling) + " x " + std::to_string(c.channel().ySampling) +
        ")" + where;
      return false;
    }
    if (c.channel().type != Imf::HALF && c.channel().type != Imf::FLOAT)
    {
      const Imf::PixelType t = c.channel().type;
      const std::string type = t == Imf::UINT ? "UINT" : "of pixel type " + std::to_string(static_cast<int>(t));
      error = "channel " + std::string(c.name()) + " is " + type + ", not half or float" + where;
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
    error = "the part of array '" + name + "' has channels {" + Join(present) + "}, but its " +
      std::to_string(components) + " components need {" + Join(info.Channels) + "}" + where;
    return false;
  }
  return true;
}

/// Finds and checks the part of one listed array; its component count in `components`.
bool CheckPart(Imf::MultiPartInputFile& file, const std::string& name,
  const std::vector<std::string>& arrays, const BundleLayout& layout, PartInfo& info,
  int& components, const std::string& where, std::string& error)
{
  info.Array = name;
  for (int p = 0; p < file.parts(); ++p)
  {
    const auto* a = file.header(p).findTypedAttribute<Imf::StringAttribute>("pxi.array");
    const auto* view = file.header(p).findTypedAttribute<Imf::IntAttribute>("pxi.view");
    const bool mine = layout.View < 0 ? !view : (view && view->value() == layout.View);
    if (a && a->value() == name && mine)
    {
      info.Part = p;
      break;
    }
  }
  if (info.Part < 0)
  {
    error = "the part of array '" + name + "' is missing: the header lists " +
      std::to_string(arrays.size()) + " arrays (" + Join(arrays) + ") but the file has " +
      std::to_string(file.parts()) + " part(s)" + where;
    return false;
  }
  const Imf::Header& h = file.header(info.Part);
  if (!h.hasType() || h.type() != Imf::SCANLINEIMAGE)
  {
    error = "the part of array '" + name + "' is not a flat scanline image" + where;
    return false;
  }
  const auto* pv = h.findTypedAttribute<Imf::IntAttribute>("pxi.version");
  if (!pv || pv->value() != layout.Version)
  {
    error = "the part of array '" + name + "' has no or another pxi.version" + where;
    return false;
  }
  const auto* comps = h.findTypedAttribute<Imf::IntAttribute>("pxi.components");
  if (!comps)
  {
    error = "the part of array '" + name + "' has no pxi.components (int)" + where;
    return false;
  }
  if (comps->value() < 1 || comps->value() > bundle::MaxComponents)
  {
    error = "the part of array '" + name + "' has an invalid pxi.components " +
      std::to_string(comps->value()) + " (1 to " + std::to_string(bundle::MaxComponents) + ")" +
      where;
    return false;
  }
  components = comps->value();
  const auto* scale = h.findTypedAttribute<Imf::DoubleAttribute>("pxi.scale");
  if (!scale)
  {
    error = "the part of array '" + name + "' has no pxi.scale (double)" + where;
    return false;
  }
  if (!std::isfinite(scale->value()) || !(scale->value() > 0))
  {
    std::ostringstream v;
    v << scale->value();
    error = "the part of array '" + name + "' has an invalid pxi.scale " + v.str() +
      " (it must be positive and finite)" + where;
    return false;
  }
  info.Scale = scale->value();
  if (h.dataWindow() != layout.DataWindow)
  {
    const Imath::Box2i& o = h.dataWindow();
    error = "channel sizes disagree: the part of array '" + name + "' is " +
      std::to_string(static_cast<long long>(o.max.x) - o.min.x + 1) + " x " +
      std::to_string(static_cast<long long>(o.max.y) - o.min.y + 1) + " pixels, the first part " +
      std::to_string(layout.W) + " x " + std::to_string(layout.H) + where;
    return false;
  }
  if (!CheckChannels(h, name, components, info, where, error))
  {
    return false;
  }
  if (!file.partComplete(info.Part))
  {
    error = "the part of array '" + name + "' is incomplete: the file is truncated or "
            "damaged" + where;
    return false;
  }
  return true;
}

/// The active scalars, origin and spacing of the first part.
bool ReadGeometry(const Imf::Header& h0, BundleLayout& layout, const std::string& where,
  std::string& error)
{
  const auto* active = h0.findTypedAttribute<Imf::StringAttribute>("pxi.activeScalars");
  if (active && !active->value().empty() && !layout.Names.count(active->value()))
  {
    error = "the active scalars '" + active->value() + "' are not among the arrays" + where;
    return false;
  }
  layout.Active = active ? active->value() : std::string();
  if (const auto* o = h0.findTypedAttribute<Imf::V3dAttribute>("pxi.origin"))
  {
    layout.Origin[0] = o->value().x;
    layout.Origin[1] = o->value().y;
    layout.Origin[2] = o->value().z;
  }
  if (const auto* s = h0.findTypedAttribute<Imf::V3dAttribute>("pxi.spacing"))
  {
    layout.Spacing[0] = s->value().x;
    layout.Spacing[1] = s->value().y;
    layout.Spacing[2] = s->value().z;
  }
  for (const char* what : { "pxi.origin", "pxi.spacing" })
  {
    const double* v = what[4] == 'o' ? layout.Origin : layout.Spacing;
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
    {
      std::ostringstream text;
      text << what << " is not finite (" << v[0] << " " << v[1] << " " << v[2] << ")";
      error = text.str() + where;
      return false;
    }
  }
  return true;
}

/// Every header check: version, data window, one well-formed part per listed array, geometry.
bool ReadLayout(Imf::MultiPartInputFile& file, vtkIdType maxValues, BundleLayout& layout,
  const std::string& where, std::string& error)
{
  std::vector<std::string> arrays;
  if (!ReadVersionAndArrays(file, layout.First, layout.View < 0 ? bundle::MaxParts : bundle::MaxSetParts,
        where, layout.Version, arrays, error))
  {
    return false;
  }
  if ((layout.View < 0) != (layout.Version < bundle::SetFormatVersion))
  {
    error = layout.View < 0
      ? "the bundle has format version " + std::to_string(layout.Version) +
        " (a camera set) but no pxi.set.views; the bundle is damaged" + where
      : "view " + std::to_string(layout.View) + " of the camera set has format version " +
        std::to_string(layout.Version) + "; the bundle is damaged" + where;
    return false;
  }
  const Imf::Header& h0 = file.header(layout.First);
  layout.DataWindow = h0.dataWindow();
  const Imath::Box2i& dw = layout.DataWindow;
  layout.W = static_cast<long long>(dw.max.x) - dw.min.x + 1;
  layout.H = static_cast<long long>(dw.max.y) - dw.min.y + 1;
  if (layout.W < 1 || layout.H < 1 || layout.W > bundle::MaxImageSize ||
    layout.H > bundle::MaxImageSize)
  {
    error = "the data window is " + std::to_string(layout.W) + " x " + std::to_string(layout.H) +
      " pixels; a bundle has 1 to " + std::to_string(bundle::MaxImageSize) + where;
    return false;
  }
  long long totalValues = 0;
  for (const std::string& name : arrays)
  {
    if (!layout.Names.insert(name).second)
    {
      error = "the array '" + name + "' is listed twice" + where;
      return false;
    }
    PartInfo info;
    int components = 0;
    if (!CheckPart(file, name, arrays, layout, info, components, where, error))
    {
      return false;
    }
    totalValues += layout.W * layout.H * components;
    if (totalValues > maxValues)
    {
      error = "the bundle holds more than MaximumNumberOfValues (" + std::to_string(maxValues) +
        ") values" + where;
      return false;
    }
    layout.Parts.push_back(info);
  }
  return ReadGeometry(h0, layout, where, error);
}

/// Decodes one part into float planes (top row first, as stored).
void DecodePart(Imf::MultiPartInputFile& file, const PartInfo& info, const BundleLayout& layout,
  std::vector<std::vector<float>>& planes)
{
  const Imath::Box2i& dw = layout.DataWindow;
  const std::size_t npix = static_cast<std::size_t>(layout.W * layout.H);
  const int nc = static_cast<int>(info.Channels.size());
  planes.assign(static_cast<std::size_t>(nc), std::vector<float>());
  Imf::InputPart in(file, info.Part);
  Imf::FrameBuffer fb;
  for (int c = 0; c < nc; ++c)
  {
    planes[c].assign(npix, std::numeric_limits<float>::quiet_NaN());
    // Slice addresses are relative to the data window's origin.
    char* base = reinterpret_cast<char*>(planes[c].data()) -
      (static_cast<std::ptrdiff_t>(dw.min.x) + static_cast<std::ptrdiff_t>(dw.min.y) * layout.W) *
        static_cast<std::ptrdiff_t>(sizeof(float));
    fb.insert(info.Channels[c],
      Imf::Slice(Imf::FLOAT, base, sizeof(float), sizeof(float) * static_cast<std::size_t>(layout.W)));
  }
  in.setFrameBuffer(fb);
  in.readPixels(dw.min.y, dw.max.y);
}

/// The point array of one part: finite values, bottom row first, unscaled; null with `error`.
vtkSmartPointer<vtkFloatArray> AssembleArray(const PartInfo& info, const BundleLayout& layout,
  const std::vector<std::vector<float>>& planes, const std::string& where, std::string& error)
{
  const long long W = layout.W, H = layout.H;
  const int nc = static_cast<int>(info.Channels.size());
  auto arr = vtkSmartPointer<vtkFloatArray>::New();
  arr->SetName(info.Array.c_str());
  arr->SetNumberOfComponents(nc);
  arr->SetNumberOfTuples(static_cast<vtkIdType>(W * H));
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
          return nullptr;
        }
        dst[(static_cast<std::size_t>(j) * W + i) * nc + c] =
          info.Scale == 1.0 ? v : static_cast<float>(v * inv);
      }
    }
  }
  return arr;
}

/// Whether a decoded part matches its stored pixel checksum; false with `error` naming it.
bool PixelsMatch(const PartInfo& info, const BundleLayout& layout,
  const std::vector<std::vector<float>>& planes, const std::vector<std::uint64_t>& sums,
  const std::string& where, std::string& error)
{
  std::vector<const float*> ptrs;
  for (const auto& plane : planes)
  {
    ptrs.push_back(plane.data());
  }
  const std::uint64_t sum =
    bundle::PixelChecksum(ptrs, static_cast<std::size_t>(layout.W * layout.H));
  if (sum != sums[static_cast<std::size_t>(info.Part)])
  {
    error = "the bundle is damaged: the pixels of part '" + bundle::PartName(info.Array) +
      "' (array '" + info.Array + "') do not match their checksum" + where;
    return false;
  }
  return true;
}

/// The name of part p for messages.
std::string PartLabel(const Imf::Header& h, int p)
{
  return h.hasName() ? h.name() : "#" + std::to_string(p);
}

/// The attribute checksums of every part; `pixels[p]` the stored pixel checksum of part p.
/// `present` is false (and nothing is checked) when no part has checksums (an older bundle).
bool VerifyHeaders(Imf::MultiPartInputFile& file, bool& present,
  std::vector<std::uint64_t>& pixels, const std::string& where, std::string& error)
{
  int withChecksums = 0;
  for (int p = 0; p < file.parts(); ++p)
  {
    withChecksums += bundle::HasChecksums(file.header(p)) ? 1 : 0;
  }
  present = withChecksums > 0;
  pixels.assign(static_cast<std::size_t>(file.parts()), 0);
  for (int p = 0; present && p < file.parts(); ++p)
  {
    if (!bundle::VerifyAttributes(file.header(p), PartLabel(file.header(p), p), pixels[p], error))
    {
      error = "the bundle is damaged: " + error + where;
      return false;
    }
  }
  return true;
}
}

namespace
{
/// The views of a set bundle: the first part of each (the one that describes it) and the names.
/// Views == 0 for a single data set.
struct SetLayout
{
  int Views = 0;
  std::vector<int> First;
  std::vector<std::string> Names;
};

bool ReadSetLayout(Imf::MultiPartInputFile& file, SetLayout& set, const std::string& where,
  std::string& error)
{
  const Imf::Header& h0 = file.header(0);
  const auto* views = h0.findTypedAttribute<Imf::IntAttribute>("pxi.set.views");
  if (!views)
  {
    set.Views = 0;
    return true;
  }
  const int n = views->value();
  if (n < 1 || n > bundle::MaxViews)
  {
    error = "the camera set has an invalid pxi.set.views " + std::to_string(n) + " (1 to " +
      std::to_string(bundle::MaxViews) + "); the bundle is damaged" + where;
    return false;
  }
  set.Views = n;
  set.First.assign(static_cast<std::size_t>(n), -1);
  for (int p = 0; p < file.parts(); ++p)
  {
    const auto* v = file.header(p).findTypedAttribute<Imf::IntAttribute>("pxi.view");
    if (!v || v->value() < 0 || v->value() >= n)
    {
      error = "part '" + PartLabel(file.header(p), p) + "' belongs to no view of the camera set " +
        "(pxi.view missing or outside 0.." + std::to_string(n - 1) + "); the bundle is damaged" +
        where;
      return false;
    }
    int& first = set.First[static_cast<std::size_t>(v->value())];
    first = first < 0 ? p : first;
  }
  for (int v = 0; v < n; ++v)
  {
    if (set.First[static_cast<std::size_t>(v)] < 0)
    {
      error = "view " + std::to_string(v) + " of the camera set of " + std::to_string(n) +
        " views has no parts: the bundle is truncated or damaged" + where;
      return false;
    }
  }
  const auto* names = h0.findTypedAttribute<Imf::StringVectorAttribute>("pxi.set.names");
  if (!names || static_cast<int>(names->value().size()) != n)
  {
    error = "the camera set's pxi.set.names does not name its " + std::to_string(n) +
      " views; the bundle is damaged" + where;
    return false;
  }
  set.Names = names->value();
  return true;
}

/// Decodes, checks and assembles the point arrays of one data set into `out`.
bool ReadPixels(Imf::MultiPartInputFile& file, const BundleLayout& layout, bool checksums,
  const std::vector<std::uint64_t>& pixelSums, vtkImageData* out, const std::string& where,
  std::string& error, const std::function<void(std::size_t)>& progress)
{
  std::vector<vtkSmartPointer<vtkFloatArray>> result;
  for (std::size_t k = 0; k < layout.Parts.size(); ++k)
  {
    std::vector<std::vector<float>> planes;
    DecodePart(file, layout.Parts[k], layout, planes);
    auto arr = AssembleArray(layout.Parts[k], layout, planes, where, error);
    if (!arr ||
      (checksums && !PixelsMatch(layout.Parts[k], layout, planes, pixelSums, where, error)))
    {
      return false;
    }
    result.push_back(arr);
    progress(k);
  }
  vtkPointData* pd = out->GetPointData();
  for (auto& a : result)
  {
    pd->AddArray(a);
  }
  if (!layout.Active.empty())
  {
    pd->SetActiveScalars(layout.Active.c_str());
  }
  return true;
}
}

//------------------------------------------------------------------------------
bool vtkProxyImageBundleReader::Read(
  bool headerOnly, vtkDataObject* out, std::string& error, std::string& warning)
{
  bundle::RegisterAttributeTypes();
  std::unique_ptr<Imf::IStream> stream;
  std::string source;
  if (!OpenStream(this->FileName, this->MemoryBuffer, this->MemoryBufferLength, stream, source,
        error))
  {
    return false;
  }
  const std::string where = " (" + source + ")";
  try
  {
    Imf::MultiPartInputFile file(*stream, Imf::globalThreadCount(), false);
    SetLayout set;
    if (!ReadSetLayout(file, set, where, error))
    {
      return false;
    }
    vtkMultiBlockDataSet* setOut = vtkMultiBlockDataSet::SafeDownCast(out);
    vtkImageData* imageOut = vtkImageData::SafeDownCast(out);
    if (set.Views > 0 ? !setOut : !imageOut)
    {
      error = std::string("the bundle holds ") +
        (set.Views > 0 ? "a camera set, the output is not a vtkMultiBlockDataSet"
                       : "one proxy image data set, the output is not a vtkImageData") +
        where;
      return false;
    }
    // The structural checks of every data set first (their messages say what is wrong), then
    // the checksums.
    const int sets = std::max(set.Views, 1);
    std::vector<BundleLayout> layouts(static_cast<std::size_t>(sets));
    std::vector<vtkSmartPointer<vtkFieldData>> fields;
    std::size_t listedParts = 0;
    vtkIdType budget = this->MaximumNumberOfValues;
    for (int d = 0; d < sets; ++d)
    {
      BundleLayout& layout = layouts[static_cast<std::size_t>(d)];
      layout.View = set.Views > 0 ? d : -1;
      layout.First = set.Views > 0 ? set.First[static_cast<std::size_t>(d)] : 0;
      const std::string at = set.Views > 0 ? " in view " + std::to_string(d) + where : where;
      if (!ReadLayout(file, budget, layout, at, error))
      {
        return false;
      }
      for (const PartInfo& info : layout.Parts)
      {
        budget -= static_cast<vtkIdType>(layout.W * layout.H * info.Channels.size());
      }
      listedParts += layout.Parts.size();
      fields.push_back(vtkSmartPointer<vtkFieldData>::New());
      if (!bundle::ReadFieldData(file.header(layout.First), fields.back(), error))
      {
        error += at;
        return false;
      }
    }
    if (set.Views > 0 && listedParts != static_cast<std::size_t>(file.parts()))
    {
      error = "the camera set's views list " + std::to_string(listedParts) +
        " arrays, but the file has " + std::to_string(file.parts()) +
        " parts; the bundle is damaged" + where;
      return false;
    }
    vtkNew<vtkFieldData> setFields;
    if (set.Views > 0 && !bundle::ReadSetFieldData(file.header(0), setFields, error))
    {
      error += where;
      return false;
    }
    bool checksums = false;
    std::vector<std::uint64_t> pixelSums;
    if (this->VerifyChecksums && !VerifyHeaders(file, checksums, pixelSums, where, error))
    {
      return false;
    }
    this->HasChecksums = checksums;
    if (this->VerifyChecksums && !checksums)
    {
      warning = "the bundle carries no checksums (written before ProxyImages stored them): "
                "damage cannot be detected" + where;
    }
    // ---- Pixels: read every part into local buffers, check, then assemble -----------------
    std::vector<vtkSmartPointer<vtkImageData>> images;
    std::size_t done = 0;
    for (int d = 0; d < sets; ++d)
    {
      const BundleLayout& layout = layouts[static_cast<std::size_t>(d)];
      auto image = vtkSmartPointer<vtkImageData>::New();
      image->SetDimensions(static_cast<int>(layout.W), static_cast<int>(layout.H), 1);
      image->SetOrigin(layout.Origin);
      image->SetSpacing(layout.Spacing);
      const std::string at = set.Views > 0 ? " in view " + std::to_string(d) + where : where;
      auto progress = [&](std::size_t) {
        this->UpdateProgress(static_cast<double>(++done) / listedParts);
      };
      if (!headerOnly && !ReadPixels(file, layout, checksums, pixelSums, image, at, error, progress))
      {
        return false;
      }
      image->SetFieldData(fields[static_cast<std::size_t>(d)]);
      images.push_back(image);
    }
    if (set.Views > 0)
    {
      setOut->Initialize();
      for (int d = 0; d < sets; ++d)
      {
        setOut->SetBlock(static_cast<unsigned int>(d), images[static_cast<std::size_t>(d)]);
        setOut->GetMetaData(static_cast<unsigned int>(d))
          ->Set(vtkCompositeDataSet::NAME(), set.Names[static_cast<std::size_t>(d)].c_str());
      }
      setOut->SetFieldData(setFields);
    }
    else if (headerOnly)
    {
      imageOut->SetDimensions(images[0]->GetDimensions());
      imageOut->SetOrigin(images[0]->GetOrigin());
      imageOut->SetSpacing(images[0]->GetSpacing());
    }
    else
    {
      imageOut->ShallowCopy(images[0]);
    }
    this->FormatVersion = layouts[0].Version;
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
bool vtkProxyImageBundleReader::IsCameraSet()
{
  // The first part says (pxi.set.views); anything unreadable is left to Read's messages.
  bundle::RegisterAttributeTypes();
  std::unique_ptr<Imf::IStream> stream;
  std::string source, error;
  if (!OpenStream(this->FileName, this->MemoryBuffer, this->MemoryBufferLength, stream, source,
        error))
  {
    return false;
  }
  try
  {
    Imf::MultiPartInputFile file(*stream, 1, false);
    return file.parts() > 0 &&
      file.header(0).findTypedAttribute<Imf::IntAttribute>("pxi.set.views") != nullptr;
  }
  catch (...)
  {
    return false;
  }
}

//------------------------------------------------------------------------------
int vtkProxyImageBundleReader::FillOutputPortInformation(int, vtkInformation* info)
{
  // vtkImageData or vtkMultiBlockDataSet (a camera set), made by REQUEST_DATA_OBJECT.
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkDataObject");
  return 1;
}

//------------------------------------------------------------------------------
vtkTypeBool vtkProxyImageBundleReader::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA_OBJECT()))
  {
    // A camera set reads as a vtkMultiBlockDataSet, a single data set as a vtkImageData.
    vtkInformation* outInfo = outputVector->GetInformationObject(0);
    const bool set = this->IsCameraSet();
    vtkDataObject* current = outInfo->Get(vtkDataObject::DATA_OBJECT());
    if (set ? !vtkMultiBlockDataSet::SafeDownCast(current) : !vtkImageData::SafeDownCast(current))
    {
      vtkSmartPointer<vtkDataObject> made;
      if (set)
      {
        made = vtkSmartPointer<vtkMultiBlockDataSet>::New();
      }
      else
      {
        made = vtkSmartPointer<vtkImageData>::New();
      }
      outInfo->Set(vtkDataObject::DATA_OBJECT(), made);
    }
    return 1;
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

//------------------------------------------------------------------------------
int vtkProxyImageBundleReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkDataObject* current = outInfo->Get(vtkDataObject::DATA_OBJECT());
  const bool set = vtkMultiBlockDataSet::SafeDownCast(current) != nullptr;
  vtkSmartPointer<vtkDataObject> probe;
  if (set)
  {
    probe = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  }
  else
  {
    probe = vtkSmartPointer<vtkImageData>::New();
  }
  std::string error, warning;
  this->FormatVersion = 0;
  if (!this->Read(true, probe, error, warning))
  {
    vtkErrorMacro("Cannot read the proxy image bundle: " << error);
    if (current)
    {
      current->Initialize();
    }
    return 0;
  }
  if (set)
  {
    // A set is not one image: no extent to announce (each view carries its own).
    outInfo->Remove(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
    return 1;
  }
  auto* image = vtkImageData::SafeDownCast(probe);
  int extent[6];
  image->GetExtent(extent);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::SPACING(), image->GetSpacing(), 3);
  outInfo->Set(vtkDataObject::ORIGIN(), image->GetOrigin(), 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, 4);
  return 1;
}

//------------------------------------------------------------------------------
int vtkProxyImageBundleReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkDataObject* output = outInfo->Get(vtkDataObject::DATA_OBJECT());
  if (!vtkImageData::SafeDownCast(output) && !vtkMultiBlockDataSet::SafeDownCast(output))
  {
    vtkErrorMacro("No vtkImageData or vtkMultiBlockDataSet output.");
    return 0;
  }
  vtkSmartPointer<vtkDataObject> result;
  result.TakeReference(output->NewInstance());
  std::string error, warning;
  if (!this->Read(false, result, error, warning))
  {
    output->Initialize();
    this->FormatVersion = 0;
    vtkErrorMacro("Cannot read the proxy image bundle: " << error);
    return 0;
  }
  if (!warning.empty())
  {
    vtkWarningMacro(<< warning);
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
  os << indent << "VerifyChecksums: " << this->VerifyChecksums << "\n";
  os << indent << "HasChecksums: " << this->HasChecksums << "\n";
}
