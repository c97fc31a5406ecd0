"""The report as a reviewer uses it, in headless Chromium: no console errors, internal links land, figures and
equations are drawn, the sidebar jumps and marks, filters show exactly their rows, permalinks copy, code folds,
the page reads without JavaScript, prints without its controls, and axe-core finds no serious or critical
violation. Screenshots and axe-core's results go to build/browser/."""

from __future__ import annotations

import contextlib
import json
import time
from pathlib import Path

import pytest
from conftest import OUT

pages_only = pytest.mark.pages_only
REVIEWER = ["fixture", "tiny", "report", "verification"]  # pages with the reviewer script and sidebar (all)


def load(driver, path, fragment: str = ""):
    driver.get("about:blank")
    driver.get_log("browser")  # drain
    driver.get(path.as_uri() + fragment)
    return driver


def results_of(path) -> dict:
    return json.loads((path.parent / "results.json").read_text())


def visible_check_ids(driver) -> list[str]:
    return driver.execute_script(
        "return Array.from(document.querySelectorAll('tr.check[id]'))"
        ".filter(r => r.getClientRects().length > 0).map(r => r.id.slice(6));")


def _landed(driver, target_id) -> bool:
    """The element is at the top of the window, or in view with the page scrolled as far as it goes."""
    return driver.execute_script("""
        const r = document.getElementById(arguments[0]).getBoundingClientRect();
        const end = window.scrollY + window.innerHeight >= document.documentElement.scrollHeight - 2;
        return Math.abs(r.top) < 5 || (end && r.top >= 0 && r.top < window.innerHeight);""", target_id)


@contextlib.contextmanager
def window(driver, width: int, height: int = 900):
    """The shared browser at another window size (as ``--window-size`` would start it), then back to 1280 x 900
    and screen media."""
    driver.set_window_size(width, height)
    try:
        yield driver
    finally:
        driver.execute_cdp_cmd("Emulation.setEmulatedMedia", {"media": ""})
        driver.set_window_size(1280, 900)


def wait_for(fn, timeout=5.0):
    end = time.time() + timeout
    while True:
        value = fn()
        if value or time.time() > end:
            return value
        time.sleep(0.05)


def test_no_console_errors(driver, pages, page_name):
    load(driver, pages[page_name])
    driver.execute_script("window.scrollTo(0, document.body.scrollHeight / 2);")
    time.sleep(0.3)
    errors = [e for e in driver.get_log("browser") if e["level"] in ("SEVERE", "ERROR")]
    assert errors == []


def test_internal_links_land_on_elements(driver, pages, page_name):
    load(driver, pages[page_name])
    bad = driver.execute_script("""
        const out = [];
        for (const a of document.querySelectorAll('a[href^="#"]')) {
          const h = decodeURIComponent(a.getAttribute('href').slice(1));
          if (h.startsWith('filter=')) continue;
          if (!h || !document.getElementById(h)) out.push(h);
        }
        const chapters = new Set(Array.from(document.querySelectorAll('section.chapter')).map(s => s.id.slice(8)));
        for (const a of document.querySelectorAll('a[href^="#filter="], a[data-filter]')) {
          const f = a.dataset.filter || decodeURIComponent(a.getAttribute('href').slice(8));
          for (const t of f.split(',')) {
            if (t.startsWith('chapter:') ? !chapters.has(t.slice(8)) : !['all', 'pass', 'query', 'erratum', 'fail'].includes(t))
              out.push('filter ' + f);
          }
        }
        return out;""")
    assert bad == []
    # following one lands there: the target's top is at the top of the window
    target = driver.execute_script(
        "const a = Array.from(document.querySelectorAll('a[href^=\"#check-\"], a[href^=\"#sec-\"]')).pop();"
        "a.click(); return a.getAttribute('href').slice(1);")
    assert _landed(driver, target), target


