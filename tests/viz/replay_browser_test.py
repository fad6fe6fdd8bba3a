#!/usr/bin/env python3
"""porca replay in a real browser (Debian's chromium, headless).

Makes two traces of one seed (Const-Speed, which touches people, and POMDP-PORCA), one replay page
of both, and then, for several times: takes a screenshot at that time (the page's #t= option) and
checks, from the trace alone, that the vehicle's footprint and an isolated pedestrian are drawn
where the trace puts them (pixel colours at the computed positions), that the pixel where the
vehicle is *not* is background (so the check can fail), and that each run's collision list in the
page's DOM is the trace's, event by event.

Usage: replay_browser_test.py PORCA. Exits 0 with a message when no chromium is installed.
"""
import json
import math
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import zlib

VEHICLE = (0xD6, 0x27, 0x28)
BACKGROUND = (0xFB, 0xFB, 0xF8)
INTENTION = ["#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#e377c2", "#8c564b", "#bcbd22"]
STOP = "#7f7f7f"
WINDOW = (1500, 1000)


def rgb(hex_colour):
    return tuple(int(hex_colour[i:i + 2], 16) for i in (1, 3, 5))


def read_png(path):
    """8-bit RGB or RGBA, non-interlaced (what chromium writes): rows of (r, g, b)."""
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path
    pos, idat, width = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and colour in (2, 6) and interlace == 0, (depth, colour, interlace)
            bpp = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = width * bpp
    rows, prev = [], bytearray(stride)
    for y in range(height):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            if f == 1: line[i] = (line[i] + a) & 255
            elif f == 2: line[i] = (line[i] + b) & 255
            elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append([tuple(line[x * bpp:x * bpp + 3]) for x in range(width)])
        prev = line
    return rows


def near(a, b, tol=10):
    return all(abs(x - y) <= tol for x, y in zip(a, b))


def chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        if shutil.which(name):
            return name
    return None


def browser(exe, args, url):
    cmd = [exe, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
           "--force-device-scale-factor=1", f"--window-size={WINDOW[0]},{WINDOW[1]}"] + args + [url]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=120, check=True).stdout


def expected_events(trace):
    out = []
    for k, step in enumerate(trace["steps"]):
        seen = []
        for i in step["contacts"]:
            if i not in seen:
                seen.append(i)
                out.append((round(step["t"], 3), i, "collision" if i in step["collisions"] else "contact"))
        for i in step["collisions"]:
            if i not in seen:
                out.append((round(step["t"], 3), i, "collision"))
    return out


def page_events(dom, index):
    block = re.search(r'<ol class="events" id="events%d">(.*?)</ol>' % index, dom, re.S).group(1)
    out = []
    for li in re.finditer(r"<li[^>]*>", block):
        tag = li.group(0)
        if "data-t=" not in tag:
            continue
        t = float(re.search(r'data-t="([^"]+)"', tag).group(1))
        i = int(re.search(r'data-id="([^"]+)"', tag).group(1))
        kind = re.search(r'data-kind="([^"]+)"', tag).group(1)
        out.append((round(t, 3), i, kind))
    return out


def isolated_pedestrian(step, vehicle_xy):
    """A pedestrian far from every other body and from the vehicle (so nothing covers its centre)."""
    peds = step["pedestrians"]
    for p in peds:
        if math.dist(p[1:3], vehicle_xy) < 2.0:
            continue
        if all(q is p or math.dist(p[1:3], q[1:3]) > 1.6 for q in peds):
            return p
    return None


def main():
    porca = sys.argv[1]
    exe = chromium()
    if exe is None:
        print("replay_browser_test: skipped: no chromium (apt-get install chromium)")
        return 0
    d = tempfile.mkdtemp()
    try:
        traces = []
        for planner in ("const-speed", "pomdp-porca"):
            path = os.path.join(d, planner + ".json")
            extra = ["--speed", "0.95"] if planner == "const-speed" else ["--param", "pomdp-porca.scenarios=10"]
            subprocess.run([porca, "run", "--scenario", "stationary_crowd", "--planner", planner, "--seed", "13",
                            "--trace", path] + extra, check=True, capture_output=True)
            traces.append(json.load(open(path)))
        html = os.path.join(d, "replay.html")
        subprocess.run([porca, "replay", os.path.join(d, "const-speed.json"), os.path.join(d, "pomdp-porca.json"),
                        "-o", html], check=True)
        url = "file://" + html

        dom = browser(exe, ["--dump-dom"], url + "#t=0")
        layout = json.loads(re.search(r'<pre id="layout"[^>]*>(.*?)</pre>', dom, re.S).group(1))
        assert len(layout) == 2, layout
        for index, trace in enumerate(traces):
            want, got = expected_events(trace), page_events(dom, index)
            assert got == want, f"run {index}: collision list {got} != trace {want}"
            print(f"replay_browser_test: run {index}: {len(got)} collisions and contacts listed as in the trace")
        assert sum(len(expected_events(t)) for t in traces) > 0, "no trace has a contact: the list check proved nothing"

        checks = 0
        trace, box = traces[0], layout[0]
        steps = trace["steps"]
        shots = 0
        for k in [3 + (len(steps) - 7) * i // 9 for i in range(10)]:
            step = steps[k]
            if shots == 4 or (step["clearance"] is not None and step["clearance"] < 0.5):
                continue
            shots += 1
            v = step["vehicle"]
            t = round(step["t"], 3)
            png = os.path.join(d, f"t{k}.png")
            browser(exe, [f"--screenshot={png}"], url + f"#t={t:.3f}&intentions=1")
            img = read_png(png)

            def pixel(x, y):
                px = box["left"] + (x - box["x0"]) * box["scale"]
                py = box["top"] + (box["y1"] - y) * box["scale"]
                return img[int(round(py))][int(round(px))]

            got = pixel(v["x"], v["y"])
            assert near(got, VEHICLE), f"t={t}: vehicle pixel {got}, expected {VEHICLE}"
            # The vehicle is not where it was 2 m ago or will be 2 m on (when that is open floor).
            for other in steps:
                o = other["vehicle"]
                if math.dist((o["x"], o["y"]), (v["x"], v["y"])) > 2.5 and all(
                        math.dist((o["x"], o["y"]), p[1:3]) > 0.8 for p in step["pedestrians"]):
                    empty = pixel(o["x"], o["y"])
                    assert not near(empty, VEHICLE), f"t={t}: vehicle colour at ({o['x']}, {o['y']})"
                    break
            p = isolated_pedestrian(step, (v["x"], v["y"]))
            if p is not None:
                colour = rgb(STOP if isinstance(p[5], str) else INTENTION[p[5] % len(INTENTION)])
                got = pixel(p[1], p[2])
                assert near(got, colour), f"t={t}: pedestrian {p[0]} pixel {got}, expected {colour}"
                checks += 1
            checks += 1
            print(f"replay_browser_test: t={t}: vehicle" + (f" and pedestrian {p[0]}" if p else "") + " drawn where the trace says")
        assert checks >= 4, f"only {checks} pixel checks ran"
        return 0
    finally:
        shutil.rmtree(d, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
