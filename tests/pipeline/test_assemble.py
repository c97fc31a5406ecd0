"""The assembly's front-matter cache (analysis.pipeline.assemble): two documents built together both keep theirs,
and an entry removed by another build while it is read is rendered again, never a failed build."""

import json

import pytest

from analysis.pipeline import assemble


@pytest.fixture
def rendered(tmp_path, monkeypatch):
    """A cache in tmp_path and a stand-in for WeasyPrint that writes a PDF named after the HTML and counts calls."""
    monkeypatch.setenv("ROTORSTAB_MATH_CACHE", str(tmp_path / "cache" / "math"))
    calls = []

    def write_pdf(page_html, out):
        calls.append(page_html)
        out.write_bytes(b"%PDF " + page_html.encode())
        return {"pages": len(page_html), "anchors": {}, "size": [595.0, 842.0]}

    monkeypatch.setattr(assemble, "write_pdf", write_pdf)
    return calls


def test_two_documents_assembled_in_turn_both_hit(tmp_path, rendered):
    """The report's and the manual's front matters, assembled alternately (make -j2 report verification): each
    is rendered once, then read from the cache with its own layout and bytes."""
    out = tmp_path / "front.pdf"
    for html in ("<p>report</p>", "<p>manual</p>"):
        assert assemble._front_pdf(html, out)[1] is False
    for html in ("<p>report</p>", "<p>manual</p>", "<p>report</p>"):
        layout, cached = assemble._front_pdf(html, out)
        assert cached and layout["pages"] == len(html) and out.read_bytes() == b"%PDF " + html.encode()
    assert rendered == ["<p>report</p>", "<p>manual</p>"]


def test_only_the_newest_entries_are_kept(tmp_path, rendered):
    out = tmp_path / "front.pdf"
    n = assemble.FRONT_CACHE_KEEP + 2
    for i in range(n):
        assemble._front_pdf(f"<p>{i}</p>", out)
    cache = tmp_path / "cache" / "front"
    assert len(list(cache.glob("*.json"))) == len(list(cache.glob("*.pdf"))) == assemble.FRONT_CACHE_KEEP
    assert not list(cache.glob(".*"))  # no temporary file left
    assert assemble._front_pdf(f"<p>{n - 1}</p>", out)[1] is True  # the newest is there
    assert assemble._front_pdf("<p>0</p>", out)[1] is False  # the oldest went


def test_an_entry_removed_while_read_is_rendered_again(tmp_path, rendered):
    """Another build pruned the PDF after this one found the layout file: a miss, rendered, not an error."""
    out = tmp_path / "front.pdf"
    assemble._front_pdf("<p>x</p>", out)
    cache = tmp_path / "cache" / "front"
    (pdf,) = cache.glob("*.pdf")
    pdf.unlink()
    layout, cached = assemble._front_pdf("<p>x</p>", out)
    assert not cached and out.read_bytes() == b"%PDF <p>x</p>" and len(rendered) == 2
    (entry,) = cache.glob("*.json")
    entry.write_text("{not json")  # a torn or foreign file is a miss as well
    assert assemble._front_pdf("<p>x</p>", out)[1] is False
    assert json.loads(entry.read_text())["pages"] == len("<p>x</p>")


def test_a_cache_that_cannot_be_written_is_no_cache(tmp_path, rendered):
    blocker = tmp_path / "cache"
    blocker.write_text("a file where the cache folder would be")
    out = tmp_path / "front.pdf"
    assert assemble._front_pdf("<p>y</p>", out) == ({"pages": 8, "anchors": {}, "size": [595.0, 842.0]}, False)
    assert out.read_bytes() == b"%PDF <p>y</p>"


def test_named_destinations_in_one_pass_are_pypdfs_own_insertion():
    """The name tree built in one pass (assemble._add_named_destinations) is the array pypdf's
    add_named_destination_object builds name by name: new names before the first old name that sorts after them,
    duplicates after their equals, the destination objects numbered in the same order; on random arrays of old
    names in any order (the parts bring their own)."""
    import random

    from pypdf import PdfWriter
    from pypdf.generic import FloatObject, IndirectObject, NameObject, NumberObject, TextStringObject

    from analysis.pipeline import assemble as asm

    rng = random.Random(1)
    for _ in range(500):
        pool = [f"n{rng.randint(0, 30):02d}" for _ in range(20)]
        old = [rng.choice(pool) for _ in range(rng.randint(0, 10))]
        new = sorted({rng.choice(pool) for _ in range(rng.randint(0, 10))})
        trees = []
        for one_pass in (False, True):
            w = PdfWriter()
            w.add_blank_page(100, 100)
            root = w.get_named_dest_root()
            for k, name in enumerate(old):
                root.extend([TextStringObject(name), NumberObject(k)])
            dests = {n: [w.pages[0].indirect_reference, NameObject("/XYZ"), FloatObject(0), FloatObject(10),
                         NumberObject(0)] for n in new}
            if one_pass:
                asm._add_named_destinations(w, dests)
            else:
                for name in sorted(dests):
                    w.add_named_destination_object(asm._named_dest(w, name, dests[name]))
            trees.append([x.idnum if isinstance(x, IndirectObject) else str(x) for x in w.get_named_dest_root()])
        assert trees[0] == trees[1], (old, new)
