"""Count the package's public callables and their numpydoc sections, from the source (AST, nothing imported).

A public callable is a module-level function or class named in the module's ``__all__`` and defined in that
module (a name a package re-exports is counted where it is defined), and the public methods of those classes
(not properties, not names starting with ``_``). For each:

- *Parameters*: needed when it takes arguments (``self``/``cls`` aside; a class's arguments are its ``__init__``'s,
  or a dataclass's or named tuple's fields, which an ``Attributes`` section may list instead); every argument
  must be listed as ``name : type``, and no name that is not an argument;
- *Returns* (or *Yields*): needed when it returns a value (a ``return`` with a value or a ``yield`` in its own
  body, or a return annotation other than ``None``); classes need none;
- *Raises*: needed when its own body raises an exception by name (reported, not part of "complete");
- *units*: an argument whose type names a number or an array (float, complex, array, ndarray) states a unit in
  brackets (``[m/s]``, ``[-]``) or names the model's unit system in its description.

Run ``python benchmarks/doc_coverage.py [--list] [modules...]`` from the repository; ``--list`` prints each
incomplete callable and what it lacks.
"""

from __future__ import annotations

import ast
import inspect
import re
import sys
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PACKAGE = ROOT / "analysis"
NUMERIC = re.compile(r"\b(float|complex|array|ndarray|array_like)\b")
UNIT_WORDS = re.compile(r"\[[^\]]*\]|unit")


@dataclass
class Callable:
    """One public callable and what its docstring holds."""

    module: str
    name: str
    lineno: int
    args: list = field(default_factory=list)
    returns: bool = False
    raises: bool = False
    sections: dict = field(default_factory=dict)
    param_types: dict = field(default_factory=dict)

    @property
    def has_parameters(self) -> bool:
        return not self.args or "Parameters" in self.sections

    @property
    def has_returns(self) -> bool:
        return not self.returns or "Returns" in self.sections or "Yields" in self.sections

    @property
    def has_raises(self) -> bool:
        return not self.raises or "Raises" in self.sections

    @property
    def missing_args(self) -> list:
        return [a for a in self.args if a not in self.param_types]

    @property
    def unknown_args(self) -> list:
        return [a for a in self.param_types if a not in self.args]

    @property
    def untyped_args(self) -> list:
        return [a for a in self.args if a in self.param_types and not self.param_types[a][0]]

    @property
    def unitless_args(self) -> list:
        out = []
        for a in self.args:
            typ, desc = self.param_types.get(a, ("", ""))
            if NUMERIC.search(typ) and not UNIT_WORDS.search(desc):
                out.append(a)
        return out

    @property
    def complete(self) -> bool:
        return (self.has_parameters and self.has_returns and not self.missing_args and not self.untyped_args
                and not self.unknown_args)

    def lacks(self) -> list:
        out = []
        if not self.has_parameters:
            out.append("Parameters")
        elif self.missing_args:
            out.append("args " + ", ".join(self.missing_args))
        if self.untyped_args:
            out.append("types of " + ", ".join(self.untyped_args))
        if self.unknown_args:
            out.append("documents no such argument " + ", ".join(self.unknown_args))
        if not self.has_returns:
            out.append("Returns")
        if not self.has_raises:
            out.append("Raises")
        if self.unitless_args:
            out.append("units of " + ", ".join(self.unitless_args))
        return out


def sections(doc: str | None) -> dict:
    """The numpydoc sections of a docstring: title -> list of its lines (dedented)."""
    if not doc:
        return {}
    lines = inspect.cleandoc(doc).splitlines()
    out, title = {}, None
    for i, line in enumerate(lines):
        nxt = lines[i + 1] if i + 1 < len(lines) else ""
        if line.strip() and re.fullmatch(r"-{3,}", nxt.strip()) and len(nxt.strip()) >= len(line.strip()) - 1:
            title = line.strip()
            out[title] = []
            continue
        if title is not None and not re.fullmatch(r"-{3,}", line.strip()):
            out[title].append(line)
    return out


def parameters(lines: list) -> dict:
    """Entries of a Parameters section: argument name -> (type, description)."""
    out, current = {}, []
    base = min((len(ln) - len(ln.lstrip()) for ln in lines if ln.strip()), default=0)
    for line in lines:
        if line.strip() and len(line) - len(line.lstrip()) == base:
            head, _, typ = line.strip().partition(" : ")
            current = [n.strip().lstrip("*") for n in head.split(",")]
            for n in current:
                out[n] = (typ.strip(), "")
        elif line.strip():
            for n in current:
                out[n] = (out[n][0], out[n][1] + " " + line.strip())
    return out


def _own_nodes(fn):
    """The nodes of a function's own body (nested functions and classes left out)."""
    nested = (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef, ast.Lambda)
    stack = [node for node in fn.body if not isinstance(node, nested)]
    while stack:
        node = stack.pop()
        yield node
        for child in ast.iter_child_nodes(node):
            if not isinstance(child, nested):
                stack.append(child)


def _returns(fn) -> bool:
    if fn.returns is not None:
        ann = ast.unparse(fn.returns)
        if ann in ("None", "NoReturn", "'None'"):
            return False
        return True
    for node in _own_nodes(fn):
        if isinstance(node, ast.Return) and node.value is not None and not (
                isinstance(node.value, ast.Constant) and node.value.value is None):
            return True
        if isinstance(node, (ast.Yield, ast.YieldFrom)):
            return True
    return False


