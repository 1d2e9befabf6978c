// Bundles of camera sets (the generator's Ring / Sphere output, a vtkMultiBlockDataSet of proxy
// image data sets):
// - a Ring of 3 (Overscan 0.1, every proxy kind) and a Sphere of 2 of volume distortion proxies
//   write to one bundle and read back as the same multiblock: the same number of views, block
//   names, every view's arrays (names, order, components, active scalars) bit for bit at
//   Float/None and Float/ZIP and within half precision at Half/ZIP, every view's field data and the
//   set's field data (CameraSet, NumberOfViews, Overscan, and an extra entry) exactly;
// - two identical views (a hand-made set) round-trip too, and a set of one view;
// - the same reader then reads a single bundle as a vtkImageData (the output type follows the
//   file), and a set again;
// - damaged set bundles are refused with a message naming the problem and an empty output:
//   a view's parts missing, pxi.set.views larger or out of range, a part of no view, the names
//   list of the wrong length, an unlisted extra part, a set part of format version 1, a single
//   bundle claiming version 2, pixels changed under their checksum;
// - the writer refuses an empty set, a set with a block that is not an image, and a set whose
//   view has a NaN, naming the view, and writes nothing.
#include "BundleTestHelpers.h"

#include "vtkCompositeDataSet.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPolyData.h"

#include <ImfIntAttribute.h>
#include <ImfStringAttribute.h>
#include <ImfStringVectorAttribute.h>

#include <cstdio>

using namespace testing;

