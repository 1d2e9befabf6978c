/**
 * @brief   The proxy image bundle format (*.pxi.exr), shared by the writer and the reader.
 *
 * A bundle is one multi-part OpenEXR file. Each point-data array of the proxy image data set is
 * one scanline part, in the data set's array order:
 *
 * | array         | part name     | channels                                   |
 * |---------------|---------------|--------------------------------------------|
 * | `Depth`       | `depth`       | `depth.00` .. (one per isovalue)           |
 * | `Distortion`  | `distortion`  | `distortion.00` ..                         |
 * | `Attenuation` | `attenuation` | `attenuation.00` .. `attenuation.<L-1>`    |
 * | `Opacity`     | `opacity`     | `opacity.A`                                |
 * | `Reference`   | `reference`   | `reference.R`, `.G`, `.B`, `.A`            |
 * | any other `X` | `X`           | `X.00` ..                                  |
 *
 * Every part carries `pxi.version` (int), `pxi.array` (the VTK array name), `pxi.components`
 * (int) and `pxi.scale` (double, a power of two: stored value = value * scale; 1 unless Half
 * would overflow 65504). The first part also carries the data set: `pxi.arrays` (the point
 * arrays in order), `pxi.activeScalars`, `pxi.origin`, `pxi.spacing`, `pxi.precision`,
 * `pxi.fields` (the field-data arrays in order) and one typed attribute `pxi.field.<Name>` per
 * field-data array, with `pxi.fieldComponents.<Name>` when it has more than one component and
 * `pxi.fieldType.<Name>` (the VTK type id) for numeric types other than double, float and int.
 *
 * A camera set (a vtkMultiBlockDataSet of proxy image data sets, the generator's CameraSet Ring
 * or Sphere) is one bundle too, of format version 2 (`pxi.version` 2 on every part): view v's
 * parts are those above named `v<v>.<part>` (channels `v<v>.<part>.<suffix>`), each with
 * `pxi.view` (int v); the first part of each view describes that view as the first part of a
 * single bundle does. The bundle's first part (view 0's first) also carries `pxi.set.views`
 * (int N), `pxi.set.names` (the blocks' names) and the multiblock's field data as
 * `pxi.setfield.<Name>` attributes listed by `pxi.setfields` (typed as `pxi.field.*`).
 * Single data sets keep version 1, so older readers still read them.
 *
 * Internal to ProxyImages::IO: this header includes OpenEXR and is not installed.
 */
#ifndef ProxyBundleFormat_h
#define ProxyBundleFormat_h

#include <ImfAttribute.h>
#include <ImfHeader.h>
#include <ImfIO.h>

#include <cstdint>
#include <string>
#include <vector>

class vtkAbstractArray;
class vtkFieldData;

