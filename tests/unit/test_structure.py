"""The Python package's imports flow one way (docs/contributing.md):
configuration and geometry, case generation, the solver log, the runner,
post-processing, one run's lifecycle, the studies, the report, the CLI.
Each module may import only modules of earlier layers, at the top of the
file; an import inside a function needs its reason in a comment on the
line.  Imports under `if TYPE_CHECKING:` (annotations only) are exempt."""
import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[2] / "pycase"

LAYERS = [
    {"formulas", "atomic", "errors", "foamenv", "timedirs"},
    {"dem"},
    {"mesh", "locks"},
    {"config"},
    {"casegen", "models", "forces"},
    {"logs"},
    {"watch", "progress"},
    {"runner"},
    {"post.readers"},
    {"validation", "contacts", "render"},
    {"plots"},
    {"post.results", "post"},
    {"verdicts", "liftmap"},  # liftmap takes the runs' ring slip from post.results
    {"run", "bench"},
    {"slurm"},  # asks whether a run is finished (run.Run)
    {"studies.base"},
    {"studies.convergence"},
    {"studies.table2", "studies.lift", "studies.modulation", "studies.single_phase", "studies.mesh",
     "studies.time_study", "studies.coupling", "studies.loop", "studies.pressure_gradient", "studies.fluid_solver"},
    {"studies"},  # the registry
    {"report"},
    {"publish"},
    {"cli"},
    {""},  # pycase/__init__.py: the public API, on top of everything
]
LAYER = {name: i for i, names in enumerate(LAYERS) for name in names}


def module_name(path: Path, root: Path = PACKAGE) -> str:
    parts = list(path.relative_to(root).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def project_imports(path: Path, root: Path = PACKAGE):
    """(imported module, line number, inside a function, line text) for each
    import of a pycase module, with TYPE_CHECKING blocks left out."""
    tree = ast.parse(path.read_text())
    lines = path.read_text().splitlines()
    me = module_name(path, root)
    package = me.split(".")[:-1] if path.name != "__init__.py" else me.split(".")
    package = [p for p in package if p]
    skipped = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
            skipped.update(id(n) for n in ast.walk(node))
    in_function = set()
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            in_function.update(id(n) for n in ast.walk(node) if n is not node)
    for node in ast.walk(tree):
        if id(node) in skipped:
            continue
        targets = []
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = package[: len(package) - (node.level - 1)] if node.level > 1 else package
                stem = ".".join(base + ([node.module] if node.module else []))
            elif (node.module or "").startswith("pycase"):
                stem = node.module[len("pycase"):].lstrip(".")
            else:
                continue
            for alias in node.names:  # `from . import runner` imports the module runner
                full = f"{stem}.{alias.name}".lstrip(".")
                targets.append(full if full in LAYER else stem)
        elif isinstance(node, ast.Import):
            targets = [a.name[len("pycase"):].lstrip(".") for a in node.names if a.name.startswith("pycase")]
        for target in targets:
            yield target, node.lineno, id(node) in in_function, lines[node.lineno - 1]


def test_every_module_has_a_layer():
    modules = {module_name(p) for p in PACKAGE.rglob("*.py")}
    assert modules == set(LAYER), (modules ^ set(LAYER))


def violations(root: Path = PACKAGE) -> list[str]:
    wrong = []
    for path in sorted(root.rglob("*.py")):
        me = module_name(path, root)
        for target, line, inside, text in project_imports(path, root):
            where = f"{path.relative_to(root)}:{line}"
            if target not in LAYER:
                wrong.append(f"{where}: imports unknown module {target!r}")
            elif LAYER[target] >= LAYER[me] and target != me:
                wrong.append(f"{where}: {me or 'pycase'} (layer {LAYER[me]}) imports {target} (layer {LAYER[target]})")
            elif inside and "#" not in text:
                wrong.append(f"{where}: import inside a function without a reason")
    return wrong


def test_imports_flow_one_way():
    wrong = violations()
    assert not wrong, "\n".join(wrong)


def test_the_check_sees_backward_and_hidden_imports(tmp_path):
    """The checker itself, on a copy of the package with an import against
    the flow (config importing the runner) and a function-level import
    without a reason (in mesh)."""
    import shutil

    copy = tmp_path / "pycase"
    shutil.copytree(PACKAGE, copy, ignore=shutil.ignore_patterns("__pycache__"))
    assert violations(copy) == []
    with open(copy / "config.py", "a") as f:
        f.write("\nfrom .runner import RunError\n")
    with open(copy / "mesh.py", "a") as f:
        f.write("\n\ndef late():\n    from . import dem\n    return dem\n")
    found = violations(copy)
    assert len(found) == 2, found
    assert f"config (layer {LAYER['config']}) imports runner (layer {LAYER['runner']})" in found[0]
    assert LAYER["config"] < LAYER["runner"]
    assert found[1].startswith("mesh.py:") and "without a reason" in found[1]
