"""The ProxyImages plugin loads in pvpython; the Proxy Images filter has its pvpython API, its
menu category, and runs on the Wavelet source (checks in plugin_load_checks.py)."""
import plugin_load_checks

plugin_load_checks.run(globals())
