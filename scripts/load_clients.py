#!/usr/bin/env python3
"""Load clients for scripts/load.sh that oha cannot play (standard library only).

  retry  URL BODY SECONDS CLIENTS
      CLIENTS threads POST BODY to URL/v1/analyze on keep-alive connections for
      SECONDS. A 503 is retried after its Retry-After. Reports the answers seen,
      the transport errors (a reset or broken pipe instead of an answer), and
      the time from first try to success.

  slow   URL BODY SECONDS STALLED PID
      Opens STALLED misbehaving connections (a third send nothing, a third a
      partial header, a third a header whose body never comes), plus one
      streamed 10,000-point sweep that is never read, while one ordinary
      client POSTs BODY in a loop. Samples the server's open files and RSS
      (/proc/PID) and reports how many stalled connections the server closed
      and how fast the ordinary client was served meanwhile.

Every request goes to the given loopback URL only.
"""

import http.client
import json
import os
import socket
import sys
import threading
import time
import urllib.parse


def percentile(xs, p):
    if not xs:
        return float("nan")
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(p / 100.0 * len(xs)))]


def connect(url):
    u = urllib.parse.urlparse(url)
    return http.client.HTTPConnection(u.hostname, u.port, timeout=30)


def retry_mode(url, body, seconds, clients):
    stop = time.monotonic() + seconds
    lock = threading.Lock()
    stats = {"200": 0, "503": 0, "other": 0, "transport_errors": 0, "retry_after_missing": 0}
    to_success = []

    def client():
        conn = connect(url)
        while time.monotonic() < stop:
            first = time.monotonic()
            while time.monotonic() < stop:
                try:
                    conn.request("POST", "/v1/analyze", body=body,
                                 headers={"content-type": "application/json"})
                    r = conn.getresponse()
                    r.read()
                except (ConnectionError, http.client.HTTPException, OSError):
                    with lock:
                        stats["transport_errors"] += 1
                    conn.close()
                    conn = connect(url)
                    continue
                if r.getheader("connection", "").lower() == "close":
                    conn.close()
                    conn = connect(url)
                if r.status == 200:
                    with lock:
                        stats["200"] += 1
                        to_success.append(time.monotonic() - first)
                    break
                if r.status == 503:
                    retry = r.getheader("retry-after")
                    with lock:
                        stats["503"] += 1
                        if retry is None:
                            stats["retry_after_missing"] += 1
                    time.sleep(float(retry or 1))
                    continue
                with lock:
                    stats["other"] += 1
                break
        conn.close()

    threads = [threading.Thread(target=client) for _ in range(clients)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    print(f"  clients {clients}, {seconds} s")
    print(f"  answers: 200 x{stats['200']}, 503 x{stats['503']} (Retry-After missing on "
          f"{stats['retry_after_missing']}), other x{stats['other']}")
    print(f"  transport errors (reset / broken pipe instead of an answer): {stats['transport_errors']}")
    print(f"  successes per second: {stats['200'] / seconds:.1f}")
    print(f"  time to success incl. retries: p50 {percentile(to_success, 50) * 1e3:.0f} ms, "
          f"p99 {percentile(to_success, 99) * 1e3:.0f} ms, max {max(to_success or [0]) * 1e3:.0f} ms")


def proc_sample(pid):
    try:
        fds = len(os.listdir(f"/proc/{pid}/fd"))
        with open(f"/proc/{pid}/status") as f:
            rss = next(int(l.split()[1]) for l in f if l.startswith("VmRSS:"))
        return fds, rss
    except OSError:
        return None, None


def slow_mode(url, body, seconds, stalled, pid):
    u = urllib.parse.urlparse(url)
    addr = (u.hostname, u.port)
    socks = []
    opened = time.monotonic()
    refused_at_once = 0
    for i in range(stalled):
        s = socket.socket()
        s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
        try:
            s.connect(addr)
            if i % 3 == 1:
                s.sendall(b"POST /v1/analyze HTTP/1.1\r\nHost: x\r\nContent-Le")
            elif i % 3 == 2:
                s.sendall(b"POST /v1/analyze HTTP/1.1\r\nHost: x\r\ncontent-type: application/json\r\n"
                          b"Content-Length: 5000\r\n\r\n{\"sail\": ")
        except OSError:
            refused_at_once += 1
            s.close()
            continue
        s.setblocking(False)
        socks.append(s)
    # One streamed sweep that is never read.
    values = [0.3 + 0.6 * i / 10000 for i in range(10000)]
    base = json.loads(body)
    sweep = json.dumps({"base": base, "grid": [{"pointer": "/control/value", "values": values}],
                        "output": "full"}).encode()
    sw = socket.socket()
    sw.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
    sw.connect(addr)
    sw.sendall(b"POST /v1/sweep HTTP/1.1\r\nHost: x\r\ncontent-type: application/json\r\n"
               b"accept: application/x-ndjson\r\nContent-Length: " + str(len(sweep)).encode()
               + b"\r\n\r\n" + sweep)

    stop = time.monotonic() + seconds
    served, failed, latencies = 0, 0, []
    samples = []
    closed_at = {}
    conn = connect(url)
    while time.monotonic() < stop:
        t0 = time.monotonic()
        try:
            conn.request("POST", "/v1/analyze", body=body, headers={"content-type": "application/json"})
            r = conn.getresponse()
            r.read()
            if r.getheader("connection", "").lower() == "close":
                conn.close()
                conn = connect(url)
            if r.status == 200:
                served += 1
                latencies.append(time.monotonic() - t0)
            else:
                failed += 1
        except (ConnectionError, http.client.HTTPException, OSError):
            failed += 1
            conn.close()
            conn = connect(url)
        for k, s in enumerate(socks):
            if k in closed_at:
                continue
            try:
                data = s.recv(65536)
                if data == b"":
                    closed_at[k] = time.monotonic() - opened
                else:
                    # A 408 before the close is fine; keep reading until EOF.
                    pass
            except BlockingIOError:
                pass
            except OSError:
                closed_at[k] = time.monotonic() - opened
        samples.append((time.monotonic() - opened,) + proc_sample(pid))
        time.sleep(0.05)
    fds = [f for _, f, _ in samples if f is not None]
    rss = [r for _, _, r in samples if r is not None]
    print(f"  stalled connections: {stalled} attempted, {len(socks)} connected "
          f"({refused_at_once} refused at connect)")
    print(f"  closed by the server within {seconds} s: {len(closed_at)} of {len(socks)}"
          + (f", median after {percentile(list(closed_at.values()), 50):.1f} s" if closed_at else ""))
    print(f"  server open files: max {max(fds or [0])}, last {fds[-1] if fds else '?'}; "
          f"RSS max {max(rss or [0]) / 1024:.0f} MiB, last {(rss[-1] if rss else 0) / 1024:.0f} MiB")
    print(f"  ordinary client meanwhile: {served} served, {failed} failed, p50 "
          f"{percentile(latencies, 50) * 1e3:.0f} ms, p99 {percentile(latencies, 99) * 1e3:.0f} ms")
    for s in socks:
        s.close()
    sw.close()


def main():
    mode = sys.argv[1]
    if mode == "retry":
        url, body, seconds, clients = sys.argv[2], open(sys.argv[3], "rb").read(), float(sys.argv[4]), int(sys.argv[5])
        retry_mode(url, body, seconds, clients)
    elif mode == "slow":
        url, body, seconds, stalled, pid = (sys.argv[2], open(sys.argv[3], "rb").read(), float(sys.argv[4]),
                                            int(sys.argv[5]), int(sys.argv[6]))
        slow_mode(url, body, seconds, stalled, pid)
    else:
        sys.exit(f"unknown mode {mode}")


if __name__ == "__main__":
    main()
