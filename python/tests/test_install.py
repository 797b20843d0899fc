"""`cmake --install` puts the package in PREFIX/lib/python3.X/site-packages/ajar, where it runs away
from the source and build trees, its data found beside the installed libajar_data.so."""

import os
import pathlib
import subprocess
import sys

import pytest


def test_installed_package_runs_an_episode(tmp_path):
    build = os.environ.get("AJAR_BUILD_DIR")
    if not build:
        pytest.fail("AJAR_BUILD_DIR is not set (ctest sets it)")
    prefix = tmp_path / "prefix"
    subprocess.run(["cmake", "--install", build, "--prefix", str(prefix)], check=True,
                   capture_output=True)
    site = prefix / "lib" / ("python%d.%d" % sys.version_info[:2]) / "site-packages"
    assert (site / "ajar" / "__init__.py").exists()
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "AJAR_DATA_DIR")}
    env["PYTHONPATH"] = str(site)
    code = ("import ajar, os; print(ajar.__file__); "
            "w = ajar.load_world(os.path.join(%r, 'share/ajar/kitchen.yaml')); "
            "print(ajar.run_episode(w, 'drawer', start='grasped')['success'])" % str(prefix))
    out = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True,
                         cwd=tmp_path, env=env).stdout.split()
    assert pathlib.Path(out[0]).is_relative_to(site)
    assert out[1] == "True"
