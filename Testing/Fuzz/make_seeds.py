"""Writes the fuzzer's committed seed corpus (Testing/Fuzz/corpus): tiny proxy bundles, so that
libFuzzer's mutations run at hundreds of executions per second instead of a few.

    xvfb-run -a pvpython Testing/Fuzz/make_seeds.py build/lib/ProxyImages/ProxyImages.so Testing/Fuzz/corpus

Every camera model, both precisions, every compression, one and two depth layers, with and
without the colour model's arrays' neighbours (Reference, the volume's scalars), all at 8 x 6
pixels with 2 intervals: a few kilobytes each, mostly headers and checksums; and two camera-set
bundles (format version 2).
"""
import os
import sys

from paraview.simple import *  # noqa: F401,F403

plugin, out = sys.argv[1], sys.argv[2]
LoadPlugin(plugin, remote=False, ns=globals())
os.makedirs(out, exist_ok=True)
vol = ProxyAnalyticVolume(Shape="Nested Shells", Dimensions=[12, 12, 12])
cases = [
    # camera, isovalues, precision, compression
    ("Perspective", [0.6], "Half", "None"),
    ("Perspective", [0.6, 0.85], "Float", "ZIP"),
    ("Orthographic", [0.6], "Float", "None"),
    ("Orthographic", [0.6, 0.85], "Half", "PIZ"),
    ("Volume Distortion", [0.6], "Half", "DWAA"),
    ("Volume Distortion", [0.6, 0.85], "Half", "ZIP"),
    ("Volume Distortion", [0.6], "Float", "PIZ"),
    ("Perspective", [0.85], "Float", "DWAA"),
]
for i, (camera, iso, precision, compression) in enumerate(cases):
    proxies = ProxyImages(Input=vol)
    proxies.CameraModel = camera
    proxies.ImageSize = [8, 6]
    proxies.IsoValues = iso
    proxies.NumberOfIntervals = 2
    proxies.UpdatePipeline()
    name = "seed%d_%s_%s_%s.pxi.exr" % (i, camera.split()[0].lower(), precision.lower(), compression)
    path = os.path.join(out, name)
    SaveData(path, proxy=proxies, Precision=precision, Compression=compression)
    print(name, os.path.getsize(path))
    Delete(proxies)
# Camera sets (format version 2): a Ring of 2 and a Sphere of 3, one per precision.
for i, (kind, n, precision) in enumerate((("Ring", 2, "Float"), ("Sphere", 3, "Half"))):
    proxies = ProxyImages(Input=vol, ImageSize=[8, 6], IsoValues=[0.6], NumberOfIntervals=2)
    proxies.CameraSet = kind
    proxies.NumberOfViews = n
    proxies.UpdatePipeline()
    name = "seedset%d_%s%d_%s_ZIP.pxi.exr" % (i, kind.lower(), n, precision.lower())
    path = os.path.join(out, name)
    SaveData(path, proxy=proxies, Precision=precision, Compression="ZIP")
    print(name, os.path.getsize(path))
    Delete(proxies)
