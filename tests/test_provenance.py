"""Results files check what they hold: a CSV cut mid-row, an edited one, one written before the
row count, and a JSON cut short each raise ProvenanceError naming the file."""

import json

import numpy as np
import pytest

from replicate.infra.provenance import ProvenanceError, read_csv, read_json, write_csv, write_json
from replicate.reporting import status

COLUMNS = {"N": [100, 200, 400], "angle": [0.125, 0.0625, 1e-14], "scheme": ["rattle", "moreau", "rattle"]}
UNITS = {"N": "1", "angle": "rad", "scheme": "1"}


@pytest.fixture
def table(tmp_path):
    return write_csv(tmp_path / "kinks.csv", COLUMNS, UNITS, {"config": {"fidelity": "ci"}})


def test_a_written_table_reads_back_with_its_row_count(table):
    cols, units, prov = read_csv(table)
    assert cols["N"].tolist() == [100.0, 200.0, 400.0]
    assert cols["angle"].tolist() == [0.125, 0.0625, 1e-14]
    assert cols["scheme"] == ["rattle", "moreau", "rattle"]
    assert units == UNITS
    assert prov["config"] == {"fidelity": "ci"}
    head = table.read_text().splitlines()[:3]
    assert head[2].startswith("# rows: ")
    assert json.loads(head[2][len("# rows: "):])["rows"] == 3
    # still a plain CSV for other readers
    assert np.loadtxt(table, delimiter=",", comments="#", skiprows=4, usecols=0).tolist() == [100, 200, 400]


@pytest.mark.parametrize("cut", [1, 4, 8, 12, 20])
def test_a_table_cut_mid_row_names_the_file(table, cut):
    text = table.read_text()
    table.write_text(text[: len(text) - cut])  # the end of the last row (and more) is lost
    with pytest.raises(ProvenanceError, match=r"kinks\.csv: .*cut short"):
        read_csv(table)


def test_a_table_cut_after_a_whole_row_is_short_by_one(table):
    lines = table.read_text().splitlines(keepends=True)
    table.write_text("".join(lines[:-1]))
    with pytest.raises(ProvenanceError, match=r"kinks\.csv: 2 data rows where 3 were written"):
        read_csv(table)


def test_an_edited_value_fails_the_checksum(table):
    table.write_text(table.read_text().replace("0.0625", "0.0626"))
    with pytest.raises(ProvenanceError, match=r"kinks\.csv: the data rows do not match their checksum"):
        read_csv(table)


def test_a_table_without_its_row_count_asks_for_a_rerun(table):
    old = "".join(line for line in table.read_text().splitlines(keepends=True) if not line.startswith("# rows: "))
    table.write_text(old)
    with pytest.raises(ProvenanceError, match=r"kinks\.csv: no '# rows:' line.*rerun the rule that writes it"):
        read_csv(table)


def test_a_json_cut_short_names_the_file(tmp_path):
    path = write_json(tmp_path / "summary.json", {"angle": [0.125, 0.25]}, {"config": {}})
    assert read_json(path)["angle"] == [0.125, 0.25]
    path.write_text(path.read_text()[:-10])
    with pytest.raises(ProvenanceError, match=r"summary\.json: not valid JSON"):
        read_json(path)


def test_the_status_names_the_broken_file_not_an_index_error(table):
    text = table.read_text()
    table.write_text(text[:-8])
    with pytest.raises(ProvenanceError) as err:
        status.extract({"bubble/kinks.csv": table}, {"csv": "bubble/kinks.csv", "column": "angle", "reduce": "max"})
    assert "kinks.csv" in str(err.value)
    assert not isinstance(err.value, IndexError)
