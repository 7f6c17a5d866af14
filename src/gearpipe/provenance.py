"""The package modules a rule's code depends on, from its imports (for Snakemake ``code=``).

:func:`code_inputs` starts from the function a rule's script calls (``"gearpipe.pipeline.
simulate_point"``: its module's top-level imports and the imports inside that function) or
from whole modules (``"gearpipe.figures.fig01_physical_model"``), and follows every
``gearpipe`` import transitively (``import gearpipe.x``, ``from . import x``, ``from .x import
y``, imports inside functions), parsing the sources with :mod:`ast`; nothing is imported, so
it is cheap enough for every dry run. Parent packages count (their ``__init__`` runs first).
Modules imported by computed name (``importlib.import_module``) are not seen: give them as
roots (the figure rule gives its figure's module).
"""

from __future__ import annotations

import ast
from functools import cache
from pathlib import Path

PACKAGE = "gearpipe"
PACKAGE_DIR = Path(__file__).resolve().parent


def module_path(name: str, root: Path = PACKAGE_DIR) -> Path | None:
    """The source file of module ``name`` of the package (``__init__.py`` for a package),
    or ``None`` if there is no such module."""
    parts = name.split(".")
    if parts[0] != PACKAGE:
        return None
    base = root.joinpath(*parts[1:])
    for path in (base / "__init__.py", base.with_suffix(".py")):
        if path.is_file():
            return path
    return None


def _package_of(module: str, path: Path) -> str:
    return module if path.name == "__init__.py" else module.rpartition(".")[0]


def _imported(node: ast.AST, module: str, path: Path, root: Path) -> set[str]:
    """Package modules named by the import statements anywhere under ``node``."""
    out: set[str] = set()
    for n in ast.walk(node):
        if isinstance(n, ast.Import):
            out.update(a.name for a in n.names)
        elif isinstance(n, ast.ImportFrom):
            if n.level:
                base = _package_of(module, path).split(".")
                base = base[: len(base) - (n.level - 1)]
                target = ".".join(base + ([n.module] if n.module else []))
            else:
                target = n.module or ""
            out.add(target)
            # ``from pkg import name``: name may be a submodule
            out.update(f"{target}.{a.name}" for a in n.names
                       if module_path(f"{target}.{a.name}", root) is not None)  # fmt: skip
    return {m for m in out if m.split(".")[0] == PACKAGE}


def _with_parents(module: str) -> list[str]:
    parts = module.split(".")
    return [".".join(parts[:i]) for i in range(1, len(parts) + 1)]


@cache
def _module_deps(module: str, root: Path) -> frozenset[str]:
    path = module_path(module, root)
    if path is None:
        return frozenset()
    return frozenset(_imported(ast.parse(path.read_text()), module, path, root))


_DEFS = (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)


def _top_level(tree: ast.Module) -> ast.Module:
    """The module without its function and class bodies (what runs on import)."""
    def strip(nodes: list[ast.stmt]) -> list[ast.stmt]:
        out: list[ast.stmt] = []
        for n in nodes:
            if isinstance(n, _DEFS):
                out += [ast.Expr(d) for d in n.decorator_list]
                continue
            out.append(n)
        return out

    return ast.Module(body=strip(tree.body), type_ignores=[])


@cache
def _root_deps(target: str, root: Path) -> tuple[str, frozenset[str]]:
    """(module, its direct package imports) of a root: a module, or ``module.function``:
    the module's top-level imports, those inside the function and inside the functions of
    the module it calls by name (cached: the Snakefile asks for the same roots often)."""
    if module_path(target, root) is not None:
        return target, _module_deps(target, root)
    module, _, func = target.rpartition(".")
    path = module_path(module, root)
    if path is None:
        raise ValueError(f"{target!r}: no module {module!r} in {root}")
    tree = ast.parse(path.read_text())
    defs = {n.name: n for n in tree.body if isinstance(n, _DEFS)}
    if func not in defs:
        raise ValueError(f"{target!r}: {module} defines no {func!r}")
    deps = _imported(_top_level(tree), module, path, root)
    todo, done = [func], set()
    while todo:
        name = todo.pop()
        if name in done:
            continue
        done.add(name)
        deps |= _imported(defs[name], module, path, root)
        todo += [n.id for n in ast.walk(defs[name]) if isinstance(n, ast.Name) and n.id in defs]
    return module, frozenset(deps)


def code_modules(*targets: str, root: Path = PACKAGE_DIR) -> list[str]:
    """Sorted names of every package module the ``targets`` (modules or
    ``module.function``) depend on, themselves and their parent packages included."""
    seen: set[str] = set()  # expanded: every import of the module followed
    partial: set[str] = set()  # modules of function roots: only the function's imports
    todo: list[str] = []
    for t in targets:
        module, deps = _root_deps(t, root)
        if module == t:
            todo.append(module)
        else:
            partial.add(module)
        todo += _with_parents(module)[:-1] + [p for d in deps for p in _with_parents(d)]
    while todo:
        m = todo.pop()
        if m in seen or module_path(m, root) is None:
            continue
        seen.add(m)
        todo += [p for d in _module_deps(m, root) for p in _with_parents(d)]
    return sorted(seen | partial)


def code_inputs(*targets: str, root: Path = PACKAGE_DIR) -> list[str]:
    """Sorted source files of :func:`code_modules` (a rule's ``code=`` input)."""
    return sorted(str(module_path(m, root)) for m in code_modules(*targets, root=root))

