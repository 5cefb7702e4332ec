"""The compiled kernels' data, named (MuJoCo's model/data split, as numba-compatible namedtuples).

Three structures go into every stepping kernel:

- :class:`Model`: what does not change during a run (inverse masses, link length, gravity, the
  floor, the drive's node, the loads, the discs' radii and kinds, the joints);
- :class:`Inputs`: what is sampled at the step times t0 + k dt (the drive's positions, the discs'
  centres and presence), made for each run;
- :class:`Data`: the state (x, v) and every workspace array, allocated once per ``simulate`` for a
  chain of N links and reused by each of its runs (:func:`reset` restores what a run starts from).

:class:`Records` holds the arrays a run writes every ``record_every`` steps.  They are the
stepping loops' arguments only: a namedtuple held in a variable or passed to a kernel costs a
reference count of each of its arrays, so the loops unpack them once a run and the kernels take
plain arrays.

Status codes returned by the stepping loops and the tolerances both steppers share are here too.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

OK, ACTIVE_SET_FAILED, PROJECTION_FAILED, NONFINITE, LINK_CONTACTS_FULL, LOCKS_FULL = 0, 1, 2, 3, 4, 5
LENGTH_TOL = 1e-11  # (x L) a link within this of its length is taut, a contact gap within this is closed
PROJECTION_TOL = 1e-13  # (x L) the positions are projected onto the links to this
MAX_PROJECTION = 60  # Newton iterations of the position projection
MIN_LINK_CONTACTS = 8  # links one disc may touch in their interior within a step, at least
EXTRA_LINK_CONTACTS = 4  # beyond one wrap of the disc (links crossing it, roundoff of the count)
LOCK_CAPACITY = 256  # joints at (or about to reach) the lock at once, at most (Moreau-Jean)


class Model(NamedTuple):
    """The static model: nodes i = 0..N (``minv`` 0 at a pinned or driven node), links of length h."""

    minv: np.ndarray  # (N+1,) inverse masses
    mass: np.ndarray  # (N+1,)
    h: float  # link length L/N
    gravity: float  # along -y
    taut_only: bool  # string links (tension only; a link may go slack), else rigid
    has_floor: bool
    floor_y: float
    restitution: float
    drive_index: int  # the driven node, -1 for none
    load: np.ndarray  # (N+1, 2) constant forces on the nodes
    disc_r: np.ndarray  # (n_discs,) radii
    disc_links: np.ndarray  # (n_discs,) bool: the disc touches the links (else only the nodes)
    disc_capacity: np.ndarray  # (n_discs,) int: links the disc may touch in their interior at once
    joint_k: float  # the joints' bending stiffness B/h (0: none; :mod:`._forces`)
    locked: bool  # the lock angle is a unilateral constraint (Moreau-Jean; :mod:`._locks`)
    lock: float  # the lock angle (pi without one)
    lock_k: float  # the stiff joint beyond the lock (RATTLE; 0: none; :mod:`.joints`)


class Inputs(NamedTuple):
    """What a run samples at its step times t_k = t0 + k dt, k = 0..n_steps."""

    drive: np.ndarray  # (n_steps+1, 2) the driven node's positions (a dummy (1, 2) without a drive)
    disc_c: np.ndarray  # (n_discs, n_steps+1, 2) the discs' centres
    disc_on: np.ndarray  # (n_discs, n_steps+1) bool: the disc is present


class Solver(NamedTuple):
    """The symmetric tridiagonal link system A a = rhs and Thomas' workspace."""

    lower: np.ndarray
    diag: np.ndarray
    upper: np.ndarray
    rhs: np.ndarray
    cp: np.ndarray
    dp: np.ndarray
    degen: np.ndarray  # bool: a link whose ends are immobile along it (its row is the identity)


