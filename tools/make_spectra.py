#!/usr/bin/env python3
"""Regenerates spectra/*.spd from their published sources.

Run once by a developer (not at build time): python3 tools/make_spectra.py
Sources:
  * CIE tables from Debian's colord-data package (/usr/share/colord), which ships the
    CIE 015 colour matching functions, illuminants and CIE 13.3 test colour samples.
  * The Cornell box measurements (Cornell University Program of Computer Graphics,
    graphics.cornell.edu/online/box/data.html).
  * A modelled UV black light (see blacklight_365 below).
"""
import math
import os
import re

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
OUT = os.path.join(ROOT, "spectra")
COLORD = "/usr/share/colord"


def read_it8(path):
    text = open(path, encoding="latin-1").read()
    start = float(re.search(r"SPECTRAL_START_NM\s+([\d.]+)", text).group(1))
    end = float(re.search(r"SPECTRAL_END_NM\s+([\d.]+)", text).group(1))
    bands = int(re.search(r"SPECTRAL_BANDS\s+(\d+)", text).group(1))
    data = text.split("BEGIN_DATA\n")[1].split("END_DATA")[0]
    rows = []
    for line in data.strip().splitlines():
        fields = line.split()
        label = None
        if not re.match(r"^-?[\d.]", fields[0]):
            label, fields = fields[0], fields[1:]
        assert len(fields) == bands, (path, len(fields))
        rows.append((label, [float(f) for f in fields]))
    step = (end - start) / (bands - 1)
    wl = [start + i * step for i in range(bands)]
    return wl, rows


def write(name, header, columns, wl, cols):
    with open(os.path.join(OUT, name + ".spd"), "w") as f:
        for line in header:
            f.write("# " + line + "\n")
        f.write("# columns: wavelength_nm " + " ".join(columns) + "\n")
        for i, w in enumerate(wl):
            f.write("%g %s\n" % (w, " ".join("%.10g" % c[i] for c in cols)))


def cie():
    for src, name, title in [("CIE1931-2deg-XYZ.cmf", "cie1931_2deg", "CIE 1931 2 degree"),
                             ("CIE1964-10deg-XYZ.cmf", "cie1964_10deg", "CIE 1964 10 degree")]:
        wl, rows = read_it8(os.path.join(COLORD, "cmf", src))
        write(name, [title + " standard observer colour matching functions xbar ybar zbar",
                     "source: CIE 015:2004 tables as shipped in Debian colord-data, "
                     "/usr/share/colord/cmf/" + src,
                     "units: dimensionless (ybar peaks at 1 at 555 nm)", "kind: cmf"],
              ["xbar", "ybar", "zbar"], wl, [r[1] for r in rows])
    for ill in ["A", "D50", "D55", "D65", "D93", "E"] + ["F%d" % i for i in range(1, 13)]:
        wl, rows = read_it8(os.path.join(COLORD, "illuminant", "CIE-%s.sp" % ill))
        write(ill.lower(), ["CIE standard illuminant " + ill + " relative spectral power distribution",
                            "source: CIE 015:2004 tables as shipped in Debian colord-data, "
                            "/usr/share/colord/illuminant/CIE-%s.sp" % ill,
                            "units: relative spectral power (as published by colord; A, D and E series are 1 at 560 nm)",
                            "kind: illuminant"], ["value"], wl, [rows[0][1]])
    wl, rows = read_it8(os.path.join(COLORD, "ref", "CIE-TCS.sp"))
    for label, values in rows:
        write(label.lower(), ["CIE 13.3 test colour sample " + label[3:] + " spectral reflectance",
                              "source: CIE 13.3-1995 as shipped in Debian colord-data, "
                              "/usr/share/colord/ref/CIE-TCS.sp",
                              "units: reflectance factor (0..1)", "kind: reflectance"],
              ["value"], wl, [values])


