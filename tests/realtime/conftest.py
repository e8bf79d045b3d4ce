"""Fixtures for the panel tests: the mock server (tools/panel_mock_server.py) on a free port of
127.0.0.1, and a headless Chromium (skipped when none is installed: apt-get install chromium).
Every subprocess is bounded in time; the server also stops itself after --seconds.
"""
import html.parser
import json
import os
import queue
import shutil
import subprocess
import sys
import threading
import urllib.error
import urllib.request

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
MOCK = os.path.join(ROOT, "tools", "panel_mock_server.py")
PANEL_DIR = os.path.join(ROOT, "runtime", "panel", "src", "page")


def find_chromium():
    for name in ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable"):
        path = shutil.which(name)
        if path:
            return path
    return None


class MockServer:
    def __init__(self, seconds=120, time_scale=5.0):
        self.proc = subprocess.Popen(
            [sys.executable, "-B", MOCK, "--port", "0", "--seconds", str(seconds), "--time-scale", str(time_scale)],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        lines = queue.Queue()
        threading.Thread(target=lambda: lines.put(self.proc.stdout.readline()), daemon=True).start()
        # drain stderr (the POST log) so the pipe never fills
        threading.Thread(target=self.proc.stderr.read, daemon=True).start()
        try:
            first = lines.get(timeout=15)
        except queue.Empty:
            self.stop()
            raise RuntimeError("the mock server did not start within 15 s")
        if not first.startswith("listening on http://127.0.0.1:"):
            self.stop()
            raise RuntimeError("unexpected first line from the mock server: %r" % first)
        self.url = first.split("listening on ", 1)[1].strip()
        assert self.url.startswith("http://127.0.0.1:")

    def get(self, path):
        with urllib.request.urlopen(self.url + path.lstrip("/"), timeout=10) as r:
            return json.loads(r.read())

    def post(self, path, body):
        """The reply object (whatever the HTTP status); the status in self.last_status."""
        req = urllib.request.Request(self.url + path.lstrip("/"), data=json.dumps(body).encode(),
                                     headers={"Content-Type": "application/json"}, method="POST")
        try:
            with urllib.request.urlopen(req, timeout=10) as r:
                self.last_status = r.status
                return json.loads(r.read())
        except urllib.error.HTTPError as e:
            self.last_status = e.code
            return json.loads(e.read())

    def stop(self):
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(timeout=5)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(timeout=5)


@pytest.fixture
def mock_server():
    server = MockServer()
    yield server
    server.stop()


@pytest.fixture(scope="session")
def chromium():
    path = find_chromium()
    if not path:
        pytest.skip("no chromium (apt-get install chromium)")
    return path


def chromium_args(chrome, profile_dir):
    return [chrome, "--headless=new", "--no-sandbox", "--disable-gpu", "--no-first-run", "--no-default-browser-check",
            "--disable-extensions", "--disable-background-networking", "--user-data-dir=" + str(profile_dir),
            "--window-size=1280,800", "--hide-scrollbars"]


def dump_dom(chrome, url, profile_dir, budget_ms=3000, timeout_s=90):
    """The DOM after `budget_ms` of virtual time (the stream must end: use count=N)."""
    r = subprocess.run(chromium_args(chrome, profile_dir) + ["--virtual-time-budget=%d" % budget_ms, "--dump-dom", url],
                       capture_output=True, text=True, timeout=timeout_s)
    assert r.returncode == 0, r.stderr[-2000:]
    assert "<html" in r.stdout, r.stderr[-2000:]
    return r.stdout


class DomIndex(html.parser.HTMLParser):
    """id -> {"tag", "attrs", "text"} (the element's text content) for every element with an id."""
    VOID = {"area", "base", "br", "col", "embed", "hr", "img", "input", "link", "meta", "source", "track", "wbr"}

    def __init__(self, text):
        super().__init__(convert_charrefs=True)
        self.ids = {}
        self.by_tag = {}
        self.stack = []
        self.feed(text)

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        node = {"tag": tag, "attrs": a, "text": "", "children": []}
        if self.stack:
            self.stack[-1]["children"].append(node)
        if "id" in a:
            self.ids[a["id"]] = node
        self.by_tag.setdefault(tag, []).append(node)
        if tag not in self.VOID:
            self.stack.append(node)

    def handle_startendtag(self, tag, attrs):
        self.handle_starttag(tag, attrs)
        if tag not in self.VOID and self.stack and self.stack[-1]["tag"] == tag:
            self.stack.pop()

    def handle_endtag(self, tag):
        for i in range(len(self.stack) - 1, -1, -1):
            if self.stack[i]["tag"] == tag:
                del self.stack[i:]
                return

    def handle_data(self, data):
        for node in self.stack:
            node["text"] += data
