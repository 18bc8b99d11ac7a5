#!/usr/bin/python3
"""Opens a page in headless Chromium and reports what a reader's browser makes of it.

Used by tests/cli/report_browser_test.cpp (and the loop video's <track> test): the page's
folder is served over HTTP on 127.0.0.1 (as "served as it is"), Chromium is driven through
--remote-debugging-pipe (the DevTools protocol on fds 3 and 4, no network, no npm package),
and the script prints one JSON object:

  {"images": [{"src", "width", "height", "complete"}],   <img>s, then <video> posters
   "videos": [{"src", "duration", "width", "height", "error", "data": {...}}],
   "tracks": [{"src", "state", "cues"}],            state 2: loaded, 3: failed
   "links": [{"href", "status"}],                     every <a href> but #fragments
   "console": ["..."],                                errors, exceptions and failed loads
   "elapsed_s": 1.23}

With --screenshot PATH it also writes a PNG of the page (the test asks for one when it
fails). Exit 0 when the page was inspected (the test judges the result), 2 on misuse, 3 when
Chromium could not be driven. Standard library only (Debian's /usr/bin/python3).
"""

import argparse
import base64
import functools
import http.server
import json
import os
import shutil
import subprocess
import sys
import tempfile
import threading
import time

CHECK = r"""
(async () => {
  const settle = (p, ms) => Promise.race([p, new Promise(r => setTimeout(() => r(null), ms))]);
  const images = [...document.images].map(i => ({
    src: i.getAttribute('src'), width: i.naturalWidth, height: i.naturalHeight,
    complete: i.complete}));
  // A video's poster is an image too: load it as one.
  const posters = await Promise.all([...document.querySelectorAll('video[poster]')].map(v =>
    settle(new Promise(res => {
      const i = new Image();
      const info = () => ({src: v.getAttribute('poster'), width: i.naturalWidth,
                           height: i.naturalHeight, complete: i.complete, poster: true});
      i.onload = () => res(info());
      i.onerror = () => res(info());
      i.src = v.poster;
    }), 15000)));
  images.push(...posters);
  const videos = await Promise.all([...document.querySelectorAll('video')].map(v =>
    settle(new Promise(res => {
      const info = () => ({src: v.currentSrc, duration: v.duration, width: v.videoWidth,
                           height: v.videoHeight, error: v.error ? v.error.code : 0,
                           data: {...v.dataset}});
      if (v.readyState >= 1) return res(info());
      v.addEventListener('loadedmetadata', () => res(info()));
      v.addEventListener('error', () => res(info()));
      v.load();
    }), 15000)));
  const tracks = await Promise.all([...document.querySelectorAll('track')].map(t =>
    settle(new Promise(res => {
      const info = () => ({src: t.getAttribute('src'), state: t.readyState,
                           cues: t.track.cues ? t.track.cues.length : -1});
      if (t.readyState >= 2) return res(info());
      t.addEventListener('load', () => res(info()));
      t.addEventListener('error', () => res(info()));
      if (t.track.mode === 'disabled') t.track.mode = 'hidden';
    }), 15000)));
  const hrefs = [...document.querySelectorAll('a[href]')].map(a => a.getAttribute('href'))
      .filter(h => !h.startsWith('#'));
  const links = await Promise.all([...new Set(hrefs)].map(h =>
    fetch(h, {method: 'HEAD'}).then(r => ({href: h, status: r.status}))
      .catch(e => ({href: h, status: 0, error: String(e)}))));
  return JSON.stringify({images, videos, tracks, links});
})()
"""


class Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


def serve(folder):
    handler = functools.partial(Quiet, directory=folder)
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    return server