CORNELL = {
    "white": "0.343 0.445 0.551 0.624 0.665 0.687 0.708 0.723 0.715 0.71 0.745 0.758 0.739 0.767 0.777 0.765 0.751 0.745 0.748 0.729 0.745 0.757 0.753 0.75 0.746 0.747 0.735 0.732 0.739 0.734 0.725 0.721 0.733 0.725 0.732 0.743 0.744 0.748 0.728 0.716 0.733 0.726 0.713 0.74 0.754 0.764 0.752 0.736 0.734 0.741 0.74 0.732 0.745 0.755 0.751 0.744 0.731 0.733 0.744 0.731 0.712 0.708 0.729 0.73 0.727 0.707 0.703 0.729 0.75 0.76 0.751 0.739 0.724 0.73 0.74 0.737",
    "green": "0.092 0.096 0.098 0.097 0.098 0.095 0.095 0.097 0.095 0.094 0.097 0.098 0.096 0.101 0.103 0.104 0.107 0.109 0.112 0.115 0.125 0.14 0.16 0.187 0.229 0.285 0.343 0.39 0.435 0.464 0.472 0.476 0.481 0.462 0.447 0.441 0.426 0.406 0.373 0.347 0.337 0.314 0.285 0.277 0.266 0.25 0.23 0.207 0.186 0.171 0.16 0.148 0.141 0.136 0.13 0.126 0.123 0.121 0.122 0.119 0.114 0.115 0.117 0.117 0.118 0.12 0.122 0.128 0.132 0.139 0.144 0.146 0.15 0.152 0.157 0.159",
    "red": "0.04 0.046 0.048 0.053 0.049 0.05 0.053 0.055 0.057 0.056 0.059 0.057 0.061 0.061 0.06 0.062 0.062 0.062 0.061 0.062 0.06 0.059 0.057 0.058 0.058 0.058 0.056 0.055 0.056 0.059 0.057 0.055 0.059 0.059 0.058 0.059 0.061 0.061 0.063 0.063 0.067 0.068 0.072 0.08 0.09 0.099 0.124 0.154 0.192 0.255 0.287 0.349 0.402 0.443 0.487 0.513 0.558 0.584 0.62 0.606 0.609 0.651 0.612 0.61 0.65 0.638 0.627 0.62 0.63 0.628 0.642 0.639 0.657 0.639 0.635 0.642",
}


def cornell():
    src = ("source: Cornell University Program of Computer Graphics, Cornell Box data, "
           "graphics.cornell.edu/online/box/data.html")
    for name, values in CORNELL.items():
        v = [float(x) for x in values.split()]
        assert len(v) == 76
        wl = [400 + 4 * i for i in range(76)]
        write("cornell_" + name, ["Cornell box measured " + name + " wall reflectance", src,
                                  "units: reflectance factor (0..1)",
                                  "extension: held constant at the end values outside 400-700 nm",
                                  "kind: reflectance"], ["value"], wl, [v])
    write("cornell_light", ["Cornell box light, measured relative emission, piecewise linear", src,
                            "units: relative spectral radiance (scene 'scale' sets W m^-2 sr^-1 nm^-1)",
                            "extension: held constant at the end values outside 400-700 nm",
                            "kind: illuminant"], ["value"], [400, 500, 600, 700],
          [[0.0, 8.0, 15.6, 18.4]])


def blacklight():
    # Model, not a measurement: the low-pressure mercury lines in the near UV and violet,
    # with relative intensities typical of a Hg lamp, through a Wood's glass (NiO-doped)
    # filter that passes the 365 nm line and blocks most visible light. Each line is a
    # triangle of 2 nm full width at half maximum sampled every 0.5 nm.
    lines = {313.2: 0.25, 334.1: 0.06, 365.0: 1.0, 404.7: 0.40, 435.8: 0.80, 546.1: 1.0}
    filt = {313.2: 0.30, 334.1: 0.65, 365.0: 0.85, 404.7: 0.06, 435.8: 0.004, 546.1: 0.0}
    wl = [300 + 0.5 * i for i in range(2 * (830 - 300) + 1)]
    v = []
    for w in wl:
        s = 0.0
        for c, a in lines.items():
            s += a * filt[c] * max(0.0, 1.0 - abs(w - c) / 2.0)
        v.append(s / 0.85)
    write("blacklight_365", [
        "UV black light: modelled mercury lines through a Wood's glass filter (not a measurement)",
        "source: prisme's own model (tools/make_spectra.py); Hg line wavelengths from the NIST "
        "Atomic Spectra Database, intensities and filter values typical, not measured",
        "model: Hg lines 313.2, 334.1, 365.0, 404.7, 435.8, 546.1 nm with relative intensities "
        "0.25, 0.06, 1, 0.40, 0.80, 1 times filter transmittance 0.30, 0.65, 0.85, 0.06, 0.004, 0",
        "each line a triangle of 2 nm FWHM; peak at 365 nm normalised to 1",
        "units: relative spectral power", "kind: illuminant"], ["value"], wl, [v])


if __name__ == "__main__":
    import argparse

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=OUT, help="directory to write the .spd files into "
                        "(default: the source tree's spectra/)")
    args = parser.parse_args()
    if not os.path.isdir(COLORD):
        raise SystemExit("make_spectra.py: %s not found: install Debian's colord-data "
                         "(apt-get install colord-data)" % COLORD)
    OUT = args.out
    os.makedirs(OUT, exist_ok=True)
    cie()
    cornell()
    blacklight()
