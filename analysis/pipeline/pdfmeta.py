"""The report PDF's metadata: the document information dictionary and the XMP packet, from the document control."""

from __future__ import annotations

import hashlib
from typing import NamedTuple
from xml.sax.saxutils import escape

__all__ = ["PRODUCER", "XMP_NS", "Attachment", "pdf_info", "xmp_packet", "set_xmp", "attach", "merge_structure",
           "compact_pdf"]


#: The producer named in the PDF's metadata.
PRODUCER = "rotorstab-report (WeasyPrint, pypdf)"


#: The XMP namespace of the document-control fields (this project's own schema: number, revision, organisation).
XMP_NS = "https://rotorstab.invalid/ns/document-control/1.0/"


#: The document-control fields the XMP packet carries in the project's namespace (declared in its PDF/A extension
#: schema); the signatories are on the title page and in results.json, the preparers also as ``dc:creator``.
_XMP_FIELDS = ("number", "revision", "date", "organisation", "classification")


def _people(control: dict, role: str) -> list[str]:
    return [p["name"] + (f" ({p['role']})" if p.get("role") else "") for p in control.get("signatories", [])
            if p["for"] == role]


class Attachment(NamedTuple):
    """A file the PDF carries: its name, bytes, MIME type, description and relationship to the document (PDF/A-3
    ``/AFRelationship``: ``Data``, ``Source``, ``Supplement``)."""

    name: str
    data: bytes
    mime: str
    description: str
    relationship: str


def pdf_info(title: str, control: dict | None, attachments: list | None = None) -> dict:
    """The document information dictionary: title and producer; with document control, the author (who prepared
    it), the subject (number and revision), and custom keys for number, revision, date and organisation.

    Parameters
    ----------
    title : str
        The document's title.
    control : dict or None
        :func:`analysis.io.document.document_control`, or None.
    attachments : list of Attachment, optional
        The evidence the PDF carries: ``/ResultsSHA256`` is the SHA-256 of its ``results.json``.

    Returns
    -------
    dict
        PDF names (``/Title``) to text; no date key, unless the control gives a date (the same inputs give the same
        bytes).
    """
    info = {"/Title": title, "/Producer": PRODUCER}
    for a in attachments or []:
        if a.name == "results.json":  # the digest of the evidence, outside it: rotorstab verify checks it
            info["/ResultsSHA256"] = hashlib.sha256(a.data).hexdigest()
    if not control:
        return info
    prepared = _people(control, "prepared")
    if prepared:
        info["/Author"] = "; ".join(prepared)
    subject = " ".join(x for x in (control.get("number"), f"rev. {control['revision']}" if control.get("revision")
                                   else "") if x)
    if subject:
        info["/Subject"] = subject
    for key, name in (("number", "/DocumentNumber"), ("revision", "/Revision"), ("organisation", "/Organisation"),
                      ("date", "/DocumentDate"), ("classification", "/Classification")):
        if control.get(key):
            info[name] = control[key]
    return info


