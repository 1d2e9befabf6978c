#include "vtkProxyImageBundleWriter.h"

#include "ProxyBundleFormat.h"

#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

#ifdef _WIN32
#include <windows.h>
#endif

#include <ImfChannelList.h>
#include <ImfCompression.h>
#include <ImfDoubleAttribute.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputPart.h>
#include <ImfIntAttribute.h>
#include <ImfMultiPartInputFile.h>
#include <ImfMultiPartOutputFile.h>
#include <ImfOutputPart.h>
#include <ImfPartType.h>
#include <ImfStringAttribute.h>
#include <ImfStringVectorAttribute.h>
#include <ImfVecAttribute.h>

#include <Iex.h>
#include <half.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace bundle = proxyimages::bundle;

namespace
{
/// An OpenEXR output stream over a C FILE that never throws: OpenEXR writes its chunk tables
/// from destructors, where an exception would terminate the program. The first failure is
/// recorded, later writes are dropped, and the writer checks Ok() before renaming anything.
class CheckedOStream : public Imf::OStream
{
public:
  explicit CheckedOStream(const std::string& path)
    : Imf::OStream(path.c_str())
  {
    this->File = std::fopen(path.c_str(), "wb");
    if (!this->File)
    {
      this->Fail("cannot create " + path);
    }
  }
  ~CheckedOStream() override { this->Close(); }

  void write(const char c[], int n) override
  {
    if (n > 0 && !this->Failed &&
      std::fwrite(c, 1, static_cast<std::size_t>(n), this->File) != static_cast<std::size_t>(n))
    {
      this->Fail("write failed");
    }
    this->Pos += n > 0 ? static_cast<uint64_t>(n) : 0;
  }
  uint64_t tellp() override { return this->Pos; }
  void seekp(uint64_t pos) override
  {
    if (!this->Failed && fseeko(this->File, static_cast<off_t>(pos), SEEK_SET) != 0)
    {
      this->Fail("seek failed");
    }
    this->Pos = pos;
  }
  /// Flushes and closes; returns false when anything failed since the stream was opened.
  bool Close()
  {
    if (this->File)
    {
      if (std::fflush(this->File) != 0)
      {
        this->Fail("flush failed");
      }
      if (std::fclose(this->File) != 0)
      {
        this->Fail("close failed");
      }
      this->File = nullptr;
    }
    return !this->Failed;
  }
  bool Ok() const { return !this->Failed; }
  const std::string& Error() const { return this->Message; }

private:
  void Fail(const std::string& what)
  {
    if (!this->Failed)
    {
      this->Message = what + ": " + std::strerror(errno);
    }
    this->Failed = true;
  }
  std::FILE* File = nullptr;
  uint64_t Pos = 0;
  bool Failed = false;
  std::string Message;
};

Imf::Compression ToExr(int c)
{
  switch (c)
  {
    case vtkProxyImageBundleWriter::COMPRESSION_NONE:
      return Imf::NO_COMPRESSION;
    case vtkProxyImageBundleWriter::COMPRESSION_PIZ:
      return Imf::PIZ_COMPRESSION;
    case vtkProxyImageBundleWriter::COMPRESSION_DWAA:
      return Imf::DWAA_COMPRESSION;
    default:
      return Imf::ZIP_COMPRESSION;
  }
}

const char* CompressionName(int c)
{
  static const char* names[] = { "None", "ZIP", "PIZ", "DWAA" };
  return (c >= 0 && c <= 3) ? names[c] : "?";
}

/// One part ready to write: its header and planar channel buffers (top row first).
struct PartData
{
  std::string Part; ///< the part's name (a set's view prefix included)
  int Width = 0, Height = 0;
  std::string Array;
  std::vector<std::string> Channels;
  std::vector<std::vector<float>> Float;
  std::vector<std::vector<Imath::half>> Half;
  double Scale = 1.0;
};

/// Renames `from` over `to` in one step (POSIX rename is atomic within a file system).
bool ReplaceFile(const std::string& from, const std::string& to)
{
#ifdef _WIN32
  return MoveFileExA(from.c_str(), to.c_str(), MOVEFILE_REPLACE_EXISTING | MOVEFILE_WRITE_THROUGH) != 0;
#else
  return std::rename(from.c_str(), to.c_str()) == 0;
#endif
}

void RemoveQuietly(const std::string& path)
{
  std::remove(path.c_str());
}
}

