"""Another origin's page against the panel, in headless Chromium (skipped without it): the page,
served by this test from http://localhost:PORT (a second origin and site), does what the issue-26
attacks did: a no-cors text/plain fetch carrying a smuggled request, a no-cors command, a form
posted into a hidden frame, a command with a guessed secret, a read of the panel's page, and the
panel in a hidden 1-pixel frame. None may change the simulation, read the secret or show the panel
in the frame. Every step bounded in time; 127.0.0.1 and localhost only.
"""
import http.server
import json
import os
import threading
import time
import urllib.request

import pytest

from conftest import chromium_args
from test_fly import Fly

ATTACK = r"""<!doctype html><html><body>
<script>
const P = 'http://127.0.0.1:@PORT@';
const smuggled = 'POST /api/environment HTTP/1.1\r\nHost: 127.0.0.1:@PORT@\r\nContent-Type: application/json\r\n' +
                 'Content-Length: 40\r\n\r\n{"wind_from_deg":123,"wind_speed_kt":32}';
window.results = {};
async function attempt(name, f) { try { window.results[name] = await f(); } catch (e) { window.results[name] = 'blocked'; } }
async function go() {
  await attempt('smuggle', async () => { await fetch(P + '/api/environment', { method: 'POST', mode: 'no-cors', body: smuggled }); return 'sent'; });
  await attempt('freeze', async () => { await fetch(P + '/api/freeze', { method: 'POST', mode: 'no-cors', body: '{"frozen":true}' }); return 'sent'; });
  await attempt('guess', async () => (await fetch(P + '/api/reset', { method: 'POST',
      headers: { 'Content-Type': 'application/json', 'X-B720-Token': '0'.repeat(32) }, body: '{}' })).status);
  await attempt('read', async () => (await (await fetch(P + '/')).text()).slice(0, 40));
  document.getElementById('form').submit();
  window.results.done = true;
}
window.addEventListener('load', go);
</script>
<iframe id="framed" src="http://127.0.0.1:@PORT@/?click=ap-disc" style="width:1px;height:1px;opacity:0"></iframe>
<form id="form" method="POST" action="http://127.0.0.1:@PORT@/api/reset" enctype="text/plain" target="sink">
<input type="hidden" name='{"x":"' value='"}'></form>
<iframe name="sink" style="width:1px;height:1px"></iframe>
</body></html>
"""


def serve(page):
    class Handler(http.server.BaseHTTPRequestHandler):
        def do_GET(self):
            body = page.encode()
            self.send_response(200)
            self.send_header("Content-Type", "text/html; charset=utf-8")
            self.send_header("Content-Length", str(len(body)))
            self.end_headers()
            self.wfile.write(body)

        def log_message(self, *a):
            pass

    srv = http.server.ThreadingHTTPServer(("127.0.0.1", 0), Handler)
    threading.Thread(target=srv.serve_forever, daemon=True).start()
    return srv


def framed_documents(profile, panel_port):
    """What each frame of the panel's address holds, read through its own DevTools target."""
    from cdp import WebSocket
    with open(os.path.join(str(profile), "DevToolsActivePort")) as fh:
        port = int(fh.readline())
    with urllib.request.urlopen("http://127.0.0.1:%d/json/list" % port, timeout=5) as r:
        targets = json.loads(r.read())
    out = []
    for t in targets:
        if t.get("type") != "iframe" or not t.get("url", "").startswith("http://127.0.0.1:%d/?" % panel_port):
            continue
        ws = WebSocket(t["webSocketDebuggerUrl"])
        try:
            ws.send(json.dumps({"id": 1, "method": "Runtime.evaluate", "params": {"returnByValue": True, "expression":
                    "({panel: !!document.getElementById('panel'), buttons: document.querySelectorAll('button').length})"}}))
            while True:
                m = json.loads(ws.recv())
                if m.get("id") == 1:
                    out.append(m["result"]["result"]["value"])
                    break
        finally:
            ws.close()
    return out


def test_another_origins_page_cannot_act_read_or_frame(chromium, tmp_path):
    from cdp import Browser
    f = Fly(tmp_path, "--panel", "0", "--time-scale", "1")
    srv = None
    browser = None
    try:
        s0 = f.wait_for(lambda s: s["t_s"] > 0.5 and s["ap"]["pitch_engaged"])
        srv = serve(ATTACK.replace("@PORT@", str(f.port)))
        browser = Browser(chromium_args(chromium, tmp_path / "profile"), tmp_path / "profile")
        browser.call("Page.enable")
        browser.call("Page.navigate", url="http://localhost:%d/attack.html" % srv.server_address[1])
        browser.wait_for("window.results && window.results.done === true", timeout=15)
        results = browser.eval("JSON.parse(JSON.stringify(window.results))")
        time.sleep(2.0)  # the form's post, the frame's load
        framed = framed_documents(tmp_path / "profile", f.port)
        s1 = f.state()
    finally:
        if browser:
            browser.close()
        if srv:
            srv.shutdown()
        rc, _out, _err = f.stop()
    # The no-cors requests are sent (a browser allows them) and do nothing; their opaque replies
    # are withheld from the page too (Cross-Origin-Resource-Policy: the fetch rejects).
    assert results["smuggle"] in ("sent", "blocked") and results["freeze"] in ("sent", "blocked"), results
    # A header needs a preflight the panel never answers; the page cannot be read from another origin.
    assert results["guess"] == "blocked" and results["read"] == "blocked", results
    assert s1["weather"]["wind_speed_kt"] == s0["weather"]["wind_speed_kt"], s1["weather"]
    assert s1["frozen"] is False
    assert s1["t_s"] > s0["t_s"], "a reset would have restarted the run"
    assert s1["ap"]["pitch_engaged"] and s1["ap"]["roll_engaged"], s1["ap"]
    # The framed panel is refused (X-Frame-Options / frame-ancestors): its frame holds Chromium's
    # error page, not the panel's.
    assert framed, "no frame of the panel's address"
    assert all(d == {"panel": False, "buttons": 0} for d in framed), framed
