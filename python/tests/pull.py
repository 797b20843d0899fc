"""The Python pull controller the tests use: examples/python/pull_drawer.py's, imported from there."""

import importlib.util
import pathlib

_path = pathlib.Path(__file__).resolve().parents[2] / "examples" / "python" / "pull_drawer.py"
_spec = importlib.util.spec_from_file_location("pull_drawer", _path)
pull_drawer = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(pull_drawer)
Pull = pull_drawer.Pull
