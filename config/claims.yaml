# The claims of the paper that the status page gives a verdict on (replicate.reporting.status reads this file).
# Each claim: id; section of the paper; statement (the paper's claim, MyST: formulas in $...$ with the
# book's macros); paper (where it is stated, equation labels in {eq}-free text); source: where its entry
# is read, in the source syntax of config/expected_results.yaml (compact: file#path.to.key), one entry or a
# list of entries (a claim measured by several scenes).  An entry is the `claims` block a scene's summary
# writes (replicate.reporting.claims): measured values, thresholds by config key, call, control, inputs.
# A claim read from several entries is reproduced if every entry is, not reproduced if none is
# reproduced or partly, else partly.  For the audit's claims, labels (records of the audit) or
# sections (all records of those sections) say which records the claim reads; the audit_mutations
# rule writes their entries.  The lowest acceptable verdict of each claim is in expected_results.yaml.
# kind (optional, default reproduction): identity for a relation evaluated numerically on a grid that
# holds by construction (it cannot fail on the paper's cases; its control plants a sign error); the status
# page labels it an identity verified numerically, not a reproduction.
claims:
- id: jump-conditions
  section: II
  statement: The kinematic and momentum/energy jump conditions and their sum-jump forms follow from the balances across a moving shock.
  paper: eqs. 1-12 (position_compatibility ... momentum_jump_basis)
  sections: [governing]
  source: symbolic/mutations.json#claims.jump-conditions
- id: invariant-energy
  section: III
  statement: >-
    The translation-invariant energy injection $E$ and its forms, including
    $E = \tfrac14 \partial_t s_0 \jump{\sigma}|\jump{\partial_s\bX}|^2$ and the relation to Virga's dissipation.
  paper: eqs. 13-29
  sections: [invariance]
  source: symbolic/mutations.json#claims.invariant-energy
- id: compatibility
  section: IV
  statement: >-
    Momentum and energy supplies obey $E|\add{\partial_s\bX}|^2$
    $= -\tfrac12 \partial_t s_0\, (\bP\cdot\add{\partial_s\bX})\,|\jump{\partial_s\bX}|^2$.
  paper: compatibility_relation (eq. 30)
  labels: [compatibility_relation, "prose:P_orthogonal_without_energy"]
  source: symbolic/mutations.json#claims.compatibility
- id: conserving
  section: V
  statement: >-
    $E = 0$ requires continuous tension or tangents; $\jump{\sigma} = 0$ is equivalent to
    $\bP\cdot\add{\partial_s\bX} = 0$; kinks with $\bP = 0$ are lariats.
  paper: eqs. 31-35
  labels: [jump_sigma_zero, momentum_projection_zero, "prose:jump_sigma_iff_projection", "prose:lariat"]
  source: symbolic/mutations.json#claims.conserving
- id: kinematics
  section: VI
  statement: >-
    Impact: $T_1 = T_2 + V$, $\partial_t s_0 = -T_1$; pick-up: $T_2 = T_1 + V$, $\partial_t s_0 = -T_2$
    (and, in the kink-criterion paragraph, $\partial_t s_0 = -T_2$ for impact).
  paper: velocity_constraint, shock_speed
  labels: ["prose:impact_kinematics", "prose:pickup_kinematics", "prose:impact_speed_in_kink_criterion"]
  source: symbolic/mutations.json#claims.kinematics
- id: asymmetry
  section: VI
  statement: On a smooth plane a kink is always admissible at impact and never at pick-up unless $\bP$ vanishes.
  paper: compatibility_inequality (eq. 36), Figs. 3b and 4b
  labels: [compatibility_inequality, "prose:impact_always_admissible", "prose:pickup_never_admissible",
           "prose:smooth_contact_no_force"]
  source: symbolic/mutations.json#claims.asymmetry
- id: admissibility-maps
  section: VI
  statement: Admissibility diagrams and maps over tangent angles and speeds.
  paper: Figs. 3b, 4b
  kind: identity
  source: admissibility/checks.json#claims.admissibility-maps
- id: catenary
  section: VI
  statement: >-
    Steady axially moving catenary: $\sigma = \mu T^2 - \bg\cdot\uvc{n}/\kappa < \mu T^2$ on an arch.
  paper: prose of section VI
  labels: ["prose:steady_catenary_tension", "prose:catenary_arch_sub_wave_speed"]
  source: symbolic/mutations.json#claims.catenary
- id: kink-criterion
  section: VI
  statement: A kink forms at impact iff $|\partial_t s_0| > \sqrt{\sigma^-/\mu}$.
  paper: projection_momentum (eq. 37)
  labels: [projection_momentum, "prose:kink_criterion"]
  source: symbolic/mutations.json#claims.kink-criterion
- id: kink-criterion-arches
  section: VI
  statement: >-
    The criterion always holds for a steady concave-down catenary arch, but need not hold for transient
    configurations.
  paper: prose of section VI
  kind: identity
  source: admissibility/checks.json#claims.kink-criterion-arches
- id: clausius-duhem
  section: A
  statement: $E \le 0$ follows from the Clausius-Duhem inequality.
  paper: eqs. A1-A3
  sections: [clausius_duhem]
  source: symbolic/mutations.json#claims.clausius-duhem