vtkStandardNewMacro(vtkProxyImageBundleWriter);

//------------------------------------------------------------------------------
vtkProxyImageBundleWriter::vtkProxyImageBundleWriter()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(0);
}

//------------------------------------------------------------------------------
vtkProxyImageBundleWriter::~vtkProxyImageBundleWriter()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
vtkImageData* vtkProxyImageBundleWriter::GetInput()
{
  return vtkImageData::SafeDownCast(this->Superclass::GetInput());
}

//------------------------------------------------------------------------------
int vtkProxyImageBundleWriter::FillInputPortInformation(int, vtkInformation* info)
{
  // A proxy image data set, or a camera set of them (the generator's Ring / Sphere).
  info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkMultiBlockDataSet");
  return 1;
}

//------------------------------------------------------------------------------
namespace
{
/// The input's size and array count; a message (without "Nothing written") when unfit.
bool CheckInput(vtkImageData* image, const std::string& target, std::string& error)
{
  std::ostringstream os;
  int dims[3];
  image->GetDimensions(dims);
  vtkPointData* pd = image->GetPointData();
  if (dims[0] < 1 || dims[1] < 1 || dims[2] != 1 || dims[0] > bundle::MaxImageSize ||
    dims[1] > bundle::MaxImageSize)
  {
    os << "A proxy image data set is W x H x 1 with 1 <= W, H <= " << bundle::MaxImageSize
       << "; the input is " << dims[0] << " x " << dims[1] << " x " << dims[2]
       << ". Nothing written to " << target;
  }
  else if (pd->GetNumberOfArrays() == 0)
  {
    os << "The input has no point arrays: it is not a proxy image data set. Nothing "
          "written to "
       << target;
  }
  else if (pd->GetNumberOfArrays() > bundle::MaxParts)
  {
    os << "The input has " << pd->GetNumberOfArrays() << " point arrays; a bundle holds at most "
       << bundle::MaxParts << ". Nothing written.";
  }
  error = os.str();
  return error.empty();
}

/// Checks one point array and fills its part: name, channels, scale, planar buffers (top row
/// first: EXR scanline 0 is the top of the picture). False with a message.
bool GatherPart(vtkAbstractArray* abstract, int index, int W, int H, bool half,
  const std::string& target, const std::string& prefix, std::set<std::string>& partNames,
  PartData& part, std::string& error)
{
  std::ostringstream os;
  const vtkIdType npix = static_cast<vtkIdType>(W) * H;
  vtkDataArray* arr = vtkDataArray::SafeDownCast(abstract);
  const char* name = abstract ? abstract->GetName() : nullptr;
  if (!arr || !name || !*name)
  {
    os << "Point array " << index << (name ? std::string(" '") + name + "'" : std::string())
       << " is not a named numeric array; nothing written to " << target;
    error = os.str();
    return false;
  }
  const int nc = arr->GetNumberOfComponents();
  if (nc < 1 || nc > bundle::MaxComponents || arr->GetNumberOfTuples() != npix)
  {
    os << "Point array '" << name << "' has " << arr->GetNumberOfTuples() << " tuples of " << nc
       << " components; expected " << npix << " tuples of 1 to " << bundle::MaxComponents
       << ". Nothing written.";
    error = os.str();
    return false;
  }
  part.Array = name;
  const std::string partName = bundle::PartName(name);
  if (!partNames.insert(partName).second)
  {
    os << "Two point arrays map to the same part name '" << partName << "'. Nothing written.";
    error = os.str();
    return false;
  }
  part.Part = prefix + partName;
  part.Width = W;
  part.Height = H;
  part.Channels = bundle::ChannelNames(part.Part, name, nc);
  double maxAbs = 0.0;
  for (vtkIdType p = 0; p < npix; ++p)
  {
    for (int c = 0; c < nc; ++c)
    {
      const double v = arr->GetComponent(p, c);
      if (!std::isfinite(v))
      {
        os << "Point array '" << name << "' has a non-finite value (" << v << ") at pixel ("
           << p % W << ", " << p / W << "), component " << c
           << "; a proxy bundle holds finite values only. Nothing written to " << target;
        error = os.str();
        return false;
      }
      maxAbs = std::max(maxAbs, std::fabs(v));
    }
  }
  if (std::fabs(maxAbs) > 3.4e38)
  {
    os << "Point array '" << name << "' has values beyond float range. Nothing written.";
    error = os.str();
    return false;
  }
  part.Scale = half ? bundle::HalfScale(maxAbs) : 1.0;
  for (int c = 0; c < nc; ++c)
  {
    if (half)
    {
      part.Half.emplace_back(static_cast<std::size_t>(npix));
    }
    else
    {
      part.Float.emplace_back(static_cast<std::size_t>(npix));
    }
  }
  for (int j = 0; j < H; ++j)
  {
    const vtkIdType src = static_cast<vtkIdType>(j) * W;
    const std::size_t dst = static_cast<std::size_t>(H - 1 - j) * W;
    for (int i = 0; i < W; ++i)
    {
      for (int c = 0; c < nc; ++c)
      {
        const double v = arr->GetComponent(src + i, c);
        if (half)
        {
          part.Half[c][dst + i] = Imath::half(static_cast<float>(v * part.Scale));
        }
        else
        {
          part.Float[c][dst + i] = static_cast<float>(v);
        }
      }
    }
  }
  return true;
}

/// The first part's description of the data set: arrays, active scalars, geometry, format and
/// field data (`warnings` gets the field-data arrays not stored or stored with another type).
void DescribeDataSet(vtkImageData* image, const std::vector<PartData>& parts, bool half,
  int compression, Imf::Header& h0, std::vector<std::string>& warnings)
{
  Imf::StringVector arrays;
  for (const PartData& p : parts)
  {
    arrays.push_back(p.Array);
  }
  h0.insert("pxi.arrays", Imf::StringVectorAttribute(arrays));
  vtkDataArray* active = image->GetPointData()->GetScalars();
  h0.insert("pxi.activeScalars",
    Imf::StringAttribute(active && active->GetName() ? active->GetName() : ""));
  double origin[3], spacing[3];
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  int extent[6];
  image->GetExtent(extent);
  for (int a = 0; a < 3; ++a)
  {
    origin[a] += extent[2 * a] * spacing[a]; // the bundle's extent starts at 0
  }
  h0.insert("pxi.origin", Imf::V3dAttribute(Imath::V3d(origin[0], origin[1], origin[2])));
  h0.insert("pxi.spacing", Imf::V3dAttribute(Imath::V3d(spacing[0], spacing[1], spacing[2])));
  h0.insert("pxi.precision", Imf::StringAttribute(half ? "Half" : "Float"));
  h0.insert("pxi.compression", Imf::StringAttribute(CompressionName(compression)));
  Imf::StringVector fields;
  vtkFieldData* fd = image->GetFieldData();
  for (int f = 0; fd && f < fd->GetNumberOfArrays(); ++f)
  {
    std::string warning, error;
    vtkAbstractArray* fa = fd->GetAbstractArray(f);
    if (!bundle::WriteFieldArray(fa, h0, warning, error))
    {
      warnings.push_back("Field data not stored: " + error);
      continue;
    }
    if (!warning.empty())
    {
      warnings.push_back(warning);
    }
    fields.push_back(fa->GetName());
  }
  h0.insert("pxi.fields", Imf::StringVectorAttribute(fields));
}

/// One header per part; the first also describes the data set.
std::vector<Imf::Header> MakeHeaders(vtkImageData* image, const std::vector<PartData>& parts,
  bool half, int compression, std::vector<std::string>& warnings)
{
  int dims[3];
  image->GetDimensions(dims);
  std::vector<Imf::Header> headers;
  for (std::size_t p = 0; p < parts.size(); ++p)
  {
    Imf::Header h(dims[0], dims[1]);
    h.setName(parts[p].Part);
    h.setType(Imf::SCANLINEIMAGE);
    h.compression() = ToExr(compression);
    for (const std::string& ch : parts[p].Channels)
    {
      h.channels().insert(ch, Imf::Channel(half ? Imf::HALF : Imf::FLOAT));
    }
    h.insert("pxi.version", Imf::IntAttribute(bundle::FormatVersion));
    h.insert("pxi.array", Imf::StringAttribute(parts[p].Array));
    h.insert("pxi.components", Imf::IntAttribute(static_cast<int>(parts[p].Channels.size())));
    h.insert("pxi.scale", Imf::DoubleAttribute(parts[p].Scale));
    headers.push_back(h);
  }
  DescribeDataSet(image, parts, half, compression, headers[0], warnings);
  return headers;
}

/// Writes the parts to `path`; the first failure, or an empty string. `progress(p)` after part p.
std::string WriteParts(const std::string& path, std::vector<Imf::Header>& headers,
  std::vector<PartData>& parts, bool half, const std::function<void(std::size_t)>& progress)
{
  std::string failure;
  CheckedOStream os(path);
  if (!os.Ok())
  {
    return os.Error();
  }
  try
  {
    Imf::MultiPartOutputFile file(os, headers.data(), static_cast<int>(headers.size()));
    for (std::size_t p = 0; p < parts.size(); ++p)
    {
      Imf::OutputPart out(file, static_cast<int>(p));
      const int W = parts[p].Width, H = parts[p].Height;
      Imf::FrameBuffer fb;
      for (std::size_t c = 0; c < parts[p].Channels.size(); ++c)
      {
        char* base = half ? reinterpret_cast<char*>(parts[p].Half[c].data())
                          : reinterpret_cast<char*>(parts[p].Float[c].data());
        const std::size_t bytes = half ? sizeof(Imath::half) : sizeof(float);
        fb.insert(parts[p].Channels[c],
          Imf::Slice(half ? Imf::HALF : Imf::FLOAT, base, bytes, bytes * W));
      }
      out.setFrameBuffer(fb);
      out.writePixels(H);
      if (!os.Ok())
      {
        break; // the rest would be dropped anyway
      }
      progress(p);
    }
  }
  catch (const std::exception& e)
  {
    failure = e.what();
  }
  if (!os.Close())
  {
    failure = os.Error(); // the stream's own error is the first cause
  }
  return failure;
}

/// The pixel checksum of a part from its buffers (exact for the lossless compressions).
std::uint64_t PartChecksum(const PartData& part)
{
  std::vector<const float*> planes;
  std::vector<std::vector<float>> widened;
  std::size_t count = 0;
  for (const auto& f : part.Float)
  {
    planes.push_back(f.data());
    count = f.size();
  }
  for (const auto& h : part.Half)
  {
    widened.emplace_back(h.begin(), h.end()); // half -> float is exact, as OpenEXR decodes
    count = h.size();
  }
  for (const auto& w : widened)
  {
    planes.push_back(w.data());
  }
  return bundle::PixelChecksum(planes, count);
}

/// The pixel checksums of a written file, from its decoded values (lossy DWAA); empty string or
/// the failure.
std::string DecodedChecksums(const std::string& path, std::vector<std::uint64_t>& sums)
{
  try
  {
    Imf::MultiPartInputFile file(path.c_str(), 0, false);
    sums.clear();
    for (int p = 0; p < file.parts(); ++p)
    {
      const Imf::Header& h = file.header(p);
      const Imath::Box2i dw = h.dataWindow();
      const std::size_t w = static_cast<std::size_t>(dw.max.x - dw.min.x + 1);
      const std::size_t npix = w * static_cast<std::size_t>(dw.max.y - dw.min.y + 1);
      const auto* comps = h.findTypedAttribute<Imf::IntAttribute>("pxi.components");
      const auto* array = h.findTypedAttribute<Imf::StringAttribute>("pxi.array");
      const std::vector<std::string> channels =
        bundle::ChannelNames(h.name(), array->value(), comps->value());
      std::vector<std::vector<float>> planes(channels.size(), std::vector<float>(npix));
      Imf::InputPart in(file, p);
      Imf::FrameBuffer fb;
      std::vector<const float*> ptrs;
      for (std::size_t c = 0; c < channels.size(); ++c)
      {
        char* base = reinterpret_cast<char*>(planes[c].data()) -
          (static_cast<std::ptrdiff_t>(dw.min.x) + static_cast<std::ptrdiff_t>(dw.min.y) * w) * 4;
        fb.insert(channels[c], Imf::Slice(Imf::FLOAT, base, 4, 4 * w));
        ptrs.push_back(planes[c].data());
      }
      in.setFrameBuffer(fb);
      in.readPixels(dw.min.y, dw.max.y);
      sums.push_back(bundle::PixelChecksum(ptrs, npix));
    }
  }
  catch (const std::exception& e)
  {
    return std::string("the written file does not decode: ") + e.what();
  }
  return std::string();
}

/// The file must reopen with every part complete (chunk tables are written last).
std::string CheckWritten(const std::string& path, std::size_t nparts)
{
  std::string failure;
  try
  {
    Imf::MultiPartInputFile check(path.c_str(), 0, false);
    if (check.parts() != static_cast<int>(nparts))
    {
      failure = "the written file does not reopen with all its parts";
    }
    for (int p = 0; failure.empty() && p < check.parts(); ++p)
    {
      if (!check.partComplete(p))
      {
        failure = "part " + std::to_string(p) + " of the written file is incomplete";
      }
    }
  }
  catch (const std::exception& e)
  {
    failure = std::string("the written file does not reopen: ") + e.what();
  }
  return failure;
}
}

