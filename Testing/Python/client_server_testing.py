"""Helpers of the client-server tests (TestClientServer*.py): a loopback-only network namespace,
a free port, a pvserver (2 ranks unless told) started and always stopped (see
TestClientServerProxies.py's docstring for why the namespace), and the render settings that make
the client or the server render."""
import ctypes
import os
import re
import signal
import socket
import subprocess
import time

CLONE_NEWNET = 0x40000000


def private_network():
    """Moves this process into a network namespace with only 'lo' (up). True on success."""
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        if libc.unshare(CLONE_NEWNET) != 0:
            print("note: unshare(CLONE_NEWNET) failed (errno %d); staying in the host network "
                  "namespace" % ctypes.get_errno())
            return False
    except (OSError, AttributeError) as e:
        print("note: no unshare (%s); staying in the host network namespace" % e)
        return False
    r = subprocess.run(["ip", "link", "set", "lo", "up"], capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError("new network namespace, but could not bring lo up: " + r.stderr)
    links = subprocess.run(["ip", "-o", "link"], capture_output=True, text=True).stdout
    print("network namespace: private, interfaces: %s"
          % ", ".join(re.findall(r"^\d+: (\S+?):", links, re.M)))
    return True


def free_port():
    s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def which(name):
    for d in os.environ.get("PATH", "").split(os.pathsep):
        p = os.path.join(d, name)
        if os.access(p, os.X_OK):
            return p
    raise RuntimeError("%s not found on PATH" % name)


def start_server(port, log_path, started, ranks=2):
    """Starts pvserver on `ranks` MPI ranks; `started` (a list) gets the process at once, so that
    the caller stops it even when waiting for it fails."""
    cmd = [which("mpiexec"), "--allow-run-as-root", "--oversubscribe", "-np", str(ranks),
           which("pvserver"), "--server-port=%d" % port, "--force-offscreen-rendering",
           "--timeout=5"]
    print("starting:", " ".join(cmd), flush=True)
    # pvpython is an MPI singleton: its OMPI_/PMIX_ variables would make mpiexec a child of it.
    env = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "OPAL_"))}
    log = open(log_path, "w")
    proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, start_new_session=True,
                            env=env)
    started.append(proc)
    log.close()
    deadline = time.time() + 120
    while time.time() < deadline:
        if proc.poll() is not None:
            raise RuntimeError("pvserver exited (%s) before listening:\n%s"
                               % (proc.returncode, open(log_path).read()))
        text = open(log_path).read()
        if re.search(r"Accepting connection\(s\): \S+:%d" % port, text):
            return proc
        time.sleep(0.2)
    raise RuntimeError("pvserver did not listen within 120 s:\n" + open(log_path).read())


def stop_server(proc):
    if proc is None or proc.poll() is not None:
        return
    for sig, wait in ((signal.SIGTERM, 10), (signal.SIGKILL, 10)):
        try:
            os.killpg(proc.pid, sig)
        except ProcessLookupError:
            return
        try:
            proc.wait(wait)
            return
        except subprocess.TimeoutExpired:
            continue


def listen_addresses(port):
    r = subprocess.run(["ss", "-ltnH", "sport = :%d" % port], capture_output=True, text=True)
    return sorted(set(line.split()[3] for line in r.stdout.splitlines() if line.strip()))


def render_on(where):
    """Makes the next renders of new views happen on the client ('client': the data travel to
    it) or on the server ('server': RemoteRenderThreshold 0, the server's ranks render, IceT
    composites them when there are several, and the client gets the picture)."""
    from paraview.simple import GetSettingsProxy

    if where not in ("client", "server"):
        raise ValueError("render_on: 'client' or 'server', not %r" % (where,))
    GetSettingsProxy("RenderViewSettings").RemoteRenderThreshold = (
        0.0 if where == "server" else 100000.0)


def server_rendered(view):
    """Whether the view's last render was done by the server (vtkPVRenderView's
    GetUseDistributedRenderingForRender on the client's object)."""
    return bool(view.GetClientSideObject().GetUseDistributedRenderingForRender())


def connect(port, ns, plugin, setup):
    """Connects to the pvserver on `port`, runs `setup(ns)` (the local plugin, no first-render
    camera reset) and loads the plugin on the server too."""
    from paraview.simple import Connect, LoadPlugin

    # 'localhost' as users type it; a machine without /etc/hosts (a bare chroot) cannot
    # resolve it, and then the loopback address is used.
    try:
        socket.gethostbyname("localhost")
        host = "localhost"
    except OSError:
        host = "127.0.0.1"
    print("connecting to %s:%d" % (host, port))
    Connect(host, port)
    setup(ns)
    LoadPlugin(plugin, remote=True, ns=ns)


def one_rank_session(log_path, ns, plugin, setup, work, check):
    """Starts a pvserver on 1 rank, connects, returns `work()`'s result, disconnects and always
    stops the server; `check(ok, message)` records that it has one rank."""
    from paraview import servermanager
    from paraview.simple import Disconnect

    port = free_port()
    started = []
    try:
        start_server(port, log_path, started, ranks=1)
        connect(port, ns, plugin, setup)
        n = servermanager.ActiveConnection.GetNumberOfDataPartitions()
        check(n == 1, "connected to a pvserver with %d rank" % n)
        result = work()
        Disconnect()
        return result
    finally:
        for proc in started:
            stop_server(proc)
            print("pvserver (1 rank) stopped (exit code %s)" % proc.returncode, flush=True)
