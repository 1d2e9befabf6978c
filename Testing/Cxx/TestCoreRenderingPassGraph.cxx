/**
 * The pass graph (Rendering/Core/PassGraph.h) with fake passes, no GL context (FrameResources
 * and ShaderLibrary are made and destroyed without a GL object: gl::Handle deletes only nonzero
 * names, and FrameSettings::TimePasses stays off, the only glFinish):
 * - passes run in insertion order (not in PassId order);
 * - an unchanged key does not rerun a valid pass and keeps its Version and Runs; a changed key
 *   reruns it, bumping Version and Runs and setting its FrameStats::PassesRun bit;
 * - a pass not wanted loses Valid, is neither run nor published, and reruns when wanted again
 *   with the same key; EveryFrame passes run every frame with the same key;
 * - a pass whose Run returns false is not counted (Runs, Version, PassesRun bit), stays invalid,
 *   reruns next frame even with its old key, and Graph.Run returns false with an error naming
 *   it;
 * - Publish after a run and when skipped valid, never when unwanted or failed;
 * - ResetCounters clears Runs only; InvalidateAll reruns everything; Get/Version/Valid of an id
 *   not in the graph.
 */
#include "FrameContext.h"
#include "PassGraph.h"
#include "TestHelpers.h"

#include <memory>
#include <string>
#include <vector>

using namespace proxyimages;
using namespace proxyimages::render;

namespace
{
struct Log
{
  std::vector<int> Ran, Published;
  void Clear()
  {
    this->Ran.clear();
    this->Published.clear();
  }
};

class FakePass : public Pass
{
public:
  FakePass(PassId id, const char* name, Log& log)
    : Pass(id, name)
    , L(log)
  {
  }
  bool Wanted(const FrameContext&) const override { return this->Want; }
  std::vector<double> Key(const FrameContext&) const override { return this->K; }
  bool Run(FrameContext&) override
  {
    this->L.Ran.push_back(this->Id);
    return this->Ok;
  }
  std::vector<std::string> Targets() const override { return { "None" }; }
  bool EveryFrame() const override { return this->Every; }
  void Publish(FrameContext&) const override { this->L.Published.push_back(this->Id); }

  bool Want = true, Every = false, Ok = true;
  std::vector<double> K{ 1.0 };

private:
  Log& L;
};

struct Harness
{
  ProxySet Proxies;
  FrameView View;
  FrameSettings Settings;
  FrameStats Stats;
  FrameResources Resources;
  ShaderLibrary Shaders;
  PassGraph Graph;
  Log L;
  FakePass* A = nullptr; // id 3 (lighting), added first
  FakePass* B = nullptr; // id 0 (synthesis)
  FakePass* C = nullptr; // id 5 (composite)

  Harness()
  {
    auto add = [&](PassId id, const char* name) {
      auto p = std::make_unique<FakePass>(id, name, this->L);
      FakePass* raw = p.get();
      this->Graph.Add(std::move(p));
      return raw;
    };
    this->A = add(PassLighting, "fake lighting");
    this->B = add(PassSynthesis, "fake synthesis");
    this->C = add(PassComposite, "fake composite");
  }

