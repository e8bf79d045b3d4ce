"""A JSON controls packet (b720 fly --controls-in) with a NUL then garbage is refused (issue 26):
nlohmann's lexer ended the input at the NUL, so `{"column_in": 2}\\0garbage` moved the column."""
import csv
import json
import os
import re
import signal
import socket
import subprocess
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
B720 = os.environ.get("B720_BIN", os.path.join(ROOT, "build", "b720"))
APPROACH = os.path.join(ROOT, "scenarios", "approach.yaml")


def free_udp_port():
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def test_a_nul_then_garbage_is_refused(tmp_path):
    port = free_udp_port()
    p = subprocess.Popen([B720, "fly", APPROACH, "--controls-in", str(port), "--time-scale", "4", "-o", str(tmp_path / "r.csv"),
                          "--summary", str(tmp_path / "s.json")], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        # Sent for 2 s: some land after the socket is bound however slow the start (a sanitizer's).
        time.sleep(0.5)
        tx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        for _ in range(100):
            tx.sendto(b'{"column_in": 2.0}\x00{"column_in": garbage', ("127.0.0.1", port))
            time.sleep(0.02)
        time.sleep(0.5)
    finally:
        p.send_signal(signal.SIGINT)
        p.communicate(timeout=30)
    assert p.returncode == 130
    cols = [float(r["column_in"]) for r in csv.DictReader(open(tmp_path / "r.csv"))]
    assert 2.0 not in cols, "the packet before the NUL was taken"
    whats = [e["event"] for e in json.loads((tmp_path / "s.json").read_text())["mode_events"]]
    # Logged at most once a second with the count (under a sanitizer several may share a step).
    assert any(re.fullmatch(r"JSON controls: \d+ packets? refused \(the last: not JSON: a NUL byte at offset 18\)", w) for w in whats), whats
