#!/usr/bin/env python3
"""Writes scenes/pbrt/textures/colour_chart.png: the 24 patches of the ColorChecker Classic
(6 x 4, 64-pixel patches with 4-pixel dark borders), 8-bit sRGB. The patch colours are the
sRGB values published by D. Pascale, "RGB coordinates of the Macbeth ColorChecker"
(BabelColor, 2006). Standard library only: python3 scripts/make-colour-chart.py OUT.png"""
import struct
import sys
import zlib

PATCHES = [
    (115, 82, 68), (194, 150, 130), (98, 122, 157), (87, 108, 67), (133, 128, 177),
    (103, 189, 170), (214, 126, 44), (80, 91, 166), (193, 90, 99), (94, 60, 108),
    (157, 188, 64), (224, 163, 46), (56, 61, 150), (70, 148, 73), (175, 54, 60),
    (231, 199, 31), (187, 86, 149), (8, 133, 161), (243, 243, 242), (200, 200, 200),
    (160, 160, 160), (122, 122, 121), (85, 85, 85), (52, 52, 52),
]
SIZE, BORDER, BORDER_RGB = 64, 4, (20, 20, 20)


def chunk(kind, data):
    body = kind + data
    return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)


def main():
    if len(sys.argv) == 2 and sys.argv[1] in ("-h", "--help"):
        print(__doc__)
        return
    if len(sys.argv) != 2 or sys.argv[1].startswith("-"):
        sys.exit("usage: make-colour-chart.py OUT.png")
    width, height = 6 * SIZE, 4 * SIZE
    rows = bytearray()
    for y in range(height):
        rows.append(0)  # filter type: none
        for x in range(width):
            px, py = x % SIZE, y % SIZE
            inside = BORDER <= px < SIZE - BORDER and BORDER <= py < SIZE - BORDER
            rows.extend(PATCHES[(y // SIZE) * 6 + x // SIZE] if inside else BORDER_RGB)
    png = b"\x89PNG\r\n\x1a\n"
    png += chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
    png += chunk(b"sRGB", b"\x00")
    png += chunk(b"IDAT", zlib.compress(bytes(rows), 9))
    png += chunk(b"IEND", b"")
    with open(sys.argv[1], "wb") as f:
        f.write(png)


if __name__ == "__main__":
    main()
