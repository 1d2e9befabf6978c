#include "ConfidencePass.h"

#include "FrameContext.h"
#include "SegmentViews.h"

#include <algorithm>

namespace proxyimages
{
namespace render
{
bool ConfidencePass::Wanted(const FrameContext& ctx) const
{
  return ctx.ShowConfidence;
}

std::vector<double> ConfidencePass::Key(const FrameContext& ctx) const
{
  return SegmentViewsKey(ctx);
}

bool ConfidencePass::Run(FrameContext& ctx)
{
  const ShaderConstants constants = { { "PROXY_CAMERAS", 1 }, { "uPModel", 0 },
    { "uVModel", static_cast<int>(ctx.View.Camera.Model) }, { "PROXY_CONFIDENCE", 1 } };
  gl::Program* prog =
    ctx.Shaders.Get("ProxyQuad_vs.glsl", "ProxySegmentSynthesis_fs.glsl", constants);
  if (!prog)
  {
    return false;
  }
  FrameResources& r = ctx.Resources;
  int rect[4];
  SegmentViewBox(ctx, rect);
  ctx.BindTargets({ &r.Ensure(r.Confidence, ctx.VW, ctx.VH) }, false, false);
  glClearColor(0.0f, 0.0f, 0.0f, -1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(rect[0], rect[1], std::max(0, rect[2] - rect[0]), std::max(0, rect[3] - rect[1]));
  BindSegmentViews(ctx, *prog);
  ctx.DrawQuad();
  glDisable(GL_SCISSOR_TEST);
  r.FBO.Detach();
  return true;
}
} // namespace render
} // namespace proxyimages