namespace
{
vtkSmartPointer<vtkMultiBlockDataSet> MakeSet(int cameraSet, int views, int model, double overscan)
{
  vtkNew<vtkProxyAnalyticVolume> vol;
  vol->SetShape(vtkProxyAnalyticVolume::ASYMMETRIC_BLOBS);
  vol->SetDimensions(24, 24, 24);
  vtkNew<vtkProxyImageGenerator> gen;
  gen->SetInputConnection(vol->GetOutputPort());
  gen->SetCameraModel(model);
  gen->SetImageSize(30, 24);
  gen->SetNumberOfIsoValues(2);
  gen->SetIsoValue(0, 0.3);
  gen->SetIsoValue(1, 0.6);
  gen->SetNumberOfIntervals(6);
  gen->SetCameraSet(cameraSet);
  gen->SetNumberOfViews(views);
  gen->SetOverscan(overscan);
  gen->Update();
  auto set = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  set->DeepCopy(gen->GetOutputDataObject(0));
  // An extra entry on the set, as a later stage might add.
  vtkNew<vtkDoubleArray> extra;
  extra->SetName("SetExtra");
  extra->SetNumberOfComponents(2);
  extra->InsertNextTuple2(1.5, -2e-300);
  set->GetFieldData()->AddArray(extra);
  return set;
}

bool WriteSet(vtkDataObject* set, const std::string& path, int precision, int compression,
  MessageObserver* obs = nullptr)
{
  vtkNew<vtkProxyImageBundleWriter> w;
  if (obs)
  {
    obs->Watch(w);
  }
  w->SetInputData(set);
  w->SetFileName(path.c_str());
  w->SetPrecision(precision);
  w->SetCompression(compression);
  return w->Write() == 1 && w->GetErrorCode() == 0;
}

vtkSmartPointer<vtkDataObject> Read(vtkProxyImageBundleReader* r, const std::string& path, bool& ok)
{
  r->SetFileName(path.c_str());
  ok = r->GetExecutive()->Update() != 0;
  vtkDataObject* out = r->GetOutputDataObject(0);
  vtkSmartPointer<vtkDataObject> copy;
  copy.TakeReference(out->NewInstance());
  copy->ShallowCopy(out);
  return copy;
}

bool SameValues(vtkAbstractArray* x, vtkAbstractArray* y)
{
  if (!x || !y || x->GetNumberOfValues() != y->GetNumberOfValues() ||
    x->GetNumberOfComponents() != y->GetNumberOfComponents())
  {
    return false;
  }
  for (vtkIdType v = 0; v < x->GetNumberOfValues(); ++v)
  {
    if (x->GetVariantValue(v) != y->GetVariantValue(v))
    {
      return false;
    }
  }
  return true;
}

bool SameFields(vtkFieldData* a, vtkFieldData* b)
{
  if (a->GetNumberOfArrays() != b->GetNumberOfArrays())
  {
    return false;
  }
  for (int k = 0; k < a->GetNumberOfArrays(); ++k)
  {
    if (!SameValues(a->GetAbstractArray(k), b->GetAbstractArray(a->GetAbstractArray(k)->GetName())))
    {
      std::cerr << "field " << a->GetAbstractArray(k)->GetName() << " differs" << std::endl;
      return false;
    }
  }
  return true;
}

/// Max relative difference |a - b| / max(|a|, 2^-14) over every array (0 = exact); -1 on a
/// structural mismatch.
double Compare(vtkImageData* a, vtkImageData* b)
{
  vtkPointData* pa = a->GetPointData();
  vtkPointData* pb = b->GetPointData();
  if (a->GetNumberOfPoints() != b->GetNumberOfPoints() || pa->GetNumberOfArrays() != pb->GetNumberOfArrays())
  {
    return -1.0;
  }
  double worst = 0.0;
  for (int k = 0; k < pa->GetNumberOfArrays(); ++k)
  {
    vtkDataArray* x = pa->GetArray(k);
    vtkDataArray* y = pb->GetArray(k);
    if (std::string(x->GetName()) != y->GetName() ||
      x->GetNumberOfComponents() != y->GetNumberOfComponents())
    {
      return -1.0;
    }
    for (vtkIdType v = 0; v < x->GetNumberOfValues(); ++v)
    {
      const double xv = x->GetComponent(v / x->GetNumberOfComponents(), v % x->GetNumberOfComponents());
      const double yv = y->GetComponent(v / y->GetNumberOfComponents(), v % y->GetNumberOfComponents());
      worst = std::max(worst, std::fabs(xv - yv) / std::max(std::fabs(xv), 1.0 / 16384));
    }
  }
  const char* sa = pa->GetScalars() ? pa->GetScalars()->GetName() : "";
  const char* sb = pb->GetScalars() ? pb->GetScalars()->GetName() : "";
  return std::string(sa) == sb ? worst : -1.0;
}

std::string BlockName(vtkMultiBlockDataSet* m, unsigned int i)
{
  const char* n = m->HasMetaData(i) ? m->GetMetaData(i)->Get(vtkCompositeDataSet::NAME()) : nullptr;
  return n ? n : "";
}

/// The set read back must be `src`: `tol` 0 is exact.
void CheckSet(vtkMultiBlockDataSet* src, vtkDataObject* read, double tol, const std::string& tag)
{
  auto* m = vtkMultiBlockDataSet::SafeDownCast(read);
  CHECK(m != nullptr);
  if (!m)
  {
    return;
  }
  CHECK(m->GetNumberOfBlocks() == src->GetNumberOfBlocks());
  CHECK(SameFields(src->GetFieldData(), m->GetFieldData()));
  double worst = 0.0;
  for (unsigned int i = 0; i < src->GetNumberOfBlocks() && i < m->GetNumberOfBlocks(); ++i)
  {
    auto* a = vtkImageData::SafeDownCast(src->GetBlock(i));
    auto* b = vtkImageData::SafeDownCast(m->GetBlock(i));
    CHECK(b != nullptr && BlockName(m, i) == BlockName(src, i));
    if (!b)
    {
      continue;
    }
    int da[3], db[3];
    a->GetDimensions(da);
    b->GetDimensions(db);
    CHECK(da[0] == db[0] && da[1] == db[1] && da[2] == db[2]);
    CHECK(SameFields(a->GetFieldData(), b->GetFieldData()));
    const double d = Compare(a, b);
    CHECK(d >= 0.0);
    worst = std::max(worst, d);
  }
  std::cout << tag << ": " << m->GetNumberOfBlocks() << " views, max relative difference "
            << worst << std::endl;
  CHECK(worst <= tol);
}

bool IsEmptyOutput(vtkDataObject* out)
{
  if (auto* m = vtkMultiBlockDataSet::SafeDownCast(out))
  {
    return m->GetNumberOfBlocks() == 0 && m->GetFieldData()->GetNumberOfArrays() == 0;
  }
  auto* img = vtkImageData::SafeDownCast(out);
  return img && IsEmpty(img);
}

void ExpectFailure(const std::string& what, const std::string& path, const std::string& keyword)
{
  vtkNew<MessageObserver> obs;
  vtkNew<vtkProxyImageBundleReader> r;
  obs->Watch(r);
  bool ok = true;
  Read(r, path, ok);
  const bool empty = IsEmptyOutput(r->GetOutputDataObject(0));
  const bool named = obs->LastError.find(keyword) != std::string::npos;
  std::cout << what << ": " << obs->LastError.substr(0, 220) << std::endl;
  CHECK(!ok && obs->Errors >= 1 && empty && named);
}

std::string Rewrite(const std::string& good, const std::string& name,
  const std::function<void(std::vector<ExrPart>&)>& edit)
{
  std::vector<ExrPart> parts = ReadExrParts(good);
  edit(parts);
  const std::string path = OutputPath(name);
  WriteExrParts(path, parts);
  return path;
}

int PartView(const ExrPart& p)
{
  const auto* v = p.Header.findTypedAttribute<Imf::IntAttribute>("pxi.view");
  return v ? v->value() : -1;
}

void WriterRefuses(const std::string& what, vtkDataObject* set, const std::string& keyword)
{
  const std::string path = OutputPath("CameraSetRefused.pxi.exr");
  std::remove(path.c_str());
  vtkNew<MessageObserver> obs;
  const bool ok = WriteSet(set, path, 0, 1, obs);
  std::FILE* f = std::fopen(path.c_str(), "rb");
  std::cout << what << ": " << obs->LastError.substr(0, 200) << std::endl;
  CHECK(!ok && obs->Errors >= 1 && obs->LastError.find(keyword) != std::string::npos && !f);
  if (f)
  {
    std::fclose(f);
  }
}
}

