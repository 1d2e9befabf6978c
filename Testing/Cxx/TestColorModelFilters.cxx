/**
 * The colour-model filters on real proxies (Nested Shells, 64^3, 64x64 pixels, L = 8):
 * - Color Model on two training maps, then Predict Colors with the first training map
 *   reproduces that map's Reference (PSNR >= 40 dB), the second (>= 29 dB) and an unseen
 *   half-way map (>= 26 dB; measured 32.2 and 28.9);
 * - the output is the first input's proxies (same Attenuation array) plus the model;
 * - the model written to a proxy bundle (EXR) and read back predicts bit-identically;
 * - clear errors (and an empty output, no crash): inputs from different cameras, different
 *   interval edges, a NaN or out-of-[0,1] training colour, no Reference, prediction on
 *   proxies without a model.
 */
#include "ImageMetrics.h"
#include "TestHelpers.h"
#include "VtkTestHelpers.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkProxyAnalyticVolume.h"
#include "vtkProxyColorModel.h"
#include "vtkProxyImageBundleReader.h"
#include "vtkProxyImageBundleWriter.h"
#include "vtkProxyImageGenerator.h"
#include "vtkProxyPredictColors.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <cstdlib>
#include <string>

namespace
{
vtkSmartPointer<vtkPiecewiseFunction> Map(double outer, double inner)
{
  auto f = vtkSmartPointer<vtkPiecewiseFunction>::New();
  for (int i = 0; i <= 32; ++i)
  {
    const double x = i / 32.0;
    const double y = 0.004 + outer * std::exp(-std::pow((x - 0.9) / 0.06, 2)) +
      inner * std::exp(-std::pow((x - 0.75) / 0.06, 2));
    f->AddPoint(x, y);
  }
  return f;
}

vtkSmartPointer<vtkImageData> Generate(vtkProxyAnalyticVolume* vol, vtkPiecewiseFunction* map,
  int L = 8, double dx = 0.0)
{
  vtkNew<vtkColorTransferFunction> lut;
  lut->AddRGBPoint(0.0, 0.2, 0.3, 0.8);
  lut->AddRGBPoint(0.5, 0.9, 0.9, 0.3);
  lut->AddRGBPoint(1.0, 0.8, 0.1, 0.1);
  vtkNew<vtkProxyImageGenerator> gen;
  gen->SetInputConnection(vol->GetOutputPort());
  gen->SetImageSize(64, 64);
  gen->SetNumberOfIntervals(L);
  gen->SetIntervalRange(0.0, 1.0);
  gen->SetScalarOpacityFunction(map);
  gen->SetColorTransferFunction(lut);
  gen->SetCameraPosition(31.5 + 40.0 + dx, -120.0, 60.0);
  gen->SetCameraFocalPoint(31.5, 31.5, 31.5);
  gen->SetCameraViewUp(0, 0, 1);
  gen->Update();
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->DeepCopy(gen->GetOutput());
  return out;
}

double Psnr(vtkFloatArray* a, vtkFloatArray* b)
{
  return testing::Psnr(a, b, 3);
}

vtkFloatArray* Arr(vtkImageData* img, const char* name)
{
  return vtkFloatArray::SafeDownCast(img->GetPointData()->GetArray(name));
}

bool TrainFails(vtkImageData* a, vtkImageData* b, const char* expect)
{
  vtkNew<vtkProxyColorModel> cm;
  vtkNew<testing::MessageObserver> obs;
  obs->Watch(cm);
  obs->Watch(cm->GetExecutive());
  cm->AddInputData(a);
  if (b)
  {
    cm->AddInputData(b);
  }
  cm->Update();
  std::cout << "expected error: " << obs->LastError << std::endl;
  const bool found = obs->LastError.find(expect) != std::string::npos;
  return obs->Errors > 0 && found && cm->GetOutput()->GetNumberOfPoints() == 0;
}
}