namespace
{
/// Checks one proxy image data set and appends its parts and headers (part names prefixed by
/// `prefix`; for a set, every header gets pxi.view). False with a message.
bool GatherImage(vtkImageData* image, const std::string& prefix, int view, bool half,
  int compression, const std::string& target, std::vector<PartData>& parts,
  std::vector<Imf::Header>& headers, std::vector<std::string>& warnings, std::string& error)
{
  if (!CheckInput(image, target, error))
  {
    return false;
  }
  int dims[3];
  image->GetDimensions(dims);
  vtkPointData* pd = image->GetPointData();
  std::vector<PartData> mine;
  std::set<std::string> partNames;
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
  {
    PartData part;
    if (!GatherPart(
          pd->GetAbstractArray(a), a, dims[0], dims[1], half, target, prefix, partNames, part, error))
    {
      return false;
    }
    mine.push_back(std::move(part));
  }
  std::vector<Imf::Header> h = MakeHeaders(image, mine, half, compression, warnings);
  for (Imf::Header& header : h)
  {
    if (view >= 0)
    {
      header.insert("pxi.version", Imf::IntAttribute(bundle::SetFormatVersion));
      header.insert("pxi.view", Imf::IntAttribute(view));
    }
    headers.push_back(header);
  }
  for (PartData& part : mine)
  {
    parts.push_back(std::move(part));
  }
  return true;
}

/// Every view of a camera set (a multiblock of proxy image data sets), then the set's own
/// attributes on the first part. False with a message.
bool GatherSet(vtkMultiBlockDataSet* set, bool half, int compression, const std::string& target,
  std::vector<PartData>& parts, std::vector<Imf::Header>& headers,
  std::vector<std::string>& warnings, std::string& error)
{
  const unsigned int n = set->GetNumberOfBlocks();
  if (n < 1 || n > static_cast<unsigned int>(bundle::MaxViews))
  {
    error = "The camera set has " + std::to_string(n) + " views; a bundle holds 1 to " +
      std::to_string(bundle::MaxViews) + ". Nothing written to " + target;
    return false;
  }
  Imf::StringVector names;
  for (unsigned int v = 0; v < n; ++v)
  {
    vtkImageData* image = vtkImageData::SafeDownCast(set->GetBlock(v));
    if (!image)
    {
      error = "Block " + std::to_string(v) + " of the camera set is " +
        (set->GetBlock(v) ? std::string("a ") + set->GetBlock(v)->GetClassName()
                          : std::string("empty")) +
        ", not a proxy image data set (vtkImageData). Nothing written to " + target;
      return false;
    }
    if (!GatherImage(image, bundle::ViewPartPrefix(static_cast<int>(v)), static_cast<int>(v),
          half, compression, target, parts, headers, warnings, error))
    {
      error = "View " + std::to_string(v) + ": " + error;
      return false;
    }
    const char* name =
      set->HasMetaData(v) ? set->GetMetaData(v)->Get(vtkCompositeDataSet::NAME()) : nullptr;
    names.push_back(name ? name : "");
  }
  if (parts.size() > static_cast<std::size_t>(bundle::MaxSetParts))
  {
    error = "The camera set has " + std::to_string(parts.size()) + " arrays in all; a bundle "
      "holds at most " + std::to_string(bundle::MaxSetParts) + ". Nothing written to " + target;
    return false;
  }
  headers[0].insert("pxi.set.views", Imf::IntAttribute(static_cast<int>(n)));
  headers[0].insert("pxi.set.names", Imf::StringVectorAttribute(names));
  bundle::WriteSetFieldData(set->GetFieldData(), headers[0], warnings);
  return true;
}
}

