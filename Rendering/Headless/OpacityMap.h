/**
 * The opacity map of a headless colour prediction: read from a ParaView transfer-function
 * preset file (JSON: a list of objects with "Name", "RGBPoints" and "Points", the opacity
 * points as x, y, midpoint, sharpness quadruples) or given as x,a pairs, and sampled as the
 * ParaView mapper samples the display's map (vtkPiecewiseFunction::GetTable over the generating
 * table range with as many entries as the generating table).
 */
#ifndef ProxyImages_OpacityMap_h
#define ProxyImages_OpacityMap_h

#include <string>
#include <vector>

namespace proxyimages
{
namespace headless
{
/// Opacity points (x, y, midpoint, sharpness) of the preset named `name` (empty: the first one
/// with opacity points) in the ParaView preset file `path`. False with a one-line `error`.
bool ReadPresetOpacity(const std::string& path, const std::string& name,
  std::vector<double>& points, std::string& presetName, std::string& error);

/// Parses JSON text strictly (RFC 8259; no comments or trailing commas) far enough to check it;
/// exposed for the tests. False with the position of the first error.
bool CheckJson(const std::string& text, std::string& error);

/// Samples the map (quadruples) over [x0, x1] into n values; `rescale` first stretches the
/// points' x range onto [x0, x1] (ParaView's "apply preset, rescale to data range").
std::vector<float> SampleOpacity(
  const std::vector<double>& points, double x0, double x1, int n, bool rescale);

/// A key that changes whenever the sampled table does.
double TableKey(const std::vector<float>& table);
} // namespace headless
} // namespace proxyimages

#endif
