"""The source query language: the compact and the long form name the same values."""

import pytest
from hypothesis import given
from hypothesis import strategies as st

from replicate.infra import sources
from replicate.infra.provenance import write_csv, write_json


@pytest.fixture
def files(tmp_path):
    write_json(tmp_path / "c.json", {"a": {"b": 0.25, "by_dt": {"0.00025": 3.0}}, "rows": [{"x": 1}, {"x": 2}],
                                     "claims": {"k-1": {"call": "reproduced"}}}, {})
    write_csv(tmp_path / "t.csv", {"f": [0.0, 0.5], "N": [1, 2], "err": [1e-14, 3e-14]},
              {"f": "1", "N": "1", "err": "1"}, {})
    return {"scene/c.json": tmp_path / "c.json", "scene/t.csv": tmp_path / "t.csv"}


@pytest.mark.parametrize(
    ("compact", "long", "value"),
    [
        ("scene/c.json#a.b", {"json": "scene/c.json", "path": ["a", "b"]}, 0.25),
        ("scene/c.json#a.by_dt[0.00025]", {"json": "scene/c.json", "path": ["a", "by_dt", "0.00025"]}, 3.0),
        ("scene/c.json#rows.1.x", {"json": "scene/c.json", "path": ["rows", "1", "x"]}, 2),
        ("scene/c.json#claims.k-1.call", {"json": "scene/c.json", "path": ["claims", "k-1", "call"]}, "reproduced"),
        ("scene/t.csv#err[f=0.5]", {"csv": "scene/t.csv", "column": "err", "where": {"f": 0.5}}, 3e-14),
        ("scene/t.csv#err[f=0.5,N=2]", {"csv": "scene/t.csv", "column": "err", "where": {"f": 0.5, "N": 2}}, 3e-14),
        ("scene/t.csv#max(err)", {"csv": "scene/t.csv", "column": "err", "reduce": "max"}, 3e-14),
    ],
)
def test_the_two_forms_read_the_same_value(files, compact, long, value):
    assert sources.parse(compact) == sources.parse(long)
    assert sources.extract(files, compact) == sources.extract(files, long) == value
    assert sources.parse(sources.compact(long)) == sources.parse(long)


@pytest.mark.parametrize(
    ("source", "match"),
    [
        ("scene/c.json", "write it as"),
        ("scene/c.json#", "write it as"),
        ("scene/c.txt#a", "neither"),
        ("scene/c.json#a..b", "cannot read"),
        ("scene/c.json#a.", "ends with a dot"),
        ("scene/t.csv#err", "takes a row"),
        ("scene/t.csv#err[f=x]", "not a number"),
        ("scene/t.csv#err[f]", "column=number"),
        ({"json": "scene/c.json"}, "json \\+ path"),
        ({"json": "scene/c.json", "path": []}, "json \\+ path"),
        ({"csv": "scene/t.csv", "column": "err"}, "either"),
        ({"csv": "scene/t.csv", "column": "err", "where": {"f": 0}, "reduce": "max"}, "either"),
        (["a"], "neither"),
    ],
)
def test_malformed_sources_are_refused(source, match):
    with pytest.raises(sources.SourceError, match=match):
        sources.parse(source)


def test_a_missing_key_row_or_file_names_what_is_missing(files):
    with pytest.raises(sources.SourceError, match="no key 'c' at a"):
        sources.extract(files, "scene/c.json#a.c")
    with pytest.raises(sources.SourceError, match="0 rows"):
        sources.extract(files, "scene/t.csv#err[f=0.7]")
    with pytest.raises(sources.SourceError, match="no column 'nope'"):
        sources.extract(files, "scene/t.csv#max(nope)")
    with pytest.raises(sources.SourceError, match="not among the files given"):
        sources.extract(files, "other/c.json#a")


KEY = st.text(st.characters(whitelist_categories=("Ll", "Nd"), whitelist_characters="_-."), min_size=1, max_size=8)


@given(st.lists(KEY, min_size=1, max_size=4))
def test_compact_round_trips_any_key_path(path):
    long = {"json": "s/f.json", "path": path}
    assert sources.parse(sources.compact(long)) == long
