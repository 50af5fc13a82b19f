"""The Phong lab page in headless Chromium: a static server on 127.0.0.1 for build-web/, a
Selenium session on it, and the helpers the browser tests and the frame-rate measurement share.
For Debian's /usr/bin/python3 (python3-selenium, chromium, chromium-driver)."""

import base64
import functools
import http.server
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import threading
import zlib

from selenium import webdriver
from selenium.webdriver.chrome.service import Service


class QuietHandler(http.server.SimpleHTTPRequestHandler):
    requested = []

    def log_message(self, *args):
        pass

    def do_GET(self):
        QuietHandler.requested.append(self.path)
        super().do_GET()


class PageServer:
    """Serves a folder on 127.0.0.1 at a free port, in a thread."""

    def __init__(self, folder):
        handler = functools.partial(QuietHandler, directory=folder)
        self.httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
        self.url = "http://127.0.0.1:%d/" % self.httpd.server_address[1]
        self.thread = threading.Thread(target=self.httpd.serve_forever, daemon=True)
        self.thread.start()

    def close(self):
        self.httpd.shutdown()
        self.httpd.server_close()


def chromium_driver(download_dir, width=1500, height=1500):
    options = webdriver.ChromeOptions()
    options.binary_location = shutil.which("chromium") or "/usr/bin/chromium"
    profile = tempfile.mkdtemp(prefix="phong-lab-profile-")
    for flag in ["--headless=new", "--disable-gpu", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync", "--no-first-run",
                 "--disable-default-apps", "--user-data-dir=" + profile,
                 "--window-size=%d,%d" % (width, height)]:
        options.add_argument(flag)
    if os.geteuid() == 0:
        options.add_argument("--no-sandbox")
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    options.add_experimental_option("prefs", {"download.default_directory": download_dir,
                                              "download.prompt_for_download": False})
    driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)
    driver.set_script_timeout(120)
    driver.phong_profile = profile
    return driver


def close_driver(driver):
    driver.quit()
    shutil.rmtree(driver.phong_profile, ignore_errors=True)


def wait_ready(driver):
    """Resolves phongLab.ready; returns None or the error text."""
    return driver.execute_async_script(
        "const done = arguments[arguments.length - 1];"
        "const wait = () => window.phongLab ? phongLab.ready.then(() => done(null), e => done(String(e)))"
        "                                   : setTimeout(wait, 50);"
        "wait();")


def open_ready_page(driver, server, what="phongLab.ready"):
    """Loads the page and waits for it to be ready; exits naming what failed if it is not."""
    driver.get(server.url + "index.html")
    error = wait_ready(driver)
    if error:
        sys.exit("%s: %s" % (what, error))


# The page's RGBA as bytes, through base64 (a plain array of a million numbers is slow).
RGBA_JS = """
const f = arguments[0];
let s = '';
for (let i = 0; i < f.rgba.length; i += 32768) s += String.fromCharCode.apply(null, f.rgba.subarray(i, i + 32768));
return {width: f.width, height: f.height, b64: btoa(s)};
"""


def page_render(driver, **request):
    args = ", ".join("%s: %s" % (k, repr(v) if not isinstance(v, str) else "'%s'" % v)
                     for k, v in request.items())
    r = driver.execute_script(
        "const f = phongLab.render({%s});" % args + RGBA_JS.replace("const f = arguments[0];", ""))
    return r["width"], r["height"], base64.b64decode(r["b64"])


def canvas_rgba(driver):
    r = driver.execute_script(
        "const c = document.getElementById('canvas');"
        "const d = c.getContext('2d').getImageData(0, 0, c.width, c.height);"
        "const f = {width: c.width, height: c.height, rgba: d.data};" + RGBA_JS.replace("const f = arguments[0];", ""))
    return r["width"], r["height"], base64.b64decode(r["b64"])


def read_png_rgb(path):
    """An 8-bit RGB or RGBA, non-interlaced PNG (what `phong render` writes) as RGB bytes."""
    with open(path, "rb") as f:
        data = f.read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path
    pos, idat, header = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        chunk = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", chunk)
        elif kind == b"IDAT":
            idat += chunk
        pos += 12 + length
    width, height, depth, color_type, _, _, interlace = header
    assert depth == 8 and color_type in (2, 6) and interlace == 0, header
    channels = 3 if color_type == 2 else 4
    raw = zlib.decompress(idat)
    stride = width * channels
    out = bytearray(height * stride)
    prev = bytearray(stride)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        if f == 1:
            for i in range(channels, stride):
                line[i] = (line[i] + line[i - channels]) & 255
        elif f == 2:
            for i in range(stride):
                line[i] = (line[i] + prev[i]) & 255
        elif f == 3:
            for i in range(stride):
                left = line[i - channels] if i >= channels else 0
                line[i] = (line[i] + ((left + prev[i]) >> 1)) & 255
        elif f == 4:
            for i in range(stride):
                a = line[i - channels] if i >= channels else 0
                b = prev[i]
                c = prev[i - channels] if i >= channels else 0
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                line[i] = (line[i] + pred) & 255
        out[y * stride:(y + 1) * stride] = line
        prev = line
    if channels == 4:
        out = bytearray(b for i, b in enumerate(out) if i % 4 != 3)
    return width, height, bytes(out)


def rgba_to_rgb(rgba):
    return bytes(b for i, b in enumerate(rgba) if i % 4 != 3)


def share_within_one(a_rgb, b_rgb):
    """The share of pixels whose every channel differs by at most 1/255."""
    assert len(a_rgb) == len(b_rgb)
    n = len(a_rgb) // 3
    ok = sum(1 for i in range(n)
             if abs(a_rgb[3 * i] - b_rgb[3 * i]) <= 1 and abs(a_rgb[3 * i + 1] - b_rgb[3 * i + 1]) <= 1
             and abs(a_rgb[3 * i + 2] - b_rgb[3 * i + 2]) <= 1)
    return ok / n


def run_cli(phong, *args):
    r = subprocess.run([phong, *args], capture_output=True, text=True, timeout=300)
    return r
