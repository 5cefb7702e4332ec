"""The per-record kink tally of projection_momentum."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from replicate.chain_scenes.kink_records import KinkRecordError, tally


def test_counts_each_class_and_keeps_slack_and_missing_contacts_apart():
    reaction = [0.1, 0.0, 0.1, 0.0, 0.5, np.nan, 0.0]
    criterion = [2.0, 2.0, 0.5, 0.5, np.inf, np.nan, 1.0]
    sigma = [0.3, 0.3, 0.3, 0.3, 0.0, 0.2, 0.3]
    t = tally(reaction, criterion, sigma, reaction_min=0.01, slack_tension=1e-6)
    assert (t["above_with_reaction"], t["above_without_reaction"]) == (1, 1)
    assert (t["below_with_reaction"], t["below_without_reaction"]) == (1, 2)  # criterion exactly 1 is below
    assert (t["slack"], t["no_contact"], t["taut"]) == (1, 1, 5)
    assert t["agreement"] == pytest.approx(3 / 5)


def test_a_slack_line_is_never_a_kink_and_gives_no_agreement():
    t = tally([1.0, 1.0], [np.inf, np.inf], [0.0, -0.1], 0.01, 1e-6)
    assert t["taut"] == 0
    assert t["slack"] == 2
    assert t["agreement"] is None
    assert t["above_with_reaction"] == 0


@pytest.mark.parametrize(
    ("kw", "name"),
    [({"reaction_min": 0.0}, "reaction_min"), ({"slack_tension": np.nan}, "slack_tension"),
     ({"reaction": [1.0]}, "one length"), ({"sigma": "x"}, "sigma")],
)
def test_bad_input_is_named(kw, name):
    args = {"reaction": [0.0, 1.0], "criterion": [0.5, 2.0], "sigma": [1.0, 1.0], "reaction_min": 0.1,
            "slack_tension": 1e-6} | kw
    with pytest.raises(KinkRecordError, match=name):
        tally(**args)


@given(st.lists(st.tuples(st.floats(), st.floats(0, 10) | st.just(np.nan) | st.just(np.inf),
                          st.floats(-1, 1) | st.just(np.nan)), max_size=30))
def test_every_record_is_counted_once(rows):
    r, c, s = (np.array([x[i] for x in rows], float) for i in range(3))
    t = tally(r, c, s, 0.01, 1e-6)
    parts = ("above_with_reaction", "above_without_reaction", "below_with_reaction", "below_without_reaction")
    assert sum(t[k] for k in parts) == t["taut"]
    assert t["taut"] + t["slack"] + t["no_contact"] <= len(rows)
    assert t["agreement"] is None or 0.0 <= t["agreement"] <= 1.0
