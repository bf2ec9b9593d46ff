#!/usr/bin/env python3
"""Attacks on a `facestudy serve` on this machine, for bench/serve_attack.sh: each runs
in its own threads, from its own loopback address (127.0.0.2 and up, so that the server
counts them apart from the participants on 127.0.0.1), for SECONDS, then stops. Only
loopback addresses are ever contacted. Prints one line per attack: what was sent, the
replies seen, and how many bytes came back.

usage: serve_attack.py PORT SECONDS (SIGTERM ends it sooner)
"""
import collections
import json
import random
import signal
import socket
import sys
import threading
import time

HOST = "127.0.0.1"
STOP = threading.Event()  # SIGTERM: stop early, and still print the tallies


def running(end):
    return not STOP.is_set() and time.time() < end


def connect(port, source, timeout=5):
    s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    s.settimeout(timeout)
    s.bind((source, 0))
    s.connect((HOST, port))
    return s


def status_of(reply):
    parts = reply.split(b" ", 2)
    if len(parts) > 1 and parts[0].startswith(b"HTTP/") and parts[1].isdigit():
        return int(parts[1])
    return 0  # closed without a reply


def read_reply(s, limit=1 << 24):
    """Reads until the server closes or goes quiet; returns (status, bytes read)."""
    data = b""
    try:
        while len(data) < limit:
            chunk = s.recv(65536)
            if not chunk:
                break
            data += chunk
            head, sep, body = data.partition(b"\r\n\r\n")
            if sep:
                length = [l for l in head.split(b"\r\n") if l.lower().startswith(b"content-length:")]
                if length and len(body) >= int(length[0].split(b":")[1]):
                    break
    except OSError:
        pass
    return status_of(data), len(data)


class Tally:
    def __init__(self, name):
        self.name, self.lock = name, threading.Lock()
        self.sent, self.statuses, self.bytes_back, self.bytes_sent = 0, collections.Counter(), 0, 0

    def add(self, status, back=0, sent=0):
        with self.lock:
            self.sent += 1
            self.statuses[status] += 1
            self.bytes_back += back
            self.bytes_sent += sent

    def line(self):
        seen = ", ".join(f"{k or 'closed'}: {v}" for k, v in sorted(self.statuses.items()))
        return (f"{self.name}: {self.sent} attempts, {self.bytes_sent / 1e6:.1f} MB sent, "
                f"{self.bytes_back / 1e6:.2f} MB back; replies {{{seen}}}")


def slow_headers(port, end, tally, source):
    """A connection that sends one header byte every 2 s and never finishes."""
    while running(end):
        try:
            s = connect(port, source, timeout=3)
            s.sendall(b"GET / HTTP/1.1\r\nHost: x\r\nX-Slow: ")
            t0 = time.time()
            while running(end):
                time.sleep(2)
                s.sendall(b"a")
            s.close()
            tally.add(0, sent=1)
        except OSError:
            tally.add(0)  # the server closed it: reconnect
            time.sleep(0.2)


def request_loop(port, end, tally, source, make):
    while running(end):
        try:
            s = connect(port, source)
            data = make()
            s.sendall(data)
            st, n = read_reply(s)
            s.close()
            tally.add(st, n, len(data))
        except OSError:
            tally.add(0)
        time.sleep(0.01)


def streaming_body(port, end, tally, source, head, limit=300 << 20):
    """Headers, then up to 300 MB of body as fast as the server takes it."""
    chunk = (b"4000\r\n" + b"x" * 0x4000 + b"\r\n") if b"chunked" in head else b"x" * 0x4000
    while running(end):
        sent, st, n = 0, 0, 0
        try:
            s = connect(port, source)
        except OSError:
            tally.add(0)
            time.sleep(0.05)
            continue
        try:
            s.sendall(head)
            while sent < limit and running(end):
                s.sendall(chunk)
                sent += len(chunk)
        except OSError:
            pass  # the server stopped reading: its refusal may still be there to read
        st, n = read_reply(s)
        s.close()
        tally.add(st, n, sent)
        time.sleep(0.05)


def join_flood(port, end, tally, source):
    rng = random.Random(source)
    while running(end):
        try:
            s = connect(port, source)
            while running(end):
                body = json.dumps({"participant": f"flood{rng.getrandbits(48):x}"}).encode()
                s.sendall(b"POST /api/join HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                          b"Content-Length: " + str(len(body)).encode() + b"\r\n\r\n" + body)
                st, n = read_reply(s)
                tally.add(st, n, len(body))
                if st == 0:
                    break
            s.close()
        except OSError:
            tally.add(0)


def main():
    port, seconds = int(sys.argv[1]), float(sys.argv[2])
    end = time.time() + seconds
    ranges = "bytes=" + ",".join(["0-"] * 1000)
    ranges = ranges[:8000].rstrip(",-") + "-"
    many = b"GET / HTTP/1.1\r\nHost: x\r\n" + b"X-B: 1\r\n" * 10000 + b"\r\n"
    tallies, threads = [], []

    def start(name, n, fn, *args):
        t = Tally(name)
        tallies.append(t)
        for i in range(n):
            threads.append(threading.Thread(target=fn, args=(port, end, t) + args, daemon=True))

    start("64 slow-header connections", 64, slow_headers, "127.0.0.2")
    start("multi-range GETs (1,000 ranges)", 2, request_loop, "127.0.0.3",
          lambda: f"GET /movies/0.mp4 HTTP/1.1\r\nHost: x\r\nRange: {ranges}\r\n\r\n".encode())
    start("chunked 300 MB POSTs", 1, streaming_body, "127.0.0.4",
          b"POST /api/join HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
          b"Transfer-Encoding: chunked\r\n\r\n")
    start("length-less 300 MB POSTs", 1, streaming_body, "127.0.0.5",
          b"POST /api/join HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n\r\n")
    start("10,000-header requests", 2, request_loop, "127.0.0.6", lambda: many)
    for k in range(4):
        start(f"join flood from 127.0.0.{7 + k}", 2, join_flood, f"127.0.0.{7 + k}")
    signal.signal(signal.SIGTERM, lambda *_: STOP.set())
    for t in threads:
        t.start()
    while any(t.is_alive() for t in threads) and time.time() < end + 15:
        time.sleep(0.2)
    for t in tallies:
        print("attack: " + t.line())


if __name__ == "__main__":
    main()
