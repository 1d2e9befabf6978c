#include "RenderSession.h"

#include "ConsoleMessages.h"
#include "HeadlessView.h"

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace proxyimages
{
namespace headless
{
namespace
{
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

// One line a frame of a set: the views drawn from, nearest first.
void PrintChosenViews(const std::vector<int>& chosen, size_t count)
{
  std::ostringstream o;
  o << "views: chosen";
  for (int v : chosen)
  {
    o << " " << v;
  }
  o << " of " << count << std::endl;
  std::cout << o.str();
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

// A row of the bench table: name, runs, median ms and first-frame ms ("-" where there is none).
void BenchRow(std::ostream& t, const std::string& name, size_t runs, bool hasMedian,
  double median, bool hasFirst, double first)
{
  t << std::left << std::setw(20) << name << std::right << std::setw(8) << runs;
  if (hasMedian)
    t << std::setw(14) << median;
  else
    t << std::setw(14) << "-";
  if (hasFirst)
    t << std::setw(16) << first;
  else
    t << std::setw(16) << "-";
  t << "\n";
}
} // namespace

bool RenderSession::Create(std::string& error)
{
  return this->Target.Create(this->Width, this->Height, this->Float, error);
}

int RenderSession::Run(const std::string& glRenderer)
{
  render::FrameStats stats;
  const int status = this->Opt.Orbit > 0 ? this->RunOrbit(stats) : this->RunOneFrame(stats);
  if (status == 0 && this->Opt.Bench)
  {
    return this->RunBench(stats, glRenderer);
  }
  return status;
}

bool RenderSession::Frame(double extraAzimuth, bool timePasses, render::FrameStats& stats)
{
  const Options& opt = this->Opt;
  render::FrameView view;
  MakeFrameView(
    this->Set, opt.Camera, extraAzimuth, this->Width, this->Height, opt.Lights, view);
  view.TargetFramebuffer = this->Target.Framebuffer();
  if (opt.PrintView)
  {
    PrintView(view);
  }
  this->Opt.Settings.TimePasses = timePasses;
  this->Target.Clear(opt.Background);
  const bool drawn = this->Views && this->Views->Views.size() > 1
    ? this->Renderer.Render(*this->Views, view, opt.Settings, stats)
    : this->Renderer.Render(this->Set, view, opt.Settings, stats);
  if (!drawn)
  {
    this->Error = "rendering failed: " + this->Renderer.Error();
    return false;
  }
  if (opt.PrintView && this->Views && this->Views->Views.size() > 1)
  {
    PrintChosenViews(stats.ChosenViews, this->Views->Views.size());
  }
  const std::string w = this->Renderer.TakeWarning();
  if (!w.empty())
  {
    Warn(opt.Quiet, w);
  }
  if (opt.CheckTargets)
  {
    Info(opt.Quiet,
      "non-finite target values: " + std::to_string(stats.NonFiniteTargetValues) +
        ", prediction max difference: " + std::to_string(stats.PredictionMaxDifference) +
        ", mismatches: " + std::to_string(stats.PredictionMismatches));
  }
  return true;
}

int RenderSession::RunOrbit(render::FrameStats& stats)
{
  const int n = this->Opt.Orbit;
  for (int k = 0; k < n; ++k)
  {
    const std::string path = FrameName(this->Opt.Output, k, n);
    if (!this->Frame(360.0 * k / n, false, stats) || !this->Target.Save(path, this->Error))
    {
      return Fail(this->Error);
    }
    Info(this->Opt.Quiet,
      "frame " + std::to_string(k + 1) + "/" + std::to_string(n) + " " + path);
  }
  return 0;
}

int RenderSession::RunOneFrame(render::FrameStats& stats)
{
  const Options& opt = this->Opt;
  if (!this->Frame(0.0, opt.Bench, stats) || !this->Target.Save(opt.Output, this->Error))
  {
    return Fail(this->Error);
  }
  Info(opt.Quiet,
    "wrote " + opt.Output + " (" + std::to_string(this->Width) + "x" +
      std::to_string(this->Height) + "; passes: " + PassList(stats.PassesRun) + ")");
  return 0;
}

bool RenderSession::TimedFrame(double extraAzimuth, bool timePasses, bool finishFirst,
  render::FrameStats& stats, std::vector<double>& ms)
{
  if (finishFirst)
  {
    glFinish();
  }
  const auto t0 = std::chrono::steady_clock::now();
  if (!this->Frame(extraAzimuth, timePasses, stats))
  {
    return false;
  }
  glFinish();
  ms.push_back(
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  return true;
}

// The first frame (RunOneFrame) compiled the shaders and ran the proxy-space passes; the timed
// frames turn the camera a little each time so synthesis reruns, as an interaction would.
int RenderSession::RunBench(const render::FrameStats& first, const std::string& glRenderer)
{
  const Options& opt = this->Opt;
  render::FrameStats stats = first;
  BenchTimes times;
  times.PassMs.resize(render::NumberOfPasses);
  int k = 1;
  for (int i = 0; i < opt.BenchFrames; ++i, ++k)
  {
    if (!this->TimedFrame(k * opt.BenchStep, true, false, stats, times.TimedMs))
    {
      return Fail(this->Error);
    }
    for (int p = 0; p < render::NumberOfPasses; ++p)
    {
      if (stats.PassesRun & (1 << p))
      {
        times.PassMs[p].push_back(stats.PassTimes[p]);
      }
    }
  }
  // The untimed series turns through the same azimuths as the timed one (step, 2 step, ...), so
  // that both, and a ParaView view turned the same way, draw the same frames.
  k = 1;
  for (int i = 0; i < opt.BenchFrames; ++i, ++k)
  {
    if (!this->TimedFrame(k * opt.BenchStep, false, true, stats, times.FrameMs))
    {
      return Fail(this->Error);
    }
  }
  std::cout << this->BenchTable(times, first, glRenderer);
  return 0;
}

std::string RenderSession::BenchTable(
  const BenchTimes& times, const render::FrameStats& first, const std::string& glRenderer) const
{
  const int order[] = { render::PassPrediction, render::PassSynthesis,
    render::PassVolumeSynthesis, render::PassNormals, render::PassAmbientOcclusion,
    render::PassLighting, render::PassEnhancement, render::PassComposite };
  const std::vector<double>& frameMs = times.FrameMs;
  std::ostringstream t;
  t << std::fixed << std::setprecision(3);
  t << "bench: " << this->Width << "x" << this->Height << ", " << this->Opt.BenchFrames
    << " frames, azimuth step " << this->Opt.BenchStep << " deg, " << glRenderer << "\n";
  t << std::left << std::setw(20) << "pass" << std::right << std::setw(8) << "runs"
    << std::setw(14) << "median ms" << std::setw(16) << "first frame ms" << "\n";
  for (int p : order)
  {
    const std::vector<double>& ms = times.PassMs[p];
    BenchRow(t, render::ProxyRenderer::PassName(p), ms.size(), !ms.empty(),
      ms.empty() ? 0.0 : Median(ms), (first.PassesRun & (1 << p)) != 0, first.PassTimes[p]);
  }
  const double med = Median(frameMs);
  BenchRow(t, "frame (passes timed)", times.TimedMs.size(), true, Median(times.TimedMs), false, 0);
  BenchRow(t, "frame", frameMs.size(), true, med, false, 0);
  t << "frames per second: " << std::setprecision(1) << (med > 0 ? 1000.0 / med : 0.0)
    << " (median frame " << std::setprecision(3) << med << " ms, min "
    << *std::min_element(frameMs.begin(), frameMs.end()) << ", max "
    << *std::max_element(frameMs.begin(), frameMs.end()) << ")\n";
  return t.str();
}
} // namespace headless
} // namespace proxyimages
