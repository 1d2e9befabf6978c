// Proxy bundle round trips: every camera model's proxies (Depth, Distortion, Attenuation,
// Opacity, Reference) plus extra field data of every storable type, written with each
// precision and compression and read back. Float is exact (values, names, order, component
// counts, active scalars, field-data types and values); Half is within half precision of every
// value with sentinels (-1) exact, and large values are rescaled by a power of two instead of
// overflowing; DWAA changes only the reference colour. Sizes: Half is smaller than Float. Depth
// segments (both modes) round-trip the same way, in parts segmentColor, segmentDepth, segmentCount.
#include "BundleTestHelpers.h"

#include "vtkAbstractArray.h"
#include "vtkDataArray.h"

#include <ImfDoubleAttribute.h>
#include <ImfMultiPartInputFile.h>

#include <cstdint>

using namespace testing;

namespace
{
const char* CompressionName(int c)
{
  static const char* n[] = { "None", "ZIP", "PIZ", "DWAA" };
  return n[c];
}

/// Field data must come back identical: same names in order, classes, shapes and values.
void CheckFieldData(vtkFieldData* a, vtkFieldData* b)
{
  CHECK(a->GetNumberOfArrays() == b->GetNumberOfArrays());
  for (int i = 0; i < a->GetNumberOfArrays() && i < b->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* x = a->GetAbstractArray(i);
    vtkAbstractArray* y = b->GetAbstractArray(i);
    const std::string name = x->GetName();
    if (std::string(y->GetName()) != name || std::string(x->GetClassName()) != y->GetClassName() ||
      x->GetNumberOfComponents() != y->GetNumberOfComponents() ||
      x->GetNumberOfTuples() != y->GetNumberOfTuples())
    {
      ++testing::Failures();
      std::cerr << "field array " << i << " differs: " << name << " " << x->GetClassName() << " "
                << x->GetNumberOfComponents() << "x" << x->GetNumberOfTuples() << " vs "
                << y->GetName() << " " << y->GetClassName() << " " << y->GetNumberOfComponents()
                << "x" << y->GetNumberOfTuples() << std::endl;
      continue;
    }
    if (auto* s = vtkStringArray::SafeDownCast(x))
    {
      auto* t = vtkStringArray::SafeDownCast(y);
      for (vtkIdType k = 0; k < s->GetNumberOfValues(); ++k)
      {
        CHECK(s->GetValue(k) == t->GetValue(k));
      }
      continue;
    }
    auto* dx = vtkDataArray::SafeDownCast(x);
    auto* dy = vtkDataArray::SafeDownCast(y);
    int bad = 0;
    for (vtkIdType t = 0; t < dx->GetNumberOfTuples(); ++t)
    {
      for (int c = 0; c < dx->GetNumberOfComponents(); ++c)
      {
        bad += dx->GetComponent(t, c) != dy->GetComponent(t, c);
      }
    }
    if (bad)
    {
      ++testing::Failures();
      std::cerr << "field array " << name << ": " << bad << " values differ" << std::endl;
    }
  }
}

/// Largest error that rounding v * scale to half and dividing by scale may make.
double HalfBound(double v, double scale)
{
  const double stored = std::fabs(v * scale);
  return std::max(stored * std::ldexp(1.0, -11), std::ldexp(1.0, -25)) / scale;
}

void CheckRoundTrip(vtkImageData* src, int precision, int compression, const std::string& tag)
{
  const std::string path = OutputPath("roundtrip_" + tag + ".pxi.exr");
  vtkNew<MessageObserver> obs;
  CHECK(WriteBundle(src, path, precision, compression, obs));
  CHECK(obs->Errors == 0);
  bool ok = false;
  vtkSmartPointer<vtkImageData> back = ReadBundle(path, ok, obs);
  CHECK(ok);
  CHECK(obs->Errors == 0);
  int d0[3], d1[3];
  src->GetDimensions(d0);
  back->GetDimensions(d1);
  CHECK(d0[0] == d1[0] && d0[1] == d1[1] && d1[2] == 1);
  vtkPointData* p0 = src->GetPointData();
  vtkPointData* p1 = back->GetPointData();
  CHECK(p0->GetNumberOfArrays() == p1->GetNumberOfArrays());
  CHECK(p1->GetScalars() && std::string(p1->GetScalars()->GetName()) == p0->GetScalars()->GetName());
  const bool half = precision == vtkProxyImageBundleWriter::PRECISION_HALF;
  const bool dwaa = compression == vtkProxyImageBundleWriter::COMPRESSION_DWAA;
  for (int a = 0; a < p0->GetNumberOfArrays() && a < p1->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* x = p0->GetArray(a);
    vtkFloatArray* y = vtkFloatArray::SafeDownCast(p1->GetArray(a));
    CHECK(y != nullptr);
    if (!y)
    {
      continue;
    }
    const std::string name = x->GetName();
    CHECK(name == y->GetName());
    CHECK(x->GetNumberOfComponents() == y->GetNumberOfComponents());
    CHECK(x->GetNumberOfTuples() == y->GetNumberOfTuples());
    double scale = 1.0;
    {
      Imf::MultiPartInputFile f(path.c_str());
      scale = f.header(a).typedAttribute<Imf::DoubleAttribute>("pxi.scale").value();
    }
    long long exactMisses = 0, beyond = 0, sentinelLost = 0;
    double maxErr = 0.0;
    for (vtkIdType t = 0; t < x->GetNumberOfTuples(); ++t)
    {
      for (int c = 0; c < x->GetNumberOfComponents(); ++c)
      {
        const double v = x->GetComponent(t, c), r = y->GetComponent(t, c);
        const double e = std::fabs(v - r);
        maxErr = std::max(maxErr, e);
        const bool lossyChannel = dwaa && name == "Reference" && c < 3;
        if (lossyChannel)
        {
          continue;
        }
        if (v == -1.0 && r != -1.0)
        {
          ++sentinelLost;
        }
        if (!half && r != static_cast<float>(v))
        {
          ++exactMisses;
        }
        if (half && e > HalfBound(v, scale))
        {
          ++beyond;
        }
      }
    }
    if (exactMisses || beyond || sentinelLost)
    {
      ++testing::Failures();
      std::cerr << tag << " " << name << ": " << exactMisses << " inexact (Float), " << beyond
                << " beyond half precision, " << sentinelLost << " lost -1 sentinels; max error "
                << maxErr << std::endl;
    }
    if (dwaa && name == "Reference")
    {
      // DWAA is lossy here, but it must stay close: measured 0.0132-0.0155 over the three
      // cameras (both precisions), bound 0.02 (30 % margin on the worst).
      CHECK(maxErr < 0.02);
      std::cout << tag << ": DWAA reference max error " << maxErr << std::endl;
    }
  }
  CheckFieldData(src->GetFieldData(), back->GetFieldData());
  double o0[3], o1[3], s0[3], s1[3];
  src->GetOrigin(o0);
  back->GetOrigin(o1);
  src->GetSpacing(s0);
  back->GetSpacing(s1);
  for (int k = 0; k < 3; ++k)
  {
    CHECK(o0[k] == o1[k] && s0[k] == s1[k]);
  }
}
}

