"""Document control as data (analysis.io.document): the [document] table validated, its date from the data or
SOURCE_DATE_EPOCH, and the control block on the title page, in results.json and in the PDF's metadata."""

import json
from pathlib import Path

import pytest

from analysis.io import DataError
from analysis.io.document import TEXT_LIMIT, document_control, document_date, load_document_control

# the filed document (fixture `filed`) is built once, by one worker: a module fixture is built again on every
# worker that runs one of its tests
pytestmark = pytest.mark.xdist_group("filed_document")

CONTROL = {
    "number": "RS-2026-017", "revision": "B", "date": "2026-12-23", "organisation": "Example <Rotor> & Co",
    "prepared": {"name": "A. Engineer", "role": "flight dynamics"},
    "checked": [{"name": "B. Checker", "role": "stability"}, {"name": "C. Second"}],
    "approved": {"name": "D. Approver", "role": "chief engineer"},
    "revisions": [{"revision": "A", "date": "2026-11-02", "description": "first issue"}],
}


def test_a_full_table_reads_in_signature_order():
    c = document_control(CONTROL, "report.toml")
    assert (c["number"], c["revision"], c["date"], c["date_source"]) == ("RS-2026-017", "B", "2026-12-23", "data")
    assert [(p["for"], p["name"]) for p in c["signatories"]] == [
        ("prepared", "A. Engineer"), ("checked", "B. Checker"), ("checked", "C. Second"), ("approved", "D. Approver")]
    assert c["revisions"] == [{"revision": "A", "date": "2026-11-02", "description": "first issue"}]
    assert c["organisation"] == "Example <Rotor> & Co"  # kept as given: the template escapes it


def test_the_date_comes_from_the_data_else_source_date_epoch_never_the_clock(monkeypatch):
    monkeypatch.delenv("SOURCE_DATE_EPOCH", raising=False)
    assert document_date("") == ("", "")
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "1766448000")  # 2025-12-23 00:00 UTC
    assert document_date("") == ("2025-12-23", "SOURCE_DATE_EPOCH")
    assert document_date("2026-01-02") == ("2026-01-02", "data")
    assert document_control({"number": "X"}, "f.toml")["date"] == "2025-12-23"


@pytest.mark.parametrize("table, field", [
    ({"numbr": "x"}, "document.numbr"),
    ({"number": 7}, "document.number"),
    ({"number": "x" * (TEXT_LIMIT + 1)}, "document.number"),
    ({"date": "23/12/2026"}, "document.date"),
    ({"date": "2026-02-30"}, "document.date"),
    ({"organisation": "evil\u202eco"}, "document.organisation"),
    ({"prepared": {"role": "nobody"}}, "document.prepared.name"),
    ({"checked": [{"name": "a", "signature": "x"}]}, "document.checked[1]"),
    ({"revisions": [{"date": "2026-01-01"}]}, "document.revisions[1].revision"),
    ({"revisions": "A"}, "document.revisions"),
])
def test_a_malformed_table_is_refused_naming_the_file_and_the_field(table, field):
    with pytest.raises(DataError, match=rf"f\.toml: field '{field.replace('[', '.').replace(']', '.')}"):
        document_control(table, "f.toml")


def test_a_document_control_file_holds_one_document_table(tmp_path):
    assert load_document_control(None) is None and load_document_control("") is None
    f = tmp_path / "report.toml"
    f.write_text('[document]\nnumber = "N-1"\nrevision = "0"\ndate = 2026-12-23\n')
    assert load_document_control(f)["date"] == "2026-12-23"  # a TOML date
    f.write_text('[documnet]\nnumber = "N-1"\n')
    with pytest.raises(DataError, match="field 'documnet'"):
        load_document_control(f)
    with pytest.raises(DataError, match="no such document-control file"):
        load_document_control(tmp_path / "none.toml")


