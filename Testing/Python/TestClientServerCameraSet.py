"""A camera set over client-server (issue 11 item 3): a pvpython client connects to its own
`mpiexec -np 2 pvserver` on a free loopback port (a loopback-only network namespace, as
TestClientServerProxies.py); the server generates a camera set (a Ring of 4 views with depth
segments) from a distributed volume (the Wavelet source, 2 pieces), the set travels to the
client as one multiblock, and the Proxy Image representation draws it there.

Asserts:
- the set reaches the client whole: 4 blocks "View i", each the full image, both server ranks
  contributing to each view (PiecePixels), and its arrays equal a serial (builtin session)
  run's (colours 1e-5, depths 1e-4, the same pixels hit);
- the client's pictures (client rendering), between two views (both merged) in Reference colouring (segment
  synthesis) and in Layers colouring (set layers), and at a stored camera, equal the builtin
  session's of the serial set: PSNR >= the floor (measured values printed), and the display
  chose the same views (LastNearestView, LastNumberOfChosenViews);
- the same cases rendered by the server (RemoteRenderThreshold 0) on 2 ranks (composited by IceT
  by depth) and on 1 rank (a second pvserver, no IceT): the view reports server rendering and
  the pictures equal the builtin session's (PSNR >= FLOOR_DB).
The server is always stopped (try/finally on its process group).
"""
import os
import signal
import socket
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import proxyimages_testing as pt  # noqa: E402
import representation_testing as rt  # noqa: E402
from client_server_testing import (connect, free_port, listen_addresses, one_rank_session,  # noqa: E402
                                   private_network,
                                   render_on, server_rendered, start_server, stop_server)

W, H = 64, 56
CAM = dict(pos=(110.0, -80.0, 150.0), fp=(0.0, 0.0, 0.0), up=(0.0, 1.0, 0.0), angle=40.0)
VIEWS = 4
# (label, azimuth from the generating camera, display properties)
CASES = [("reference halfway", 45.0, {"ProxyColoring": "Reference", "SegmentSteps": 96}),
         ("reference at view 1", 90.0, {"ProxyColoring": "Reference", "SegmentSteps": 96}),
         ("layers 30 deg", 30.0, {"ProxyColoring": "Layers", "LayerOpacities": [0.6, 1.0]})]
# Floor: measured (llvmpipe, 64x56, 2026-12-17) identical pixels in every case (inf dB), the
# client's and the server's rendering alike; the floor allows a driver's rounding.
FLOOR_DB = 50.0


def build(ns):
    """The pipeline, the same in both sessions: Wavelet 64^3 -> Proxy Images, Ring of 4."""
    Wavelet, ProxyImages = ns["Wavelet"], ns["ProxyImages"]
    src = Wavelet(WholeExtent=[-32, 31, -32, 31, -32, 31])
    gen = ProxyImages(Input=src, ImageSize=[W, H], IsoValues=[150.0, 220.0], NumberOfIntervals=10,
                      ScalarOpacityUnitDistance=8.0)
    gen.CameraModel = "Perspective"
    gen.CameraPosition = [p / 2.0 for p in CAM["pos"]]
    gen.CameraFocalPoint = list(CAM["fp"])
    gen.CameraViewUp = list(CAM["up"])
    gen.CameraViewAngle = CAM["angle"]
    gen.CameraSet = "Ring"
    gen.NumberOfViews = VIEWS
    gen.DepthSegments = "Interval Runs"
    gen.MaximumSegments = 8
    return src, gen


