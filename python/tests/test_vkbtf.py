# The Python module against the `vkbtf` command on the same small inputs: every call must give what
# the command writes (images bit for bit, reports with the same keys and values), and errors must
# carry the command's messages.
import json
import sys
import threading

import numpy as np
import pytest

import vkbtf

pytestmark = pytest.mark.filterwarnings("error")

def directions(material):
    """A sampled (view, light) pair that is not the first of either list."""
    return tuple(material.views[2]), tuple(material.lights[5])


def cli_dir(v):
    return f"{v[0]:.17g},{v[1]:.17g}"


def test_open_raw_folder_and_dfmf_agree(materials):
    folder = vkbtf.open(materials["folder"])
    dfmf = vkbtf.open(materials["dfmf"])
    assert (folder.kind, dfmf.kind) == ("images", "dfmf")
    assert (folder.width, folder.height) == (16, 16)
    assert folder.components is None and dfmf.components is None
    assert folder.views.shape == (13, 2) and folder.lights.shape == (13, 2)
    np.testing.assert_allclose(folder.views, dfmf.views, rtol=0, atol=1e-4)
    np.testing.assert_allclose(folder.lights, dfmf.lights, rtol=0, atol=1e-4)
    v, l = directions(folder)
    image = folder.image(view=v, light=l)
    assert image.dtype == np.float32 and image.shape == (16, 16, 3)
    # The folder's file of that pair, read by the engine's reader, is the image itself.
    name = f"tv{int(round(v[0])):03d}_pv{int(round(v[1])):03d}"
    files = sorted(p for p in materials["folder"].rglob("*.exr") if name in p.name and
                   f"tl{int(round(l[0])):03d}_pl{int(round(l[1])):03d}" in p.name)
    assert len(files) == 1, files
    np.testing.assert_array_equal(image, vkbtf.read_image(files[0]))


def test_compressed_image_equals_decompress(materials, cli, tmp_path):
    c = vkbtf.open(materials["compressed"])
    assert c.kind == "compressed" and c.components == 4
    v, l = directions(c)
    out = tmp_path / "d.exr"
    cli("decompress", materials["compressed"], "--view", cli_dir(v), "--light", cli_dir(l), "--out", out)
    np.testing.assert_array_equal(c.image(view=v, light=l), vkbtf.read_image(out))


def test_compressed_arrays_reconstruct_the_image(materials):
    c = vkbtf.open(materials["compressed"])
    V, L, C = len(c.views), len(c.lights), c.components
    w = c.weights
    assert w.shape == (V, L, C) and w.dtype == np.float32 and not w.flags.writeable
    mean, eigen = c.mean(2), c.eigen_textures(2)
    assert mean.shape == (16, 16, 3) and eigen.shape == (C, 16, 16, 3)
    # X̂ = mean + Σ_k β_k E_k (docs/design.md): the arrays give back the decompressed image.
    rebuilt = mean + np.tensordot(w[2, 5], eigen, axes=1)
    np.testing.assert_allclose(rebuilt, c.image(view=tuple(c.views[2]), light=tuple(c.lights[5])), rtol=0, atol=1e-5)
    np.testing.assert_array_equal(c.mean(tuple(c.views[2])), mean)


def test_unsampled_direction_is_the_cli_error(materials, cli, tmp_path):
    r = cli("decompress", materials["compressed"], "--view", "1,2", "--light", "0,0", "--out", tmp_path / "x.exr", ok=False)
    assert r.returncode == 1
    with pytest.raises(vkbtf.Error) as e:
        vkbtf.open(materials["compressed"]).image(view=(1, 2), light=(0, 0))
    assert r.stderr.strip() == f"vkbtf: error: {e.value}"


def test_missing_file_is_an_error_naming_it(materials, cli, tmp_path):
    missing = tmp_path / "none.exr"
    r = cli("render", "--material", missing, "--out", tmp_path / "r.exr", ok=False)
    with pytest.raises(vkbtf.Error) as e:
        vkbtf.render(missing)
    assert r.stderr.strip() == f"vkbtf: error: {e.value}"
    with pytest.raises(vkbtf.Error, match="none.exr"):
        vkbtf.open(missing)


