"""Run inside the ParaView GUI (paraview --script=... --exit) with PV_PLUGIN_PATH pointing at the
plugin: the plugin auto-loads like Tools > Manage Plugins would load it, the Proxy Images filter
and the analytic source exist, and they produce proxies. Prints GUI-PLUGIN-OK on success."""
from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

pxm = servermanager.ProxyManager()
missing = [name for group, name in [("filters", "ProxyImages"), ("sources", "ProxyAnalyticVolume")]
           if pxm.GetPrototypeProxy(group, name) is None]
if missing:
    print("GUI-PLUGIN-MISSING", missing)
else:
    volume = ProxyAnalyticVolume(Dimensions=[24, 24, 24])
    proxies = ProxyImages(Input=volume, ImageSize=[40, 30], IsoValues=[0.5])
    proxies.UpdatePipeline()
    info = proxies.GetDataInformation()
    if info.GetNumberOfPoints() == 40 * 30 and "Reference" in proxies.PointData.keys():
        print("GUI-PLUGIN-OK", info.GetNumberOfPoints(), proxies.PointData.keys())
    else:
        print("GUI-PLUGIN-BAD-OUTPUT", info.GetNumberOfPoints(), proxies.PointData.keys())
