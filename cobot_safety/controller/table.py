"""The policy table: the deployed form of a verified controller (paper Sec. 6.1).

A policy table maps what the controller can observe (its monitored variables
and its own risk state, the phase of every factor) to what it does: the
action, the controlled variables it sets, the phases it moves to, and whether
its turn ends.  It is written by ``python -m cobot_safety.synthesis policy``
and read by the run-time controller; this module needs neither ROS nor Storm.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

from cobot_safety.files import write_atomic

FORMAT = "cobot-policy-table"
VERSION = 1


class TableError(ValueError):
    """An unreadable or inconsistent policy table file."""


@dataclass(frozen=True)
class TableEntry:
    """What the controller does in one observation: a row of the table."""

    action: str
    set: tuple[tuple[str, int], ...]  # controlled variable -> new value
    phases: tuple[tuple[str, int], ...]  # factor phase variable -> new phase
    ends_turn: bool


@dataclass
class PolicyTable:
    """Observation key -> entry, with the value names that make the file readable and checkable."""

    variables: tuple[str, ...]  # monitored variables, in key order
    phases: tuple[str, ...]  # phase variables, in key order
    controlled: tuple[str, ...]
    encodings: dict[str, list[str]]  # variable -> value names (index = value)
    entries: dict[tuple[int, ...], TableEntry]
    meta: dict[str, Any] = field(default_factory=dict)

    @property
    def key_names(self) -> tuple[str, ...]:
        return (*self.variables, *self.phases)

    def key(self, observation: Mapping[str, int]) -> tuple[int, ...]:
        try:
            return tuple(int(observation[name]) for name in self.key_names)
        except KeyError as missing:
            raise KeyError(f"observation lacks {missing.args[0]!r}; needs {', '.join(self.key_names)}") from None

    def lookup(self, observation: Mapping[str, int]) -> TableEntry | None:
        """The entry for an observation; None where the verified model never reaches it."""
        return self.entries.get(self.key(observation))

    # -------------------------------------------------------------- json
    def _name(self, var: str, value: int) -> str | int:
        names = self.encodings.get(var)
        return names[value] if names and 0 <= value < len(names) else value

    def _value(self, var: str, text: Any, where: str) -> int:
        names = self.encodings.get(var)
        if isinstance(text, bool) or not isinstance(text, (int, str)):
            raise TableError(f"{where}: {var}: expected a value name or an integer, found {text!r}")
        if isinstance(text, str):
            if not names or text not in names:
                raise TableError(f"{where}: {var}: expected one of {names}, found {text!r}")
            return names.index(text)
        return text

    def to_json(self) -> dict[str, Any]:
        rows = []
        for key, entry in sorted(self.entries.items()):
            observation = {n: self._name(n, v) for n, v in zip(self.key_names, key, strict=True)}
            rows.append({
                "observation": observation,
                "action": entry.action,
                "set": {n: self._name(n, v) for n, v in entry.set},
                "phases": {n: self._name(n, v) for n, v in entry.phases},
                "ends_turn": entry.ends_turn,
            })
        return {
            "format": FORMAT, "version": VERSION, **self.meta,
            "observation": {"variables": list(self.variables), "phases": list(self.phases)},
            "controlled": list(self.controlled),
            "encodings": self.encodings,
            "entries": rows,
        }

    def write(self, path: Path) -> None:
        """Write atomically: a reader never sees half a table."""
        write_atomic(path, json.dumps(self.to_json(), indent=1) + "\n")

    @classmethod
    def load(cls, path: Path) -> "PolicyTable":
        try:
            data = json.loads(Path(path).read_text())
        except OSError as exc:
            raise TableError(f"{path}: cannot read the policy table: {exc.strerror or exc}") from None
        except json.JSONDecodeError as exc:
            raise TableError(f"{path}:{exc.lineno}: expected JSON, found {exc.msg}") from None
        return cls.from_json(data, str(path))

    @classmethod
    def from_json(cls, data: Any, where: str = "policy table") -> "PolicyTable":
        if not isinstance(data, dict) or data.get("format") != FORMAT:
            raise TableError(f"{where}: format: expected {FORMAT!r}, found {data.get('format') if isinstance(data, dict) else type(data).__name__!r}")
        if data.get("version") != VERSION:
            raise TableError(f"{where}: version: expected {VERSION}, found {data.get('version')!r}")
        try:
            variables = tuple(data["observation"]["variables"])
            phases = tuple(data["observation"]["phases"])
            controlled = tuple(data["controlled"])
            encodings = dict(data["encodings"])
            raw_entries = data["entries"]
        except (KeyError, TypeError) as exc:
            raise TableError(f"{where}: expected the fields observation, controlled, encodings and entries, missing {exc}") from None
        meta = {k: v for k, v in data.items() if k not in ("format", "version", "observation", "controlled", "encodings", "entries")}
        table = cls(variables, phases, controlled, encodings, {}, meta)
        for i, entry in enumerate(raw_entries):
            at = f"{where}: entries[{i}]"
            try:
                obs = entry["observation"]
                key = tuple(table._value(n, obs[n], at) for n in table.key_names)
                sets = tuple((n, table._value(n, v, at)) for n, v in entry["set"].items())
                moves = tuple((n, table._value(n, v, at)) for n, v in entry["phases"].items())
                row = TableEntry(str(entry["action"]), sets, moves, bool(entry["ends_turn"]))
            except (KeyError, TypeError, AttributeError) as exc:
                raise TableError(f"{at}: expected observation, action, set, phases and ends_turn, missing {exc}") from None
            for n, _ in sets:
                if n not in controlled:
                    raise TableError(f"{at}: set: expected controlled variables {list(controlled)}, found {n!r}")
            if key in table.entries and table.entries[key] != row:
                raise TableError(f"{at}: two different decisions for the same observation {obs}")
            table.entries[key] = row
        return table