TINY = '''# %% [markdown]
# # Tiny chapter
# %%
from analysis.base.checks import CheckLog
from analysis.present import display
fig, ax = display.new_figure()
ax.plot([0.0, 1.0], [0.0, 1.0])
ax.set_xlabel("x [-]"); ax.set_ylabel("y [-]")
display.figure(fig, "fig-line", "A straight line through the origin [-].")
# %%
log = CheckLog("tiny")
log.compare("one", "one [-]", 1.0, 1.0, source="by definition", atol=1e-12)
log.save()
'''


@pytest.fixture(scope="module")
def filed(tmp_path_factory):
    """One tiny chapter executed once and assembled with the document control above."""
    from analysis.pipeline.assemble import assemble
    from analysis.pipeline.execute import execute_chapter

    tmp = tmp_path_factory.mktemp("filed")
    (tmp / "inputs").mkdir()
    (tmp / "inputs" / "supplier.toml").write_text('title = "a supplier file"\n')
    src = tmp / "01_tiny.py"
    src.write_text(TINY.replace("log.save()", f"from analysis.io import load_toml\n"
                                              f"load_toml({str(tmp / 'inputs' / 'supplier.toml')!r})\nlog.save()"))
    nb = tmp / "build" / "01_tiny.ipynb"
    import os

    saved = {k: os.environ.pop(k, None) for k in ("ROTORSTAB_CHAPTER_ID", "ROTORSTAB_MODEL")}  # another test's
    try:
        execute_chapter(src, nb)
    finally:
        os.environ.update({k: v for k, v in saved.items() if v is not None})
    results = assemble([nb], tmp / "report", control=document_control(CONTROL, "report.toml"))
    return tmp / "report", results


def test_the_control_block_is_on_the_title_page_escaped(filed):
    out, results = filed
    page = (out / "index.html").read_text()
    head = page[:page.index("</header>")]
    assert "Document control" in head and "RS-2026-017" in head and "Example &lt;Rotor&gt; &amp; Co" in head
    assert "<Rotor>" not in head
    assert head.index("A. Engineer") < head.index("B. Checker") < head.index("D. Approver")
    assert "first issue" in head  # the earlier revisions
    saved = json.loads((out / "results.json").read_text())["document"]["control"]
    assert saved["number"] == "RS-2026-017" and saved == results["document"]["control"]


def test_the_pdf_metadata_carries_the_document_control(filed):
    from pypdf import PdfReader

    out, _ = filed
    r = PdfReader(out / "report.pdf")
    info = r.metadata
    assert info["/DocumentNumber"] == "RS-2026-017" and info["/Revision"] == "B"
    assert info["/Subject"] == "RS-2026-017 rev. B" and info["/Author"].startswith("A. Engineer")
    xmp = r.trailer["/Root"]["/Metadata"].get_object().get_data().decode()
    assert "<rsdc:number>RS-2026-017</rsdc:number>" in xmp and "Example &lt;Rotor&gt; &amp; Co" in xmp
    assert r.trailer["/Root"]["/Lang"] == "en"


def test_the_manifest_lists_every_input_with_its_digest(filed):
    """The tiny chapter's source, the package's code and the lock file, each with its SHA-256, in results.json and
    in the appendix table; location-free names."""
    import hashlib
    from pathlib import Path

    out, results = filed
    rows = {(r["role"], r["name"]): r for r in results["manifest"]}
    src = out.parent / "01_tiny.py"
    assert rows[("chapter source", "01_tiny.py")]["sha256"] == hashlib.sha256(src.read_bytes()).hexdigest()
    assert rows[("chapter source", "01_tiny.py")]["chapters"] == ["tiny"]
    assert any(role == "package code" for role, _ in rows)
    lock = Path(__file__).resolve().parents[2] / "requirements.lock"
    assert rows[("dependency lock", "requirements.lock")]["sha256"] == hashlib.sha256(lock.read_bytes()).hexdigest()
    page = (out / "index.html").read_text()
    assert rows[("chapter source", "01_tiny.py")]["sha256"] in page and 'id="input-manifest"' in page