//------------------------------------------------------------------------------
void vtkProxyImageBundleWriter::WriteData()
{
  this->SetErrorCode(vtkErrorCode::NoError);
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName: set the bundle to write (*.pxi.exr).");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return;
  }
  const std::string target = this->FileName;
  vtkDataObject* input = this->Superclass::GetInput();
  vtkImageData* image = vtkImageData::SafeDownCast(input);
  vtkMultiBlockDataSet* set = vtkMultiBlockDataSet::SafeDownCast(input);
  if (!image && !set)
  {
    vtkErrorMacro("The input is not a proxy image data set (vtkImageData) or a camera set of them "
                  "(vtkMultiBlockDataSet); nothing written to "
      << target);
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return;
  }
  bundle::RegisterAttributeTypes();
  const bool half = this->Precision == PRECISION_HALF;

  // ---- Gather and check every array before anything touches the disk -------------------
  std::vector<PartData> parts;
  std::vector<Imf::Header> headers;
  std::vector<std::string> warnings;
  std::string error;
  const bool gathered = set
    ? GatherSet(set, half, this->Compression, target, parts, headers, warnings, error)
    : GatherImage(image, "", -1, half, this->Compression, target, parts, headers, warnings, error);
  if (!gathered)
  {
    vtkErrorMacro(<< error);
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return;
  }
  this->UpdateProgress(0.2);
  for (const std::string& w : warnings)
  {
    vtkWarningMacro(<< w);
  }

  // ---- Write a temporary file next to the target, check it, then rename ------------------
  std::random_device rd;
  const std::string tmp = target + ".tmp" + std::to_string(rd() % 1000000000u);
  auto progress = [&](std::size_t p) { this->UpdateProgress(0.2 + 0.7 * (p + 1) / parts.size()); };
  std::string failure;
  if (this->Compression == COMPRESSION_DWAA)
  {
    // Lossy: the checksums are of the values the file decodes to, so write it once, decode it,
    // and write it again with the checksums (the encoding is deterministic).
    std::vector<std::uint64_t> sums;
    failure = WriteParts(tmp, headers, parts, half, [](std::size_t) {});
    if (failure.empty())
    {
      failure = DecodedChecksums(tmp, sums);
    }
    for (std::size_t p = 0; failure.empty() && p < parts.size(); ++p)
    {
      bundle::AddChecksums(headers[p], sums[p]);
    }
  }
  else
  {
    for (std::size_t p = 0; p < parts.size(); ++p)
    {
      bundle::AddChecksums(headers[p], PartChecksum(parts[p]));
    }
  }
  if (failure.empty())
  {
    failure = WriteParts(tmp, headers, parts, half, progress);
  }
  if (failure.empty())
  {
    failure = CheckWritten(tmp, parts.size());
  }
  if (failure.empty() && !ReplaceFile(tmp, target))
  {
    failure = "cannot rename " + tmp + " to " + target + ": " + std::strerror(errno);
  }
  if (!failure.empty())
  {
    RemoveQuietly(tmp);
    vtkErrorMacro("Writing the proxy bundle " << target << " failed (" << failure
                                              << "); any existing file there is unchanged.");
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return;
  }
  this->UpdateProgress(1.0);
}

//------------------------------------------------------------------------------
void vtkProxyImageBundleWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Precision: " << (this->Precision == PRECISION_HALF ? "Half" : "Float") << "\n";
  os << indent << "Compression: " << CompressionName(this->Compression) << "\n";
}
