"""Evaluate a parsed formula of the paper in a model: sympy values for its symbols.

A :class:`Model` gives each quantity its value on either side of the shock (``+``, ``-``) or one
value for both (``None``).  ``\\jump{Q}`` evaluates Q on the ``+`` side minus the ``-`` side,
``\\add{Q}`` their sum; ``^\\pm``/``\\pm`` split a formula into its upper and lower readings.
Vectors are sympy column matrices; ``\\cdot`` between two vectors is their dot product.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from .latex import LatexError, Node, Statement, parse_expression, parse_statement
from .shock import dot

SIDES = ("+", "-")


class EvaluationError(ValueError):
    """A formula uses a quantity the model does not define, or mixes vectors and scalars."""


def is_vector(x) -> bool:
    return isinstance(x, sp.MatrixBase)


@dataclass
class Model:
    """Values of the paper's quantities in one setting (a shock, a folded chain, a peel front).

    ``values[(name, side)]`` is a sympy expression or column vector; a name with a side-free
    value (``side=None``) has it on both sides.  Derivatives of a named quantity are names too,
    as the parser writes them: ``d1_t(X)`` is the velocity, ``d1_s(X)`` the tangent,
    ``d1_t(s_0)`` the shock speed.  A derivative of anything else is taken with sympy with
    respect to ``variables['s']`` or ``variables['t']``.  ``calls[name]`` maps a field to a
    function of its argument (``\\sigma(s)``).
    """

    name: str
    values: dict = field(default_factory=dict)
    variables: dict = field(default_factory=dict)
    calls: dict = field(default_factory=dict)
    extra: dict = field(default_factory=dict)  # the model's own symbols and derived values, by name
    # extra["interval"]: the ends of a material interval about the shock, by name, and the side
    # each lies on ({"s_1": "-", "s_2": "+"}): integrals over it are taken as it shrinks

    def set(self, name: str, value, side: str | None = None) -> Model:
        self.values[(name, side)] = value
        return self

    def set_sides(self, name: str, plus, minus) -> Model:
        self.values[(name, "+")] = plus
        self.values[(name, "-")] = minus
        return self

    def lookup(self, name: str, side: str | None):
        if (name, side) in self.values:
            return self.values[(name, side)]
        if (name, None) in self.values:
            return self.values[(name, None)]
        if side is None and (name, "+") in self.values:
            raise EvaluationError(
                f"{name} differs across the shock; the formula uses it without a side or a bracket"
            )
        raise EvaluationError(f"the model {self.name!r} does not define {name!r}")

    def copy(self, name: str | None = None) -> Model:
        return Model(name or self.name, dict(self.values), dict(self.variables), dict(self.calls),
                     dict(self.extra))


class FreeModel(Model):
    """A model in which every scalar quantity is a free real symbol (one per side where the
    formula takes a side): for relations that hold whatever the symbols stand for, such as the
    arithmetic printed in a chain inside a definition."""

    def lookup(self, name: str, side: str | None):
        try:
            return super().lookup(name, side)
        except EvaluationError:
            suffix = {"+": "_p", "-": "_m"}.get(side, "")
            return self.values.setdefault((name, side), sp.Symbol(f"{name}{suffix}", real=True))


def _key(node: Node) -> tuple[str, str | None] | None:
    """The name a derivative's operand stands for, with its side mark, if it is a plain symbol."""
    if node.kind in ("sym", "vec"):
        return node.args[0], None
    if node.kind == "side" and node.args[0].kind in ("sym", "vec") and node.args[1] in SIDES:
        return node.args[0].args[0], node.args[1]
    if node.kind == "d":
        inner = _key(node.args[2])
        if inner is not None:
            return f"d{node.args[1]}_{node.args[0]}({inner[0]})", inner[1]
    return None


