"""Shared helpers: the command line to compare against, and scenes written as files for it."""
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

PHONG_EXE = os.environ.get("PHONG_EXE", "")
SOURCE_DIR = Path(os.environ.get("PHONG_SOURCE_DIR", Path(__file__).resolve().parents[2]))


def pytest_configure(config):
    config.addinivalue_line("markers", "slow: runs pip, build or cmake (test_packaging.py)")


def run_cli(*args, check=True):
    """Runs the phong command line; returns the CompletedProcess (text)."""
    if not PHONG_EXE:
        pytest.skip("PHONG_EXE is not set (ctest sets it)")
    result = subprocess.run([PHONG_EXE, *map(str, args)], capture_output=True, text=True)
    if check and result.returncode != 0:
        raise AssertionError(f"phong {' '.join(map(str, args))} failed ({result.returncode}):\n"
                             f"{result.stderr}")
    return result


def cli_json(*args):
    return json.loads(run_cli(*args, "--json").stdout)


def write_scene(tmp_path, scene, name="scene.json"):
    path = tmp_path / name
    path.write_text(json.dumps(scene))
    return path


def vec_arg(v):
    """A float32 vector as the command line reads it back to the same floats."""
    import numpy as np
    return ",".join(repr(float(np.float32(x))) for x in v)