def test_figures_and_equations_drawn(driver, pages, page_name):
    load(driver, pages[page_name])
    sizes = driver.execute_script("""
        return Array.from(document.querySelectorAll('figure svg, figure img, .equation svg, .math svg, .equation math, .math math'))
          .filter(el => !el.closest('details:not([open])'))
          .map(el => { const r = el.getBoundingClientRect(); return [el.closest('figure, .equation, .math').className,
                       r.width, r.height]; });""")
    assert sizes, "no figure or equation found"
    assert [s for s in sizes if not (s[1] > 0 and s[2] > 0)] == []
    if page_name == "tiny":
        kinds = {s[0].split()[0] for s in sizes}
        assert {"numbered", "equation", "math"} <= kinds  # the figure, the display and the inline formulas


@pages_only(["tiny", "report"])  # the pages with display formulas (the fixture page and the verification manual's
@pytest.mark.parametrize("width", [1280, 800])  # review and set chapters have none)
def test_display_math_never_overlaps_its_number(driver, pages, page_name, width):
    """Every display formula, drawn in full (also the part scrolled out of its box), stays clear of its equation
    number, and the number stays inside the page: a formula too wide for the line wraps the number under it or
    scrolls in its own box."""
    with window(driver, width) as d:
        load(d, pages[page_name])
        boxes = d.execute_script("""
            const box = b => [b.left, b.top, b.right, b.bottom];
            const r = el => box(el.getBoundingClientRect());
            // a formula as drawn: a block <math> is as wide as its box, its content may be wider
            const drawn = el => { if (el.tagName.toLowerCase() !== 'math') return r(el);
                                  const g = document.createRange(); g.selectNodeContents(el);
                                  return box(g.getBoundingClientRect()); };
            return Array.from(document.querySelectorAll('.equation')).filter(e => e.getClientRects().length)
              .map(e => { const f = e.querySelector('.eq-body math, .eq-body svg, .eq-body img');
                          const body = e.querySelector('.eq-body');
                          return [e.id, drawn(f), r(body), r(e.querySelector('.eq-num')), r(e),
                                  [body.scrollWidth, body.clientWidth]]; });""")
    assert boxes, "no display equation on the page"

    def overlap(a, b, tol=2.0):  # boxes [left, top, right, bottom] share more than a descender's pixel or two
        return a[0] < b[2] - tol and b[0] < a[2] - tol and a[1] < b[3] - tol and b[1] < a[3] - tol

    bad = [(eid, "formula under its number" if overlap(f, n) else "number outside the page")
           for eid, f, body, n, eq, _ in boxes if overlap(f, n) or overlap(body, n) or n[2] > eq[2] + 1]
    assert bad == []
    if page_name == "tiny":  # the tiny report's long formula fits no line: its number wrapped under it
        wide = [b for b in boxes if b[0] == "eq-alpha-long"][0]
        assert wide[3][1] >= wide[1][3] - 2.0  # the number under the formula
        assert wide[5][0] > wide[5][1]  # the formula scrolls in its own box


@pages_only(REVIEWER)
def test_sidebar_jumps_and_marks(driver, pages, page_name):
    load(driver, pages[page_name])
    links = driver.execute_script("return Array.from(document.querySelectorAll('#sidebar a')).map(a => a.getAttribute('href'));")
    assert len(links) >= 3
    for href in (links[-1], links[2], links[1]):
        driver.execute_script("document.querySelector('#sidebar a[href=\"' + arguments[0] + '\"]').click();", href)
        active = wait_for(lambda: driver.execute_script(
            "const a = document.querySelector('#sidebar a.active'); return a && a.getAttribute('href');") == href)
        assert active, f"sidebar does not mark {href} after jumping there"
        assert driver.execute_script("return document.querySelector('#sidebar a.active').getAttribute('aria-current');") \
            == "location"
        assert _landed(driver, href[1:]), href


