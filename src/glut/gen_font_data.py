#!/usr/bin/env python3
# src/glut/gen_font_data.py — writes the bitmap glyph tables of GlutFontData.cpp from the
# public X11 PCF fonts GLUT's bitmap fonts were made from (Debian: xfonts-base for 8x13 and
# 9x15, xfonts-75dpi for Times and Helvetica). Usage:
#   gen_font_data.py NAME=FILE.pcf.gz [...] > bitmap_fonts.inc
# Each glyph becomes glBitmap arguments: width/height of its ink box, xorig = -left bearing,
# yorig = descent, advance = the character width, rows bottom first, MSB first, byte-aligned.
import gzip, struct, sys

PCF_PROPERTIES, PCF_ACCELERATORS, PCF_METRICS, PCF_BITMAPS = 1, 2, 4, 8
PCF_BDF_ENCODINGS, PCF_BDF_ACCELERATORS = 32, 256

def load(path):
    data = open(path, 'rb').read()
    if path.endswith('.gz'):
        data = gzip.decompress(data)
    assert data[:4] == b'\x01fcp', path
    (count,) = struct.unpack_from('<i', data, 4)
    tables = {}
    for i in range(count):
        t, fmt, size, off = struct.unpack_from('<iiii', data, 8 + 16 * i)
        tables[t] = (fmt, off)
    return data, tables

def reader(data, off):
    (fmt,) = struct.unpack_from('<i', data, off)
    e = '>' if fmt & 4 else '<'
    return fmt, e, off + 4

def parse(path):
    data, tables = load(path)
    fmt, e, p = reader(data, tables[PCF_METRICS][1])
    metrics = []
    if fmt & 0x100:
        (n,) = struct.unpack_from(e + 'h', data, p); p += 2
        for i in range(n):
            lsb, rsb, w, asc, desc = [b - 0x80 for b in data[p:p + 5]]; p += 5
            metrics.append((lsb, rsb, w, asc, desc))
    else:
        (n,) = struct.unpack_from(e + 'i', data, p); p += 4
        for i in range(n):
            metrics.append(struct.unpack_from(e + 'hhhhh', data, p)); p += 12
    fmt, e, p = reader(data, tables[PCF_BITMAPS][1])
    (n,) = struct.unpack_from(e + 'i', data, p); p += 4
    offsets = struct.unpack_from(e + '%di' % n, data, p); p += 4 * n
    p += 16
    bits = data[p:]
    pad = 1 << (fmt & 3)
    msb_bit = bool(fmt & 8)
    unit = 1 << ((fmt >> 4) & 3)
    msb_byte = bool(fmt & 4)
    fmt, e, p = reader(data, tables[PCF_BDF_ENCODINGS][1])
    min2, max2, min1, max1, default = struct.unpack_from(e + 'hhhhh', data, p); p += 10
    cols = max2 - min2 + 1
    enc = {}
    for b1 in range(min1, max1 + 1):
        for b2 in range(min2, max2 + 1):
            (g,) = struct.unpack_from(e + 'H', data, p); p += 2
            if g != 0xFFFF:
                enc[(b1 << 8) | b2] = g
    acc = tables.get(PCF_BDF_ACCELERATORS, tables.get(PCF_ACCELERATORS))
    fmt, e, p = reader(data, acc[1])
    ascent, descent = struct.unpack_from(e + 'ii', data, p + 8)
    glyphs = {}
    for code in range(256):
        if code not in enc:
            continue
        g = enc[code]
        lsb, rsb, w, asc, desc = metrics[g]
        gw, gh = rsb - lsb, asc + desc
        stride = ((gw + pad * 8 - 1) // (pad * 8)) * pad
        raw = bytearray(bits[offsets[g]:offsets[g] + stride * gh])
        if unit > 1 and msb_byte != msb_bit:
            for i in range(0, len(raw), unit):
                raw[i:i + unit] = raw[i:i + unit][::-1]
        if not msb_bit:
            raw = bytearray(int('{:08b}'.format(b)[::-1], 2) for b in raw)
        out_stride = (gw + 7) // 8
        rows = [bytes(raw[r * stride:r * stride + out_stride]) for r in range(gh)]
        rows.reverse()  # glBitmap: bottom row first
        glyphs[code] = (gw, gh, -lsb, desc, w, b''.join(rows))
    return ascent, descent, glyphs

def main():
    for arg in sys.argv[1:]:
        name, path = arg.split('=', 1)
        ascent, descent, glyphs = parse(path)
        print('// %s from %s: ascent %d, descent %d' % (name, path.split('/')[-1], ascent, descent))
        print('constexpr int k%sHeight = %d;' % (name, ascent + descent))
        print('const uint8_t k%sBits[] = {' % name)
        offs, o = {}, 0
        line = []
        for code in range(256):
            if code in glyphs:
                offs[code] = o
                for b in glyphs[code][5]:
                    line.append('0x%02x' % b); o += 1
        for i in range(0, len(line), 16):
            print('    ' + ', '.join(line[i:i + 16]) + ',')
        if not line:
            print('    0,')
        print('};')
        print('const BitmapGlyph k%sGlyphs[256] = {' % name)
        for code in range(256):
            if code in glyphs:
                gw, gh, xo, yo, adv, _ = glyphs[code]
                print('    {%d, %d, %d, %d, %d, k%sBits + %d},  // %d' % (gw, gh, xo, yo, adv, name, offs[code], code))
            else:
                print('    {},  // %d' % code)
        print('};')

main()
