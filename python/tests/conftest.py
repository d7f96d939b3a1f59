# Fixtures of the Python suite: the `vkbtf` command (VKBTF_CLI, default build/samples/vkbtf) and
# small generated materials in every form, made once per session with that command.
import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def cli_path():
    return os.environ.get("VKBTF_CLI", str(ROOT / "build" / "samples" / "vkbtf"))


def run_cli(*args, ok=True):
    r = subprocess.run([cli_path(), "-q", *map(str, args)], capture_output=True, text=True)
    if ok:
        assert r.returncode == 0, f"vkbtf {' '.join(map(str, args))}: {r.stderr}"
    return r


@pytest.fixture(scope="session")
def cli():
    if not os.access(cli_path(), os.X_OK):
        pytest.fail(f"{cli_path()}: the vkbtf command is needed to check the module against it (set VKBTF_CLI)")
    return run_cli


@pytest.fixture(scope="session")
def materials(cli, tmp_path_factory):
    """knit 16×16, 13 × 13 directions: an EXR image folder, a DFMF .btf, its compressed form (C = 4,
    CPU backend) with the CLI's report, and a pebbles 32×32 compressed file with its tile set."""
    d = tmp_path_factory.mktemp("materials")
    m = {"dir": d}
    m["folder"] = d / "knit"
    cli("generate", "--material", "knit", "--size", 16, "--sampling", "test13", "--format", "exr", "--out", m["folder"])
    m["dfmf"] = d / "knit.btf"
    cli("generate", "--material", "knit", "--size", 16, "--sampling", "test13", "--format", "btf", "--out", m["dfmf"])
    m["compressed"] = d / "knit.exr"
    cli("compress", m["folder"], "--components", 4, "--backend", "cpu", "--out", m["compressed"],
        "--report", d / "knit.report.json")
    m["report"] = json.loads((d / "knit.report.json").read_text())
    m["pebbles"] = d / "pebbles.exr"
    cli("generate", "--material", "pebbles", "--size", 32, "--sampling", "test13", "--format", "exr",
        "--out", d / "pebbles")
    cli("compress", d / "pebbles", "--components", 3, "--backend", "cpu", "--out", m["pebbles"])
    m["tiles"] = d / "tiles.exr"
    cli("synthesize", m["pebbles"], "--tries", 16, "--backend", "cpu", "--out", m["tiles"],
        "--report", d / "tiles.report.json")
    m["tiles_report"] = json.loads((d / "tiles.report.json").read_text())
    return m
