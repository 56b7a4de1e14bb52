"""Reading model files with the location of every value.

A safety engineer who mistypes a guard deserves an error that names the file,
the line and the field, what was expected and what was found.  YAML parsers
forget where values came from, so :func:`load_yaml` keeps the line of every
key and item, and :class:`Src` carries it along while the loaders walk the
document.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterator

import yaml


class ModelError(Exception):
    """An invalid model file.  The message names file, line, field, expectation and finding."""

    def __init__(self, file: str, line: int | None, field: str, expected: str, found: str) -> None:
        self.file, self.line, self.field, self.expected, self.found = file, line, field, expected, found
        where = f"{file}:{line}" if line else file
        super().__init__(f"{where}: {field}: expected {expected}, found {found}")


class _LineLoader(yaml.SafeLoader):
    """A SafeLoader that records the line of each mapping key and sequence item.

    It also reads booleans the YAML 1.2 way (only true/false): activity names
    such as ``off`` must stay names, not become False.
    """


_LineLoader.yaml_implicit_resolvers = {
    first: [(tag, regexp) for tag, regexp in resolvers if tag != "tag:yaml.org,2002:bool"]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
_LineLoader.add_implicit_resolver("tag:yaml.org,2002:bool", re.compile(r"^(?:true|false)$"), list("tf"))


def _construct_mapping(loader: _LineLoader, node: yaml.MappingNode) -> "_Map":
    loader.flatten_mapping(node)
    result = _Map()
    for key_node, value_node in node.value:
        key = loader.construct_object(key_node, deep=True)
        if not isinstance(key, str):
            raise yaml.constructor.ConstructorError(None, None, f"keys must be strings, found {key!r}", key_node.start_mark)
        if key in result:
            raise yaml.constructor.ConstructorError(None, None, f"duplicate key {key!r}", key_node.start_mark)
        result[key] = loader.construct_object(value_node, deep=True)
        result.lines[key] = key_node.start_mark.line + 1
    result.line = node.start_mark.line + 1
    return result


def _construct_sequence(loader: _LineLoader, node: yaml.SequenceNode) -> "_Seq":
    result = _Seq(loader.construct_object(child, deep=True) for child in node.value)
    result.lines = [child.start_mark.line + 1 for child in node.value]
    result.line = node.start_mark.line + 1
    return result


class _Map(dict):
    line: int = 0

    def __init__(self) -> None:
        super().__init__()
        self.lines: dict[str, int] = {}


class _Seq(list):
    line: int = 0
    lines: list[int] = []


_LineLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)
_LineLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_SEQUENCE_TAG, _construct_sequence)


def shipped_or_file(name_or_file: str, folder: Path, option: str, what: str, kind: str) -> Path:
    """A shipped file of ``folder`` named without its extension (``U``), or else a path to a file.

    ``option`` names the command-line option in the error, ``what`` the shipped things (use case)
    and ``kind`` their files (campaign)."""
    shipped = folder / f"{name_or_file}.yaml"
    if "/" not in name_or_file and not name_or_file.endswith(".yaml") and shipped.is_file():
        return shipped
    path = Path(name_or_file)
    if not path.is_file():
        known = ", ".join(sorted(p.stem for p in folder.glob("*.yaml")))
        raise ModelError(name_or_file, None, option, f"a shipped {what} ({known}) or a {kind} file", "no such file")
    return path


def read_plain(path: Path) -> Any:
    """A model file as plain dicts and lists, read like :func:`load_yaml` (YAML 1.2 booleans), for tools
    that write model files of their own from it."""
    def plain(value: Any) -> Any:
        if isinstance(value, dict):
            return {k: plain(v) for k, v in value.items()}
        if isinstance(value, list):
            return [plain(v) for v in value]
        return value

    return plain(yaml.load(Path(path).read_text(encoding="utf-8"), Loader=_LineLoader))  # noqa: S506 - SafeLoader subclass


def load_yaml(path: Path) -> "Src":
    """Load a YAML model file, keeping locations; syntax errors become :class:`ModelError`."""
    name = str(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise ModelError(name, None, "file", "a readable YAML file", f"{exc.strerror or exc}") from None
    try:
        data = yaml.load(text, Loader=_LineLoader)  # noqa: S506 - SafeLoader subclass
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark else None
        raise ModelError(name, line, "syntax", "valid YAML", str(exc.problem or exc)) from None
    if not isinstance(data, dict):
        raise ModelError(name, 1, "document", "a mapping of fields", type(data).__name__)
    return Src(data, name, "", getattr(data, "line", 1))


_MISSING = object()


def _describe(value: Any) -> str:
    if isinstance(value, dict):
        return "a mapping"
    if isinstance(value, list):
        return "a list"
    if value is None:
        return "nothing"
    return repr(value)


@dataclass(frozen=True)
class Src:
    """A value from a model file together with its file, field path and line."""

    value: Any
    file: str
    path: str
    line: int | None

    def fail(self, expected: str, found: str | None = None) -> ModelError:
        return ModelError(self.file, self.line, self.path or "document", expected, found if found is not None else _describe(self.value))

    def _child_path(self, key: str | int) -> str:
        if isinstance(key, int):
            return f"{self.path}[{key}]"
        return f"{self.path}.{key}" if self.path else key

    # -- mappings -----------------------------------------------------------
    def mapping(self, expected: str = "a mapping") -> "Src":
        if not isinstance(self.value, dict):
            raise self.fail(expected)
        return self

    def has(self, key: str) -> bool:
        return isinstance(self.value, dict) and key in self.value

    def __getitem__(self, key: str) -> "Src":
        self.mapping()
        if key not in self.value:
            raise ModelError(self.file, self.line, self._child_path(key), "this field to be present", "no such field")
        file = getattr(self.value, "files", {}).get(key, self.file)  # a merged document (extends) mixes files
        return Src(self.value[key], file, self._child_path(key), self.value.lines.get(key, self.line))

    def get(self, key: str, default: Any = _MISSING) -> "Src | None":
        self.mapping()
        if key not in self.value:
            if default is _MISSING:
                return None
            return Src(default, self.file, self._child_path(key), self.line)
        return self[key]

    def items(self) -> Iterator[tuple[str, "Src"]]:
        self.mapping()
        for key in self.value:
            yield key, self[key]

    def only(self, *allowed: str) -> "Src":
        """Reject unknown fields: a misspelt optional field must not be ignored silently."""
        self.mapping()
        for key in self.value:
            if key not in allowed:
                raise ModelError(
                    getattr(self.value, "files", {}).get(key, self.file), self.value.lines.get(key, self.line), self._child_path(key),
                    "one of the fields " + ", ".join(allowed), f"unknown field {key!r}",
                )
        return self

    def header(self, fmt: str, *fields: str, version: int = 1) -> "Src":
        """A file of the project's: its ``format`` names what it is and its ``version`` the layout
        this loader reads, so a file of another kind or a newer layout is refused, not misread;
        besides those two, only ``fields`` are allowed."""
        self.only("format", "version", *fields)
        if self["format"].value != fmt:
            raise self["format"].fail(repr(fmt))
        if self["version"].value != version:
            raise self["version"].fail(str(version))
        return self

    # -- sequences ----------------------------------------------------------
    def seq(self, expected: str = "a list") -> list["Src"]:
        if not isinstance(self.value, list):
            raise self.fail(expected)
        lines = getattr(self.value, "lines", [])
        files = getattr(self.value, "files", [])
        return [
            Src(item, files[i] if i < len(files) else self.file, self._child_path(i), lines[i] if i < len(lines) else self.line)
            for i, item in enumerate(self.value)
        ]

    # -- scalars ------------------------------------------------------------
    def text(self, expected: str = "a string") -> str:
        if isinstance(self.value, bool) or not isinstance(self.value, (str, int, float)):
            raise self.fail(expected)
        return str(self.value)

    def name(self) -> str:
        value = self.text("a name")
        if not value.isidentifier():
            raise self.fail("a name of letters, digits and underscores", repr(value))
        return value

    def integer(self) -> int:
        if isinstance(self.value, bool) or not isinstance(self.value, int):
            raise self.fail("an integer")
        return self.value

    def number(self) -> float:
        if isinstance(self.value, bool) or not isinstance(self.value, (int, float)):
            raise self.fail("a number")
        return float(self.value)

    def flag(self) -> bool:
        if not isinstance(self.value, bool):
            raise self.fail("true or false")
        return self.value

    def names(self) -> list[str]:
        return [item.name() for item in self.seq("a list of names")]


def resolve(base: Src, relative: str) -> Path:
    """A path named in a model file, relative to that file's folder."""
    return Path(base.file).parent / relative
