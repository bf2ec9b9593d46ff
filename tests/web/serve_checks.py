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


def _protocol_with(quick, tmp, name, replace=None, append=""):
    """A copy of the protocol `quick` with one text replaced and lines appended."""
    text = open(quick).read()
    if replace:
        text = text.replace(*replace)
    path = os.path.join(tmp, name)
    with open(path, "w") as f:
        f.write(text + append)
    return path


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _started(fs, protocol, stimuli, study):
    """True when serve starts on this protocol (then it is stopped with SIGTERM)."""
    p = subprocess.Popen([fs, "serve", "--protocol", protocol, "--stimuli", stimuli, "--study",
                          study, "--port", str(free_port()), "--quiet"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    line = p.stdout.readline()
    p.terminate()
    p.communicate(timeout=20)
    return line.startswith("serving") and p.returncode == 0


def run(fs, quick, stimuli, tmp, check):
    work = os.path.join(tmp, "checks")
    os.makedirs(work)
    study = os.path.join(work, "study")

    vsync = _protocol_with(quick, work, "vsync.toml", ('policy = "paced-ok"', 'policy = "vsync"'))
    rc, err = _serve(fs, vsync, stimuli, study, free_port())
    check(_one_line(rc, err, "allow_browser_timing") and not os.path.exists(study),
          f"a vsync protocol is refused for browsers: {err.strip()}")
    allowed = _protocol_with(quick, work, "allowed.toml", ('policy = "paced-ok"', 'policy = "vsync"'),
                             "\n[online]\nallow_browser_timing = true\n")
    check(_started(fs, allowed, stimuli, os.path.join(work, "allowed")),
          "a vsync protocol runs online with [online] allow_browser_timing = true")

    # Movies a browser cannot play in lockstep: MPEG-4 Part 2, and H.264 without faststart.
    for kind, args, needle in (("mpeg4", ["-c:v", "mpeg4"], "not H.264"),
                               ("slowstart", ["-c", "copy"],
                                "import the set again with facestudy import (it rewrites")):
        bad = os.path.join(work, "set-" + kind)
        shutil.copytree(stimuli, bad)
        movie = sorted(f for f in os.listdir(bad) if f.lower().startswith("happy") and f.endswith(".mp4"))[0]
        src = os.path.join(stimuli, movie)
        subprocess.run(["ffmpeg", "-v", "error", "-y", "-i", src, *args, "-f", "mp4",
                        os.path.join(bad, movie)], check=True)
        rc, err = _serve(fs, quick, bad, os.path.join(work, "s-" + kind), free_port())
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
            rc, err = _serve(fs, quick, stimuli, ro, free_port())
            check(_one_line(rc, err, ro) and "not writable" in err,
                  f"a study folder that is not writable: {err.strip()}")
    finally:
        if mounted:
            subprocess.run(["umount", ro])
        else:
            os.chmod(ro, 0o755)


def _raw(port, data, timeout=10, half_close=False):
    """Sends raw bytes (then, if asked, closes the sending side; cpp-httplib may drop a
    request whose client half-closed), returns the reply's status code (0: the
    connection closed without one)."""
    with socket.create_connection(("127.0.0.1", port), timeout=timeout) as s:
        try:
            s.sendall(data)
            if half_close:
                s.shutdown(socket.SHUT_WR)
        except OSError:
            pass
        reply = b""
        try:
            while len(reply) < 64:
                chunk = s.recv(4096)
                if not chunk:
                    break
                reply += chunk
        except OSError:
            pass
    parts = reply.split(b" ", 2)
    return int(parts[1]) if len(parts) > 1 and parts[0].startswith(b"HTTP/") and parts[1].isdigit() else 0


def _post(path, body, extra=b"", ctype=b"application/json"):
    return (b"POST " + path + b" HTTP/1.1\r\nHost: x\r\nContent-Type: " + ctype + b"\r\n" + extra +
            b"Content-Length: " + str(len(body)).encode() + b"\r\n\r\n" + body)


def bad_requests(port, check):
    """A corpus of malformed requests: each a 4xx or a closed connection, never a 5xx,
    and the server answers normally afterwards."""
    import random
    import threading
    rng = random.Random(11)
    slow = socket.create_connection(("127.0.0.1", port))  # a client that never finishes
    slow.sendall(b"GET / HTTP/1.1\r\nHost: x\r\nX-Slow: ")
    cases = {
        "garbage request line": b"GARBAGE\r\n\r\n",
        "binary junk": bytes(rng.getrandbits(8) for _ in range(4096)),
        "header of 100 kB": b"GET / HTTP/1.1\r\nHost: x\r\nX-A: " + b"a" * 100000 + b"\r\n\r\n",
        "10,000 headers": b"GET / HTTP/1.1\r\n" + b"X-B: 1\r\n" * 10000 + b"\r\n",
        "Content-Length of 100 MB": b"POST /api/join HTTP/1.1\r\nContent-Type: application/json\r\n"
                                    b"Content-Length: 99999999\r\n\r\n{",
        "negative Content-Length": b"POST /api/join HTTP/1.1\r\nContent-Length: -5\r\n\r\n",
        "bad chunked body": b"POST /api/join HTTP/1.1\r\nContent-Type: application/json\r\n"
                            b"Transfer-Encoding: chunked\r\n\r\nzz\r\n{}\r\n0\r\n\r\n",
        "NUL in the path": b"GET /%00 HTTP/1.1\r\nHost: x\r\n\r\n",
        "raw traversal": b"GET /../../etc/passwd HTTP/1.1\r\nHost: x\r\n\r\n",
        "encoded traversal": b"GET /static/%2e%2e/%2e%2e/web_secret HTTP/1.1\r\nHost: x\r\n\r\n",
        "double-encoded traversal": b"GET /static/%252e%252e/web_secret HTTP/1.1\r\nHost: x\r\n\r\n",
        "movie index out of range": b"GET /movies/99999999999.mp4 HTTP/1.1\r\nHost: x\r\n\r\n",
        "movie path traversal": b"GET /movies/0.mp4/../../study.sqlite HTTP/1.1\r\nHost: x\r\n\r\n",
        "JSON nested 8000 deep": _post(b"/api/join", b"[" * 8000 + b"]" * 8000),
        "invalid UTF-8 in JSON": _post(b"/api/join", b'{"participant":"\xff\xfe"}'),
        "JSON with 2000 keys": _post(b"/api/join", b"{" + b",".join(b'"k%d":1' % i for i in range(2000)) + b"}"),
        "participant id as a path": _post(b"/api/join", b'{"participant":"../../x"}'),
        "number for the id": _post(b"/api/join", b'{"participant":1e999}'),
        "form post (not JSON)": _post(b"/api/join", b"participant=a", ctype=b"application/x-www-form-urlencoded"),
        "token of 7 kB": _post(b"/api/trial", b"{}", b"Authorization: Bearer " + b"a." * 3500 + b"\r\n"),
        "forged token": _post(b"/api/trial", b"{}", b"Authorization: Bearer wabc." + b"0" * 64 + b"\r\n"),
        "admin path": b"GET /admin HTTP/1.1\r\nHost: x\r\n\r\n",
        "DELETE method": b"DELETE /api/join HTTP/1.1\r\nHost: x\r\n\r\n",
        "HTTP/0.9": b"GET /\r\n",
    }
    results = {}
    truncated = {"Content-Length of 100 MB", "binary junk", "HTTP/0.9"}  # the rest are whole
    threads = [threading.Thread(target=lambda k=k, v=v: results.__setitem__(
        k, _raw(port, v, half_close=k in truncated))) for k, v in cases.items()]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    slow.close()
    no5xx = {k: v for k, v in results.items() if v >= 500}
    check(len(results) == len(cases) and not no5xx, f"{len(cases)} malformed requests: none answered 5xx "
          f"({sorted(set(results.values()))} seen; 0 = closed) {no5xx or ''}")
    traversal = [results[k] for k in results if "traversal" in k or "NUL" in k or "range" in k]
    check(all(v in (400, 404) for v in traversal), f"traversal attempts get 400/404: {traversal}")
    alive = _raw(port, b"GET / HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n")
    joined = _raw(port, _post(b"/api/join", b'{"participant":"after1"}', b"Connection: close\r\n"),
                  half_close=False)
    check(alive == 200 and joined == 200, "the server answers normally after them")
