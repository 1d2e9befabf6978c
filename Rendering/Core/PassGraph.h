/**
 * Orders the passes and runs, each frame, only those the frame wants whose key changed (a pass
 * that is not wanted loses its valid state, so it reruns when it is wanted again). Counts runs,
 * times passes (FrameSettings::TimePasses) and records the passes of the frame in FrameStats.
 */
#ifndef ProxyImages_PassGraph_h
#define ProxyImages_PassGraph_h

#include "Pass.h"

#include <memory>
#include <string>
#include <vector>

namespace proxyimages
{
namespace render
{
class PassGraph
{
public:
  /// Appends a pass: passes run in the order they were added.
  void Add(std::unique_ptr<Pass> pass);
  /// Runs the frame; false with `error` when a wanted pass failed.
  bool Run(FrameContext& ctx, std::string& error);
  const Pass* Get(int id) const;
  Pass* Get(int id);
  double Version(int id) const;
  bool Valid(int id) const;
  void InvalidateAll();
  void ResetCounters();
  const std::vector<std::unique_ptr<Pass>>& Passes() const { return this->Order; }

private:
  std::vector<std::unique_ptr<Pass>> Order;
};
} // namespace render
} // namespace proxyimages

#endif
