#!/usr/bin/env python3
"""Converts a TrueColor X window dump (xwd -root) to PNG. Usage: xwd_to_png.py IN.xwd OUT.png"""
import struct
import sys

from PIL import Image


def main(src, dst):
    data = open(src, "rb").read()
    fields = struct.unpack(">25I", data[:100])
    header_size, version = fields[0], fields[1]
    if version != 7:
        sys.exit(f"{src}: XWD version {version}, expected 7")
    width, height = fields[4], fields[5]
    byte_order, bits_per_pixel, bytes_per_line = fields[7], fields[11], fields[12]
    ncolors = fields[19]
    if bits_per_pixel not in (24, 32):
        sys.exit(f"{src}: {bits_per_pixel} bits per pixel; only TrueColor 24 or 32 is supported")
    offset = header_size + 12 * ncolors
    pixels = data[offset:offset + bytes_per_line * height]
    # byte_order 0: least significant byte first, i.e. B, G, R (, X) in memory.
    if bits_per_pixel == 32:
        raw_mode = "BGRX" if byte_order == 0 else "XRGB"
    else:
        raw_mode = "BGR" if byte_order == 0 else "RGB"
    Image.frombytes("RGB", (width, height), pixels, "raw", raw_mode, bytes_per_line).save(dst)


if __name__ == "__main__":
    if sys.argv[1:2] in (["-h"], ["--help"]):
        print(__doc__)
        sys.exit(0)
    if len(sys.argv) != 3 or any(a.startswith("-") for a in sys.argv[1:]):
        print(f"xwd_to_png.py: expected IN.xwd and OUT.png, got {sys.argv[1:]}\n{__doc__}", file=sys.stderr)
        sys.exit(2)
    main(sys.argv[1], sys.argv[2])
