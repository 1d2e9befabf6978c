#include "ExrHeaderScan.h"

#include <Iex.h>

#include <algorithm>
#include <cstring>
#include <vector>

namespace proxyimages
{
namespace bundle
{
namespace
{
constexpr std::uint32_t Magic = 20000630; // 0x76 0x2f 0x31 0x01, little-endian
constexpr std::uint32_t TiledFlag = 0x200, LongNamesFlag = 0x400, NonImageFlag = 0x800,
                        MultiPartFlag = 0x1000;
constexpr std::uint32_t KnownFlags = TiledFlag | LongNamesFlag | NonImageFlag | MultiPartFlag;

/// Reads the stream from its position to a bound, remembering how much is left.
class Cursor
{
public:
  Cursor(Imf::IStream& s, std::uint64_t size)
    : S(s)
    , Size(size)
  {
  }
  std::uint64_t Left() { return this->Size - std::min(this->Size, this->S.tellg()); }
  bool Bytes(char* out, std::uint64_t n)
  {
    if (n > this->Left())
    {
      return false;
    }
    this->S.read(out, static_cast<int>(n));
    return true;
  }
  bool Int(std::int32_t& v)
  {
    unsigned char b[4];
    if (!this->Bytes(reinterpret_cast<char*>(b), 4))
    {
      return false;
    }
    v = static_cast<std::int32_t>(static_cast<std::uint32_t>(b[0]) |
      (static_cast<std::uint32_t>(b[1]) << 8) | (static_cast<std::uint32_t>(b[2]) << 16) |
      (static_cast<std::uint32_t>(b[3]) << 24));
    return true;
  }
  /// A null-terminated name of at most `limit` characters (empty: the end of a list).
  bool Name(std::string& out, int limit)
  {
    out.clear();
    for (;;)
    {
      char c = 0;
      if (!this->Bytes(&c, 1) || static_cast<int>(out.size()) > limit)
      {
        return false;
      }
      if (c == 0)
      {
        return true;
      }
      out.push_back(c);
    }
  }
  void Skip(std::uint64_t n) { this->S.seekg(this->S.tellg() + n); }

private:
  Imf::IStream& S;
  std::uint64_t Size;
};

/// What a part's header says about the size of its chunk offset table.
struct PartFacts
{
  bool HasChunkCount = false;
  std::int32_t ChunkCount = 0;
  bool HasDataWindow = false;
  std::int32_t MinY = 0, MaxY = -1;
  int Compression = 0; // NO_COMPRESSION
  bool Tiled = false;   // a `tiles` attribute: OpenEXR sizes the table from the tiles
};

/// Scan lines per chunk for OpenEXR's compression codes (ImfCompression.h).
int LinesPerChunk(int compression)
{
  switch (compression)
  {
    case 3:   // ZIP
    case 5:   // PXR24
      return 16;
    case 4:   // PIZ
    case 6:   // B44
    case 7:   // B44A
    case 8:   // DWAA
      return 32;
    case 9:   // DWAB
      return 256;
    default:  // NONE, RLE, ZIPS and unknown codes: one line
      return 1;
  }
}

/// The value of one attribute whose contents size an allocation: checked, or skipped.
bool CheckValue(Cursor& c, const std::string& name, const std::string& type, std::int32_t size,
  PartFacts& facts, std::string& error)
{
  if (type == "stringvector")
  {
    std::int64_t read = 0;
    while (read < size)
    {
      std::int32_t n = 0;
      if (size - read < 4 || !c.Int(n) || n < 0 || n > size - read - 4)
      {
        error = "its attribute " + name + " (a string vector) holds a string longer than itself";
        return false;
      }
      c.Skip(static_cast<std::uint64_t>(n));
      read += 4 + static_cast<std::int64_t>(n);
    }
    return true;
  }
  if (type == "preview")
  {
    std::int32_t w = 0, h = 0;
    if (size < 8 || !c.Int(w) || !c.Int(h) || w < 0 || h < 0 ||
      4 * static_cast<std::int64_t>(w) * h != static_cast<std::int64_t>(size) - 8)
    {
      error = "its preview image does not fit in its attribute";
      return false;
    }
    c.Skip(static_cast<std::uint64_t>(size) - 8);
    return true;
  }
  if (name == "chunkCount" && type == "int" && size == 4)
  {
    facts.HasChunkCount = c.Int(facts.ChunkCount);
    return facts.HasChunkCount;
  }
  if (name == "dataWindow" && type == "box2i" && size == 16)
  {
    std::int32_t minX = 0, maxX = 0;
    facts.HasDataWindow = c.Int(minX) && c.Int(facts.MinY) && c.Int(maxX) && c.Int(facts.MaxY);
    return facts.HasDataWindow;
  }
  facts.Tiled = facts.Tiled || name == "tiles";
  if (name == "compression" && type == "compression" && size == 1)
  {
    char code = 0;
    const bool ok = c.Bytes(&code, 1);
    facts.Compression = static_cast<unsigned char>(code);
    return ok;
  }
  c.Skip(static_cast<std::uint64_t>(size));
  return true;
}

/// One part's attributes up to the empty name that ends them. `end` is set when the first name
/// is empty (the end of a multi-part file's header list).
bool ScanPart(Cursor& c, int nameLimit, bool multiPart, PartFacts& facts, bool& end, std::string& error)
{
  end = false;
  for (int count = 0;; ++count)
  {
    std::string name, type;
    if (!c.Name(name, nameLimit))
    {
      error = "an attribute name is unterminated or longer than " + std::to_string(nameLimit) +
        " characters";
      return false;
    }
    if (name.empty())
    {
      end = multiPart && count == 0;
      return true;
    }
    if (count >= MaxAttributesPerPart)
    {
      error = "a part has more than " + std::to_string(MaxAttributesPerPart) + " attributes";
      return false;
    }
    std::int32_t size = 0;
    if (!c.Name(type, nameLimit) || !c.Int(size))
    {
      error = "the attribute " + name + " is cut off";
      return false;
    }
    if (size < 0)
    {
      error = "its attribute " + name + " declares a negative size (" + std::to_string(size) + " bytes)";
      return false;
    }
    if (static_cast<std::uint64_t>(size) > c.Left())
    {
      error = "its attribute " + name + " declares " + std::to_string(size) +
        " bytes, more than the " + std::to_string(c.Left()) + " left in the file";
      return false;
    }
    if (!CheckValue(c, name, type, size, facts, error))
    {
      error = error.empty() ? "the attribute " + name + " is cut off" : error;
      return false;
    }
  }
}

/// Entries of the part's chunk offset table, as OpenEXR will size it (-1: not a scanline part
/// OpenEXR can size from what was read; the reader refuses such parts later).
std::int64_t ChunkEntries(const PartFacts& f)
{
  if (f.HasChunkCount)
  {
    return f.ChunkCount;
  }
  if (!f.HasDataWindow || f.Tiled)
  {
    return 0; // tiled parts: ProxyImages reads none (the reader refuses them with a message)
  }
  const std::int64_t lines = static_cast<std::int64_t>(f.MaxY) - f.MinY + 1;
  const int per = LinesPerChunk(f.Compression);
  return lines <= 0 ? 0 : (lines + per - 1) / per;
}

bool ScanAll(Cursor& c, int maxParts, std::string& error)
{
  std::int32_t magic = 0, version = 0;
  if (!c.Int(magic) || static_cast<std::uint32_t>(magic) != Magic)
  {
    error = "it is not an image file (no OpenEXR magic number)";
    return false;
  }
  if (!c.Int(version) || (version & 0xff) != 2 ||
    (static_cast<std::uint32_t>(version) & ~0xffu & ~KnownFlags) != 0)
  {
    error = "its OpenEXR version field (" + std::to_string(version) + ") is not one OpenEXR 3.1 reads";
    return false;
  }
  const bool multiPart = (version & MultiPartFlag) != 0;
  const int nameLimit = (version & LongNamesFlag) != 0 ? 255 : 31;
  std::vector<std::int64_t> entries;
  for (;;)
  {
    PartFacts facts;
    bool end = false;
    if (!ScanPart(c, nameLimit, multiPart, facts, end, error))
    {
      return false;
    }
    if (end)
    {
      break;
    }
    entries.push_back(ChunkEntries(facts));
    if (!multiPart)
    {
      break;
    }
    if (static_cast<int>(entries.size()) > maxParts)
    {
      error = "it has more than " + std::to_string(maxParts) + " parts";
      return false;
    }
  }
  std::uint64_t total = 0;
  for (std::int64_t n : entries)
  {
    if (n < 0 || static_cast<std::uint64_t>(n) > c.Left() / 8)
    {
      error = "a part's chunk offset table (" + std::to_string(n) +
        " chunks) does not fit in the file";
      return false;
    }
    total += 8 * static_cast<std::uint64_t>(n);
  }
  if (total > c.Left())
  {
    error = "its parts' chunk offset tables do not fit in the file";
    return false;
  }
  return true;
}
}

bool ScanExrHeaders(Imf::IStream& stream, std::uint64_t size, int maxParts, std::string& error)
{
  const std::uint64_t where = stream.tellg();
  Cursor c(stream, size);
  bool ok = false;
  try
  {
    ok = ScanAll(c, maxParts, error);
  }
  catch (const std::exception& e)
  {
    error = std::string("its headers cannot be read (") + e.what() + ")";
    ok = false;
  }
  stream.seekg(where);
  return ok;
}
}
}
