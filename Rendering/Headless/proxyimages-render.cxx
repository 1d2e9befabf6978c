/**
 * proxyimages-render: draws a proxy image bundle (*.pxi.exr) with the ProxyImages pass library
 * in an EGL context of its own (no X server, no ParaView process) and writes PNG or EXR
 * images: one view, an orbit, or a benchmark. Documentation/user-guide-headless.md.
 */
#include "EglContext.h"
#include "HeadlessOptions.h"
#include "HeadlessView.h"
#include "OpacityMap.h"

#include "ProxyRenderer.h"
#include "ProxySetImport.h"

#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkProxyImageBundleReader.h"

#include <OpenImageIO/imageio.h>
#include <epoxy/gl.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <sstream>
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

namespace
{
const char* const Prog = "proxyimages-render";

// Exit codes: 1 a run-time failure (bundle, EGL, rendering, writing), 2 a bad command line.
constexpr int ExitFailure = 1;
constexpr int ExitUsage = 2;

int Fail(const std::string& message, int code = ExitFailure)
{
  std::cerr << Prog << ": error: " << message << std::endl;
  return code;
}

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

// OUT.png -> OUT_007.png (digits: at least 3, enough for n - 1).
std::string FrameName(const std::string& out, int k, int n)
{
  int digits = 3;
  for (int m = n - 1; m >= 1000; m /= 10)
  {
    ++digits;
  }
  const auto slash = out.find_last_of('/');
  auto dot = out.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    dot = out.size();
  }
  std::ostringstream name;
  name << out.substr(0, dot) << "_" << std::setw(digits) << std::setfill('0') << k
       << out.substr(dot);
  return name.str();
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

// The CLI's own framebuffer: RGBA8 (PNG) or RGBA32F (EXR) colour and a depth buffer.
class Target
{
public:
  ~Target()
  {
    if (this->Fbo)
    {
      glDeleteFramebuffers(1, &this->Fbo);
      glDeleteRenderbuffers(2, this->Buffers);
    }
  }
  bool Create(int w, int h, bool isFloat, std::string& error)
  {
    this->W = w;
    this->H = h;
    this->Float = isFloat;
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
    if (w > maxSize || h > maxSize)
    {
      error = "the image size " + std::to_string(w) + "x" + std::to_string(h) +
        " exceeds this OpenGL's limit of " + std::to_string(maxSize);
      return false;
    }
    glGenFramebuffers(1, &this->Fbo);
    glGenRenderbuffers(2, this->Buffers);
    glBindRenderbuffer(GL_RENDERBUFFER, this->Buffers[0]);
    glRenderbufferStorage(GL_RENDERBUFFER, isFloat ? GL_RGBA32F : GL_RGBA8, w, h);
    glBindRenderbuffer(GL_RENDERBUFFER, this->Buffers[1]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, this->Fbo);
    glFramebufferRenderbuffer(
      GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, this->Buffers[0]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, this->Buffers[1]);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
    {
      char b[64];
      std::snprintf(b, sizeof b, "0x%x", status);
      error = std::string("the output framebuffer is incomplete (status ") + b + ")";
      return false;
    }
    return true;
  }
  void Clear(const double bg[3])
  {
    glBindFramebuffer(GL_FRAMEBUFFER, this->Fbo);
    glViewport(0, 0, this->W, this->H);
    glDisable(GL_SCISSOR_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glClearColor(float(bg[0]), float(bg[1]), float(bg[2]), 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }
  /// Reads the colour back, top row first (OpenGL's rows are bottom first).
  void Read(std::vector<unsigned char>& rgb, std::vector<float>& rgba)
  {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, this->Fbo);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    const size_t n = static_cast<size_t>(this->W) * this->H;
    if (this->Float)
    {
      std::vector<float> raw(4 * n);
      glReadPixels(0, 0, this->W, this->H, GL_RGBA, GL_FLOAT, raw.data());
      rgba.resize(4 * n);
      for (int j = 0; j < this->H; ++j)
      {
        std::copy_n(raw.data() + 4 * size_t(this->H - 1 - j) * this->W, 4 * size_t(this->W),
          rgba.data() + 4 * size_t(j) * this->W);
      }
    }
    else
    {
      std::vector<unsigned char> raw(3 * n);
      glReadPixels(0, 0, this->W, this->H, GL_RGB, GL_UNSIGNED_BYTE, raw.data());
      rgb.resize(3 * n);
      for (int j = 0; j < this->H; ++j)
      {
        std::copy_n(raw.data() + 3 * size_t(this->H - 1 - j) * this->W, 3 * size_t(this->W),
          rgb.data() + 3 * size_t(j) * this->W);
      }
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  }
  GLuint Framebuffer() const { return this->Fbo; }

private:
  GLuint Fbo = 0;
  GLuint Buffers[2] = { 0, 0 };
  int W = 0, H = 0;
  bool Float = false;
};

bool WriteImage(const std::string& path, int w, int h, bool isFloat,
  const std::vector<unsigned char>& rgb, const std::vector<float>& rgba, std::string& error)
{
  auto out = OIIO::ImageOutput::create(path);
  if (!out)
  {
    error = "cannot write " + path + ": " + OIIO::geterror();
    return false;
  }
  OIIO::ImageSpec spec(w, h, isFloat ? 4 : 3, isFloat ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
  if (isFloat)
  {
    spec.attribute("compression", "zip");
  }
  spec.attribute("Software", std::string(Prog) + " " + PROXYIMAGES_VERSION);
  bool ok = out->open(path, spec);
  ok = ok &&
    (isFloat ? out->write_image(OIIO::TypeDesc::FLOAT, rgba.data())
             : out->write_image(OIIO::TypeDesc::UINT8, rgb.data()));
  ok = out->close() && ok;
  if (!ok)
  {
    std::string why = out->geterror();
    while (!why.empty() && why.back() == '\n')
    {
      why.pop_back();
    }
    error = "cannot write " + path + (why.empty() ? std::string() : ": " + why);
    std::remove(path.c_str());
    return false;
  }
  return true;
}

double Median(std::vector<double> v)
{
  if (v.empty())
  {
    return 0.0;
  }
  std::sort(v.begin(), v.end());
  const size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

// One line a frame: what the pass library is given (tests compare it with ParaView's view).
void PrintView(const render::FrameView& view)
{
  const CameraSpec& c = view.Camera;
  std::ostringstream o;
  o << std::setprecision(10);
  auto v3 = [&o](const glm::dvec3& v) { o << v.x << "," << v.y << "," << v.z; };
  o << "view: projection "
    << (c.Model == CameraModelType::Orthographic ? "parallel" : "perspective") << " position ";
  v3(c.Position);
  o << " focal-point ";
  v3(c.FocalPoint);
  o << " view-up ";
  v3(c.ViewUp);
  o << " view-angle " << c.ViewAngle << " parallel-scale " << c.ParallelScale << " size "
    << c.Width << "x" << c.Height << " clipping " << view.Near << "," << view.Far << " lights "
    << view.Lights.size();
  for (const auto& l : view.Lights)
  {
    o << " ";
    v3(l.Direction);
    o << "@" << l.Intensity;
  }
  std::cout << o.str() << std::endl;
}

std::string PassList(int bits)
{
  std::string s;
  for (int p = 0; p < render::NumberOfPasses; ++p)
  {
    if (bits & (1 << p))
    {
      s += (s.empty() ? "" : ", ") + std::string(render::ProxyRenderer::PassName(p));
    }
  }
  return s.empty() ? "none" : s;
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
  if (opt.Help)
  {
    std::cout << headless::HelpText();
    return 0;
  }
  if (opt.ListDevices)
  {
    std::vector<std::string> lines;
    if (!headless::EglContext::ListDevices(lines, error))
    {
      return Fail(error);
    }
    for (const auto& l : lines)
    {
      std::cout << l << "\n";
    }
    return 0;
  }
  if (opt.Version)
  {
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
    return 0;
  }
  auto info = [&](const std::string& s) {
    if (!opt.Quiet)
    {
      std::cerr << "[" << Prog << "] " << s << std::endl;
    }
  };

  // ---- the output ----
  const std::string ext = Lower(opt.Output);
  const bool isFloat = EndsWith(ext, ".exr");
  if (!isFloat && !EndsWith(ext, ".png"))
  {
    return Fail("the output must end in .png or .exr: " + opt.Output, ExitUsage);
  }
  if (!WritableDirectory(opt.Output, error))
  {
    return Fail(error);
  }

  // ---- the bundle ----
  if (!Readable(opt.Bundle, error))
  {
    return Fail(error);
  }
  vtkNew<vtkProxyImageBundleReader> reader;
  vtkNew<ErrorCatcher> catcher;
  reader->AddObserver(vtkCommand::ErrorEvent, catcher);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, catcher);
  reader->SetFileName(opt.Bundle.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  if (!catcher->Error.empty() || !image || image->GetNumberOfPoints() == 0)
  {
    return Fail("cannot read the bundle " + opt.Bundle + ": " +
      (catcher->Error.empty() ? std::string("the reader gave no proxies") : catcher->Error));
  }
  render::ProxySet set;
  std::string warning;
  if (!render::ImportProxySet(image, set, error, warning))
  {
    return Fail(opt.Bundle + ": " + error);
  }
  set.Version = 1.0;

  // ---- the display settings ----
  render::FrameSettings& s = opt.Settings;
  s.CheckTargets = opt.CheckTargets;
  const bool predict = !opt.OpacityMap.empty() || opt.HasOpacityPoints;
  if (predict)
  {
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
      std::string presetName;
      if (!headless::ReadPresetOpacity(
            opt.OpacityMap, opt.PresetName, opt.OpacityPoints, presetName, error))
      {
        return Fail(error);
      }
      info("opacity map: preset '" + presetName + "' of " + opt.OpacityMap);
    }
    s.OpacityTable = headless::SampleOpacity(opt.OpacityPoints, set.OpacityRange[0],
      set.OpacityRange[1], static_cast<int>(set.GenerationOpacity.size()), opt.RescaleMap);
    s.OpacityTableKey = headless::TableKey(s.OpacityTable);
  }
  else if (!warning.empty() && !opt.Quiet)
  {
    std::cerr << Prog << ": warning: " << warning << std::endl;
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
  const int width = opt.Width > 0 ? opt.Width : set.Width;
  const int height = opt.Height > 0 ? opt.Height : set.Height;

  // ---- the context and the target ----
  headless::EglContext context;
  if (!context.Create(opt.Device, opt.EglPlatform, error))
  {
    return Fail(error);
  }
  info("OpenGL " + context.Version() + ", " + context.Renderer() + " (" + context.Platform() + ")");
  int status = 0;
  {
    Target target;
    if (!target.Create(width, height, isFloat, error))
    {
      return Fail(error);
    }
    render::ProxyRenderer renderer;
    std::vector<unsigned char> rgb;
    std::vector<float> rgba;

    auto frame = [&](double extraAzimuth, bool timePasses, render::FrameStats& stats) {
      render::FrameView view;
      headless::MakeFrameView(set, opt.Camera, extraAzimuth, width, height, opt.Lights, view);
      view.TargetFramebuffer = target.Framebuffer();
      if (opt.PrintView)
      {
        PrintView(view);
      }
      s.TimePasses = timePasses;
      target.Clear(opt.Background);
      if (!renderer.Render(set, view, s, stats))
      {
        error = "rendering failed: " + renderer.Error();
        return false;
      }
      const std::string w = renderer.TakeWarning();
      if (!w.empty() && !opt.Quiet)
      {
        std::cerr << Prog << ": warning: " << w << std::endl;
      }
      if (opt.CheckTargets)
      {
        info("non-finite target values: " + std::to_string(stats.NonFiniteTargetValues) +
          ", prediction max difference: " + std::to_string(stats.PredictionMaxDifference) +
          ", mismatches: " + std::to_string(stats.PredictionMismatches));
      }
      return true;
    };
    auto save = [&](const std::string& path) {
      target.Read(rgb, rgba);
      return WriteImage(path, width, height, isFloat, rgb, rgba, error);
    };

    render::FrameStats stats;
    if (opt.Orbit > 0)
    {
      for (int k = 0; k < opt.Orbit && status == 0; ++k)
      {
        const std::string path = FrameName(opt.Output, k, opt.Orbit);
        if (!frame(360.0 * k / opt.Orbit, false, stats) || !save(path))
        {
          status = Fail(error);
          break;
        }
        info("frame " + std::to_string(k + 1) + "/" + std::to_string(opt.Orbit) + " " + path);
      }
    }
    else if (!frame(0.0, opt.Bench, stats) || !save(opt.Output))
    {
      status = Fail(error);
    }
    else
    {
      info("wrote " + opt.Output + " (" + std::to_string(width) + "x" + std::to_string(height) +
        "; passes: " + PassList(stats.PassesRun) + ")");
    }

    if (status == 0 && opt.Bench)
    {
      // The first frame (above) compiled the shaders and ran the proxy-space passes; the timed
      // frames turn the camera a little each time so synthesis reruns, as an interaction would.
      const render::FrameStats first = stats;
      std::vector<std::vector<double>> passMs(render::NumberOfPasses);
      std::vector<double> frameMs, timedMs;
      int k = 1;
      for (int i = 0; i < opt.BenchFrames && status == 0; ++i, ++k)
      {
        const auto t0 = std::chrono::steady_clock::now();
        if (!frame(k * opt.BenchStep, true, stats))
        {
          status = Fail(error);
          break;
        }
        glFinish();
        timedMs.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        for (int p = 0; p < render::NumberOfPasses; ++p)
        {
          if (stats.PassesRun & (1 << p))
          {
            passMs[p].push_back(stats.PassTimes[p]);
          }
        }
      }
      for (int i = 0; i < opt.BenchFrames && status == 0; ++i, ++k)
      {
        glFinish();
        const auto t0 = std::chrono::steady_clock::now();
        if (!frame(k * opt.BenchStep, false, stats))
        {
          status = Fail(error);
          break;
        }
        glFinish();
        frameMs.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      }
      if (status == 0)
      {
        const int order[] = { render::PassPrediction, render::PassSynthesis,
          render::PassVolumeSynthesis, render::PassNormals, render::PassAmbientOcclusion,
          render::PassLighting, render::PassEnhancement, render::PassComposite };
        std::ostringstream t;
        t << std::fixed << std::setprecision(3);
        t << "bench: " << width << "x" << height << ", " << opt.BenchFrames
          << " frames, azimuth step " << opt.BenchStep << " deg, " << context.Renderer() << "\n";
        t << std::left << std::setw(20) << "pass" << std::right << std::setw(8) << "runs"
          << std::setw(14) << "median ms" << std::setw(16) << "first frame ms" << "\n";
        for (int p : order)
        {
          t << std::left << std::setw(20) << render::ProxyRenderer::PassName(p) << std::right
            << std::setw(8) << passMs[p].size();
          if (passMs[p].empty())
            t << std::setw(14) << "-";
          else
            t << std::setw(14) << Median(passMs[p]);
          if (first.PassesRun & (1 << p))
            t << std::setw(16) << first.PassTimes[p];
          else
            t << std::setw(16) << "-";
          t << "\n";
        }
        const double med = Median(frameMs);
        t << std::left << std::setw(20) << "frame (passes timed)" << std::right << std::setw(8)
          << timedMs.size() << std::setw(14) << Median(timedMs) << std::setw(16) << "-" << "\n";
        t << std::left << std::setw(20) << "frame" << std::right << std::setw(8) << frameMs.size()
          << std::setw(14) << med << std::setw(16) << "-" << "\n";
        t << "frames per second: " << std::setprecision(1) << (med > 0 ? 1000.0 / med : 0.0)
          << " (median frame " << std::setprecision(3) << med << " ms, min "
          << *std::min_element(frameMs.begin(), frameMs.end()) << ", max "
          << *std::max_element(frameMs.begin(), frameMs.end()) << ")\n";
        std::cout << t.str();
      }
    }
    renderer.ReleaseGraphics();
  }
  context.Destroy();
  return status;
}