def _raises(fn) -> bool:
    """Whether the function's own body raises an exception by name that no enclosing ``try`` of it catches."""
    caught: set = set()
    for node in _own_nodes(fn):
        if isinstance(node, ast.Try):
            for h in node.handlers:
                types = h.type.elts if isinstance(h.type, ast.Tuple) else [h.type] if h.type is not None else []
                inner = {id(n) for stmt in node.body for n in ast.walk(stmt)}
                for t in types:
                    caught |= {(i, ast.unparse(t)) for i in inner}
    for node in _own_nodes(fn):
        if isinstance(node, ast.Raise) and node.exc is not None:
            exc = node.exc.func if isinstance(node.exc, ast.Call) else node.exc
            if isinstance(exc, (ast.Name, ast.Attribute)) and (id(node), ast.unparse(exc)) not in caught:
                return True
    return False


def _args(fn, drop_first: bool) -> list:
    a = fn.args
    names = [x.arg for x in a.posonlyargs + a.args]
    if drop_first and names:
        names = names[1:]
    names += [x.arg for x in a.kwonlyargs]
    if a.vararg:
        names.append(a.vararg.arg)
    if a.kwarg:
        names.append(a.kwarg.arg)
    return names


def _decorators(node) -> set:
    return {ast.unparse(d).split("(")[0] for d in node.decorator_list}


def _class_args(cls) -> list:
    for node in cls.body:
        if isinstance(node, ast.FunctionDef) and node.name == "__init__":
            return _args(node, True)
    bases = {ast.unparse(b) for b in cls.bases}
    decos = _decorators(cls)
    if any("dataclass" in d for d in decos) or bases & {"NamedTuple", "typing.NamedTuple"}:
        return [n.target.id for n in cls.body if isinstance(n, ast.AnnAssign) and isinstance(n.target, ast.Name)
                and "ClassVar" not in ast.unparse(n.annotation) and not n.target.id.startswith("_")]
    return []


def _entry(module, node, args, returns, raises) -> Callable:
    secs = sections(ast.get_docstring(node))
    listed = secs.get("Parameters", []) + secs.get("Other Parameters", [])
    if isinstance(node, ast.ClassDef) and "Parameters" not in secs and "Attributes" in secs:
        secs["Parameters"] = listed = secs["Attributes"]  # a record's fields are its constructor's arguments
    return Callable(module, node.name, node.lineno, args, returns, raises, secs, parameters(listed))


def module_callables(path: Path) -> list:
    """The public callables of one module file."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    names = None
    for node in tree.body:
        targets = node.targets if isinstance(node, ast.Assign) else [node.target] if isinstance(
            node, ast.AnnAssign) else []
        if any(isinstance(t, ast.Name) and t.id == "__all__" for t in targets) and node.value is not None:
            names = set(ast.literal_eval(node.value))
    if names is None:
        return []
    rel = path.resolve().relative_to(ROOT) if path.resolve().is_relative_to(ROOT) else Path(path.name)
    module = ".".join(rel.with_suffix("").parts).removesuffix(".__init__")
    out = []
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)) and node.name in names:
            out.append(_entry(module, node, _args(node, False), _returns(node), _raises(node)))
        elif isinstance(node, ast.ClassDef) and node.name in names:
            out.append(_entry(module, node, _class_args(node), False, False))
            for meth in node.body:
                if not isinstance(meth, (ast.FunctionDef, ast.AsyncFunctionDef)) or meth.name.startswith("_"):
                    continue
                decos = _decorators(meth)
                if decos & {"property", "functools.cached_property", "cached_property"} or any(
                        d.endswith((".setter", ".deleter")) for d in decos):
                    continue
                entry = _entry(module, meth, _args(meth, "staticmethod" not in decos), _returns(meth),
                               _raises(meth))
                entry.name = f"{node.name}.{meth.name}"
                out.append(entry)
    return out


def module_path(module: str) -> Path:
    """The file of a dotted module name of the package (``analysis.io.mat``)."""
    rel = Path(*module.split("."))
    return ROOT / (rel.with_suffix(".py") if (ROOT / rel).with_suffix(".py").exists() else rel / "__init__.py")


def all_modules() -> list:
    """Every module of the package, as dotted names."""
    return sorted(".".join(p.relative_to(ROOT).with_suffix("").parts).removesuffix(".__init__")
                  for p in PACKAGE.rglob("*.py"))


def count(callables: list) -> dict:
    """The counts: public callables, with Parameters, with Returns, complete, and the extras."""
    return {"public callables": len(callables),
            "with Parameters": sum(1 for c in callables if c.has_parameters),
            "with Returns": sum(1 for c in callables if c.has_returns),
            "complete": sum(1 for c in callables if c.complete),
            "with Raises (where raising)": sum(1 for c in callables if c.has_raises),
            "numeric arguments with units": sum(1 for c in callables if not c.unitless_args)}


def main(argv: list) -> int:
    show = "--list" in argv
    modules = [a for a in argv if not a.startswith("--")] or all_modules()
    everything = [c for m in modules for c in module_callables(module_path(m))]
    for key, value in count(everything).items():
        print(f"{key}: {value}")
    if show:
        for c in everything:
            if c.lacks():
                print(f"  {c.module}.{c.name} (line {c.lineno}): {'; '.join(c.lacks())}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
