"""Shared fixtures: published models named after the equation they come from; the review chapter executed once
on a planted model with hostile text."""

import pytest

from analysis.io import load_linear_model


@pytest.fixture(scope="session")
def r50_eq3_25():
    """Yamaha R50 hover model, eq. (3.25)."""
    return load_linear_model("r50_hover")


@pytest.fixture(scope="session")
def planted_review(tmp_path_factory):
    """chapters/model_review.py executed once (its default chapter id, review_<file stem>) on the NASTY model of
    test_review_chapter with a planted error (du/dtheta shifted by a decimal) and a declared g, and assembled as a
    standalone report: used by test_review_chapter and test_front_matter (one xdist group)."""
    from types import SimpleNamespace

    from analysis.pipeline.assemble import assemble
    from test_review_chapter import PLANTED, run

    tmp = tmp_path_factory.mktemp("planted")
    model = tmp / "planted.toml"
    model.write_text(PLANTED)
    nb = tmp / "01_review_planted.ipynb"
    counts = run(model, nb)
    results = assemble([nb], tmp / "review")
    return SimpleNamespace(model=model, notebook=nb, counts=counts, results=results,
                           page=(tmp / "review" / "index.html").read_text())
