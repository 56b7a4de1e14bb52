"""Model files that extend another one: ``extends: ../05/risk-model.yaml`` plus the changes.

The seven risk-model increments of the paper's Table 4 share most of their
content; seven full copies would hide what each increment adds.  A file may
therefore name the file it extends and give only what differs.  The rules are
few, so that a reader can merge in their head:

* mappings merge key by key, recursively;
* a list of mappings that all have a ``name`` merges item by item into an
  inherited list of mappings (of which some have names, as commands do): an
  item with a known name merges into that item, a new name is appended;
* any other value (a scalar, a list of names) replaces the inherited one;
* ``null`` removes the inherited key.

Every value keeps the file and line it was written in, so an error in an
inherited value names the file that holds it, not the one that extends it.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

from cobot_safety.model.source import ModelError, Src, _Map, _Seq, load_yaml

EXTENDS = "extends"


def _tag(value: Any, file: str) -> Any:
    """Record ``file`` for every key and item of a freshly loaded document."""
    if isinstance(value, _Map):
        value.files = {key: file for key in value}
        for item in value.values():
            _tag(item, file)
    elif isinstance(value, _Seq):
        value.files = [file] * len(value)
        for item in value:
            _tag(item, file)
    return value


def _named_list(value: Any) -> bool:
    return isinstance(value, list) and all(isinstance(i, dict) and "name" in i for i in value)


def _mergeable(base: Any, change: Any) -> bool:
    """A list of named items merges into a list of mappings of which some are named (commands: only some are)."""
    return (_named_list(change) and bool(change) and isinstance(base, list)
            and all(isinstance(i, dict) for i in base) and any("name" in i for i in base))


def _merge(base: Any, change: Any) -> Any:
    if isinstance(base, dict) and isinstance(change, dict):
        out = _Map()
        out.line, out.files = change.line, {}
        for key, value in base.items():
            out[key] = value
            out.lines[key] = base.lines.get(key, base.line)
            out.files[key] = base.files[key]
        for key, value in change.items():
            if value is None:
                out.pop(key, None)
                continue
            out[key] = _merge(base[key], value) if key in base else value
            out.lines[key] = change.lines[key]
            out.files[key] = change.files[key]
        return out
    if _mergeable(base, change):
        out_seq = _Seq(base)
        out_seq.line, out_seq.lines, out_seq.files = change.line, list(base.lines), list(base.files)
        index = {item["name"]: i for i, item in enumerate(base) if "name" in item}
        for j, item in enumerate(change):
            if item["name"] in index:
                i = index[item["name"]]
                out_seq[i] = _merge(base[i], item)
                out_seq.lines[i], out_seq.files[i] = change.lines[j], change.files[j]
            else:
                out_seq.append(item)
                out_seq.lines.append(change.lines[j])
                out_seq.files.append(change.files[j])
        return out_seq
    return change


def load_extending(path: Path, _chain: tuple[str, ...] = ()) -> Src:
    """Load a model file and, if it ``extends`` another, merge it onto that one (transitively)."""
    doc = load_yaml(path)
    name = str(path)
    if str(Path(path).resolve()) in _chain:
        raise ModelError(name, doc.line, EXTENDS, "a chain of files that ends", "a cycle through " + name)
    data = _tag(doc.value, name)
    if not doc.has(EXTENDS):
        return doc
    parent_src = doc[EXTENDS]
    parent_path = Path(os.path.normpath(Path(name).parent / parent_src.text("a relative path to the extended file")))
    if not parent_path.is_file():
        raise parent_src.fail("a model file to extend", f"no file {parent_path}")
    parent = load_extending(parent_path, (*_chain, str(Path(path).resolve())))
    change = _Map()
    change.line, change.files = data.line, {}
    for key, value in data.items():
        if key != EXTENDS:
            change[key], change.lines[key], change.files[key] = value, data.lines[key], data.files[key]
    return Src(_merge(parent.value, change), name, "", doc.line)


def named_items(src: Src, expected: str) -> list[Src]:
    """The items of a list of named mappings, each with the field path ``list[name]``: in a merged
    document an item's index is not where its file has it, its name is."""
    items = src.seq(expected)
    out = []
    for item in items:
        name = item["name"].name()
        out.append(Src(item.value, item.file, f"{src.path}[{name}]", item.line))
    return out
