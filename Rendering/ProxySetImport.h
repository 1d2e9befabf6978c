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

class vtkDataObject;
class vtkImageData;

namespace proxyimages
{
namespace render
{
/// Reads `proxies` into `set` (its Version is left to the caller). False with `error` when the
/// data set is not proxies (no camera field data, under 2x2 pixels). A colour model that cannot
/// be used (other intervals, no Attenuation) leaves HasModel false and says why in `warning`.
bool ImportProxySet(vtkImageData* proxies, ProxySet& set, std::string& error, std::string& warning);

/// Reads a camera set (a vtkMultiBlockDataSet whose leaves are proxy image data sets, blocks
/// "View <i>", TEAM.md) or a single proxy image data set (a set of one view) into `set`; each
/// view's Version is `version` * 4096 + its index + 1, so views differ and a new `version` makes
/// every view new. False with `error` when a leaf is not proxies, when there is no leaf, or when
/// some views have depth segments and others do not (refused: their merge would mix media).
bool ImportProxyViewSet(
  vtkDataObject* input, double version, ProxyViewSet& set, std::string& error, std::string& warning);
} // namespace render
} // namespace proxyimages

#endif
