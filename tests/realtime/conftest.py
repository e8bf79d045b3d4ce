"""Fixtures for the panel tests: a headless Chromium (skipped when none is installed: apt-get install
chromium) loading the page the b720 binary serves (`b720 fly ... --panel 0`, test_fly.Fly), with
two test hooks injected before the page's own scripts: a log of every POST the page sends with the
binary's reply (window.__posts), and an optional filter of the states the page receives (to show
it a server that sends null). Every subprocess is bounded in time; 127.0.0.1 only.
"""
import html.parser
import json
import os
import shutil
import time

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
PANEL_DIR = os.path.join(ROOT, "runtime", "panel", "src", "page")


def find_chromium():
    for name in ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable"):
        path = shutil.which(name)
        if path:
            return path
    return None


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


# Injected before the page's scripts: every POST the page makes, its body, when it was sent (wall_s,
# the page's clock) and the server's reply; and, when window.__filter is set, each state passed
# through it before the page sees it.
HOOKS = r"""
window.__posts = [];
(() => {
  const realFetch = window.fetch.bind(window);
  window.fetch = async (path, opt) => {
    if (!opt || opt.method !== 'POST') return realFetch(path, opt);
    const rec = { path: String(path), body: JSON.parse(opt.body), wall_s: performance.now() / 1000, status: null, reply: null };
    window.__posts.push(rec);
    const r = await realFetch(path, opt);
    rec.status = r.status;
    try { rec.reply = await r.clone().json(); } catch (e) { rec.reply = null; }
    return r;
  };
  const RealES = window.EventSource;
  window.EventSource = class extends RealES {
    addEventListener(type, fn, o) {
      if (type !== 'state') return super.addEventListener(type, fn, o);
      return super.addEventListener(type, (ev) => fn(window.__filter ? { data: JSON.stringify(window.__filter(JSON.parse(ev.data))) } : ev), o);
    }
  };
})();
"""


class Page:
    """Headless Chromium on a page of a running b720's panel (port), over the DevTools protocol."""

    def __init__(self, chrome, profile_dir, port, query="", state_filter=None):
        from cdp import Browser
        self.port = port
        self.browser = Browser(chromium_args(chrome, profile_dir), profile_dir)
        self.mark = 0
        try:
            self.browser.call("Page.enable")
            self.browser.call("Emulation.setFocusEmulationEnabled", enabled=True)
            hooks = HOOKS + ("window.__filter = %s;" % state_filter if state_filter else "")
            self.browser.call("Page.addScriptToEvaluateOnNewDocument", source=hooks)
            self.browser.call("Page.navigate", url="http://127.0.0.1:%d/%s" % (port, ("?" + query) if query else ""))
        except Exception:
            self.close()
            raise

    def wait_for(self, expr, timeout=20.0):
        return self.browser.wait_for(expr, timeout=timeout)

    def eval(self, expr):
        return self.browser.eval(expr)

    def click_when_live(self, *ids):
        """Once the page shows the live state, clicks each element (its DOM click, through the
        DevTools protocol), a person's 300 ms apart."""
        self.wait_for("(() => { const e = document.getElementById('link-status'); return !!e && e.dataset.link === 'live'; })()")
        for i, el in enumerate(ids):
            if i:
                time.sleep(0.3)
            assert self.eval("(() => { const e = document.getElementById(%s); if (!e) return false; e.click(); return true; })()"
                             % json.dumps(el)), el

    def dom(self):
        return DomIndex(self.browser.eval("document.documentElement.outerHTML"))

    def posts(self, path=None):
        """The POSTs the page sent since the last call (of one path, if given), with the binary's replies."""
        allp = self.browser.eval("JSON.parse(JSON.stringify(window.__posts))")
        out, self.mark = allp[self.mark:], len(allp)
        return [p for p in out if path is None or p["path"] == path]

    def close(self):
        self.browser.close()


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
