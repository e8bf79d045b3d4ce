# SPDX-License-Identifier: MIT
"""The extension b720._b720 built by CMake (pyproject.toml has the rest).

The build folder: B720_BUILD_DIR, else build/ when the quick start has configured it (only the
module is brought up to date), else build/pip (a configure and build of the module's floors).
"""
import glob
import os
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        bdir = os.environ.get("B720_BUILD_DIR")
        if not bdir:
            bdir = os.path.join(ROOT, "build")
            if not os.path.exists(os.path.join(bdir, "CMakeCache.txt")):
                bdir = os.path.join(ROOT, "build", "pip")
        if not os.path.exists(os.path.join(bdir, "CMakeCache.txt")):
            cfg = ["cmake", "-S", ROOT, "-B", bdir, "-DCMAKE_BUILD_TYPE=Release", "-DBUILD_TESTING=OFF"]
            if shutil.which("ccache"):
                cfg.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
            subprocess.check_call(cfg)
        subprocess.check_call(["cmake", "--build", bdir, "--target", "_b720", "-j", os.environ.get("B720_JOBS", "2")])
        built = glob.glob(os.path.join(bdir, "python", "b720", "_b720*.so"))
        if len(built) != 1:
            sys.exit("setup.py: expected one _b720*.so in %s/python/b720, found %s" % (bdir, built))
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(built[0], target)


# setuptools' own scratch (build/lib..., the egg-info) under build/setuptools, beside CMake's.
SCRATCH = os.path.join("build", "setuptools")
os.makedirs(os.path.join(ROOT, SCRATCH), exist_ok=True)
setup(ext_modules=[Extension("b720._b720", sources=[])], cmdclass={"build_ext": CMakeBuild},
      options={"build": {"build_base": SCRATCH}, "egg_info": {"egg_base": SCRATCH}})
