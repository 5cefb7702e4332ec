"""A parser for the paper's mathematical notation, from LaTeX to a small syntax tree.

It reads what the paper writes: its macros ``\\jump`` (the jump [[Q]] = Q+ - Q-), ``\\add`` (the
sum {Q} = Q+ + Q-), ``\\norm`` (Q.Q), the bold vectors ``\\bX``, ``\\bP``, ``{\\bf g}``, ...,
``\\uvc``, the derivatives ``\\partial_s``, ``\\partial_t``, ``\\partial^2_t``, ``\\frac``,
``\\tfrac``, ``\\sqrt``, ``|...|``, ``\\cdot``, the relations ``=``, ``\\le``, ``\\ge``, ``\\ne``,
``<``, ``>`` (chained), integrals ``\\int_{a}^{b} ds`` and evaluation bars
``\\left. Q \\right|_{a}^{b}``, side marks ``^\\pm``, ``^+``, ``^-``, the signs ``\\pm``, ``\\mp``, and
trailing ``\\text{if}``/``\\text{for}`` conditions and ``\\mathrm{or}``.

The tree is evaluated by :mod:`replicate.symbolic.evaluate`.  A construct outside this notation
raises :class:`LatexError`, which names the token and where it stands.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import sympy as sp


class LatexError(ValueError):
    """The parser met a construct it does not read."""


_TOKEN = re.compile(
    r"\\left\.|\\right\||\\[A-Za-z]+|\\[,;:!{}|]|\\\\|[A-Za-z]|\d+(?:\.\d+)?|[{}()\[\]^_+\-=<>|,./'&]|\s+|."
)
_SKIP = {"\\,", "\\;", "\\:", "\\!", "\\quad", "\\qquad", "\\left", "\\right", "\\big", "\\Big",
         "\\bigg", "\\Bigg", "&", "\\displaystyle"}
_GREEK = {"alpha", "beta", "gamma", "delta", "epsilon", "varepsilon", "zeta", "eta", "theta",
          "kappa", "lambda", "mu", "nu", "xi", "pi", "rho", "sigma", "tau", "phi", "varphi", "chi",
          "psi", "omega", "Gamma", "Delta", "Theta", "Lambda", "Phi", "Psi", "Omega"}
# the paper's bold macros (and {\bf x}): vectors
_BOLD = {"\\bX": "X", "\\bP": "P", "\\bF": "F", "\\bv": "v", "\\bA": "A", "\\bB": "B", "\\bg": "g",
         "\\bI": "I"}
# signs and side marks, as the tree writes them: "+", "-", "pm" (upper +), "mp" (upper -)
_MARKS = {"+": "+", "-": "-", "\\pm": "pm", "\\mp": "mp"}
_RELATIONS = {"=": "=", "\\equiv": "=", "\\le": "<=", "\\leq": "<=", "\\ge": ">=", "\\geq": ">=", "\\ne": "!=",
              "\\neq": "!=", "<": "<", ">": ">"}


@dataclass(frozen=True)
class Node:
    """A node of the syntax tree: ``kind`` and its children or data in ``args``."""

    kind: str
    args: tuple = ()

    def __repr__(self) -> str:  # compact, for error messages and tests
        return f"{self.kind}{self.args!r}"


@dataclass
class Statement:
    """A chain of relations ``e0 op1 e1 op2 e2 ...``, an optional condition, an ``or`` mark."""

    members: list[Node]
    relations: list[str]
    condition: Statement | None = None
    disjunct: bool = False


def tokenize(tex: str) -> list[str]:
    out = []
    for m in _TOKEN.finditer(tex):
        tok = m.group(0)
        if tok.isspace() or tok in _SKIP:
            continue
        out.append(tok)
    return out


class _Parser:
    def __init__(self, tex: str, label: str):
        self.tex, self.label = tex, label
        self.toks = tokenize(tex)
        self.i = 0

    # -- token helpers -------------------------------------------------------------------------
    def error(self, what: str) -> LatexError:
        near = " ".join(self.toks[max(0, self.i - 3) : self.i + 3])
        tok = self.toks[self.i] if self.i < len(self.toks) else "end of formula"
        return LatexError(f"{self.label}: {what} at token {tok!r} (near '{near}') in {self.tex!r}")

    def peek(self, k: int = 0):
        j = self.i + k
        return self.toks[j] if j < len(self.toks) else None

    def take(self, expected: str | None = None) -> str:
        tok = self.peek()
        if tok is None or (expected is not None and tok != expected):
            raise self.error(f"expected {expected!r}" if expected else "unexpected end")
        self.i += 1
        return tok

    def group(self) -> list[str]:
        """The raw tokens of a brace group ``{...}`` (or a single token)."""
        if self.peek() != "{":
            return [self.take()]
        self.take("{")
        depth, start = 1, self.i
        while depth:
            tok = self.take()
            depth += tok == "{"
            depth -= tok == "}"
        return self.toks[start : self.i - 1]

    def sub_parse(self, toks: list[str]) -> Node:
        p = _Parser("", self.label)
        p.tex, p.toks = self.tex, toks
        node = p.expression()
        if p.peek() is not None:
            raise p.error("unexpected token")
        return node

    def brace_expression(self) -> Node:
        return self.sub_parse(self.group())

    # -- grammar ---------------------------------------------------------------------------------
    def statement(self) -> Statement:
        members, relations = [], []
        if self.peek() in _RELATIONS:  # a continued line of an align: the caller supplies the lead
            members.append(Node("lead"))
        else:
            members.append(self.expression())
        while self.peek() in _RELATIONS:
            relations.append(_RELATIONS[self.take()])
            members.append(self.expression())
        if not relations:
            raise self.error("no relation (=, \\le, ...) in the formula")
        st = Statement(members, relations)
        self.skip_punct()
        if self.peek() == "\\text":
            self.take()
            word = "".join(self.group())
            if word not in ("if", "for"):
                raise self.error(f"unknown connective \\text{{{word}}}")
            st.condition = self.statement()
            # a trailing "or" closes the whole statement, not its condition
            st.disjunct, st.condition.disjunct = st.condition.disjunct, False
        self.skip_punct()
        if self.peek() == "\\mathrm" and self.toks[self.i + 1 : self.i + 4] == ["{", "o", "r"]:
            self.take()
            self.group()
            st.disjunct = True
        if self.peek() is not None:
            raise self.error("unexpected token after the relation")
        return st

    def skip_punct(self):
        while self.peek() in (",", "."):
            self.take()

    def expression(self) -> Node:
        terms = []
        sign = "+"
        if self.peek() in _MARKS:
            sign = _MARKS[self.take()]
        terms.append((sign, self.term()))
        while self.peek() in _MARKS:
            sign = _MARKS[self.take()]
            terms.append((sign, self.term()))
        if len(terms) == 1 and terms[0][0] == "+":
            return terms[0][1]
        return Node("sum", tuple(terms))

    def term(self) -> Node:
        factors = [("jux", self.factor())]
        in_denominator = False  # F/bd is F/(b d): after a slash, juxtaposed factors divide
        while True:
            tok = self.peek()
            if tok == "\\cdot":
                self.take()
                in_denominator = False
                factors.append(("cdot", self.factor()))
            elif tok == "/":
                self.take()
                in_denominator = True
                factors.append(("div", self.factor()))
            elif tok is not None and self.starts_factor(tok):
                factors.append(("div" if in_denominator else "jux", self.factor()))
            else:
                break
        return factors[0][1] if len(factors) == 1 else Node("product", tuple(factors))

    def starts_factor(self, tok: str) -> bool:
        return not (tok in _RELATIONS or tok in _MARKS
                    or tok in (")", "]", "}", ",", ".", "\\cdot", "/", "\\text", "\\mathrm", "^", "_", "\\right|"))

    def factor(self) -> Node:
        node = self.atom()
        while self.peek() == "^":
            self.take()
            sup = self.group()
            if len(sup) == 1 and sup[0] in _MARKS:
                node = Node("side", (node, _MARKS[sup[0]]))
            else:
                node = Node("pow", (node, self.sub_parse(sup)))
        return node

    def name_suffix(self, base: str) -> str:
        """Subscripts become part of a name: s_0, T_1, v_{com}, m_j."""
        if self.peek() == "_":
            self.take()
            sub = "".join(t.lstrip("\\") for t in self.group())
            base = f"{base}_{sub}"
        return base

    def side_mark(self, node: Node) -> Node:
        """A side mark ``^\\pm``, ``^{+}``, ... after ``node``; a power is left for :meth:`factor`."""
        if self.peek() != "^":
            return node
        start = self.i
        self.take()
        sup = self.group()
        if len(sup) == 1 and sup[0] in _MARKS:
            return Node("side", (node, _MARKS[sup[0]]))
        self.i = start
        return node

    def operand(self) -> Node:
        """What a derivative acts on: an atom with its subscripts and side mark, not its powers."""
        if self.peek() == "(":
            return self.atom()
        node = self.atom(allow_call=False)
        return self.side_mark(node)

    def atom(self, allow_call: bool = True) -> Node:
        tok = self.peek()
        if tok is None:
            raise self.error("unexpected end of formula")
        if re.fullmatch(r"\d+(\.\d+)?", tok):
            self.take()
            return Node("num", (sp.Rational(tok),))
        if tok in ("(", "["):
            self.take()
            inner = self.expression()
            self.take(")" if tok == "(" else "]")
            return Node("paren", (inner,))
        if tok == "{":
            toks = self.group()
            if toks and toks[0] == "\\bf":
                name = "".join(t.lstrip("\\") for t in toks[1:])
                return self.maybe_call(Node("vec", (self.name_suffix(name),)), allow_call)
            return Node("paren", (self.sub_parse(toks),))
        if tok == "|":
            self.take()
            start = self.i
            depth = 0
            while True:
                t = self.peek()
                if t is None:
                    raise self.error("unclosed |")
                if t == "|" and depth == 0:
                    break
                depth += t in ("{", "(")
                depth -= t in ("}", ")")
                self.i += 1
            inner = self.toks[start : self.i]
            self.take("|")
            return Node("abs", (self.sub_parse(inner),))
        if tok in ("\\frac", "\\tfrac", "\\dfrac"):
            self.take()
            num_t = self.group()
            den_t = self.group()
            if num_t == ["d"] and den_t == ["d", "t"]:
                return Node("ddt", (self.factor(),))
            return Node("frac", (self.sub_parse(num_t), self.sub_parse(den_t)))
        if tok == "\\sqrt":
            self.take()
            return Node("sqrt", (self.brace_expression(),))
        if tok in ("\\jump", "\\add", "\\norm"):
            self.take()
            kind = {"\\jump": "jump", "\\add": "sumsides", "\\norm": "norm"}[tok]
            return self.side_mark(Node(kind, (self.brace_expression(),)))
        if tok in ("\\sin", "\\cos", "\\tan"):
            self.take()
            return Node("func", (tok[1:], self.factor()))
        if tok == "\\partial":
            self.take()
            order, var = 1, None
            while self.peek() in ("_", "^"):
                mark = self.take()
                val = "".join(self.group())
                if mark == "_":
                    var = val
                else:
                    order = int(val)
            if var not in ("s", "t"):
                raise self.error("a derivative \\partial needs the subscript s or t")
            return Node("d", (var, order, self.operand()))
        if tok == "\\dot":
            self.take()
            inner = self.sub_parse(self.group())
            return Node("d", ("t", 1, inner))
        if tok in _BOLD:
            self.take()
            return self.maybe_call(Node("vec", (self.name_suffix(_BOLD[tok]),)), allow_call)
        if tok == "\\uvc":
            self.take()
            name = "".join(t.lstrip("\\") for t in self.group())
            return Node("vec", (f"hat_{name}",))
        if tok in ("\\tilde", "\\mathcal", "\\hat"):
            self.take()
            inner = "".join(t.lstrip("\\") for t in self.group())
            prefix = {"\\tilde": "tilde_", "\\mathcal": "cal_", "\\hat": "hat_"}[tok]
            return self.maybe_call(Node("sym", (self.name_suffix(prefix + inner),)), allow_call)
        if tok == "\\Delta":
            self.take()
            inner = self.atom(allow_call=False)
            if inner.kind not in ("sym", "vec"):
                raise self.error("\\Delta must precede a symbol")
            return Node(inner.kind, ("Delta_" + inner.args[0],))
        if tok == "\\int":  # int_{a}^{b} ds Q: the integral runs over the rest of the expression
            self.take()
            self.take("_")
            lower = self.group()
            self.take("^")
            upper = self.group()
            if self.peek() != "d" or self.peek(1) not in ("s", "t"):
                raise self.error("an integral needs its measure ds or dt after the limits")
            self.take()
            var = self.take()
            return Node("integral", (self.sub_parse(lower), self.sub_parse(upper), var, self.expression()))
        if tok == "\\left.":  # \left. Q \right|_{a}^{b}: Q evaluated between two points
            self.take()
            body = self.expression()
            self.take("\\right|")
            self.take("_")
            lower = self.group()
            self.take("^")
            upper = self.group()
            return Node("evalbar", (body, self.sub_parse(lower), self.sub_parse(upper)))
        if tok == "\\sum":
            self.take()
            self.take("_")
            lower = self.group()
            self.take("^")
            upper = self.group()
            if len(lower) < 3 or lower[1] != "=":
                raise self.error("\\sum needs a lower limit j=...")
            body = self.expression()  # the sum runs over the rest of the expression
            return Node("sumover", (lower[0], self.sub_parse(lower[2:]), self.sub_parse(upper), body))
        if tok.startswith("\\") and tok[1:] in _GREEK:
            self.take()
            name = {"varepsilon": "epsilon", "varphi": "phi"}.get(tok[1:], tok[1:])
            return self.maybe_call(Node("sym", (self.name_suffix(name),)), allow_call)
        if re.fullmatch(r"[A-Za-z]", tok):
            self.take()
            return self.maybe_call(Node("sym", (self.name_suffix(tok),)), allow_call)
        raise self.error("unknown construct")

    def maybe_call(self, node: Node, allow_call: bool) -> Node:
        """``\\sigma(s)``, ``s_0(t)``: a field evaluated at a point (no product with a bracket)."""
        if (allow_call and self.peek() == "(" and node.args[0] in _CALLABLE and self.peek(2) == ")"
                and re.fullmatch(r"[A-Za-z]|\d+", self.peek(1) or "")):
            self.take("(")
            arg = self.expression()
            self.take(")")
            return Node("call", (node, arg))
        return self.side_mark(node)


# names that the paper applies to a one-symbol argument, sigma(s), sigma(0) and s_0(t); with a
# longer argument, a bracket multiplies: sigma(q.q - 1)
_CALLABLE = {"sigma", "s_0"}


def parse_statement(tex: str, label: str = "formula") -> Statement:
    """Parse a relation (a chain, with an optional condition and ``or``) of the paper."""
    return _Parser(tex, label).statement()


def parse_expression(tex: str, label: str = "formula") -> Node:
    p = _Parser(tex, label)
    node = p.expression()
    if p.peek() is not None:
        raise p.error("unexpected token")
    return node