class DevTools:
    """The DevTools protocol over Chromium's pipe: JSON messages ended by a NUL byte."""

    def __init__(self, chromium, profile):
        to_chrome_r, self.to_chrome = os.pipe()
        self.from_chrome, from_chrome_w = os.pipe()
        # Out of the way of 3 and 4, which the child needs for the pipe.
        keep_r = os.dup2(to_chrome_r, 100)
        keep_w = os.dup2(from_chrome_w, 101)
        os.close(to_chrome_r)
        os.close(from_chrome_w)

        def child_fds():
            os.dup2(keep_r, 3)
            os.dup2(keep_w, 4)

        args = [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                "--no-first-run", "--disable-background-networking",
                "--disable-component-update", "--disable-sync", "--mute-audio",
                "--autoplay-policy=no-user-gesture-required", "--hide-scrollbars",
                "--user-data-dir=" + profile, "--remote-debugging-pipe", "about:blank"]
        self.proc = subprocess.Popen(args, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                                     stderr=subprocess.DEVNULL, pass_fds=(3, 4),
                                     preexec_fn=child_fds)
        os.close(keep_r)
        os.close(keep_w)
        self.buffer = b""
        self.next_id = 0
        self.events = []

    def send(self, method, params=None, session=None):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        os.write(self.to_chrome, json.dumps(message).encode() + b"\0")
        return self.next_id

    def read(self, deadline):
        while b"\0" not in self.buffer:
            if time.time() > deadline:
                raise TimeoutError("Chromium did not answer in time")
            chunk = os.read(self.from_chrome, 1 << 16)
            if not chunk:
                raise EOFError("Chromium closed its pipe")
            self.buffer += chunk
        text, self.buffer = self.buffer.split(b"\0", 1)
        return json.loads(text)

    def call(self, method, params=None, session=None, timeout=30):
        wanted = self.send(method, params, session)
        deadline = time.time() + timeout
        while True:
            message = self.read(deadline)
            if message.get("id") == wanted:
                if "error" in message:
                    raise RuntimeError(method + ": " + json.dumps(message["error"]))
                return message.get("result", {})
            self.events.append(message)

    def wait_for(self, method, timeout=30):
        deadline = time.time() + timeout
        for k, message in enumerate(self.events):
            if message.get("method") == method:
                return self.events.pop(k)
        while True:
            message = self.read(deadline)
            if message.get("method") == method:
                return message
            self.events.append(message)

    def close(self):
        try:
            self.send("Browser.close")
            self.proc.wait(timeout=10)
        except Exception:
            self.proc.kill()
            self.proc.wait()


def console_errors(events):
    errors = []
    for e in events:
        method, params = e.get("method"), e.get("params", {})
        if method == "Runtime.consoleAPICalled" and params.get("type") in ("error", "assert"):
            errors.append(" ".join(str(a.get("value", a.get("description", "")))
                                   for a in params.get("args", [])))
        elif method == "Runtime.exceptionThrown":
            errors.append(params.get("exceptionDetails", {}).get("text", "exception"))
        elif method == "Log.entryAdded" and params.get("entry", {}).get("level") == "error":
            entry = params["entry"]
            errors.append(entry.get("text", "") + " " + entry.get("url", ""))
    return errors


def inspect(page, chromium, screenshot):
    started = time.time()
    folder, name = os.path.split(os.path.abspath(page))
    server = serve(folder)
    profile = tempfile.mkdtemp(prefix="loopscope-chromium-")
    tools = DevTools(chromium, profile)
    try:
        target = tools.call("Target.createTarget", {"url": "about:blank"})["targetId"]
        session = tools.call("Target.attachToTarget", {"targetId": target, "flatten": True})[
            "sessionId"]
        for domain in ("Page", "Runtime", "Log"):
            tools.call(domain + ".enable", session=session)
        tools.call("Emulation.setDeviceMetricsOverride",
                   {"width": 1280, "height": 900, "deviceScaleFactor": 1, "mobile": False},
                   session=session)
        url = "http://127.0.0.1:%d/%s" % (server.server_address[1], name)
        tools.call("Page.navigate", {"url": url}, session=session)
        tools.wait_for("Page.loadEventFired")
        value = tools.call("Runtime.evaluate", {"expression": CHECK, "awaitPromise": True,
                                                "returnByValue": True}, session=session,
                           timeout=60)["result"]["value"]
        result = json.loads(value)
        if screenshot:
            shot = tools.call("Page.captureScreenshot", {"format": "png",
                                                        "captureBeyondViewport": True},
                              session=session)
            with open(screenshot, "wb") as f:
                f.write(base64.b64decode(shot["data"]))
        result["console"] = console_errors(tools.events)
        result["elapsed_s"] = round(time.time() - started, 3)
        return result
    finally:
        tools.close()
        server.shutdown()
        shutil.rmtree(profile, ignore_errors=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("page", help="the HTML file to open")
    parser.add_argument("--chromium", default="/usr/bin/chromium")
    parser.add_argument("--screenshot", help="write a PNG of the page here")
    args = parser.parse_args()
    if not os.path.isfile(args.page):
        print("no such page: " + args.page, file=sys.stderr)
        return 2
    try:
        print(json.dumps(inspect(args.page, args.chromium, args.screenshot)))
    except Exception as e:  # the test reports what went wrong
        print("cannot drive Chromium: %s: %s" % (type(e).__name__, e), file=sys.stderr)
        return 3
    return 0


if __name__ == "__main__":
    sys.exit(main())
