"""Writes type stubs (_centric.pyi) for the extension from the signatures pybind11 puts into
its docstrings, so that editors complete and check the API. Run by the build after linking:

    python3 make_stubs.py <package dir with _centric*.so> <output .pyi>
"""

import inspect
import re
import sys

HEADER = '"""Type stubs of centric._centric, generated from its docstrings by python/tools/make_stubs.py."""\n\n' \
         "from typing import Any, Callable, ClassVar, Optional, overload\n\nimport numpy\n\n"
# Attributes the exception translators (python/src/bind_errors.cpp) set on raised instances.
EXCEPTION_FIELDS = {
    "MotionError": ["failure_reason: str", "robot: str", "path_fraction: float", "joint: int", "value: float",
                    "limit: float"],
    "CommandFailed": ["cause: Optional[BaseException]"],
}
SIGNATURE = re.compile(r"^(?:\d+\. )?(\w*)\((.*)\)(?: -> (.+))?$")


def clean_type(text):
    text = text.replace("centric._centric.", "").replace("_centric.", "")
    # A type bound after the function that names it shows as C++ ("centric::CommandableObject").
    text = re.sub(r"(?:\w+::)+(\w+)", r"\1", text)
    text = re.sub(r"\bPyCommand\b", "Command", text)  # the C++ class behind Command
    text = re.sub(r"\bfunction\b", "Callable[..., Any]", text)
    text = re.sub(r"numpy\.ndarray\[[^\]]*\]\]?", "numpy.ndarray", text)
    return text.strip()


def split_top_level(params):
    """Splits "a: int, b: X = f(1, 2)" at the commas outside brackets."""
    parts, depth, current = [], 0, ""
    for ch in params:
        depth += ch in "([{<"
        depth -= ch in ")]}>"
        if ch == "," and depth == 0:
            parts.append(current)
            current = ""
        else:
            current += ch
    if current.strip():
        parts.append(current)
    return [p.strip() for p in parts]


def clean_params(params):
    out = []
    for p in split_top_level(params):
        name_type, _, default = p.partition(" = ")
        name, _, kind = name_type.partition(": ")
        text = name if not kind or name == "self" else f"{name}: {clean_type(kind)}"
        out.append(text + (" = ..." if default else ""))
    return ", ".join(out)


def signatures(obj):
    """The (params, return type) of each overload in a pybind11 docstring."""
    found = []
    for line in (getattr(obj, "__doc__", None) or "").splitlines():
        match = SIGNATURE.match(line.strip())
        if match and match.group(2) != "*args, **kwargs":
            found.append((clean_params(match.group(2)), clean_type(match.group(3) or "None")))
    return found


def function_stub(name, obj, indent, static=False):
    sigs = signatures(obj)
    if not sigs and name == "__init__":
        return []  # not constructible from Python
    if not sigs:
        return [f"{indent}def {name}(*args: Any, **kwargs: Any) -> Any: ..."]
    lines = []
    for params, result in sigs:
        if len(sigs) > 1:
            lines.append(f"{indent}@overload")
        if static:
            lines.append(f"{indent}@staticmethod")
        lines.append(f"{indent}def {name}({params}) -> {result}: ...")
    return lines


def class_stub(name, cls):
    if issubclass(cls, BaseException):
        fields = EXCEPTION_FIELDS.get(name)
        if not fields:
            return [f"class {name}({cls.__bases__[0].__name__}): ...", ""]
        return [f"class {name}({cls.__bases__[0].__name__}):"] + [f"    {f}" for f in fields] + [""]
    bases = [b.__name__ for b in cls.__bases__ if b.__module__.endswith("_centric")]
    lines = [f"class {name}({', '.join(bases)}):" if bases else f"class {name}:"]
    members = getattr(cls, "__members__", None)
    for member in members or {}:
        lines.append(f"    {member}: ClassVar[{name}]")
    for attr, value in cls.__dict__.items():
        if attr.startswith("_") and attr not in ("__init__", "__mul__", "__eq__", "__array__"):
            continue
        if members and attr in ("name", "value"):
            continue
        if isinstance(value, property):
            sigs = signatures(value.fget)
            lines.append(f"    {attr}: {sigs[0][1] if sigs else 'Any'}")
        elif isinstance(value, staticmethod):
            lines += function_stub(attr, value.__func__, "    ", static=True)
        elif callable(value):
            lines += function_stub(attr, value, "    ")
    if len(lines) == 1:
        lines.append("    ...")
    return lines + [""]


def main(package_dir, output):
    sys.path.insert(0, package_dir)
    import _centric  # noqa: E402  (the built extension, outside its package)

    lines = [HEADER]
    classes = [(n, v) for n, v in vars(_centric).items() if inspect.isclass(v) and not n.startswith("_")]
    # Bases before subclasses (the exceptions' hierarchy).
    classes.sort(key=lambda item: len(item[1].__mro__))
    for name, cls in classes:
        lines += class_stub(name, cls)
    for name, value in vars(_centric).items():
        if not name.startswith("_") and callable(value) and not inspect.isclass(value):
            lines += function_stub(name, value, "")
    with open(output, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
