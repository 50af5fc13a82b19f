"""The build of the Python package phong: setuptools for the packaging, CMake for the extension.

build_ext configures the CMake project with only the Python module (no command line, tests or
benchmarks) and builds the target phong_python, then puts the extension where setuptools packs
it. PHONG_BUILD_DIR names a build tree to reuse instead (the README's build/): only what changed
is rebuilt there. The version is the CMake project's, which `phong --version` prints.
"""
import os
import re
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent


def project_version():
    text = (ROOT / "CMakeLists.txt").read_text()
    return re.search(r"project\(phong VERSION ([0-9.]+)", text).group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        reused = os.environ.get("PHONG_BUILD_DIR")
        build_dir = Path(reused).resolve() if reused else Path(self.build_temp).resolve() / "cmake"
        if not reused:
            subprocess.run(["cmake", "-S", str(ROOT), "-B", str(build_dir),
                            "-DCMAKE_BUILD_TYPE=Release", f"-DPython3_EXECUTABLE={sys.executable}",
                            "-DPHONG_BUILD_APPS=OFF", "-DPHONG_BUILD_TESTS=OFF",
                            "-DPHONG_BUILD_BENCHMARKS=OFF", "-DPHONG_BUILD_GL_REFERENCE=OFF"],
                           check=True)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 1))
        subprocess.run(["cmake", "--build", str(build_dir), "--target", "phong_python",
                        "--parallel", jobs], check=True)
        built = sorted((build_dir / "python" / "phong").glob("_phong*.so"))
        if not built:
            raise RuntimeError(f"{build_dir}: CMake built no python/phong/_phong*.so")
        target = Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        self.copy_file(str(built[0]), str(target))


# setuptools' own build folder sits inside CMake's build/, not beside it.
(ROOT / "build" / "setuptools").mkdir(parents=True, exist_ok=True)
setup(
    version=project_version(),
    packages=["phong"],
    package_dir={"phong": "python/phong"},
    package_data={"phong": ["py.typed", "__init__.pyi"]},
    ext_modules=[Extension("phong._phong", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    options={"build": {"build_base": "build/setuptools"},
             "egg_info": {"egg_base": "build/setuptools"}},
    zip_safe=False,
)
