"""The built docs site in a real browser (headless Chromium driven by Selenium), every page at a
desktop (1280 px) and a phone (390 px) width: nothing wider than the window outside a box that
scrolls (what an ``overflow: hidden`` ancestor clips is cut off, and counts), no broken image,
no error in the console; and at the desktop width, no figure shown so much smaller than it was
drawn that its lettering falls under about 9 px.

Needs Debian's ``chromium`` and ``chromium-driver`` (``.ci/run`` installs them); elsewhere the
test is skipped with the reason.
"""

from __future__ import annotations

import functools
import http.server
import shutil
import subprocess
import sys
import threading
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from hds.figures import TEXT_COLUMN_PX, lettering_px

ROOT = Path(__file__).resolve().parent.parent
WIDTHS = (1280, 390)
OVERFLOW_JS = """
const width = document.documentElement.clientWidth;
const scrolls = (element) => {
  for (let node = element.parentElement; node; node = node.parentElement) {
    const style = getComputedStyle(node);
    if (['auto', 'scroll'].includes(style.overflowX)
        && node.getBoundingClientRect().right <= width + 1)
      return true;  // a box that scrolls, inside the window: what sticks out of it scrolls
  }
  return false;
};
const wide = [];
for (const element of document.querySelectorAll('.md-content *')) {
  const box = element.getBoundingClientRect();
  if (box.width > 0 && box.right > width + 1 && !scrolls(element))
    wide.push(element.tagName + ' ' + (element.textContent || element.src || '').slice(0, 60));
}
const broken = [...document.images].filter((img) => img.complete && img.naturalWidth === 0)
  .map((img) => img.getAttribute('src'));
return {wide: wide.slice(0, 5), broken: broken};
"""

TEXT_WIDTH = 1280
"""The window width of the lettering check. At 390 px the column is narrower than nearly every
figure, so the check would only say that phones scale figures down."""
LETTERING_MIN_PX = 9.0
"""The smallest lettering a figure may show: its smallest font's height at natural size (what
the PNG records, :func:`hds.figures.lettering_px`) times the figure's shown / natural width."""
UNRECORDED_LETTERING_PX = 10.0
"""A figure that records no lettering size (trial animations) is taken to be lettered at about
this many pixels of its natural size."""
PAGE_TRIES = 3
"""Loads of a page before a figure that has not loaded counts as missing: on a loaded machine a
figure can still be on its way when the page reports it."""
IMAGES_JS = """
const done = arguments[arguments.length - 1];
const images = [...document.querySelectorAll('.md-content img')];
// measured once every image has loaded or failed (a broken image is the other test's); decode()
// alone can reject on a loaded image under load, which left a page's figures unmeasured
const settled = (img) => img.complete ? Promise.resolve() : new Promise((resolve) => {
  img.addEventListener('load', resolve, {once: true});
  img.addEventListener('error', resolve, {once: true});
});
Promise.all(images.map(settled)).then(() => done(
  images.map((img) => ({src: new URL(img.src).pathname, shown: img.getBoundingClientRect().width,
                        natural: img.naturalWidth}))));
"""
"""Every figure of the page with its shown and natural width, once all have loaded."""


def _driver_or_skip() -> Any:
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    driver_path = shutil.which("chromedriver")
    if chromium is None or driver_path is None:
        pytest.skip("needs Debian's chromium and chromium-driver (apt-get install chromium-driver)")
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    options.binary_location = chromium
    for flag in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage"):
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"browser": "SEVERE"})
    return webdriver.Chrome(service=Service(driver_path), options=options)


@pytest.fixture(scope="module")
def site(tmp_path_factory: pytest.TempPathFactory) -> Iterator[str]:
    """The docs built into a fresh folder and served over HTTP on a free local port."""
    folder = tmp_path_factory.mktemp("site")
    subprocess.run(
        [
            sys.executable,
            "-m",
            "mkdocs",
            "build",
            "--strict",
            "--quiet",
            "-f",
            str(ROOT / "docs" / "mkdocs.yml"),
            "-d",
            str(folder),
        ],
        check=True,
        cwd=ROOT,
        env={**__import__("os").environ, "NO_MKDOCS_2_WARNING": "1"},
    )
    handler = functools.partial(http.server.SimpleHTTPRequestHandler, directory=str(folder))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{server.server_address[1]}"
    finally:
        server.shutdown()


def _pages() -> list[str]:
    pages = ROOT / "docs" / "pages"
    found = []
    for page in sorted(pages.rglob("*.md")):
        relative = page.relative_to(pages).with_suffix("")
        found.append(
            ""
            if relative.name == "index" and relative.parent == Path(".")
            else (
                f"{relative.parent.as_posix()}/"
                if relative.name == "index"
                else f"{relative.as_posix()}/"
            )
        )
    return found


def test_every_page_fits_the_window_and_loads_cleanly(site: str) -> None:
    driver = _driver_or_skip()
    problems = []
    try:
        for width in WIDTHS:
            driver.set_window_size(width, 900)
            for page in _pages():
                driver.get(f"{site}/{page}")
                found = driver.execute_script(OVERFLOW_JS)
                errors = [entry["message"] for entry in driver.get_log("browser")]
                for kind, items in (
                    ("too wide", found["wide"]),
                    ("broken image", found["broken"]),
                    ("console error", errors),
                ):
                    problems += [f"{width} px /{page}: {kind}: {item}" for item in items]
    finally:
        driver.quit()
    assert not problems, "\n".join(problems[:40])


def test_figures_are_shown_large_enough_to_read(site: str) -> None:
    driver = _driver_or_skip()
    small: dict[str, str] = {}
    measured: set[str] = set()
    seen: set[str] = set()
    try:
        driver.set_window_size(TEXT_WIDTH, 900)
        driver.set_script_timeout(30)
        driver.get(f"{site}/")
        column = driver.execute_script(
            "return document.querySelector('.md-content .md-typeset').getBoundingClientRect().width"
        )
        assert round(column) == TEXT_COLUMN_PX  # what the figures are drawn to fill
        for page in _pages():
            for _ in range(PAGE_TRIES):
                driver.get(f"{site}/{page}")
                images = driver.execute_async_script(IMAGES_JS)
                if all(image["natural"] > 0 for image in images):
                    break
            for image in images:
                seen.add(image["src"])
                if image["natural"] == 0:
                    continue
                measured.add(image["src"])
                recorded = lettering_px((ROOT / "docs" / "pages" / image["src"][1:]).read_bytes())
                lettering = UNRECORDED_LETTERING_PX if recorded is None else recorded
                shown_px = lettering * image["shown"] / image["natural"]
                if shown_px < LETTERING_MIN_PX:
                    shown, natural = round(image["shown"]), image["natural"]
                    small.setdefault(
                        image["src"],
                        f"/{page}: shown {shown} px of {natural} px, lettering {shown_px:.1f} px",
                    )
    finally:
        driver.quit()
    listed = "\n".join(f"{src} ({where})" for src, where in sorted(small.items()))
    assert not small, f"lettering shown under 9 px: draw it larger, or narrower:\n{listed}"
    unmeasured = sorted(seen - measured)
    assert measured and not unmeasured, f"not loaded in {PAGE_TRIES} tries: {unmeasured}"
