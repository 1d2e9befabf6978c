#include "PassGraph.h"

#include "FrameContext.h"

#include <epoxy/gl.h>

#include <chrono>

namespace proxyimages
{
namespace render
{
void PassGraph::Add(std::unique_ptr<Pass> pass)
{
  this->Order.push_back(std::move(pass));
}

const Pass* PassGraph::Get(int id) const
{
  for (const auto& p : this->Order)
  {
    if (p->Id == id)
    {
      return p.get();
    }
  }
  return nullptr;
}

Pass* PassGraph::Get(int id)
{
  return const_cast<Pass*>(static_cast<const PassGraph*>(this)->Get(id));
}

double PassGraph::Version(int id) const
{
  const Pass* p = this->Get(id);
  return p ? p->Version : 0.0;
}

bool PassGraph::Valid(int id) const
{
  const Pass* p = this->Get(id);
  return p && p->Valid;
}

void PassGraph::InvalidateAll()
{
  for (auto& p : this->Order)
  {
    p->Valid = false;
  }
}

void PassGraph::ResetCounters()
{
  for (auto& p : this->Order)
  {
    p->Runs = 0;
  }
}

bool PassGraph::Run(FrameContext& ctx, std::string& error)
{
  bool ok = true;
  for (auto& pass : this->Order)
  {
    if (!pass->Wanted(ctx))
    {
      pass->Valid = false;
      continue;
    }
    std::vector<double> key = pass->Key(ctx);
    if (!pass->EveryFrame() && pass->Valid && key == pass->LastKey)
    {
      pass->Publish(ctx);
      continue;
    }
    const bool timed = ctx.Settings.TimePasses;
    std::chrono::steady_clock::time_point start;
    if (timed)
    {
      glFinish();
      start = std::chrono::steady_clock::now();
    }
    pass->Valid = false;
    ctx.Shaders.ClearError();
    if (!pass->Run(ctx))
    {
      const std::string why = ctx.Shaders.Error();
      error = std::string("the ") + pass->Name + " pass could not run" + (why.empty() ? "" : ": " + why);
      ok = false;
      continue;
    }
    pass->LastKey = std::move(key);
    pass->Valid = true;
    pass->Version += 1.0;
    pass->Runs += 1;
    ctx.Stats.PassesRun |= 1 << pass->Id;
    if (timed)
    {
      glFinish();
      ctx.Stats.PassTimes[pass->Id] =
        1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    pass->Publish(ctx);
  }
  return ok;
}
} // namespace render
} // namespace proxyimages
