"""Accuracy that storage costs the colour model's predictions (issue 5's storage table, the
prediction column): a colour model fitted on MNI152 is written with the proxies in every
precision and compression of the bundle, read back, and used to predict an unseen opacity map.

Prints, per precision/compression: the file size, PSNR of the prediction from the read-back
bundle against the prediction from the exact Float bundle (what storage loses), and PSNR of
both against the ground truth (the generator run with the unseen map). PSNR through OpenImageIO
(ImageBufAlgo.compare). A benchmark (tables), not a test.

    PROXYIMAGES_PLUGIN=build/lib/ProxyImages/ProxyImages.so PROXYIMAGES_DATA=build/data \\
      scripts/xvfb-exec.sh pvpython Testing/Benchmarks/bench_storage_prediction.py --size 256
"""
import argparse
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(SOURCE, "Testing", "Python"))
sys.path.insert(0, os.path.join(SOURCE, "Python"))
os.environ.setdefault("PROXYIMAGES_SOURCE", SOURCE)

import colour_model_testing as cmt  # noqa: E402
import proxyimages_testing as pit  # noqa: E402
from paraview.simple import OpenDataFile, SaveData, Delete  # noqa: E402

PRECISIONS = ["Float", "Half"]
COMPRESSIONS = ["None", "ZIP", "PIZ", "DWAA"]


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--size", type=int, default=256)
    p.add_argument("--clusters", type=int, default=24)
    p.add_argument("--out", default=os.environ.get("PROXYIMAGES_BENCH_OUT",
                                                   os.path.join(SOURCE, "build", "benchmarks")))
    args = p.parse_args()
    os.makedirs(args.out, exist_ok=True)
    ns = cmt.load_plugin()

    src, rng, cam = cmt.make_volume("MNI152")
    train = [cmt.generate(src, "MNI152", t, rng, cam, args.size) for t in (0.0, 0.5, 1.0)]
    model = ns["ColorModel"](Input=train, NumberOfClusters=args.clusters)
    model.UpdatePipeline()
    unseen = 0.75
    truth = cmt.reference(cmt.generate(src, "MNI152", unseen, rng, cam, args.size))

    def predict_from(path):
        reader = OpenDataFile(path)
        reader.UpdatePipeline()
        predicted = cmt.predict(reader, "MNI152", unseen, rng)[0]
        Delete(reader)
        return predicted

    results = []
    for prec in PRECISIONS:
        for comp in COMPRESSIONS:
            path = os.path.join(args.out, "mni152_model_%s_%s.pxi.exr" % (prec, comp))
            SaveData(path, proxy=model, Precision=prec, Compression=comp)
            results.append((prec, comp, os.path.getsize(path), predict_from(path)))
    exact = results[0][3]

    print("# Colour-model predictions from stored bundles (MNI152, %d x %d, K = %d, 3 training maps,"
          " unseen map t = %.2f)" % (args.size, args.size, args.clusters, unseen))
    print()
    print("| precision | compression | file | prediction PSNR vs Float bundle (dB) | prediction PSNR vs truth (dB) |")
    print("|---|---|---|---|---|")
    for prec, comp, size, predicted in results:
        vs_exact = pit.psnr(predicted[..., :3], exact[..., :3], peak=1.0)
        vs_truth = pit.psnr(predicted[..., :3], truth[..., :3], peak=1.0)
        print("| %s | %s | %.2f MiB | %s | %.2f |" % (
            prec, comp, size / 2.0 ** 20, "exact" if vs_exact == float("inf") else "%.1f" % vs_exact,
            vs_truth))


if __name__ == "__main__":
    main()
