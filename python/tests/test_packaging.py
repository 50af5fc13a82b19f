"""The package as users install it: pip into a clean venv, a wheel, and `cmake --install --prefix`.

Slow (marked so): each runs pip, build or cmake in a subprocess. To stay within a few minutes on
two cores they reuse the build tree ctest runs in (PHONG_BUILD_DIR, which setup.py's build_ext
builds the target phong_python in: nothing is left to compile there) instead of configuring and
compiling the library again; what they check is the packaging itself: the files a user gets,
where they go, and that the installed module imports and renders outside the source tree.
ctest runs this file once, from the Release tree only (python/tests/CMakeLists.txt).
"""
import os
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from conftest import SOURCE_DIR, run_cli

pytestmark = pytest.mark.slow

BUILD_DIR = os.environ.get("PHONG_BUILD_DIR", "")
SYSTEM_PYTHON = "/usr/bin/python3"
CHECK = ("import phong, numpy; image = phong.render(None, width=16, height=12); "
         "assert image.shape == (12, 16, 3) and image.std() > 0; "
         "print(phong.__version__); print(phong.__file__)")


def need_build_dir():
    if not BUILD_DIR:
        pytest.skip("PHONG_BUILD_DIR is not set (ctest sets it)")


def run(args, cwd, env_extra=None, timeout=600):
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME")}
    env.update(env_extra or {})
    result = subprocess.run([str(a) for a in args], cwd=cwd, env=env, capture_output=True,
                            text=True, timeout=timeout)
    assert result.returncode == 0, f"{args} failed:\n{result.stdout}\n{result.stderr}"
    return result.stdout


def cli_version():
    return run_cli("--version").stdout.split()[-1]


def make_venv(tmp_path):
    venv = tmp_path / "venv"
    run([SYSTEM_PYTHON, "-m", "venv", "--system-site-packages", venv], cwd=tmp_path)
    return venv / "bin" / "python3"


def check_import(python, cwd, prefix, env_extra=None):
    version, location = run([python, "-c", CHECK], cwd=cwd, env_extra=env_extra).split()
    assert version == cli_version()
    assert Path(location).resolve().is_relative_to(Path(prefix).resolve()), location


def test_pip_installs_the_package_into_a_clean_venv(tmp_path):
    need_build_dir()
    python = make_venv(tmp_path)
    run([python, "-m", "pip", "install", "--no-build-isolation", "--no-index", SOURCE_DIR],
        cwd=tmp_path, env_extra={"PHONG_BUILD_DIR": BUILD_DIR})
    check_import(python, tmp_path, tmp_path / "venv")
    listed = run([python, "-m", "pip", "show", "-f", "phong"], cwd=tmp_path)
    assert "phong/py.typed" in listed and "phong/__init__.pyi" in listed


def test_build_makes_a_wheel_that_installs(tmp_path):
    need_build_dir()
    out = tmp_path / "dist"
    run([SYSTEM_PYTHON, "-m", "build", "--wheel", "--no-isolation", "--outdir", out, SOURCE_DIR],
        cwd=tmp_path, env_extra={"PHONG_BUILD_DIR": BUILD_DIR})
    wheels = list(out.glob("phong-*.whl"))
    assert len(wheels) == 1, wheels
    assert wheels[0].name.startswith(f"phong-{cli_version()}-cp3")
    names = zipfile.ZipFile(wheels[0]).namelist()
    for wanted in ("phong/__init__.py", "phong/__init__.pyi", "phong/py.typed"):
        assert wanted in names, names
    assert any(n.startswith("phong/_phong.") and n.endswith(".so") for n in names), names
    python = make_venv(tmp_path)
    run([python, "-m", "pip", "install", "--no-index", wheels[0]], cwd=tmp_path)
    check_import(python, tmp_path, tmp_path / "venv")


def test_cmake_install_puts_the_module_under_the_prefix(tmp_path):
    need_build_dir()
    prefix = tmp_path / "prefix"
    run(["cmake", "--install", BUILD_DIR, "--prefix", prefix], cwd=tmp_path)
    assert (prefix / "bin" / "phong").exists()
    packages = list(prefix.glob("lib/python3*/*-packages/phong"))
    assert len(packages) == 1, list(prefix.rglob("*"))
    check_import(SYSTEM_PYTHON, tmp_path, prefix, {"PYTHONPATH": str(packages[0].parent)})
