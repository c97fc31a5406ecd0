"""Browser tests: headless Chromium from Debian's ``chromium`` package driven through Debian's
``chromium-driver`` with Selenium. Without them (or without selenium) every browser test is skipped with a message
naming the packages (the slow ones, on the documents of the full build, fail instead: CI has the browser); nothing
else of the test suite needs a browser."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

CHROMIUM = os.environ.get("CHROMIUM", "/usr/bin/chromium")
CHROMEDRIVER = os.environ.get("CHROMEDRIVER", "/usr/bin/chromedriver")
ROOT = Path(__file__).resolve().parents[2]
#: Where screenshots and axe-core results go, for whoever wants to look.
OUT = ROOT / "build" / "browser"
FLAGS = ("--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--no-first-run", "--disable-dev-shm-usage",
         "--hide-scrollbars", "--force-device-scale-factor=1")


def _missing() -> str | None:
    lacking = [p for p, pkg in ((CHROMIUM, "chromium"), (CHROMEDRIVER, "chromium-driver"))
               if not (os.path.isfile(p) and os.access(p, os.X_OK))]
    if lacking:
        return (f"browser tests skipped: {' and '.join(lacking)} not found; install Debian's packages "
                "`chromium` and `chromium-driver` (apt-get install -y chromium chromium-driver; .ci/run does this)")
    try:
        import selenium  # noqa: F401
    except ImportError:
        return "browser tests skipped: selenium is not installed (pip install -e '.[dev]')"
    return None


def pytest_collection_modifyitems(config, items):
    reason = _missing()
    here = Path(__file__).parent
    for item in items:
        if Path(str(item.fspath)).parent == here:
            # the pages built here (the tiny report, the fixture page) are built on one worker, once; the tests of
            # the documents of the full build (slow) go to whichever worker is free, each worker with its own
            # browser: on one worker, the verification manual's tests alone took 200 s while the other idled
            page = getattr(item, "callspec", None) and item.callspec.params.get("page_name")
            if page not in BUILT:
                item.add_marker(pytest.mark.xdist_group("browser"))
            if reason and not item.get_closest_marker("slow"):  # (a slow one fails: CI has the browser)
                item.add_marker(pytest.mark.skip(reason=reason))


def pytest_report_header(config):
    reason = _missing()
    return reason or f"browser: {CHROMIUM} with {CHROMEDRIVER}"


def new_driver(tmp_dir: Path, *, javascript: bool = True, size=(1280, 900)):
    """A fresh headless Chromium (own profile directory, no network services, browser console captured)."""
    reason = _missing()
    if reason:
        pytest.fail(reason.replace("skipped", "cannot run"), pytrace=False)
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    opts = webdriver.ChromeOptions()
    opts.binary_location = CHROMIUM
    for flag in FLAGS:
        opts.add_argument(flag)
    profile = tmp_dir / f"profile-{len(list(tmp_dir.glob('profile-*')))}"
    opts.add_argument(f"--user-data-dir={profile}")
    opts.add_argument(f"--window-size={size[0]},{size[1]}")
    opts.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    if not javascript:
        opts.add_experimental_option("prefs", {"profile.managed_default_content_settings.javascript": 2})
    driver = webdriver.Chrome(service=Service(executable_path=CHROMEDRIVER), options=opts)
    driver.set_script_timeout(600)
    driver.set_page_load_timeout(300)
    return driver


@pytest.fixture(scope="session")
def browser_tmp(tmp_path_factory):
    return tmp_path_factory.mktemp("browser")


@pytest.fixture(scope="session")
def driver(browser_tmp):
    d = new_driver(browser_tmp)
    yield d
    d.quit()


@pytest.fixture(scope="session")
def driver_without_javascript(browser_tmp):
    d = new_driver(browser_tmp, javascript=False)
    yield d
    d.quit()


#: The documents of the full build the slow browser tests load (relative to the build folder, tests/built.py).
BUILT = {"report": "report/index.html", "verification": "verification/index.html"}
#: Every page under test: built here (fast, in ``make test``), then the built documents (``slow``).
PAGES = ["fixture", "tiny", *BUILT]


class Pages(dict):
    """Page name -> its ``index.html``, made on first use: the reviewer fixture page and the tiny report (built here
    through the real pipeline, once per session), and the documents ``make report`` and ``make verification`` built
    (read from the build folder, never built here: a missing one fails the test that asks for it)."""

    def __init__(self, tmp: Path):
        super().__init__()
        self.tmp = tmp

    def __missing__(self, name: str) -> Path:
        from built import built
        from pages import build_fixture_page, build_tiny_report

        if name == "fixture":
            path = build_fixture_page(self.tmp / "fixture" / "index.html")
        elif name == "tiny":
            path = build_tiny_report(self.tmp / "tiny")
        else:
            path = built(BUILT[name])
        OUT.mkdir(parents=True, exist_ok=True)
        self[name] = path
        return path


@pytest.fixture(scope="session")
def pages(browser_tmp):
    return Pages(browser_tmp)


def pytest_configure(config):
    import sys

    for here in (str(Path(__file__).parent), str(ROOT / "tests")):
        if here not in sys.path:
            sys.path.insert(0, here)


def pytest_generate_tests(metafunc):
    if "page_name" in metafunc.fixturenames:
        names = PAGES
        marks = getattr(metafunc.function, "pytestmark", [])
        only = [m.args[0] for m in marks if m.name == "pages_only"]
        if only:
            names = [n for n in names if n in only[0]]
        metafunc.parametrize("page_name", [pytest.param(n, marks=pytest.mark.slow) if n in BUILT else n
                                           for n in names])
