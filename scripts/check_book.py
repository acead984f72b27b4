"""Open every page of the rendered book in headless Chromium and check it as a reader meets it.

Checks, on every HTML page of ``book/_build/html``: no broken internal link (the
target file exists and so does its anchor), no missing image, every equation
typeset by the local MathJax (no raw TeX left), no JavaScript error in the
console, and no request leaving 127.0.0.1 (the book must read offline).  The
search page must return a hit for a word of the book.  Screenshots of the
landing page and of every chapter go to ``book/_build/screenshots/``.

Usage: ``make check-book`` (after ``make book``).  Prints a JSON summary; exits
non-zero when a check fails.
"""

from __future__ import annotations

import functools
import http.server
import json
import sys
import tempfile
import threading
from pathlib import Path
from urllib.parse import unquote, urldefrag, urlparse

from playwright.sync_api import sync_playwright

ROOT = Path(__file__).resolve().parents[1]
HTML = ROOT / "book" / "_build" / "html"
SHOTS = ROOT / "book" / "_build" / "screenshots"
CHROMIUM = "/usr/bin/chromium"
SEARCH_WORD = "tendon"

#: Console messages that are not failures: the theme logs the first one on a
#: first visit with no stored preference (a known sphinx-book-theme message);
#: the book has no favicon.
ALLOWED_CONSOLE = ("Got invalid theme mode", "favicon")

#: True when the page's main text still shows TeX delimiters \\( \\[ or $$.
RAW_TEX_TEST = (
    "() => { const main = document.querySelector('main'); return /\\\\\\(|\\\\\\[|\\$\\$/.test(main ? main.innerText : ''); }"
)

ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]


def serve(directory: Path) -> tuple[http.server.ThreadingHTTPServer, str]:
    handler = functools.partial(QuietHandler, directory=str(directory))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    return server, f"http://127.0.0.1:{server.server_address[1]}"


class QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):  # the summary says what matters
        pass


def pages() -> list[Path]:
    return sorted(p for p in HTML.glob("*.html") if p.name not in ("genindex.html",))


def main() -> int:
    if not HTML.exists():
        print(f"no built book at {HTML}: run `make book` first", file=sys.stderr)
        return 2
    server, base = serve(HTML)
    problems: list[str] = []
    ids: dict[str, set[str]] = {}
    links: list[tuple[str, str, str]] = []
    summary = {"pages": 0, "links": 0, "images": 0, "equations": 0, "screenshots": 0, "search_hits": 0}
    SHOTS.mkdir(parents=True, exist_ok=True)
    with sync_playwright() as playwright, tempfile.TemporaryDirectory() as profile:
        browser = playwright.chromium.launch_persistent_context(
            profile, executable_path=CHROMIUM, args=ARGS, headless=True, viewport={"width": 1280, "height": 900}
        )
        page = browser.new_page()
        console: list[str] = []
        page.on("console", lambda m: console.append(m.text) if m.type == "error" else None)
        page.on("pageerror", lambda e: console.append(f"page error: {e}"))
        outside: list[str] = []

        def route(request_route, request):
            if urlparse(request.url).hostname not in ("127.0.0.1", None):
                outside.append(request.url)
                return request_route.abort()
            return request_route.continue_()

        page.route("**/*", lambda r: route(r, r.request))
        for path in pages():
            console.clear()
            page.goto(f"{base}/{path.name}", wait_until="load")
            page.wait_for_function("() => !window.MathJax || (MathJax.startup && MathJax.startup.promise)", timeout=30000)
            page.evaluate("() => window.MathJax && MathJax.startup ? MathJax.startup.promise : null")
            summary["pages"] += 1
            ids[path.name] = set(page.evaluate("() => Array.from(document.querySelectorAll('[id]')).map(e => e.id)"))
            for href in page.evaluate("() => Array.from(document.querySelectorAll('a[href]')).map(a => a.href)"):
                links.append((path.name, href, base))
            broken = page.evaluate(
                "() => Array.from(document.images).filter(i => !i.complete || i.naturalWidth === 0).map(i => i.src)"
            )
            summary["images"] += page.evaluate("() => document.images.length")
            problems += [f"{path.name}: missing image {src}" for src in broken]
            maths = page.evaluate(
                "() => { const m = Array.from(document.querySelectorAll('.math'));"
                " return [m.length, m.filter(e => !e.querySelector('mjx-container')).map(e => e.textContent.slice(0, 60))]; }"
            )
            summary["equations"] += maths[0]
            problems += [f"{path.name}: equation not typeset: {text!r}" for text in maths[1]]
            raw = page.evaluate(RAW_TEX_TEST)
            if raw:
                problems.append(f"{path.name}: raw TeX delimiters left on the page")
            errors = [c for c in console if not any(allowed in c for allowed in ALLOWED_CONSOLE)]
            problems += [f"{path.name}: console error: {c}" for c in errors]
            if path.name not in ("search.html",) and (path.name == "intro.html" or _is_chapter(path)):
                page.screenshot(path=str(SHOTS / f"{path.stem}.png"), full_page=False)
                summary["screenshots"] += 1
        # Links: every internal target exists, and so does its anchor.
        for source, href, base_url in links:
            if not href.startswith(base_url):
                continue
            summary["links"] += 1
            url, fragment = urldefrag(href)
            target = unquote(urlparse(url).path).lstrip("/") or "index.html"
            if not (HTML / target).exists():
                problems.append(f"{source}: broken link to {target}")
            elif fragment and target in ids and fragment not in ids[target]:
                problems.append(f"{source}: link to missing anchor {target}#{fragment}")
        # Search.
        page.goto(f"{base}/search.html?q={SEARCH_WORD}", wait_until="load")
        try:
            page.wait_for_selector("#search-results ul.search li", timeout=30000)
            summary["search_hits"] = page.evaluate("() => document.querySelectorAll('#search-results ul.search li').length")
        except Exception as exc:  # the check reports, it does not crash
            problems.append(f"search for {SEARCH_WORD!r} returned no hit ({exc.__class__.__name__})")
        page.screenshot(path=str(SHOTS / "search.png"))
        summary["screenshots"] += 1
        problems += [f"request left the machine: {url}" for url in sorted(set(outside))]
        browser.close()
    server.shutdown()
    summary["problems"] = problems
    print(json.dumps(summary, indent=2))
    return 1 if problems else 0


def _is_chapter(path: Path) -> bool:
    return (ROOT / "book" / f"{path.stem}.ipynb").exists() or (ROOT / "book" / f"{path.stem}.md").exists()


if __name__ == "__main__":
    sys.exit(main())
