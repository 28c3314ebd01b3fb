"""Builds the Python package `loci` through CMake (pyproject.toml; docs/python.md).

The extension loci._loci is the CMake target loci_python, which lays the package out in
<build>/python/loci; the package also carries the shipped data (<build>/share/loci) as
loci/share/loci, where the module finds it (engine/base/data_files.h). With LOCI_BUILD_DIR
set to a configured CMake build directory, that directory is brought up to date and
reused (so CI compiles once); otherwise a Release build of the target alone is configured
under setuptools' build directory.
"""
import os
import re
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent
BUILD_DIR_VARIABLE = "LOCI_BUILD_DIR"
# setuptools' own build directory: a corner of the CMake build directory (build/ or the
# given one), so that pip install leaves the source tree as it was.
SETUPTOOLS_BUILD = Path(os.environ.get(BUILD_DIR_VARIABLE) or ROOT / "build").resolve() / "setuptools"


def project_version():
    text = (ROOT / "CMakeLists.txt").read_text()
    match = re.search(r"project\(loci VERSION ([0-9.]+)", text)
    if not match:
        raise RuntimeError("setup.py: no project(loci VERSION ...) in CMakeLists.txt")
    return match.group(1)


class CMakeBuild(build_ext):
    """Builds the extension with CMake and copies the package's compiled part and data."""

    def build_extension(self, ext):
        build = self.cmake_build_dir()
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 1))
        subprocess.run(["cmake", "--build", str(build), "--target", "loci_python", "-j", jobs], check=True)
        built = build / "python" / "loci" / ("_loci" + sysconfig.get_config_var("EXT_SUFFIX"))
        if not built.is_file():
            found = sorted(p.name for p in (build / "python" / "loci").glob("_loci*"))
            raise RuntimeError(f"setup.py: {built} is missing (found {found}); the build directory was configured "
                               f"for another Python than {sys.executable} (set -DPython_EXECUTABLE)")
        target = Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built, target)
        data = target.parent / "share" / "loci"
        shutil.rmtree(data, ignore_errors=True)
        shutil.copytree(build / "share" / "loci", data)  # the build tree's links, as files

    def cmake_build_dir(self):
        given = os.environ.get(BUILD_DIR_VARIABLE)
        if given:
            build = Path(given).resolve()
            if not (build / "CMakeCache.txt").is_file():
                raise RuntimeError(f"setup.py: {BUILD_DIR_VARIABLE}={given} is not a configured CMake build directory")
            return build
        build = Path(self.build_temp).resolve() / "cmake"
        args = ["cmake", "-S", str(ROOT), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release", "-DLOCI_BUILD_PYTHON=ON",
                "-DLOCI_BUILD_TESTS=OFF", "-DLOCI_BUILD_BENCH=OFF", "-DLOCI_BUILD_EXAMPLES=OFF",
                f"-DPython_EXECUTABLE={sys.executable}"]
        if shutil.which("ninja"):
            args += ["-G", "Ninja"]
        if shutil.which("ccache"):
            args.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
        subprocess.run(args, check=True)
        return build


SETUPTOOLS_BUILD.mkdir(parents=True, exist_ok=True)
setup(
    version=project_version(),
    packages=["loci"],
    package_dir={"loci": "bindings/python/loci"},
    package_data={"loci": ["py.typed", "*.pyi"]},
    ext_modules=[Extension("loci._loci", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    options={"build": {"build_base": str(SETUPTOOLS_BUILD)}, "egg_info": {"egg_base": str(SETUPTOOLS_BUILD)}},
    zip_safe=False,
)
