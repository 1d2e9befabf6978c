/**
 * Damaged bundles are detected (OpenEXR has no checksum of its own):
 * 1. 40 times (fixed seed) 1 to 64 random bits of a small bundle are flipped; every damaged file
 *    must be refused with a message that names a part or attribute (or says the file is damaged)
 *    and an empty output, or read back exactly the values of the undamaged bundle;
 * 2. a bundle without checksums (as written before them) still reads, with a warning;
 * 3. the cost of the verification against the read time (a table, Documentation/storage.md).
 */
#include "BundleTestHelpers.h"

#include <ImfStringAttribute.h>
#include <ImfStringVectorAttribute.h>

#include <algorithm>
#include <chrono>
#include <random>

using namespace testing;

namespace
{
bool SameValues(vtkImageData* a, vtkImageData* b)
{
  if (a->GetNumberOfPoints() != b->GetNumberOfPoints() ||
    a->GetPointData()->GetNumberOfArrays() != b->GetPointData()->GetNumberOfArrays() ||
    a->GetFieldData()->GetNumberOfArrays() != b->GetFieldData()->GetNumberOfArrays())
  {
    return false;
  }
  for (int i = 0; i < a->GetPointData()->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* x = a->GetPointData()->GetArray(i);
    vtkDataArray* y = b->GetPointData()->GetArray(x->GetName());
    if (!y || x->GetNumberOfValues() != y->GetNumberOfValues())
    {
      return false;
    }
    auto* fx = vtkFloatArray::SafeDownCast(x);
    auto* fy = vtkFloatArray::SafeDownCast(y);
    if (!fx || !fy ||
      std::memcmp(fx->GetPointer(0), fy->GetPointer(0), sizeof(float) * fx->GetNumberOfValues()))
    {
      return false;
    }
  }
  for (int i = 0; i < a->GetFieldData()->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* x = a->GetFieldData()->GetAbstractArray(i);
    vtkAbstractArray* y = b->GetFieldData()->GetAbstractArray(i);
    if (std::strcmp(x->GetName(), y->GetName()) || x->GetNumberOfValues() != y->GetNumberOfValues())
    {
      return false;
    }
    for (vtkIdType v = 0; v < x->GetNumberOfValues(); ++v)
    {
      if (!(x->GetVariantValue(v) == y->GetVariantValue(v)))
      {
        return false;
      }
    }
  }
  return true;
}

/// Reads with the observer on the reader only (its message, not the executive's summary).
vtkSmartPointer<vtkImageData> ReadWatched(const std::string& path, bool& ok, MessageObserver* obs)
{
  vtkNew<vtkProxyImageBundleReader> r;
  obs->Watch(r);
  r->SetFileName(path.c_str());
  ok = r->GetExecutive()->Update() != 0;
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->ShallowCopy(r->GetOutput());
  return out;
}

bool NamesWhat(const std::string& message)
{
  for (const char* key : { "part '", "attribute '", "array '", "pxi.", "damaged", "not an image",
         "not a proxy image bundle" })
  {
    if (message.find(key) != std::string::npos)
    {
      return true;
    }
  }
  return false;
}

void BitFlips()
{
  vtkSmartPointer<vtkImageData> proxies = MakeProxies(vtkProxyImageGenerator::PERSPECTIVE, 12, 10);
  std::mt19937 rng(20240611u);
  int refused = 0, identical = 0, bad = 0;
  for (int run = 0; run < 40; ++run)
  {
    const int precision = run % 2, compression = (run / 2) % 3; // Float/Half x None/ZIP/PIZ
    const std::string good = OutputPath("checksum_good.pxi.exr");
    CHECK(WriteBundle(proxies, good, precision, compression));
    bool ok = false;
    vtkSmartPointer<vtkImageData> reference = ReadBundle(good, ok);
    CHECK(ok);
    std::vector<char> bytes = FileBytes(good);
    const int flips = std::uniform_int_distribution<int>(1, 64)(rng);
    for (int f = 0; f < flips; ++f)
    {
      const std::size_t bit = std::uniform_int_distribution<std::size_t>(0, bytes.size() * 8 - 1)(rng);
      bytes[bit / 8] = static_cast<char>(bytes[bit / 8] ^ (1 << (bit % 8)));
    }
    const std::string damaged = OutputPath("checksum_damaged.pxi.exr");
    WriteBytes(damaged, bytes);
    vtkNew<MessageObserver> obs;
    vtkSmartPointer<vtkImageData> out = ReadWatched(damaged, ok, obs);
    if (ok && obs->Errors == 0)
    {
      const bool same = SameValues(reference, out);
      identical += same ? 1 : 0;
      bad += same ? 0 : 1;
      if (!same)
      {
        std::cerr << "run " << run << ": " << flips << " flipped bits read back different values"
                  << std::endl;
      }
    }
    else
    {
      const bool named = NamesWhat(obs->LastError) && IsEmpty(out);
      refused += named ? 1 : 0;
      bad += named ? 0 : 1;
      const std::size_t at = obs->LastError.find("Cannot read");
      std::cout << "run " << run << " (" << flips << " bits): refused: "
                << obs->LastError.substr(at == std::string::npos ? 0 : at, 160) << std::endl;
    }
  }
  std::cout << "bit flips: " << refused << " refused, " << identical << " identical, " << bad
            << " accepted with other values or unnamed" << std::endl;
  CHECK(bad == 0);
  CHECK(refused + identical == 40);
}

void OldBundle()
{
  vtkSmartPointer<vtkImageData> proxies = MakeProxies(vtkProxyImageGenerator::ORTHOGRAPHIC, 16, 12);
  const std::string path = OutputPath("checksum_old.pxi.exr");
  CHECK(WriteBundle(proxies, path, 0, 1));
  bool ok = false;
  vtkSmartPointer<vtkImageData> reference = ReadBundle(path, ok);
  std::vector<ExrPart> parts = ReadExrParts(path);
  for (auto& p : parts)
  {
    CHECK(p.Header.find("pxi.checksum.pixels") != p.Header.end());
    p.Header.erase("pxi.checksum.pixels");
    p.Header.erase("pxi.checksum.attributes");
  }
  const std::string old = OutputPath("checksum_old_stripped.pxi.exr");
  WriteExrParts(old, parts);
  vtkNew<MessageObserver> obs;
  vtkSmartPointer<vtkImageData> out = ReadWatched(old, ok, obs);
  CHECK(ok && obs->Errors == 0);
  CHECK(obs->Warnings >= 1 && obs->LastWarning.find("no checksums") != std::string::npos);
  CHECK(SameValues(reference, out));
  std::cout << "old bundle: " << obs->LastWarning.substr(obs->LastWarning.find("the bundle"))
            << std::endl;
  // A bundle whose checksums were removed from one part only is damaged.
  parts = ReadExrParts(path);
  parts[1].Header.erase("pxi.checksum.pixels");
  parts[1].Header.erase("pxi.checksum.attributes");
  WriteExrParts(old, parts);
  obs->Clear();
  out = ReadWatched(old, ok, obs);
  CHECK(!ok && obs->LastError.find("checksum") != std::string::npos && IsEmpty(out));
}

double MedianReadMs(const std::string& path, bool verify)
{
  std::vector<double> t;
  for (int r = 0; r < 9; ++r)
  {
    vtkNew<vtkProxyImageBundleReader> reader;
    reader->SetFileName(path.c_str());
    reader->SetVerifyChecksums(verify);
    const auto t0 = std::chrono::steady_clock::now();
    reader->Update();
    t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

void Cost()
{
  std::cout << "| image | precision | compression | MB | read, verified (ms) | read, not verified "
               "(ms) | checksum share |\n|---|---|---|---|---|---|---|\n";
  for (int size : { 128, 512 })
  {
    vtkSmartPointer<vtkImageData> proxies =
      MakeProxies(vtkProxyImageGenerator::PERSPECTIVE, size, size);
    for (int precision : { 0, 1 })
    {
      for (int compression : { 0, 1 })
      {
        const std::string path = OutputPath("checksum_cost.pxi.exr");
        CHECK(WriteBundle(proxies, path, precision, compression));
        const double mb = FileBytes(path).size() / 1048576.0;
        const double on = MedianReadMs(path, true), off = MedianReadMs(path, false);
        std::printf("| %dx%d | %s | %s | %.2f | %.2f | %.2f | %.1f%% |\n", size, size,
          precision ? "Half" : "Float", compression ? "ZIP" : "None", mb, on, off,
          100.0 * (on - off) / on);
      }
    }
  }
}
}

int main()
{
  BitFlips();
  OldBundle();
  Cost();
  return testing::Finish("TestBundleChecksums");
}
