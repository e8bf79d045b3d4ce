#!/usr/bin/env python3
"""Floods a running `b720 fly` the way issue 26's hostile user did, for a bounded time, to measure
what it does to real time (docs/performance.md): valid packets at a fixed rate on --ctrls-in
(FlightGear's native controls, v27) and --controls-in (2 KB JSON controls), and slow clients on
the panel that send a request a byte at a time. 127.0.0.1 only; stops by itself.

  tools/live_flood.py --ctrls-in 5601 --controls-in 5602 --panel 8720 --rate 100000 --slow 200 --seconds 60
"""
import argparse
import json
import socket
import struct
import threading
import time

CTRLS_VERSION, CTRLS_SIZE = 27, 744  # FGNetCtrls v27 (runtime/realtime/src/ctrls_packet.cc)


def ctrls_packet():
    """A valid FGNetCtrls: version, neutral surfaces, four engines at 0.6 throttle."""
    b = bytearray(CTRLS_SIZE)
    struct.pack_into(">I", b, 0, CTRLS_VERSION)
    return bytes(b)


def json_packet():
    msg = {"column_in": 0.0, "wheel_deg": 0.0, "pedal_in": 0.0}
    text = json.dumps(msg)
    return (text[:-1] + " " * (2000 - len(text)) + "}").encode()  # 2 KB, still valid JSON


def flood(port, packet, rate, until):
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sent, t0, burst = 0, time.monotonic(), 500
    while time.monotonic() < until:
        for _ in range(burst):
            try:
                s.sendto(packet, ("127.0.0.1", port))
            except OSError:
                pass
        sent += burst
        ahead = sent / rate - (time.monotonic() - t0)
        if ahead > 0:
            time.sleep(ahead)
    return sent


def slow_client(port, until):
    request = b"GET /api/state HTTP/1.1\r\nHost: 127.0.0.1\r\n"
    while time.monotonic() < until:
        try:
            s = socket.create_connection(("127.0.0.1", port), timeout=5)
            for ch in request:
                if time.monotonic() >= until:
                    break
                s.sendall(bytes([ch]))
                time.sleep(0.5)
        except OSError:
            time.sleep(0.1)
        finally:
            try:
                s.close()
            except Exception:
                pass


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--ctrls-in", type=int)
    ap.add_argument("--controls-in", type=int)
    ap.add_argument("--panel", type=int)
    ap.add_argument("--rate", type=float, default=1e5, help="packets a second on each input")
    ap.add_argument("--slow", type=int, default=200, help="slow panel clients")
    ap.add_argument("--seconds", type=float, default=60.0)
    a = ap.parse_args()
    until = time.monotonic() + a.seconds
    threads, counts = [], {}
    for name, port, pkt in (("ctrls-in", a.ctrls_in, ctrls_packet()), ("controls-in", a.controls_in, json_packet())):
        if port:
            t = threading.Thread(target=lambda n=name, p=port, k=pkt: counts.__setitem__(n, flood(p, k, a.rate, until)))
            t.start()
            threads.append(t)
    if a.panel:
        for _ in range(a.slow):
            t = threading.Thread(target=slow_client, args=(a.panel, until), daemon=True)
            t.start()
    for t in threads:
        t.join()
    for n, c in counts.items():
        print(f"{n}: {c} packets in {a.seconds:g} s ({c / a.seconds:.0f} a second)")


if __name__ == "__main__":
    main()
