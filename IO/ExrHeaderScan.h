/**
 * @brief   A walk over an OpenEXR file's headers that refuses what OpenEXR would trust.
 *
 * OpenEXR 3.1 allocates an attribute's declared size before it reads a byte of the value
 * (`TypedAttribute<std::string>`, opaque attributes of unknown types), a string vector's element
 * sizes, a preview's width x height and a part's chunk offset table (its chunk count, or the lines
 * of its data window) the same way: a 400-byte damaged file can make it allocate and clear
 * gigabytes (docs: reliability.md, finding 1). ScanExrHeaders reads the magic number, the version
 * field and every part's attributes (name, type name, size) without their values, except the few
 * whose contents size an allocation, and refuses the file when:
 * - the magic number or the version (2) is wrong, or a flag OpenEXR 3.1 does not know is set;
 * - a name is longer than the version's limit (31, or 255 with the long-name flag) or unterminated;
 * - an attribute's size is negative or larger than the bytes left in the file;
 * - a string vector's element, or a preview image, does not fit in its attribute;
 * - a part's chunk offset table (8 bytes a chunk) does not fit in the bytes left after the headers;
 * - there are more than `maxParts` parts or more than MaxAttributesPerPart attributes in a part.
 * The stream is left where it was. Internal to ProxyImages::IO; free of VTK.
 */
#ifndef ExrHeaderScan_h
#define ExrHeaderScan_h

#include <ImfIO.h>

#include <cstdint>
#include <string>

namespace proxyimages
{
namespace bundle
{
/// More attributes than this in one part is not a file we wrote (ours carry under 100).
constexpr int MaxAttributesPerPart = 4096;

/// True when the headers of the `size`-byte stream can be handed to OpenEXR; otherwise false and
/// `error` says what is wrong (a sentence without the file's name).
bool ScanExrHeaders(Imf::IStream& stream, std::uint64_t size, int maxParts, std::string& error);
}
}
#endif