def view_arrays(data):
    """Per block: its name and {array name: (h, w, c) array}."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkCommonDataModel import vtkMultiBlockDataSet

    out = []
    for b in range(data.GetNumberOfBlocks()):
        img = data.GetBlock(b)
        w, h, _ = img.GetDimensions()
        pd = img.GetPointData()
        arrays = {}
        for i in range(pd.GetNumberOfArrays()):
            a = pd.GetArray(i)
            arrays[a.GetName()] = vtk_to_numpy(a).reshape(h, w, a.GetNumberOfComponents()).copy()
        out.append((data.GetMetaData(b).Get(vtkMultiBlockDataSet.NAME()), img, arrays))
    return out


def render_cases(gen, server=False):
    """The pictures of CASES and the views the display chose in each; `server`: rendered by the
    server (checked), the client gets the pictures."""
    from paraview.simple import Render

    if server:
        render_on("server")
    view = rt.make_view(W, H)
    d = rt.show_proxy(gen, view)
    d.RotationErrorThreshold = 1.0  # no warning text in the picture
    out = {}
    for label, az, props in CASES:
        for k, v in props.items():
            setattr(d, k, v)
        pos = rt.rotate_about([p / 2.0 for p in CAM["pos"]], CAM["fp"], CAM["up"], az)
        rt.set_camera(view, pos, CAM["fp"], CAM["up"], angle=CAM["angle"])
        Render(view)
        img = pt.capture_view(view)
        if server:
            pt.check(server_rendered(view), "%s: the server rendered the view" % label)
        d.UpdatePropertyInformation()
        chosen = (int(d.GetPropertyValue("LastNearestView")),
                  int(d.GetPropertyValue("LastNumberOfChosenViews")))
        out[label] = (img, chosen)
    if server:
        render_on("client")
    return out


def rank_zero(data):
    """Fetch from 2 ranks groups their outputs (a block per rank, vtkReductionFilter): the set is
    on rank 0, rank 1's views are empty (the composed proxies live on rank 0, as for a single
    view). Returns rank 0's set after checking that."""
    first = data.GetBlock(0) if data.GetNumberOfBlocks() == 2 else None
    pt.check(first is not None and first.IsA("vtkMultiBlockDataSet"),
             "Fetch gives a block per server rank (%d blocks)" % data.GetNumberOfBlocks())
    other = data.GetBlock(1)
    pt.check(other.GetNumberOfPoints() == 0,
             "rank 1 holds no proxies (%d points): the set is composed on rank 0"
             % other.GetNumberOfPoints())
    return first


def check_set(data, label):
    pt.check(data.IsA("vtkMultiBlockDataSet") and data.GetNumberOfBlocks() == VIEWS,
             "%s: the set is one multiblock of %d views (%s, %d blocks)"
             % (label, VIEWS, data.GetClassName(), data.GetNumberOfBlocks()))
    views = view_arrays(data)
    for b, (name, img, _) in enumerate(views):
        # The whole image, widened by the default Overscan (0.1 a side: 70x62 for 64x56).
        w, h, _ = img.GetDimensions()
        pt.check(name == "View %d" % b and w >= W and h >= H,
                 "%s: block %d is '%s' with the whole image (%dx%d)" % (label, b, name, w, h))
    return views


def one_rank_server_pictures(ns, plugin):
    """CASES rendered by a pvserver on 1 rank."""
    log_path = os.path.join(pt.output_dir(), "TestClientServerCameraSet-pvserver-1rank.log")
    return one_rank_session(log_path, ns, plugin, rt.setup,
                            lambda: render_cases(build(ns)[1], server=True), pt.check)


