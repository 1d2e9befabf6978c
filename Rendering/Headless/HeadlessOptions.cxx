#include "HeadlessOptions.h"

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>
#include <sstream>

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
  --volume-synthesis on|off  volumetric synthesis of the Reference colouring (default on)
  --volume-steps N           its thickness divisor (default 96)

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
  using Handler = std::function<bool(const std::string&)>;
  render::FrameSettings& s = o.Settings;
  auto positive = [](double& target) {
    return [&target](const std::string& v) {
      double x;
      if (!Number(v, x) || x <= 0.0)
      {
        return false;
      }
      target = x;
      return true;
    };
  };
  auto nonNegative = [](double& target) {
    return [&target](const std::string& v) {
      double x;
      if (!Number(v, x) || x < 0.0)
      {
        return false;
      }
      target = x;
      return true;
    };
  };
  auto any = [](double& target) {
    return [&target](const std::string& v) { return Number(v, target); };
  };
  const std::map<std::string, Handler> valued = {
    { "--output", [&](const std::string& v) { o.Output = v; return !v.empty(); } },
    { "--size",
      [&](const std::string& v) {
        const auto x = v.find_first_of("xX");
        return x != std::string::npos && Integer(v.substr(0, x), o.Width) &&
          Integer(v.substr(x + 1), o.Height) && o.Width >= 2 && o.Height >= 2 &&
          o.Width <= 16384 && o.Height <= 16384;
      } },
    { "--azimuth", any(o.Camera.Azimuth) },
    { "--elevation", any(o.Camera.Elevation) },
    { "--zoom", positive(o.Camera.Zoom) },
    { "--position",
      [&](const std::string& v) { return o.Camera.HasPosition = Triple(v, o.Camera.Position); } },
    { "--focal-point",
      [&](const std::string& v) {
        return o.Camera.HasFocalPoint = Triple(v, o.Camera.FocalPoint);
      } },
    { "--view-up",
      [&](const std::string& v) {
        return o.Camera.HasViewUp = Triple(v, o.Camera.ViewUp) &&
          (o.Camera.ViewUp[0] != 0 || o.Camera.ViewUp[1] != 0 || o.Camera.ViewUp[2] != 0);
      } },
    { "--view-angle",
      [&](const std::string& v) {
        return o.Camera.HasViewAngle = Number(v, o.Camera.ViewAngle) && o.Camera.ViewAngle > 0 &&
          o.Camera.ViewAngle < 180;
      } },
    { "--parallel-scale",
      [&](const std::string& v) {
        return o.Camera.HasParallelScale =
                 Number(v, o.Camera.ParallelScale) && o.Camera.ParallelScale > 0;
      } },
    { "--background",
      [&](const std::string& v) {
        std::vector<double> c;
        if (!NumberList(v, c) || c.size() != 3 || !InUnit(c))
        {
          return false;
        }
        std::copy(c.begin(), c.end(), o.Background);
        return true;
      } },
    { "--orbit", [&](const std::string& v) { return Integer(v, o.Orbit) && o.Orbit >= 1; } },
    { "--coloring",
      [&](const std::string& v) {
        o.ColoringGiven = true;
        if (v == "layers")
          s.Colors = render::Coloring::Layers;
        else if (v == "reference")
          s.Colors = render::Coloring::Reference;
        else
          return false;
        return true;
      } },
    { "--layer-colors",
      [&](const std::string& v) {
        std::vector<double> c;
        if (!NumberList(v, c) || c.size() % 3 != 0 ||
          c.size() > 3 * static_cast<size_t>(render::MaxLayers) || !InUnit(c))
        {
          return false;
        }
        o.LayerColors.assign(c.begin(), c.end());
        return true;
      } },
    { "--layer-opacities",
      [&](const std::string& v) {
        std::vector<double> c;
        if (!NumberList(v, c) || c.size() > static_cast<size_t>(render::MaxLayers) || !InUnit(c))
        {
          return false;
        }
        o.LayerOpacities.assign(c.begin(), c.end());
        return true;
      } },
    { "--lights",
      [&](const std::string& v) {
        if (v == "lightkit")
          o.Lights = LightsMode::LightKit;
        else if (v == "headlight")
          o.Lights = LightsMode::Headlight;
        else
          return false;
        return true;
      } },
    { "--ambient", nonNegative(s.Ambient) },
    { "--diffuse", nonNegative(s.Diffuse) },
    { "--specular", nonNegative(s.Specular) },
    { "--specular-power", nonNegative(s.SpecularPower) },
    { "--ao-method",
      [&](const std::string& v) {
        if (v == "anisotropic")
          s.AO = render::AOMethod::Anisotropic;
        else if (v == "unsharp")
          s.AO = render::AOMethod::UnsharpMask;
        else
          return false;
        return true;
      } },
    { "--ao-radius", positive(s.AORadius) },
    { "--ao-strength", nonNegative(s.AOStrength) },
    { "--enhance-strength", nonNegative(s.EnhancementStrength) },
    { "--enhance-contrast", positive(s.EnhancementContrast) },
    { "--enhance-radius", positive(s.EnhancementRadius) },
    { "--silhouette-threshold", positive(s.SilhouetteThreshold) },
    { "--volume-synthesis", [&](const std::string& v) { return OnOff(v, s.VolumeSynthesis); } },
    { "--volume-steps",
      [&](const std::string& v) { return Integer(v, s.VolumeSteps) && s.VolumeSteps >= 1; } },
    { "--prediction", [&](const std::string& v) { return OnOff(v, s.ColorPrediction); } },
    { "--opacity-map", [&](const std::string& v) { o.OpacityMap = v; return !v.empty(); } },
    { "--preset-name", [&](const std::string& v) { o.PresetName = v; return !v.empty(); } },
    { "--opacity-points",
      [&](const std::string& v) {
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
      } },
    { "--egl-platform",
      [&](const std::string& v) {
        if (v == "auto")
          o.EglPlatform = EglContext::Kind::Any;
        else if (v == "device")
          o.EglPlatform = EglContext::Kind::Device;
        else if (v == "surfaceless")
          o.EglPlatform = EglContext::Kind::Surfaceless;
        else if (v == "default")
          o.EglPlatform = EglContext::Kind::Default;
        else
          return false;
        return true;
      } },
    { "--bench-frames",
      [&](const std::string& v) { return Integer(v, o.BenchFrames) && o.BenchFrames >= 1; } },
    { "--bench-step", any(o.BenchStep) },
    { "--device",
      [&](const std::string& v) {
        if (v == "list")
        {
          return o.ListDevices = true;
        }
        return Integer(v, o.Device) && o.Device >= 0;
      } },
  };
  const std::map<std::string, std::function<void()>> flags = {
    { "--help", [&] { o.Help = true; } },
    { "--version", [&] { o.Version = true; } },
    { "--lighting", [&] { s.Relighting = true; s.RelightReference = true; } },
    { "--ao", [&] { s.AmbientOcclusion = true; } },
    { "--enhance", [&] { s.Enhancement = true; } },
    { "--bench", [&] { o.Bench = true; } },
    { "--rescale-map", [&] { o.RescaleMap = true; } },
    { "--check-targets", [&] { o.CheckTargets = true; } },
    { "--print-view", [&] { o.PrintView = true; } },
    { "--quiet", [&] { o.Quiet = true; } },
  };

  std::vector<std::string> positional;
  bool onlyPositional = false;
  for (int i = 1; i < argc; ++i)
  {
    std::string arg = argv[i];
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
    const auto f = flags.find(arg);
    if (f != flags.end())
    {
      if (hasValue)
      {
        error = "option " + arg + " takes no value";
        return false;
      }
      f->second();
      continue;
    }
    const auto h = valued.find(arg);
    if (h == valued.end())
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
  }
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
} // namespace headless
} // namespace proxyimages
