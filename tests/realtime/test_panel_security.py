"""The panel as an authenticated local service, attacked as another origin's page and a hostile
client would (issue 26), against the real binary on the loopback; every socket bounded in time.

A refused request's body never runs as a request of its own (the connection closes after the
refusal); a command needs the page's per-process secret; every response forbids framing; the Host
check holds in every bind mode, --panel-allow-host answering a name; slow clients cannot hold the
pool. The browser's side (a page of a second origin in headless Chromium) is
test_panel_cross_origin.py.
"""
import json
import re
import socket
import subprocess
import threading
import time
import urllib.request

import pytest

from panel_http import request, token
from test_fly import APPROACH, B720, Fly


@pytest.fixture
def panel(tmp_path):
    f = Fly(tmp_path, "--panel", "0", "--time-scale", "1")
    try:
        f.wait_for(lambda s: s["t_s"] > 0.2)
        yield f
    finally:
        f.stop()


def raw(port, data, timeout=4.0):
    """Sends `data` on one connection and reads until the server closes it (or the timeout)."""
    s = socket.create_connection(("127.0.0.1", port), timeout=timeout)
    s.sendall(data)
    out = b""
    end = time.time() + timeout
    try:
        while time.time() < end:
            chunk = s.recv(65536)
            if not chunk:
                return out, True
            out += chunk
    except socket.timeout:
        pass
    finally:
        s.close()
    return out, False


def http(method, path, host, headers=None, body=b""):
    h = {"Host": host, **(headers or {})}
    if body:
        h["Content-Length"] = str(len(body))
    return (f"{method} {path} HTTP/1.1\r\n" + "".join(f"{k}: {v}\r\n" for k, v in h.items()) + "\r\n").encode() + body


def test_a_refused_requests_body_never_runs_as_a_request(panel):
    # A cross-origin fetch(mode: "no-cors", text/plain) carried a whole request in its body: the
    # server ran it next on the same connection (the weather became 123/32 kt). Smuggled here with
    # the secret itself, the worst case: the connection closes after the refusal all the same.
    host = f"127.0.0.1:{panel.port}"
    weather = json.dumps({"wind_from_deg": 123, "wind_speed_kt": 32}).encode()
    inner = http("POST", "/api/environment", host, {"Content-Type": "application/json", "X-B720-Token": token(panel.port)}, weather)
    for outer_host, headers, status in (
        (host, {"Content-Type": "text/plain"}, b"415"),                                     # not JSON
        ("evil.example", {"Content-Type": "application/json"}, b"403"),                    # rebinding
        (host, {"Content-Type": "application/json"}, b"403"),                              # no secret
        (host, {"Content-Type": "application/json", "X-B720-Token": "0" * 32}, b"403"),    # a guess
    ):
        out, closed = raw(panel.port, http("POST", "/api/environment", outer_host, headers, inner))
        assert closed, (headers, out[:300])
        assert out.count(b"HTTP/1.1 ") == 1 and out.startswith(b"HTTP/1.1 " + status), (headers, out[:300])
        assert b"Connection: close" in out
    # A GET (whose body the server never reads) with one closes too.
    out, closed = raw(panel.port, http("GET", "/api/state", host, {}, inner))
    assert closed and out.startswith(b"HTTP/1.1 400") and out.count(b"HTTP/1.1 ") == 1, out[:300]
    time.sleep(0.2)
    assert panel.api("/api/state")["weather"]["wind_speed_kt"] != 32


def test_httplibs_own_refusals_close_too(panel):
    # A request line over httplib's 8 KiB limit is answered 414 by httplib before any routing;
    # its body then ran as the next request.
    host = f"127.0.0.1:{panel.port}"
    inner = http("GET", "/api/state", host)
    out, closed = raw(panel.port, http("POST", "/api/freeze?" + "a" * 9000, host, {"Content-Type": "text/plain"}, inner))
    assert closed and out.startswith(b"HTTP/1.1 414") and out.count(b"HTTP/1.1 ") == 1, out[:200]


def test_only_get_head_and_a_bounded_post_are_read(panel):
    # PUT, PATCH, DELETE and PRI bodies were read whole by httplib, unbounded without a length.
    host = f"127.0.0.1:{panel.port}"
    for method in ("PUT", "PATCH", "DELETE", "OPTIONS"):
        out, closed = raw(panel.port, http(method, "/api/freeze", host))
        assert closed and out.startswith(b"HTTP/1.1 405"), (method, out[:200])
    tok = {"Content-Type": "application/json", "X-B720-Token": token(panel.port)}
    for extra, status in (({"Transfer-Encoding": "chunked"}, b"411"), ({}, b"411"), ({"Content-Length": "99999999"}, b"413")):
        out, closed = raw(panel.port, http("POST", "/api/freeze", host, {**tok, **extra}))
        assert closed and out.startswith(b"HTTP/1.1 " + status), (extra, out[:200])


def test_a_fast_sender_is_cut_off_at_the_budget(panel):
    # Headers without end (no newline, or header after header) grew memory without bound.
    for head in (b"GET / HTTP/1.1\r\nX: ", b"GET / HTTP/1.1\r\n"):
        s = socket.create_connection(("127.0.0.1", panel.port), timeout=5)
        sent = 0
        try:
            s.sendall(head)
            chunk = (b"a" * 65536) if head.endswith(b": ") else (b"X-Pad: " + b"a" * 100 + b"\r\n") * 500
            while sent < 64 * 1024 * 1024:
                s.sendall(chunk)
                sent += len(chunk)
        except (BrokenPipeError, ConnectionResetError, socket.timeout):
            pass
        finally:
            s.close()
        assert sent < 8 * 1024 * 1024, (head, sent)  # cut off near the 80 KiB budget, not after 64 MiB
    assert panel.state()["t_s"] > 0


