"""Saving figures: every figure is written as PNG and SVG and embedded in the page as PNG."""

from __future__ import annotations

import base64
import os
from dataclasses import dataclass

import matplotlib

matplotlib.use("Agg")  # headless: no display, no network
import matplotlib.pyplot as plt  # noqa: E402


@dataclass
class Figure:
    name: str        # file stem
    title: str
    png: str         # path of the PNG
    svg: str         # path of the SVG
    caption: str = ""

    def data_uri(self) -> str:
        with open(self.png, "rb") as f:
            return "data:image/png;base64," + base64.b64encode(f.read()).decode("ascii")


def save(fig, out_dir: str, name: str, title: str, caption: str = "") -> Figure:
    os.makedirs(os.path.join(out_dir, "figures"), exist_ok=True)
    png = os.path.join(out_dir, "figures", name + ".png")
    svg = os.path.join(out_dir, "figures", name + ".svg")
    fig.savefig(png, dpi=110, bbox_inches="tight")
    fig.savefig(svg, bbox_inches="tight")
    plt.close(fig)
    return Figure(name, title, png, svg, caption)