def test_a_review_chapter_names_its_model_and_data_files(tmp_path, monkeypatch):
    from analysis.pipeline.manifest import chapter_inputs

    root = Path(__file__).resolve().parents[2]
    model = tmp_path / "m.toml"
    model.write_text("x")
    other = tmp_path / "criteria" / "c.toml"
    other.parent.mkdir()
    other.write_text("y")
    rows = chapter_inputs(root / "chapters" / "model_review.py",
                          [str(model), str(other), str(root / "analysis" / "data" / "r50_hover.toml"),
                           str(root / "analysis" / "data" / "criteria" / "cfr29_181.toml"),
                           str(root / "analysis" / "io" / "load.py")], str(model))
    assert [(r["role"], r["name"]) for r in rows] == [
        ("chapter source", "model_review.py"), ("model file", "m.toml"),
        ("criteria file", "analysis/data/criteria/cfr29_181.toml"), ("criteria file", "c.toml"),
        ("data file", "analysis/data/r50_hover.toml")]


def test_the_pdf_carries_its_evidence_and_verify_finds_a_one_byte_change(filed, tmp_path, capsys):
    """results.json, checks.xml and the file the chapter read are embedded as associated files; `verify` accepts
    the same file and finds a one-byte change, and an altered results.json."""
    from pypdf import PdfReader, PdfWriter

    from analysis.cli import main

    out, results = filed
    r = PdfReader(out / "report.pdf")
    assert sorted(r.attachments) == ["checks.xml", "inputs/supplier.toml", "results.json"]
    assert r.attachments["results.json"][0] == (out / "results.json").read_bytes()
    af = [x.get_object() for x in r.trailer["/Root"]["/AF"]]
    assert {(str(x["/F"]), str(x["/AFRelationship"])) for x in af} == {
        ("results.json", "/Data"), ("checks.xml", "/Data"), ("inputs/supplier.toml", "/Source")}
    supplier = out.parent / "inputs" / "supplier.toml"
    assert main(["verify", str(out / "report.pdf"), str(supplier)]) == 0
    assert "same: " in capsys.readouterr().out
    changed = tmp_path / "supplier.toml"
    changed.write_bytes(supplier.read_bytes().replace(b"a supplier", b"b supplier"))
    assert main(["verify", str(out / "report.pdf"), str(changed)]) == 1
    assert "differs from the input file supplier.toml" in capsys.readouterr().out
    stranger = tmp_path / "other.toml"
    stranger.write_text("x")
    assert main(["verify", str(out / "report.pdf"), str(stranger)]) == 1
    assert "not an input of this document" in capsys.readouterr().out
    # an altered results.json inside the PDF
    w = PdfWriter(clone_from=str(out / "report.pdf"))
    for ef in w.attachment_list:
        if ef.name == "results.json":
            ef.pdf_object["/EF"]["/F"].get_object().set_data(b'{"manifest": []}')
    w.write(tmp_path / "altered.pdf")
    assert main(["verify", str(tmp_path / "altered.pdf")]) == 1
    assert "evidence was altered" in capsys.readouterr().out
    (tmp_path / "not.pdf").write_text("no")
    assert main(["verify", str(tmp_path / "not.pdf")]) == 2


def test_rendering_a_pdf_leaves_source_date_epoch_as_it_was(tmp_path, monkeypatch):
    """WeasyPrint's fonts need SOURCE_DATE_EPOCH; setting it for the whole process would date every later document
    1970-01-01."""
    import os

    from analysis.pipeline.render import write_pdf

    monkeypatch.delenv("SOURCE_DATE_EPOCH", raising=False)
    write_pdf("<html><body><p>x</p></body></html>", tmp_path / "x.pdf")
    assert "SOURCE_DATE_EPOCH" not in os.environ and document_date("") == ("", "")