@pages_only(REVIEWER)
def test_sidebar_collapses(driver, pages, page_name):
    load(driver, pages[page_name])
    shown = lambda: driver.execute_script("return document.getElementById('sidebar').getClientRects().length > 0;")
    toggle = driver.find_element("css selector", "button.sidebar-toggle")
    assert shown() and toggle.get_attribute("aria-expanded") == "true"
    toggle.click()
    assert not shown() and toggle.get_attribute("aria-expanded") == "false"
    left = driver.execute_script("return document.querySelector('main, body > section').getBoundingClientRect().left;")
    assert left < 300  # the text takes the room back
    toggle.click()
    assert shown()


@pages_only(REVIEWER)
def test_filters_show_exactly_their_rows(driver, pages, page_name):
    path = pages[page_name]
    checks = results_of(path)["checks"]
    chapters = sorted({c["chapter"] for c in checks})
    cases = {"erratum": lambda c: c["verdict"] == "erratum", "fail": lambda c: c["verdict"] == "fail",
             "all": lambda c: True}
    for ch in chapters:
        cases[f"chapter:{ch}"] = lambda c, ch=ch: c["chapter"] == ch
        cases[f"chapter:{ch},erratum"] = lambda c, ch=ch: c["chapter"] == ch and c["verdict"] == "erratum"
    load(driver, path)
    for f, want in cases.items():
        driver.execute_script("location.hash = arguments[0];", "filter=" + f)
        expected = sorted(c["id"] for c in checks if want(c))
        wait_for(lambda: sorted(visible_check_ids(driver)) == expected)
        assert sorted(visible_check_ids(driver)) == expected, f
        status = driver.find_element("id", "filter-status").text
        if f != "all":
            assert f"Showing {len(expected)} of {len(checks)} checks" in status
            assert not driver.find_element("id", "validation-matrix").is_displayed()
    # a direct link to a filtered view, as a reviewer would send it
    load(driver, path, "#filter=fail")
    fails = sorted(c["id"] for c in checks if c["verdict"] == "fail")
    wait_for(lambda: sorted(visible_check_ids(driver)) == fails)  # (the page's script applies it after loading)
    assert sorted(visible_check_ids(driver)) == fails
    # the validation matrix links to the filtered checks
    load(driver, path)
    want = f"chapter:{chapters[0]},erratum"
    cell = driver.find_element("css selector", f'a[href="#filter={want}"], a[data-filter="{want}"]')
    cell.click()
    assert sorted(visible_check_ids(driver)) == sorted(
        c["id"] for c in checks if c["chapter"] == chapters[0] and c["verdict"] == "erratum")
    # a permalink to a check hidden by the filter shows the whole report again
    other = next(c["id"] for c in checks if c["chapter"] != chapters[0])
    driver.execute_script("location.hash = arguments[0];", "check-" + other)
    assert wait_for(lambda: len(visible_check_ids(driver)) == len(checks))


@pages_only(REVIEWER)
def test_permalink_and_copy(driver, pages, page_name):
    path = pages[page_name]
    load(driver, path)
    rows = driver.execute_script("""return Array.from(document.querySelectorAll('tr.check[id]')).map(r =>
        [r.id, (r.querySelector('a.permalink') || {}).hash, !!r.querySelector('button.copy-link')]);""")
    assert rows and all(h == "#" + i and b for i, h, b in rows)
    first = rows[0][0]
    driver.find_element("css selector", f'tr[id="{first}"] button.copy-link').click()
    status = wait_for(lambda: driver.execute_script("return document.querySelector('.sr-status').textContent;"))
    assert status.endswith("#" + first) and path.as_uri() in status
    driver.find_element("css selector", f'tr[id="{first}"] a.permalink').click()
    assert driver.execute_script("return location.hash;") == "#" + first


