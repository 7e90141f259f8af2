"""Builds the Python package cadseg offline with Debian's setuptools, wheel,
pybind11 and numpy (no scikit-build-core):

    python3 -m venv --system-site-packages V
    V/bin/pip install --no-index --no-build-isolation ./python

The extension cadseg._cadseg is the CMake target `_cadseg` of the whole
repository (the folder above this one), configured with -DCADSEG_PYTHON=ON
for this interpreter; this file only drives CMake and copies the result.
Environment: CADSEG_SOURCE_DIR (the repository root, if this folder was
copied elsewhere), CADSEG_CMAKE_BUILD_DIR (reuse a build folder; one already configured with
CADSEG_PYTHON=ON is only rebuilt, not reconfigured),
CMAKE_BUILD_PARALLEL_LEVEL (jobs), CADSEG_CMAKE_ARGS (more -D options).
"""

import os
import re
import shlex
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.environ.get("CADSEG_SOURCE_DIR") or os.path.dirname(HERE))


def _version() -> str:
    try:
        with open(os.path.join(ROOT, "CMakeLists.txt"), encoding="utf-8") as f:
            m = re.search(r"project\(cadseg VERSION ([0-9.]+)", f.read())
        return m.group(1) if m else "0"
    except OSError:
        return "0"


class CMakeExtension(Extension):
    def __init__(self, name: str) -> None:
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    """Configures the repository with CMake and builds the target _cadseg."""

    def build_extension(self, ext: Extension) -> None:
        if not os.path.isfile(os.path.join(ROOT, "include", "cadseg", "pipeline.h")):
            raise SystemExit(f"cadseg: the C++ sources are not at {ROOT}: install from the repository "
                             "(pip install ./python) or set CADSEG_SOURCE_DIR to the repository root")
        build_dir = os.path.abspath(os.environ.get("CADSEG_CMAKE_BUILD_DIR") or os.path.join(self.build_temp, "cmake"))
        try:
            import pybind11
            pybind11_dir = ["-Dpybind11_DIR=" + pybind11.get_cmake_dir()]
        except ImportError:  # the CMake package of pybind11-dev alone is enough
            pybind11_dir = []
        cfg = ["cmake", "-S", ROOT, "-B", build_dir, "-DCMAKE_BUILD_TYPE=Release", "-DCADSEG_PYTHON=ON",
               "-DCADSEG_TESTS=OFF", "-DCADSEG_BENCH=OFF", "-DCADSEG_OCCT=OFF",
               "-DPython_EXECUTABLE=" + sys.executable] + pybind11_dir
        if shutil.which("ninja"):
            cfg += ["-G", "Ninja"]
        if shutil.which("ccache"):
            cfg += ["-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"]
        cfg += shlex.split(os.environ.get("CADSEG_CMAKE_ARGS", ""))
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL") or str(os.cpu_count() or 1)
        # A build folder given by CADSEG_CMAKE_BUILD_DIR that is configured
        # already with the module (the README's build, as scripts/test.sh
        # installs it) is only brought up to date: reconfiguring it with the
        # options above would turn off its tests and OCCT verbs.
        cache = os.path.join(build_dir, "CMakeCache.txt")
        reuse = bool(os.environ.get("CADSEG_CMAKE_BUILD_DIR")) and os.path.isfile(cache) and \
            "CADSEG_PYTHON:BOOL=ON" in open(cache, encoding="utf-8", errors="replace").read()
        if not reuse:
            subprocess.check_call(cfg)
        subprocess.check_call(["cmake", "--build", build_dir, "--target", "_cadseg", "-j", jobs])
        name = os.path.basename(self.get_ext_filename(ext.name))
        built = os.path.join(build_dir, "python", "cadseg", name)
        if not os.path.isfile(built):
            raise SystemExit(f"cadseg: CMake did not produce {built} (is it built for {sys.executable}?)")
        dest = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(dest), exist_ok=True)
        shutil.copyfile(built, dest)


setup(
    name="cadseg",
    version=_version(),
    description="Segment CAD triangle meshes into planes, cylinders, cones, spheres, tori and freeform regions",
    packages=["cadseg"],
    package_data={"cadseg": ["py.typed", "*.pyi"]},
    ext_modules=[CMakeExtension("cadseg._cadseg")],
    cmdclass={"build_ext": CMakeBuild},
    python_requires=">=3.9",
    install_requires=["numpy"],
    extras_require={"dask": ["distributed"]},
    zip_safe=False,
)
