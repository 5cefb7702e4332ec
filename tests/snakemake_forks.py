"""`python -m snakemake ARGS` for the tests, each command in a fork of one process that has
imported snakemake and the library modules the Snakefile imports once (a fresh interpreter
spends two of the three or four CPU seconds of a dry run importing them).

Each command runs in its own child process, as a subprocess would: it parses its arguments,
reads the Snakefile, validates the config and builds the DAG afresh, in its own folder, its
output written to files; only the imports are shared.  Run as a script, it reads one JSON
request a line from stdin ({"args", "cwd", "out", "err", "timeout"}) and answers each with
{"returncode"} once the command has finished, or {"timeout": true} once it has been killed.
"""

import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
import traceback
from pathlib import Path

# what workflow/rules/common.smk imports from the library: read once, by the parent
PRELOAD = ("snakemake.cli", "snakemake.api", "snakemake.dag", "snakemake.workflow",
           "replicate.infra.config", "replicate.infra.dependencies", "replicate.reporting.book",
           "replicate.reporting.status")


def _child(request):
    """In the fork: `python -m snakemake ARGS` in ``cwd``, its output to two files."""
    os.chdir(request["cwd"])
    sys.path[0] = request["cwd"]  # as `python -m` sets it
    sys.argv = [str(Path(sys.modules["snakemake"].__file__).with_name("__main__.py")), *request["args"]]
    null = os.open(os.devnull, os.O_RDONLY)
    os.dup2(null, 0)
    for fd, path in ((1, request["out"]), (2, request["err"])):
        os.dup2(os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600), fd)
    import snakemake.workflow

    snakemake.workflow.Workflow._rundir = str(Path.cwd().absolute())  # what its import takes from the cwd
    code = 1
    try:
        from snakemake.cli import main

        main()
        code = 0
    except SystemExit as exc:
        code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
    except BaseException:
        traceback.print_exc()
    finally:
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(code)


def serve():
    import importlib

    for name in PRELOAD:
        importlib.import_module(name)
    for line in sys.stdin:
        request = json.loads(line)
        sys.stdout.flush()
        pid = os.fork()
        if pid == 0:
            _child(request)
        deadline = time.monotonic() + request["timeout"]
        while True:
            done, status = os.waitpid(pid, os.WNOHANG)
            if done:
                print(json.dumps({"returncode": os.waitstatus_to_exitcode(status)}), flush=True)
                break
            if time.monotonic() > deadline:  # as subprocess.run(timeout=...): killed, and said so
                os.kill(pid, signal.SIGKILL)
                os.waitpid(pid, 0)
                print(json.dumps({"timeout": True}), flush=True)
                break
            time.sleep(0.02)


class Forks:
    """A server process (started on the first command) and a lock: one command at a time."""

    def __init__(self):
        self._server, self._lock, self._folder, self._count = None, threading.Lock(), None, 0

    def run(self, args, cwd, timeout=600) -> subprocess.CompletedProcess:
        """`python -m snakemake ARGS` in ``cwd``, as subprocess.run(capture_output=True, text=True,
        timeout=timeout) gives it: subprocess.TimeoutExpired if it runs longer than ``timeout`` s."""
        with self._lock:
            if self._server is None or self._server.poll() is not None:
                self._folder = self._folder or Path(tempfile.mkdtemp(prefix="snakemake-forks-"))
                self._server = subprocess.Popen([sys.executable, __file__], stdin=subprocess.PIPE,
                                                stdout=subprocess.PIPE, text=True)
            self._count += 1
            out, err = (self._folder / f"{self._count}.{s}" for s in ("out", "err"))
            request = {"args": [str(a) for a in args], "cwd": str(cwd), "out": str(out), "err": str(err),
                       "timeout": timeout}
            self._server.stdin.write(json.dumps(request) + "\n")
            self._server.stdin.flush()
            reply = self._server.stdout.readline()
            if not reply:
                raise RuntimeError(f"the snakemake server stopped (exit {self._server.wait()}) "
                                   f"during snakemake {' '.join(request['args'])}")
            command = [sys.executable, "-m", "snakemake", *request["args"]]
            texts = [p.read_text(errors="replace") for p in (out, err)]
            for p in (out, err):
                p.unlink()
            reply = json.loads(reply)
            if reply.get("timeout"):
                raise subprocess.TimeoutExpired(command, timeout, *texts)
            return subprocess.CompletedProcess(command, reply["returncode"], *texts)

    def close(self):
        with self._lock:
            if self._server is not None:
                self._server.stdin.close()
                self._server.wait(60)
                self._server.stdout.close()
                self._server = None
            if self._folder is not None:
                shutil.rmtree(self._folder, ignore_errors=True)
                self._folder = None


FORKS = Forks()  # one server per test process: the snakemake_run commands and the workflow's tests


if __name__ == "__main__":
    serve()
