"""The chain engine's inputs: one rule for the steps on every path of simulate, a model checked
however it is built, and a chain draped over a disc touching it along its links."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from replicate.chain import ChainError, ChainModel, Disc, Floor, simulate
from replicate.chain import _data as D

PATHS = {"whole": {}, "halving": {"max_halvings": 2}, "pieces": {"keep": lambda r: {}}}


@pytest.mark.parametrize("path", PATHS)
@pytest.mark.parametrize(
    ("t_end", "dt", "record_every", "words"),
    [
        (1.0, 0.3, 1, "whole number of steps"),  # 3.33 steps: the halving path ran 3 and said "ok"
        (0.1, 0.3, 1, "whole number of steps"),  # dt > t_end: the halving path failed in numpy
        (0.01, 1e-3, 3, "record_every = 3 must divide"),  # the last record at 0.009, the 10th step lost
        (0.01, 1e-3, 11, "record_every = 11 must divide"),
    ],
)
def test_one_rule_for_the_steps_on_every_path(path, t_end, dt, record_every, words):
    c = ChainModel(10)
    with pytest.raises(ChainError, match=words):
        simulate(c, c.straight((0, 0), 0.0), t_end, dt, record_every=record_every, **PATHS[path])


@pytest.mark.parametrize("path", PATHS)
def test_every_path_ends_at_t_end(path):
    c = ChainModel(10).with_pin(0)
    r = simulate(c, c.straight((0, 0), 0.0), 0.012, 1e-3, record_every=3, piece_steps=5, **PATHS[path])
    assert r.success
    assert r.status == 0
    assert r.t[-1] == pytest.approx(0.012, rel=1e-12)
    assert r.final_state.t == pytest.approx(0.012, rel=1e-12)
    assert r.steps == 12


@pytest.mark.parametrize(
    ("make", "words"),
    [
        (lambda: ChainModel(10, floor=Floor(float("nan"))), "floor height"),
        (lambda: Floor(0.0, 5.0), "restitution"),  # took a drop's energy from 0.5 to 12.5
        (lambda: Floor(0.0, -0.1), "restitution"),
        (lambda: Floor(0.0, float("nan")), "restitution"),
        (lambda: ChainModel(10, floor=0.0), "Floor"),
        (lambda: Disc(-1.0, (0.0, 0.0)), "disc radius"),
        (lambda: Disc(0.1, (0.0, 0.0), contact="edges"), "contact"),
        (lambda: Disc(0.1, (0.0, 0.0), t_on=1.0, t_off=0.5), "t_on < t_off"),
        (lambda: Disc(0.1, (float("nan"), 0.0)), "center"),
        (lambda: ChainModel(10, discs=(Disc(0.01, (0.0, 0.0), contact="nodes"),)), "thinner than a link"),
        (lambda: ChainModel(10, discs=((0.1, (0.0, 0.0)),)), "must be a Disc"),
        (lambda: ChainModel(10, pinned=(50,)), "pinned node must be a node index 0..10"),  # a bare IndexError
        (lambda: ChainModel(10, pinned=(-1,)), "pinned node"),
        (lambda: ChainModel(10, pinned=(1.5,)), "pinned node"),
        (lambda: ChainModel(10, pinned=(True,)), "pinned node"),
        (lambda: ChainModel(10, drive=(11, lambda t: t)), "driven node"),
        (lambda: ChainModel(10, drive=(0, (0.0, 0.0))), "function"),
        (lambda: ChainModel(10, drive=lambda t: t), "drive must be"),
        (lambda: ChainModel(10, loads=((20, (1.0, 0.0)),)), "loaded node"),
        (lambda: ChainModel(10, loads=((0, (1.0, float("inf"))),)), "finite force"),
        (lambda: ChainModel(10).with_pin(5), "end must be"),
    ],
)
def test_a_model_is_checked_however_it_is_built(make, words):
    with pytest.raises(ChainError, match=words):
        make()


def test_a_model_from_its_fields_is_the_model_from_the_builders():
    def path_(t):
        return np.column_stack([np.zeros_like(t), 0.1 + 0.1 * t])

    built = (ChainModel(10).with_floor(0.0, 0.5).with_pin(-1).with_drive(path_, end=0).with_load((0.2, 0.0))
             .with_disc(0.05, (0.5, 0.3)))
    fields = ChainModel(10, pinned=[10], drive=(0, path_), floor=Floor(0.0, 0.5), discs=(Disc(0.05, (0.5, 0.3)),),
                        loads=((10, (0.2, 0)),))
    assert fields == built
    s0 = built.straight((0.0, 0.1), 0.0)
    a = simulate(built, s0, 0.05, 1e-3, record_every=10)
    b = simulate(fields, fields.state(s0.x), 0.05, 1e-3, record_every=10)
    assert np.array_equal(a.x, b.x)


@settings(max_examples=40, deadline=None)
@given(e=st.floats(allow_nan=True, allow_infinity=True), i=st.integers(-3, 14))
def test_admissible_floors_and_pins(e, i):
    if 0.0 <= e <= 1.0:
        assert Floor(0.0, e).restitution == e
    else:
        with pytest.raises(ChainError, match="restitution"):
            Floor(0.0, e)
    if 0 <= i <= 10:
        assert ChainModel(10, pinned=(i, i)).pinned == (i,)
    else:
        with pytest.raises(ChainError, match="pinned node"):
            ChainModel(10, pinned=(i,))


def _drape(n_links: int, radius: float, dt: float = 1e-3, t_end: float = 1.0, contact: str = "links"):
    """A chain released flat just above a disc under its middle: it folds over the disc and slides."""
    c = ChainModel(n_links).with_disc(radius, (0.5, 0.0), contact=contact)
    return c, simulate(c, c.straight((0.0, radius + 1e-3), 0.0), t_end, dt, record_every=10)


def _gap(x, centre, radius):
    """The smallest distance of the links (anywhere along them) to the disc, less its radius."""
    a, d = x[:, :-1], x[:, 1:] - x[:, :-1]
    s = np.clip(np.einsum("rki,rki->rk", centre - a, d) / np.einsum("rki,rki->rk", d, d), 0, 1)
    return np.hypot(*(a + s[..., None] * d - centre).transpose(2, 0, 1)).min() - radius


@pytest.mark.parametrize(("n_links", "radius"), [(40, 0.1), (41, 0.1), (100, 0.2)])
def test_a_chain_draped_over_a_disc_is_held_by_its_links(n_links, radius):
    # it failed at t = 0.45..0.8 for every dt: more than 8 links touched the disc at once (a chain
    # wrapped on a disc of radius r touches about pi r / (L/N) links with their middles)
    _, r = _drape(n_links, radius)
    assert r.success, r.message
    assert r.status == 0
    assert _gap(r.x, np.array([0.5, 0.0]), radius) > -1e-3 * radius
    assert np.all(r.x[-1, [0, -1], 1] < -0.5 * radius)  # draped: both halves hang below the centre
    assert r.length_error.max() <= 1e-12
    # the wrap touches many links at once: the contact impulse is spread over many nodes
    assert (r.contact_impulse[-1] > 0).sum() > D.MIN_LINK_CONTACTS


def test_a_disc_touching_more_links_than_it_holds_says_so(monkeypatch):
    # the capacity of the old engine, 8 links a disc: the message names the disc and the limit,
    # and does not ask for a smaller dt, which does not help
    monkeypatch.setattr(D, "link_contact_capacity", lambda n_links, h, radius: 8)
    messages = set()
    for dt in (1e-3, 5e-4):
        _, r = _drape(40, 0.1, dt=dt)
        assert not r.success
        assert r.status == -D.LINK_CONTACTS_FULL
        messages.add(r.message.split("failed: ")[1])
    (message,) = messages
    assert "disc 0 touched more links in their interior at once than its link contacts hold (8" in message
    assert "a smaller dt does not help" in message
    assert "try a smaller dt" not in message


def test_the_link_contact_capacity_holds_a_wrap():
    assert D.link_contact_capacity(1000, 0.001, 0.1) == math.ceil(math.pi / math.atan(0.005)) + D.EXTRA_LINK_CONTACTS
    assert D.link_contact_capacity(40, 0.025, 0.1) == 30  # 25.3 tangent links, and 4
    assert D.link_contact_capacity(10, 0.1, 10.0) == 10  # never more than the links
    assert D.link_contact_capacity(1000, 0.001, 1e-4) == D.MIN_LINK_CONTACTS
