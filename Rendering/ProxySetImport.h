/**
 * Fills the pass library's ProxySet from a proxy image data set (the contract of
 * Documentation/architecture.md), for both clients: the ParaView mapper and the headless
 * renderer. The field data is read by the contract's one reader (Contract/ProxyFieldData.h, the
 * same reader and checks as Predict Colors for the colour model), the names are the contract's.
 */
#ifndef ProxyImages_ProxySetImport_h
#define ProxyImages_ProxySetImport_h

#include "ProxySet.h"

#include <string>

class vtkImageData;

namespace proxyimages
{
namespace render
{
/// Reads `proxies` into `set` (its Version is left to the caller). False with `error` when the
/// data set is not proxies (no camera field data, under 2x2 pixels). A colour model that cannot
/// be used (other intervals, no Attenuation) leaves HasModel false and says why in `warning`.
bool ImportProxySet(vtkImageData* proxies, ProxySet& set, std::string& error, std::string& warning);
} // namespace render
} // namespace proxyimages

#endif
