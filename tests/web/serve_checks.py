"""The bad input of `facestudy serve`: each gets one line naming the place, exit 2, and
leaves no study behind. Run by browser_test.py before any browser starts (and without one)."""

import os
import shutil
import socket
import subprocess


def _serve(fs, protocol, stimuli, study, port, timeout=20):
    try:
        r = subprocess.run([fs, "serve", "--protocol", protocol, "--stimuli", stimuli, "--study",
                            study, "--port", str(port)], capture_output=True, text=True,
                           timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, ""
    return r.returncode, r.stderr


def _one_line(rc, err, needle):
    lines = err.strip().splitlines()
    return rc == 2 and len(lines) == 1 and needle in lines[0]


def _protocol_with(tmp, name, replace=None, append=""):
    text = open(QUICK_PATH[0]).read()
    if replace:
        text = text.replace(*replace)
    path = os.path.join(tmp, name)
    with open(path, "w") as f:
        f.write(text + append)
    return path


QUICK_PATH = [None]


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _started(fs, protocol, stimuli, study):
    """True when serve starts on this protocol (then it is stopped with SIGTERM)."""
    p = subprocess.Popen([fs, "serve", "--protocol", protocol, "--stimuli", stimuli, "--study",
                          study, "--port", str(_free_port()), "--quiet"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    line = p.stdout.readline()
    p.terminate()
    p.communicate(timeout=20)
    return line.startswith("serving") and p.returncode == 0


def run(fs, quick, stimuli, tmp, check):
    QUICK_PATH[0] = quick
    work = os.path.join(tmp, "checks")
    os.makedirs(work)
    study = os.path.join(work, "study")

    vsync = _protocol_with(work, "vsync.toml", ('policy = "paced-ok"', 'policy = "vsync"'))
    rc, err = _serve(fs, vsync, stimuli, study, _free_port())
    check(_one_line(rc, err, "allow_browser_timing") and not os.path.exists(study),
          f"a vsync protocol is refused for browsers: {err.strip()}")
    allowed = _protocol_with(work, "allowed.toml", ('policy = "paced-ok"', 'policy = "vsync"'),
                             "\n[online]\nallow_browser_timing = true\n")
    check(_started(fs, allowed, stimuli, os.path.join(work, "allowed")),
          "a vsync protocol runs online with [online] allow_browser_timing = true")

    # Movies a browser cannot play in lockstep: MPEG-4 Part 2, and H.264 without faststart.
    for kind, args, needle in (("mpeg4", ["-c:v", "mpeg4"], "not H.264"),
                               ("slowstart", ["-c", "copy"], "faststart")):
        bad = os.path.join(work, "set-" + kind)
        shutil.copytree(stimuli, bad)
        movie = sorted(f for f in os.listdir(bad) if f.lower().startswith("happy") and f.endswith(".mp4"))[0]
        src = os.path.join(stimuli, movie)
        subprocess.run(["ffmpeg", "-v", "error", "-y", "-i", src, *args, "-f", "mp4",
                        os.path.join(bad, movie)], check=True)
        rc, err = _serve(fs, quick, bad, os.path.join(work, "s-" + kind), _free_port())
        check(_one_line(rc, err, movie) and needle in err,
              f"a movie the browser cannot decode is refused: {err.strip()}")

    with socket.socket() as busy:
        busy.bind(("127.0.0.1", 0))
        busy.listen(1)
        rc, err = _serve(fs, quick, stimuli, os.path.join(work, "s-port"), busy.getsockname()[1])
    check(_one_line(rc, err, "in use"), f"a port in use: {err.strip()}")

    ro = os.path.join(work, "readonly")
    os.makedirs(ro)
    mounted = os.geteuid() == 0 and subprocess.run(
        ["mount", "-t", "tmpfs", "-o", "ro,size=1m", "tmpfs", ro], capture_output=True).returncode == 0
    if not mounted:
        os.chmod(ro, 0o555)
    try:
        if os.geteuid() == 0 and not mounted:
            print("skip: a read-only study folder (root without mount ignores permissions)")
        else:
            rc, err = _serve(fs, quick, stimuli, ro, _free_port())
            check(_one_line(rc, err, ro) and "not writable" in err,
                  f"a study folder that is not writable: {err.strip()}")
    finally:
        if mounted:
            subprocess.run(["umount", ro])
        else:
            os.chmod(ro, 0o755)