def test_commands_need_the_pages_secret(panel):
    tok = token(panel.port)
    assert re.fullmatch(r"[0-9a-f]{32}", tok)
    for headers, code in (({}, 403), ({"X-B720-Token": tok[:-1] + ("0" if tok[-1] != "0" else "1")}, 403), ({"X-B720-Token": tok}, 200)):
        req = urllib.request.Request(f"http://127.0.0.1:{panel.port}/api/freeze", data=b'{"frozen": false}', method="POST",
                                     headers={"Content-Type": "application/json", **headers})
        try:
            with urllib.request.urlopen(req, timeout=5) as r:
                got = r.status
        except urllib.error.HTTPError as e:
            got = e.code
            assert "X-B720-Token" in json.loads(e.read())["why"]
        assert got == code, headers
    # GET /index.html is the page, with the same secret
    with urllib.request.urlopen(f"http://127.0.0.1:{panel.port}/index.html", timeout=5) as r:
        assert tok in r.read().decode()


def test_every_response_forbids_framing_and_other_origins(panel):
    for path, host in (("/", None), ("/api/state", None), ("/main.js", None), ("/nowhere", None), ("/api/state", "evil.example")):
        req = urllib.request.Request(f"http://127.0.0.1:{panel.port}{path}", headers={"Host": host} if host else {})
        try:
            with urllib.request.urlopen(req, timeout=5) as r:
                h = r.headers
        except urllib.error.HTTPError as e:
            h = e.headers
        assert "frame-ancestors 'none'" in h["Content-Security-Policy"], path
        assert h["X-Frame-Options"] == "DENY" and h["X-Content-Type-Options"] == "nosniff", path
        assert h["Cross-Origin-Resource-Policy"] == "same-origin", path


def host_status(port, host):
    out, _ = raw(port, http("GET", "/api/state", host, {"Connection": "close"}), timeout=3)
    return int(out.split(b" ", 2)[1]) if out else None


@pytest.mark.parametrize("bind", ["127.0.0.1", "0.0.0.0", "0"])
def test_the_host_check_holds_in_every_bind_mode(tmp_path, bind):
    # --panel-bind 0.0.0.0 switched the check off (DNS rebinding exactly where the panel is on a
    # network); localhost's other spellings were refused.
    f = Fly(tmp_path, "--panel", "0", "--panel-bind", bind, "--panel-allow-host", "Sim.Example")
    try:
        f.wait_for(lambda s: s.get("t_s", 0) > 0)
        p = f.port
        for host in (f"127.0.0.1:{p}", f"localhost:{p}", "LOCALHOST", "localhost.", f"[::1]:{p}", "10.1.2.3", "sim.example", f"SIM.EXAMPLE.:{p}"):
            assert host_status(p, host) == 200, (bind, host)
        for host in ("evil.example", f"evil.example:{p}", "localhost.evil.example", "127.0.0.1.evil.example", "[::1].evil", "sim.example.evil"):
            assert host_status(p, host) == 403, (bind, host)
    finally:
        rc, _out, err = f.stop()
    everywhere = bind != "127.0.0.1"
    assert ("listens on every address" in err) == everywhere, err


def test_an_ipv6_panel_prints_a_url_that_opens(tmp_path):
    s = socket.socket(socket.AF_INET6, socket.SOCK_STREAM)
    try:
        s.bind(("::1", 0))
    except OSError:
        pytest.skip("no IPv6 loopback")
    finally:
        s.close()
    p = subprocess.Popen([B720, "fly", APPROACH, "--panel", "0", "--panel-bind", "::1"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        line = p.stdout.readline()
        m = re.fullmatch(r"panel: http://\[::1\]:(\d+)/\n", line)
        assert m, line
        with urllib.request.urlopen(f"http://[::1]:{m.group(1)}/api/state", timeout=5) as r:
            assert r.status == 200
    finally:
        p.kill()
        p.communicate(timeout=10)


def test_slow_clients_cannot_hold_the_pool(panel):
    # 200 clients sending a request a byte at a time held all 48 threads: the instructor's
    # commands timed out at 20 s. Each waits, at most, for the request deadline (2 s), and one
    # address's oldest waiting connection is closed for its newest.
    slow = []
    stop = threading.Event()

    def trickle(s):
        try:
            for ch in b"GET /api/state HTTP/1.1\r\nHost: 127.0.0.1\r\n":
                if stop.wait(0.5):
                    return
                s.sendall(bytes([ch]))
        except OSError:
            pass

    try:
        for _ in range(200):
            s = socket.create_connection(("127.0.0.1", panel.port), timeout=5)
            slow.append(s)
            threading.Thread(target=trickle, args=(s,), daemon=True).start()
        time.sleep(1.0)
        worst = 0.0
        for _ in range(5):
            t0 = time.time()
            code, reply = request(panel.port, "/api/freeze", {"frozen": False}, timeout=10)
            worst = max(worst, time.time() - t0)
            assert code == 200 and reply == {"ok": True}
            time.sleep(0.2)
        assert worst < 5.0, worst  # 20 s and more before; under 2 ms measured (docs/performance.md)
        # Every slow connection is closed within the deadline and the idle time.
        time.sleep(4.5)
        still = 0
        for s in slow:
            s.settimeout(0.05)
            try:
                while s.recv(4096):  # a refusal's bytes, then the close
                    pass
            except socket.timeout:
                still += 1  # open: nothing more, and no close
            except OSError:
                pass
        assert still == 0, still
    finally:
        stop.set()
        for s in slow:
            s.close()
    assert panel.state()["t_s"] > 0
