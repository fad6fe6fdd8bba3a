#!/usr/bin/env python3
"""porca replay --video: the replay page rendered by headless chromium, encoded by ffmpeg.

Makes a short trace (Const-Speed through the oncoming crowd, 6 s), writes it as MP4 and GIF at
5 fps and checks from the files alone: one frame per 1/5 s of the trial (ffprobe's count), and
that the vehicle (its red) moves between two frames the way the trace says it moved (forward
along +x), while a frame compared with itself does not (so the check can fail).

Usage: replay_video_test.py PORCA. Exits 0 with a message when chromium or ffmpeg is missing.
"""
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile


def red_centroid(video, frame, workdir):
    """The centroid (x, y) of the vehicle's red pixels in frame number `frame`."""
    raw = os.path.join(workdir, "frame.rgb")
    size = subprocess.run(["ffprobe", "-v", "error", "-select_streams", "v:0", "-show_entries", "stream=width,height",
                           "-of", "csv=p=0", video], capture_output=True, text=True, check=True).stdout.strip()
    w, h = (int(v) for v in size.split(",")[:2])
    subprocess.run(["ffmpeg", "-v", "error", "-y", "-i", video, "-vf", f"select=eq(n\\,{frame})", "-vframes", "1",
                    "-f", "rawvideo", "-pix_fmt", "rgb24", raw], check=True)
    data = open(raw, "rb").read()
    xs = ys = n = 0
    for y in range(44, h):  # below the text band
        row = data[3 * w * y:3 * w * (y + 1)]
        for x in range(w):
            r, g, b = row[3 * x], row[3 * x + 1], row[3 * x + 2]
            if r > 170 and g < 90 and b < 90:
                xs += x; ys += y; n += 1
    assert n > 20, f"frame {frame}: no vehicle drawn ({n} red pixels)"
    return xs / n, ys / n


def frame_count(video):
    out = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                          "stream=nb_read_frames", "-of", "csv=p=0", video], capture_output=True, text=True, check=True)
    return int(out.stdout.strip().split(",")[0])


def main():
    porca = sys.argv[1]
    if not shutil.which("chromium") or not shutil.which("ffmpeg"):
        print("replay_video_test: chromium or ffmpeg not installed, skipped")
        return 0
    src = os.path.join(os.path.dirname(__file__), "..", "..", "scenarios", "oncoming_crowd.json")
    with tempfile.TemporaryDirectory() as d:
        trace = os.path.join(d, "t.json")
        subprocess.run([porca, "run", "--scenario", src, "--planner", "const-speed", "--seed", "3", "--trace", trace,
                        "--set", "simulation.time_limit=6"], check=True, capture_output=True)
        t = json.load(open(trace))
        t_end = t["steps"][-1]["t"]
        expected = math.floor(t_end * 5 + 1e-9) + 1
        for ext in ("mp4", "gif"):
            video = os.path.join(d, "v." + ext)
            r = subprocess.run([porca, "replay", trace, "--video", video, "--fps", "5"], capture_output=True, text=True)
            assert r.returncode == 0, r.stderr
            n = frame_count(video)
            assert n == expected, f"{ext}: {n} frames, expected {expected} (t_end {t_end} s at 5 fps)"
            # Frames 5 (t = 1 s) and 25 (t = 5 s): where the trace puts the vehicle then.
            def vehicle_x(time):
                return min(t["steps"], key=lambda s: abs(s["t"] - time))["vehicle"]["x"]
            moved = vehicle_x(5.0) - vehicle_x(1.0)
            (x1, y1), (x5, y5) = red_centroid(video, 5, d), red_centroid(video, 25, d)
            assert moved > 1.0, moved
            assert x5 - x1 > 5, f"{ext}: the vehicle moved {moved:.2f} m in the trace, {x5 - x1:.1f} px in the video"
            assert abs(y5 - y1) < 6, f"{ext}: the vehicle drifted {y5 - y1:.1f} px across the path"
            same = red_centroid(video, 5, d)
            assert same == (x1, y1)
        # Existing outputs are not replaced without --force, and bad requests are exit 2.
        r = subprocess.run([porca, "replay", trace, "--video", os.path.join(d, "v.mp4")], capture_output=True, text=True)
        assert r.returncode == 2 and "exists" in r.stderr, r.stderr
        r = subprocess.run([porca, "replay", trace, "--video", os.path.join(d, "v.avi")], capture_output=True, text=True)
        assert r.returncode == 2 and ".mp4 or .gif" in r.stderr, r.stderr
        r = subprocess.run([porca, "replay", trace, "--video", os.path.join(d, "w.mp4"), "--fps", "0"],
                           capture_output=True, text=True)
        assert r.returncode == 2 and "--fps" in r.stderr, r.stderr
    print(f"replay_video_test: {expected} frames per video, the vehicle moved as the trace says")
    return 0


if __name__ == "__main__":
    sys.exit(main())
