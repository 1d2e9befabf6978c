/**
 * The command line of proxyimages-render (Documentation/user-guide-headless.md).
 */
#ifndef ProxyImages_HeadlessOptions_h
#define ProxyImages_HeadlessOptions_h

#include "EglContext.h"
#include "FrameInputs.h"
#include "HeadlessView.h"

#include <string>
#include <vector>

namespace proxyimages
{
namespace headless
{
struct Options
{
  bool Help = false, Version = false, ListDevices = false;
  std::string Bundle, Output;
  int Width = 0, Height = 0; ///< 0: the bundle's size
  CameraRequest Camera;
  LightsMode Lights = LightsMode::LightKit;
  double Background[3] = { 0.0, 0.0, 0.0 };
  int Device = -1; ///< -1: the first that works
  EglContext::Kind EglPlatform = EglContext::Kind::Any;

  render::FrameSettings Settings;
  bool ColoringGiven = false;
  std::vector<float> LayerColors;    ///< 3 per layer given (the rest: DefaultLayerAppearance)
  std::vector<float> LayerOpacities; ///< 1 per layer given

  std::string OpacityMap, PresetName; ///< --opacity-map, --preset-name
  std::vector<double> OpacityPoints;  ///< quadruples (from --opacity-points or the preset)
  bool HasOpacityPoints = false, RescaleMap = false;

  int Orbit = 0; ///< frames of a full turn (0: one frame)
  bool Bench = false;
  int BenchFrames = 20;
  double BenchStep = 0.5; ///< degrees of azimuth between bench frames
  bool CheckTargets = false;
  bool PrintView = false; ///< print each frame's camera, clipping range and lights (stdout)
  bool Quiet = false;
};

/// Parses argv. False with a one-line `error` for an unknown option, a missing or malformed
/// value, or a missing bundle or output.
bool ParseOptions(int argc, char** argv, Options& options, std::string& error);

/// The --help text.
std::string HelpText();
} // namespace headless
} // namespace proxyimages

#endif
