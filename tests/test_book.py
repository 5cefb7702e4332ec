"""The book's export: declared values and tables, shown as declared; every substitution declared."""

import re
from pathlib import Path

import pytest
import yaml

from replicate.infra.provenance import write_json
from replicate.reporting import book

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.parametrize(
    ("value", "style", "fmt", "shown"),
    [
        (1.23456e-7, "", ".1e", "1.2e-07"),
        (True, "yesno", "", "**yes**"),
        (False, "", "", "no"),
        (None, "", ".2f", "not measured"),
        ("first-integral", "code", "", "``first-integral``"),
        ([1.0, 2.0], "", ".1f", "1.0, 2.0"),
        ({"1": -2.0, "2": -1.99}, "", ".2f", "1: -2.00, 2: -1.99"),
        (98.45, "percent", ".1f", "98.5 %"),
        ("a`b", "code", "", "``a'b``"),
    ],
)
def test_show(value, style, fmt, shown):
    assert book.show(value, style, fmt) == shown


def test_every_substitution_in_the_chapters_is_declared():
    declared = set(yaml.safe_load((ROOT / "book/values.yml").read_text()))
    used = set()
    for md in (ROOT / "book").glob("*.md"):
        used |= set(re.findall(r"\{\{\s*([a-z0-9_]+)\s*\}\}", md.read_text()))
    figures = {u for u in used if u.startswith("fig_")}
    assert used - figures <= declared, sorted(used - figures - declared)
    assert declared <= used, f"declared but unused: {sorted(declared - used)}"
    tables = set(yaml.safe_load((ROOT / "book/tables.yml").read_text()))
    included = set()
    for md in (ROOT / "book").glob("*.md"):
        included |= set(re.findall(r"_generated/([a-z0-9_]+)\.md", md.read_text()))
    assert included == tables


def test_values_and_tables_read_only_the_files_given(tmp_path):
    rows = [{"k": "p", "v": 1e-3}, {"k": "q", "v": None}]
    write_json(tmp_path / "x.json", {"a": {"b": 0.5}, "rows": rows}, {})
    files = {"scene/x.json": tmp_path / "x.json"}
    half = {"source": {"json": "scene/x.json", "path": ["a", "b"]}, "format": ".2f"}
    subs = book.substitutions({"half": half}, files)
    assert subs == {"half": "0.50"}
    with pytest.raises(book.BookError, match="half"):
        book.substitutions({"half": {"source": {"json": "scene/y.json", "path": ["a"]}}}, files)
    spec = {"json": "scene/x.json", "path": ["rows"], "columns": [
        {"header": "k", "field": "k", "style": "code"}, {"header": "v", "field": "v", "format": ".0e", "default": "–"}]}
    text = book.table("t", spec, files)
    assert "``p``" in text
    assert "1e-03" in text
    assert "  - –" in text
    with pytest.raises(book.BookError, match="no field 'w'"):
        book.table("t", {**spec, "columns": [{"header": "w", "field": "w"}]}, files)
    assert book.table("t", {**spec, "where": {"k": "z"}, "empty": "Nothing."}, files) == "Nothing.\n"


def test_book_files_are_what_the_declarations_name():
    names = book.files_read(ROOT / "book")
    assert {"status/status.json", "symbolic/audit.json"} <= set(names)
    assert all("/" in n for n in names)
    assert not any(n.startswith("results") for n in names)


def test_compact_sources_and_a_table_class(tmp_path):
    """A values.yml entry may be a compact source alone, or a mapping around one; a JSON table may
    name its rows by a compact source and carry a CSS class."""
    write_json(tmp_path / "x.json", {"a": {"0.5": 0.25}, "rows": [{"k": "p"}]}, {})
    files = {"scene/x.json": tmp_path / "x.json"}
    subs = book.substitutions({"q": "scene/x.json#a[0.5]", "r": {"source": "scene/x.json#a[0.5]", "format": ".1f"},
                               "s": {"source": {"json": "scene/x.json", "path": ["a", "0.5"]}}}, files)
    assert subs == {"q": "0.25", "r": "0.2", "s": "0.25"}
    with pytest.raises(book.BookError, match="no key 'b'"):
        book.substitutions({"q": "scene/x.json#a.b"}, files)
    spec = {"source": "scene/x.json#rows", "class": "status-claims", "columns": [{"header": "k", "field": "k"}]}
    assert ":class: status-claims" in book.table("t", spec, files)