class _Evaluator:
    def __init__(self, model: Model, branch: int, lead):
        self.m, self.branch, self.lead = model, branch, lead
        self.index: dict[str, int] = {}

    def reading(self, mark: str) -> str:
        """The side a mark stands for: ``pm`` is + in the upper reading, ``mp`` the other."""
        if mark not in ("pm", "mp"):
            return mark
        return "+" if (self.branch > 0) == (mark == "pm") else "-"

    def variable(self, var: str):
        if var not in self.m.variables:
            raise EvaluationError(f"the model {self.m.name!r} has no variable {var} to differentiate by")
        return self.m.variables[var]

    def name(self, name: str) -> str:
        for j, k in self.index.items():
            if name.endswith(f"_{j}"):
                return name[: -len(j)] + str(k)
        return name

    def ev(self, node: Node, side: str | None):
        kind, a = node.kind, node.args
        if kind == "num":
            return a[0]
        if kind == "sym" and a[0] == "pi" and ("pi", None) not in self.m.values:
            return sp.pi
        if kind in ("sym", "vec"):
            return self.m.lookup(self.name(a[0]), side)
        if kind == "lead":
            if self.lead is None:
                raise EvaluationError("a continued line needs the leading member of its chain")
            return self.ev(self.lead, side)
        if kind == "paren":
            return self.ev(a[0], side)
        if kind == "side":
            mark = self.reading(a[1])
            if side is not None and side != mark:
                raise EvaluationError(f"side {mark} inside a bracket already on side {side}")
            return self.ev(a[0], mark)
        if kind in ("jump", "sumsides"):
            if side is not None:
                raise EvaluationError("a jump or sum of sides nested in another")
            plus, minus = self.ev(a[0], "+"), self.ev(a[0], "-")
            return plus - minus if kind == "jump" else plus + minus
        if kind == "norm":
            v = self.ev(a[0], side)
            return dot(v, v) if is_vector(v) else v * v
        if kind == "abs":
            v = self.ev(a[0], side)
            return sp.sqrt(dot(v, v)) if is_vector(v) else sp.Abs(v)
        if kind == "sum":
            total = None
            for sign, term in a:
                val = self.ev(term, side)
                s = -1 if self.reading(sign) == "-" else 1
                total = s * val if total is None else total + s * val
            return total
        if kind == "product":
            return self.product(a, side)
        if kind == "pow":
            base, expo = self.ev(a[0], side), self.ev(a[1], side)
            if is_vector(base):
                if expo != 2:
                    raise EvaluationError("a vector raised to a power other than 2")
                return dot(base, base)
            return base**expo
        if kind == "frac":
            num, den = self.ev(a[0], side), self.ev(a[1], side)
            if is_vector(den):
                raise EvaluationError("division by a vector")
            return num / den
        if kind == "sqrt":
            return sp.sqrt(self.ev(a[0], side))
        if kind == "func":
            return getattr(sp, a[0])(self.ev(a[1], side))
        if kind == "d":
            var, order, operand = a
            if operand.kind == "side":  # fix the reading of a +- mark before naming the operand
                operand = Node("side", (operand.args[0], self.reading(operand.args[1])))
                node = Node("d", (var, order, operand))
            key = _key(node)
            if key is not None:
                name, own_side = key
                if own_side is not None and side is not None and own_side != side:
                    raise EvaluationError(f"side {own_side} inside a bracket on side {side}")
                try:
                    return self.m.lookup(self.name(name), own_side or side)
                except EvaluationError:
                    if var not in self.m.variables:
                        raise
            x = self.variable(var)
            val = self.ev(operand, side)
            return val.diff(x, order) if is_vector(val) else sp.diff(val, x, order)
        if kind == "ddt":
            if a[0].kind == "integral":
                return self.interval_rate(a[0], side)
            return sp.diff(self.ev(a[0], side), self.variable("t"))
        if kind == "integral":
            raise EvaluationError("an integral outside d/dt of a material interval")
        if kind == "evalbar":
            body, lo, hi = a
            return self.at_end(body, hi, side) - self.at_end(body, lo, side)
        if kind == "call":
            field_name = a[0].args[0]
            if field_name not in self.m.calls:
                raise EvaluationError(f"the model {self.m.name!r} has no field {field_name}(.)")
            return self.m.calls[field_name](self.ev(a[1], side), side)
        if kind == "sumover":
            j, lo, hi, body = a
            lo_v, hi_v = self.ev(lo, side), self.ev(hi, side)
            total = 0
            for k in range(int(lo_v), int(hi_v) + 1):
                self.index[j] = k
                total = total + self.ev(body, side)
            del self.index[j]
            return total
        raise EvaluationError(f"cannot evaluate a {kind} node")

    def end_side(self, node: Node) -> str:
        """The side of the shock that an end of the model's material interval lies on."""
        ends = self.m.extra.get("interval")
        if ends is None:
            raise EvaluationError(f"the model {self.m.name!r} has no material interval about the shock")
        if node.kind != "sym" or node.args[0] not in ends:
            raise EvaluationError(f"{node!r} is not an end of the material interval {sorted(ends)}")
        return ends[node.args[0]]

    def at_end(self, body: Node, end: Node, side):
        if side is not None:
            raise EvaluationError("an evaluation at an end of the interval inside a bracket")
        return self.ev(body, self.end_side(end))

    def interval_rate(self, node: Node, side):
        """d/dt of the integral of Q over a material interval [s_1, s_2] about the shock, in the
        limit as the interval shrinks onto it: by Leibniz's rule, -s0' [[Q]] (the integrals of
        d_t Q vanish with the interval's length)."""
        lo, hi, var, body = node.args
        if var != "s":
            raise EvaluationError(f"an integral over a material interval in d{var}, not ds")
        sdot = self.m.lookup("d1_t(s_0)", None)
        return -sdot * (self.at_end(body, hi, side) - self.at_end(body, lo, side))

    def product(self, factors, side):
        acc, dot_pending = None, False
        for op, f in factors:
            val = self.ev(f, side)
            if acc is None:
                acc = val
                continue
            if op == "div":
                if is_vector(val):
                    raise EvaluationError("division by a vector")
                acc = acc / val
                continue
            if is_vector(acc) and is_vector(val):
                if not (op == "cdot" or dot_pending):
                    raise EvaluationError("two vectors side by side without \\cdot")
                acc, dot_pending = dot(acc, val), False
                continue
            if op == "cdot" and (is_vector(acc) or is_vector(val)):
                dot_pending = True  # a scalar between the two vectors of a dot product
            acc = acc * val if not is_vector(val) or is_vector(acc) else val * acc
        if dot_pending:
            raise EvaluationError("\\cdot between a vector and a scalar")
        return acc


