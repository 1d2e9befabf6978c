"""Writes the MNI152 bundles of bench_synthesis.sh: perspective, the face camera of the
representation benchmarks, per proxy size (argv[2:], default 384 512) one bundle with two
isovalues (60, 90: mni152_N.pxi.exr) and one with one (60: mni152_N_1layer.pxi.exr), into
argv[1]. Run with pvpython (PROXYIMAGES_PLUGIN, PROXYIMAGES_DATA, PYTHONPATH as for
the tests)."""
import os
import sys

import proxyimages_testing as T
import representation_testing as R
from paraview.simple import *

R.setup(globals())
out = sys.argv[1]
sizes = [int(s) for s in sys.argv[2:]] or [384, 512]
os.makedirs(out, exist_ok=True)
image = T.read_mni152()
mni = T.producer_for(image, "MNI152")
centre, pos, up, size = R.mni152_face_camera(mni)
lut = GetColorTransferFunction("BenchSynthesis")
lut.RGBPoints = [0.0, 0.9, 0.7, 0.5, 255.0, 1.0, 1.0, 1.0]
pwf = GetOpacityTransferFunction("BenchSynthesis")
pwf.Points = [0.0, 0.0, 0.5, 0.0, 59.0, 0.0, 0.5, 0.0, 70.0, 0.3, 0.5, 0.0, 255.0, 0.6, 0.5, 0.0]
for n, iso, suffix in [(n, iso, suffix) for n in sizes
                       for iso, suffix in (([60.0, 90.0], ""), ([60.0], "_1layer"))]:
    gen = ProxyImages(Input=mni, CameraModel="Perspective", IsoValues=iso, ImageSize=[n, n],
                      ColorTransferFunction=lut, ScalarOpacityFunction=pwf,
                      Scalars=["POINTS", mni.PointData.keys()[0]], ScalarOpacityUnitDistance=1.0)
    R.generator_camera(gen, pos, centre, up)
    gen.UpdatePipeline()
    path = os.path.join(out, "mni152_%d%s.pxi.exr" % (n, suffix))
    SaveData(path, proxy=gen, Precision="Float", Compression="ZIP")
    print(path)
    Delete(gen)
sys.stdout.flush()
os._exit(0)
