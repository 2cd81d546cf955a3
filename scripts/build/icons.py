#!/usr/bin/env python3
"""Draws www/icon-192.png and www/icon-512.png, the web app manifest's icons, from the
shapes of www/favicon.svg (a 32x32 drawing), with 4x4 supersampling. Run once after
changing the favicon: python3 scripts/build/icons.py"""
import math
import struct
import zlib
from pathlib import Path

BLUE, YELLOW, WHITE = (0x1F, 0x4E, 0x79), (0xF2, 0xB1, 0x34), (0xFF, 0xFF, 0xFF)
POLYLINE = [(6, 26), (14, 14), (26, 10)]


def in_rounded_rect(x, y, size=32.0, r=6.0):
    if not (0 <= x <= size and 0 <= y <= size):
        return False
    cx = min(max(x, r), size - r)
    cy = min(max(y, r), size - r)
    return (x - cx) ** 2 + (y - cy) ** 2 <= r * r


def near_segment(x, y, a, b, half_width):
    (ax, ay), (bx, by) = a, b
    dx, dy = bx - ax, by - ay
    t = max(0.0, min(1.0, ((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy)))
    return math.hypot(x - (ax + t * dx), y - (ay + t * dy)) <= half_width


def colour_at(x, y):
    """The favicon's colour at (x, y) in its 32x32 units, or None outside it."""
    if not in_rounded_rect(x, y):
        return None
    for (cx, cy, r, c) in [(26, 10, 2.5, WHITE), (14, 14, 3, YELLOW), (6, 26, 3, YELLOW)]:
        if (x - cx) ** 2 + (y - cy) ** 2 <= r * r:
            return c
    if any(near_segment(x, y, a, b, 1.5) for a, b in zip(POLYLINE, POLYLINE[1:])):
        return WHITE
    return BLUE


def png(size, samples=4):
    rows = []
    for py in range(size):
        row = bytearray([0])
        for px in range(size):
            acc = [0, 0, 0, 0]
            for sy in range(samples):
                for sx in range(samples):
                    c = colour_at((px + (sx + 0.5) / samples) * 32 / size, (py + (sy + 0.5) / samples) * 32 / size)
                    if c:
                        acc[0] += c[0]; acc[1] += c[1]; acc[2] += c[2]; acc[3] += 1
            n = acc[3]
            row += bytes([acc[0] // n, acc[1] // n, acc[2] // n] if n else [0, 0, 0]) + bytes([255 * n // samples ** 2])
        rows.append(bytes(row))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    header = struct.pack(">IIBBBBB", size, size, 8, 6, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(b"".join(rows), 9)) + chunk(b"IEND", b"")


if __name__ == "__main__":
    www = Path(__file__).resolve().parents[2] / "www"
    for size in (192, 512):
        (www / f"icon-{size}.png").write_bytes(png(size))
        print(f"www/icon-{size}.png")