def xmp_packet(title: str, control: dict | None, *, lang: str = "en") -> bytes:
    """The XMP metadata packet: the PDF/A-3a and PDF/UA-1 identification, Dublin Core title, creators, description
    and date, the producer (as the document information says them), and the document-control fields in the
    project's namespace (:data:`XMP_NS`) with the PDF/A extension schema that declares them.

    Parameters
    ----------
    title : str
    control : dict or None
    lang : str
        The document's language (``dc:title``'s ``xml:lang``).

    Returns
    -------
    bytes
        UTF-8 XMP, without a timestamp of the build.
    """
    c = control or {}
    creators = "".join(f"<rdf:li>{escape(n)}</rdf:li>" for n in _people(c, "prepared"))
    fields = "".join(f"<rsdc:{k}>{escape(str(c[k]))}</rsdc:{k}>" for k in _XMP_FIELDS if c.get(k))
    subject = pdf_info(title, control).get("/Subject", "")
    props = "".join(
        f'<rdf:li rdf:parseType="Resource"><pdfaProperty:name>{k}</pdfaProperty:name><pdfaProperty:valueType>Text'
        f'</pdfaProperty:valueType><pdfaProperty:category>external</pdfaProperty:category><pdfaProperty:description>'
        f'Document control: {k}</pdfaProperty:description></rdf:li>' for k in _XMP_FIELDS)
    extension = (
        '<rdf:Description rdf:about="" xmlns:pdfaExtension="http://www.aiim.org/pdfa/ns/extension/" '
        'xmlns:pdfaSchema="http://www.aiim.org/pdfa/ns/schema#" xmlns:pdfaProperty="http://www.aiim.org/pdfa/ns/'
        'property#"><pdfaExtension:schemas><rdf:Bag><rdf:li rdf:parseType="Resource"><pdfaSchema:schema>rotorstab '
        f'document control</pdfaSchema:schema><pdfaSchema:namespaceURI>{XMP_NS}</pdfaSchema:namespaceURI>'
        f'<pdfaSchema:prefix>rsdc</pdfaSchema:prefix><pdfaSchema:property><rdf:Seq>{props}</rdf:Seq>'
        '</pdfaSchema:property></rdf:li></rdf:Bag></pdfaExtension:schemas></rdf:Description>')
    body = (f'<rdf:Description rdf:about="" xmlns:dc="http://purl.org/dc/elements/1.1/" '
            f'xmlns:pdf="http://ns.adobe.com/pdf/1.3/" xmlns:rsdc="{XMP_NS}" '
            'xmlns:pdfaid="http://www.aiim.org/pdfa/ns/id/" xmlns:pdfuaid="http://www.aiim.org/pdfua/ns/id/">'
            '<pdfaid:part>3</pdfaid:part><pdfaid:conformance>A</pdfaid:conformance><pdfuaid:part>1</pdfuaid:part>'
            f'<dc:title><rdf:Alt><rdf:li xml:lang="x-default">{escape(title)}</rdf:li></rdf:Alt></dc:title>'
            f'<dc:format>application/pdf</dc:format><pdf:Producer>{escape(PRODUCER)}</pdf:Producer>'
            + (f"<dc:creator><rdf:Seq>{creators}</rdf:Seq></dc:creator>" if creators else "")
            + (f'<dc:description><rdf:Alt><rdf:li xml:lang="x-default">{escape(subject)}</rdf:li></rdf:Alt>'
               "</dc:description>" if subject else "")
            + (f"<dc:date><rdf:Seq><rdf:li>{escape(c['date'])}</rdf:li></rdf:Seq></dc:date>" if c.get("date") else "")
            + fields + "</rdf:Description>" + extension)
    return ('<?xpacket begin="\ufeff" id="W5M0MpCehiHzreSzNTczkc9d"?>'
            '<x:xmpmeta xmlns:x="adobe:ns:meta/"><rdf:RDF xmlns:rdf="http://www.w3.org/1999/02/22-rdf-syntax-ns#">'
            + body + '</rdf:RDF></x:xmpmeta><?xpacket end="w"?>').encode("utf-8")


def set_xmp(writer, title: str, control: dict | None, *, lang: str = "en") -> None:
    """Attach :func:`xmp_packet` as the catalogue's ``/Metadata`` stream of a ``pypdf.PdfWriter``, and set the
    document language (``/Lang``)."""
    from pypdf.generic import BooleanObject, DecodedStreamObject, DictionaryObject, NameObject, TextStringObject

    stream = DecodedStreamObject()
    stream.set_data(xmp_packet(title, control, lang=lang))
    stream[NameObject("/Type")] = NameObject("/Metadata")
    stream[NameObject("/Subtype")] = NameObject("/XML")
    root = writer._root_object
    root[NameObject("/Metadata")] = writer._add_object(stream)
    root[NameObject("/Lang")] = TextStringObject(lang)
    root[NameObject("/ViewerPreferences")] = DictionaryObject({NameObject("/DisplayDocTitle"): BooleanObject(True)})


def attach(writer, attachments: list) -> None:
    """Embed files in a ``pypdf.PdfWriter`` as associated files: each an embedded file with its MIME type
    (``/Subtype``), size, description and ``/AFRelationship``, named in the catalogue's ``/AF`` array, as PDF/A-3
    associated files are.

    Parameters
    ----------
    writer : pypdf.PdfWriter
    attachments : list of Attachment
        Each name once.
    """
    from pypdf.generic import ArrayObject, NameObject, NumberObject, TextStringObject

    refs = []
    for a in attachments:
        ef = writer.add_attachment(a.name, a.data)
        ef.subtype = NameObject("/" + a.mime)
        ef.description = TextStringObject(a.description)
        ef.associated_file_relationship = NameObject("/" + a.relationship)
        ef.size = NumberObject(len(a.data))
        ef.pdf_object[NameObject("/UF")] = TextStringObject(a.name)
        refs.append(ef.pdf_object.indirect_reference)
    if refs:
        writer._root_object[NameObject("/AF")] = ArrayObject(refs)


