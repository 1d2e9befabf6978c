#include "HeadlessOptions.h"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>
#include <sstream>
#include <utility>

namespace proxyimages
{
namespace headless
{
namespace
{
bool Number(const std::string& s, double& v)
{
  if (s.empty() || std::isspace(static_cast<unsigned char>(s[0])))
  {
    return false;
  }
  char* end = nullptr;
  errno = 0;
  v = std::strtod(s.c_str(), &end);
  return end && *end == '\0' && errno != ERANGE && std::isfinite(v);
}

bool Integer(const std::string& s, int& v)
{
  if (s.empty() || std::isspace(static_cast<unsigned char>(s[0])))
  {
    return false;
  }
  char* end = nullptr;
  errno = 0;
  const long l = std::strtol(s.c_str(), &end, 10);
  if (!end || *end != '\0' || errno == ERANGE || l < INT_MIN || l > INT_MAX)
  {
    return false;
  }
  v = static_cast<int>(l);
  return true;
}

bool NumberList(const std::string& s, std::vector<double>& v)
{
  v.clear();
  std::string item;
  std::istringstream in(s);
  if (s.empty() || s.back() == ',')
  {
    return false;
  }
  while (std::getline(in, item, ','))
  {
    double x;
    if (!Number(item, x))
    {
      return false;
    }
    v.push_back(x);
  }
  return !v.empty();
}

bool Triple(const std::string& s, double out[3])
{
  std::vector<double> v;
  if (!NumberList(s, v) || v.size() != 3)
  {
    return false;
  }
  for (int i = 0; i < 3; ++i)
  {
    out[i] = v[i];
  }
  return true;
}

bool OnOff(const std::string& s, bool& v)
{
  if (s == "on" || s == "1" || s == "true")
  {
    v = true;
    return true;
  }
  if (s == "off" || s == "0" || s == "false")
  {
    v = false;
    return true;
  }
  return false;
}

bool InUnit(const std::vector<double>& v)
{
  for (double x : v)
  {
    if (x < 0.0 || x > 1.0)
    {
      return false;
    }
  }
  return true;
}

// The option table: options with a value (the handler checks and stores it) and flags.
using ValueHandler = std::function<bool(const std::string&)>;
struct OptionTable
{
  std::map<std::string, ValueHandler> Valued;
  std::map<std::string, std::function<void()>> Flags;
};

// Handlers of a number option that store a value within bounds.
ValueHandler Positive(double& target)
{
  return [&target](const std::string& v) {
    double x;
    if (!Number(v, x) || x <= 0.0)
    {
      return false;
    }
    target = x;
    return true;
  };
}

ValueHandler NonNegative(double& target)
{
  return [&target](const std::string& v) {
    double x;
    if (!Number(v, x) || x < 0.0)
    {
      return false;
    }
    target = x;
    return true;
  };
}

ValueHandler AnyNumber(double& target)
{
  return [&target](const std::string& v) { return Number(v, target); };
}

// A handler that stores the value of the word given, one of `words`.
template <typename T>
ValueHandler Choice(T& target, std::vector<std::pair<std::string, T>> words)
{
  return [&target, words](const std::string& v) {
    for (const auto& w : words)
    {
      if (v == w.first)
      {
        target = w.second;
        return true;
      }
    }
    return false;
  };
}

// A handler of a list of numbers in [0, 1] whose length `fits`; stores them as floats.
ValueHandler UnitList(std::vector<float>& target, std::function<bool(size_t)> fits)
{
  return [&target, fits](const std::string& v) {
    std::vector<double> c;
    if (!NumberList(v, c) || !fits(c.size()) || !InUnit(c))
    {
      return false;
    }
    target.assign(c.begin(), c.end());
    return true;
  };
}

// A handler that stores a non-empty text.
ValueHandler Text(std::string& target)
{
  return [&target](const std::string& v) {
    target = v;
    return !v.empty();
  };
}

// Output and view (--help's first group).
void AddViewOptions(OptionTable& t, Options& o)
{
  CameraRequest& c = o.Camera;
  t.Valued["--output"] = Text(o.Output);
  t.Valued["--size"] = [&o](const std::string& v) {
    const auto x = v.find_first_of("xX");
    return x != std::string::npos && Integer(v.substr(0, x), o.Width) &&
      Integer(v.substr(x + 1), o.Height) && o.Width >= 2 && o.Height >= 2 && o.Width <= 16384 &&
      o.Height <= 16384;
  };
  t.Valued["--azimuth"] = AnyNumber(c.Azimuth);
  t.Valued["--elevation"] = AnyNumber(c.Elevation);
  t.Valued["--zoom"] = Positive(c.Zoom);
  t.Valued["--position"] = [&c](const std::string& v) {
    return c.HasPosition = Triple(v, c.Position);
  };
  t.Valued["--focal-point"] = [&c](const std::string& v) {
    return c.HasFocalPoint = Triple(v, c.FocalPoint);
  };
  t.Valued["--view-up"] = [&c](const std::string& v) {
    return c.HasViewUp =
             Triple(v, c.ViewUp) && (c.ViewUp[0] != 0 || c.ViewUp[1] != 0 || c.ViewUp[2] != 0);
  };
  t.Valued["--view-angle"] = [&c](const std::string& v) {
    return c.HasViewAngle = Number(v, c.ViewAngle) && c.ViewAngle > 0 && c.ViewAngle < 180;
  };
  t.Valued["--parallel-scale"] = [&c](const std::string& v) {
    return c.HasParallelScale = Number(v, c.ParallelScale) && c.ParallelScale > 0;
  };
  t.Valued["--background"] = [&o](const std::string& v) {
    std::vector<double> c3;
    if (!NumberList(v, c3) || c3.size() != 3 || !InUnit(c3))
    {
      return false;
    }
    std::copy(c3.begin(), c3.end(), o.Background);
    return true;
  };
  t.Valued["--orbit"] = [&o](const std::string& v) {
    return Integer(v, o.Orbit) && o.Orbit >= 1;
  };
}

// Display: the Proxy Image representation's properties.
void AddDisplayOptions(OptionTable& t, Options& o)
{
  render::FrameSettings& s = o.Settings;
  const ValueHandler coloring = Choice(s.Colors,
    { { "layers", render::Coloring::Layers }, { "reference", render::Coloring::Reference } });
  t.Valued["--coloring"] = [&o, coloring](const std::string& v) {
    o.ColoringGiven = true;
    return coloring(v);
  };
  const size_t maxLayers = static_cast<size_t>(render::MaxLayers);
  t.Valued["--layer-colors"] = UnitList(
    o.LayerColors, [maxLayers](size_t n) { return n % 3 == 0 && n <= 3 * maxLayers; });
  t.Valued["--layer-opacities"] =
    UnitList(o.LayerOpacities, [maxLayers](size_t n) { return n <= maxLayers; });
  t.Valued["--lights"] = Choice(
    o.Lights, { { "lightkit", LightsMode::LightKit }, { "headlight", LightsMode::Headlight } });
  t.Valued["--ambient"] = NonNegative(s.Ambient);
  t.Valued["--diffuse"] = NonNegative(s.Diffuse);
  t.Valued["--specular"] = NonNegative(s.Specular);
  t.Valued["--specular-power"] = NonNegative(s.SpecularPower);
  t.Valued["--ao-method"] = Choice(s.AO,
    { { "anisotropic", render::AOMethod::Anisotropic },
      { "unsharp", render::AOMethod::UnsharpMask } });
  t.Valued["--ao-radius"] = Positive(s.AORadius);
  t.Valued["--ao-strength"] = NonNegative(s.AOStrength);
  t.Valued["--enhance-strength"] = NonNegative(s.EnhancementStrength);
  t.Valued["--enhance-contrast"] = Positive(s.EnhancementContrast);
  t.Valued["--enhance-radius"] = Positive(s.EnhancementRadius);
  t.Valued["--silhouette-threshold"] = Positive(s.SilhouetteThreshold);
  t.Valued["--mesh-merge-tolerance"] = NonNegative(s.MeshMergeTolerance);
  t.Valued["--mesh-merge-levels"] = [&s](const std::string& v) {
    return Integer(v, s.MeshMergeLevels) && s.MeshMergeLevels >= 1 && s.MeshMergeLevels <= 12;
  };
  t.Valued["--volume-synthesis"] = [&s](const std::string& v) {
    return OnOff(v, s.VolumeSynthesis);
  };
  t.Valued["--volume-steps"] = [&s](const std::string& v) {
    return Integer(v, s.VolumeSteps) && s.VolumeSteps >= 1;
  };
  // Camera sets and depth segments (the representation's SegmentSteps, MaxMergedViews and
  // ShowConfidence, with the XML's ranges).
  t.Valued["--segment-steps"] = [&s](const std::string& v) {
    return Integer(v, s.SegmentSteps) && s.SegmentSteps >= 8 && s.SegmentSteps <= 4096;
  };
  t.Valued["--segment-reduction"] = [&s](const std::string& v) {
    return Integer(v, s.SegmentReduction) && s.SegmentReduction >= 1 && s.SegmentReduction <= 8;
  };
  t.Valued["--max-merged-views"] = [&s](const std::string& v) {
    return Integer(v, s.MaxMergedViews) && s.MaxMergedViews >= 1 && s.MaxMergedViews <= 4;
  };
  t.Flags["--show-confidence"] = [&s] { s.ShowConfidence = true; };
  t.Flags["--lighting"] = [&s] {
    s.Relighting = true;
    s.RelightReference = true;
  };
  t.Flags["--ao"] = [&s] { s.AmbientOcclusion = true; };
  t.Flags["--enhance"] = [&s] { s.Enhancement = true; };
}

// Colour prediction under a new opacity map.
void AddPredictionOptions(OptionTable& t, Options& o)
{
  t.Valued["--prediction"] = [&o](const std::string& v) {
    return OnOff(v, o.Settings.ColorPrediction);
  };
  t.Valued["--opacity-map"] = Text(o.OpacityMap);
  t.Valued["--preset-name"] = Text(o.PresetName);
  t.Valued["--opacity-points"] = [&o](const std::string& v) {
    std::vector<double> p;
    if (!NumberList(v, p) || p.size() % 2 != 0)
    {
      return false;
    }
    o.OpacityPoints.clear();
    for (size_t i = 0; i < p.size(); i += 2)
    {
      if (p[i + 1] < 0.0 || p[i + 1] > 1.0)
      {
        return false;
      }
      o.OpacityPoints.insert(o.OpacityPoints.end(), { p[i], p[i + 1], 0.5, 0.0 });
    }
    return o.HasOpacityPoints = true;
  };
  t.Flags["--rescale-map"] = [&o] { o.RescaleMap = true; };
}

// Benchmark, diagnostics, the EGL display, and the requests that render nothing.
void AddDiagnosticOptions(OptionTable& t, Options& o)
{
  t.Valued["--egl-platform"] = Choice(o.EglPlatform,
    { { "auto", EglContext::Kind::Any }, { "device", EglContext::Kind::Device },
      { "surfaceless", EglContext::Kind::Surfaceless },
      { "default", EglContext::Kind::Default } });
  t.Valued["--bench-frames"] = [&o](const std::string& v) {
    return Integer(v, o.BenchFrames) && o.BenchFrames >= 1;
  };
  t.Valued["--bench-step"] = AnyNumber(o.BenchStep);
  t.Valued["--device"] = [&o](const std::string& v) {
    if (v == "list")
    {
      return o.ListDevices = true;
    }
    return Integer(v, o.Device) && o.Device >= 0;
  };
  t.Flags["--help"] = [&o] { o.Help = true; };
  t.Flags["--version"] = [&o] { o.Version = true; };
  t.Flags["--bench"] = [&o] { o.Bench = true; };
  t.Flags["--check-targets"] = [&o] { o.CheckTargets = true; };
  t.Flags["--print-view"] = [&o] { o.PrintView = true; };
  t.Flags["--quiet"] = [&o] { o.Quiet = true; };
}

OptionTable MakeOptionTable(Options& o)
{
  OptionTable t;
  AddViewOptions(t, o);
  AddDisplayOptions(t, o);
  AddPredictionOptions(t, o);
  AddDiagnosticOptions(t, o);
  return t;
}

// Runs the handler of the option argv[i] (its value: after '=' or the next argument, then
// i moves past it).
bool ApplyOption(
  const OptionTable& t, int argc, char** argv, int& i, std::string& error)
{
  std::string arg = argv[i];
  if (arg == "-h")
    arg = "--help";
  else if (arg == "-o")
    arg = "--output";
  std::string value;
  bool hasValue = false;
  const auto eq = arg.find('=');
  if (arg.compare(0, 2, "--") == 0 && eq != std::string::npos)
  {
    value = arg.substr(eq + 1);
    arg = arg.substr(0, eq);
    hasValue = true;
  }
  const auto f = t.Flags.find(arg);
  if (f != t.Flags.end())
  {
    if (hasValue)
    {
      error = "option " + arg + " takes no value";
      return false;
    }
    f->second();
    return true;
  }
  const auto h = t.Valued.find(arg);
  if (h == t.Valued.end())
  {
    error = "unknown option '" + std::string(argv[i]) + "' (see --help)";
    return false;
  }
  if (!hasValue)
  {
    if (i + 1 >= argc)
    {
      error = "option " + arg + " needs a value (see --help)";
      return false;
    }
    value = argv[++i];
  }
  if (!h->second(value))
  {
    error = "malformed value '" + value + "' for " + arg + " (see --help)";
    return false;
  }
  return true;
}

// The checks across options once all are read: one bundle, an output, no conflicts.
bool CheckOptions(const std::vector<std::string>& positional, Options& o, std::string& error)
{
  if (o.Help || o.Version || o.ListDevices)
  {
    return true;
  }
  if (positional.size() != 1)
  {
    error = positional.empty() ? "no bundle given (usage: proxyimages-render BUNDLE -o OUT.png; see --help)"
                               : "more than one bundle given: '" + positional[1] + "' (see --help)";
    return false;
  }
  o.Bundle = positional[0];
  if (o.Output.empty())
  {
    error = "no output given (-o OUT.png or OUT.exr)";
    return false;
  }
  if (!o.OpacityMap.empty() && o.HasOpacityPoints)
  {
    error = "give either --opacity-map or --opacity-points, not both";
    return false;
  }
  if (!o.PresetName.empty() && o.OpacityMap.empty())
  {
    error = "--preset-name needs --opacity-map";
    return false;
  }
  if (o.Bench && o.Orbit > 0)
  {
    error = "--bench and --orbit cannot be combined";
    return false;
  }
  return true;
}
} // namespace

std::string HelpText()
{
  return R"(Usage: proxyimages-render BUNDLE.pxi.exr -o OUT.png [options]

Renders a proxy image bundle with the ProxyImages pass library in an EGL context (no X server,
no ParaView process). OUT ends in .png (8-bit RGB) or .exr (float RGBA).

Output and view:
  -o, --output FILE          the image to write (with --orbit: FILE_000.png ... FILE_<N-1>.png)
  --size WxH                 image size (default: the bundle's own)
  --azimuth DEG              turn about the view up through the focal point (default 0)
  --elevation DEG            turn about the view's right axis (default 0)
  --zoom F                   zoom factor (> 0; view angle or parallel scale divided by F)
  --position x,y,z           camera position (default: the generating camera's)
  --focal-point x,y,z        camera focal point (default: the generating camera's)
  --view-up x,y,z            camera view up (default: the generating camera's)
  --view-angle DEG           vertical view angle (perspective; default: the generating one)
  --parallel-scale S         half the view height in world units (orthographic proxies)
  --background r,g,b         background colour in [0,1] (default 0,0,0)
  --orbit N                  N frames of a full turn (azimuth steps of 360/N degrees)

Display (as the Proxy Image representation's properties):
  --coloring layers|reference   colour by the depth layers or the stored Reference (default
                             layers; reference when the bundle has no depth layer or a map is
                             given for prediction)
  --layer-colors r,g,b[,r,g,b...]   colours of the first layers (default: the generating colour
                             map at each isovalue)
  --layer-opacities a[,a...] opacities of the first layers (default 1 for one layer, else 0.5)
  --lighting                 relighting (Blinn-Phong with the view's lights)
  --lights lightkit|headlight   ParaView's light kit (default) or one headlight
  --ambient A --diffuse D --specular S --specular-power P   lighting coefficients
                             (defaults 0, 1, 0, 100)
  --ao                       proxy ambient occlusion
  --ao-method anisotropic|unsharp   AO method (default anisotropic)
  --ao-radius R --ao-strength S     AO radius in pixels and strength (defaults 4, 0.8)
  --enhance                  depth-aware enhancement
  --enhance-strength L --enhance-contrast G --enhance-radius R   (defaults 0.5, 1, 4)
  --silhouette-threshold T   depth slope that breaks the synthesized surface (default 8)
  --mesh-merge-tolerance T   an approximation, off (0, default): synthesis merges smooth cells
                             of the layer meshes whose points lie within T pixel footprints of
                             the cell's two triangles (fewer triangles, pixels not identical)
  --mesh-merge-levels N      largest merged cell: 2^N x 2^N pixels (1..12, default 1)
  --volume-synthesis on|off  volumetric synthesis of the Reference colouring (default on)
  --volume-steps N           its thickness divisor (default 96)

Camera sets and depth segments (a bundle of a set draws from the views nearest the camera):
  --segment-steps N          segment synthesis: steps of the view ray's march over the volume
                             bounds' diagonal (8..4096, default 64)
  --segment-reduction F      march one ray per F x F pixels, upsampled (1..8, default 1)
  --max-merged-views N       at most N nearest views of a set are merged (1..4, default 4)
  --show-confidence          draw the confidence map over the view (depth segments only)

Colour prediction (needs a bundle with a colour model; implies --coloring reference):
  --opacity-map MAP.json     a ParaView transfer-function preset file (its first preset with
                             opacity "Points", or the one named by --preset-name)
  --preset-name NAME         which preset of MAP.json
  --opacity-points x,a,x,a,...   the new opacity map as (scalar, opacity) pairs
  --rescale-map              stretch the map's scalar range onto the generating table range
  --prediction on|off        off shows the stored Reference even with a new map (default on)

Benchmark and diagnostics:
  --bench                    time the passes (median of --bench-frames frames, the camera
                             turning by --bench-step degrees a frame) and print a table
  --bench-frames N           frames timed (default 20)
  --bench-step DEG           azimuth step between bench frames (default 0.5)
  --check-targets            count non-finite values in the float render targets
  --print-view               print each frame's camera, clipping range and lights on stdout
                             (and for a set, the views chosen, nearest first)
  --device N|list            use EGL device N only, or list the EGL devices and exit
  --egl-platform auto|device|surfaceless|default   try only that kind of EGL display
                             (default auto: devices, then surfaceless Mesa, then the default)
  --quiet                    no progress or information on stderr
  -h, --help                 this text
  --version                  the program, ParaView and (with a context) OpenGL versions
)";
}

bool ParseOptions(int argc, char** argv, Options& o, std::string& error)
{
  const OptionTable table = MakeOptionTable(o);
  std::vector<std::string> positional;
  bool onlyPositional = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (onlyPositional || arg.size() < 2 || arg[0] != '-')
    {
      positional.push_back(arg);
      continue;
    }
    if (arg == "--")
    {
      onlyPositional = true;
      continue;
    }
    if (!ApplyOption(table, argc, argv, i, error))
    {
      return false;
    }
  }
  return CheckOptions(positional, o, error);
}
} // namespace headless
} // namespace proxyimages
