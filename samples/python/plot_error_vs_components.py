#!/usr/bin/env python3
"""Compression error against the number of components: a generated material (the `vkbtf generate`
command: VKBTF_CLI, else `vkbtf` on PATH) read once into a numpy array (V, L, H, W, 3), compressed
by the vkbtf module at C = 1 … 16, the relative error ‖X − X̂‖_F / ‖X‖_F of each report plotted
with matplotlib and written as a PNG.

    python samples/python/plot_error_vs_components.py --out error.png [--material knit --size 16]
"""
import argparse
import os
import shutil
import subprocess
import tempfile

import matplotlib
import numpy as np

matplotlib.use(os.environ.get("MPLBACKEND", "Agg"))
import matplotlib.pyplot as plt  # noqa: E402

import vkbtf  # noqa: E402


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out", required=True, help="the PNG to write")
    p.add_argument("--material", default="knit", help="knit | leather | pebbles | weave")
    p.add_argument("--size", type=int, default=16, help="texels per side")
    p.add_argument("--max-components", type=int, default=16)
    a = p.parse_args()
    cli = os.environ.get("VKBTF_CLI") or shutil.which("vkbtf")
    if not cli:
        raise SystemExit("plot_error_vs_components: needs the vkbtf command to generate the material (set VKBTF_CLI)")
    vkbtf.set_quiet(True)
    with tempfile.TemporaryDirectory() as tmp:
        folder = os.path.join(tmp, a.material)
        subprocess.run([cli, "-q", "generate", "--material", a.material, "--size", str(a.size), "--format", "exr",
                        "--out", folder], check=True, stdout=subprocess.DEVNULL)
        material = vkbtf.open(folder)
        data = np.stack([np.stack([material.image(view=tuple(v), light=tuple(l)) for l in material.lights])
                         for v in material.views])
        cs = list(range(1, min(a.max_components, len(material.lights) - 1) + 1))
        errors = [vkbtf.compress(data, views=material.views, lights=material.lights, components=c, backend="cpu",
                                 out=os.path.join(tmp, f"c{c}.exr"))["relative_error"] for c in cs]
    for c, e in zip(cs, errors):
        print(f"C = {c:2d}: relative error {e:.5f}")
    if any(later > earlier * (1 + 1e-6) for earlier, later in zip(errors, errors[1:])):
        raise SystemExit("plot_error_vs_components: the error grew with C, which per-view PCA cannot do")
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(cs, errors, marker="o")
    ax.set_yscale("log")
    ax.set_xlabel("components C")
    ax.set_ylabel("relative error ‖X − X̂‖ / ‖X‖")
    ax.set_title(f"{a.material} {a.size}×{a.size}, {len(material.views)} views × {len(material.lights)} lights")
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(a.out, dpi=100)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
