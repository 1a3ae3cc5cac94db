# SPDX-License-Identifier: BSD-3-Clause
"""The committed type stubs describe the built module: every stub parses,
and regenerating them from the module changes nothing (rerun
python/tools/make_stubs.py after changing a binding)."""
import ast
import pathlib
import sys

PYTHON_DIR = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(PYTHON_DIR / "tools"))
import make_stubs  # noqa: E402


def test_stubs_parse_and_match_the_module():
    for name, text in make_stubs.stubs().items():
        committed = (PYTHON_DIR / "travkit" / name).read_text()
        ast.parse(committed, filename=name)
        assert committed == text, f"python/travkit/{name} is out of date: run python/tools/make_stubs.py"


def test_stubs_name_every_public_class_and_function():
    import travkit
    pff = (PYTHON_DIR / "travkit" / "pff.pyi").read_text()
    for name in ("class PffParams", "class Filter", "class DepthImageFilter", "def process(self, points"):
        assert name in pff
    for sub in make_stubs.SUBMODULES:
        text = (PYTHON_DIR / "travkit" / f"{sub}.pyi").read_text()
        for key in vars(getattr(travkit, sub)):
            if not key.startswith("_"):
                assert key in text, f"{sub}.{key} missing from the stubs"
