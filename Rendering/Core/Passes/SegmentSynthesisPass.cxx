#include "SegmentSynthesisPass.h"

#include "FrameContext.h"
#include "SegmentViews.h"

#include <algorithm>
#include <cmath>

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
  const int f = std::max(1, ctx.Settings.SegmentReduction);
  if (f == 1)
  {
    ctx.BindTargets({ &r.Ensure(r.MergedColor, ctx.VW, ctx.VH) }, false, false);
    this->March(ctx, *prog, ctx.VW, ctx.VH);
    r.FBO.Detach();
    return true;
  }
  // Reduced: the march at (w, h), then upsampled bilinearly into the view's MergedColor. A ray
  // through the centre of reduced pixel i is the view's ray at (i + 1/2) VW / w, the point that
  // texture() at the view's own texture coordinate samples there.
  const int w = (ctx.VW + f - 1) / f, h = (ctx.VH + f - 1) / f;
  if (r.MergedReduced && (r.MergedReduced.Width() != w || r.MergedReduced.Height() != h))
  {
    r.MergedReduced.Reset();
  }
  if (!r.MergedReduced)
  {
    r.MergedReduced.Allocate2D(w, h, nullptr, true);
  }
  gl::Program* up = ctx.Shaders.Get("ProxyQuad_vs.glsl", "ProxySegmentUpsample_fs.glsl", {});
  if (!up)
  {
    return false;
  }
  ctx.BindTargets({ &r.MergedReduced }, false, false);
  this->March(ctx, *prog, w, h);
  ctx.BindTargets({ &r.Ensure(r.MergedColor, ctx.VW, ctx.VH) }, false, false);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  up->Use();
  r.MergedReduced.Bind(0);
  up->Set("uReduced", 0);
  ctx.DrawQuad();
  r.FBO.Detach();
  return true;
}

void SegmentSynthesisPass::March(FrameContext& ctx, gl::Program& prog, int w, int h) const
{
  glViewport(0, 0, w, h);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  // Only the bounds' view box is marched (nothing outside it has matter), in this target's
  // pixels (the box scaled to w x h, rounded outwards).
  const int* b = this->Rect;
  const double sx = double(w) / std::max(1, ctx.VW), sy = double(h) / std::max(1, ctx.VH);
  const int x0 = static_cast<int>(std::floor(b[0] * sx)), y0 = static_cast<int>(std::floor(b[1] * sy));
  const int x1 = static_cast<int>(std::ceil(b[2] * sx)), y1 = static_cast<int>(std::ceil(b[3] * sy));
  glEnable(GL_SCISSOR_TEST);
  glScissor(x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0));
  BindSegmentViews(ctx, prog);
  ctx.DrawQuad();
  glDisable(GL_SCISSOR_TEST);
}

void SegmentSynthesisPass::Publish(FrameContext& ctx) const
{
  std::copy(this->Rect, this->Rect + 4, ctx.SegmentRect);
}
} // namespace render
} // namespace proxyimages
