#!/usr/bin/env python3
"""Writes the test images the image-map scenes read (no binaries in the repository).

  make_images.py OUTDIR

Every image is small and made of exact values, so a test can say which texel a pixel shows.
The writers are minimal and uncompressed where the format allows it (TGA, PPM, HDR, EXR);
PNG uses zlib. Names: see IMAGES at the end.
"""
import math
import os
import struct
import sys
import zlib


def _chunk(kind, data):
    body = kind + data
    return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)


def write_png(path, w, h, pixels, channels=3, depth=8, gama=None, srgb=False):
    """pixels: rows top first, each a list of `channels`-tuples of integer code values."""
    color_type = {1: 0, 2: 4, 3: 2, 4: 6}[channels]
    raw = bytearray()
    for row in pixels:
        raw.append(0)
        for px in row:
            for v in px:
                raw += struct.pack(">H", v) if depth == 16 else bytes([v])
    out = b"\x89PNG\r\n\x1a\n" + _chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, depth,
                                                               color_type, 0, 0, 0))
    if srgb:
        out += _chunk(b"sRGB", b"\x00")
    if gama is not None:
        out += _chunk(b"gAMA", struct.pack(">I", int(round(gama * 100000))))
    out += _chunk(b"IDAT", zlib.compress(bytes(raw))) + _chunk(b"IEND", b"")
    open(path, "wb").write(out)


def write_ppm(path, w, h, pixels, grey=False):
    data = bytearray()
    for row in pixels:
        for px in row:
            data += bytes(px[:1] if grey else px[:3])
    open(path, "wb").write((b"P5" if grey else b"P6") + b"\n%d %d\n255\n" % (w, h) + data)


def write_tga(path, w, h, pixels, channels=3):
    head = struct.pack("<BBBHHBHHHHBB", 0, 0, 2, 0, 0, 0, 0, 0, w, h, 8 * channels,
                       0x20 | (8 if channels == 4 else 0))  # top-left origin
    data = bytearray()
    for row in pixels:
        for px in row:
            data += bytes([px[2], px[1], px[0]] + ([px[3]] if channels == 4 else []))
    open(path, "wb").write(head + data)


