"""Client-server proxy generation (issue 7): a pvpython client connects to its own
`mpiexec -np 2 pvserver` on a free loopback port; the server ray-casts a distributed volume (the
Wavelet source, split into 2 pieces) and only the proxy image reaches the client, where the Proxy
Image representation renders it.

Loopback only: ParaView 5.11's pvserver has no bind-address option (`--hostname` only changes the
name it reports; vtkServerSocket binds INADDR_ANY). So the test first moves itself into a new
network namespace that has only the loopback interface (unshare(CLONE_NEWNET), as root), and the
server it starts inherits it: nothing outside this machine can reach the port. Where that is not
allowed, it says so and runs in the host namespace (the port is still random and short-lived).

Asserts:
- the server runs distributed (PiecePixels has one record per server rank, both contribute);
- the bytes delivered to the client (fetched proxies, and the representation's delivered data)
  are far below the volume's bytes (delivered * 10 < volume), logged;
- the fetched proxies equal a serial (builtin session) run: |diff| <= 1e-5, depth 1e-4, same hits;
- the client renders them with the Proxy Image representation: a non-empty picture that matches
  the builtin session's rendering of the serial proxies (PSNR >= 40 dB);
- the server renders them (RemoteRenderThreshold 0) on 2 ranks (IceT composites the ranks by
  depth) and on 1 rank (a second pvserver): the view reports server rendering, and the picture
  the client gets equals the builtin session's (PSNR >= SERVER_FLOOR_DB).
The server is always stopped: try/finally kills its whole process group (start_new_session),
and waits for it; ctest gives the test a 300 s timeout and pvserver its own --timeout.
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
# Server rendering vs the builtin session: measured identical pictures (inf dB) on 2 and 1 server
# ranks (llvmpipe, 64x56, 2026-12-17); the floor allows a driver's rounding.
SERVER_FLOOR_DB = 50.0


def build(ns):
    """The pipeline, the same in both sessions: Wavelet 128^3 -> Proxy Images."""
    Wavelet, ProxyImages = ns["Wavelet"], ns["ProxyImages"]
    src = Wavelet(WholeExtent=[-64, 63, -64, 63, -64, 63])
    gen = ProxyImages(Input=src, ImageSize=[W, H], IsoValues=[150.0, 220.0], NumberOfIntervals=10,
                      ScalarOpacityUnitDistance=8.0)
    gen.CameraModel = "Perspective"
    gen.CameraPosition = list(CAM["pos"])
    gen.CameraFocalPoint = list(CAM["fp"])
    gen.CameraViewUp = list(CAM["up"])
    gen.CameraViewAngle = CAM["angle"]
    return src, gen


def arrays(data):
    from vtkmodules.util.numpy_support import vtk_to_numpy

    w, h, _ = data.GetDimensions()
    pd = data.GetPointData()
    out = {}
    for i in range(pd.GetNumberOfArrays()):
        a = pd.GetArray(i)
        out[a.GetName()] = vtk_to_numpy(a).reshape(h, w, a.GetNumberOfComponents()).copy()
    return out


def render(gen):
    from paraview.simple import Render

    view = rt.make_view(W, H)
    rt.set_camera(view, CAM["pos"], CAM["fp"], CAM["up"], angle=CAM["angle"])
    d = rt.show_proxy(gen, view)
    Render(view)
    return view, d, pt.capture_view(view)


def server_picture(gen, label):
    """The picture of `gen` rendered by the server, as the client gets it."""
    render_on("server")
    view, _, image = render(gen)
    pt.check(server_rendered(view), "%s: the server rendered the view" % label)
    render_on("client")
    return image


def one_rank_server_picture(ns, plugin):
    """The server-rendered picture from a pvserver on 1 rank (no IceT compositing)."""
    log_path = os.path.join(pt.output_dir(), "TestClientServerProxies-pvserver-1rank.log")
    return one_rank_session(log_path, ns, plugin, rt.setup,
                            lambda: server_picture(build(ns)[1], "1 server rank"), pt.check)


def main():
    signal.signal(signal.SIGTERM, lambda *a: sys.exit(143))
    private = private_network()
    from paraview import servermanager
    from paraview.simple import Connect, Disconnect

    ns = {}
    exec("from paraview.simple import *", ns)
    plugin = pt.env_path("PROXYIMAGES_PLUGIN")
    port = free_port()
    log_path = os.path.join(pt.output_dir(), "TestClientServerProxies-pvserver.log")
    started = []
    try:
        proc = start_server(port, log_path, started)
        addrs = listen_addresses(port)
        print("pvserver listens on %s (%s network namespace)"
              % (", ".join(addrs) or "?", "private loopback-only" if private else "host"))
        connect(port, ns, plugin, rt.setup)
        n_server = servermanager.ActiveConnection.GetNumberOfDataPartitions()
        pt.check(n_server == 2, "connected to a pvserver with %d ranks" % n_server)
        render_on("client")
        src, gen = build(ns)
        gen.UpdatePipeline()
        info = src.GetDataInformation()
        volume_bytes = info.GetMemorySize() * 1024.0  # all server ranks, ghost layers included
        print("volume: %d points, 4 B each = %d B; data information (2 ranks, ghosts) %.0f B"
              % (info.GetNumberOfPoints(), 4 * 128 ** 3, volume_bytes))
        volume_bytes = min(volume_bytes, 4.0 * 128 ** 3)
        proxy_info_bytes = gen.GetDataInformation().GetMemorySize() * 1024.0
        fetched = servermanager.Fetch(gen)
        cs = arrays(fetched)
        from vtkmodules.util.numpy_support import vtk_to_numpy

        pieces = vtk_to_numpy(fetched.GetFieldData().GetArray("PiecePixels"))
        pt.check(len(pieces) == 2 and np.all(pieces > 0),
                 "generation ran on both server ranks (pixels per rank %s)" % pieces.tolist())
        fetched_bytes = sum(a.nbytes for a in cs.values())
        fetched_kib = fetched.GetActualMemorySize()
        view, disp, cs_image = render(gen)
        rep_bytes = disp.GetRepresentedDataInformation().GetMemorySize() * 1024.0
        print("bytes: volume on the server %.0f; delivered to the client: fetched arrays %d "
              "(vtkImageData %d KiB), representation's data %.0f; proxy data information %.0f; "
              "ratio volume / delivered %.1f"
              % (volume_bytes, fetched_bytes, fetched_kib, rep_bytes, proxy_info_bytes,
                 volume_bytes / max(fetched_bytes, 1)))
        pt.check(fetched.GetNumberOfPoints() == W * H,
                 "the client got the image once (%d points)" % fetched.GetNumberOfPoints())
        pt.check(fetched_bytes * 10 < volume_bytes and rep_bytes * 10 < volume_bytes,
                 "delivered << volume (%d and %.0f B vs %.0f B)"
                 % (fetched_bytes, rep_bytes, volume_bytes))
        lit = int(np.sum(cs_image.max(axis=2) > 0))
        pt.check(lit > 0.1 * W * H, "the client rendered the delivered proxies (%d of %d pixels lit)"
                 % (lit, W * H))
        server_images = {"2 server ranks": server_picture(gen, "2 server ranks")}
        Disconnect()
    finally:
        for proc in started:
            stop_server(proc)
            print("pvserver stopped (exit code %s)" % proc.returncode, flush=True)
    server_images["1 server rank"] = one_rank_server_picture(ns, plugin)

    # Serial reference in a builtin session.
    Connect()
    rt.setup(ns)
    src, gen = build(ns)
    gen.UpdatePipeline()
    serial_data = servermanager.Fetch(gen)
    serial = arrays(serial_data)
    pt.check(sorted(serial) == sorted(cs), "same arrays %s" % sorted(cs))
    for k in sorted(serial):
        a, b = cs[k].astype(np.float64), serial[k].astype(np.float64)
        if k in ("Depth", "Distortion"):
            pt.check(np.array_equal(a >= 0, b >= 0), "%s: same pixels hit" % k)
            both = (a >= 0) & (b >= 0)
            d = float(np.max(np.abs(a[both] - b[both]))) if np.any(both) else 0.0
            tol = 1e-4 if k == "Depth" else 1e-5
        elif k not in ("Attenuation", "Opacity", "Reference"):
            # The array in volume units: held to 1e-5 of the scalar range (its error is the
            # attenuation's times the range), as the others are to 1e-5 of theirs.
            width = max(1.0, float(np.ptp(pt.field_array(serial_data, "ScalarRange"))))
            d = float(np.max(np.abs(a - b))) / width
            tol = 1e-5
        else:
            d = float(np.max(np.abs(a - b)))
            tol = 1e-5
        pt.check(d <= tol, "%s: max |client-server - serial| = %.2e <= %g" % (k, d, tol))
    _, _, serial_image = render(gen)
    p = pt.psnr(cs_image, serial_image)
    pt.check(p >= 40.0, "client rendering vs serial rendering: PSNR %.1f dB >= 40" % p)
    for label in sorted(server_images):
        image = server_images[label]
        lit = int(np.sum(image.max(axis=2) > 0))
        p = pt.psnr(image, serial_image)
        print("server rendering, %s: %d pixels lit, vs builtin %.2f dB" % (label, lit, p))
        pt.check(lit > 0.1 * W * H, "%s: the server drew the proxies (%d pixels lit)" % (label, lit))
        pt.check(p >= SERVER_FLOOR_DB, "%s: server rendering equals builtin, %.2f dB >= %.0f"
                 % (label, p, SERVER_FLOOR_DB))
    print("OK")


main()