int main()
{
  // ---- Round trips ----------------------------------------------------------------------------
  auto ring = MakeSet(vtkProxyImageGenerator::RING, 3, vtkProxyImageGenerator::PERSPECTIVE, 0.1);
  auto sphere =
    MakeSet(vtkProxyImageGenerator::SPHERE, 2, vtkProxyImageGenerator::VOLUME_DISTORTION, 0.25);
  CHECK(ring->GetNumberOfBlocks() == 3 && sphere->GetNumberOfBlocks() == 2);
  const std::string ringPath = OutputPath("CameraSetRing.pxi.exr");
  vtkNew<vtkProxyImageBundleReader> reader;
  bool ok = false;
  for (int compression : { 0, 1 })
  {
    CHECK(WriteSet(ring, ringPath, 0, compression));
    CheckSet(ring, Read(reader, ringPath, ok), 0.0, compression ? "Ring Float/ZIP" : "Ring Float/None");
    CHECK(ok && reader->GetFormatVersion() == 2 && reader->GetHasChecksums());
  }
  // Half: relative 2^-11 (values below 2^-14 absolute).
  const std::string halfPath = OutputPath("CameraSetSphereHalf.pxi.exr");
  CHECK(WriteSet(sphere, halfPath, 1, 1));
  CheckSet(sphere, Read(reader, halfPath, ok), 1.0 / 2048, "Sphere (distortion) Half/ZIP");
  CHECK(ok);
  // Two identical views, and a set of one view.
  vtkNew<vtkMultiBlockDataSet> twins;
  twins->SetBlock(0, ring->GetBlock(0));
  twins->SetBlock(1, ring->GetBlock(0));
  twins->GetMetaData(0u)->Set(vtkCompositeDataSet::NAME(), "View 0");
  twins->GetMetaData(1u)->Set(vtkCompositeDataSet::NAME(), "View 1");
  twins->GetFieldData()->ShallowCopy(ring->GetFieldData());
  const std::string twinPath = OutputPath("CameraSetTwins.pxi.exr");
  CHECK(WriteSet(twins, twinPath, 0, 1));
  CheckSet(twins, Read(reader, twinPath, ok), 0.0, "two identical views");
  auto one = MakeSet(vtkProxyImageGenerator::RING, 1, vtkProxyImageGenerator::PERSPECTIVE, 0.0);
  const std::string onePath = OutputPath("CameraSetOne.pxi.exr");
  CHECK(WriteSet(one, onePath, 0, 1));
  CheckSet(one, Read(reader, onePath, ok), 0.0, "Ring of one view");

  // ---- The same reader: a single bundle is an image, then a set again ------------------------
  auto single = MakeProxies(vtkProxyImageGenerator::PERSPECTIVE);
  const std::string singlePath = OutputPath("CameraSetSingle.pxi.exr");
  CHECK(WriteBundle(single, singlePath, 0, 1));
  auto back = Read(reader, singlePath, ok);
  CHECK(ok && vtkImageData::SafeDownCast(back) != nullptr);
  CHECK(reader->GetFormatVersion() == 1);
  CHECK(vtkImageData::SafeDownCast(back) && Compare(single, vtkImageData::SafeDownCast(back)) == 0.0);
  CheckSet(ring, Read(reader, ringPath, ok), 0.0, "Ring after a single bundle");

  // ---- Damaged set bundles ----------------------------------------------------------------------
  CHECK(WriteSet(ring, ringPath, 0, 1));
  ExpectFailure("view 1's parts missing",
    Rewrite(ringPath, "CameraSetNoView1.pxi.exr", [](std::vector<ExrPart>& parts) {
      std::vector<ExrPart> kept;
      for (auto& p : parts)
      {
        if (PartView(p) != 1)
        {
          kept.push_back(p);
        }
      }
      parts = kept;
    }),
    "view 1 of the camera set of 3 views has no parts");
  ExpectFailure("pxi.set.views 4 for 3 views",
    Rewrite(ringPath, "CameraSetViews4.pxi.exr",
      [](std::vector<ExrPart>& parts) { parts[0].Header.insert("pxi.set.views", Imf::IntAttribute(4)); }),
    "view 3 of the camera set of 4 views has no parts");
  ExpectFailure("pxi.set.views 0",
    Rewrite(ringPath, "CameraSetViews0.pxi.exr",
      [](std::vector<ExrPart>& parts) { parts[0].Header.insert("pxi.set.views", Imf::IntAttribute(0)); }),
    "invalid pxi.set.views 0");
  ExpectFailure("a part of no view",
    Rewrite(ringPath, "CameraSetStrayPart.pxi.exr",
      [](std::vector<ExrPart>& parts) { parts.back().Header.insert("pxi.view", Imf::IntAttribute(7)); }),
    "belongs to no view");
  ExpectFailure("names of the wrong length",
    Rewrite(ringPath, "CameraSetNames.pxi.exr",
      [](std::vector<ExrPart>& parts) {
        parts[0].Header.insert("pxi.set.names", Imf::StringVectorAttribute(Imf::StringVector{ "View 0" }));
      }),
    "pxi.set.names");
  ExpectFailure("an unlisted extra part",
    Rewrite(ringPath, "CameraSetExtraPart.pxi.exr",
      [](std::vector<ExrPart>& parts) {
        ExrPart extra = parts[1];
        extra.Header.setName("v2.spare");
        extra.Header.insert("pxi.array", Imf::StringAttribute("Spare"));
        std::vector<std::string> channels;
        Imf::ChannelList cl;
        for (std::size_t c = 0; c < extra.Channels.size(); ++c)
        {
          extra.Channels[c] = "v2.spare." + std::to_string(c);
          cl.insert(extra.Channels[c], Imf::Channel(Imf::FLOAT));
        }
        extra.Header.channels() = cl;
        extra.Header.insert("pxi.view", Imf::IntAttribute(2));
        parts.push_back(extra);
      }),
    "parts; the bundle is damaged");
  ExpectFailure("a set part of version 1",
    Rewrite(ringPath, "CameraSetVersion1.pxi.exr",
      [](std::vector<ExrPart>& parts) {
        for (auto& p : parts)
        {
          if (PartView(p) == 2)
          {
            p.Header.insert("pxi.version", Imf::IntAttribute(1));
          }
        }
      }),
    "view 2 of the camera set has format version 1");
  ExpectFailure("a single bundle claiming version 2",
    Rewrite(singlePath, "CameraSetSingleVersion2.pxi.exr",
      [](std::vector<ExrPart>& parts) {
        for (auto& p : parts)
        {
          p.Header.insert("pxi.version", Imf::IntAttribute(2));
        }
      }),
    "no pxi.set.views");
  ExpectFailure("changed pixels of view 2",
    Rewrite(ringPath, "CameraSetPixels.pxi.exr",
      [](std::vector<ExrPart>& parts) {
        for (auto& p : parts)
        {
          if (PartView(p) == 2)
          {
            p.Planes[0][5] += 0.25f;
            break;
          }
        }
      }),
    "do not match their checksum");

  // ---- The writer refuses bad sets --------------------------------------------------------------
  vtkNew<vtkMultiBlockDataSet> empty;
  WriterRefuses("empty set", empty, "0 views");
  vtkNew<vtkMultiBlockDataSet> mixed;
  mixed->SetBlock(0, ring->GetBlock(0));
  vtkNew<vtkPolyData> poly;
  mixed->SetBlock(1, poly);
  WriterRefuses("a block that is not an image", mixed, "Block 1");
  vtkNew<vtkMultiBlockDataSet> nan;
  vtkNew<vtkImageData> bad;
  bad->DeepCopy(ring->GetBlock(1));
  bad->GetPointData()->GetArray("Opacity")->SetComponent(3, 0, std::nan(""));
  nan->SetBlock(0, ring->GetBlock(0));
  nan->SetBlock(1, bad);
  WriterRefuses("a NaN in view 1", nan, "View 1");
  return testing::Finish("TestBundleCameraSets");
}
