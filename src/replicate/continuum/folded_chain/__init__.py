"""The falling folded chain of appendix B, solved exactly for every dissipation parameter f.

A chain of length l is pinned at s = 0 and released from rest folded at s0 = l/2.  With the
jump prescription `jump_prescription`, the fold's material position obeys
`shock_governing_equation`; for s0' >= 0 and the falling length y = l - s0,

    s0'' = g/2 + (1 - f) s0'^2 / (2 y),

whose first integral from rest at y0 = l/2 is (audit record ``prose:folded_first_integral``)

    u^2 = s0'^2 = g (y0^(2-f) y^(f-1) - y) / (2 - f).

With q = (y/y0)^(2-f), the time to reach y is an incomplete Beta function,

    t(y) = sqrt(y0 / (g (2 - f))) B(a, 1/2) I_{1-q}(1/2, a),   a = (3 - f) / (2 (2 - f)),

so the fall time is T = sqrt(y0/(g(2-f))) B(a, 1/2): for f = 1 free fall, sqrt(2 l/g); for f = 0
Calkin & March's energy-conserving fall.  Everything is computed in units l = g = mu = 1 and
scaled on output; the time to the end, 1 - t/T, is kept separately so that the last stretch
of the fall (where for f < 1 the speed diverges like y^((f-1)/2)) is resolved to full precision.

Routes (the ``route`` argument of :func:`solve`):

``first-integral``       the closed form above, inverted for uniform output times by
                         ``scipy.special.betaincinv`` plus Newton polish (default);
``ivp:<METHOD>``         ``solve_ivp`` in t for (y, u, W) until y = y_min;
``regularized:<METHOD>`` ``solve_ivp`` in t until y = y0/2, then in lambda = ln(y0/y) for
                         (w = u^2 y^(1-f), t, W), which is regular at the end of the fall.
"""

from replicate.continuum.folded_chain.closed_form import (
    SCALE_RANGE,
    UNITS,
    Y0,
    Y_FLOOR,
    FoldedChainError,
    FoldedChainResult,
    beta_parameter,
    check_f,
    exact_at_falling_length,
    fall_time_beta_mp,
    fall_time_exact,
    output_falling_lengths,
)
from replicate.continuum.folded_chain.independent import (
    calkin_march_error,
    elapsed_time_quadrature,
    fall_time_quadrature,
    free_fall_error,
    history_error,
    speed_first_integral,
)
from replicate.continuum.folded_chain.routes import IVP_METHODS, IVP_Y_STOP, ROUTES, solve

__all__ = [
    "IVP_METHODS",
    "IVP_Y_STOP",
    "ROUTES",
    "SCALE_RANGE",
    "UNITS",
    "Y0",
    "Y_FLOOR",
    "FoldedChainError",
    "FoldedChainResult",
    "beta_parameter",
    "calkin_march_error",
    "check_f",
    "elapsed_time_quadrature",
    "exact_at_falling_length",
    "fall_time_beta_mp",
    "fall_time_exact",
    "fall_time_quadrature",
    "free_fall_error",
    "history_error",
    "output_falling_lengths",
    "solve",
    "speed_first_integral",
]
