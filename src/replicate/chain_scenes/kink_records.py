"""The kink criterion of ``projection_momentum`` decided record by record.

At a contact point of a chain with a floor the paper's projected momentum balance
(``projection_momentum``) gives the floor's concentrated reaction
P.N = -(sigma- - mu ds0/dt^2) sin(theta): a kink (theta != 0) with the floor pushing (P.N > 0)
needs |ds0/dt| > sqrt(sigma-/mu), i.e. a criterion c = |ds0/dt| / sqrt(sigma-/mu) above 1.

:func:`tally` counts, over the records of one or many runs, how often a concentrated reaction
appears with the criterion above and below 1.  A record whose airborne side is slack (sigma- at
or below ``slack_tension``: there is no wave speed to compare with) is counted apart and never as
a kink, and so is a record without a contact (criterion NaN).
"""

from __future__ import annotations

import numpy as np

from replicate.infra.validate import numbers, positive


class KinkRecordError(ValueError):
    """Arrays of unequal shapes, or a threshold that is not a positive number."""


def _arrays(**named) -> dict[str, np.ndarray]:
    out = {k: numbers(k, v, KinkRecordError).ravel() for k, v in named.items()}
    sizes = {k: a.size for k, a in out.items()}
    if len(set(sizes.values())) > 1:
        raise KinkRecordError(f"the per-record arrays must have one length each, got {sizes}")
    return out


def tally(reaction, criterion, sigma, reaction_min: float, slack_tension: float) -> dict:
    """Records classified by (criterion above or below 1) x (reaction above ``reaction_min`` or not).

    ``reaction``: P.N per record (mu g a units); ``criterion``: |ds0/dt|/sqrt(sigma-/mu);
    ``sigma``: sigma- per record.  Returns the counts (``above_with_reaction``,
    ``above_without_reaction``, ``below_with_reaction``, ``below_without_reaction``, ``slack``,
    ``no_contact``, ``taut``) and ``agreement``: the fraction of taut records where a reaction
    appears exactly when the criterion exceeds 1 (None when no record is taut).
    """
    a = _arrays(reaction=reaction, criterion=criterion, sigma=sigma)
    reaction_min = positive("reaction_min", reaction_min, KinkRecordError)
    slack_tension = positive("slack_tension", slack_tension, KinkRecordError)
    contact = np.isfinite(a["reaction"]) & ~np.isnan(a["criterion"]) & np.isfinite(a["sigma"])
    slack = contact & (a["sigma"] <= slack_tension)
    taut = contact & ~slack & np.isfinite(a["criterion"])
    above = taut & (a["criterion"] > 1.0)
    below = taut & ~above
    pushed = np.abs(np.where(contact, a["reaction"], 0.0)) > reaction_min
    counts = {
        "above_with_reaction": int(np.sum(above & pushed)),
        "above_without_reaction": int(np.sum(above & ~pushed)),
        "below_with_reaction": int(np.sum(below & pushed)),
        "below_without_reaction": int(np.sum(below & ~pushed)),
        "slack": int(np.sum(slack)),
        "no_contact": int(np.sum(~contact)),
        "taut": int(np.sum(taut)),
    }
    agree = counts["above_with_reaction"] + counts["below_without_reaction"]
    counts["agreement"] = agree / counts["taut"] if counts["taut"] else None
    counts["reaction_min"] = reaction_min
    counts["slack_tension"] = slack_tension
    return counts
