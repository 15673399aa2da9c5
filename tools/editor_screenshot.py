"""Take docs/editor.png: the editor in headless Debian Chromium, after a real translation and a save.

Same machinery as the end-to-end test (tests/e2e/harness.py): the real app on uvicorn on localhost,
the real embedded model, a throwaway database. Run from the repository root:

    .venv/bin/python tools/editor_screenshot.py [--command "..."] [--out docs/editor.png]
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))  # the repository root, for tests.e2e.harness


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--command", default="Bring me a soda from the kitchen")
    parser.add_argument("--model", default="default")
    parser.add_argument("--out", type=Path, default=ROOT / "docs" / "editor.png")
    args = parser.parse_args()

    work = Path(tempfile.mkdtemp(prefix="cas-shot-"))
    os.environ["CAS_HOME"] = str(work)  # a throwaway cache and database, not the user's
    os.environ.setdefault("CAS_THREADS", "2")
    from cas.web.app import create_app
    from tests.e2e.harness import browser_page, chromium_missing_reason, serve

    missing = chromium_missing_reason()
    if missing:
        print(f"cannot take the screenshot: {missing}", file=sys.stderr)
        return 1
    app = create_app("home", model=args.model, db_path=work / "cas.db")
    with serve(app) as url, browser_page(work / "profile", width=1400, height=860) as page:
        page.goto(url + "/")
        page.wait_for_selector("body[data-ready=true]", timeout=30_000)
        page.fill("#command", args.command)
        page.click("#translate")
        page.wait_for_selector("#busy", state="hidden", timeout=300_000)
        page.wait_for_function("() => document.querySelectorAll('#checks li[data-status]').length > 0"
                               " && document.getElementById('checking').hidden", timeout=120_000)
        page.click("#save")
        page.wait_for_function("() => document.getElementById('saved-note').textContent.startsWith('saved')")
        page.wait_for_timeout(300)
        args.out.parent.mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(args.out))
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
