"""Packaging hook only (everything else is in pyproject.toml): building the package first copies the
editor's Blockly files from the npm packages into src/cas/web/static/vendor/blockly/ (see
tools/vendor_blockly.py), so a wheel serves the editor without node_modules."""

import importlib.util
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

ROOT = Path(__file__).resolve().parent


class BuildWithEditorAssets(build_py):
    def run(self):
        spec = importlib.util.spec_from_file_location("vendor_blockly", ROOT / "tools" / "vendor_blockly.py")
        if spec is not None and spec.loader is not None and (ROOT / "tools" / "vendor_blockly.py").is_file():
            module = importlib.util.module_from_spec(spec)
            spec.loader.exec_module(module)
            if (module.SOURCE / "package.json").is_file() and not module.is_current():
                module.vendor()
            elif not (module.TARGET / "blockly.min.js").is_file():
                self.warn("Blockly is not installed (npm ci in src/cas/web): the wheel's editor will answer 503")
        super().run()


setup(cmdclass={"build_py": BuildWithEditorAssets})