def write_hdr(path, w, h, pixels):
    """pixels: float RGB; flat (uncompressed) RGBE scanlines."""
    out = bytearray(b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y %d +X %d\n" % (h, w))
    for row in pixels:
        for r, g, b in row:
            m = max(r, g, b)
            if m < 1e-32:
                out += b"\0\0\0\0"
                continue
            mant, e = math.frexp(m)
            s = mant * 256.0 / m
            out += bytes([int(r * s), int(g * s), int(b * s), e + 128])
    open(path, "wb").write(bytes(out))


def write_exr(path, w, h, pixels):
    """pixels: float RGB; scanline, uncompressed, FLOAT channels."""
    def attr(name, kind, data):
        return name + b"\0" + kind + b"\0" + struct.pack("<i", len(data)) + data
    chlist = b"".join(c + b"\0" + struct.pack("<iB3xii", 2, 0, 1, 1) for c in (b"B", b"G", b"R"))
    chlist += b"\0"
    box = struct.pack("<iiii", 0, 0, w - 1, h - 1)
    header = (b"\x76\x2f\x31\x01" + struct.pack("<I", 2) + attr(b"channels", b"chlist", chlist) +
              attr(b"compression", b"compression", b"\0") + attr(b"dataWindow", b"box2i", box) +
              attr(b"displayWindow", b"box2i", box) + attr(b"lineOrder", b"lineOrder", b"\0") +
              attr(b"pixelAspectRatio", b"float", struct.pack("<f", 1.0)) +
              attr(b"screenWindowCenter", b"v2f", struct.pack("<ff", 0, 0)) +
              attr(b"screenWindowWidth", b"float", struct.pack("<f", 1.0)) + b"\0")
    line = 8 + 3 * 4 * w
    start = len(header) + 8 * h
    table = b"".join(struct.pack("<Q", start + y * line) for y in range(h))
    blocks = bytearray()
    for y, row in enumerate(pixels):
        blocks += struct.pack("<ii", y, 3 * 4 * w)
        for c in (2, 1, 0):
            blocks += b"".join(struct.pack("<f", px[c]) for px in row)
    open(path, "wb").write(header + table + bytes(blocks))


def write_df3(path, sx, sy, sz, f, nbytes=1):
    """POV-Ray's density file: three big-endian 16-bit sizes, then the voxels x fastest, each
    `nbytes` big-endian bytes; f(x, y, z) gives a value in [0, 1]."""
    top = (1 << (8 * nbytes)) - 1
    data = bytearray(struct.pack(">HHH", sx, sy, sz))
    for z in range(sz):
        for y in range(sy):
            for x in range(sx):
                data += int(round(f(x, y, z) * top)).to_bytes(nbytes, "big")
    open(path, "wb").write(bytes(data))


def grid(w, h, f):
    return [[f(x, y) for x in range(w)] for y in range(h)]


def checker4(x, y):
    """A 4x4 image of distinct colours: each texel says where it is."""
    return (40 + 60 * x, 40 + 60 * y, 200 if (x + y) % 2 else 30)


def main(out):
    os.makedirs(out, exist_ok=True)
    p = lambda name: os.path.join(out, name)
    write_png(p("c4.png"), 4, 4, grid(4, 4, checker4))
    write_png(p("c4_gama.png"), 4, 4, grid(4, 4, checker4), gama=1 / 2.2)
    write_png(p("c4_srgb.png"), 4, 4, grid(4, 4, checker4), srgb=True)
    write_png(p("c4_16.png"), 4, 4, grid(4, 4, lambda x, y: tuple(257 * v for v in checker4(x, y))),
              depth=16)
    write_png(p("c4_rgba.png"), 4, 4, grid(4, 4, lambda x, y: checker4(x, y) + (255 * (x % 2) if y < 2 else 128,)),
              channels=4)
    write_png(p("grey4.png"), 4, 4, grid(4, 4, lambda x, y: (16 * (4 * y + x) + 8,)), channels=1)
    write_png(p("ramp16.png"), 16, 2, grid(16, 2, lambda x, y: (16 * x, 255 - 16 * x, 128 * y)))
    write_ppm(p("c4.ppm"), 4, 4, grid(4, 4, checker4))
    write_ppm(p("grey4.pgm"), 4, 4, grid(4, 4, lambda x, y: (16 * (4 * y + x) + 8,)), grey=True)
    write_tga(p("c4.tga"), 4, 4, grid(4, 4, checker4))
    lin = lambda x, y: tuple(v / 255.0 for v in checker4(x, y))
    write_hdr(p("c4.hdr"), 4, 4, grid(4, 4, lin))
    write_exr(p("c4.exr"), 4, 4, grid(4, 4, lin))
    write_png(p("world.png"), 8, 4, grid(8, 4, lambda x, y: (30 * x + 20, 60 * y + 30, 255 - 30 * x)))
    open(p("broken.png"), "wb").write(b"\x89PNG\r\n\x1a\n not really a png")
    # bump_map: smooth grey hills (a height field of 16 x 16 texels).
    write_png(p("bump16.png"), 16, 16, grid(16, 16, lambda x, y: (
        int(128 + 60 * math.sin(x * math.pi / 4) + 60 * math.cos(y * math.pi / 4)),)), channels=1)
    # material_map: the red code is the texture's number (linear PPM: read as stored).
    # density_file: smooth waves, not 0 at the edges (so the interpolations' wrap shows).
    wave = lambda x, y, z: 0.5 + 0.25 * math.sin(x * 0.9 + z) + 0.2 * math.cos(y * 1.3 - z * 0.7)
    write_df3(p("wave8.df3"), 8, 6, 4, wave)
    write_df3(p("wave16.df3"), 8, 6, 4, wave, nbytes=2)
    write_ppm(p("mat4.ppm"), 4, 4, grid(4, 4, lambda x, y: ((x + 2 * y) % 3, 0, 0)))
    # height_field: a hill with ridges on 24 x 20 points, as 8-bit grey, 16-bit grey, 8-bit RGB
    # (red the high byte, green the low one) and PGM.
    hill = lambda x, y: max(0.0, min(1.0, 0.45 + 0.35 * math.sin(x * 0.45) * math.cos(y * 0.5)
                                     + 0.15 * math.cos((x + y) * 0.9)))
    write_png(p("hf_grey8.png"), 24, 20, grid(24, 20, lambda x, y: (int(255 * hill(x, y)),)),
              channels=1)
    write_png(p("hf_grey16.png"), 24, 20, grid(24, 20, lambda x, y: (int(65535 * hill(x, y)),)),
              channels=1, depth=16)
    write_png(p("hf_rgb8.png"), 24, 20, grid(24, 20, lambda x, y: (
        int(65535 * hill(x, y)) >> 8, int(65535 * hill(x, y)) & 255, 77)))
    write_ppm(p("hf_grey.pgm"), 24, 20, grid(24, 20, lambda x, y: (int(255 * hill(x, y)),)),
              grey=True)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
