#include "SegmentSynthesisPass.h"

#include "FrameContext.h"
#include "SegmentViews.h"

#include <algorithm>

namespace proxyimages
{
namespace render
{
bool SegmentSynthesisPass::Wanted(const FrameContext& ctx) const
{
  return ctx.MergeSegments;
}

std::vector<double> SegmentSynthesisPass::Key(const FrameContext& ctx) const
{
  return SegmentViewsKey(ctx);
}

bool SegmentSynthesisPass::Run(FrameContext& ctx)
{
  const ShaderConstants constants = { { "PROXY_CAMERAS", 1 }, { "uPModel", 0 },
    { "uVModel", static_cast<int>(ctx.View.Camera.Model) }, { "PROXY_CONFIDENCE", 0 },
    { "PROXY_VIEWS", std::max(1, std::min<int>(MaxSegmentViews, static_cast<int>(ctx.SegmentViews.size()))) } };
  gl::Program* prog =
    ctx.Shaders.Get("ProxyQuad_vs.glsl", "ProxySegmentSynthesis_fs.glsl", constants);
  if (!prog)
  {
    return false;
  }
  FrameResources& r = ctx.Resources;
  SegmentViewBox(ctx, this->Rect);
  ctx.BindTargets({ &r.Ensure(r.MergedColor, ctx.VW, ctx.VH) }, false, false);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  // Only the bounds' view box is marched (nothing outside it has matter).
  const int* b = this->Rect;
  glEnable(GL_SCISSOR_TEST);
  glScissor(b[0], b[1], std::max(0, b[2] - b[0]), std::max(0, b[3] - b[1]));
  BindSegmentViews(ctx, *prog);
  ctx.DrawQuad();
  glDisable(GL_SCISSOR_TEST);
  r.FBO.Detach();
  return true;
}

void SegmentSynthesisPass::Publish(FrameContext& ctx) const
{
  std::copy(this->Rect, this->Rect + 4, ctx.SegmentRect);
}
} // namespace render
} // namespace proxyimages