int main()
{
  vtkNew<vtkProxyAnalyticVolume> vol;
  vol->SetShape(1); // nested shells
  vol->SetDimensions(64, 64, 64);
  auto m0 = Map(0.25, 0.0);
  auto m1 = Map(0.0, 0.25);
  auto mHalf = Map(0.125, 0.125);
  auto p0 = Generate(vol, m0);
  auto p1 = Generate(vol, m1);
  auto pHalf = Generate(vol, mHalf);

  vtkNew<vtkProxyColorModel> cm;
  cm->AddInputData(p0);
  cm->AddInputData(p1);
  cm->SetNumberOfClusters(8);
  cm->Update();
  vtkImageData* model = cm->GetOutput();
  CHECK(model->GetNumberOfPoints() == p0->GetNumberOfPoints());
  CHECK(model->GetPointData()->GetArray("Attenuation") == p0->GetPointData()->GetArray("Attenuation"));
  CHECK(model->GetFieldData()->GetArray("ColorModel") != nullptr);
  CHECK(p0->GetFieldData()->GetArray("ColorModel") == nullptr); // input untouched
  std::cout << "fitted " << cm->GetFittedClusters() << " clusters in " << cm->GetFitSeconds() << " s"
            << std::endl;
  CHECK(cm->GetFittedClusters() == 8);

  vtkNew<vtkProxyPredictColors> pc;
  pc->SetInputConnection(cm->GetOutputPort());
  pc->SetScalarOpacityFunction(m0);
  pc->Update();
  const double psnr0 = Psnr(Arr(pc->GetOutput(), "Predicted"), Arr(p0, "Reference"));
  pc->SetScalarOpacityFunction(m1);
  pc->Update();
  const double psnr1 = Psnr(Arr(pc->GetOutput(), "Predicted"), Arr(p1, "Reference"));
  pc->SetScalarOpacityFunction(mHalf);
  pc->Update();
  const double psnrHalf = Psnr(Arr(pc->GetOutput(), "Predicted"), Arr(pHalf, "Reference"));
  std::cout << "PSNR training map 0: " << psnr0 << " dB, training map 1: " << psnr1
            << " dB, unseen half-way map: " << psnrHalf << " dB, clamped "
            << pc->GetClampedFraction() << std::endl;
  CHECK(psnr0 >= 40.0);
  // Measured 32.2 and 28.9 dB (map 1 reveals the core, at the 0.004 floor in map 0: a 60x
  // extinction change); floors with 3 dB margin.
  CHECK(psnr1 >= 29.0);
  CHECK(psnrHalf >= 26.0);
  CHECK(pc->GetClampedFraction() >= 0.0 && pc->GetClampedFraction() <= 1.0);
  CHECK(pc->GetOutput()->GetFieldData()->GetArray("PredictionClampedFraction") != nullptr);

  // ---- bundle round trip -------------------------------------------------------------------
  {
    const char* dir = std::getenv("PROXYIMAGES_TEST_OUTPUT");
    const std::string path = std::string(dir ? dir : ".") + "/colour-model.pxi.exr";
    vtkNew<vtkProxyImageBundleWriter> w;
    w->SetInputData(model);
    w->SetFileName(path.c_str());
    CHECK(w->Write() == 1);
    vtkNew<vtkProxyImageBundleReader> r;
    r->SetFileName(path.c_str());
    r->Update();
    CHECK(r->GetOutput()->GetFieldData()->GetArray("ColorModel") != nullptr);
    vtkNew<vtkProxyPredictColors> pr;
    pr->SetInputConnection(r->GetOutputPort());
    pr->SetScalarOpacityFunction(mHalf);
    pr->Update();
    vtkFloatArray* a = Arr(pr->GetOutput(), "Predicted");
    vtkFloatArray* b = Arr(pc->GetOutput(), "Predicted");
    CHECK(a && b && a->GetNumberOfValues() == b->GetNumberOfValues());
    double maxDiff = 0.0;
    for (vtkIdType i = 0; a && b && i < a->GetNumberOfValues(); ++i)
    {
      maxDiff = std::max(maxDiff, std::fabs(double(a->GetValue(i)) - b->GetValue(i)));
    }
    std::cout << "bundle round trip: max prediction difference " << maxDiff << std::endl;
    CHECK(maxDiff == 0.0);
  }

  // ---- the model form (issue 12): recorded, saved, and not needed to predict ----------------
  {
    vtkDataArray* form = model->GetFieldData()->GetArray("ColorModelForm");
    vtkDataArray* shrink = model->GetFieldData()->GetArray("ColorModelShrinkage");
    CHECK(form && form->GetComponent(0, 0) == vtkProxyColorModel::RESIDUAL);
    CHECK(shrink && shrink->GetComponent(0, 0) == cm->GetShrinkage());
    // A model saved before the form existed (no ColorModelForm / ColorModelShrinkage) predicts
    // the same: the packed form is the same for both forms.
    vtkNew<vtkImageData> old;
    old->ShallowCopy(model);
    vtkNew<vtkFieldData> fd;
    fd->DeepCopy(model->GetFieldData());
    fd->RemoveArray("ColorModelForm");
    fd->RemoveArray("ColorModelShrinkage");
    old->SetFieldData(fd);
    vtkNew<vtkProxyPredictColors> po;
    po->SetInputData(old);
    po->SetScalarOpacityFunction(mHalf);
    po->Update();
    vtkFloatArray* a = Arr(po->GetOutput(), "Predicted");
    vtkFloatArray* b = Arr(pc->GetOutput(), "Predicted");
    double maxDiff = 0.0;
    for (vtkIdType i = 0; a && b && i < a->GetNumberOfValues(); ++i)
    {
      maxDiff = std::max(maxDiff, std::fabs(double(a->GetValue(i)) - b->GetValue(i)));
    }
    CHECK(a && b && maxDiff == 0.0);
    // The paper's form stays available, is recorded, and is another model.
    vtkNew<vtkProxyColorModel> paper;
    paper->AddInputData(p0);
    paper->AddInputData(p1);
    paper->SetNumberOfClusters(8);
    paper->SetModelForm(vtkProxyColorModel::PAPER);
    paper->Update();
    vtkDataArray* pf = paper->GetOutput()->GetFieldData()->GetArray("ColorModelForm");
    CHECK(pf && pf->GetComponent(0, 0) == vtkProxyColorModel::PAPER);
    vtkNew<vtkProxyPredictColors> pp;
    pp->SetInputConnection(paper->GetOutputPort());
    pp->SetScalarOpacityFunction(mHalf);
    pp->Update();
    const double psnrPaper = Psnr(Arr(pp->GetOutput(), "Predicted"), Arr(pHalf, "Reference"));
    std::cout << "unseen half-way map: residual " << psnrHalf << " dB, paper " << psnrPaper << " dB"
              << std::endl;
    CHECK(psnrPaper >= 20.0 && psnrPaper != psnrHalf);
    // Validated K: recorded with a held-out PSNR per candidate, K among them.
    vtkNew<vtkProxyColorModel> val;
    val->AddInputData(p0);
    val->AddInputData(p1);
    val->AddInputData(pHalf);
    val->SetNumberOfClusters(8);
    val->ValidateClustersOn();
    val->Update();
    vtkDataArray* v = val->GetOutput()->GetFieldData()->GetArray("ColorModelValidation");
    CHECK(v && v->GetNumberOfComponents() == 2 && v->GetNumberOfTuples() == 4); // K = 1, 2, 4, 8
    bool found = false;
    for (vtkIdType i = 0; v && i < v->GetNumberOfTuples(); ++i)
    {
      CHECK(std::isfinite(v->GetComponent(i, 1)));
      found = found || static_cast<int>(v->GetComponent(i, 0)) == val->GetFittedClusters();
      std::cout << "validation K = " << v->GetComponent(i, 0) << ": held-out " << v->GetComponent(i, 1)
                << " dB" << std::endl;
    }
    CHECK(found);
  }

  // ---- errors ------------------------------------------------------------------------------
  auto moved = Generate(vol, m1, 8, 5.0);
  CHECK(TrainFails(p0, moved, "CameraPosition"));
  auto otherL = Generate(vol, m1, 6);
  CHECK(TrainFails(p0, otherL, "IntervalEdges"));
  {
    auto bad = vtkSmartPointer<vtkImageData>::New();
    bad->DeepCopy(p1);
    vtkFloatArray* ref = Arr(bad, "Reference");
    ref->SetComponent(100, 1, std::nan(""));
    CHECK(TrainFails(p0, bad, "outside [0, 1]"));
    ref->SetComponent(100, 1, 1.25);
    CHECK(TrainFails(bad, nullptr, "outside [0, 1]"));
    bad->GetPointData()->RemoveArray("Reference");
    CHECK(TrainFails(p0, bad, "Reference"));
  }
  {
    vtkNew<vtkProxyPredictColors> none;
    vtkNew<testing::MessageObserver> obs;
    obs->Watch(none);
    obs->Watch(none->GetExecutive());
    none->SetInputData(p0);
    none->Update();
    CHECK(obs->Errors > 0 && obs->LastError.find("no colour model") != std::string::npos);
    CHECK(none->GetOutput()->GetNumberOfPoints() == 0);
  }
  return testing::Finish("TestColorModelFilters");
}