class Links(NamedTuple):
    e: np.ndarray  # (N, 2) unit vectors
    length: np.ndarray  # (N,)
    lam: np.ndarray  # link impulses of the step (Moreau) or the position-stage sum (RATTLE)
    active: np.ndarray  # bool: engaged in the step
    target: np.ndarray  # extension rate an engaged link is held to
    was_taut: np.ndarray  # bool: engaged in the previous step
    lam_p: np.ndarray  # the projection's Newton steps
    active_p: np.ndarray  # bool: links held by the projection


class Nodes(NamedTuple):
    vstar: np.ndarray  # (N+1, 2) free velocities
    force: np.ndarray  # (N+1, 2) applied forces besides gravity (:mod:`._forces`)
    W: np.ndarray  # (N+1, 3) generalized inverse masses (xx, xy, yy)
    base: np.ndarray  # (N+1, 2) velocities with the contacts' targets met, before the links
    f: np.ndarray  # (N+1, 2) net link (and link-contact) impulse
    ncount: np.ndarray  # active contact normals
    n1: np.ndarray
    n2: np.ndarray
    t1: np.ndarray
    t2: np.ndarray
    impulse: np.ndarray  # (N+1,) contact impulse accumulated since the last record
    on_floor: np.ndarray  # bool: rests on the floor after the step


class Contacts(NamedTuple):
    """The node contacts predicted in a step: at most two a node, and which are engaged."""

    count: np.ndarray
    n1: np.ndarray
    n2: np.ndarray
    t1: np.ndarray
    t2: np.ndarray
    kind1: np.ndarray  # -1 the floor, j disc j
    kind2: np.ndarray
    on1: np.ndarray
    on2: np.ndarray
    disc_v: np.ndarray  # (max(n_discs, 1), 2) the discs' velocities over the step


class LinkContacts(NamedTuple):
    """The contacts of discs with the links' interiors (capacity ``link.size``) and their Schur
    complement: Y (the links' response to a unit impulse on each), S, b, p, the active set."""

    link: np.ndarray
    s: np.ndarray
    normal: np.ndarray
    target: np.ndarray
    Y: np.ndarray
    S: np.ndarray
    b: np.ndarray
    p: np.ndarray
    on: np.ndarray
    idx: np.ndarray
    rhs: np.ndarray
    u: np.ndarray


class Locks(NamedTuple):
    """The lock's constraints and the link contacts as one set (:mod:`._locks`; capacity
    ``ca.size``, a dummy of one without a lock): patterns cg on nodes ca .. ca + 2, targets ct, the
    links' response Y, S, b, p, the active set."""

    ca: np.ndarray
    cg: np.ndarray  # (capacity, 3, 2)
    ct: np.ndarray
    Y: np.ndarray  # (capacity, N)
    S: np.ndarray
    b: np.ndarray
    p: np.ndarray
    on: np.ndarray
    idx: np.ndarray
    rhs: np.ndarray  # (N,)
    u: np.ndarray
    xs: np.ndarray  # (N+1, 2): x, v, the contact impulse and the taut links at the step's start,
    vs: np.ndarray  # for a step redone (dummies of one without a lock)
    imps: np.ndarray
    tauts: np.ndarray
    forced: np.ndarray  # (N+1,) bool: joints the redone step takes as candidates
    bias: np.ndarray  # (N+1,) how far inside the lock the redone step aims them
    cand: np.ndarray  # (N+1,) bool: the step's candidates


class Rattle(NamedTuple):
    d0: np.ndarray  # the links at the start of the step
    xn: np.ndarray
    xfree: np.ndarray
    vh: np.ndarray
    total: np.ndarray  # SHAKE's multipliers summed over the position stage
    mu: np.ndarray  # the velocity stage's multipliers
    on: np.ndarray  # bool: held on the floor
    was_on: np.ndarray
    link_impulse: np.ndarray  # (N,) the step's link impulse, both stages, for the record


class Data(NamedTuple):
    x: np.ndarray  # (N+1, 2) positions
    v: np.ndarray  # (N+1, 2) velocities
    solver: Solver
    links: Links
    nodes: Nodes
    contacts: Contacts
    link_contacts: LinkContacts
    locks: Locks
    rattle: Rattle


