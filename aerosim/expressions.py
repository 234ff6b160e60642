"""Arithmetic on a log's columns, for a channel-map entry such as ``thrust_n = { expr = "FN_L + FN_R" }``.

A data system often records a channel the model needs in pieces (one thrust column per engine, a
pressure as two words). An expression combines columns with ``+ - * / **``, numbers, parentheses
and the functions of :data:`FUNCTIONS`; a column whose name is not an identifier is written in
backticks (```FN-L` + `FN-R```). Nothing else is evaluated: the expression is parsed with
:mod:`ast` and only those nodes are walked, so a map file cannot run code.
"""

from __future__ import annotations

import ast
import re
from typing import Callable, Mapping

import numpy as np

from .errors import AerosimError, did_you_mean

FUNCTIONS: dict[str, Callable] = {"abs": np.abs, "sqrt": np.sqrt, "sin": np.sin, "cos": np.cos, "tan": np.tan,
                                  "atan2": np.arctan2, "hypot": np.hypot, "exp": np.exp, "log": np.log,
                                  "min": np.minimum, "max": np.maximum}
_OPS = {ast.Add: np.add, ast.Sub: np.subtract, ast.Mult: np.multiply, ast.Div: np.divide, ast.Pow: np.power}
_BACKTICK = re.compile(r"`([^`]+)`")


class Expression:
    """A parsed column expression: :attr:`columns` it reads, :meth:`evaluate` on a table."""

    def __init__(self, text: str, where: str):
        self.text, self.where = text, where
        self._quoted: dict[str, str] = {}

        def quote(m: re.Match) -> str:
            key = f"__col{len(self._quoted)}"
            self._quoted[key] = m.group(1)
            return key

        try:
            self._tree = ast.parse(_BACKTICK.sub(quote, text).strip(), mode="eval").body
        except SyntaxError as exc:
            raise AerosimError(f"{where}: expression {text!r} is not valid ({exc.msg})") from None
        self.columns: tuple[str, ...] = tuple(dict.fromkeys(self._names(self._tree)))

    def _column(self, name: str) -> str:
        return self._quoted.get(name, name)

    def _names(self, node) -> list[str]:
        if isinstance(node, ast.Name):
            return [self._column(node.id)]
        if isinstance(node, ast.Constant):
            if isinstance(node.value, bool) or not isinstance(node.value, (int, float)):
                raise AerosimError(f"{self.where}: expression {self.text!r}: {node.value!r} is not a number")
            return []
        if isinstance(node, ast.BinOp) and type(node.op) in _OPS:
            return self._names(node.left) + self._names(node.right)
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.UAdd, ast.USub)):
            return self._names(node.operand)
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and not node.keywords:
            if node.func.id not in FUNCTIONS:
                raise AerosimError(f"{self.where}: expression {self.text!r}: unknown function {node.func.id!r}"
                                   f"{did_you_mean(node.func.id, FUNCTIONS)}; functions are "
                                   f"{', '.join(FUNCTIONS)}")
            return [n for a in node.args for n in self._names(a)]
        raise AerosimError(f"{self.where}: expression {self.text!r}: only columns, numbers, + - * / **, "
                           f"parentheses and {', '.join(FUNCTIONS)}() are allowed "
                           f"(found {ast.unparse(node)!r})")

    def evaluate(self, columns: Mapping[str, np.ndarray]) -> np.ndarray:
        """The expression on arrays ``columns[name]`` (all of one length)."""

        def ev(node):
            if isinstance(node, ast.Name):
                return np.asarray(columns[self._column(node.id)], float)
            if isinstance(node, ast.Constant):
                return float(node.value)
            if isinstance(node, ast.BinOp):
                return _OPS[type(node.op)](ev(node.left), ev(node.right))
            if isinstance(node, ast.UnaryOp):
                v = ev(node.operand)
                return -v if isinstance(node.op, ast.USub) else v
            return FUNCTIONS[node.func.id](*(ev(a) for a in node.args))

        with np.errstate(all="ignore"):
            return np.asarray(ev(self._tree), float)
