#!/usr/bin/env python3
"""viewer.html in a real browser: headless Chromium, driven over the DevTools protocol on a pipe
(--remote-debugging-pipe: fds 3 and 4, NUL-separated JSON), needs nothing beyond Debian.

    viewer_browser_test.py ZIPIT MESH LABELS WORKDIR [--keep-shots DIR]

Runs `zipit make MESH --labels LABELS` into WORKDIR, opens WORKDIR/viewer.html and checks:
  - no console error, no uncaught exception, the page's own state has no error and WebGL;
  - the 3D canvas is not blank (coloured ribbon pixels on a screenshot) and neither is the plan;
  - window.zipit.setZip(0.5) shows about half the ribbon: its ribbon pixels between 0.25 and
    0.8 of those at setZip(1), and fewer faces in the page's own count;
  - window.zipit.select(3) highlights piece 3 in both views: the plan holds pixels of its
    colour (none before), most coloured pixels of the 3D view have its hue, the info line names
    P3 and its sheet;
  - the URL hash drives the same (#zip=0.5&select=3).
Exit 0 when all hold; 1 with one line per failure (also when Chromium is missing).
"""
import base64
import colorsys
import fcntl
import json
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import time
import zlib


def fail_now(message):
    print("viewer_browser_test: FAIL: " + message)
    sys.exit(1)


# ---- PNG reading (8-bit RGB/RGBA, not interlaced: what Chromium writes), with zlib only
def read_png(data):
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("not a PNG")
    pos, idat, width = 8, [], None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or ctype not in (2, 6) or interlace:
                raise ValueError("unsupported PNG (depth %d, colour type %d)" % (depth, ctype))
            bpp = 3 if ctype == 2 else 4
        elif kind == b"IDAT":
            idat.append(body)
        pos += 12 + length
    raw = zlib.decompress(b"".join(idat))
    stride = width * bpp
    rows, prev = [], bytearray(stride)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        if f == 1:
            for i in range(bpp, stride):
                line[i] = (line[i] + line[i - bpp]) & 255
        elif f == 2:  # bytewise (a + b) mod 256 on the whole row at once, as big integers
            a, b = int.from_bytes(line, "little"), int.from_bytes(prev, "little")
            low = int.from_bytes(b"\x7f" * stride, "little")
            line = bytearray((((a & low) + (b & low)) ^ ((a ^ b) & ~low & ((1 << (8 * stride)) - 1))).to_bytes(stride, "little"))
        elif f == 3:
            for i in range(stride):
                left = line[i - bpp] if i >= bpp else 0
                line[i] = (line[i] + ((left + prev[i]) >> 1)) & 255
        elif f == 4:
            for i in range(stride):
                a = line[i - bpp] if i >= bpp else 0
                b, c = prev[i], prev[i - bpp] if i >= bpp else 0
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    return width, height, bpp, rows


def pixels(png, box):
    """RGB tuples inside box = (x0, y0, x1, y1) in image pixels."""
    width, height, bpp, rows = png
    x0, y0, x1, y1 = [int(round(v)) for v in box]
    for y in range(max(0, y0), min(height, y1)):
        row = rows[y]
        for x in range(max(0, x0), min(width, x1)):
            yield row[x * bpp], row[x * bpp + 1], row[x * bpp + 2]


def saturated(rgb):
    return max(rgb) - min(rgb) > 50


def hue_distance(a, b):
    d = abs(a - b)
    return min(d, 360 - d)


def count(png, box, colour=None):
    """In one pass over box: coloured (saturated) pixels, non-white pixels, pixels within 6 of
    `colour` per channel and coloured pixels within 20 degrees of its hue."""
    coloured = nonwhite = near = same_hue = 0
    hue = hue_of(colour) if colour else None
    for r, g, b in pixels(png, box):
        if r != 255 or g != 255 or b != 255:
            nonwhite += 1
        hi, lo = max(r, g, b), min(r, g, b)
        if hi - lo > 50:
            coloured += 1
            if colour:
                if abs(r - colour[0]) <= 6 and abs(g - colour[1]) <= 6 and abs(b - colour[2]) <= 6:
                    near += 1
                if hue_distance(hue_of((r, g, b)), hue) < 20:
                    same_hue += 1
    return coloured, nonwhite, near, same_hue


