#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Draws docs/img/{door_key,fork,rock_sample}.svg from the geometry in
include/sabpi/benchmarks/*.hpp (numbers copied by hand; re-run after changing them).
Usage: python3 docs/img/benchmarks_svg.py  (writes next to this file)."""
import os

S = 40  # pixels per metre
M = 30  # margin in pixels
W = 10  # workspace [0, 10]^2


def px(x):
    return M + x * S


def py(y):
    return M + (W - y) * S


class Svg:
    def __init__(self, title):
        self.items = []
        size = 2 * M + W * S
        self.head = (f'<svg xmlns="http://www.w3.org/2000/svg" width="{size}" height="{size + 20}" '
                     f'viewBox="0 0 {size} {size + 20}" font-family="sans-serif" font-size="12">\n'
                     f'<title>{title}</title>\n'
                     f'<rect x="0" y="0" width="{size}" height="{size + 20}" fill="white"/>\n')
        for v in range(0, W + 1):
            self.items.append(f'<line x1="{px(v)}" y1="{py(0)}" x2="{px(v)}" y2="{py(W)}" '
                              f'stroke="#eee"/>')
            self.items.append(f'<line x1="{px(0)}" y1="{py(v)}" x2="{px(W)}" y2="{py(v)}" '
                              f'stroke="#eee"/>')
            self.items.append(f'<text x="{px(v)}" y="{py(0) + 14}" text-anchor="middle" '
                              f'fill="#888" font-size="10">{v}</text>')
            self.items.append(f'<text x="{px(0) - 6}" y="{py(v) + 4}" text-anchor="end" '
                              f'fill="#888" font-size="10">{v}</text>')
        self.title = title

    def box(self, x0, y0, x1, y1, fill, stroke="none", opacity=1.0, dash=None):
        d = f' stroke-dasharray="{dash}"' if dash else ""
        self.items.append(f'<rect x="{px(x0)}" y="{py(y1)}" width="{(x1 - x0) * S}" '
                          f'height="{(y1 - y0) * S}" fill="{fill}" fill-opacity="{opacity}" '
                          f'stroke="{stroke}"{d}/>')

    def circle(self, x, y, r, fill, stroke="none", opacity=1.0, dash=None):
        d = f' stroke-dasharray="{dash}"' if dash else ""
        self.items.append(f'<circle cx="{px(x)}" cy="{py(y)}" r="{r * S}" fill="{fill}" '
                          f'fill-opacity="{opacity}" stroke="{stroke}"{d}/>')

    def text(self, x, y, s, color="black", anchor="middle"):
        self.items.append(f'<text x="{px(x)}" y="{py(y) + 4}" text-anchor="{anchor}" '
                          f'fill="{color}">{s}</text>')

    def start(self, x, y):
        self.circle(x, y, 0.15, "#1f5fd0")
        self.text(x + 0.3, y, "start", "#1f5fd0", "start")

    def save(self, path, legend):
        self.items.append(f'<rect x="{px(0)}" y="{py(W)}" width="{W * S}" height="{W * S}" '
                          f'fill="none" stroke="black" stroke-width="2"/>')
        self.items.append(f'<text x="{M}" y="{2 * M + W * S + 12}" fill="#444">{legend}</text>')
        with open(path, "w") as f:
            f.write(self.head + "\n".join(self.items) + "\n</svg>\n")


WALL = "#555"
here = os.path.dirname(os.path.abspath(__file__))

# Door-Key: door_key.hpp
s = Svg("Door-Key")
s.box(3, 3, 7, 5, WALL)
s.text(5, 4, "wall", "white")
for i, x0 in enumerate([1.0, 4.5, 8.0]):
    s.box(x0, 8, x0 + 1, 9, "#f2c14e", "#b58900")
    s.text(x0 + 0.5, 9.4, f"key{i}")
s.box(8, 1, 9, 2, "#7fc97f", "#2a7f2a")
s.text(8.5, 2.4, "door")
s.start(1, 1)
s.save(os.path.join(here, "door_key.svg"),
       "grey: hard obstacle; yellow: key regions (correctkey iff e = i, observed perfectly); green: door")

# Fork: fork.hpp
s = Svg("Fork")
for x0, x1 in [(0, 2), (3.5, 6.5), (8, 10)]:
    s.box(x0, 3, x1, 7, WALL)
s.text(5, 5, "block", "white")
s.box(2, 3, 3.5, 7, "#e45756", "#a02020", 0.45)
s.box(6.5, 3, 8, 7, "#e45756", "#a02020", 0.45)
s.text(2.75, 5, "left", "black")
s.text(7.25, 5, "right", "black")
s.box(0, 8.5, 10, 10, "#7fc97f", "#2a7f2a", 0.6)
s.text(5, 9.25, "exit")
s.circle(2.75, 1.75, 1.0, "#4c9be8", "#1f5fd0", 0.2, "4 3")
s.circle(7.25, 1.75, 1.0, "#4c9be8", "#1f5fd0", 0.2, "4 3")
s.text(2.75, 1.75, "look L", "#1f5fd0")
s.text(7.25, 1.75, "look R", "#1f5fd0")
s.start(5, 1)
s.save(os.path.join(here, "fork.svg"),
       "grey: walls; red: passages (obs iff blocked); dashed: sensors (accuracy 0.8); green: exit")

# Rock-Sample: rock_sample.hpp
s = Svg("Rock-Sample")
for i, (x, y) in enumerate([(3, 7), (6, 3), (8, 8)]):
    s.circle(x, y, 2.0, "#4c9be8", "#1f5fd0", 0.15, "4 3")
    s.circle(x, y, 0.5, "#f2c14e", "#b58900")
    s.text(x, y, f"rock{i}")
s.start(1, 1)
s.save(os.path.join(here, "rock_sample.svg"),
       "yellow: sample discs r = 0.5 (sample; good iff rock good); dashed: sensor discs r = 2 (0.8)")
