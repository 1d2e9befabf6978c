#include "OpacityMap.h"

#include "JsonParser.h"

#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>

namespace proxyimages
{
namespace headless
{
namespace
{
// The presets of a preset file: the items of its list, or the file's one object.
bool ListPresets(const Json& root, const std::string& path, std::vector<const Json*>& presets,
  std::string& error)
{
  if (root.Type == Json::Array)
  {
    for (const Json& item : root.Items)
    {
      presets.push_back(&item);
    }
  }
  else if (root.Type == Json::Object)
  {
    presets.push_back(&root); // one preset, not in a list
  }
  else
  {
    error = path + " is not a ParaView preset file (expected a list of presets)";
    return false;
  }
  return true;
}

// The preset named `name` (empty: the first with opacity "Points").
const Json* ChoosePreset(const std::vector<const Json*>& presets, const std::string& path,
  const std::string& name, std::string& presetName, std::string& error)
{
  std::string available;
  for (const Json* p : presets)
  {
    if (p->Type != Json::Object)
    {
      error = path + ": a preset is not a JSON object";
      return nullptr;
    }
    const Json* n = p->Find("Name");
    const std::string pname = n && n->Type == Json::String ? n->S : std::string();
    available += (available.empty() ? "" : ", ") + ("'" + pname + "'");
    const Json* pts = p->Find("Points");
    if (name.empty() ? (pts != nullptr) : (pname == name))
    {
      presetName = pname;
      return p;
    }
  }
  error = name.empty() ? path + " has no preset with opacity \"Points\""
                       : path + " has no preset named '" + name + "' (it has " +
      (available.empty() ? std::string("none") : available) + ")";
  return nullptr;
}

// The chosen preset's "Points": quadruples of numbers, all but x in [0, 1].
bool ReadPoints(const Json& preset, const std::string& path, const std::string& presetName,
  std::vector<double>& points, std::string& error)
{
  const Json* pts = preset.Find("Points");
  if (!pts || pts->Type != Json::Array)
  {
    error = "preset '" + presetName + "' in " + path + " has no opacity \"Points\" list";
    return false;
  }
  if (pts->Items.empty() || pts->Items.size() % 4 != 0)
  {
    error = "preset '" + presetName + "': \"Points\" must hold x, y, midpoint, sharpness "
                                      "quadruples (it has " +
      std::to_string(pts->Items.size()) + " values)";
    return false;
  }
  for (size_t i = 0; i < pts->Items.size(); ++i)
  {
    if (pts->Items[i].Type != Json::Number)
    {
      error = "preset '" + presetName + "': \"Points\" value " + std::to_string(i) +
        " is not a number";
      return false;
    }
    const double x = pts->Items[i].N;
    if (i % 4 != 0 && (x < 0.0 || x > 1.0))
    {
      error = "preset '" + presetName + "': opacity, midpoint and sharpness must lie in [0, 1] (\"Points\" value " +
        std::to_string(i) + " is " + std::to_string(x) + ")";
      return false;
    }
    points.push_back(x);
  }
  return true;
}
} // namespace

bool CheckJson(const std::string& text, std::string& error)
{
  Json j;
  return JsonParser(text).Parse(j, error);
}

bool ReadPresetOpacity(const std::string& path, const std::string& name,
  std::vector<double>& points, std::string& presetName, std::string& error)
{
  points.clear();
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    error = "cannot open the opacity map " + path;
    return false;
  }
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Json root;
  std::string why;
  if (!JsonParser(text).Parse(root, why))
  {
    error = path + " is not valid JSON (" + why + ")";
    return false;
  }
  std::vector<const Json*> presets;
  if (!ListPresets(root, path, presets, error))
  {
    return false;
  }
  const Json* chosen = ChoosePreset(presets, path, name, presetName, error);
  return chosen && ReadPoints(*chosen, path, presetName, points, error);
}

std::vector<float> SampleOpacity(
  const std::vector<double>& points, double x0, double x1, int n, bool rescale)
{
  vtkNew<vtkPiecewiseFunction> f;
  double lo = points.empty() ? 0.0 : points[0], hi = lo;
  for (size_t i = 0; i + 3 < points.size(); i += 4)
  {
    lo = std::min(lo, points[i]);
    hi = std::max(hi, points[i]);
  }
  for (size_t i = 0; i + 3 < points.size(); i += 4)
  {
    double x = points[i];
    if (rescale && hi > lo)
    {
      x = x0 + (x - lo) / (hi - lo) * (x1 - x0);
    }
    f->AddPoint(x, points[i + 1], points[i + 2], points[i + 3]);
  }
  std::vector<float> table(static_cast<size_t>(std::max(n, 0)), 0.0f);
  if (n > 0)
  {
    f->GetTable(x0, x1, n, table.data());
  }
  return table;
}

double TableKey(const std::vector<float>& table)
{
  // FNV-1a of the values, kept within a double's exact integers.
  std::uint64_t h = 1469598103934665603ull;
  for (float v : table)
  {
    unsigned char b[sizeof(float)];
    std::memcpy(b, &v, sizeof b);
    for (unsigned char c : b)
    {
      h = (h ^ c) * 1099511628211ull;
    }
  }
  return static_cast<double>(h >> 12);
}
} // namespace headless
} // namespace proxyimages
