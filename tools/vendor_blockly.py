"""Copy the editor's block library (Blockly, from the npm packages in src/cas/web/node_modules) into the
Python package, so that an installed wheel serves it: src/cas/web/static/vendor/blockly/.

Only what the page loads is copied: `blockly.min.js` (the core, the standard blocks and the English
messages in one file), the `media/` folder it points at, and the licence (Apache-2.0, with a header
naming the package and version). bin/setup runs this after `npm ci`; setup.py runs it when a wheel
is built. Run from the repository root:

    python tools/vendor_blockly.py [--check]
"""

from __future__ import annotations

import argparse
import json
import shutil
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SOURCE = ROOT / "src" / "cas" / "web" / "node_modules" / "blockly"
TARGET = ROOT / "src" / "cas" / "web" / "static" / "vendor" / "blockly"
LICENSE_TEXT = ROOT / "tools" / "licenses" / "Apache-2.0.txt"
FILES = ("blockly.min.js",)
FOLDERS = ("media",)


def vendor(source: Path = SOURCE, target: Path = TARGET) -> Path:
    """Copy Blockly's served files from `source` (an npm package folder) into `target`; returns it."""
    package = json.loads((source / "package.json").read_text(encoding="utf-8"))
    tmp = target.with_name(target.name + ".tmp")
    shutil.rmtree(tmp, ignore_errors=True)
    tmp.mkdir(parents=True)
    for name in FILES:
        shutil.copy2(source / name, tmp / name)
    for name in FOLDERS:
        shutil.copytree(source / name, tmp / name)
    header = (f"{package['name']} {package['version']} (https://github.com/google/blockly), "
              f"Copyright Google LLC, licensed under {package['license']}:\n\n")
    (tmp / "LICENSE").write_text(header + LICENSE_TEXT.read_text(encoding="utf-8"), encoding="utf-8")
    (tmp / "VERSION").write_text(package["version"] + "\n", encoding="utf-8")
    shutil.rmtree(target, ignore_errors=True)
    tmp.rename(target)
    return target


def is_current(source: Path = SOURCE, target: Path = TARGET) -> bool:
    """The vendored copy exists and matches the installed npm package's version."""
    if not (target / "VERSION").is_file() or not (source / "package.json").is_file():
        return (target / "blockly.min.js").is_file() and not (source / "package.json").is_file()
    version = json.loads((source / "package.json").read_text(encoding="utf-8"))["version"]
    return (target / "VERSION").read_text(encoding="utf-8").strip() == version


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="only say whether the vendored copy is current")
    args = parser.parse_args()
    if args.check:
        current = is_current()
        print("current" if current else "missing or stale: run python tools/vendor_blockly.py")
        return 0 if current else 1
    if not (SOURCE / "package.json").is_file():
        print(f"no Blockly in {SOURCE}: run `npm ci` in src/cas/web first", file=sys.stderr)
        return 1
    print(vendor())
    return 0


if __name__ == "__main__":
    sys.exit(main())