namespace proxyimages
{
namespace bundle
{
/// The format version this code writes, and the newest it reads.
constexpr int FormatVersion = 1;
/// The format version of camera-set bundles (the newest this code reads).
constexpr int SetFormatVersion = 2;
/// Largest number of views of a set bundle, and of parts of all its views together.
constexpr int MaxViews = 256;
constexpr int MaxSetParts = 16384;
/// Largest finite half value: Half channels are scaled so that no value exceeds it.
constexpr double HalfMax = 65504.0;
/// Limits that the reader enforces before it allocates anything.
constexpr int MaxImageSize = 16384;
constexpr int MaxComponents = 4096;
constexpr int MaxParts = 256;

/// A vector of doubles as an EXR attribute of type `pxiDoubleVector` (little-endian IEEE doubles).
struct DoubleList
{
  std::vector<double> Values;
};
/// A vector of 32-bit ints as an EXR attribute of type `pxiIntVector`.
struct IntList
{
  std::vector<int> Values;
};

/// Registers the two attribute types with OpenEXR (once per process; thread safe).
void RegisterAttributeTypes();

/// The prefix of view v's part names in a set bundle ("v<v>.").
std::string ViewPartPrefix(int view);

/// Writes a set's multiblock field data to `header` as `pxi.setfield.*` attributes listed by
/// `pxi.setfields`; `warnings` gets the arrays not stored or stored with another type.
void WriteSetFieldData(vtkFieldData* fd, Imf::Header& header, std::vector<std::string>& warnings);
/// Reads them back (false with `error` when an entry is missing or malformed).
bool ReadSetFieldData(const Imf::Header& header, vtkFieldData* fd, std::string& error);

/// The part name of a point array ("Depth" -> "depth", ...; other arrays keep their name).
std::string PartName(const std::string& arrayName);
/// The channel names of a part, in component order.
std::vector<std::string> ChannelNames(
  const std::string& partName, const std::string& arrayName, int components);

/// The power of two s such that max|v| * s <= HalfMax (1 when max|v| <= HalfMax already).
double HalfScale(double maxAbs);

/**
 * Adds one field-data array to an EXR header as typed attributes. Returns false (with a message
 * in `error`) for arrays that cannot be stored; `warning` is set when the array is stored but
 * will read back with another type.
 */
bool WriteFieldArray(
  vtkAbstractArray* array, Imf::Header& header, std::string& warning, std::string& error);

/**
 * Rebuilds the field data listed in `pxi.fields` from the header. Returns false with a message
 * when an entry is missing or malformed; `fd` is then left unchanged.
 */
bool ReadFieldData(const Imf::Header& header, vtkFieldData* fd, std::string& error);

//------------------------------------------------------------------------------------------------
// Checksums (OpenEXR has none). Every part carries
//   pxi.checksum.pixels      string, 16 hex digits: PixelChecksum of the part's decoded values
//   pxi.checksum.attributes  string vector, "<name> <16 hex digits>" per pxi.* attribute of the
//                            part (all but this list): AttributeChecksum of its type and value.
constexpr const char* PixelChecksumKey = "pxi.checksum.pixels";
constexpr const char* AttributeChecksumsKey = "pxi.checksum.attributes";

/// 64-bit FNV-1a over the 32-bit patterns of the values, in four interleaved lanes (word i goes
/// to lane i % 4; lanes combined by FNV-1a over their 8-byte values), planes in channel order,
/// each plane top row first: the values as decoded to float (before pxi.scale is undone).
std::uint64_t PixelChecksum(const std::vector<const float*>& planes, std::size_t count);
/// 64-bit FNV-1a over the type name, a zero byte and the attribute's value as OpenEXR stores it.
std::uint64_t AttributeChecksum(const Imf::Attribute& attribute);
std::string Hex64(std::uint64_t v);

/// Adds both checksum attributes to `header` (after every other pxi.* attribute is in).
void AddChecksums(Imf::Header& header, std::uint64_t pixels);
/// Whether the header carries any checksum attribute.
bool HasChecksums(const Imf::Header& header);
/**
 * Checks the attribute checksums of a header; false with a message naming the part (`part`)
 * and the damaged attribute. `pixels` gets the stored pixel checksum.
 */
bool VerifyAttributes(const Imf::Header& header, const std::string& part, std::uint64_t& pixels,
  std::string& error);

/// An OpenEXR input stream over a memory buffer that it does not own.
class MemoryIStream : public Imf::IStream
{
public:
  MemoryIStream(const char* data, std::size_t size);
  bool read(char c[], int n) override;
  uint64_t tellg() override;
  void seekg(uint64_t pos) override;

private:
  const char* Data;
  std::size_t Size;
  std::size_t Pos = 0;
};
}
}

// Explicit specializations of the two attribute types (defined in ProxyBundleFormat.cxx).
OPENEXR_IMF_INTERNAL_NAMESPACE_HEADER_ENTER
template <>
const char* TypedAttribute<proxyimages::bundle::DoubleList>::staticTypeName();
template <>
void TypedAttribute<proxyimages::bundle::DoubleList>::writeValueTo(OStream& os, int version) const;
template <>
void TypedAttribute<proxyimages::bundle::DoubleList>::readValueFrom(
  IStream& is, int size, int version);
template <>
const char* TypedAttribute<proxyimages::bundle::IntList>::staticTypeName();
template <>
void TypedAttribute<proxyimages::bundle::IntList>::writeValueTo(OStream& os, int version) const;
template <>
void TypedAttribute<proxyimages::bundle::IntList>::readValueFrom(
  IStream& is, int size, int version);
OPENEXR_IMF_INTERNAL_NAMESPACE_HEADER_EXIT

#endif