class Records(NamedTuple):
    x: np.ndarray  # (n_rec, N+1, 2)
    v: np.ndarray
    tension: np.ndarray  # (n_rec, N)
    impulse: np.ndarray  # (n_rec, N+1)
    loss: np.ndarray  # (n_rec,)
    iters: np.ndarray  # (n_rec,) int


def link_contact_capacity(n_links: int, h: float, radius: float) -> int:
    """How many links one disc may touch in their interior at once: a chain wrapped once around
    it, links tangent to it (a circumscribed polygon of sides h: pi / atan(h / 2r) of them), and
    a few more; at least MIN_LINK_CONTACTS, at most N."""
    wrap = math.pi / math.atan(h / (2.0 * radius))
    return int(min(n_links, max(MIN_LINK_CONTACTS, math.ceil(wrap) + EXTRA_LINK_CONTACTS)))


def allocate(n_links: int, n_discs: int, capacity: int, lock_capacity: int = 0) -> Data:
    """The data of a chain of ``n_links`` links and ``n_discs`` discs, for ``capacity`` link
    contacts in all and ``lock_capacity`` joints at the lock at once (0: no lock)."""
    n, n1 = n_links, n_links + 1
    ml = max(capacity, 1)
    mc = capacity + lock_capacity if lock_capacity else 1
    nl = n1 if lock_capacity else 1
    node2 = (n1, 2)
    return Data(
        x=np.zeros(node2),
        v=np.zeros(node2),
        solver=Solver(*(np.zeros(n) for _ in range(6)), np.zeros(n, dtype=np.bool_)),
        links=Links(np.zeros((n, 2)), np.zeros(n), np.zeros(n), np.ones(n, dtype=np.bool_), np.zeros(n),
                    np.ones(n, dtype=np.bool_), np.zeros(n), np.ones(n, dtype=np.bool_)),
        nodes=Nodes(np.zeros(node2), np.zeros(node2), np.zeros((n1, 3)), np.zeros(node2), np.zeros(node2),
                    np.zeros(n1, dtype=np.int64), np.zeros(node2), np.zeros(node2), np.zeros(n1), np.zeros(n1),
                    np.zeros(n1), np.zeros(n1, dtype=np.bool_)),
        contacts=Contacts(np.zeros(n1, dtype=np.int64), np.zeros(node2), np.zeros(node2), np.zeros(n1),
                          np.zeros(n1), np.zeros(n1, dtype=np.int64), np.zeros(n1, dtype=np.int64),
                          np.zeros(n1, dtype=np.bool_), np.zeros(n1, dtype=np.bool_), np.zeros((max(n_discs, 1), 2))),
        link_contacts=LinkContacts(np.zeros(ml, dtype=np.int64), np.zeros(ml), np.zeros((ml, 2)), np.zeros(ml),
                                   np.zeros((ml, n)), np.zeros((ml, ml)), np.zeros(ml), np.zeros(ml),
                                   np.zeros(ml, dtype=np.bool_), np.zeros(ml, dtype=np.int64), np.zeros(n),
                                   np.zeros(ml)),
        locks=Locks(np.zeros(mc, dtype=np.int64), np.zeros((mc, 3, 2)), np.zeros(mc), np.zeros((mc, n)),
                    np.zeros((mc, mc)), np.zeros(mc), np.zeros(mc), np.zeros(mc, dtype=np.bool_),
                    np.zeros(mc, dtype=np.int64), np.zeros(n), np.zeros(mc), np.zeros((nl, 2)), np.zeros((nl, 2)),
                    np.zeros(nl), np.zeros(n if lock_capacity else 1, dtype=np.bool_), np.zeros(nl, dtype=np.bool_),
                    np.zeros(nl), np.zeros(nl, dtype=np.bool_)),
        rattle=Rattle(np.zeros((n, 2)), np.zeros(node2), np.zeros(node2), np.zeros(node2), np.zeros(n), np.zeros(n),
                      np.zeros(n1, dtype=np.bool_), np.zeros(n1, dtype=np.bool_), np.zeros(n)),
    )