# ---- the DevTools protocol over a pipe
class Browser:
    def __init__(self, chromium, width, height):
        self.profile = tempfile.mkdtemp(prefix="zipit-chromium-")
        to_chrome_r, self.to_chrome = os.pipe()
        self.from_chrome, from_chrome_w = os.pipe()
        # Chromium reads commands on fd 3 and answers on fd 4. The child's ends are moved above
        # 4 first so placing one cannot overwrite the other.
        high = [fcntl.fcntl(fd, fcntl.F_DUPFD, 10) for fd in (to_chrome_r, from_chrome_w)]
        os.close(to_chrome_r)
        os.close(from_chrome_w)
        to_chrome_r, from_chrome_w = high

        def fds():
            os.dup2(to_chrome_r, 3)
            os.dup2(from_chrome_w, 4)
        args = [chromium, "--headless=new", "--no-sandbox", "--disable-gpu", "--use-angle=swiftshader",
                "--enable-unsafe-swiftshader", "--remote-debugging-pipe", "--no-first-run",
                "--disable-extensions", "--mute-audio", "--user-data-dir=" + self.profile,
                "--window-size=%d,%d" % (width, height), "about:blank"]
        self.proc = subprocess.Popen(args, preexec_fn=fds, pass_fds=(3, 4),
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(to_chrome_r)
        os.close(from_chrome_w)
        self.buffer, self.next_id, self.events, self.session = b"", 0, [], None

    def close(self):
        try:
            self.call("Browser.close", timeout=5, session=False)
        except Exception:
            pass
        try:
            self.proc.wait(timeout=5)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        os.close(self.to_chrome)
        os.close(self.from_chrome)
        shutil.rmtree(self.profile, ignore_errors=True)

    def _read_message(self, deadline):
        import select
        while b"\0" not in self.buffer:
            left = deadline - time.monotonic()
            if left <= 0:
                raise TimeoutError("Chromium did not answer in time")
            ready, _, _ = select.select([self.from_chrome], [], [], left)
            if ready:
                chunk = os.read(self.from_chrome, 1 << 20)
                if not chunk:
                    raise RuntimeError("Chromium closed the DevTools pipe (did it start?)")
                self.buffer += chunk
        message, self.buffer = self.buffer.split(b"\0", 1)
        return json.loads(message)

    def call(self, method, params=None, timeout=30, session=True):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session and self.session:
            message["sessionId"] = self.session
        os.write(self.to_chrome, json.dumps(message).encode() + b"\0")
        deadline = time.monotonic() + timeout
        while True:
            reply = self._read_message(deadline)
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    raise RuntimeError("%s: %s" % (method, reply["error"].get("message")))
                return reply.get("result", {})
            self.events.append(reply)

    def wait_event(self, method, timeout=30):
        deadline = time.monotonic() + timeout
        for i, e in enumerate(self.events):
            if e.get("method") == method:
                return self.events.pop(i)
        while True:
            e = self._read_message(deadline)
            if e.get("method") == method:
                return e
            self.events.append(e)

    def open_page(self, width, height):
        targets = self.call("Target.getTargets", session=False)["targetInfos"]
        page = next(t for t in targets if t["type"] == "page")
        self.session = self.call("Target.attachToTarget", {"targetId": page["targetId"], "flatten": True},
                                 session=False)["sessionId"]
        for domain in ("Page.enable", "Runtime.enable", "Log.enable"):
            self.call(domain)
        self.call("Emulation.setDeviceMetricsOverride",
                  {"width": width, "height": height, "deviceScaleFactor": 1, "mobile": False})

    def navigate(self, url):
        self.call("Page.navigate", {"url": url})
        self.wait_event("Page.loadEventFired")

    def evaluate(self, expression):
        r = self.call("Runtime.evaluate", {"expression": expression, "returnByValue": True, "awaitPromise": True})
        if "exceptionDetails" in r:
            raise RuntimeError("page script failed: " + json.dumps(r["exceptionDetails"].get("exception", {}).get(
                "description", r["exceptionDetails"].get("text"))))
        return r["result"].get("value")

    def screenshot(self):
        # Two animation frames first, so what the last call drew is composited.
        self.evaluate("new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")
        return base64.b64decode(self.call("Page.captureScreenshot", {"format": "png", "optimizeForSpeed": True})["data"])

    def console_errors(self):
        out = []
        for e in self.events:
            m, p = e.get("method"), e.get("params", {})
            if m == "Runtime.exceptionThrown":
                out.append("uncaught: " + p["exceptionDetails"].get("exception", {}).get(
                    "description", p["exceptionDetails"].get("text", "")))
            elif m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
                out.append("console.error: " + " ".join(str(a.get("value", a.get("description", ""))) for a in p["args"]))
            elif m == "Log.entryAdded" and p["entry"].get("level") == "error":
                out.append("log: " + p["entry"].get("text", ""))
        return out


def hue_of(rgb):
    return colorsys.rgb_to_hsv(*[c / 255 for c in rgb])[0] * 360


def main():
    args = sys.argv[1:]
    keep = None
    if "--keep-shots" in args:
        i = args.index("--keep-shots")
        keep = args[i + 1]
        del args[i:i + 2]
    if len(args) != 4:
        print(__doc__)
        return 2
    zipit, mesh, labels, work = args
    chromium = os.environ.get("ZIPIT_CHROMIUM") or shutil.which("chromium") or shutil.which("chromium-browser")
    if not chromium or not os.access(chromium, os.X_OK):
        fail_now("no Chromium found (Debian package `chromium`, installed by scripts/install-deps.sh; "
                 "or set ZIPIT_CHROMIUM): the viewer cannot be tested without a browser")

    started = time.monotonic()
    shutil.rmtree(work, ignore_errors=True)
    subprocess.run([zipit, "make", mesh, "--labels", labels, "--out", work, "--quiet"], check=True)
    report = json.load(open(os.path.join(work, "report.json")))
    page = os.path.join(os.path.abspath(work), "viewer.html")
    failures = []

    def check(ok, message):
        if not ok:
            failures.append(message)
        return ok

    check(report.get("viewer", {}).get("file") == "viewer.html" and "viewer.html" in report["files"],
          "report.json does not name viewer.html")
    print("viewer.html: %d bytes, %d pieces" % (os.path.getsize(page), report["viewer"]["pieces"]))

    width, height = 1000, 600
    browser = Browser(chromium, width, height)
    try:
        browser.open_page(width, height)
        browser.navigate("file://" + page)
        state = browser.evaluate("window.zipit.state()")
        check(state["errors"] == [], "the page reports errors: %s" % state["errors"])
        check(state["webgl"], "the page got no WebGL context")
        check(state["pieces"] == report["viewer"]["pieces"], "the page shows %s pieces, the report %s"
              % (state["pieces"], report["viewer"]["pieces"]))
        rect3 = browser.evaluate("(() => { const r = document.getElementById('c3d').getBoundingClientRect();"
                                 " return [r.left, r.top, r.right, r.bottom]; })()")
        rect2 = browser.evaluate("(() => { const r = document.getElementById('c2d').getBoundingClientRect();"
                                 " return [r.left, r.top, r.right, r.bottom]; })()")

        def shot(name):
            data = browser.screenshot()
            if keep:
                os.makedirs(keep, exist_ok=True)
                open(os.path.join(keep, name + ".png"), "wb").write(data)
            return read_png(data)

        full = shot("zip-1")
        area3 = (rect3[2] - rect3[0]) * (rect3[3] - rect3[1])
        ribbon_full = count(full, rect3)[0]
        plan_full = count(full, rect2)[1]
        print("zip 1: %d coloured pixels of %d in the 3D view, %d non-white in the plan, %d of %d faces"
              % (ribbon_full, area3, plan_full, state["faces_shown"], state["faces"]))
        check(ribbon_full > 0.02 * area3, "the 3D view is blank (%d coloured pixels)" % ribbon_full)
        check(plan_full > 0.05 * (rect2[2] - rect2[0]) * (rect2[3] - rect2[1]), "the plan view is blank")

        half_state = browser.evaluate("window.zipit.setZip(0.5), window.zipit.state()")
        half = shot("zip-0.5")
        ribbon_half = count(half, rect3)[0]
        ratio = ribbon_half / max(1, ribbon_full)
        print("zip 0.5: %d coloured pixels (%.2f of zip 1), %d of %d faces, marker %d of %d"
              % (ribbon_half, ratio, half_state["faces_shown"], half_state["faces"], half_state["marker"],
                 half_state["last_marker"]))
        check(0.25 <= ratio <= 0.8, "at zip 0.5 the ribbon has %.2f of its pixels at zip 1 (not about half)" % ratio)
        check(half_state["faces_shown"] < half_state["faces"], "zip 0.5 shows every face")
        spacing = report["plan"].get("marker_spacing_mm", 50)
        check(half_state["marker"] == int(half_state["s_mm"] // spacing),
              "the slider's marker %s is not the plan's marker at %.0f mm" % (half_state["marker"], half_state["s_mm"]))

        # Without the orange hole lines and the tags, the 3D view's only colour is the highlight.
        browser.evaluate("window.zipit.setZip(1), window.zipit.showMarks(false)")
        before = shot("marks-off")
        chosen = browser.evaluate("window.zipit.select(3), window.zipit.state()")
        sel = shot("select-3")
        colour = tuple(chosen["selected_color"] or (0, 0, 0))
        plan_sel = count(sel, rect2, colour)[2]
        plan_before = count(before, rect2, colour)[2]
        coloured_before = count(before, rect3)[0]
        coloured, _, _, same_hue = count(sel, rect3, colour)
        print("select 3: %s; plan pixels of its colour %s: %d (%d before); 3D: %d of %d coloured pixels in its hue "
              "(%d coloured before)" % (chosen["info"], colour, plan_sel, plan_before, same_hue, coloured,
                                        coloured_before))
        check(chosen["selected"] == 3, "select(3) left selected = %s" % chosen["selected"])
        piece3 = next(p for p in report["pieces"] if p["piece"] == 3)
        check(chosen["info"].startswith("P3 \u00b7 sheet %d" % piece3["sheet"]),
              "the info line does not name P3 on sheet %d: %r" % (piece3["sheet"], chosen["info"]))
        check(plan_sel > 100 and plan_before < plan_sel / 10, "the plan does not highlight P3")
        check(coloured > 50 and same_hue > 0.9 * coloured and coloured < 0.5 * coloured_before,
              "the 3D view does not highlight P3 alone")
        check(chosen["gl_error"] == 0, "WebGL error %s" % chosen["gl_error"])

        # A real click (mouse events through the page's handlers) on a piece in each view.
        for view, rect, wanted in (("plan", rect2, 4), ("3d", rect3, None)):
            # Candidate points on a 9 px grid, nearest the view's centre first (a 3D pick draws a frame).
            cx, cy = (rect[0] + rect[2]) / 2, (rect[1] + rect[3]) / 2
            grid = sorted(((x, y) for x in range(int(rect[0]) + 5, int(rect[2]), 9)
                           for y in range(int(rect[1]) + 5, int(rect[3]), 9)),
                          key=lambda p: (p[0] - cx) ** 2 + (p[1] - cy) ** 2)
            spot = browser.evaluate(
                "(() => { for (const [x, y] of %s) { const n = window.zipit.pieceAt('%s', x, y);"
                " if (n > 0 && (%s === null || n === %s) && n !== 3) return [x, y, n]; } return null; })()"
                % (json.dumps(grid), view, json.dumps(wanted), json.dumps(wanted)))
            if not check(spot is not None, "no piece found to click in the %s view" % view):
                continue
            for kind in ("mouseMoved", "mousePressed", "mouseReleased"):
                browser.call("Input.dispatchMouseEvent", {"type": kind, "x": spot[0], "y": spot[1], "button": "left",
                                                          "clickCount": 1, "buttons": 1 if kind == "mousePressed" else 0})
            clicked = browser.evaluate("window.zipit.state()")
            print("click in the %s view at (%d, %d): selected P%d (%s)" % (view, spot[0], spot[1], clicked["selected"],
                                                                           clicked["info"]))
            check(clicked["selected"] == spot[2], "a click on P%d in the %s view selected P%d"
                  % (spot[2], view, clicked["selected"]))

        # The play button's animation runs the zipper from 0 (12 s for the whole zipper).
        browser.evaluate("window.zipit.setZip(1), window.zipit.play()")
        time.sleep(1.0)
        playing = browser.evaluate("window.zipit.state()")
        for _ in range(20):  # a loaded machine may give the page its first frames late
            if playing["zip"] > 0:
                break
            time.sleep(0.1)
            playing = browser.evaluate("window.zipit.state()")
        browser.evaluate("window.zipit.play()")  # pause
        paused = browser.evaluate("window.zipit.state()")
        print("play: after 1 s zip %.3f, playing %s; paused: playing %s" % (playing["zip"], playing["playing"],
                                                                            paused["playing"]))
        check(playing["playing"] and 0 < playing["zip"] < 0.5, "play() does not run the zipper from 0")
        check(not paused["playing"], "a second play() does not pause")

        browser.navigate("about:blank")
        browser.navigate("file://" + page + "#zip=0.5&select=3")
        hashed = browser.evaluate("window.zipit.state()")
        check(hashed["selected"] == 3 and abs(hashed["zip"] - 0.5) < 1e-9 and
              hashed["faces_shown"] == half_state["faces_shown"], "the URL hash #zip=0.5&select=3 was not applied")

        errors = browser.console_errors()
        check(not errors, "console errors: %s" % errors[:3])
    finally:
        browser.close()
    print("browser checks took %.1f s" % (time.monotonic() - started))
    for f in failures:
        print("viewer_browser_test: FAIL: " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