def merge_structure(writer, readers: list, starts: list[int]) -> int:
    """Merge the parts' tag trees into the combined PDF (``pypdf``'s ``append`` copies pages, not the structure
    tree): one ``/StructTreeRoot`` whose kids are each part's top elements, their ``/Pg`` references translated to
    the combined pages, each part's parent-tree keys offset (pages' ``/StructParents``, annotations'
    ``/StructParent``), ``/MarkInfo /Marked true``, and the first part's ``/OutputIntents``.

    Parameters
    ----------
    writer : pypdf.PdfWriter
        With every part appended (``writer.append(reader)``), in order.
    readers : list of pypdf.PdfReader
        The parts.
    starts : list of int
        The writer's page index of each part's first page.

    Returns
    -------
    int
        The number of parts that carried a structure tree (0: the result is not tagged, nothing is set).
    """
    from pypdf.generic import ArrayObject, BooleanObject, DictionaryObject, NameObject, NumberObject

    kids, nums, offset, tagged = ArrayObject(), ArrayObject(), 0, 0
    for rd, start in zip(readers, starts):
        st = rd.trailer["/Root"].get("/StructTreeRoot")
        if st is None:
            continue
        tagged += 1
        cl = st.get_object().clone(writer).get_object()  # its references translated to the writer's objects
        k = cl.get("/K", ArrayObject())
        kids.extend(k if isinstance(k, ArrayObject) else [k])
        pnums = cl.get("/ParentTree", DictionaryObject()).get("/Nums", ArrayObject())
        keys = [int(pnums[j]) for j in range(0, len(pnums), 2)]
        nums.extend(v for j in range(0, len(pnums), 2) for v in (NumberObject(int(pnums[j]) + offset), pnums[j + 1]))
        for i, src in enumerate(rd.pages):
            page = writer.pages[start + i]
            if "/StructParents" in src:
                page[NameObject("/StructParents")] = NumberObject(int(src["/StructParents"]) + offset)
            for a, sa in zip(page.get("/Annots", []) or [], src.get("/Annots", []) or []):
                if "/StructParent" in sa.get_object():
                    a.get_object()[NameObject("/StructParent")] = NumberObject(
                        int(sa.get_object()["/StructParent"]) + offset)
        offset += max(keys) + 1 if keys else 0
    if not tagged:
        return 0
    root = DictionaryObject({NameObject("/Type"): NameObject("/StructTreeRoot"), NameObject("/K"): kids,
                             NameObject("/ParentTree"): DictionaryObject({NameObject("/Nums"): nums}),
                             NameObject("/ParentTreeNextKey"): NumberObject(offset)})
    ref = writer._add_object(root)
    for kid in kids:
        kid.get_object()[NameObject("/P")] = ref
    cat = writer._root_object
    cat[NameObject("/StructTreeRoot")] = ref
    cat[NameObject("/MarkInfo")] = DictionaryObject({NameObject("/Marked"): BooleanObject(True)})
    intents = readers[0].trailer["/Root"].get("/OutputIntents")
    if intents is not None:
        cat[NameObject("/OutputIntents")] = intents.clone(writer)
    return tagged


def compact_pdf(data: bytes, out) -> None:
    """Write a PDF with object streams and compressed streams (qpdf, through pikepdf): pypdf writes every object
    plain, and a tagged document is tens of thousands of small structure elements (the combined report halves).

    The file identifier is derived from the content (``deterministic_id``): the same inputs give the same bytes.

    Parameters
    ----------
    data : bytes
        The PDF as pypdf wrote it.
    out : path
        Where to write the compact PDF.
    """
    import io

    import pikepdf

    # saved to memory, then written by Python: qpdf writing to the file itself turned a full disk into a C++
    # exception (QPDFSystemError) that ended the process (abort, exit 134) instead of an OSError
    buf = io.BytesIO()
    with pikepdf.open(io.BytesIO(data)) as pdf:
        pdf.save(buf, object_stream_mode=pikepdf.ObjectStreamMode.generate, compress_streams=True,
                 deterministic_id=True)
    try:
        with open(out, "wb") as fh:
            fh.write(buf.getvalue())
    except OSError as exc:  # (a failed write names no file: name it)
        if exc.filename is None:
            raise OSError(exc.errno, exc.strerror, str(out)) from None
        raise
