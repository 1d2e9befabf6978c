/**
 * One pass of the graph. A pass declares whether the frame needs it (Wanted), the key of the
 * inputs that invalidate it (Key: the proxies' version, upstream passes' versions, settings),
 * the targets it writes (Targets) and runs (Run). The graph keeps its state: the last key, whether
 * its targets are valid, its version (bumped on each run, for downstream keys) and run counter.
 * Adding a pass: a class in Rendering/Core/Passes, its shader in Rendering/Core/Shaders, and a
 * line in ProxyRenderer's graph (Documentation/architecture.md).
 */
#ifndef ProxyImages_Pass_h
#define ProxyImages_Pass_h

#include "ProxyRenderer.h"

#include <string>
#include <vector>

namespace proxyimages
{
namespace render
{
struct FrameContext;

class Pass
{
public:
  Pass(PassId id, const char* name)
    : Id(id)
    , Name(name)
  {
  }
  virtual ~Pass() = default;

  virtual bool Wanted(const FrameContext& ctx) const = 0;
  virtual std::vector<double> Key(const FrameContext& ctx) const = 0;
  /// Runs the pass; false when it could not (a shader that failed to build): then it does not
  /// count as run and its targets are not valid.
  virtual bool Run(FrameContext& ctx) = 0;
  /// The targets it writes (FrameResources member names), for documentation and tests.
  virtual std::vector<std::string> Targets() const = 0;
  /// Whether a run must happen every frame (the composite draws into the view each frame).
  virtual bool EveryFrame() const { return false; }
  /// Called when the pass is wanted and valid (after a run, or when its key was unchanged), to
  /// publish what later passes read in the frame context.
  virtual void Publish(FrameContext&) const {}

  const PassId Id;
  const char* const Name;

  // Kept by the graph.
  std::vector<double> LastKey;
  bool Valid = false;
  double Version = 0.0;
  int Runs = 0;
};
} // namespace render
} // namespace proxyimages

#endif