def assert_same_report(report, cli_report, keys):
    """The same keys as the CLI's --report, and the same values where the run decides them."""
    assert set(report) == set(cli_report)
    for key in keys:
        assert report[key] == cli_report[key], key


def test_compress_path_report_equals_cli(materials, tmp_path):
    report = vkbtf.compress(materials["folder"], components=4, backend="cpu", out=tmp_path / "p.exr")
    assert_same_report(report, materials["report"], ("components", "views", "lights", "width", "height", "relative_error"))
    a, b = vkbtf.open(tmp_path / "p.exr"), vkbtf.open(materials["compressed"])
    np.testing.assert_array_equal(a.weights, b.weights)


def test_compress_numpy_array_equals_compressing_the_folder(materials, tmp_path):
    folder = vkbtf.open(materials["folder"])
    data = np.stack([np.stack([folder.image(view=tuple(v), light=tuple(l)) for l in folder.lights])
                     for v in folder.views])
    assert data.shape == (13, 13, 16, 16, 3)
    calls = []
    report = vkbtf.compress(data, views=folder.views, lights=folder.lights, components=4, backend="cpu",
                            out=tmp_path / "n.exr", progress=lambda *a: calls.append(a))
    assert report["relative_error"] == materials["report"]["relative_error"]
    assert calls and calls[-1] == ("compress", 13, 13)
    a, b = vkbtf.open(tmp_path / "n.exr"), vkbtf.open(materials["compressed"])
    v, l = directions(a)
    np.testing.assert_array_equal(a.image(view=v, light=l), b.image(view=v, light=l))


def test_compress_errors(materials, tmp_path):
    with pytest.raises(vkbtf.Error, match=r"components must be in 1\.\.12"):
        vkbtf.compress(materials["folder"], components=13, out=tmp_path / "x.exr")
    with pytest.raises(vkbtf.Error, match=r"shape \(V, L, H, W, 3\)"):
        vkbtf.compress(np.zeros((2, 2, 4, 4)), views=np.zeros((2, 2)), lights=np.zeros((2, 2)), out=tmp_path / "x.exr")
    with pytest.raises(vkbtf.Error, match="views="):
        vkbtf.compress(np.zeros((2, 3, 4, 4, 3)), views=np.zeros((3, 2)), lights=np.zeros((3, 2)), out=tmp_path / "x.exr")
    assert not (tmp_path / "x.exr").exists()


RENDER = dict(size=(32, 24), camera="30,35", lights=["dir:40,50,2", "point:1,2,3,0.5"])


def test_render_equals_cli_exr(materials, cli, tmp_path):
    out = tmp_path / "r.exr"
    cli("render", "--material", materials["compressed"], "--size", "32x24", "--camera", "30,35", "--light", "dir:40,50,2",
        "--light", "point:1,2,3,0.5", "--out", out, "--report", tmp_path / "r.json")
    image = vkbtf.render(vkbtf.open(materials["compressed"]), **RENDER)
    assert image.shape == (24, 32, 3) and image.dtype == np.float32
    np.testing.assert_array_equal(image, vkbtf.read_image(out))
    rgba = vkbtf.render(materials["compressed"], alpha=True, **RENDER)
    np.testing.assert_array_equal(rgba[..., :3], image)
    assert float((rgba[..., 3] > 0.5).mean()) == json.loads((tmp_path / "r.json").read_text())["coverage"]


def test_render_defaults_and_texture_space_equal_cli(materials, cli, tmp_path):
    cli("render", "--material", materials["tiles"], "--out", tmp_path / "d.exr")
    np.testing.assert_array_equal(vkbtf.render(materials["tiles"]), vkbtf.read_image(tmp_path / "d.exr"))
    cli("render", "--material", materials["compressed"], "--texture-space", "--view", "30,90", "--light", "45,0",
        "--out", tmp_path / "t.exr")
    t = vkbtf.render(materials["compressed"], texture_space=True, view=(30, 90), lights=(45, 0))
    np.testing.assert_array_equal(t, vkbtf.read_image(tmp_path / "t.exr"))


