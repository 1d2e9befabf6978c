/**
 * proxyimages-render: draws a proxy image bundle (*.pxi.exr) with the ProxyImages pass library
 * in an EGL context of its own (no X server, no ParaView process) and writes PNG or EXR
 * images: one view, an orbit, or a benchmark. Documentation/user-guide-headless.md.
 */
#include "ConsoleMessages.h"
#include "EglContext.h"
#include "HeadlessOptions.h"
#include "HeadlessView.h"
#include "OpacityMap.h"
#include "RenderSession.h"

#include "ProxySetImport.h"

#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkProxyImageBundleReader.h"

#include <algorithm>
#include <iostream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

#ifndef PROXYIMAGES_VERSION
#define PROXYIMAGES_VERSION "unknown"
#endif
#ifndef PROXYIMAGES_PARAVIEW_VERSION
#define PROXYIMAGES_PARAVIEW_VERSION "unknown"
#endif

using namespace proxyimages;
using headless::ExitUsage;
using headless::Fail;
using headless::Prog;

namespace
{
// Keeps the last vtkErrorMacro message of the objects it watches (and stops VTK printing it).
class ErrorCatcher : public vtkCommand
{
public:
  static ErrorCatcher* New() { return new ErrorCatcher; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    std::string text = data ? static_cast<const char*>(data) : "";
    // "ERROR: In file, line N\nvtkClass (0x...): message\n\n": keep the message.
    const auto nl = text.find('\n');
    if (nl != std::string::npos)
    {
      text = text.substr(nl + 1);
    }
    const auto colon = text.find("): ");
    if (colon != std::string::npos)
    {
      text = text.substr(colon + 3);
    }
    while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
    {
      text.pop_back();
    }
    for (char& c : text)
    {
      if (c == '\n')
      {
        c = ' ';
      }
    }
    if (event == vtkCommand::ErrorEvent && this->Error.empty())
    {
      this->Error = text; // the first is the reader's own; the executive's follows
    }
  }
  std::string Error;
};

bool Readable(const std::string& path, std::string& why)
{
  struct stat st;
  if (stat(path.c_str(), &st) != 0)
  {
    why = "no such file: " + path;
    return false;
  }
  if (S_ISDIR(st.st_mode))
  {
    why = path + " is a directory, not a bundle";
    return false;
  }
  if (access(path.c_str(), R_OK) != 0)
  {
    why = "cannot read " + path + " (permission denied)";
    return false;
  }
  return true;
}

std::string Lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

bool EndsWith(const std::string& s, const std::string& tail)
{
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

bool WritableDirectory(const std::string& out, std::string& why)
{
  const auto slash = out.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : (slash == 0 ? "/" : out.substr(0, slash));
  struct stat st;
  if (stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
  {
    why = "cannot write " + out + ": no directory " + dir;
    return false;
  }
  if (access(dir.c_str(), W_OK) != 0)
  {
    why = "cannot write " + out + ": directory " + dir + " is not writable";
    return false;
  }
  return true;
}

// --help, --device list and --version: true with `code` when the options ask for one of them.
bool AnswerRequest(const headless::Options& opt, int& code)
{
  std::string error;
  code = 0;
  if (opt.Help)
  {
    std::cout << headless::HelpText();
    return true;
  }
  if (opt.ListDevices)
  {
    std::vector<std::string> lines;
    if (!headless::EglContext::ListDevices(lines, error))
    {
      code = Fail(error);
      return true;
    }
    for (const auto& l : lines)
    {
      std::cout << l << "\n";
    }
    return true;
  }
  if (!opt.Version)
  {
    return false;
  }
  std::cout << Prog << " " << PROXYIMAGES_VERSION << " (ProxyImages, ParaView "
            << PROXYIMAGES_PARAVIEW_VERSION << ")\n";
  headless::EglContext ctx;
  if (ctx.Create(opt.Device, opt.EglPlatform, error))
  {
    std::cout << "OpenGL " << ctx.Version() << ", " << ctx.Renderer() << " (" << ctx.Platform()
              << ")\n";
  }
  else
  {
    std::cout << "OpenGL: unavailable (" << error << ")\n";
  }
  return true;
}

// The output's kind (from its extension) and its directory. 0, or the exit code.
int CheckOutput(const std::string& output, bool& isFloat)
{
  const std::string ext = Lower(output);
  isFloat = EndsWith(ext, ".exr");
  if (!isFloat && !EndsWith(ext, ".png"))
  {
    return Fail("the output must end in .png or .exr: " + output, ExitUsage);
  }
  std::string error;
  if (!WritableDirectory(output, error))
  {
    return Fail(error);
  }
  return 0;
}

// Reads the bundle and imports its proxies (a warning for what the import left out). 0, or
// the exit code.
int ReadBundle(const std::string& bundle, render::ProxyViewSet& views, std::string& warning)
{
  std::string error;
  if (!Readable(bundle, error))
  {
    return Fail(error);
  }
  vtkNew<vtkProxyImageBundleReader> reader;
  vtkNew<ErrorCatcher> catcher;
  reader->AddObserver(vtkCommand::ErrorEvent, catcher);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, catcher);
  reader->SetFileName(bundle.c_str());
  reader->Update();
  // A proxy image data set, or (a bundle of a camera set) a multiblock of them.
  vtkDataObject* output = reader->GetOutputDataObject(0);
  vtkImageData* image = vtkImageData::SafeDownCast(output);
  if (!catcher->Error.empty() || !output || (image && image->GetNumberOfPoints() == 0))
  {
    return Fail("cannot read the bundle " + bundle + ": " +
      (catcher->Error.empty() ? std::string("the reader gave no proxies") : catcher->Error));
  }
  if (!render::ImportProxyViewSet(output, 0.0, views, error, warning))
  {
    return Fail(bundle + ": " + error);
  }
  return 0;
}

// Colour prediction under the new opacity map (--opacity-map or --opacity-points): the
// Reference colouring and the map sampled as the mapper would. 0, or the exit code.
int SetUpPrediction(headless::Options& opt, const render::ProxySet& set, const std::string& warning)
{
  render::FrameSettings& s = opt.Settings;
  if (opt.ColoringGiven && s.Colors != render::Coloring::Reference)
  {
    return Fail("colour prediction under a new opacity map needs --coloring reference", ExitUsage);
  }
  if (!set.HasModel)
  {
    return Fail(opt.Bundle + " has no usable colour model, which prediction under a new "
                             "opacity map needs (fit one with the Color Model filter)" +
      (warning.empty() ? std::string() : ": " + warning));
  }
  s.Colors = render::Coloring::Reference;
  if (!opt.OpacityMap.empty())
  {
    std::string presetName, error;
    if (!headless::ReadPresetOpacity(
          opt.OpacityMap, opt.PresetName, opt.OpacityPoints, presetName, error))
    {
      return Fail(error);
    }
    headless::Info(opt.Quiet, "opacity map: preset '" + presetName + "' of " + opt.OpacityMap);
  }
  s.OpacityTable = headless::SampleOpacity(opt.OpacityPoints, set.OpacityRange[0],
    set.OpacityRange[1], static_cast<int>(set.GenerationOpacity.size()), opt.RescaleMap);
  s.OpacityTableKey = headless::TableKey(s.OpacityTable);
  return 0;
}

// The layers' colours and opacities: those given, the rest as the representation's defaults.
void SetLayerAppearance(const headless::Options& opt, const render::ProxySet& set,
  render::FrameSettings& s)
{
  for (int l = 0; l < render::MaxLayers; ++l)
  {
    render::DefaultLayerAppearance(set, l, s.LayerColors[l], s.LayerOpacities[l]);
    if (3 * static_cast<size_t>(l) + 2 < opt.LayerColors.size())
    {
      for (int c = 0; c < 3; ++c)
      {
        s.LayerColors[l][c] = opt.LayerColors[3 * l + c];
      }
    }
    if (static_cast<size_t>(l) < opt.LayerOpacities.size())
    {
      s.LayerOpacities[l] = opt.LayerOpacities[l];
    }
  }
}

// The display settings for this bundle: the colouring (checked against what the bundle
// holds), the prediction's map, the layers' appearance. 0, or the exit code.
int SetUpDisplay(headless::Options& opt, const render::ProxySet& set, const std::string& warning)
{
  render::FrameSettings& s = opt.Settings;
  s.CheckTargets = opt.CheckTargets;
  const bool predict = !opt.OpacityMap.empty() || opt.HasOpacityPoints;
  if (predict)
  {
    if (const int code = SetUpPrediction(opt, set, warning))
    {
      return code;
    }
  }
  else if (!warning.empty())
  {
    headless::Warn(opt.Quiet, warning);
  }
  if (!opt.ColoringGiven && set.NumLayers == 0)
  {
    s.Colors = render::Coloring::Reference; // nothing to colour by layers
  }
  if (s.Colors == render::Coloring::Reference && !set.HasReference)
  {
    return Fail(opt.Bundle + " has no Reference array (use --coloring layers)");
  }
  if (s.Colors == render::Coloring::Layers && set.NumLayers == 0)
  {
    return Fail(opt.Bundle + " has no depth layers (use --coloring reference)");
  }
  SetLayerAppearance(opt, set, s);
  return 0;
}

// The context, the target and the frames. 0, or the exit code.
int Render(headless::Options& opt, const render::ProxyViewSet& views, bool isFloat)
{
  const render::ProxySet& set = views.Views.front();
  const int width = opt.Width > 0 ? opt.Width : set.Width;
  const int height = opt.Height > 0 ? opt.Height : set.Height;
  std::string error;
  headless::EglContext context;
  if (!context.Create(opt.Device, opt.EglPlatform, error))
  {
    return Fail(error);
  }
  headless::Info(opt.Quiet,
    "OpenGL " + context.Version() + ", " + context.Renderer() + " (" + context.Platform() + ")");
  int status = 0;
  {
    headless::RenderSession session(opt, set, width, height, isFloat, &views);
    if (!session.Create(error))
    {
      return Fail(error);
    }
    status = session.Run(context.Renderer());
    session.ReleaseGraphics();
  }
  context.Destroy();
  return status;
}
} // namespace

int main(int argc, char** argv)
{
  headless::Options opt;
  std::string error;
  if (!headless::ParseOptions(argc, argv, opt, error))
  {
    return Fail(error, ExitUsage);
  }
  int code = 0;
  if (AnswerRequest(opt, code))
  {
    return code;
  }
  bool isFloat = false;
  if ((code = CheckOutput(opt.Output, isFloat)) != 0)
  {
    return code;
  }
  render::ProxyViewSet views;
  std::string warning;
  if ((code = ReadBundle(opt.Bundle, views, warning)) != 0 ||
    (code = SetUpDisplay(opt, views.Views.front(), warning)) != 0)
  {
    return code;
  }
  return Render(opt, views, isFloat);
}
