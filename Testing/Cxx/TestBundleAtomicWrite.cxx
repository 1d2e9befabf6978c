// Writing never replaces an existing bundle until the new one is complete. A good bundle is
// written; then a larger write to the same path fails halfway (the process's file-size limit
// is lowered with setrlimit(RLIMIT_FSIZE) so that write() fails with EFBIG in the middle of the
// pixel data). The writer must report the error, the existing file must be byte-for-byte
// unchanged and still read as the first bundle, and no temporary file may be left behind.
// Failures before any byte is written (NaN input, a missing directory) leave it intact too.
// Finally a successful rewrite replaces the file.
#include "BundleTestHelpers.h"

#include <csignal>
#include <dirent.h>
#include <sys/resource.h>

using namespace testing;

namespace
{
/// Names in the output directory that start with `prefix`.
std::vector<std::string> Leftovers(const std::string& prefix)
{
  std::vector<std::string> names;
  const std::string dir = OutputPath("");
  if (DIR* d = opendir(dir.c_str()))
  {
    while (dirent* e = readdir(d))
    {
      const std::string n = e->d_name;
      if (n.compare(0, prefix.size(), prefix) == 0 && n != prefix)
      {
        names.push_back(n);
      }
    }
    closedir(d);
  }
  return names;
}
}

int TestBundleAtomicWrite(int, char*[])
{
  const std::string name = "atomic.pxi.exr";
  const std::string path = OutputPath(name);
  std::remove(path.c_str());
  vtkSmartPointer<vtkImageData> small = MakeProxies(vtkProxyImageGenerator::PERSPECTIVE, 16, 12);
  vtkSmartPointer<vtkImageData> large = MakeProxies(vtkProxyImageGenerator::PERSPECTIVE, 160, 120);
  CHECK(WriteBundle(small, path, 0, vtkProxyImageBundleWriter::COMPRESSION_NONE));
  const std::vector<char> before = FileBytes(path);
  CHECK(before.size() > 1000);

  // 1. A write that fails halfway through the pixel data.
  {
    std::signal(SIGXFSZ, SIG_IGN);
    rlimit old{};
    getrlimit(RLIMIT_FSIZE, &old);
    rlimit lowered = old;
    lowered.rlim_cur = before.size() + 20000; // the large bundle needs ~2 MB
    CHECK(setrlimit(RLIMIT_FSIZE, &lowered) == 0);
    vtkNew<MessageObserver> obs;
    const bool ok = WriteBundle(large, path, 0, vtkProxyImageBundleWriter::COMPRESSION_NONE, obs);
    setrlimit(RLIMIT_FSIZE, &old);
    CHECK(!ok);
    CHECK(obs->Errors == 1);
    CHECK(obs->LastError.find("unchanged") != std::string::npos);
    std::cout << "halfway failure: " << obs->LastError.substr(obs->LastError.find("Writing")) << std::endl;
    CHECK(FileBytes(path) == before);
    CHECK(Leftovers(name).empty());
    bool readOk = false;
    vtkSmartPointer<vtkImageData> back = ReadBundle(path, readOk);
    CHECK(readOk);
    CHECK(back->GetNumberOfPoints() == 16 * 12);
  }

  // 2. Failures before writing: NaN input; a directory that does not exist.
  {
    vtkNew<vtkImageData> nan;
    nan->DeepCopy(large);
    vtkFloatArray::SafeDownCast(nan->GetPointData()->GetArray("Depth"))->SetComponent(3, 0, std::nanf(""));
    vtkNew<MessageObserver> obs;
    CHECK(!WriteBundle(nan, path, 1, 1, obs));
    CHECK(obs->Errors == 1);
    CHECK(FileBytes(path) == before);
    CHECK(!WriteBundle(small, OutputPath("no_such_dir/atomic.pxi.exr"), 0, 1, obs));
    CHECK(Leftovers(name).empty());
  }

  // 3. A good rewrite replaces the file.
  {
    CHECK(WriteBundle(large, path, 1, vtkProxyImageBundleWriter::COMPRESSION_ZIP));
    bool readOk = false;
    vtkSmartPointer<vtkImageData> back = ReadBundle(path, readOk);
    CHECK(readOk);
    CHECK(back->GetNumberOfPoints() == 160 * 120);
    CHECK(Leftovers(name).empty());
  }
  return testing::Finish("TestBundleAtomicWrite");
}

int main(int argc, char* argv[])
{
  return TestBundleAtomicWrite(argc, argv);
}