def test_render_environment_equals_cli(materials, cli, tmp_path):
    sky = tmp_path / "sky.exr"
    cli("generate-env", "--kind", "sky", "--width", "64", "--out", sky)
    cli("render", "--material", materials["compressed"], "--size", "24x16", "--env", sky, "--env-rotate", "30",
        "--out", tmp_path / "e.exr")
    image = vkbtf.render(materials["compressed"], size=(24, 16), env=sky, env_rotate=30)
    np.testing.assert_array_equal(image, vkbtf.read_image(tmp_path / "e.exr"))
    assert float(image.max()) > 0.0  # the environment alone lights it
    cli("render", "--material", materials["compressed"], "--texture-space", "--view", "30,0", "--env", sky,
        "--out", tmp_path / "te.exr")
    t = vkbtf.render(materials["compressed"], texture_space=True, view=(30, 0), env=sky)
    np.testing.assert_array_equal(t, vkbtf.read_image(tmp_path / "te.exr"))


def test_render_argument_errors(materials):
    with pytest.raises(vkbtf.UsageError, match="size must be WxH"):
        vkbtf.render(materials["compressed"], size=(0, 4))
    with pytest.raises(vkbtf.UsageError, match="a light is dir:"):
        vkbtf.render(materials["compressed"], lights=["sun:1,2"])
    with pytest.raises(vkbtf.Error, match="sky.hdr"):
        vkbtf.render(materials["compressed"], env="sky.hdr")  # no such file
    with pytest.raises(vkbtf.Error, match="not a vkbtf compressed BTF or tile set"):
        vkbtf.render(materials["folder"])


def test_synthesize_equals_cli(materials, tmp_path):
    report = vkbtf.synthesize(materials["pebbles"], tries=16, backend="cpu", out=tmp_path / "t.exr")
    assert_same_report(report, materials["tiles_report"], ("settings", "exemplar", "epsilon", "diamonds", "interiors"))
    a, b = vkbtf.open(tmp_path / "t.exr"), vkbtf.open(materials["tiles"])
    assert a.kind == "tileset" and a.components == 3
    v, l = directions(a)
    np.testing.assert_array_equal(a.image(view=v, light=l, size=(20, 12)), b.image(view=v, light=l, size=(20, 12)))


def test_tile_set_image_and_tile_equal_cli(materials, cli, tmp_path):
    tiles = vkbtf.open(materials["tiles"])
    v, l = directions(tiles)
    cli("decompress", materials["tiles"], "--view", cli_dir(v), "--light", cli_dir(l), "--size", "40x24",
        "--seed", 9, "--out", tmp_path / "d.exr")
    image = tiles.image(view=v, light=l, size=(40, 24), seed=9)
    assert image.shape == (24, 40, 3)
    np.testing.assert_array_equal(image, vkbtf.read_image(tmp_path / "d.exr"))
    with pytest.raises(vkbtf.Error, match="give --size WxH"):
        tiles.image(view=v, light=l)
    cli("tile", materials["tiles"], "--size", "40x24", "--seed", 9, "--out", tmp_path / "cli_tiled.exr")
    tiled = vkbtf.tile(tiles, size=(40, 24), seed=9, out=tmp_path / "tiled.exr")
    assert tiled.kind == "compressed" and (tiled.width, tiled.height) == (40, 24)
    np.testing.assert_array_equal(tiled.weights, vkbtf.open(tmp_path / "cli_tiled.exr").weights)
    np.testing.assert_array_equal(tiled.image(view=v, light=l), image)


def test_long_calls_release_the_gil(materials):
    """With preemptive GIL switching off, this thread can only run while the worker's render has
    released the GIL: it must find the render still running."""
    started, done = threading.Event(), threading.Event()

    def work():
        started.set()
        vkbtf.render(materials["compressed"], size=(64, 64))
        done.set()

    interval = sys.getswitchinterval()
    sys.setswitchinterval(100.0)
    try:
        t = threading.Thread(target=work)
        t.start()
        started.wait()
        running_while_rendering = not done.is_set()
        t.join()
    finally:
        sys.setswitchinterval(interval)
    assert running_while_rendering and done.is_set()


def test_no_validation_messages():
    assert vkbtf.validation_messages() == 0
