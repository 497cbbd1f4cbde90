"""franky-sim (libfranka's protocol, a MuJoCo Panda) served on 127.0.0.1 by a process of its
own: it keeps its 1 kHz loop off this process's interpreter lock (the diagram's perception
would stall a server run on a thread here), and a test can freeze or kill it."""

import os
import signal
import subprocess
import sys
from contextlib import contextmanager

SERVER = [sys.executable, "-m", "franky_sim.run_server", "-s", "mujoco", "--hostname", "127.0.0.1"]


@contextmanager
def franky_sim_process():
    proc = subprocess.Popen(SERVER, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        for line in proc.stdout:
            if "Connect to the server" in line:
                break
        else:
            raise RuntimeError("franky-sim did not start")
        yield proc
    finally:
        if proc.poll() is None:
            os.kill(proc.pid, signal.SIGCONT)
            proc.kill()
        proc.wait(10)
