/**
 * The frames of one proxyimages-render run, drawn into its OutputTarget with the pass library
 * once the context is current: one view, an orbit (FILE_000.png ...), or a benchmark (a first
 * frame, then timed frames with the camera turning) and its table on stdout.
 */
#ifndef ProxyImages_RenderSession_h
#define ProxyImages_RenderSession_h

#include "HeadlessOptions.h"
#include "OutputTarget.h"

#include "ProxyRenderer.h"

#include <string>
#include <vector>

namespace proxyimages
{
namespace headless
{
class RenderSession
{
public:
  /// `options.Settings` are the display settings (complete: layer appearance, opacity table);
  /// the session sets their TimePasses frame by frame.
  /// `views`: the camera set when the bundle holds one (then frames draw from its nearest
  /// views, `set` being its first view), else null.
  RenderSession(Options& options, const render::ProxySet& set, int width, int height, bool isFloat,
    const render::ProxyViewSet* views = nullptr)
    : Views(views)
    , Opt(options)
    , Set(set)
    , Width(width)
    , Height(height)
    , Float(isFloat)
  {
  }

  /// Makes the output target (needs the current context). False with a one-line `error`.
  bool Create(std::string& error);

  /// Draws and writes what the options ask for; `glRenderer` names the GL renderer in the bench
  /// table. 0, or the exit code after printing the error.
  int Run(const std::string& glRenderer);

  /// Frees the pass library's GL resources (while the context is current).
  void ReleaseGraphics() { this->Renderer.ReleaseGraphics(); }

private:
  /// The times of the bench frames in milliseconds.
  struct BenchTimes
  {
    std::vector<std::vector<double>> PassMs; ///< per pass, the frames that ran it
    std::vector<double> TimedMs;             ///< frames with the passes timed
    std::vector<double> FrameMs;             ///< frames without
  };

  /// Draws one frame turned by `extraAzimuth` degrees. False with this->Error.
  bool Frame(double extraAzimuth, bool timePasses, render::FrameStats& stats);
  /// Draws one frame and adds its wall time (to glFinish) to `ms`.
  bool TimedFrame(double extraAzimuth, bool timePasses, bool finishFirst,
    render::FrameStats& stats, std::vector<double>& ms);
  int RunOrbit(render::FrameStats& stats);
  int RunOneFrame(render::FrameStats& stats);
  int RunBench(const render::FrameStats& first, const std::string& glRenderer);
  std::string BenchTable(
    const BenchTimes& times, const render::FrameStats& first, const std::string& glRenderer) const;

  Options& Opt;
  const render::ProxyViewSet* Views;
  const render::ProxySet& Set;
  const int Width, Height;
  const bool Float;
  OutputTarget Target;
  render::ProxyRenderer Renderer;
  std::string Error;
};
} // namespace headless
} // namespace proxyimages

#endif