def _has_pm(node) -> bool:
    if isinstance(node, Node):
        if node.kind == "side" and node.args[1] in ("pm", "mp"):
            return True
        if node.kind == "sum" and any(s in ("pm", "mp") for s, _ in node.args):
            return True
        return any(_has_pm(x) for x in node.args)
    if isinstance(node, tuple):
        return any(_has_pm(x) for x in node)
    return False


@dataclass
class Relation:
    """One relation of a formula, evaluated: ``left op right``, in one reading of ``\\pm``."""

    left: object
    op: str
    right: object
    branch: int

    @property
    def residual(self):
        left, right = self.left, self.right
        if is_vector(left) != is_vector(right):
            vec, other = (left, right) if is_vector(left) else (right, left)
            if other != 0:
                raise EvaluationError("a vector related to a nonzero scalar")
            zero = sp.zeros(*vec.shape)
            left, right = (left, zero) if is_vector(left) else (zero, right)
        return left - right


def evaluate(statement: Statement, model: Model, lead: str = "") -> list[Relation]:
    """Each relation of the statement (each link of a chain, each reading of ``\\pm``)."""
    lead_node = parse_expression(lead, "lead") if lead else None
    branches = (1, -1) if any(_has_pm(m) for m in statement.members) else (1,)
    out = []
    for b in branches:
        ev = _Evaluator(model, b, lead_node)
        vals = [ev.ev(m, None) for m in statement.members]
        for i, op in enumerate(statement.relations):
            out.append(Relation(vals[i], op, vals[i + 1], b))
    return out


def formula(tex: str, model: Model, label: str = "formula", lead: str = "") -> list[Relation]:
    """Parse ``tex`` and evaluate it in ``model``."""
    return evaluate(parse_statement(tex, label), model, lead)


def value(tex: str, model: Model, label: str = "expression"):
    """The value of an expression (not a relation) in ``model``."""
    return _Evaluator(model, 1, None).ev(parse_expression(tex, label), None)


__all__ = ["EvaluationError", "FreeModel", "LatexError", "Model", "Relation", "dot", "evaluate", "formula", "value"]
