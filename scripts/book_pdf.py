"""The whole book as one PDF, offline: jupyter-book's one-page HTML build
(``--builder singlehtml``, from the execution cache that ``make book`` filled),
printed by the headless Chromium of ``make browser`` once the local MathJax has
typeset every equation.

Usage: ``python scripts/book_pdf.py [BUILD]`` (default ``book/_build``); writes
``BUILD/book.pdf``.  ``make pdf`` builds the page and runs this; it is not part of CI.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

from playwright.sync_api import sync_playwright

sys.path.insert(0, str(Path(__file__).resolve().parent))
from check_book import ARGS, BUILD, CHROMIUM, serve  # noqa: E402  (the same browser and server as the book's check)

#: How long MathJax may take to typeset the one page holding every chapter (ms).
TYPESET_TIMEOUT_MS = 300_000


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("build", nargs="?", type=Path, default=BUILD, help="folder holding singlehtml/ (default: book/_build)")
    build = parser.parse_args(argv).build
    page_dir = build / "singlehtml"
    if not (page_dir / "index.html").exists():
        print(f"no one-page build at {page_dir}: run `make pdf`", file=sys.stderr)
        return 2
    server, base = serve(page_dir)
    out = build / "book.pdf"
    try:
        with sync_playwright() as playwright, tempfile.TemporaryDirectory() as profile:
            browser = playwright.chromium.launch_persistent_context(profile, executable_path=CHROMIUM, args=ARGS, headless=True)
            page = browser.new_page()
            page.goto(f"{base}/index.html", wait_until="load", timeout=TYPESET_TIMEOUT_MS)
            page.wait_for_function(
                "() => !window.MathJax || (MathJax.startup && MathJax.startup.promise)", timeout=TYPESET_TIMEOUT_MS
            )
            page.evaluate("() => window.MathJax && MathJax.startup ? MathJax.startup.promise : null")
            page.emulate_media(media="print")
            page.pdf(path=str(out), format="A4", print_background=True, margin={"top": "15mm", "bottom": "15mm",
                     "left": "12mm", "right": "12mm"})  # fmt: skip
            browser.close()
    finally:
        server.shutdown()
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
