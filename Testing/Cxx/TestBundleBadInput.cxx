// Bad bundles and bad writer input. Each case must give one clear error (checked by a keyword of
// its message), no crash, and an empty output (no points, no arrays, no field data): never
// half-filled arrays presented as valid. The same reader then reads a good bundle, so no state
// sticks. Cases: a missing file, truncated files (several cut points, two compressions, file and
// memory), a valid header whose parts are missing, a future and an invalid format version,
// channels whose sizes disagree (smaller data window, subsampled channel), a renamed channel,
// NaN in the pixels, a missing field-data attribute, a plain RGB EXR picture and a PNG.
// Reader paths beyond those: an absurd data window (huge, negative, inverted), too many parts
// or arrays, MaximumNumberOfValues exceeded, an array listed twice, UINT channels, a tiled part,
// a bad pxi.scale (0, negative, NaN), a bad component count (0, too many, not the channels), a
// non-finite origin or spacing, active scalars that are not among the arrays. Crafted files keep
// the good bundle's checksum attributes (now stale) or have none; the structural checks run
// before the checksums, and each case asserts the message of its own problem.
// Writer: NaN input, a 3D image, no arrays, no file name, a missing directory.
#include "BundleTestHelpers.h"

#include <ImfDoubleAttribute.h>
#include <ImfIntAttribute.h>
#include <ImfPartType.h>
#include <ImfPreviewImage.h>
#include <ImfRgbaFile.h>
#include <ImfStringAttribute.h>
#include <ImfStringVectorAttribute.h>
#include <ImfTileDescription.h>
#include <ImfTiledOutputPart.h>
#include <ImfVecAttribute.h>

#include <sys/resource.h>

#include <cstring>
#include <sstream>

using namespace testing;

