"""A movie's frames decoded by ffmpeg, for the CLI tests' checks of what a movie shows.

    frames(path, pix_fmt="gray", width=480, height=640) -> list of bytes, one per frame
"""
import subprocess

CHANNELS = {"gray": 1, "rgb24": 3}


def frames(path, pix_fmt="gray", width=480, height=640):
    raw = subprocess.run(["ffmpeg", "-v", "error", "-i", path, "-f", "rawvideo", "-pix_fmt", pix_fmt, "-"],
                         capture_output=True, check=True).stdout
    n = width * height * CHANNELS[pix_fmt]
    return [raw[i:i + n] for i in range(0, len(raw), n)]
