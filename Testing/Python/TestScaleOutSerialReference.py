"""Serial references of the scale-out tests (issue 7): runs every case of scaleout_cases.py in
serial pvpython and saves its arrays to <test output>/scaleout/<case>.npz. Also writes the MNI152
.pvti (4 pieces) the distributed tests read. The MPI tests (TestMPIScaleOut*) require this one
(ctest fixture)."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import proxyimages_testing as pt  # noqa: E402
import scaleout_cases as sc  # noqa: E402

from paraview.simple import *  # noqa: E402,F401,F403

pt.load_plugin(globals())
sc.NS = globals()
sc.write_mni_pvti()
for name, build in sc.cases():
    gen = build()
    data, arrays, field = sc.arrays_of(gen, distributed=False)
    assert arrays, "case %s: no arrays" % name
    assert not any(k.endswith("PiecePixels") for k in field), "a serial run must not compose pieces"
    for k, v in arrays.items():
        assert np.all(np.isfinite(v)), "case %s: non-finite %s" % (name, k)
    np.savez(os.path.join(sc.ref_dir(), name + ".npz"),
             **{"point_" + k: v for k, v in arrays.items()},
             **{"field_" + k: v for k, v in field.items()})
    print("reference %-24s %s" % (name, ", ".join("%s%s" % (k, v.shape) for k, v in arrays.items())))
print("OK")
