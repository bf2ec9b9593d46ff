"""A small Chrome DevTools Protocol client over --remote-debugging-pipe (no dependencies).

Chromium reads commands from fd 3 and writes replies and events to fd 4, each message
one JSON object ended by a NUL byte. This client starts Debian's chromium headless with
the GPU off, opens one page target per `Page` and sends commands to it synchronously.
"""

import json
import os
import shutil
import subprocess
import tempfile
import threading
import time


class CdpError(RuntimeError):
    pass


def find_chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


class Browser:
    """One headless chromium; close() ends it (also on kill -9 of the test: the pipe closes)."""

    def __init__(self, binary=None, extra_args=()):
        self.binary = binary or find_chromium()
        if not self.binary:
            raise CdpError("chromium not found")
        self.profile = tempfile.mkdtemp(prefix="facestudy-chromium-")
        to_chrome_r, self._to_chrome = os.pipe()
        self._from_chrome, from_chrome_w = os.pipe()
        args = [
            self.binary, "--headless=new", "--remote-debugging-pipe", "--disable-gpu",
            "--no-sandbox", "--no-first-run", "--no-default-browser-check",
            "--disable-extensions", "--disable-background-networking",
            "--autoplay-policy=no-user-gesture-required", "--window-size=1280,800",
            "--user-data-dir=" + self.profile, *extra_args, "about:blank",
        ]

        def fds():  # chromium expects the pipe on fds 3 (in) and 4 (out)
            r, w = os.dup(to_chrome_r) + 100, os.dup(from_chrome_w) + 100
            os.dup2(to_chrome_r, r)  # out of the way of 3 and 4 first
            os.dup2(from_chrome_w, w)
            os.dup2(r, 3)
            os.dup2(w, 4)

        # preexec_fn runs before the child closes its other descriptors; 3 and 4 stay open.
        self.proc = subprocess.Popen(args, preexec_fn=fds, pass_fds=(3, 4),
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(to_chrome_r)
        os.close(from_chrome_w)
        self._next_id = 0
        self._replies = {}
        self._events = []
        self._cv = threading.Condition()
        self._reader = threading.Thread(target=self._read_loop, daemon=True)
        self._reader.start()

    def _read_loop(self):
        buf = b""
        while True:
            try:
                chunk = os.read(self._from_chrome, 1 << 16)
            except OSError:
                chunk = b""
            if not chunk:
                with self._cv:
                    self._replies[None] = "closed"
                    self._cv.notify_all()
                return
            buf += chunk
            while b"\0" in buf:
                raw, buf = buf.split(b"\0", 1)
                msg = json.loads(raw)
                with self._cv:
                    if "id" in msg:
                        self._replies[msg["id"]] = msg
                    else:
                        self._events.append(msg)
                    self._cv.notify_all()

    def send(self, method, params=None, session=None, timeout=30):
        with self._cv:
            self._next_id += 1
            mid = self._next_id
        msg = {"id": mid, "method": method, "params": params or {}}
        if session:
            msg["sessionId"] = session
        os.write(self._to_chrome, json.dumps(msg).encode() + b"\0")
        deadline = time.monotonic() + timeout
        with self._cv:
            while mid not in self._replies:
                if None in self._replies:
                    raise CdpError("chromium exited")
                left = deadline - time.monotonic()
                if left <= 0:
                    raise CdpError(f"{method}: no reply in {timeout} s")
                self._cv.wait(left)
            reply = self._replies.pop(mid)
        if "error" in reply:
            raise CdpError(f"{method}: {reply['error'].get('message')}")
        return reply.get("result", {})

    def new_page(self):
        target = self.send("Target.createTarget", {"url": "about:blank"})["targetId"]
        session = self.send("Target.attachToTarget", {"targetId": target, "flatten": True})
        return Page(self, target, session["sessionId"])

    def version(self):
        return self.send("Browser.getVersion")

    def close(self):
        try:
            self.send("Browser.close", timeout=5)
        except CdpError:
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        shutil.rmtree(self.profile, ignore_errors=True)


# Protocol key names (the lab runner's) to the DOM key and the virtual key code CDP needs.
KEYS = {
    "LEFT": ("ArrowLeft", "ArrowLeft", 37), "RIGHT": ("ArrowRight", "ArrowRight", 39),
    "SPACE": (" ", "Space", 32), "ESCAPE": ("Escape", "Escape", 27),
    "ENTER": ("Enter", "Enter", 13), "TAB": ("Tab", "Tab", 9),
}


class Page:
    def __init__(self, browser, target, session):
        self.browser, self.target, self.session = browser, target, session
        self.send("Page.enable")
        self.send("Runtime.enable")

    def send(self, method, params=None, timeout=30):
        return self.browser.send(method, params, self.session, timeout)

    def goto(self, url):
        self.send("Page.navigate", {"url": url})

    def reload(self):
        self.send("Page.reload", {"ignoreCache": True})

    def eval(self, expression, timeout=30):
        """The value of a JavaScript expression (awaited when it is a promise)."""
        r = self.send("Runtime.evaluate", {"expression": expression, "returnByValue": True,
                                           "awaitPromise": True}, timeout)
        if "exceptionDetails" in r:
            d = r["exceptionDetails"]
            text = d.get("exception", {}).get("description") or d.get("text")
            raise CdpError(f"page: {text}")
        return r["result"].get("value")

    def wait_for(self, expression, timeout=60, poll=0.05):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            try:
                value = self.eval(expression)
            except CdpError:
                value = None
            if value:
                return value
            time.sleep(poll)
        raise CdpError(f"timed out after {timeout} s waiting for {expression}")

    def key(self, name):
        """A real key press (down and up) through the browser's input pipeline."""
        if len(name) == 1:
            key, code, vk = name, "Key" + name.upper() if name.isalpha() else "Digit" + name, ord(name.upper())
        else:
            key, code, vk = KEYS[name]
        base = {"key": key, "code": code, "windowsVirtualKeyCode": vk, "nativeVirtualKeyCode": vk}
        text = key if len(key) == 1 else ("\r" if key == "Enter" else "")
        self.send("Input.dispatchKeyEvent", {"type": "keyDown" if text else "rawKeyDown",
                                             "text": text, **base})
        self.send("Input.dispatchKeyEvent", {"type": "keyUp", **base})

    def type_text(self, text):
        self.send("Input.insertText", {"text": text})

    def close(self):
        try:
            self.browser.send("Target.closeTarget", {"targetId": self.target})
        except CdpError:
            pass
