"""The panel's HTTP API as a client of the real binary uses it: its commands carry the secret the
served page holds (X-B720-Token, read from GET / as the page does), and every call is bounded."""
import json
import re
import urllib.error
import urllib.request

_tokens = {}


def token(port):
    """The panel's per-process secret, from the page it serves (cached per port)."""
    if port not in _tokens:
        with urllib.request.urlopen(f"http://127.0.0.1:{port}/", timeout=5) as r:
            m = re.search(r'<meta name="b720-token" content="([0-9a-f]{32})">', r.read().decode())
        assert m, "the served page carries no token"
        _tokens[port] = m.group(1)
    return _tokens[port]


def request(port, path, body=None, timeout=5, headers=None):
    """GET (body None) or POST as JSON with the token; (status, reply object)."""
    h = {} if body is None else {"Content-Type": "application/json", "X-B720-Token": token(port)}
    h.update(headers or {})
    data = None if body is None else json.dumps(body).encode()
    req = urllib.request.Request(f"http://127.0.0.1:{port}{path}", data=data, method="GET" if body is None else "POST", headers=h)
    try:
        with urllib.request.urlopen(req, timeout=timeout) as r:
            return r.status, json.loads(r.read())
    except urllib.error.HTTPError as e:
        return e.code, json.loads(e.read())
