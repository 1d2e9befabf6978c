// Small C++ driver for profiling the Proxy Images generator on MNI152 (perf, callgrind, gprof)
// and for checking that an optimisation leaves the outputs unchanged (it dumps every output
// array as raw float32). Same camera, maps and isovalue as bench_generator.py.
//
// Build (against a build tree B, e.g. build-bench):
//   g++ -O2 -g -std=c++17 Testing/Benchmarks/profile_generator.cxx -o B/profile_generator \
//     -I/usr/include/paraview-5.11 -IFilters -IB/Filters -LB/lib/ProxyImages \
//     -Wl,-rpath,$PWD/B/lib/ProxyImages -lvtkProxyImagesFilters -lvtkIOImage-pv5.11 \
//     -lvtkCommonExecutionModel-pv5.11 -lvtkCommonDataModel-pv5.11 -lvtkCommonCore-pv5.11 \
//     -lvtkRenderingCore-pv5.11
// Run:
//   B/profile_generator B/data/mni_icbm152_t1_tal_nlin_sym_09a_converted.nii [size] [runs]
//     [all|depth|attenuation|reference] [dump-prefix]
// It prints the wall time of Update(), the traversal time and the number of samples.
#include "vtkProxyImageGenerator.h"

#include "vtkColorTransferFunction.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: %s volume.nii [size] [runs] [all|depth|attenuation|reference] "
                         "[dump-prefix]\n", argv[0]);
    return 1;
  }
  const int size = argc > 2 ? std::atoi(argv[2]) : 512;
  const int runs = argc > 3 ? std::atoi(argv[3]) : 3;
  const std::string which = argc > 4 ? argv[4] : "all";
  const std::string dump = argc > 5 ? argv[5] : "";

  vtkNew<vtkNIFTIImageReader> reader;
  reader->SetFileName(argv[1]);
  reader->Update();

  // The maps of bench_generator.py.
  vtkNew<vtkPiecewiseFunction> opacity;
  const double op[][2] = { { 0, 0 }, { 90, 0 }, { 130, 0.004 }, { 170, 0.008 }, { 200, 0.04 },
    { 255, 0.12 } };
  for (const auto& p : op)
  {
    opacity->AddPoint(p[0], p[1]);
  }
  vtkNew<vtkColorTransferFunction> color;
  const double rgb[][4] = { { 0, 0, 0, 0 }, { 90, 0.55, 0.15, 0.10 }, { 150, 0.95, 0.55, 0.30 },
    { 200, 0.85, 0.85, 0.75 }, { 255, 0.70, 0.85, 1.00 } };
  for (const auto& p : rgb)
  {
    color->AddRGBPoint(p[0], p[1], p[2], p[3]);
  }

  vtkNew<vtkProxyImageGenerator> gen;
  gen->SetInputConnection(reader->GetOutputPort());
  gen->SetCameraPosition(-139.1294451671442, 440.358334318833, 227.90055601545538);
  gen->SetCameraFocalPoint(98.0, 117.0, 77.0);
  gen->SetCameraViewUp(0, 0, 1);
  gen->SetCameraViewAngle(30);
  gen->SetImageSize(size, size);
  gen->SetNumberOfIsoValues(1);
  gen->SetIsoValue(0, 100.0);
  gen->SetNumberOfIntervals(16);
  gen->SetScalarOpacityFunction(opacity);
  gen->SetColorTransferFunction(color);
  gen->SetScalarOpacityUnitDistance(1.0);
  gen->SetGenerateDepth(which == "all" || which == "depth");
  gen->SetGenerateAttenuation(which == "all" || which == "attenuation");
  gen->SetGenerateReference(which == "all" || which == "reference");

  std::printf("SMP backend %s, %d threads\n", vtkSMPTools::GetBackend(),
    vtkSMPTools::GetEstimatedNumberOfThreads());
  std::vector<double> wall, trav;
  for (int r = 0; r < std::max(1, runs); ++r)
  {
    gen->Modified();
    const auto t0 = std::chrono::steady_clock::now();
    gen->Update();
    const auto t1 = std::chrono::steady_clock::now();
    wall.push_back(std::chrono::duration<double>(t1 - t0).count());
    trav.push_back(gen->GetTraversalSeconds());
    std::printf("run %d: Update %.4f s, traversal %.4f s, %lld samples\n", r, wall.back(),
      trav.back(), gen->GetNumberOfSamples());
  }
  std::sort(wall.begin(), wall.end());
  std::sort(trav.begin(), trav.end());
  std::printf("median: Update %.4f s, traversal %.4f s (size %d, %s)\n", wall[wall.size() / 2],
    trav[trav.size() / 2], size, which.c_str());

  if (!dump.empty())
  {
    vtkPointData* pd = gen->GetOutput()->GetPointData();
    for (int i = 0; i < pd->GetNumberOfArrays(); ++i)
    {
      vtkFloatArray* a = vtkFloatArray::SafeDownCast(pd->GetArray(i));
      if (!a)
      {
        continue;
      }
      const std::string name = dump + "_" + a->GetName() + ".f32";
      std::ofstream f(name, std::ios::binary);
      f.write(reinterpret_cast<const char*>(a->GetPointer(0)),
        sizeof(float) * a->GetNumberOfTuples() * a->GetNumberOfComponents());
      std::printf("wrote %s (%d components)\n", name.c_str(), a->GetNumberOfComponents());
    }
  }
  return 0;
}