def main():
    signal.signal(signal.SIGTERM, lambda *a: sys.exit(143))
    private = private_network()
    from paraview import servermanager
    from paraview.simple import Connect, Disconnect
    from vtkmodules.util.numpy_support import vtk_to_numpy

    ns = {}
    exec("from paraview.simple import *", ns)
    plugin = pt.env_path("PROXYIMAGES_PLUGIN")
    port = free_port()
    log_path = os.path.join(pt.output_dir(), "TestClientServerCameraSet-pvserver.log")
    started = []
    try:
        start_server(port, log_path, started)
        print("pvserver listens on %s (%s network namespace)"
              % (", ".join(listen_addresses(port)) or "?",
                 "private loopback-only" if private else "host"))
        connect(port, ns, plugin, rt.setup)
        n_server = servermanager.ActiveConnection.GetNumberOfDataPartitions()
        pt.check(n_server == 2, "connected to a pvserver with %d ranks" % n_server)
        render_on("client")
        _, gen = build(ns)
        gen.UpdatePipeline()
        fetched = servermanager.Fetch(gen)
        cs = check_set(rank_zero(fetched), "client-server")
        for b, (_, img, _) in enumerate(cs):
            pieces = vtk_to_numpy(img.GetFieldData().GetArray("PiecePixels"))
            pt.check(len(pieces) == 2 and np.all(pieces > 0),
                     "view %d was generated on both server ranks (pixels per rank %s)"
                     % (b, pieces.tolist()))
        cs_pictures = render_cases(gen)
        server_pictures = {"2 ranks": render_cases(gen, server=True)}
        Disconnect()
    finally:
        for proc in started:
            stop_server(proc)
            print("pvserver stopped (exit code %s)" % proc.returncode, flush=True)
    server_pictures["1 rank"] = one_rank_server_pictures(ns, plugin)

    # The serial reference in a builtin session.
    Connect()
    rt.setup(ns)
    _, gen = build(ns)
    gen.UpdatePipeline()
    serial = check_set(servermanager.Fetch(gen), "builtin")
    for b in range(VIEWS):
        a_cs, a_serial = cs[b][2], serial[b][2]
        pt.check(sorted(a_cs) == sorted(a_serial), "view %d: the same arrays" % b)
        for k in ("Depth", "Reference", "SegmentColor", "SegmentDepth", "SegmentCount"):
            a, s = a_cs[k].astype(np.float64), a_serial[k].astype(np.float64)
            if k in ("Depth", "SegmentDepth"):
                pt.check(np.array_equal(a >= 0, s >= 0), "view %d %s: the same pixels hit" % (b, k))
                both = (a >= 0) & (s >= 0)
                diff = float(np.max(np.abs(a[both] - s[both]))) if np.any(both) else 0.0
                tol = 1e-4
            else:
                diff, tol = float(np.max(np.abs(a - s))), 1e-5
            pt.check(diff <= tol, "view %d %s: max |client-server - serial| = %.2e <= %g"
                     % (b, k, diff, tol))
    serial_pictures = render_cases(gen)
    for label, _, _ in CASES:
        img, chosen = cs_pictures[label]
        ref, ref_chosen = serial_pictures[label]
        lit = int(np.sum(img.max(axis=2) > 0))
        p = pt.psnr(img, ref)
        print("%-22s client-server vs builtin: %6.2f dB, %d pixels lit, views (nearest, count) %s"
              % (label, p, lit, chosen))
        pt.check(lit > 0.1 * W * H, "%s: the client drew the set (%d pixels lit)" % (label, lit))
        pt.check(chosen == ref_chosen, "%s: the same views chosen (%s, %s)" % (label, chosen, ref_chosen))
        pt.check(p >= FLOOR_DB, "%s: client-server equals builtin, %.2f dB >= %.0f" % (label, p, FLOOR_DB))
    for ranks in sorted(server_pictures):
        for label, _, _ in CASES:
            img, _ = server_pictures[ranks][label]
            lit = int(np.sum(img.max(axis=2) > 0))
            p = pt.psnr(img, serial_pictures[label][0])
            print("%-22s server rendering (%s) vs builtin: %6.2f dB, %d pixels lit"
                  % (label, ranks, p, lit))
            pt.check(lit > 0.1 * W * H, "%s, %s: the server drew the set (%d pixels lit)"
                     % (label, ranks, lit))
            pt.check(p >= FLOOR_DB, "%s, %s: server rendering equals builtin, %.2f dB >= %.0f"
                     % (label, ranks, p, FLOOR_DB))
    pt.check(cs_pictures["reference halfway"][1][1] == 2 and cs_pictures["reference at view 1"][1] == (1, 1),
             "halfway both views are merged, at view 1 it alone is drawn")
    print("OK")
    sys.stdout.flush()
    os._exit(0)


main()