int TestBundleRoundTrip(int, char*[])
{
  for (int model : { vtkProxyImageGenerator::PERSPECTIVE, vtkProxyImageGenerator::ORTHOGRAPHIC,
         vtkProxyImageGenerator::VOLUME_DISTORTION })
  {
    vtkSmartPointer<vtkImageData> proxies = MakeProxies(model);
    CHECK(proxies->GetPointData()->GetArray("Depth") != nullptr);
    CHECK(proxies->GetPointData()->GetArray("Reference") != nullptr);
    CHECK((proxies->GetPointData()->GetArray("Distortion") != nullptr) ==
      (model == vtkProxyImageGenerator::VOLUME_DISTORTION));
    // The data must exercise the sentinel and hits: some -1 and some positive depth.
    vtkDataArray* depth = proxies->GetPointData()->GetArray("Depth");
    double r[2];
    depth->GetRange(r, 0);
    CHECK(r[0] == -1.0 && r[1] > 10.0);
    for (int prec : { 0, 1 })
    {
      for (int comp = 0; comp <= 3; ++comp)
      {
        const std::string tag = "cam" + std::to_string(model) + (prec ? "_half_" : "_float_") +
          CompressionName(comp);
        CheckRoundTrip(proxies, prec, comp, tag);
      }
    }
  }

  // Depth segments (both modes, S = 8): SegmentColor, SegmentDepth (-1 for unused slots),
  // SegmentCount and the DepthSegments / MaximumSegments field data round-trip like the rest.
  for (int mode : { vtkProxyImageGenerator::INTERVAL_RUNS, vtkProxyImageGenerator::EQUAL_OPACITY })
  {
    vtkSmartPointer<vtkImageData> proxies =
      MakeProxies(vtkProxyImageGenerator::PERSPECTIVE, 40, 32, mode, 8);
    vtkDataArray* color = proxies->GetPointData()->GetArray("SegmentColor");
    vtkDataArray* sdepth = proxies->GetPointData()->GetArray("SegmentDepth");
    vtkDataArray* count = proxies->GetPointData()->GetArray("SegmentCount");
    CHECK(color && color->GetNumberOfComponents() == 32);
    CHECK(sdepth && sdepth->GetNumberOfComponents() == 16);
    CHECK(count && count->GetNumberOfComponents() == 1);
    if (!color || !sdepth || !count)
    {
      continue;
    }
    double r[2];
    count->GetRange(r, 0);
    CHECK(r[0] == 0.0 && r[1] >= 2.0); // misses and rays with several segments
    sdepth->GetRange(r, 15);
    CHECK(r[0] == -1.0);
    for (int prec : { 0, 1 })
    {
      for (int comp : { 0, 1 })
      {
        const std::string tag = std::string("segments") + std::to_string(mode) +
          (prec ? "_half_" : "_float_") + CompressionName(comp);
        CheckRoundTrip(proxies, prec, comp, tag);
        if (prec == 0 && comp == 0)
        {
          Imf::MultiPartInputFile f(OutputPath("roundtrip_" + tag + ".pxi.exr").c_str());
          bool named = false;
          for (int p = 0; p < f.parts(); ++p)
          {
            named = named || f.header(p).name() == "segmentColor";
          }
          CHECK(named);
        }
      }
    }
  }

  // Half must not overflow: an extra array with values up to 1e6 gets a power-of-two scale.
  {
    vtkSmartPointer<vtkImageData> proxies = MakeProxies(vtkProxyImageGenerator::PERSPECTIVE, 20, 16);
    vtkNew<vtkFloatArray> big;
    big->SetName("FarDepth");
    big->SetNumberOfComponents(2);
    big->SetNumberOfTuples(proxies->GetNumberOfPoints());
    for (vtkIdType i = 0; i < big->GetNumberOfTuples(); ++i)
    {
      big->SetTuple2(i, i % 7 == 0 ? -1.0 : 1e6 * (i + 1) / big->GetNumberOfTuples(), 3.25);
    }
    proxies->GetPointData()->AddArray(big);
    CheckRoundTrip(proxies, 1, 1, "bigvalues_half");
    Imf::MultiPartInputFile f(OutputPath("roundtrip_bigvalues_half.pxi.exr").c_str());
    const int last = f.parts() - 1;
    const double scale = f.header(last).typedAttribute<Imf::DoubleAttribute>("pxi.scale").value();
    CHECK(scale == 1.0 / 16.0); // 1e6 / 16 = 62500 <= 65504 < 1e6 / 8
    CHECK(f.header(last).name() == "FarDepth");
  }

  // Half is about half the size of Float without compression.
  {
    vtkSmartPointer<vtkImageData> proxies = MakeProxies(vtkProxyImageGenerator::PERSPECTIVE, 64, 64);
    const std::string pf = OutputPath("size_float.pxi.exr"), ph = OutputPath("size_half.pxi.exr");
    CHECK(WriteBundle(proxies, pf, 0, 0));
    CHECK(WriteBundle(proxies, ph, 1, 0));
    const double sf = static_cast<double>(FileBytes(pf).size());
    const double sh = static_cast<double>(FileBytes(ph).size());
    // Float bytes of the pixels: Depth 2, Attenuation 16, Opacity, Reference 4 and the array in
    // volume units; the rest (< 32 KiB) is headers: field data, chunk tables, checksums.
    const double payload = 64.0 * 64 * (2 + 16 + 1 + 4 + 1) * 4;
    std::cout << "Float " << sf << " bytes, Half " << sh << " bytes, pixels " << payload << std::endl;
    CHECK(sf > payload && sf < payload + 32768);
    CHECK(sh > payload / 2 && sh < payload / 2 + 32768);
  }
  return testing::Finish("TestBundleRoundTrip");
}

int main(int argc, char* argv[])
{
  return TestBundleRoundTrip(argc, argv);
}