@pages_only(REVIEWER)
def test_code_folds_open(driver, pages, page_name):
    load(driver, pages[page_name])
    cells = driver.find_elements("css selector", "details.code-cell")
    # every cell folded: counted in one script (a round trip per cell is a second per hundred cells)
    assert cells and driver.execute_script("return document.querySelectorAll('details.code-cell[open]').length;") == 0
    pre = cells[0].find_element("css selector", "pre")
    assert not pre.is_displayed()
    cells[0].find_element("css selector", "summary").click()
    assert cells[0].get_attribute("open") is not None and pre.is_displayed()
    assert pre.text.strip()
    sources = driver.execute_script(
        "return Array.from(document.querySelectorAll('details.code-cell pre')).map(p => p.textContent).join('');")
    assert "CheckLog(" in sources  # the code that computes the checks is in the page


@pages_only(REVIEWER)
def test_reads_in_full_without_javascript(driver_without_javascript, pages, page_name):
    path = pages[page_name]
    d = load(driver_without_javascript, path, "#filter=erratum")
    # every check row is laid out and visible (one script for all rows: WebDriver's is_displayed, one round trip
    # per row, took 12 s on the verification manual's rows)
    ids = d.execute_script(
        "return Array.from(document.querySelectorAll('tr.check[id]')).filter(r => r.getClientRects().length > 0 "
        "&& getComputedStyle(r).visibility === 'visible').map(r => r.id);")
    assert len(ids) == len(results_of(path)["checks"])
    assert d.find_element("id", "sidebar").is_displayed()
    assert not d.find_elements("css selector", ".filter-bar, button.copy-link")
    assert d.find_elements("css selector", "details.code-cell summary")[0].is_displayed()


@pages_only(REVIEWER)
def test_narrow_screen_and_print(driver, pages, page_name):
    with window(driver, 480) as d:
        load(d, pages[page_name])
        nav = d.find_element("id", "sidebar")
        toggle = d.find_element("css selector", "button.sidebar-toggle")
        assert not nav.is_displayed() and toggle.is_displayed()  # out of the way until asked for
        width = d.execute_script("return document.querySelector('section.chapter').getBoundingClientRect().width;")
        assert width > 380
        toggle.click()
        assert nav.is_displayed()
        d.find_elements("css selector", "#sidebar a")[-1].click()
        assert not nav.is_displayed()  # a jump closes the overlay
        d.execute_cdp_cmd("Emulation.setEmulatedMedia", {"media": "print"})
        hidden = d.execute_script("""return ['#sidebar', 'button.sidebar-toggle', '.filter-bar', 'details.code-cell',
            'button.copy-link'].map(s => Array.from(document.querySelectorAll(s))
            .every(e => e.getClientRects().length === 0));""")
        assert all(hidden)


def test_screenshots(driver, pages, page_name):
    """The first screen and a chapter, at 1280 and 800 px (build/browser/, for whoever looks), and what they show:
    no horizontal scroll at either width, a page taller than two screens that reflows at 800 px without growing
    by half, and screenshots that are not blank."""
    from matplotlib.image import imread

    path = pages[page_name]
    heights = {}
    for width in (1280, 800):
        with window(driver, width):
            load(driver, path)
            sw, cw, sh, ch = driver.execute_script(
                "const e = document.scrollingElement; return [e.scrollWidth, e.clientWidth, e.scrollHeight, "
                "e.clientHeight];")
            assert sw <= cw, f"{width} px wide: the page scrolls sideways ({sw} px of content in {cw} px)"
            assert sh > 2 * ch, f"{width} px wide: the page is {sh} px tall, the window {ch} px"
            heights[width] = sh
            first = OUT / f"{page_name}-{width}-first-screen.png"
            driver.save_screenshot(str(first))
            driver.execute_script("document.querySelectorAll('section.chapter')[arguments[0]].scrollIntoView();",
                                  1 if page_name != "tiny" else 0)
            time.sleep(0.3)
            chapter = OUT / f"{page_name}-{width}-chapter.png"
            driver.save_screenshot(str(chapter))
            for p in (first, chapter):
                img = imread(p)
                assert img.shape[1] == width, (p, img.shape)
                colours = len({tuple(px) for px in img[::7, ::7, :3].reshape(-1, 3).tolist()})
                assert colours > 8, f"{p}: blank ({colours} colours)"
    assert heights[1280] <= heights[800] <= 1.5 * heights[1280], heights