namespace
{
vtkSmartPointer<vtkImageData> Good;
std::string GoodPath;

/// Reads `path`, expecting failure with a message that contains `keyword`.
void ExpectFailure(const std::string& what, const std::string& path, const std::string& keyword)
{
  vtkNew<MessageObserver> obs;
  vtkNew<vtkProxyImageBundleReader> r;
  obs->Watch(r);
  r->SetFileName(path.c_str());
  const bool ok = r->GetExecutive()->Update() != 0;
  const bool empty = IsEmpty(r->GetOutput());
  const bool hasKeyword = obs->LastError.find(keyword) != std::string::npos;
  if (ok || obs->Errors < 1 || !empty || !hasKeyword)
  {
    ++testing::Failures();
    std::cerr << what << ": ok=" << ok << " errors=" << obs->Errors << " empty=" << empty
              << " message: " << obs->LastError << " (wanted '" << keyword << "')" << std::endl;
  }
  else
  {
    std::cout << what << ": refused: " << obs->LastError.substr(obs->LastError.find("Cannot read"))
              << std::endl;
  }
  // The same reader reads a good bundle afterwards, and fails again on the bad one.
  obs->Clear();
  r->SetFileName(GoodPath.c_str());
  CHECK(r->GetExecutive()->Update() != 0);
  CHECK(obs->Errors == 0);
  CHECK(r->GetOutput()->GetNumberOfPoints() == Good->GetNumberOfPoints());
  r->SetFileName(path.c_str());
  CHECK(r->GetExecutive()->Update() == 0);
  CHECK(IsEmpty(r->GetOutput()));
}

/// Rewrites the good bundle after `edit` changes its decoded parts.
std::string Rewrite(const std::string& name, const std::function<void(std::vector<ExrPart>&)>& edit)
{
  std::vector<ExrPart> parts = ReadExrParts(GoodPath);
  edit(parts);
  const std::string path = OutputPath(name);
  WriteExrParts(path, parts);
  return path;
}

int PartOf(std::vector<ExrPart>& parts, const std::string& name)
{
  for (std::size_t p = 0; p < parts.size(); ++p)
  {
    if (parts[p].Header.name() == name)
    {
      return static_cast<int>(p);
    }
  }
  return -1;
}

/// As WriteExrParts, but channel `uintChannel` (if any) stored as UINT, and part `tiledPart` (if
/// >= 0) written as a tiled part.
void WriteCraftedParts(const std::string& path, std::vector<ExrPart>& parts,
  const std::string& uintChannel, int tiledPart)
{
  std::vector<Imf::Header> headers;
  for (std::size_t p = 0; p < parts.size(); ++p)
  {
    Imf::Header h = parts[p].Header;
    Imf::ChannelList cl;
    for (auto c = h.channels().begin(); c != h.channels().end(); ++c)
    {
      Imf::Channel ch = c.channel();
      ch.type = uintChannel == c.name() ? Imf::UINT : Imf::FLOAT;
      cl.insert(c.name(), ch);
    }
    h.channels() = cl;
    if (static_cast<int>(p) == tiledPart)
    {
      h.setTileDescription(Imf::TileDescription(8, 8, Imf::ONE_LEVEL));
      h.setType(Imf::TILEDIMAGE);
    }
    headers.push_back(h);
  }
  Imf::MultiPartOutputFile file(path.c_str(), headers.data(), static_cast<int>(headers.size()));
  for (std::size_t p = 0; p < parts.size(); ++p)
  {
    const Imath::Box2i dw = headers[p].dataWindow();
    const int w = dw.max.x - dw.min.x + 1;
    Imf::FrameBuffer fb;
    std::size_t c = 0;
    for (auto it = headers[p].channels().begin(); it != headers[p].channels().end(); ++it, ++c)
    {
      char* base = reinterpret_cast<char*>(parts[p].Planes[c].data()) -
        (static_cast<std::ptrdiff_t>(dw.min.x) + static_cast<std::ptrdiff_t>(dw.min.y) * w) * 4;
      fb.insert(it.name(), Imf::Slice(it.channel().type, base, 4, 4 * static_cast<std::size_t>(w)));
    }
    if (static_cast<int>(p) == tiledPart)
    {
      Imf::TiledOutputPart out(file, static_cast<int>(p));
      out.setFrameBuffer(fb);
      out.writeTiles(0, out.numXTiles() - 1, 0, out.numYTiles() - 1);
    }
    else
    {
      Imf::OutputPart out(file, static_cast<int>(p));
      out.setFrameBuffer(fb);
      out.writePixels(dw.max.y - dw.min.y + 1);
    }
  }
}

/// The good bundle's bytes with every part's dataWindow box2i replaced (xMin, yMin, xMax, yMax).
/// OpenEXR's checks are the ones a real damaged header meets: the bytes are patched in place.
std::string PatchDataWindow(const std::string& name, int xMin, int yMin, int xMax, int yMax)
{
  std::vector<char> bytes = FileBytes(GoodPath);
  const std::string key("dataWindow\0box2i\0", 17);
  int patched = 0;
  for (std::size_t at = 0; at + key.size() + 20 <= bytes.size(); ++at)
  {
    if (std::memcmp(bytes.data() + at, key.data(), key.size()) == 0)
    {
      const int box[4] = { xMin, yMin, xMax, yMax }; // little-endian host, as EXR
      std::memcpy(bytes.data() + at + key.size() + 4, box, sizeof(box));
      ++patched;
    }
  }
  CHECK(patched >= 5);
  const std::string path = OutputPath(name);
  WriteBytes(path, bytes);
  return path;
}

/// The bytes of `source` with the int32 `offset` bytes after every occurrence of `key` (an
/// attribute's name and type name, with their terminating nulls) set to `value`, in place.
std::string PatchAfterKey(const std::string& name, const std::string& source, const std::string& key,
  std::size_t offset, std::int32_t value)
{
  std::vector<char> bytes = FileBytes(source);
  int patched = 0;
  for (std::size_t at = 0; at + key.size() + offset + 4 <= bytes.size(); ++at)
  {
    if (std::memcmp(bytes.data() + at, key.data(), key.size()) == 0)
    {
      std::memcpy(bytes.data() + at + key.size() + offset, &value, 4); // little-endian, as EXR
      ++patched;
    }
  }
  CHECK(patched >= 1);
  const std::string path = OutputPath(name);
  WriteBytes(path, bytes);
  return path;
}

/// An attribute's name and type name as they stand in the file, with their terminating nulls.
template <std::size_t N>
std::string Key(const char (&nameAndType)[N])
{
  return std::string(nameAndType, N); // the literal's own null ends the type name
}

/// Peak resident memory of this process so far, in MiB.
double PeakMiB()
{
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

/// Headers that make OpenEXR allocate what they declare before it reads a byte of it: each must
/// be refused by the header walk (ExrHeaderScan) before OpenEXR sees it. The first case is the
/// fuzzer's (a 32-bit size of 0x61680013 made OpenEXR 3.1 allocate and clear 1.6 GB: 24 s
/// under ASan); with the walk, the peak memory of all of them together stays far below that.
void AllocationBombs()
{
  const double before = PeakMiB();
  const std::string str = Key("pxi.activeScalars\0string");
  ExpectFailure("string attribute declaring 1.6 GB",
    PatchAfterKey("bad_bomb_string.pxi.exr", GoodPath, str, 0, 0x61680013), "declares 1634205715 bytes");
  ExpectFailure("negative attribute size",
    PatchAfterKey("bad_bomb_negative.pxi.exr", GoodPath, str, 0, -5), "negative size (-5 bytes)");
  const std::string list = Key("pxi.arrays\0stringvector");
  ExpectFailure("string vector element of 2 GB",
    PatchAfterKey("bad_bomb_vector.pxi.exr", GoodPath, list, 4, 0x7fff0000), "string vector");
  const std::string chunks = Key("chunkCount\0int");
  ExpectFailure("chunk count of 2^30",
    PatchAfterKey("bad_bomb_chunks.pxi.exr", GoodPath, chunks, 4, 1 << 30), "chunk offset table");
  const std::string withPreview = Rewrite("bad_preview_src.pxi.exr", [](std::vector<ExrPart>& parts) {
    parts[0].Header.setPreviewImage(Imf::PreviewImage(2, 2));
  });
  const std::string preview = Key("preview\0preview");
  ExpectFailure("preview of 100000 x 100000",
    PatchAfterKey("bad_bomb_preview.pxi.exr", withPreview, preview, 4, 100000), "preview");
  const double grew = PeakMiB() - before;
  std::cout << "allocation bombs: peak memory grew " << grew << " MiB" << std::endl;
  CHECK(grew < 256.0); // 1.6 GB and more each without the header walk
}

/// Sets attribute `name` of part `part` (every part if -1) to `value`.
template <class Attr, class T>
void SetAttribute(std::vector<ExrPart>& parts, int part, const char* name, const T& value)
{
  for (std::size_t p = 0; p < parts.size(); ++p)
  {
    if (part < 0 || static_cast<int>(p) == part)
    {
      parts[p].Header.insert(name, Attr(value));
    }
  }
}

/// Removes every checksum attribute (a bundle written before checksums).
void DropChecksums(std::vector<ExrPart>& parts)
{
  for (auto& p : parts)
  {
    p.Header.erase("pxi.checksum.pixels");
    p.Header.erase("pxi.checksum.attributes");
  }
}

void WriterRefuses(const std::string& what, vtkImageData* img, const std::string& path,
  const std::string& keyword)
{
  vtkNew<MessageObserver> obs;
  std::remove(path.c_str());
  vtkNew<vtkProxyImageBundleWriter> w;
  obs->Watch(w);
  w->SetInputData(img);
  if (!path.empty())
  {
    w->SetFileName(path.c_str());
  }
  w->Write();
  std::ifstream exists(path);
  if (obs->Errors < 1 || w->GetErrorCode() == 0 || exists.good() ||
    obs->LastError.find(keyword) == std::string::npos)
  {
    ++testing::Failures();
    std::cerr << "writer, " << what << ": errors=" << obs->Errors << " code=" << w->GetErrorCode()
              << " file exists=" << exists.good() << " message: " << obs->LastError << std::endl;
  }
}
}

int TestBundleBadInput(int, char*[])
{
  Good = MakeProxies(vtkProxyImageGenerator::VOLUME_DISTORTION, 32, 24);
  GoodPath = OutputPath("bad_good.pxi.exr");
  CHECK(WriteBundle(Good, GoodPath, 0, vtkProxyImageBundleWriter::COMPRESSION_NONE));
  {
    bool ok = false;
    vtkSmartPointer<vtkImageData> back = ReadBundle(GoodPath, ok);
    CHECK(ok && back->GetPointData()->GetNumberOfArrays() == 6);
  }

  ExpectFailure("missing file", OutputPath("does_not_exist.pxi.exr"), "does not exist");

  // Truncations: uncompressed and ZIP, cut inside the header, inside the offset tables and
  // inside the pixel data, and one byte short.
  for (int comp : { 0, 1 })
  {
    const std::string full = OutputPath("bad_full" + std::to_string(comp) + ".pxi.exr");
    CHECK(WriteBundle(Good, full, 0, comp));
    const std::vector<char> bytes = FileBytes(full);
    for (double frac : { 0.001, 0.02, 0.1, 0.5, 0.9 })
    {
      std::vector<char> cut(bytes.begin(), bytes.begin() + static_cast<long>(bytes.size() * frac));
      const std::string path = OutputPath("bad_truncated.pxi.exr");
      WriteBytes(path, cut);
      ExpectFailure("truncated to " + std::to_string(frac) + " (compression " +
          std::to_string(comp) + ")",
        path, "damaged or truncated");
    }
    std::vector<char> cut(bytes.begin(), bytes.end() - 1);
    const std::string path = OutputPath("bad_truncated1.pxi.exr");
    WriteBytes(path, cut);
    ExpectFailure("one byte short", path, "damaged or truncated");

    // The same from memory: every prefix length on a coarse grid fails cleanly.
    vtkNew<vtkProxyImageBundleReader> mem;
    vtkNew<MessageObserver> obs;
    obs->Watch(mem);
    mem->SetMemoryBuffer(bytes.data());
    for (std::size_t n = 0; n < bytes.size(); n += std::max<std::size_t>(1, bytes.size() / 97))
    {
      mem->SetMemoryBufferLength(static_cast<vtkIdType>(n));
      obs->Clear();
      const bool ok = mem->GetExecutive()->Update() != 0;
      // Every prefix is refused as truncated ("damaged or truncated" when OpenEXR fails,
      // "truncated or damaged" when a part is incomplete), never for another reason.
      if (ok || obs->Errors == 0 || !IsEmpty(mem->GetOutput()) ||
        obs->LastError.find("truncated") == std::string::npos)
      {
        ++testing::Failures();
        std::cerr << "memory prefix of " << n << " bytes: ok=" << ok << " errors=" << obs->Errors
                  << " message: " << obs->LastError << std::endl;
      }
    }
    mem->SetMemoryBufferLength(static_cast<vtkIdType>(bytes.size()));
    CHECK(mem->GetExecutive()->Update() != 0);
    CHECK(mem->GetOutput()->GetPointData()->GetNumberOfArrays() == 6);
  }

  // A valid header whose parts are missing: only the first two parts are kept.
  ExpectFailure("parts missing",
    Rewrite("bad_missing_parts.pxi.exr", [](std::vector<ExrPart>& parts) { parts.resize(2); }),
    "is missing");

  // Format versions (2 is a camera set's: TestBundleCameraSets).
  ExpectFailure("future version", Rewrite("bad_future.pxi.exr", [](std::vector<ExrPart>& parts) {
    for (auto& p : parts)
    {
      p.Header.typedAttribute<Imf::IntAttribute>("pxi.version").value() = 3;
    }
  }),
    "newer than this reader supports");
  ExpectFailure("version 0", Rewrite("bad_version0.pxi.exr", [](std::vector<ExrPart>& parts) {
    for (auto& p : parts)
    {
      p.Header.typedAttribute<Imf::IntAttribute>("pxi.version").value() = 0;
    }
  }),
    "invalid format version");

  // Channel sizes disagree: the attenuation part is one row shorter.
  ExpectFailure("smaller part", Rewrite("bad_sizes.pxi.exr", [](std::vector<ExrPart>& parts) {
    const int p = PartOf(parts, "attenuation");
    Imath::Box2i dw = parts[p].Header.dataWindow();
    dw.max.y -= 1;
    parts[p].Header.dataWindow() = dw;
    for (auto& plane : parts[p].Planes)
    {
      plane.resize(static_cast<std::size_t>(dw.max.x + 1) * (dw.max.y + 1));
    }
  }),
    "channel sizes disagree");
  // ... or a channel is subsampled 2x vertically.
  ExpectFailure("subsampled channel", Rewrite("bad_subsampled.pxi.exr", [](std::vector<ExrPart>& parts) {
    const int p = PartOf(parts, "depth");
    Imf::ChannelList cl;
    for (auto c = parts[p].Header.channels().begin(); c != parts[p].Header.channels().end(); ++c)
    {
      Imf::Channel ch = c.channel();
      if (std::string(c.name()) == "depth.01")
      {
        ch.ySampling = 2;
      }
      cl.insert(c.name(), ch);
    }
    parts[p].Header.channels() = cl;
  }),
    "subsampled");
  // A channel renamed: its component is missing.
  ExpectFailure("renamed channel", Rewrite("bad_channel.pxi.exr", [](std::vector<ExrPart>& parts) {
    const int p = PartOf(parts, "reference");
    Imf::ChannelList cl;
    for (auto c = parts[p].Header.channels().begin(); c != parts[p].Header.channels().end(); ++c)
    {
      cl.insert(std::string(c.name()) == "reference.G" ? "reference.Green" : c.name(), c.channel());
    }
    parts[p].Header.channels() = cl;
  }),
    "components need");

  // NaN in the data (the last part, so earlier parts decode fine first).
  ExpectFailure("NaN pixel", Rewrite("bad_nan.pxi.exr", [](std::vector<ExrPart>& parts) {
    parts.back().Planes[0][17] = std::nanf("");
  }),
    "non-finite");

  // A listed field-data attribute is missing.
  ExpectFailure("missing field", Rewrite("bad_field.pxi.exr", [](std::vector<ExrPart>& parts) {
    auto& list = parts[0].Header.typedAttribute<Imf::StringVectorAttribute>("pxi.fields").value();
    list.push_back("NotThere");
  }),
    "NotThere");

  // ---- Reader paths the cases above do not reach ------------------------------------------
  // An absurd data window, the same in every part: huge, starting at a huge negative
  // coordinate, inverted (negative size).
  ExpectFailure("huge data window", PatchDataWindow("bad_dw_huge.pxi.exr", 0, 0, 99999, 23),
    "data window is 100000 x 24");
  ExpectFailure("huge data window, both sides",
    PatchDataWindow("bad_dw_huge2.pxi.exr", 0, 0, 1 << 30, 1 << 30), "data window");
  ExpectFailure("negative data window origin",
    PatchDataWindow("bad_dw_negative.pxi.exr", -2000000000, 0, 31, 23), "data window");
  ExpectFailure("inverted data window", PatchDataWindow("bad_dw_inverted.pxi.exr", 31, 0, 0, 23),
    "data window");

  // Too many arrays listed, and too many parts.
  ExpectFailure("too many arrays", Rewrite("bad_many_arrays.pxi.exr", [](std::vector<ExrPart>& parts) {
    auto& list = parts[0].Header.typedAttribute<Imf::StringVectorAttribute>("pxi.arrays").value();
    for (int i = 0; i < 300; ++i)
    {
      list.push_back("Extra" + std::to_string(i));
    }
  }),
    "306 arrays");
  ExpectFailure("too many parts", Rewrite("bad_many_parts.pxi.exr", [](std::vector<ExrPart>& parts) {
    const ExrPart opacity = parts[PartOf(parts, "opacity")];
    for (int i = 0; i < 260; ++i)
    {
      ExrPart extra = opacity;
      extra.Header.setName("extra" + std::to_string(i));
      parts.push_back(extra);
    }
  }),
    "266 parts");

  // MaximumNumberOfValues: the good bundle holds 32 x 24 x 24 values.
  {
    vtkNew<MessageObserver> obs;
    vtkNew<vtkProxyImageBundleReader> r;
    obs->Watch(r);
    r->SetFileName(GoodPath.c_str());
    r->SetMaximumNumberOfValues(32 * 24 * 10);
    const bool ok = r->GetExecutive()->Update() != 0;
    if (ok || !IsEmpty(r->GetOutput()) ||
      obs->LastError.find("more than MaximumNumberOfValues (7680)") == std::string::npos)
    {
      ++testing::Failures();
      std::cerr << "MaximumNumberOfValues: ok=" << ok << " message: " << obs->LastError
                << std::endl;
    }
    else
    {
      std::cout << "MaximumNumberOfValues: refused: " << obs->LastError << std::endl;
    }
    obs->Clear();
    r->SetMaximumNumberOfValues(vtkIdType(1) << 30);
    CHECK(r->GetExecutive()->Update() != 0 && obs->Errors == 0);
    CHECK(r->GetOutput()->GetNumberOfPoints() == Good->GetNumberOfPoints());
  }

  // An array listed twice.
  ExpectFailure("array listed twice", Rewrite("bad_twice.pxi.exr", [](std::vector<ExrPart>& parts) {
    auto& list = parts[0].Header.typedAttribute<Imf::StringVectorAttribute>("pxi.arrays").value();
    list.push_back(list[1]);
  }),
    "is listed twice");

  // A UINT channel (neither half nor float).
  {
    std::vector<ExrPart> parts = ReadExrParts(GoodPath);
    const std::string path = OutputPath("bad_uint.pxi.exr");
    WriteCraftedParts(path, parts, "opacity.A", -1);
    ExpectFailure("UINT channel", path, "channel opacity.A is UINT, not half or float");
  }
  // A tiled part (the reader reads scanline parts only).
  {
    std::vector<ExrPart> parts = ReadExrParts(GoodPath);
    const std::string path = OutputPath("bad_tiled.pxi.exr");
    WriteCraftedParts(path, parts, "", PartOf(parts, "attenuation"));
    ExpectFailure("tiled part", path, "not a flat scanline image");
  }

  // pxi.scale 0, negative, NaN, infinite.
  for (double scale : { 0.0, -4.0, std::nan(""), HUGE_VAL })
  {
    std::ostringstream name;
    name << "pxi.scale " << scale;
    ExpectFailure(name.str(), Rewrite("bad_scale.pxi.exr", [scale](std::vector<ExrPart>& parts) {
      SetAttribute<Imf::DoubleAttribute>(parts, PartOf(parts, "depth"), "pxi.scale", scale);
    }),
      "invalid pxi.scale");
  }
  // pxi.components 0, beyond the maximum, and not the number of channels.
  for (int comps : { 0, -1, 5000 })
  {
    ExpectFailure("pxi.components " + std::to_string(comps),
      Rewrite("bad_components.pxi.exr", [comps](std::vector<ExrPart>& parts) {
        SetAttribute<Imf::IntAttribute>(parts, PartOf(parts, "reference"), "pxi.components", comps);
      }),
      "invalid pxi.components " + std::to_string(comps));
  }
  ExpectFailure("pxi.components 3 for 4 channels",
    Rewrite("bad_components3.pxi.exr", [](std::vector<ExrPart>& parts) {
      SetAttribute<Imf::IntAttribute>(parts, PartOf(parts, "reference"), "pxi.components", 3);
    }),
    "components need");

  // A non-finite origin or spacing (with and without checksums).
  ExpectFailure("NaN origin", Rewrite("bad_origin.pxi.exr", [](std::vector<ExrPart>& parts) {
    SetAttribute<Imf::V3dAttribute>(parts, 0, "pxi.origin", Imath::V3d(0, std::nan(""), 0));
  }),
    "pxi.origin is not finite");
  ExpectFailure("infinite spacing", Rewrite("bad_spacing.pxi.exr", [](std::vector<ExrPart>& parts) {
    DropChecksums(parts);
    SetAttribute<Imf::V3dAttribute>(parts, 0, "pxi.spacing", Imath::V3d(1, 1, HUGE_VAL));
  }),
    "pxi.spacing is not finite");

  // Active scalars that are not among the arrays.
  ExpectFailure("active scalars", Rewrite("bad_active.pxi.exr", [](std::vector<ExrPart>& parts) {
    DropChecksums(parts);
    SetAttribute<Imf::StringAttribute>(parts, 0, "pxi.activeScalars", std::string("Nowhere"));
  }),
    "active scalars 'Nowhere' are not among the arrays");

  // A plain RGB picture.
  {
    const std::string path = OutputPath("bad_plain_rgb.pxi.exr");
    std::vector<Imf::Rgba> px(16 * 8, Imf::Rgba(0.5f, 0.25f, 0.125f, 1.0f));
    Imf::RgbaOutputFile out(path.c_str(), 16, 8, Imf::WRITE_RGBA);
    out.setFrameBuffer(px.data(), 1, 16);
    out.writePixels(8);
  }
  ExpectFailure("plain RGB EXR", OutputPath("bad_plain_rgb.pxi.exr"), "not a proxy image bundle");
  vtkNew<vtkProxyImageBundleReader> probe;
  CHECK(probe->CanReadFile(OutputPath("bad_plain_rgb.pxi.exr").c_str()) == 1); // it is an EXR
  CHECK(probe->CanReadFile(GoodPath.c_str()) == 1);
  CHECK(probe->CanReadFile(OutputPath("does_not_exist.pxi.exr").c_str()) == 0);

  // Not an EXR at all (PNG signature and a few bytes).
  {
    const std::string path = OutputPath("bad_png.pxi.exr");
    WriteBytes(path, { '\x89', 'P', 'N', 'G', '\r', '\n', '\x1a', '\n', 0, 0, 0, 13 });
    CHECK(probe->CanReadFile(path.c_str()) == 0);
    ExpectFailure("PNG bytes", path, "not an image file");
  }
  AllocationBombs();

  // ---- Writer ------------------------------------------------------------------------------
  {
    vtkNew<vtkImageData> nan;
    nan->DeepCopy(Good);
    vtkFloatArray::SafeDownCast(nan->GetPointData()->GetArray("Attenuation"))->SetComponent(5, 3, std::nanf(""));
    WriterRefuses("NaN", nan, OutputPath("bad_writer_nan.pxi.exr"), "non-finite");
    vtkNew<vtkImageData> vol;
    vol->SetDimensions(4, 4, 4);
    vtkNew<vtkFloatArray> s;
    s->SetName("Scalars");
    s->SetNumberOfTuples(64);
    s->FillValue(1.0f);
    vol->GetPointData()->SetScalars(s);
    WriterRefuses("3D image", vol, OutputPath("bad_writer_3d.pxi.exr"), "W x H x 1");
    vtkNew<vtkImageData> bare;
    bare->SetDimensions(4, 4, 1);
    WriterRefuses("no arrays", bare, OutputPath("bad_writer_bare.pxi.exr"), "no point arrays");
    WriterRefuses("no file name", Good, "", "No FileName");
    WriterRefuses("missing directory", Good, OutputPath("no/such/dir/x.pxi.exr"), "cannot create");
  }
  return testing::Finish("TestBundleBadInput");
}

int main(int argc, char* argv[])
{
  return TestBundleBadInput(argc, argv);
}