- id: folded-chain-virga
  section: B
  statement: Fold tensions, shock equation and support force agree with Virga (2015) eqs. 6.6-6.7.
  paper: eqs. B1-B7
  labels: [falling_chain_sigma, shock_governing_equation, falling_chain_dynamic_weight]
  source: symbolic/mutations.json#claims.folded-chain-virga
- id: calkin-march
  section: B
  statement: $f = 0$ conserves energy and reproduces Calkin & March (1989), $v^2 = g x (2l - x)/(l - x)$.
  paper: shock_governing_equation at $f = 0$
  source: folded_chain/claims.json#claims.calkin-march
- id: free-fall
  section: B
  statement: $f = 1$ is free fall, $x = g t^2/2$, with support force $\mu g (l + 3x)/2$.
  paper: shock_governing_equation at $f = 1$
  source: folded_chain/claims.json#claims.free-fall
- id: fall-time
  section: B
  statement: The fold's motion and the fall time for every $f$ in $[0, 1]$.
  paper: shock_governing_equation (eq. B6)
  source: folded_chain/claims.json#claims.fall-time
- id: energy-balance
  section: B
  statement: The energy lost is that dissipated at the fold, $\mathrm{d}(KE + PE)/\mathrm{d}t = E$.
  paper: energy_prescription_1 (eq. B2)
  source: folded_chain/claims.json#claims.energy-balance
- id: rivlin-kendall
  section: C
  statement: The quasi-static inextensible limit recovers Rivlin-Kendall, $\Gamma = (F/b)(1 - \cos\theta)$.
  paper: kendall_comparison_equation (eq. C4)
  labels: [kendall_comparison_equation, "prose:peel_force_with_inertia"]
  source: symbolic/mutations.json#claims.rivlin-kendall
- id: peeling-numerics
  section: C
  statement: Peel force with inertia and elasticity, limits and extremes.
  paper: appendix C
  source: peeling/checks.json#claims.peeling-numerics
- id: pile-kinematics
  section: D
  statement: >-
    Textbook models of a string pulled from a pile beg the question of the kinematics: they violate
    velocity compatibility.
  paper: prose of appendix D
  labels: ["prose:heap_textbook_lift"]
  source: symbolic/mutations.json#claims.pile-kinematics
- id: bubble-blade-pickup
  section: VI
  statement: A blade at the pick-up point can sustain a pick-up kink (the chain bubble, Fig. 5 (b)-(c)).
  paper: Fig. 5; prose of section VI
  source: bubble/summary.json#claims.bubble-blade-pickup
- id: bubble-free-pickup
  section: VI
  statement: >-
    Once the blade is retracted, the pick-up point becomes smooth ("gravity will be balanced by an
    acceleration that will smooth the kink"): tested on the ideal chain, its turn read from the tangent
    profile at every withdrawal time and N.
  paper: Fig. 5; prose of section VI
  source: bubble/withdrawal.json#claims.bubble-free-pickup
- id: bubble-free-pickup-stiff
  section: VI
  statement: >-
    The paper's chain "immediately" becomes smooth at pick-up: tested on chains that have what a ball chain
    has and the ideal string lacks, a bending stiffness between links or joints that lock.
  paper: Fig. 5; prose of section VI
  source: bubble/withdrawal.json#claims.bubble-free-pickup-stiff
- id: bubble-impact
  section: VI
  statement: Later, the impact point undergoes a transition from smooth to kinked (Fig. 5 (e)-(f)).
  paper: Fig. 5; prose of section VI
  source: impact/summary.json#claims.bubble-impact
- id: impact-force
  section: VI
  statement: >-
    At a kinked impact the surface's reaction is
    $\bP\cdot\uvc{N} = -(\sigma^- - \mu \partial_t s_0^2)\sin\theta$.
  paper: projection_momentum (eq. 37)
  source: impact/summary.json#claims.impact-force
- id: lowering-threshold
  section: VI
  statement: >-
    A kink forms at impact iff $|\partial_t s_0| > \sqrt{\sigma^-/\mu}$: a line lowered onto a floor from
    rest touches down with a kink (a floor reaction) only where the criterion holds, above a lowering speed
    that does not depend on how the run starts. (The threshold $\tfrac{\sqrt3}{2}\sqrt{g h}$ at $a/h = 1$
    is this project's quasi-static estimate; the paper gives no lowering threshold. The runs' threshold is the
    lock onset, the speed from which the touchdown sits just under the criterion.)
  paper: projection_momentum; the kink criterion
  source: lowering/threshold_summary.json#claims.lowering-threshold
- id: vibrated-touchdown
  section: VI
  statement: >-
    A vibrated pendant chain kinks at touchdown during sufficiently rapid downward motion and picks up
    smoothly during upward motion (Gobat & Grosenbaugh's observation). Tested on a taut line
    ($A\omega^2 < g$) swept over the forcing: a run kinks if enough of its taut laying records carry a
    floor reaction with $|\partial_t s_0| > \sqrt{\sigma^-/\mu}$ (slack records apart, never a kink), and a
    threshold in the fairlead's speed $A\omega$ is found if some runs kink and slower ones do not; the
    pick-up is smooth if its turn width converges in $N$. Control: $A\omega^2 > g$, the width read at its
    slack landing.
  paper: prose of section VI; the kink criterion of projection_momentum
  source: vibration/sweep.json#claims.vibrated-touchdown