  /// One frame: the log and PassesRun cleared first.
  bool Frame(std::string& error)
  {
    this->L.Clear();
    this->Stats = FrameStats();
    FrameContext ctx(this->Proxies, this->View, this->Settings, this->Stats, this->Resources,
      this->Shaders, this->Graph);
    return this->Graph.Run(ctx, error);
  }
  bool Frame()
  {
    std::string error;
    const bool ok = this->Frame(error);
    CHECK(error.empty());
    return ok;
  }
};

int Bit(PassId id)
{
  return 1 << static_cast<int>(id);
}

void TestOrderAndKeys()
{
  Harness h;
  CHECK(!h.Settings.TimePasses);
  CHECK(h.Graph.Passes().size() == 3);
  // First frame: all run, in insertion order 3, 0, 5; each published after its run.
  CHECK(h.Frame());
  CHECK((h.L.Ran == std::vector<int>{ 3, 0, 5 }));
  CHECK((h.L.Published == std::vector<int>{ 3, 0, 5 }));
  CHECK(h.Stats.PassesRun == (Bit(PassLighting) | Bit(PassSynthesis) | Bit(PassComposite)));
  for (const FakePass* p : { h.A, h.B, h.C })
  {
    CHECK(p->Valid && p->Version == 1.0 && p->Runs == 1);
    CHECK(p->LastKey == p->K);
  }
  // Same keys: nothing runs, versions kept, all still published (valid).
  CHECK(h.Frame());
  CHECK(h.L.Ran.empty());
  CHECK((h.L.Published == std::vector<int>{ 3, 0, 5 }));
  CHECK(h.Stats.PassesRun == 0);
  for (const FakePass* p : { h.A, h.B, h.C })
  {
    CHECK(p->Valid && p->Version == 1.0 && p->Runs == 1);
  }
  // B's key changes: only B reruns.
  h.B->K = { 1.0, 2.0 };
  CHECK(h.Frame());
  CHECK((h.L.Ran == std::vector<int>{ 0 }));
  CHECK((h.L.Published == std::vector<int>{ 3, 0, 5 }));
  CHECK(h.Stats.PassesRun == Bit(PassSynthesis));
  CHECK(h.B->Version == 2.0 && h.B->Runs == 2 && h.B->Valid);
  CHECK(h.A->Version == 1.0 && h.C->Version == 1.0);
  CHECK(h.Graph.Version(PassSynthesis) == 2.0);
  // A key differing only in a value (same length) reruns too; back to an older key as well.
  h.B->K = { 1.0, 2.5 };
  CHECK(h.Frame());
  CHECK((h.L.Ran == std::vector<int>{ 0 }));
  h.B->K = { 1.0 };
  CHECK(h.Frame());
  CHECK((h.L.Ran == std::vector<int>{ 0 }));
  CHECK(h.B->Version == 4.0 && h.B->Runs == 4);
  // Accessors.
  CHECK(h.Graph.Get(PassSynthesis) == h.B);
  CHECK(h.Graph.Get(PassNormals) == nullptr);
  CHECK(h.Graph.Version(PassNormals) == 0.0);
  CHECK(!h.Graph.Valid(PassNormals));
  CHECK(h.Graph.Valid(PassLighting));
  // Not timed: no pass time written.
  for (double t : h.Stats.PassTimes)
  {
    CHECK(t == 0.0);
  }
}

void TestWanted()
{
  Harness h;
  CHECK(h.Frame());
  h.B->Want = false;
  CHECK(h.Frame());
  CHECK(h.L.Ran.empty());
  CHECK((h.L.Published == std::vector<int>{ 3, 5 })); // not B
  CHECK(!h.B->Valid && !h.Graph.Valid(PassSynthesis));
  CHECK(h.B->Version == 1.0 && h.B->Runs == 1);
  CHECK(h.A->Valid && h.C->Valid);
  // Unwanted for a second frame: still nothing.
  CHECK(h.Frame());
  CHECK(h.L.Ran.empty() && !h.B->Valid);
  // Wanted again with the same key: reruns.
  h.B->Want = true;
  CHECK(h.Frame());
  CHECK((h.L.Ran == std::vector<int>{ 0 }));
  CHECK((h.L.Published == std::vector<int>{ 3, 0, 5 }));
  CHECK(h.B->Valid && h.B->Version == 2.0 && h.B->Runs == 2);
  CHECK(h.Stats.PassesRun == Bit(PassSynthesis));
  // InvalidateAll: everything reruns with unchanged keys.
  h.Graph.InvalidateAll();
  CHECK(!h.Graph.Valid(PassLighting) && !h.Graph.Valid(PassSynthesis));
  CHECK(h.Frame());
  CHECK((h.L.Ran == std::vector<int>{ 3, 0, 5 }));
  CHECK(h.A->Version == 2.0 && h.B->Version == 3.0 && h.C->Version == 2.0);
}

void TestEveryFrame()
{
  Harness h;
  h.C->Every = true;
  for (int frame = 1; frame <= 4; ++frame)
  {
    CHECK(h.Frame());
    if (frame == 1)
    {
      CHECK((h.L.Ran == std::vector<int>{ 3, 0, 5 }));
    }
    else
    {
      CHECK((h.L.Ran == std::vector<int>{ 5 }));
      CHECK(h.Stats.PassesRun == Bit(PassComposite));
    }
    CHECK(h.C->Runs == frame && h.C->Version == frame);
    CHECK(h.A->Runs == 1 && h.B->Runs == 1);
  }
  // An EveryFrame pass that is not wanted does not run.
  h.C->Want = false;
  CHECK(h.Frame());
  CHECK(h.L.Ran.empty() && !h.C->Valid && h.C->Runs == 4);
}

void TestFailure()
{
  Harness h;
  CHECK(h.Frame());
  // B's key changes and its run fails.
  h.B->K = { 9.0 };
  h.B->Ok = false;
  std::string error;
  CHECK(!h.Frame(error));
  CHECK(error.find("fake synthesis") != std::string::npos);
  CHECK(error.find("fake lighting") == std::string::npos);
  CHECK(h.L.Ran.size() >= 1 && h.L.Ran[0] == 0);
  CHECK(!h.B->Valid && !h.Graph.Valid(PassSynthesis));
  CHECK(h.B->Runs == 1 && h.B->Version == 1.0);
  CHECK((h.Stats.PassesRun & Bit(PassSynthesis)) == 0);
  bool published = false;
  for (int id : h.L.Published)
  {
    published = published || id == PassSynthesis;
  }
  CHECK(!published);
  // It keeps failing: rerun every frame (invalid), never counted.
  error.clear();
  CHECK(!h.Frame(error));
  CHECK(!error.empty());
  CHECK(h.L.Ran.size() >= 1 && h.L.Ran[0] == 0);
  CHECK(h.B->Runs == 1 && h.B->Version == 1.0 && !h.B->Valid);
  // Back to the key of its last good run: it must still rerun (its targets are not valid).
  h.B->K = { 1.0 };
  h.B->Ok = true;
  CHECK(h.Frame());
  CHECK((h.L.Ran == std::vector<int>{ 0 }));
  CHECK(h.B->Valid && h.B->Runs == 2 && h.B->Version == 2.0);
  CHECK(h.Stats.PassesRun == Bit(PassSynthesis));
  CHECK((h.L.Published == std::vector<int>{ 3, 0, 5 }));
  // A first frame whose very first run fails.
  Harness g;
  g.A->Ok = false;
  error.clear();
  CHECK(!g.Frame(error));
  CHECK(error.find("fake lighting") != std::string::npos);
  CHECK(g.A->Runs == 0 && g.A->Version == 0.0 && !g.A->Valid);
  CHECK((g.Stats.PassesRun & Bit(PassLighting)) == 0);
}

void TestResetCounters()
{
  Harness h;
  CHECK(h.Frame());
  h.B->K = { 2.0 };
  CHECK(h.Frame());
  CHECK(h.B->Runs == 2);
  h.Graph.ResetCounters();
  for (const FakePass* p : { h.A, h.B, h.C })
  {
    CHECK(p->Runs == 0);
    CHECK(p->Valid); // state kept
  }
  CHECK(h.B->Version == 2.0 && h.A->Version == 1.0);
  CHECK(h.Frame());
  CHECK(h.L.Ran.empty());
  CHECK(h.B->Runs == 0);
  h.B->K = { 3.0 };
  CHECK(h.Frame());
  CHECK(h.B->Runs == 1 && h.B->Version == 3.0);
}

void TestEmptyGraphAndResources()
{
  // Made and destroyed without a GL context: no GL object exists, so nothing is deleted.
  {
    FrameResources r;
    ShaderLibrary sh;
    CHECK(!r.ProxyDepth && !r.SynthDepth && !r.Meshes[MaxLayers].Positions && !r.Shell.Columns);
    CHECK(sh.Error().empty() && sh.Compiled() == 0);
    r.ReleaseViewTargets(); // Reset of empty handles: no GL
    r.ReleaseProxyTargets();
    sh.Release();
  }
  ProxySet p;
  FrameView v;
  FrameSettings s;
  FrameStats st;
  FrameResources r;
  ShaderLibrary sh;
  PassGraph g;
  FrameContext ctx(p, v, s, st, r, sh, g);
  std::string error;
  CHECK(g.Run(ctx, error));
  CHECK(error.empty() && st.PassesRun == 0);
}
} // namespace

int main()
{
  TestOrderAndKeys();
  TestWanted();
  TestEveryFrame();
  TestFailure();
  TestResetCounters();
  TestEmptyGraphAndResources();
  return testing::Finish("TestCoreRenderingPassGraph");
}