AXE = Path(__file__).resolve().parents[1] / "data" / "axe-core" / "axe.min.js"  # npm axe-core, see tests/data


def _axe_source() -> str:
    return AXE.read_text()


def contrast_sample(chapters: list[dict]) -> list[str]:
    """The chapters of a page that axe-core's color-contrast rule may skip: of the chapters made from one source
    (every ``review_*`` chapter is chapters/model_review.py, every ``set_*`` chapter chapters/set_review.py), it
    reads the first and, for each verdict the group's checks have, the first with that verdict; each other chapter
    is its own source and is read. Contrast is a property of the stylesheet and of the classes a source emits, the
    same in every chapter of a source; on the verification manual the rule was 80 of axe-core's 93 s."""
    groups: dict[str, list[dict]] = {}
    for c in chapters:
        kind = c["id"].split("_", 1)[0] if c["id"].startswith(("review_", "set_")) else c["id"]
        groups.setdefault(kind, []).append(c)
    keep = set()
    for members in groups.values():
        keep.add(members[0]["id"])
        for verdict in ("pass", "query", "erratum", "fail"):
            keep.update([c["id"] for c in members if c["counts"].get(verdict)][:1])
    return [c["id"] for c in chapters if c["id"] not in keep]


def test_contrast_sample_keeps_one_chapter_per_source_and_verdict():
    chapters = [{"id": "trim", "counts": {"pass": 1}}, {"id": "hover", "counts": {"pass": 1}},
                {"id": "review_a", "counts": {"pass": 2}}, {"id": "review_b", "counts": {"pass": 1, "query": 1}},
                {"id": "review_c", "counts": {"pass": 1, "query": 1}}, {"id": "set_x", "counts": {"fail": 1}},
                {"id": "set_y", "counts": {"fail": 1}}]
    assert contrast_sample(chapters) == ["review_c", "set_y"]


def test_axe_core_no_serious_or_critical(driver, pages, page_name):
    """axe-core's rules on the whole page; color-contrast, the costly one, on all but the chapters that repeat a
    source's styling (:func:`contrast_sample`)."""
    load(driver, pages[page_name])
    driver.execute_script(_axe_source())
    skip = ["#chapter-" + c for c in contrast_sample(results_of(pages[page_name])["chapters"])]
    raw = driver.execute_async_script("""
        const skip = arguments[0], done = arguments[arguments.length - 1];
        const report = r => r.violations.map(v => ({id: v.id, impact: v.impact, help: v.help, nodes: v.nodes.length,
                                                    targets: v.nodes.slice(0, 5).map(n => n.target.join(' '))}));
        axe.run(document, {resultTypes: ['violations'], rules: {'color-contrast': {enabled: false}}})
          .then(r => axe.run({include: [document], exclude: skip.map(s => [s])},
                             {resultTypes: ['violations'], runOnly: ['color-contrast']})
            .then(c => done(JSON.stringify({version: axe.version, contrast_skipped: skip,
                                            violations: report(r).concat(report(c))}))))
          .catch(e => done(JSON.stringify({error: String(e)})));""", skip)
    result = json.loads(raw)
    assert "error" not in result, result
    by_impact = {}
    for v in result["violations"]:
        by_impact[v["impact"]] = by_impact.get(v["impact"], 0) + v["nodes"]
    result["nodes_by_impact"] = by_impact
    (OUT / f"axe-{page_name}.json").write_text(json.dumps(result, indent=1) + "\n")
    print(f"axe-core {result['version']} on {page_name}: {by_impact or 'no violations'}")
    serious = [v for v in result["violations"] if v["impact"] in ("serious", "critical")]
    assert serious == [], json.dumps(serious, indent=1)