def test_the_combined_pdf_is_tagged_and_declares_its_variant(filed):
    """The parts' structure trees merged into one: headings of every part, pages mapped, /MarkInfo, /Lang, the
    output intent, and the XMP's PDF/A-3a and PDF/UA-1 identification (no validator ran: see the README)."""
    from pypdf import PdfReader
    from pypdf.generic import ArrayObject, DictionaryObject

    out, _ = filed
    r = PdfReader(out / "report.pdf")
    cat = r.trailer["/Root"]
    assert cat["/MarkInfo"]["/Marked"] is True or cat["/MarkInfo"]["/Marked"] == True  # noqa: E712
    assert "/OutputIntents" in cat and cat["/Lang"] == "en"
    pages = {p.indirect_reference.idnum for p in r.pages}
    tags, pgs, alts = [], set(), []

    def walk(o):
        o = o.get_object()
        if isinstance(o, ArrayObject):
            for v in o:
                walk(v)
        elif isinstance(o, DictionaryObject) and "/S" in o:
            tags.append(str(o["/S"]))
            if "/Alt" in o:
                alts.append(str(o["/Alt"]))
            if "/Pg" in o:
                pgs.add(o["/Pg"].indirect_reference.idnum if hasattr(o["/Pg"], "indirect_reference")
                        else o["/Pg"].idnum)
            if "/K" in o:
                walk(o["/K"])

    walk(cat["/StructTreeRoot"]["/K"])
    assert "/H1" in tags and "/Table" in tags and "/TH" in tags and "/Figure" in tags
    assert any("A straight line through the origin" in a for a in alts)  # the figure's caption as its /Alt
    assert pgs <= pages and len(pgs) == len(pages)  # every page has tagged content, every /Pg a page of the PDF
    sp = [p["/StructParents"] for p in r.pages]
    assert len(set(sp)) == len(sp)  # parent-tree keys unique across the joined parts
    xmp = cat["/Metadata"].get_object().get_data().decode()
    assert "<pdfaid:part>3</pdfaid:part>" in xmp and "<pdfuaid:part>1</pdfuaid:part>" in xmp


def test_a_model_files_document_table_reaches_its_standalone_review(tmp_path):
    """review_meta carries a model file's [document] (validated), the assembler uses it for a standalone review."""
    from analysis.io import load_model
    from analysis.present.docmeta import review_meta

    src = Path(__file__).resolve().parents[2] / "analysis" / "data" / "r50_hover.toml"
    f = tmp_path / "r50_filed.toml"
    f.write_text(src.read_text() + '\n[document]\nnumber = "SUP-9"\nrevision = "2"\n'
                 '[document.prepared]\nname = "E. Supplier"\n')
    meta = review_meta(load_model(f), f.name, [])
    assert meta["document_control"]["number"] == "SUP-9"
    assert meta["document_control"]["signatories"] == [{"for": "prepared", "name": "E. Supplier", "role": ""}]
    bad = tmp_path / "r50_bad.toml"
    bad.write_text(src.read_text() + '\n[document]\nnumber = "SUP-9"\nrevison = "2"\n')
    with pytest.raises(DataError, match=r"r50_bad\.toml: field 'document\.revison'"):
        review_meta(load_model(bad), bad.name, [])


def test_the_combined_pdf_is_written_with_object_streams(filed):
    """Tens of thousands of structure elements: the combined PDF packs them in object streams (qpdf)."""
    out, _ = filed
    data = (out / "report.pdf").read_bytes()
    assert b"/ObjStm" in data and b"/XRef" in data


def test_two_reviewed_files_of_one_name_are_both_embedded():
    """Members of two sets in different folders may share a name: each is embedded, the second under its digest."""
    import hashlib

    from analysis.pipeline.manifest import chapter_inputs, reviewed_files

    import tempfile

    d = Path(tempfile.mkdtemp())
    (d / "a").mkdir(), (d / "b").mkdir()
    (d / "a" / "m.toml").write_text("one")
    (d / "b" / "m.toml").write_text("two")
    (d / "ch.py").write_text("# chapter")
    parts = [{"id": "x", "inputs": chapter_inputs(d / "ch.py", [str(d / "a" / "m.toml"), str(d / "b" / "m.toml")])}]
    names = sorted(n for _, n, _ in reviewed_files(parts))
    digests = {hashlib.sha256(b).hexdigest()[:12] for b in (b"one", b"two")}
    assert len(names) == 2 and {n.split("-", 1)[0] for n in names} == digests and all(n.endswith("-m.toml") for n in names)
